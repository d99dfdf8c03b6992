/*
 * The sweep engine. Points are laid out in one array (upward pass, then downward pass). In
 * fresh mode every point is an independent run and worker threads take the next undone index
 * from an atomic counter; in follow mode each pass is one chain run in order, and the two
 * passes run on two threads. Each point's numbers depend only on its own inputs, so the
 * result is bit-identical whatever the thread count. C11 threads keep core free of POSIX.
 */
#include "sweep.h"
#include "pool.h"
#include "stability.h"
#include "status.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

double sweep_value(double from, double to, int steps, int i)
{
    if (steps <= 1 || i <= 0)
        return from;
    if (i >= steps - 1)
        return to;
    return from + (to - from) * ((double)i / (double)(steps - 1));
}

typedef struct job {
    const capsule_params *base;
    const sweep_config *c;
    sweep_result *r;
    sweep_progress cb;
    void *user;
    atomic_size_t next;
    atomic_int cancel;
    size_t done;
    mtx_t lock;
    int status;
} job;

void sweep_point_run(const capsule_params *base, const sweep_config *c, sweep_point *pt,
                     const double *y0)
{
    sweep_point_run_hint(base, c, pt, y0, NULL);
}

void sweep_point_run_hint(const capsule_params *base, const sweep_config *c, sweep_point *pt,
                          const double *y0, const analysis_hint *hint)
{
    capsule_params p = *base;
    steady_summary s;
    pt->max_multiplier = pt->lyapunov_max = NAN;
    if (params_set(&p, c->param, pt->value) != CAP_OK) {
        pt->status = CAP_EINVAL;
    } else {
        analysis_run_hint(&p, &c->run, y0, hint, &s, NULL);
        pt->status = s.status;
        pt->status_tau = s.status_tau;
        pt->avg_progression = s.avg_progression;
        pt->theta_min = s.theta_min;
        pt->theta_max = s.theta_max;
        pt->stick_fraction = s.stick_fraction;
        pt->period = s.period;
        pt->npoincare = s.npoincare;
        pt->transient_used = s.transient_used;
        pt->cycle = s.cycle;
        pt->residual = s.residual;
        pt->evals = s.evals;
        memcpy(pt->final_state, s.final_state, sizeof pt->final_state);
        pt->theta_poincare = malloc((size_t)(s.npoincare > 0 ? s.npoincare : 1) * sizeof(double));
        if (pt->theta_poincare)
            for (int k = 0; k < s.npoincare; k++)
                pt->theta_poincare[k] = s.poincare[k][0];
        else
            pt->npoincare = 0;
        if (c->stability)
            stability_columns(&p, &c->run, &s, &pt->max_multiplier, &pt->lyapunov_max);
        if (c->attractors)
            attractor_brief_of(&p, &c->run.opt, &s, &pt->attractor);
        analysis_summary_free(&s);
    }
    pt->done = 1;
}

static void run_point(job *j, size_t i, const double *y0, const analysis_hint *hint)
{
    sweep_point_run_hint(j->base, j->c, &j->r->pts[i], y0, hint);
    mtx_lock(&j->lock);
    j->done++;
    if (j->cb && j->cb(j->user, j->r, i, j->done, j->r->n))
        atomic_store(&j->cancel, 1);
    mtx_unlock(&j->lock);
}

static int fresh_worker(void *arg)
{
    job *j = arg;
    for (;;) {
        if (atomic_load(&j->cancel))
            break;
        size_t i = atomic_fetch_add(&j->next, 1);
        if (i >= j->r->n)
            break;
        run_point(j, i, NULL, NULL);
    }
    return 0;
}

typedef struct chain {
    job *j;
    size_t first, count;
} chain;

/*
 * Follow mode's warm start (analysis_hint): the orbit of point k predicted from the points
 * before it, whose final states lie on their orbits when their runs converged. A 1-cycle's
 * point is the secant through the last two; a longer cycle's the last one's (the next run
 * starts there, so its point two cycles on has the same phase). NULL: no prediction.
 */
static const analysis_hint *follow_hint(const sweep_point *pts, size_t k, analysis_hint *h)
{
    const sweep_point *a = k >= 1 ? &pts[k - 1] : NULL, *b = k >= 2 ? &pts[k - 2] : NULL;
    if (!a || a->status != CAP_OK || a->cycle <= 0 || a->period <= 0)
        return NULL;
    h->period = a->period;
    memcpy(h->y, a->final_state, sizeof h->y);
    if (a->period == 1 && b && b->status == CAP_OK && b->cycle > 0 && b->period == 1 &&
        b->value != a->value) {
        double t = (pts[k].value - a->value) / (a->value - b->value);
        for (int i = 0; i < 4; i++)
            if (i != 2)
                h->y[i] += t * (a->final_state[i] - b->final_state[i]);
    }
    return h;
}

