/*
 * The explorer's curves job (tui_curve.h): two calls of curve_run from the same orbit, one
 * toward each end of P's range; the progress callback replaces the half's curves in `cv` by a
 * deep copy of the running result's, under the mutex, and returns the cancel flag (asked after
 * each point of the branch in P too). Its configuration is capsule continue --param2's
 * (app/cli/curve_cli.c), so the explorer's curves are the command line's.
 */
#include "tui_curve.h"
#include "curve_cli.h"
#include "status.h"
#include "tui_clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void free_curves(curve_curve *c, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        free(c[k].pts);
        free(c[k].sp);
    }
}

/* Deep copy of src into dst; 0 or -1. */
static int copy_curve(curve_curve *dst, const curve_curve *src)
{
    *dst = *src;
    dst->pts = malloc((src->npts ? src->npts : 1) * sizeof *dst->pts);
    dst->sp = malloc((src->nsp ? src->nsp : 1) * sizeof *dst->sp);
    if (!dst->pts || !dst->sp) {
        free(dst->pts);
        free(dst->sp);
        memset(dst, 0, sizeof *dst);
        return -1;
    }
    if (src->npts) /* (a curve without points or special points may hold no arrays) */
        memcpy(dst->pts, src->pts, src->npts * sizeof *dst->pts);
    if (src->nsp)
        memcpy(dst->sp, src->sp, src->nsp * sizeof *dst->sp);
    dst->cap = src->npts;
    dst->spcap = src->nsp;
    return 0;
}

static void publish(tui_curves *w, const curve_result *r)
{
    size_t keep = w->h.half == 0 ? 0 : (size_t)w->nup, n = keep + r->ncv, ok = 0;
    curve_curve *nc = calloc(n ? n : 1, sizeof *nc);
    if (!nc)
        return;
    for (size_t k = 0; k < r->ncv; k++)
        if (copy_curve(&nc[keep + ok], &r->cv[k]) == 0)
            ok++;
    pthread_mutex_lock(&w->h.mx);
    if (w->cv) { /* none before the first publish */
        memcpy(nc, w->cv, keep * sizeof *nc);
        free_curves(w->cv + keep, w->ncv - keep);
        free(w->cv);
    }
    w->cv = nc;
    w->ncv = keep + ok;
    if (w->h.half == 0)
        w->nup = (int)w->ncv;
    pthread_mutex_unlock(&w->h.mx);
}

static int progress(void *user, const curve_result *r)
{
    tui_curves *w = user;
    publish(w, r);
    return atomic_load(&w->h.job.cancel);
}

/* The branch in P, before the curves: asked after each of its points, so a stop is quick. */
static int branch_progress(void *user, const cont_result *r, size_t branch)
{
    tui_curves *w = user;
    (void)r;
    (void)branch;
    return atomic_load(&w->h.job.cancel);
}

/* One half: the branch from v0 to `to` and the curves from its special points, published as
 * they grow. */
static int curves_half(void *user, double to)
{
    tui_curves *w = user;
    curve_config c = w->cfg;
    c.cont.from = w->h.v0;
    c.cont.to = to;
    curve_result r;
    int st = curve_run(&w->base, &c, w->y0, &r);
    if (st == CAP_OK)
        publish(w, &r);
    curve_result_free(&r);
    return st;
}

int tui_curves_config(const tui_opts *o, const capsule_params *p, int param, double hi, int period,
                      const tui_sweep_req *q, curve_config *c, char *msg, size_t len)
{
    const param_info *e2 = params_info((size_t)q->param);
    double w = params_get(p, q->param);
    if (!(w >= q->from && w <= q->to)) {
        snprintf(msg, len, "the branch is followed at %s = %g now: the range %g to %g must hold it",
                 e2->name, w, q->from, q->to);
        return -1;
    }
    cli_run cr;
    tui_opts_cli_run(o, p, param, params_get(p, param), hi, &cr);
    cont_cli_opts co = {.period = period};
    curve_cli_opts cc = {q->param, q->from, q->to, -1};
    int refused = curve_cli_work_text(&cr, &co, &cc, msg, len) != 0;
    curve_cli_config(&cr, &co, &cc, period, c);
    cli_run_free(&cr);
    return refused ? -1 : 0;
}

int tui_curves_start(tui_curves *w, const capsule_params *base, const curve_config *c, double lo,
                     double hi, const double y0[4])
{
    memset(w, 0, sizeof *w);
    if (!(hi > lo) || c->cont.param < 0 || c->param2 < 0)
        return -1;
    w->base = *base;
    w->cfg = *c;
    w->cfg.progress = progress;
    w->cfg.user = w;
    w->cfg.cont.progress = branch_progress;
    w->cfg.cont.user = w;
    w->h.v0 = params_get(base, c->cont.param);
    w->h.lo = lo;
    w->h.hi = hi;
    memcpy(w->y0, y0, sizeof w->y0);
    w->h.run = curves_half;
    w->h.user = w;
    return tui_halves_launch(&w->h);
}

int tui_curves_free(tui_curves *w, double secs)
{
    if (tui_job_stop(&w->h.job, secs) != 0)
        return -1;
    free_curves(w->cv, w->ncv);
    free(w->cv);
    w->cv = NULL;
    w->ncv = 0;
    pthread_mutex_destroy(&w->h.mx);
    return 0;
}
