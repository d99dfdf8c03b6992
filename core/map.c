/*
 * The map engine: nx * ny independent runs, each an item of the runner (runner.h). Each
 * point's numbers depend only on its own parameters, so the result is bit-identical whatever
 * the thread count or the backend. A point not finished keeps the layout's marks (status
 * CAP_CANCELLED, every value NAN). An item's bytes (a backend without shared memory) are its
 * map_point, plain data; unpack checks that it is the layout's point (x, y) and that its
 * status, period and attractor are in range before it stores it.
 */
#include "map.h"
#include "stability.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct job {
    const capsule_params *base;
    const map_config *c;
    map_result *r;
} job;

/* A point as laid out: its (x, y), not run. */
static void point_blank(map_point *pt)
{
    double x = pt->x, y = pt->y;
    memset(pt, 0, sizeof *pt);
    pt->x = x;
    pt->y = y;
    pt->s.status = CAP_CANCELLED;
    pt->s.avg_progression = pt->s.stick_fraction = pt->s.theta_min = pt->s.theta_max = NAN;
    pt->max_multiplier = pt->lyapunov_max = pt->s.residual = NAN;
}

/* Run one point at its (x, y) from the initial state, filling every result field of pt: the
 * one place a summary becomes a point, so a new column is one line here. */
static int item_run(void *user, size_t k, runner_ctx *x)
{
    const job *j = user;
    const map_config *c = j->c;
    map_point *pt = &j->r->pts[k];
    capsule_params p = *j->base;
    if (params_set(&p, c->x.param, pt->x) != CAP_OK ||
        params_set(&p, c->y.param, pt->y) != CAP_OK) {
        pt->s.status = CAP_EINVAL;
        return CAP_OK;
    }
    steady_summary s;
    int st = runner_steady(&p, &c->run, NULL, NULL, x, &s);
    analysis_brief(&s, &pt->s);
    if (st == CAP_OK)
        st = stability_point(&p, &c->run, &s, c->stability, c->attractors, runner_cancel_hook, x,
                             &pt->max_multiplier, &pt->lyapunov_max, &pt->attractor);
    analysis_summary_free(&s);
    if (st != CAP_OK)
        point_blank(pt);
    return st;
}

static size_t item_pack(void *user, size_t k, unsigned char *buf, size_t cap)
{
    const job *j = user;
    const map_point *pt = &j->r->pts[k];
    if (pt->s.status == CAP_CANCELLED)
        return 0;
    if (buf && cap >= sizeof *pt)
        memcpy(buf, pt, sizeof *pt);
    return sizeof *pt;
}

static int item_unpack(void *user, size_t k, const unsigned char *buf, size_t len)
{
    job *j = user;
    map_point got, *pt = &j->r->pts[k];
    if (len == 0)
        return CAP_OK;
    if (len != sizeof got)
        return CAP_EINVAL;
    memcpy(&got, buf, sizeof got);
    if (got.x != pt->x || got.y != pt->y || !analysis_brief_valid(&got.s) ||
        !attractor_brief_valid(&got.attractor))
        return CAP_EINVAL;
    *pt = got;
    return CAP_OK;
}

/* Lay out the grid (x, y of every point, nothing run). CAP_EINVAL / CAP_ENOMEM. */
static int layout(const map_config *c, map_result *out)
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
            point_blank(pt);
        }
    return CAP_OK;
}

uint64_t map_axis_hash(uint64_t h, const map_axis *a)
{
    h = runner_hash_int(h, a->param);
    h = runner_hash_int(h, a->n);
    h = runner_hash_double(h, a->from);
    return runner_hash_double(h, a->to);
}

int map_run(const capsule_params *base, const map_config *c, map_result *out, runner_progress cb,
            void *user)
{
    int st = layout(c, out);
    if (st != CAP_OK)
        return st;
    uint64_t h = runner_hash_text(RUNNER_HASH0, "map");
    h = runner_hash_params(h, base);
    h = runner_hash_run(h, &c->run);
    h = map_axis_hash(map_axis_hash(h, &c->x), &c->y);
    h = runner_hash_int(runner_hash_int(h, c->stability), c->attractors);
    job j = {base, c, out};
    runner_job rj = {.n = (size_t)out->nx * (size_t)out->ny,
                     .threads = c->threads,
                     .run = item_run,
                     .pack = item_pack,
                     .unpack = item_unpack,
                     .user = &j,
                     .kind = "map",
                     .config = h,
                     .progress = cb,
                     .progress_user = user};
    return runner_run(c->backend, &rj);
}

void map_result_free(map_result *r)
{
    free(r->pts);
    r->pts = NULL;
    r->nx = r->ny = 0;
}