static int chain_worker(void *arg)
{
    chain *ch = arg;
    const double *prev = NULL;
    for (size_t k = 0; k < ch->count; k++) {
        if (atomic_load(&ch->j->cancel))
            break;
        size_t i = ch->first + k;
        analysis_hint h;
        run_point(ch->j, i, prev, prev ? follow_hint(ch->j->r->pts + ch->first, k, &h) : NULL);
        sweep_point *pt = &ch->j->r->pts[i];
        /* a failed run hands no state on: the next value starts fresh */
        prev = pt->status == CAP_OK ? pt->final_state : NULL;
    }
    return 0;
}

void sweep_chain_run(const capsule_params *base, const sweep_config *c, sweep_point *pts,
                     size_t count)
{
    const double *prev = NULL;
    for (size_t k = 0; k < count; k++) {
        analysis_hint h;
        sweep_point_run_hint(base, c, &pts[k], prev, prev ? follow_hint(pts, k, &h) : NULL);
        prev = pts[k].status == CAP_OK ? pts[k].final_state : NULL;
    }
}

size_t sweep_passes(const sweep_config *c, size_t first[2], size_t count[2])
{
    size_t n = (size_t)c->steps;
    first[0] = 0;
    count[0] = (c->direction & SWEEP_UP) ? n : 0;
    first[1] = count[0];
    count[1] = (c->direction & SWEEP_DOWN) ? n : 0;
    return (count[0] > 0) + (count[1] > 0);
}

int sweep_layout(const sweep_config *c, sweep_result *out)
{
    memset(out, 0, sizeof *out);
    if (c->steps < 1 || c->threads < 1 || c->direction < SWEEP_UP || c->direction > SWEEP_BOTH ||
        !params_info((size_t)c->param) || !isfinite(c->from) || !isfinite(c->to))
        return CAP_EINVAL;
    size_t n = (size_t)c->steps, total = n * (c->direction == SWEEP_BOTH ? 2 : 1);
    out->pts = calloc(total, sizeof *out->pts);
    if (!out->pts)
        return CAP_ENOMEM;
    out->n = total;
    size_t k = 0;
    if (c->direction & SWEEP_UP)
        for (size_t i = 0; i < n; i++, k++) {
            out->pts[k].value = sweep_value(c->from, c->to, c->steps, (int)i);
            out->pts[k].dir = 1;
            out->pts[k].max_multiplier = out->pts[k].lyapunov_max = NAN;
        }
    if (c->direction & SWEEP_DOWN)
        for (size_t i = 0; i < n; i++, k++) {
            out->pts[k].value = sweep_value(c->from, c->to, c->steps, (int)(n - 1 - i));
            out->pts[k].dir = -1;
            out->pts[k].max_multiplier = out->pts[k].lyapunov_max = NAN;
        }
    return CAP_OK;
}

int sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
              sweep_progress cb, void *user)
{
    int lst = sweep_layout(c, out);
    if (lst != CAP_OK)
        return lst;
    size_t n = (size_t)c->steps, total = out->n;
    job j = {.base = base, .c = c, .r = out, .cb = cb, .user = user};
    atomic_init(&j.next, 0);
    atomic_init(&j.cancel, 0);
    if (mtx_init(&j.lock, mtx_plain) != thrd_success)
        return CAP_ENOMEM;
    if (c->ic == SWEEP_FRESH) {
        int nt = c->threads;
        if ((size_t)nt > total)
            nt = (int)total;
        pool_run(nt, fresh_worker, &j);
    } else {
        chain up = {&j, 0, (c->direction & SWEEP_UP) ? n : 0};
        chain down = {&j, up.count, (c->direction & SWEEP_DOWN) ? n : 0};
        thrd_t t;
        int two = c->threads > 1 && up.count && down.count &&
                  thrd_create(&t, chain_worker, &down) == thrd_success;
        chain_worker(&up);
        if (two)
            thrd_join(t, NULL);
        else if (down.count)
            chain_worker(&down);
    }
    mtx_destroy(&j.lock);
    return atomic_load(&j.cancel) ? CAP_CANCELLED : CAP_OK;
}

void sweep_result_free(sweep_result *r)
{
    for (size_t i = 0; i < r->n; i++)
        free(r->pts[i].theta_poincare);
    free(r->pts);
    r->pts = NULL;
    r->n = 0;
}
