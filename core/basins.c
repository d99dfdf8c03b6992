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
    basins_slot *slots; /* one per run */
    int per;            /* runs per cell */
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

void basins_slot_run(const capsule_params *base, const basins_config *c, const basins_result *r,
                     size_t k, basins_slot *slot, int (*cancel)(void *), void *cancel_user)
{
    int per = r->starts > 0 ? r->starts : 1;
    const basins_cell *cell = &r->cells[k / (size_t)per];
    attractor_orbit *o = &slot->orbit;
    capsule_params p = *base;
    int st = params_set(&p, c->x.param, cell->x) == CAP_OK &&
             params_set(&p, c->y.param, cell->y) == CAP_OK;
    if (st && per > 1) {
        int n = c->starts, s = (int)(k % (size_t)per);
        st = params_set(&p, params_find("theta0"), sweep_value(c->box[0], c->box[1], n, s % n)) ==
                 CAP_OK &&
             params_set(&p, params_find("dtheta0"), sweep_value(c->box[2], c->box[3], n, s / n)) ==
                 CAP_OK;
    }
    slot->avg = NAN;
    if (!st) {
        memset(o, 0, sizeof *o);
        o->cls = ATTR_STOPPED;
        o->status = CAP_EINVAL;
    } else {
        steady_summary s;
        analysis_run(&p, &c->run, NULL, &s, NULL);
        attractor_config ac = c->attr;
        ac.cancel = cancel;
        ac.cancel_user = cancel_user;
        if (attractor_identify(&p, &ac, &s, o) != CAP_OK) {
            memset(o, 0, sizeof *o);
            o->cls = ATTR_STOPPED;
            o->status = CAP_CANCELLED;
        }
        slot->avg = s.avg_progression;
        analysis_summary_free(&s);
    }
}

static void run_one(job *j, size_t k)
{
    basins_slot_run(j->base, j->c, j->r, k, &j->slots[k], job_cancelled, j);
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
static int census_cell(const basins_config *c, basins_result *r, const basins_slot *slots, size_t k,
                       const attractor_orbit **ptr)
{
    basins_cell *cell = &r->cells[k];
    size_t per = (size_t)r->starts, first = k * per, n = per;
    for (size_t s = 0; s < n; s++)
        ptr[s] = &slots[first + s].orbit;
    attractor_catalogue cat;
    int st = attractor_catalogue_build(ptr, n, 1, c->attr.tol, &cat, NULL);
    if (st != CAP_OK)
        return st;
    cell->coexist = cat.n;
    size_t fwd = 0;
    cell->kinds[0] = '\0';
    for (int e = 0; e < cat.n; e++) {
        fwd += cat.e[e].orbit.direction > 0 ? cat.e[e].count : 0;
        size_t at = strlen(cell->kinds);
        snprintf(cell->kinds + at, sizeof cell->kinds - at, "%s%s", e ? " " : "", cat.e[e].id);
    }
    cell->forward = (double)fwd / (double)n;
    cell->noperiod = (double)(cat.noperiod + cat.chaotic) / (double)n;
    cell->stopped = (double)cat.stopped / (double)n;
    const attractor_orbit *o = &slots[first].orbit;
    cell->status = o->status;
    cell->cls = cat.n > 0 ? ATTR_PERIODIC : o->cls;
    cell->period = cat.n > 0 ? cat.e[0].orbit.period : 0;
    cell->avg_progression = slots[first].avg;
    cell->lyapunov = o->lyapunov;
    attractor_catalogue_free(&cat);
    return CAP_OK;
}

int basins_layout(const basins_config *c, basins_result *out, basins_slot **slots, size_t *total)
{
    memset(out, 0, sizeof *out);
    *slots = NULL;
    *total = 0;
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
    out->cells = calloc(cells, sizeof *out->cells);
    *slots = calloc(cells * (size_t)per, sizeof **slots);
    if (!out->cells || !*slots) {
        free(*slots);
        *slots = NULL;
        basins_result_free(out);
        return CAP_ENOMEM;
    }
    *total = cells * (size_t)per;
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
    return CAP_OK;
}

int basins_finish(const basins_config *c, basins_result *out, const basins_slot *slots)
{
    int census = c->starts >= 2;
    size_t cells = (size_t)out->nx * (size_t)out->ny, total = cells * (size_t)out->starts;
    const attractor_orbit **ptr = malloc((total ? total : 1) * sizeof *ptr);
    int *index = malloc((total ? total : 1) * sizeof *index);
    int st = ptr && index ? CAP_OK : CAP_ENOMEM;
    for (size_t k = 0; st == CAP_OK && k < total; k++)
        ptr[k] = &slots[k].orbit;
    if (st == CAP_OK)
        st = attractor_catalogue_build(ptr, total, !census && basins_by_state(c), c->attr.tol,
                                       &out->cat, index);
    for (size_t k = 0; st == CAP_OK && k < cells; k++) {
        basins_cell *cell = &out->cells[k];
        if (census) {
            st = census_cell(c, out, slots, k, ptr);
            continue;
        }
        const attractor_orbit *o = &slots[k].orbit;
        cell->entry = index[k];
        cell->status = o->status;
        cell->cls = o->cls;
        cell->period = o->cls == ATTR_PERIODIC ? o->period : 0;
        cell->lyapunov = o->lyapunov;
        cell->avg_progression = slots[k].avg;
        cell->coexist = index[k] >= 0;
        snprintf(cell->kinds, sizeof cell->kinds, "%s",
                 index[k] >= 0 ? out->cat.e[index[k]].id : "");
        cell->forward = o->cls == ATTR_PERIODIC && o->direction > 0;
        cell->noperiod = o->cls == ATTR_NOPERIOD || o->cls == ATTR_CHAOTIC;
        cell->stopped = o->cls == ATTR_STOPPED;
    }
    free(ptr);
    free(index);
    return st;
}

int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               map_progress cb, void *user)
{
    basins_slot *slots;
    size_t total;
    int st = basins_layout(c, out, &slots, &total);
    if (st != CAP_OK)
        return st;
    job j = {.base = base,
             .c = c,
             .r = out,
             .slots = slots,
             .per = out->starts,
             .cb = cb,
             .user = user,
             .total = total};
    if (mtx_init(&j.lock, mtx_plain) != thrd_success) {
        free(slots);
        basins_result_free(out);
        return CAP_ENOMEM;
    }
    atomic_init(&j.next, 0);
    atomic_init(&j.cancel, 0);
    int nt = c->threads;
    if ((size_t)nt > total)
        nt = (int)total;
    pool_run(nt, worker, &j);
    mtx_destroy(&j.lock);
    st = atomic_load(&j.cancel) ? CAP_CANCELLED : CAP_OK;
    if (st == CAP_OK)
        st = basins_finish(c, out, slots);
    free(slots);
    return st;
}

void basins_result_free(basins_result *r)
{
    free(r->cells);
    attractor_catalogue_free(&r->cat);
    memset(r, 0, sizeof *r);
}
