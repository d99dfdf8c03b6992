/*
 * The sweep engine: a layout, an item function and the bytes of an item, over the runner
 * (runner.h). Points are laid out in one array (upward pass, then downward pass). In fresh
 * mode every point is an item; in follow mode every non-empty pass is one, a chain run in
 * order. Each point's numbers depend only on its own inputs (and in a chain on the point
 * before), so the result is bit-identical whatever the thread count or the backend.
 *
 * An item's bytes (for a backend without shared memory) are, for each of its finished points
 * in order, the point's struct with theta_poincare zeroed, then its npoincare thetas; unpack
 * checks that each point is the one the layout has there (value and direction), and every
 * count and name in it, before it stores anything.
 */
#include "sweep.h"
#include "stability.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double sweep_value(double from, double to, int steps, int i)
{
    if (steps <= 1 || i <= 0)
        return from;
    if (i >= steps - 1)
        return to;
    return from + (to - from) * ((double)i / (double)(steps - 1));
}

double sweep_value_spaced(double from, double to, int steps, int i, int spacing)
{
    if (spacing != SWEEP_LOG || steps <= 1 || i <= 0 || i >= steps - 1)
        return sweep_value(from, to, steps, i);
    return exp(sweep_value(log(from), log(to), steps, i));
}

int sweep_spacing_ok(double from, double to, int spacing)
{
    return spacing == SWEEP_LINEAR || (spacing == SWEEP_LOG && from > 0 && to > 0);
}

typedef struct job {
    const capsule_params *base;
    const sweep_config *c;
    sweep_result *r;
    int follow;
    size_t first[2], count[2]; /* follow mode: item k is the pass of count[k] points */
} job;

/* A point as laid out: its value and direction, nothing run. */
static void point_blank(sweep_point *pt)
{
    double value = pt->value;
    int dir = pt->dir;
    free(pt->theta_poincare);
    memset(pt, 0, sizeof *pt);
    pt->value = value;
    pt->dir = dir;
    pt->max_multiplier = pt->lyapunov_max = NAN;
}

/*
 * Run one point from the parameters' initial state or y0 (follow mode), filling every result
 * field of pt and done = 1: the one place a summary becomes a point, so a new column is one
 * line here. A run the context stops leaves the point blank (CAP_CANCELLED).
 */
static int point_run(const job *j, sweep_point *pt, const double *y0, const analysis_hint *hint,
                     runner_ctx *x)
{
    const sweep_config *c = j->c;
    capsule_params p = *j->base;
    pt->max_multiplier = pt->lyapunov_max = NAN;
    if (params_set(&p, c->param, pt->value) != CAP_OK) {
        pt->s.status = CAP_EINVAL;
        pt->done = 1;
        return CAP_OK;
    }
    steady_summary s;
    int st = runner_steady(&p, &c->run, y0, hint, x, &s);
    analysis_brief(&s, &pt->s);
    pt->status_tau = s.status_tau;
    pt->npoincare = s.npoincare;
    memcpy(pt->final_state, s.final_state, sizeof pt->final_state);
    pt->theta_poincare = malloc((size_t)(s.npoincare > 0 ? s.npoincare : 1) * sizeof(double));
    if (pt->theta_poincare)
        for (int k = 0; k < s.npoincare; k++)
            pt->theta_poincare[k] = s.poincare[k][0];
    else
        pt->npoincare = 0;
    if (st == CAP_OK)
        st = stability_point(&p, &c->run, &s, c->stability, c->attractors, runner_cancel_hook, x,
                             &pt->max_multiplier, &pt->lyapunov_max, &pt->attractor);
    analysis_summary_free(&s);
    if (st != CAP_OK) {
        point_blank(pt);
        return st;
    }
    pt->done = 1;
    return CAP_OK;
}

