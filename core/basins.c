/*
 * The basins engine (basins.h): a layout, an item function and a finish over the runner
 * (runner.h). The runs are numbered cell by cell (one per cell, or the census's starts x
 * starts) and each is an item: it sets the cell's two values on the parameters (an
 * initial-state value is a parameter too) and, in the census, the start's theta0 and dtheta0,
 * runs to the steady state and identifies the attractor into the run's own slot. When the
 * runs are done, the catalogues are built from the slots in run order, so they do not depend on
 * which thread or process ran which run: the grid's (by state or by kind), and in the census
 * one per cell, by state, whose size is the cell's count. A stopped grid is finished over the
 * runs done: a cell (a census cell: all its starts) not done keeps status CAP_CANCELLED.
 *
 * An item's bytes (a backend without shared memory) are its slot, plain data, when its run
 * is done; unpack checks every count, class and text in it before it stores it.
 */
#include "basins.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What one run of the grid reached: its attractor and its own average progression. */
typedef struct slot {
    attractor_orbit orbit;
    double avg;
    int done;
} slot;

typedef struct job {
    const capsule_params *base;
    const basins_config *c;
    basins_result *r;
    slot *slots; /* one per run */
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

static int item_run(void *user, size_t k, runner_ctx *x)
{
    job *j = user;
    const basins_config *c = j->c;
    slot *sl = &j->slots[k];
    int per = j->r->starts > 0 ? j->r->starts : 1;
    const basins_cell *cell = &j->r->cells[k / (size_t)per];
    attractor_orbit *o = &sl->orbit;
    capsule_params p = *j->base;
    int ok = params_set(&p, c->x.param, cell->x) == CAP_OK &&
             params_set(&p, c->y.param, cell->y) == CAP_OK;
    if (ok && per > 1) {
        int n = c->starts, s = (int)(k % (size_t)per);
        ok = params_set(&p, params_find("theta0"), sweep_value(c->box[0], c->box[1], n, s % n)) ==
                 CAP_OK &&
             params_set(&p, params_find("dtheta0"), sweep_value(c->box[2], c->box[3], n, s / n)) ==
                 CAP_OK;
    }
    sl->avg = NAN;
    if (!ok) {
        memset(o, 0, sizeof *o);
        o->cls = ATTR_STOPPED;
        o->status = CAP_EINVAL;
        sl->done = 1;
        return CAP_OK;
    }
    steady_summary s;
    attractor_config ac = c->attr;
    ac.cancel = runner_cancel_hook;
    ac.cancel_user = x;
    int st = runner_steady(&p, &c->run, NULL, NULL, x, &s);
    if (st == CAP_OK)
        st = attractor_identify(&p, &ac, &s, o);
    sl->avg = s.avg_progression;
    analysis_summary_free(&s);
    if (st != CAP_OK) {
        memset(sl, 0, sizeof *sl);
        return CAP_CANCELLED;
    }
    sl->done = 1;
    return CAP_OK;
}

static size_t item_pack(void *user, size_t k, unsigned char *buf, size_t cap)
{
    const job *j = user;
    const slot *sl = &j->slots[k];
    if (!sl->done)
        return 0;
    if (buf && cap >= sizeof *sl)
        memcpy(buf, sl, sizeof *sl);
    return sizeof *sl;
}

/* An orbit from another process: every class, count and text in range. */
static int orbit_valid(const attractor_orbit *o)
{
    return o->cls >= ATTR_PERIODIC && o->cls <= ATTR_STOPPED && o->status >= 0 &&
           o->status <= CAP_EREMOTE && o->status != CAP_CANCELLED && o->newton >= 0 &&
           o->newton <= CAP_EREMOTE && o->period >= 0 && o->period <= ATTRACTOR_MAX_PERIOD &&
           (o->cls != ATTR_PERIODIC || o->period >= 1) && o->direction >= -1 && o->direction <= 1 &&
           (o->symmetric == 0 || o->symmetric == 1) && (o->has_mirror == 0 || o->has_mirror == 1) &&
           (o->stable == 0 || o->stable == 1) && memchr(o->sequence, '\0', sizeof o->sequence);
}

static int item_unpack(void *user, size_t k, const unsigned char *buf, size_t len)
{
    job *j = user;
    slot got;
    if (len == 0)
        return CAP_OK;
    if (len != sizeof got)
        return CAP_EINVAL;
    memcpy(&got, buf, sizeof got);
    if (got.done != 1 || !orbit_valid(&got.orbit))
        return CAP_EINVAL;
    j->slots[k] = got;
    return CAP_OK;
}

/* A cell of the census: its own catalogue of its starts, by state (when they are all done). */
static int census_cell(const basins_config *c, basins_result *r, const slot *slots, size_t k,
                       const attractor_orbit **ptr)
{
    basins_cell *cell = &r->cells[k];
    size_t per = (size_t)r->starts, first = k * per, n = per;
    for (size_t s = 0; s < n; s++) {
        if (!slots[first + s].done)
            return CAP_OK;
        ptr[s] = &slots[first + s].orbit;
    }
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

/* Lay out the cells and the slots of their runs (nothing run). CAP_EINVAL / CAP_ENOMEM. */
static int layout(const basins_config *c, basins_result *out, slot **slots, size_t *total)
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
            cell->forward = cell->noperiod = cell->stopped = NAN;
        }
    return CAP_OK;
}

