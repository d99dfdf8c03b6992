/*
 * One candidate of the design search (design.h): a steady-state run at its parameters, from
 * the initial state or from a point of a nearby candidate's orbit; its attractor (Newton's
 * method on the run's period, then a pass along the orbit that accounts its energy,
 * attractor.h); the built-in constraints and the caller's bounds; and on request the share of
 * a census of starts that reach it (basins.h), matched by orbit. The Pareto front of a set of
 * candidates, and the words for a verdict and a swing.
 */
#include "design.h"
#include "basins.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void design_config_default(design_config *c)
{
    memset(c, 0, sizeof *c);
    c->objective = DESIGN_SPEED;
    c->grid = 11;
    c->max_power = HUGE_VAL;
    c->theta_lo = -HUGE_VAL;
    c->theta_hi = HUGE_VAL;
    c->census = 5;
    c->box[0] = -M_PI;
    c->box[1] = M_PI;
    c->box[2] = -3;
    c->box[3] = 3;
    c->starts = 3;
    c->max_evals = 200;
    c->xtol = 1e-7;
    c->threads = 1;
    analysis_config_default(&c->run);
    c->run.converge = 1;
    c->run.from_cycle = 1;
    c->run.samples = 0;
    attractor_config_default(&c->attr);
}

static int params_at(const capsule_params *base, const design_config *c, const double *x,
                     capsule_params *q)
{
    *q = *base;
    for (int k = 0; k < c->nparams; k++)
        if (params_set(q, c->ax[k].param, x[k]) != CAP_OK)
            return CAP_EINVAL;
    return CAP_OK;
}

/* The run from y0 and its attractor into pt (no verdict yet). */
static int run_point(const capsule_params *q, const design_config *c, const double *y0,
                     design_point *pt)
{
    steady_summary s;
    analysis_run(q, &c->run, y0, &s, NULL);
    pt->status = s.status;
    pt->theta_min = s.theta_min;
    pt->theta_max = s.theta_max;
    int st =
        s.status == CAP_CANCELLED ? CAP_CANCELLED : attractor_identify(q, &c->attr, &s, &pt->orbit);
    analysis_summary_free(&s);
    const attractor_orbit *o = &pt->orbit;
    pt->speed = o->energy.valid ? o->energy.speed_m_s : NAN;
    if (o->cls == ATTR_PERIODIC) {
        pt->y[0] = o->pts[0][0];
        pt->y[1] = o->pts[0][1];
        pt->y[2] = 0.0;
        pt->y[3] = o->pts[0][2];
    }
    return st;
}

static int verdict_of(const design_point *pt)
{
    const attractor_orbit *o = &pt->orbit;
    if (pt->status != CAP_OK || o->cls == ATTR_STOPPED)
        return DESIGN_STOPPED;
    if (o->cls != ATTR_PERIODIC || !o->energy.valid)
        return DESIGN_NOT_PERIODIC;
    if (!(fabs(o->energy.balance_rel) <= DESIGN_BALANCE))
        return DESIGN_UNBALANCED;
    if (!o->stable)
        return DESIGN_UNSTABLE;
    if (o->symmetric || o->direction <= 0 || !(pt->speed > 0))
        return DESIGN_NOT_FORWARD;
    return DESIGN_OK;
}

int design_eval(const capsule_params *base, const design_config *c, const double *x,
                const double *y0, int with_share, design_point *pt)
{
    memset(pt, 0, sizeof *pt);
    memcpy(pt->x, x, (size_t)c->nparams * sizeof x[0]);
    pt->share = NAN;
    pt->speed = pt->theta_min = pt->theta_max = NAN;
    capsule_params q;
    if (params_at(base, c, x, &q) != CAP_OK)
        return CAP_EINVAL;
    int st = run_point(&q, c, y0, pt);
    if (st == CAP_CANCELLED)
        return st;
    const attractor_orbit *o = &pt->orbit;
    if (o->cls == ATTR_PERIODIC && o->direction < 0 && o->has_mirror && !o->symmetric) {
        /* the forward mirror image: a start on it stays on it */
        double ym[4] = {o->mirror[0], o->mirror[1], 0.0, o->mirror[2]};
        design_point m = *pt;
        if ((st = run_point(&q, c, ym, &m)) == CAP_CANCELLED)
            return st;
        if (m.orbit.cls == ATTR_PERIODIC && m.orbit.direction > 0) {
            *pt = m;
            pt->mirrored = 1;
        }
    }
    pt->verdict = pt->ok = verdict_of(pt);
    if (pt->ok == DESIGN_OK && !(pt->orbit.energy.power_W <= c->max_power))
        pt->ok = DESIGN_POWER;
    if (pt->ok == DESIGN_OK && !(pt->theta_min >= c->theta_lo && pt->theta_max <= c->theta_hi))
        pt->ok = DESIGN_SWING;
    if (pt->ok == DESIGN_OK && with_share && c->min_share > 0) {
        pt->share = design_share(base, c, pt);
        if (isnan(pt->share))
            return CAP_CANCELLED;
        if (!(pt->share >= c->min_share))
            pt->ok = DESIGN_SHARE;
    }
    return CAP_OK;
}

