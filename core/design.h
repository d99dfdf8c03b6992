/*
 * Design search (issue 25, docs/MODEL.md 5.9): the parameters, among one to four chosen by the
 * caller inside given ranges, that give the fastest forward motion, or the cheapest (the least cost
 * of transport, docs/MODEL.md 3.0), subject to: a stable periodic orbit (every Floquet multiplier
 * inside the unit circle, docs/MODEL.md 5.4), no lift-off, forward travel, and optionally a
 * maximum average input power, a range for the pendulum's swing theta, and a minimum share of
 * starts that reach the motion (a basin census at the candidate, basins.h).
 *
 * The search starts from a coarse map (every point a run from the initial state, its
 * attractor identified and its energy accounted) and refines the best local optima of the map
 * by Nelder-Mead in the ranges scaled to [0, 1], each candidate's run starting on the orbit of
 * the best vertex so far, so that the search follows one attractor rather than jumping between
 * basins. Where a backward motion has a forward mirror image (symmetric parameters, docs/MODEL.md
 * 3.1) the mirror is the design. The non-dominated set (speed up, cost down) of the map is the
 * Pareto front.
 */
#ifndef CAPSULE_DESIGN_H
#define CAPSULE_DESIGN_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "energy.h"
#include "params.h"

#define DESIGN_MAX_PARAMS 4
/* |W_in - W_damp - W_fric| / W_in above this on an orbit: not trusted (about 1e-11 when the
 * pass closes; docs/MODEL.md 3.0) */
#define DESIGN_BALANCE 1e-6

enum design_objective { DESIGN_SPEED = 0, DESIGN_COST = 1 };

/* What a candidate is: a design, or why not (the first reason met, in this order). */
enum design_verdict {
    DESIGN_OK = 0,
    DESIGN_STOPPED,      /* the run stopped: lift-off, Delta = 0, ... (see status) */
    DESIGN_NOT_PERIODIC, /* no periodic orbit (Newton's method did not converge) */
    DESIGN_UNBALANCED,   /* the orbit's energy does not balance (DESIGN_BALANCE): the pass
                          * along it did not close, e.g. a slip end missed inside a step */
    DESIGN_UNSTABLE,     /* a multiplier on or outside the unit circle */
    DESIGN_NOT_FORWARD,  /* no forward travel, nor a forward mirror image */
    DESIGN_POWER,        /* above the maximum input power */
    DESIGN_SWING,        /* theta leaves the allowed range */
    DESIGN_SHARE,        /* too few of the census's starts reach it */
    DESIGN_NVERDICTS
};

typedef struct design_axis {
    int param; /* index in the parameter table */
    double from, to;
} design_axis;

typedef struct design_config {
    int nparams; /* 1..DESIGN_MAX_PARAMS */
    design_axis ax[DESIGN_MAX_PARAMS];
    int objective;             /* enum design_objective */
    int grid;                  /* values per axis of the coarse map (>= 2) ... */
    int n[DESIGN_MAX_PARAMS];  /* ... unless given per axis here (0: grid) */
    double max_power;          /* W; +inf: no bound */
    double theta_lo, theta_hi; /* the allowed swing (rad); -inf, +inf: no bound */
    double min_share;          /* 0: no bound; else the census decides */
    int census;                /* the census: census x census starts over the box */
    double box[4];             /* theta0 from box[0] to box[1], dtheta0 from box[2] to box[3] */
    int starts;                /* refinements, from the best local optima of the map */
    int max_evals;             /* candidates per refinement */
    double xtol;               /* a refinement ends when its simplex is this small (scaled) */
    int threads;               /* the census's threads */
    int pareto;     /* also refine the other objective (into design_result.other): the front's
                     * other end */
    run_config run; /* each candidate's run (converging transient, from_cycle) */
    attractor_config attr;
    /* after every candidate: non-zero stops the search (CAP_CANCELLED) */
    int (*progress)(void *user, size_t evals);
    void *user;
} design_config;

/* One candidate. */
typedef struct design_point {
    double x[DESIGN_MAX_PARAMS]; /* the parameters' values */
    int verdict;                 /* the built-in constraints: DESIGN_OK .. DESIGN_NOT_FORWARD */
    int ok;                      /* with the caller's bounds too: DESIGN_OK or the reason */
    int status;                  /* the run's status */
    int mirrored;                /* the forward mirror image of the backward motion reached */
    attractor_orbit orbit;       /* its attractor: kind, multipliers, energy of the orbit */
    double speed;                /* average speed (m/s), forward > 0 */
    double theta_min, theta_max; /* the swing along the orbit (rad) */
    double share;                /* share of the census's starts that reach it; NAN: not run */
    double y[4];                 /* a point of the orbit at a section: a start on it */
} design_point;

typedef struct design_result {
    design_point *grid; /* the coarse map, row-major with axis 0 fastest */
    size_t ngrid;
    int n[DESIGN_MAX_PARAMS]; /* values per axis */
    design_point best;        /* with every constraint (have_best) */
    design_point free_best;   /* with the built-in constraints only (have_free) */
    design_point other;       /* with c->pareto: the other objective's optimum, every bound */
    int have_best, have_free, have_other;
    size_t evals_grid, evals_refine; /* candidates run: the map's, the refinements' */
    int refinements, best_from;      /* refinements for best; which one found it (0 first) */
    int refinements_free, free_from; /* the same for free_best (a search of its own when the
                                      * caller gave bounds) */
    int free_same;                   /* no caller's bounds: best is free_best */
} design_result;

/* Defaults: speed, 11 values per axis, no bounds, a 5 x 5 census over theta0 in [-pi, pi],
 * dtheta0 in [-3, 3], 3 refinements of at most 200 candidates to 1e-7, 1 thread,
 * analysis_config_default with a converging transient and from_cycle, default attractors. */
void design_config_default(design_config *c);
/* Evaluate the candidate at parameters x (c->ax), starting from y0 (NULL: base's initial
 * state): its run, attractor, energy, verdict; with_share: the census when every other
 * constraint holds (else share NAN). CAP_OK, CAP_EINVAL (a value outside its parameter's
 * range) or CAP_CANCELLED. */
int design_eval(const capsule_params *base, const design_config *c, const double *x,
                const double *y0, int with_share, design_point *pt);
/* The value a search minimises: -speed or the cost; +inf when pt is not a design (with_bounds:
 * by pt->ok, else by pt->verdict). */
double design_value(const design_config *c, const design_point *pt, int with_bounds);
/* The census's share of starts at pt's parameters whose attractor is pt's orbit. */
double design_share(const capsule_params *base, const design_config *c, const design_point *pt);
/* The map, the refinements and the optima. CAP_OK (have_best 0 when nothing is feasible),
 * CAP_EINVAL, CAP_ENOMEM or CAP_CANCELLED. */
int design_run(const capsule_params *base, const design_config *c, design_result *out);
void design_result_free(design_result *r);
/* The indices (into pts) of the non-dominated designs (pt->ok == DESIGN_OK; speed at least as
 * high and cost at least as low as every other, one of them strictly), by decreasing speed;
 * returns their number. idx holds n. */
size_t design_pareto(const design_point *pts, size_t n, size_t *idx);
/* The swing of a motion: 0 the rod stays above the horizontal (|theta| <= pi/2), 1 it swings
 * below it (|theta| up to pi), 2 past hanging (|theta| > pi). */
int design_swing(const design_point *pt);
/* "ok", "stopped", "not periodic", "unbalanced", "unstable", "not forward", "power", "swing",
 * "share". */
const char *design_verdict_name(int v);

#endif
