/*
 * The design search (design.h): the coarse map, then Nelder-Mead from its best local optima.
 *
 * Why Nelder-Mead: the objective (speed or cost of transport of the motion reached) is smooth
 * along a branch of periodic orbits but has corners where the event sequence of the orbit
 * changes (a stuck interval appears, a reversal is born: docs/MODEL.md 5.6), where derivatives
 * from the variational flow mislead and a Newton or gradient step overshoots; the constraints
 * (stability, lift-off, power, swing, basin share) are yes-or-no answers, taken as an infinite
 * value. A simplex method needs neither a derivative nor a smooth boundary, and for two to four
 * parameters it converges in some tens to a few hundred candidates, each one run. One
 * parameter's optimum along a smooth branch is also the continuation's (docs/MODEL.md 5.6
 * optimum), which tests/test_design.c checks.
 *
 * The search runs in u in [0, 1]^d (each range scaled to 1; a trial outside is projected
 * onto the box). Its first simplex is the map's point and half a map cell along each axis.
 * Each candidate's run starts on the orbit of the best candidate so far, so the search follows
 * that attractor where several coexist; the map's points start from the initial state, as a
 * map does. The standard coefficients (reflection 1, expansion 2, contractions and shrink 1/2)
 * and the end when every vertex is within xtol of the best (or after max_evals candidates).
 */
#include "design.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct search {
    const capsule_params *base;
    const design_config *c;
    int bounded; /* the caller's bounds count */
    design_point best;
    double best_v;
    size_t evals;
} search;

static void x_of(const design_config *c, const double *u, double *x)
{
    for (int k = 0; k < c->nparams; k++)
        x[k] = c->ax[k].from + u[k] * (c->ax[k].to - c->ax[k].from);
}

/* The candidate at u (projected onto the box), started on the best orbit so far. */
static int trial(search *w, double *u, design_point *pt, double *v)
{
    const design_config *c = w->c;
    double x[DESIGN_MAX_PARAMS];
    for (int k = 0; k < c->nparams; k++)
        u[k] = fmin(fmax(u[k], 0.0), 1.0);
    x_of(c, u, x);
    int st = design_eval(w->base, c, x, isfinite(w->best_v) ? w->best.y : NULL, w->bounded, pt);
    w->evals++;
    if (st == CAP_CANCELLED || (c->progress && c->progress(c->user, w->evals)))
        return CAP_CANCELLED;
    *v = st == CAP_OK ? design_value(c, pt, w->bounded) : HUGE_VAL;
    if (*v < w->best_v) {
        w->best_v = *v;
        w->best = *pt;
    }
    return CAP_OK;
}

typedef struct vertex {
    double u[DESIGN_MAX_PARAMS];
    double v;
} vertex;

static void sort_simplex(vertex *s, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && s[j].v < s[j - 1].v; j--) {
            vertex t = s[j];
            s[j] = s[j - 1];
            s[j - 1] = t;
        }
}

static double simplex_size(const vertex *s, int n, int d)
{
    double m = 0;
    for (int i = 1; i < n; i++)
        for (int k = 0; k < d; k++)
            m = fmax(m, fabs(s[i].u[k] - s[0].u[k]));
    return m;
}

/* The point xo + t (from - xo). */
static void along(const double *xo, const double *from, double t, int d, double *out)
{
    for (int k = 0; k < d; k++)
        out[k] = xo[k] + t * (from[k] - xo[k]);
}

/* One step of the simplex (sorted): reflect, expand, contract or shrink. */
static int nm_step(search *w, vertex *s, int d, design_point *pt)
{
    double xo[DESIGN_MAX_PARAMS] = {0};
    for (int i = 0; i < d; i++)
        for (int k = 0; k < d; k++)
            xo[k] += s[i].u[k] / d;
    vertex r, e, q;
    along(xo, s[d].u, -1.0, d, r.u);
    if (trial(w, r.u, pt, &r.v))
        return CAP_CANCELLED;
    if (r.v < s[0].v) {
        along(xo, s[d].u, -2.0, d, e.u);
        if (trial(w, e.u, pt, &e.v))
            return CAP_CANCELLED;
        s[d] = e.v < r.v ? e : r;
        return CAP_OK;
    }
    if (r.v < s[d - 1].v) {
        s[d] = r;
        return CAP_OK;
    }
    int outside = r.v < s[d].v;
    along(xo, outside ? r.u : s[d].u, 0.5, d, q.u);
    if (trial(w, q.u, pt, &q.v))
        return CAP_CANCELLED;
    if (outside ? q.v <= r.v : q.v < s[d].v) {
        s[d] = q;
        return CAP_OK;
    }
    for (int i = 1; i <= d; i++) { /* shrink towards the best */
        along(s[0].u, s[i].u, 0.5, d, s[i].u);
        if (trial(w, s[i].u, pt, &s[i].v))
            return CAP_CANCELLED;
    }
    return CAP_OK;
}

