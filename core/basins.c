/*
 * The basins engine (basins.h). Worker threads (pool.h) take the next cell from an atomic
 * counter; a cell sets its two values on the parameters (an initial-state value is a parameter
 * too), runs to its steady state and identifies its attractor into its own slot. When every
 * cell is done, the catalogue is built from the slots in cell order, so it does not depend on
 * which thread ran which cell.
 */
#include "basins.h"
#include "pool.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

typedef struct job {
    const capsule_params *base;
    const basins_config *c;
    basins_result *r;
    attractor_orbit *orbits;
    map_progress cb;
    void *user;
    atomic_size_t next;
    atomic_int cancel;
    size_t done, total;
    mtx_t lock;
} job;

int basins_by_state(const basins_config *c)
{
    const param_info *x = params_info((size_t)c->x.param), *y = params_info((size_t)c->y.param);
    return x && y && x->kind == PK_INITIAL && y->kind == PK_INITIAL;
}

static int job_cancelled(void *user)
{
    return atomic_load(&((job *)user)->cancel);
}

static void run_cell(job *j, size_t k)
{
    basins_cell *cell = &j->r->cells[k];
    attractor_orbit *o = &j->orbits[k];
    capsule_params p = *j->base;
    if (params_set(&p, j->c->x.param, cell->x) != CAP_OK ||
        params_set(&p, j->c->y.param, cell->y) != CAP_OK) {
        memset(o, 0, sizeof *o);
        o->cls = ATTR_STOPPED;
        o->status = CAP_EINVAL;
    } else {
        steady_summary s;
        analysis_run(&p, &j->c->run, NULL, &s, NULL);
        attractor_config ac = j->c->attr;
        ac.cancel = job_cancelled;
        ac.cancel_user = j;
        if (attractor_identify(&p, &ac, &s, o) != CAP_OK) {
            memset(o, 0, sizeof *o);
            o->cls = ATTR_STOPPED;
            o->status = CAP_CANCELLED;
        }
        cell->avg_progression = s.avg_progression;
        analysis_summary_free(&s);
    }
    cell->status = o->status;
    cell->cls = o->cls;
    cell->period = o->cls == ATTR_PERIODIC ? o->period : 0;
    cell->lyapunov = o->lyapunov;
    mtx_lock(&j->lock);
    j->done++;
    if (j->cb && j->cb(j->user, j->done, j->total))
        atomic_store(&j->cancel, 1);
    mtx_unlock(&j->lock);
}

static int worker(void *arg)
{
    job *j = arg;
    while (!atomic_load(&j->cancel)) {
        size_t k = atomic_fetch_add(&j->next, 1);
        if (k >= j->total)
            break;
        run_cell(j, k);
    }
    return 0;
}

int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               map_progress cb, void *user)
{
    memset(out, 0, sizeof *out);
    if (c->x.n < 1 || c->y.n < 1 || c->threads < 1 || !params_info((size_t)c->x.param) ||
        !params_info((size_t)c->y.param) || c->x.param == c->y.param || !isfinite(c->x.from) ||
        !isfinite(c->x.to) || !isfinite(c->y.from) || !isfinite(c->y.to))
        return CAP_EINVAL;
    size_t total = (size_t)c->x.n * (size_t)c->y.n;
    out->cells = calloc(total, sizeof *out->cells);
    attractor_orbit *orbits = calloc(total, sizeof *orbits);
    const attractor_orbit **ptr = malloc(total * sizeof *ptr);
    int *index = malloc(total * sizeof *index);
    job j = {
        .base = base, .c = c, .r = out, .orbits = orbits, .cb = cb, .user = user, .total = total};
    if (!out->cells || !orbits || !ptr || !index || mtx_init(&j.lock, mtx_plain) != thrd_success) {
        free(orbits);
        free(ptr);
        free(index);
        basins_result_free(out);
        return CAP_ENOMEM;
    }
    out->nx = c->x.n;
    out->ny = c->y.n;
    for (int jy = 0; jy < c->y.n; jy++)
        for (int ix = 0; ix < c->x.n; ix++) {
            basins_cell *cell = &out->cells[(size_t)jy * c->x.n + ix];
            cell->x = sweep_value(c->x.from, c->x.to, c->x.n, ix);
            cell->y = sweep_value(c->y.from, c->y.to, c->y.n, jy);
            cell->entry = -1;
            cell->cls = ATTR_STOPPED;
            cell->status = CAP_CANCELLED;
            cell->avg_progression = cell->lyapunov = NAN;
        }
    atomic_init(&j.next, 0);
    atomic_init(&j.cancel, 0);
    int nt = c->threads;
    if ((size_t)nt > total)
        nt = (int)total;
    pool_run(nt, worker, &j);
    mtx_destroy(&j.lock);
    int st = atomic_load(&j.cancel) ? CAP_CANCELLED : CAP_OK;
    if (st == CAP_OK) {
        for (size_t k = 0; k < total; k++)
            ptr[k] = &orbits[k];
        st = attractor_catalogue_build(ptr, total, basins_by_state(c), c->attr.tol, &out->cat,
                                       index);
        for (size_t k = 0; st == CAP_OK && k < total; k++)
            out->cells[k].entry = index[k];
    }
    free(orbits);
    free(ptr);
    free(index);
    return st;
}

void basins_result_free(basins_result *r)
{
    free(r->cells);
    attractor_catalogue_free(&r->cat);
    memset(r, 0, sizeof *r);
}