/*
 * Follow mode's warm start (analysis_hint): the orbit of point k predicted from the points
 * before it, whose final states lie on their orbits when their runs converged. A 1-cycle's
 * point is the secant through the last two; a longer cycle's the last one's (the next run
 * starts there, so its point two cycles on has the same phase). NULL: no prediction.
 */
static const analysis_hint *follow_hint(const sweep_point *pts, size_t k, analysis_hint *h)
{
    const sweep_point *a = k >= 1 ? &pts[k - 1] : NULL, *b = k >= 2 ? &pts[k - 2] : NULL;
    if (!a || a->s.status != CAP_OK || a->s.cycle <= 0 || a->s.period <= 0)
        return NULL;
    h->period = a->s.period;
    memcpy(h->y, a->final_state, sizeof h->y);
    if (a->s.period == 1 && b && b->s.status == CAP_OK && b->s.cycle > 0 && b->s.period == 1 &&
        b->value != a->value) {
        double t = (pts[k].value - a->value) / (a->value - b->value);
        for (int i = 0; i < 4; i++)
            if (i != 2)
                h->y[i] += t * (a->final_state[i] - b->final_state[i]);
    }
    return h;
}

static int item_run(void *user, size_t i, runner_ctx *x)
{
    job *j = user;
    if (!j->follow)
        return point_run(j, &j->r->pts[i], NULL, NULL, x);
    const double *prev = NULL;
    for (size_t k = 0; k < j->count[i]; k++) {
        size_t q = j->first[i] + k;
        sweep_point *pt = &j->r->pts[q];
        analysis_hint h;
        if (point_run(j, pt, prev, prev ? follow_hint(j->r->pts + j->first[i], k, &h) : NULL, x) !=
            CAP_OK)
            return CAP_CANCELLED;
        runner_point(x, q);
        /* a failed run hands no state on: the next value starts fresh */
        prev = pt->s.status == CAP_OK ? pt->final_state : NULL;
    }
    return CAP_OK;
}

/* The points of item i: first and count. */
static size_t item_points(const job *j, size_t i, size_t *first)
{
    *first = j->follow ? j->first[i] : i;
    return j->follow ? j->count[i] : 1;
}

static size_t item_pack(void *user, size_t i, unsigned char *buf, size_t cap)
{
    const job *j = user;
    size_t first, n = item_points(j, i, &first), at = 0;
    for (size_t k = 0; k < n; k++) {
        const sweep_point *pt = &j->r->pts[first + k];
        if (!pt->done)
            break;
        size_t th = (size_t)pt->npoincare * sizeof(double);
        if (buf && at + sizeof *pt + th <= cap) {
            sweep_point plain;
            memcpy(&plain, pt, sizeof plain);
            plain.theta_poincare = NULL;
            memcpy(buf + at, &plain, sizeof plain);
            if (th)
                memcpy(buf + at + sizeof plain, pt->theta_poincare, th);
        }
        at += sizeof *pt + th;
    }
    return at;
}

/* A point from another process: the layout's own, with counts and names in range. */
static int point_valid(const job *j, const sweep_point *got, const sweep_point *mine)
{
    return got->value == mine->value && got->dir == mine->dir && got->done == 1 &&
           got->npoincare >= 0 && got->npoincare <= j->c->run.periods &&
           analysis_brief_valid(&got->s) && attractor_brief_valid(&got->attractor);
}

static int item_unpack(void *user, size_t i, const unsigned char *buf, size_t len)
{
    job *j = user;
    size_t first, n = item_points(j, i, &first), at = 0, k = 0;
    /* check everything before storing anything */
    for (; at < len; k++) {
        sweep_point got;
        if (k >= n || len - at < sizeof got)
            return CAP_EINVAL;
        memcpy(&got, buf + at, sizeof got);
        if (!point_valid(j, &got, &j->r->pts[first + k]) ||
            (len - at - sizeof got) / sizeof(double) < (size_t)got.npoincare)
            return CAP_EINVAL;
        at += sizeof got + (size_t)got.npoincare * sizeof(double);
    }
    at = 0;
    for (size_t q = 0; q < k; q++) {
        sweep_point *pt = &j->r->pts[first + q];
        free(pt->theta_poincare);
        memcpy(pt, buf + at, sizeof *pt);
        at += sizeof *pt;
        double *th = malloc(sizeof *th * (size_t)(pt->npoincare > 0 ? pt->npoincare : 1));
        pt->theta_poincare = th;
        if (th)
            memcpy(th, buf + at, (size_t)pt->npoincare * sizeof *th);
        at += (size_t)pt->npoincare * sizeof *th;
        if (!th)
            pt->npoincare = 0;
    }
    return CAP_OK;
}

