/*
 * The basins engine (basins.h). The runs are numbered cell by cell (one per cell, or the
 * census's starts x starts); worker threads (pool.h) take the next run from an atomic counter,
 * set the cell's two values on the parameters (an initial-state value is a parameter too) and,
 * in the census, the start's theta0 and dtheta0, run to the steady state and identify the
 * attractor into the run's own slot. When every run is done, the catalogues are built from the
 * slots in run order, so they do not depend on which thread ran which run: the grid's (by state
 * or by kind), and in the census one per cell, by state, whose size is the cell's count.
 */
#include "basins.h"
#include "pool.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

typedef struct job {
    const capsule_params *base;
    const basins_config *c;
    basins_result *r;
    attractor_orbit *orbits; /* one per run */
    double *avg;             /* each run's average progression */
    int per;                 /* runs per cell */
    map_progress cb;
    void *user;
    atomic_size_t next;
    atomic_int cancel;
    size_t done, total;
    mtx_t lock;
} job;

void basins_config_default(basins_config *c)
{
    memset(c, 0, sizeof *c);
    c->threads = 1;
    analysis_config_default(&c->run);
    c->run.samples = 0;
    attractor_config_default(&c->attr);
    c->box[0] = -M_PI;
    c->box[1] = M_PI;
    c->box[2] = -3.0;
    c->box[3] = 3.0;
}

int basins_by_state(const basins_config *c)
{
    const param_info *x = params_info((size_t)c->x.param), *y = params_info((size_t)c->y.param);
    return x && y && x->kind == PK_INITIAL && y->kind == PK_INITIAL;
}

static int job_cancelled(void *user)
{
    return atomic_load(&((job *)user)->cancel);
}

static void run_one(job *j, size_t k)
{
    const basins_cell *cell = &j->r->cells[k / (size_t)j->per];
    attractor_orbit *o = &j->orbits[k];
    capsule_params p = *j->base;
    int st = params_set(&p, j->c->x.param, cell->x) == CAP_OK &&
             params_set(&p, j->c->y.param, cell->y) == CAP_OK;
    if (st && j->per > 1) {
        int n = j->c->starts, s = (int)(k % (size_t)j->per);
        st = params_set(&p, params_find("theta0"),
                        sweep_value(j->c->box[0], j->c->box[1], n, s % n)) == CAP_OK &&
             params_set(&p, params_find("dtheta0"),
                        sweep_value(j->c->box[2], j->c->box[3], n, s / n)) == CAP_OK;
    }
    j->avg[k] = NAN;
    if (!st) {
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
        j->avg[k] = s.avg_progression;
        analysis_summary_free(&s);
    }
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
        run_one(j, k);
    }
    return 0;
}

/* A cell of the census: its own catalogue of its starts, by state. */
static int census_cell(const job *j, size_t c, const attractor_orbit **ptr)
{
    basins_cell *cell = &j->r->cells[c];
    size_t first = c * (size_t)j->per, n = (size_t)j->per;
    for (size_t s = 0; s < n; s++)
        ptr[s] = &j->orbits[first + s];
    attractor_catalogue cat;
    int st = attractor_catalogue_build(ptr, n, 1, j->c->attr.tol, &cat, NULL);
    if (st != CAP_OK)
        return st;
    cell->coexist = cat.n;
    size_t fwd = 0;
    cell->kinds[0] = '\0';
    for (int k = 0; k < cat.n; k++) {
        fwd += cat.e[k].orbit.direction > 0 ? cat.e[k].count : 0;
        size_t at = strlen(cell->kinds);
        snprintf(cell->kinds + at, sizeof cell->kinds - at, "%s%s", k ? " " : "", cat.e[k].id);
    }
    cell->forward = (double)fwd / (double)n;
    cell->noperiod = (double)(cat.noperiod + cat.chaotic) / (double)n;
    cell->stopped = (double)cat.stopped / (double)n;
    const attractor_orbit *o = &j->orbits[first];
    cell->status = o->status;
    cell->cls = cat.n > 0 ? ATTR_PERIODIC : o->cls;
    cell->period = cat.n > 0 ? cat.e[0].orbit.period : 0;
    cell->avg_progression = j->avg[first];
    cell->lyapunov = o->lyapunov;
    attractor_catalogue_free(&cat);
    return CAP_OK;
}

int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               map_progress cb, void *user)
{
    memset(out, 0, sizeof *out);
    int census = c->starts >= 2;
    int kth = params_find("theta0"), kdth = params_find("dtheta0");
    if (c->x.n < 1 || c->y.n < 1 || c->threads < 1 || !params_info((size_t)c->x.param) ||
        !params_info((size_t)c->y.param) || c->x.param == c->y.param || !isfinite(c->x.from) ||
        !isfinite(c->x.to) || !isfinite(c->y.from) || !isfinite(c->y.to) || c->starts > 100 ||
        (census &&
         (c->x.param == kth || c->x.param == kdth || c->y.param == kth || c->y.param == kdth)))
        return CAP_EINVAL;
    size_t cells = (size_t)c->x.n * (size_t)c->y.n;
    int per = census ? c->starts * c->starts : 1;
    size_t total = cells * (size_t)per;
    out->cells = calloc(cells, sizeof *out->cells);
    attractor_orbit *orbits = calloc(total, sizeof *orbits);
    double *avg = calloc(total, sizeof *avg);
    const attractor_orbit **ptr = malloc(total * sizeof *ptr);
    int *index = malloc(total * sizeof *index);
    job j = {.base = base,
             .c = c,
             .r = out,
             .orbits = orbits,
             .avg = avg,
             .per = per,
             .cb = cb,
             .user = user,
             .total = total};
    if (!out->cells || !orbits || !avg || !ptr || !index ||
        mtx_init(&j.lock, mtx_plain) != thrd_success) {
        free(orbits);
        free(avg);
        free(ptr);
        free(index);
        basins_result_free(out);
        return CAP_ENOMEM;
    }
    out->nx = c->x.n;
    out->ny = c->y.n;
    out->starts = per;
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
        st = attractor_catalogue_build(ptr, total, !census && basins_by_state(c), c->attr.tol,
                                       &out->cat, index);
    }
    for (size_t k = 0; st == CAP_OK && k < cells; k++) {
        basins_cell *cell = &out->cells[k];
        if (census) {
            st = census_cell(&j, k, ptr);
            continue;
        }
        const attractor_orbit *o = &orbits[k];
        cell->entry = index[k];
        cell->status = o->status;
        cell->cls = o->cls;
        cell->period = o->cls == ATTR_PERIODIC ? o->period : 0;
        cell->lyapunov = o->lyapunov;
        cell->avg_progression = avg[k];
        cell->coexist = index[k] >= 0;
        snprintf(cell->kinds, sizeof cell->kinds, "%s",
                 index[k] >= 0 ? out->cat.e[index[k]].id : "");
        cell->forward = o->cls == ATTR_PERIODIC && o->direction > 0;
        cell->noperiod = o->cls == ATTR_NOPERIOD || o->cls == ATTR_CHAOTIC;
        cell->stopped = o->cls == ATTR_STOPPED;
    }
    free(orbits);
    free(avg);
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