/* Nelder-Mead from u0 with a first step h per axis. */
static int nelder_mead(search *w, const double *u0, double h)
{
    const design_config *c = w->c;
    int d = c->nparams;
    vertex s[DESIGN_MAX_PARAMS + 1];
    design_point pt;
    for (int i = 0; i <= d; i++) {
        memcpy(s[i].u, u0, (size_t)d * sizeof u0[0]);
        if (i > 0)
            s[i].u[i - 1] += (u0[i - 1] + h <= 1.0) ? h : -h;
        if (trial(w, s[i].u, &pt, &s[i].v))
            return CAP_CANCELLED;
    }
    size_t start = w->evals;
    for (;;) {
        sort_simplex(s, d + 1);
        if (simplex_size(s, d + 1, d) <= c->xtol || w->evals - start >= (size_t)c->max_evals)
            return CAP_OK;
        if (nm_step(w, s, d, &pt))
            return CAP_CANCELLED;
    }
}

/* Grid index i's coordinates along each axis. */
static void grid_index(const design_result *r, int d, size_t i, int *ik)
{
    for (int k = 0; k < d; k++) {
        ik[k] = (int)(i % (size_t)r->n[k]);
        i /= (size_t)r->n[k];
    }
}

/* 1 when grid point i is no worse than its neighbours along every axis. */
static int local_optimum(const design_config *c, const design_result *r, size_t i, int bounded)
{
    double v = design_value(c, &r->grid[i], bounded);
    if (!isfinite(v))
        return 0;
    int ik[DESIGN_MAX_PARAMS];
    grid_index(r, c->nparams, i, ik);
    size_t stride = 1;
    for (int k = 0; k < c->nparams; k++) {
        if (ik[k] > 0 && design_value(c, &r->grid[i - stride], bounded) < v)
            return 0;
        if (ik[k] + 1 < r->n[k] && design_value(c, &r->grid[i + stride], bounded) < v)
            return 0;
        stride *= (size_t)r->n[k];
    }
    return 1;
}

/* The search from the best local optima of the map into *best (found: 1 or 0). */
static int refine(const capsule_params *base, const design_config *c, design_result *r, int bounded,
                  design_point *best, int *found, int *nrefine, int *from)
{
    size_t nopt = 0, *opt = malloc(r->ngrid * sizeof *opt);
    if (!opt)
        return CAP_ENOMEM;
    for (size_t i = 0; i < r->ngrid; i++)
        if (local_optimum(c, r, i, bounded))
            opt[nopt++] = i;
    for (size_t i = 1; i < nopt; i++) /* best first */
        for (size_t j = i; j > 0 && design_value(c, &r->grid[opt[j]], bounded) <
                                        design_value(c, &r->grid[opt[j - 1]], bounded);
             j--) {
            size_t t = opt[j];
            opt[j] = opt[j - 1];
            opt[j - 1] = t;
        }
    double best_v = HUGE_VAL;
    int st = CAP_OK, runs = 0;
    for (size_t m = 0; m < nopt && runs < c->starts && st == CAP_OK; m++) {
        const design_point *g = &r->grid[opt[m]];
        search w = {.base = base, .c = c, .bounded = bounded, .best_v = HUGE_VAL};
        w.best = *g;
        if (bounded && c->min_share > 0) { /* a start that most starts do not reach is none */
            w.best.share = design_share(base, c, g);
            if (isnan(w.best.share))
                st = CAP_CANCELLED;
            if (st != CAP_OK || !(w.best.share >= c->min_share))
                continue;
        }
        w.best_v = design_value(c, g, bounded);
        double u[DESIGN_MAX_PARAMS], h = 1.0;
        for (int k = 0; k < c->nparams; k++) {
            u[k] = (g->x[k] - c->ax[k].from) / (c->ax[k].to - c->ax[k].from);
            h = fmin(h, 0.5 / (r->n[k] - 1));
        }
        st = nelder_mead(&w, u, h);
        r->evals_refine += w.evals;
        if (w.best_v < best_v) {
            best_v = w.best_v;
            *best = w.best;
            *from = runs;
        }
        runs++;
    }
    *nrefine = runs;
    free(opt);
    *found = isfinite(best_v);
    return st;
}