double design_value(const design_config *c, const design_point *pt, int with_bounds)
{
    if ((with_bounds ? pt->ok : pt->verdict) != DESIGN_OK)
        return HUGE_VAL;
    return c->objective == DESIGN_COST ? pt->orbit.energy.cost : -pt->speed;
}

/* 1 when orbits a and b are one attractor (the catalogue's test, by orbit). */
static int same_orbit(const attractor_orbit *a, const attractor_orbit *b, double tol)
{
    const attractor_orbit *two[2] = {a, b};
    attractor_catalogue cat;
    int idx[2] = {-1, -2};
    if (attractor_catalogue_build(two, 2, 1, tol, &cat, idx) != CAP_OK)
        return 0;
    attractor_catalogue_free(&cat);
    return idx[0] >= 0 && idx[0] == idx[1];
}

double design_share(const capsule_params *base, const design_config *c, const design_point *pt)
{
    capsule_params q;
    if (params_at(base, c, pt->x, &q) != CAP_OK)
        return 0.0;
    basins_config bc;
    basins_config_default(&bc);
    bc.x = (map_axis){params_find("theta0"), c->box[0], c->box[1], c->census};
    bc.y = (map_axis){params_find("dtheta0"), c->box[2], c->box[3], c->census};
    bc.threads = c->threads;
    bc.run = c->run;
    bc.attr = c->attr;
    basins_result r;
    int st = basins_run(&q, &bc, &r, NULL, NULL);
    if (st != CAP_OK) {
        basins_result_free(&r);
        return st == CAP_CANCELLED ? NAN : 0.0;
    }
    size_t hit = 0, runs = (size_t)r.nx * (size_t)r.ny;
    for (int k = 0; k < r.cat.n; k++)
        if (same_orbit(&r.cat.e[k].orbit, &pt->orbit, c->attr.tol))
            hit += r.cat.e[k].count;
    basins_result_free(&r);
    return runs ? (double)hit / (double)runs : 0.0;
}

static int dominates(const design_point *a, const design_point *b)
{
    double ca = a->orbit.energy.cost, cb = b->orbit.energy.cost;
    return a->speed >= b->speed && ca <= cb && (a->speed > b->speed || ca < cb);
}

size_t design_pareto(const design_point *pts, size_t n, size_t *idx)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (pts[i].ok != DESIGN_OK)
            continue;
        int dominated = 0;
        for (size_t j = 0; j < n && !dominated; j++)
            dominated = j != i && pts[j].ok == DESIGN_OK && dominates(&pts[j], &pts[i]);
        if (!dominated)
            idx[m++] = i;
    }
    for (size_t i = 1; i < m; i++) /* by decreasing speed (a front is short) */
        for (size_t j = i; j > 0 && pts[idx[j]].speed > pts[idx[j - 1]].speed; j--) {
            size_t t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
    return m;
}

int design_swing(const design_point *pt)
{
    double a = fmax(fabs(pt->theta_min), fabs(pt->theta_max));
    return a <= M_PI / 2 ? 0 : a <= M_PI ? 1 : 2;
}

const char *design_verdict_name(int v)
{
    static const char *const names[DESIGN_NVERDICTS] = {"ok",         "stopped",  "not periodic",
                                                        "unbalanced", "unstable", "not forward",
                                                        "power",      "swing",    "share"};
    return v >= 0 && v < DESIGN_NVERDICTS ? names[v] : "?";
}
