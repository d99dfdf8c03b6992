/*
 * The map engine: nx * ny independent runs. Worker threads (C11) take the next point index
 * from an atomic counter; each point's numbers depend only on its own parameters, so the
 * result is bit-identical whatever the thread count.
 */
#include "map.h"
#include "pool.h"
#include "stability.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

typedef struct job {
    const capsule_params *base;
    const map_config *c;
    map_result *r;
    map_progress cb;
    void *user;
    atomic_size_t next;
    atomic_int cancel;
    size_t done, total;
    mtx_t lock;
} job;

void map_point_run(const capsule_params *base, const map_config *c, map_point *pt)
{
    capsule_params p = *base;
    if (params_set(&p, c->x.param, pt->x) != CAP_OK ||
        params_set(&p, c->y.param, pt->y) != CAP_OK) {
        pt->status = CAP_EINVAL;
        return;
    }
    steady_summary s;
    analysis_run(&p, &c->run, NULL, &s, NULL);
    pt->status = s.status;
    pt->avg_progression = s.avg_progression;
    pt->stick_fraction = s.stick_fraction;
    pt->theta_min = s.theta_min;
    pt->theta_max = s.theta_max;
    pt->period = s.period;
    pt->evals = s.evals;
    pt->transient_used = s.transient_used;
    pt->cycle = s.cycle;
    pt->residual = s.residual;
    if (c->stability)
        stability_columns(&p, &c->run, &s, &pt->max_multiplier, &pt->lyapunov_max);
    if (c->attractors)
        attractor_brief_of(&p, &c->run.opt, &s, &pt->attractor);
    analysis_summary_free(&s);
}

static void run_point(job *j, size_t k)
{
    map_point_run(j->base, j->c, &j->r->pts[k]);
    if (j->cb) {
        mtx_lock(&j->lock);
        j->done++;
        if (j->cb(j->user, j->done, j->total))
            atomic_store(&j->cancel, 1);
        mtx_unlock(&j->lock);
    }
}

static int worker(void *arg)
{
    job *j = arg;
    while (!atomic_load(&j->cancel)) {
        size_t k = atomic_fetch_add(&j->next, 1);
        if (k >= j->total)
            break;
        run_point(j, k);
    }
    return 0;
}

int map_layout(const map_config *c, map_result *out)
{
    memset(out, 0, sizeof *out);
    if (c->x.n < 1 || c->y.n < 1 || c->threads < 1 || !params_info((size_t)c->x.param) ||
        !params_info((size_t)c->y.param) || !isfinite(c->x.from) || !isfinite(c->x.to) ||
        !isfinite(c->y.from) || !isfinite(c->y.to) ||
        !sweep_spacing_ok(c->x.from, c->x.to, c->x_spacing) ||
        !sweep_spacing_ok(c->y.from, c->y.to, c->y_spacing))
        return CAP_EINVAL;
    size_t total = (size_t)c->x.n * (size_t)c->y.n;
    out->pts = calloc(total, sizeof *out->pts);
    if (!out->pts)
        return CAP_ENOMEM;
    out->nx = c->x.n;
    out->ny = c->y.n;
    for (int jy = 0; jy < c->y.n; jy++)
        for (int ix = 0; ix < c->x.n; ix++) {
            map_point *pt = &out->pts[(size_t)jy * c->x.n + ix];
            pt->x = sweep_value_spaced(c->x.from, c->x.to, c->x.n, ix, c->x_spacing);
            pt->y = sweep_value_spaced(c->y.from, c->y.to, c->y.n, jy, c->y_spacing);
            pt->avg_progression = pt->max_multiplier = pt->lyapunov_max = NAN;
        }
    return CAP_OK;
}

int map_run(const capsule_params *base, const map_config *c, map_result *out, map_progress cb,
            void *user)
{
    int lst = map_layout(c, out);
    if (lst != CAP_OK)
        return lst;
    size_t total = (size_t)out->nx * (size_t)out->ny;
    job j = {.base = base, .c = c, .r = out, .cb = cb, .user = user, .total = total};
    atomic_init(&j.next, 0);
    atomic_init(&j.cancel, 0);
    if (mtx_init(&j.lock, mtx_plain) != thrd_success)
        return CAP_ENOMEM;
    int nt = c->threads;
    if ((size_t)nt > total)
        nt = (int)total;
    pool_run(nt, worker, &j);
    mtx_destroy(&j.lock);
    return atomic_load(&j.cancel) ? CAP_CANCELLED : CAP_OK;
}

void map_result_free(map_result *r)
{
    free(r->pts);
    r->pts = NULL;
    r->nx = r->ny = 0;
}
