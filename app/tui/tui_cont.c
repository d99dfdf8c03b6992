/*
 * The explorer's continuation job (tui_cont.h). Two calls of cont_run from the same orbit, one
 * toward each end of the range; the progress callback replaces the half's branches in `shown`
 * by a deep copy of the running result's (a branch's parent and mirror indices shifted by the
 * branches before it), under the mutex, and returns the cancel flag.
 */
#include "tui_cont.h"
#include "status.h"
#include "tui_clock.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void free_branches(cont_branch *b, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        free(b[k].pts);
        free(b[k].sp);
    }
}

/* Deep copy of branch src into dst, its branch indices shifted by off; 0 or -1. */
static int copy_branch(cont_branch *dst, const cont_branch *src, int off)
{
    *dst = *src;
    dst->pts = malloc((src->npts ? src->npts : 1) * sizeof *dst->pts);
    dst->sp = malloc((src->nsp ? src->nsp : 1) * sizeof *dst->sp);
    if (!dst->pts || !dst->sp) {
        free(dst->pts);
        free(dst->sp);
        dst->pts = NULL;
        dst->sp = NULL;
        dst->npts = dst->nsp = 0;
        return -1;
    }
    if (src->npts) /* a branch without special points has no array: memcpy wants one */
        memcpy(dst->pts, src->pts, src->npts * sizeof *dst->pts);
    if (src->nsp)
        memcpy(dst->sp, src->sp, src->nsp * sizeof *dst->sp);
    dst->cap = src->npts;
    dst->spcap = src->nsp;
    if (dst->parent >= 0)
        dst->parent += off;
    if (dst->mirror_of >= 0)
        dst->mirror_of += off;
    for (size_t i = 0; i < dst->nsp; i++)
        if (dst->sp[i].branch >= 0)
            dst->sp[i].branch += off;
    return 0;
}

/* The half's branches in shown: the running result's, copied (the other half's kept). */
static void publish(tui_cont *w, const cont_result *r)
{
    int off = w->h.half == 0 ? 0 : w->nup;
    size_t keep = (size_t)off, n = keep + r->nbr;
    cont_branch *nb = calloc(n ? n : 1, sizeof *nb);
    if (!nb)
        return;
    size_t ok = 0;
    for (size_t k = 0; k < r->nbr; k++)
        if (copy_branch(&nb[keep + ok], &r->br[k], off) == 0)
            ok++;
    pthread_mutex_lock(&w->h.mx);
    if (keep) /* the first half's branches (none yet in the first half) */
        memcpy(nb, w->shown.br, keep * sizeof *nb);
    free_branches(w->shown.br + keep, w->shown.nbr - keep);
    free(w->shown.br);
    w->shown.br = nb;
    w->shown.nbr = keep + ok;
    w->shown.passes = r->passes;
    if (w->h.half == 0)
        w->nup = (int)w->shown.nbr;
    pthread_mutex_unlock(&w->h.mx);
}

static int progress(void *user, const cont_result *r, size_t branch)
{
    (void)branch;
    tui_cont *w = user;
    publish(w, r);
    return atomic_load(&w->h.job.cancel);
}

/* One half: the branch from v0 to `to`, published as it grows. */
static int cont_half(void *user, double to)
{
    tui_cont *w = user;
    cont_config c = w->cfg;
    c.from = w->h.v0;
    c.to = to;
    cont_result r;
    int st = cont_run(&w->base, &c, w->y0, &r);
    if (st == CAP_OK)
        publish(w, &r);
    cont_result_free(&r);
    return st;
}

int tui_cont_start(tui_cont *w, const capsule_params *base, int param, double lo, double hi,
                   const double y0[4], int period, const sim_options *opt)
{
    memset(w, 0, sizeof *w);
    if (!(hi > lo) || param < 0)
        return -1;
    w->base = *base;
    w->param = param;
    w->h.v0 = params_get(base, param);
    w->h.lo = lo;
    w->h.hi = hi;
    w->period = period > 0 ? period : 1;
    memcpy(w->y0, y0, sizeof w->y0);
    cont_config_default(&w->cfg);
    w->cfg.param = param;
    w->cfg.period = w->period;
    w->cfg.opt = *opt;
    w->cfg.opt.variational = 0;
    w->cfg.progress = progress;
    w->cfg.user = w;
    w->h.run = cont_half;
    w->h.user = w;
    return tui_halves_launch(&w->h);
}

int tui_cont_free(tui_cont *w, double secs)
{
    if (tui_job_stop(&w->h.job, secs) != 0)
        return -1;
    cont_result_free(&w->shown);
    pthread_mutex_destroy(&w->h.mx);
    return 0;
}

int tui_cont_copy(tui_cont *w, cont_result *out)
{
    memset(out, 0, sizeof *out);
    pthread_mutex_lock(&w->h.mx);
    out->br = calloc(w->shown.nbr ? w->shown.nbr : 1, sizeof *out->br);
    int st = out->br ? CAP_OK : CAP_ENOMEM;
    for (size_t k = 0; st == CAP_OK && k < w->shown.nbr; k++) {
        if (copy_branch(&out->br[k], &w->shown.br[k], 0) != 0)
            st = CAP_ENOMEM;
        else
            out->nbr = k + 1;
    }
    out->passes = w->shown.passes;
    pthread_mutex_unlock(&w->h.mx);
    if (st != CAP_OK)
        cont_result_free(out);
    return st;
}

size_t tui_cont_points(const tui_cont *w)
{
    size_t n = 0;
    for (size_t k = 0; k < w->shown.nbr; k++)
        n += w->shown.br[k].npts;
    return n;
}