static int check(const design_config *c)
{
    for (int k = 0; k < c->nparams && k < DESIGN_MAX_PARAMS; k++)
        if (c->n[k] == 1 || c->n[k] < 0)
            return CAP_EINVAL;
    if (c->nparams < 1 || c->nparams > DESIGN_MAX_PARAMS || c->grid < 2 || c->starts < 1 ||
        c->max_evals < 1 || !(c->xtol > 0) || c->census < 1 || c->threads < 1)
        return CAP_EINVAL;
    for (int k = 0; k < c->nparams; k++) {
        if (!params_info((size_t)c->ax[k].param) || !isfinite(c->ax[k].from) ||
            !isfinite(c->ax[k].to) || c->ax[k].from == c->ax[k].to)
            return CAP_EINVAL;
        for (int j = 0; j < k; j++)
            if (params_writes(c->ax[j].param) & params_writes(c->ax[k].param))
                return CAP_EINVAL;
    }
    return CAP_OK;
}

static int run_grid(const capsule_params *base, const design_config *c, design_result *r)
{
    for (size_t i = 0; i < r->ngrid; i++) {
        int ik[DESIGN_MAX_PARAMS];
        double x[DESIGN_MAX_PARAMS];
        grid_index(r, c->nparams, i, ik);
        for (int k = 0; k < c->nparams; k++)
            x[k] = c->ax[k].from + (c->ax[k].to - c->ax[k].from) * ik[k] / (r->n[k] - 1);
        int st = design_eval(base, c, x, NULL, 0, &r->grid[i]);
        r->evals_grid++;
        if (st == CAP_CANCELLED || (c->progress && c->progress(c->user, r->evals_grid)))
            return CAP_CANCELLED;
    }
    return CAP_OK;
}

int design_run(const capsule_params *base, const design_config *c, design_result *out)
{
    memset(out, 0, sizeof *out);
    if (check(c) != CAP_OK)
        return CAP_EINVAL;
    out->ngrid = 1;
    for (int k = 0; k < c->nparams; k++) {
        out->n[k] = c->n[k] ? c->n[k] : c->grid;
        out->ngrid *= (size_t)out->n[k];
    }
    out->grid = calloc(out->ngrid, sizeof *out->grid);
    if (!out->grid)
        return CAP_ENOMEM;
    int st = run_grid(base, c, out);
    if (st == CAP_OK)
        st = refine(base, c, out, 0, &out->free_best, &out->have_free, &out->refinements_free,
                    &out->free_from);
    int bounds = isfinite(c->max_power) || isfinite(c->theta_lo) || isfinite(c->theta_hi) ||
                 c->min_share > 0;
    out->free_same = !bounds;
    if (st == CAP_OK && bounds) {
        st = refine(base, c, out, 1, &out->best, &out->have_best, &out->refinements,
                    &out->best_from);
    } else if (st == CAP_OK) {
        out->best = out->free_best;
        out->have_best = out->have_free;
        out->refinements = out->refinements_free;
        out->best_from = out->free_from;
    }
    if (st == CAP_OK && c->pareto) {
        design_config o = *c;
        o.objective = c->objective == DESIGN_COST ? DESIGN_SPEED : DESIGN_COST;
        int nr, from;
        st = refine(base, &o, out, 1, &out->other, &out->have_other, &nr, &from);
    }
    /* the optima's share of starts, for the record */
    design_point *opt[3] = {&out->best, &out->free_best, &out->other};
    int have[3] = {out->have_best, out->have_free, out->have_other};
    for (int k = 0; k < 3 && st == CAP_OK; k++)
        if (have[k] && isnan(opt[k]->share)) {
            opt[k]->share = design_share(base, c, opt[k]);
            if (isnan(opt[k]->share))
                st = CAP_CANCELLED;
        }
    return st;
}

void design_result_free(design_result *r)
{
    free(r->grid);
    r->grid = NULL;
    r->ngrid = 0;
}