int sweep_layout(const sweep_config *c, sweep_result *out)
{
    memset(out, 0, sizeof *out);
    if (c->steps < 1 || c->threads < 1 || c->direction < SWEEP_UP || c->direction > SWEEP_BOTH ||
        !params_info((size_t)c->param) || !isfinite(c->from) || !isfinite(c->to) ||
        !sweep_spacing_ok(c->from, c->to, c->spacing))
        return CAP_EINVAL;
    size_t n = (size_t)c->steps, total = n * (c->direction == SWEEP_BOTH ? 2 : 1);
    out->pts = calloc(total, sizeof *out->pts);
    if (!out->pts)
        return CAP_ENOMEM;
    out->n = total;
    size_t k = 0;
    if (c->direction & SWEEP_UP)
        for (size_t i = 0; i < n; i++, k++) {
            out->pts[k].value = sweep_value_spaced(c->from, c->to, c->steps, (int)i, c->spacing);
            out->pts[k].dir = 1;
            point_blank(&out->pts[k]);
        }
    if (c->direction & SWEEP_DOWN)
        for (size_t i = 0; i < n; i++, k++) {
            out->pts[k].value =
                sweep_value_spaced(c->from, c->to, c->steps, (int)(n - 1 - i), c->spacing);
            out->pts[k].dir = -1;
            point_blank(&out->pts[k]);
        }
    return CAP_OK;
}

/* Everything the points depend on, for the backend's agreement between processes. */
static uint64_t config_hash(const capsule_params *base, const sweep_config *c)
{
    uint64_t h = runner_hash_text(RUNNER_HASH0, "sweep");
    h = runner_hash_params(h, base);
    h = runner_hash_run(h, &c->run);
    const long long ints[] = {c->param, c->steps, c->ic, c->direction, c->stability, c->attractors};
    for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++)
        h = runner_hash_int(h, ints[k]);
    h = runner_hash_double(h, c->from);
    return runner_hash_double(h, c->to);
}

int sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
              runner_progress cb, void *user)
{
    int st = sweep_layout(c, out);
    if (st != CAP_OK)
        return st;
    job j = {.base = base, .c = c, .r = out, .follow = c->ic == SWEEP_FOLLOW};
    size_t items = out->n;
    if (j.follow) {
        size_t n = (size_t)c->steps;
        items = 0;
        if (c->direction & SWEEP_UP) {
            j.first[items] = 0;
            j.count[items++] = n;
        }
        if (c->direction & SWEEP_DOWN) {
            j.first[items] = (c->direction & SWEEP_UP) ? n : 0;
            j.count[items++] = n;
        }
    }
    runner_job rj = {.n = items,
                     .points = j.follow ? out->n : 0,
                     .threads = c->threads,
                     .run = item_run,
                     .pack = item_pack,
                     .unpack = item_unpack,
                     .user = &j,
                     .kind = "sweep",
                     .config = config_hash(base, c),
                     .progress = cb,
                     .progress_user = user};
    return runner_run(c->backend, &rj);
}

void sweep_result_free(sweep_result *r)
{
    for (size_t i = 0; i < r->n; i++)
        free(r->pts[i].theta_poincare);
    free(r->pts);
    r->pts = NULL;
    r->n = 0;
}