/* The catalogue and the cells from the slots done, in run order. */
static int finish(const basins_config *c, basins_result *out, const slot *slots)
{
    int census = c->starts >= 2;
    size_t cells = (size_t)out->nx * (size_t)out->ny, total = cells * (size_t)out->starts;
    const attractor_orbit **ptr = malloc((total ? total : 1) * sizeof *ptr);
    int *index = malloc((total ? total : 1) * sizeof *index);
    int st = ptr && index ? CAP_OK : CAP_ENOMEM;
    for (size_t k = 0; st == CAP_OK && k < total; k++)
        ptr[k] = slots[k].done ? &slots[k].orbit : NULL;
    if (st == CAP_OK)
        st = attractor_catalogue_build(ptr, total, !census && basins_by_state(c), c->attr.tol,
                                       &out->cat, index);
    for (size_t k = 0; st == CAP_OK && k < cells; k++) {
        basins_cell *cell = &out->cells[k];
        if (census) {
            st = census_cell(c, out, slots, k, ptr);
            continue;
        }
        if (!slots[k].done)
            continue;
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

/* Everything the runs depend on, for the backend's agreement between processes. */
static uint64_t config_hash(const capsule_params *base, const basins_config *c)
{
    uint64_t h = runner_hash_text(RUNNER_HASH0, "basins");
    h = runner_hash_params(h, base);
    h = runner_hash_run(h, &c->run);
    h = map_axis_hash(map_axis_hash(h, &c->x), &c->y);
    h = runner_hash_double(h, c->attr.tol);
    h = runner_hash_int(h, c->attr.chaos_periods);
    run_config ro = c->run;
    ro.opt = c->attr.opt;
    h = runner_hash_run(h, &ro);
    h = runner_hash_int(h, c->starts);
    for (int k = 0; k < 4; k++)
        h = runner_hash_double(h, c->box[k]);
    return h;
}

int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               runner_progress cb, void *user)
{
    slot *slots;
    size_t total;
    int st = layout(c, out, &slots, &total);
    if (st != CAP_OK)
        return st;
    job j = {base, c, out, slots};
    runner_job rj = {.n = total,
                     .threads = c->threads,
                     .run = item_run,
                     .pack = item_pack,
                     .unpack = item_unpack,
                     .user = &j,
                     .kind = "basins",
                     .config = config_hash(base, c),
                     .progress = cb,
                     .progress_user = user};
    st = runner_run(c->backend, &rj);
    /* the catalogue where the runs are: here, unless they were gathered elsewhere */
    if ((st == CAP_OK || st == CAP_CANCELLED) && !rj.elsewhere) {
        int fst = finish(c, out, slots);
        if (fst != CAP_OK)
            st = fst;
    }
    free(slots);
    return st;
}

void basins_result_free(basins_result *r)
{
    free(r->cells);
    attractor_catalogue_free(&r->cat);
    memset(r, 0, sizeof *r);
}
