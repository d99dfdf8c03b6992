/*
 * Parameter sweeps: N evenly spaced values of one parameter (both ends included), each run
 * to its steady state. Fresh initial states (independent runs, spread over threads) or
 * following the attractor (each value starts from the previous value's final state), upward,
 * downward or both so hysteresis shows. Results do not depend on the thread count.
 */
#ifndef CAPSULE_SWEEP_H
#define CAPSULE_SWEEP_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "params.h"

enum sweep_ic { SWEEP_FRESH = 0, SWEEP_FOLLOW = 1 };
enum sweep_dir { SWEEP_UP = 1, SWEEP_DOWN = 2, SWEEP_BOTH = 3 };

typedef struct sweep_config {
    int param; /* index in the parameter table */
    double from, to;
    int steps;      /* number of values, >= 1 */
    int ic;         /* enum sweep_ic */
    int direction;  /* enum sweep_dir */
    int threads;    /* >= 1 */
    int stability;  /* 1: also each point's max_multiplier and lyapunov_max (stability.h) */
    int attractors; /* 1: also each point's attractor (attractor.h: its kind, P1+, ...) */
    run_config run;
} sweep_config;

typedef struct sweep_point {
    double value;
    int dir; /* +1 computed on the upward pass, -1 on the downward pass */
    int status;
    double status_tau;
    double avg_progression, theta_min, theta_max, stick_fraction;
    int period;
    int npoincare;
    double *theta_poincare; /* theta at each recorded tau = nT */
    double final_state[4];
    double max_multiplier, lyapunov_max; /* with sweep_config.stability, else NAN */
    attractor_brief attractor;           /* with sweep_config.attractors, else zero */
    int done;
    /* how the run went (steady_summary): transient periods used, the cycle it converged to
     * (0: none or not converging), the residual reached (NaN: no estimate), work */
    int transient_used, cycle;
    double residual;
    long evals;
} sweep_point;

typedef struct sweep_result {
    sweep_point *pts; /* upward values ascending, then downward values descending */
    size_t n;
} sweep_result;

/* Called (serialised) after point `index` is finished; return non-zero to cancel. */
typedef int (*sweep_progress)(void *user, const sweep_result *r, size_t index, size_t done,
                              size_t total);

/* Value i of n from `from` to `to`, ends exact. */
double sweep_value(double from, double to, int steps, int i);
/* Lay the points out (values and directions, nothing run): what sweep_run starts from and
 * what a distributed runner shares between its processes. CAP_EINVAL / CAP_ENOMEM. */
int sweep_layout(const sweep_config *c, sweep_result *out);
/*
 * Run one point: its value from pt, from the parameters' initial state or y0 (follow mode),
 * filling every result field of pt (and done = 1). The one place a summary becomes a point,
 * so a new column is one line here.
 */
void sweep_point_run(const capsule_params *base, const sweep_config *c, sweep_point *pt,
                     const double *y0);
/* The same with a warm start (analysis_hint; NULL: none), as follow mode gives each point from
 * the orbits of the points before it. */
void sweep_point_run_hint(const capsule_params *base, const sweep_config *c, sweep_point *pt,
                          const double *y0, const analysis_hint *hint);
/* Follow mode: run pts[0..count-1] in order, each from the previous point's final state (a
 * failed run hands no state on: the next starts fresh), with its orbit predicted from theirs
 * (a warm start). */
void sweep_chain_run(const capsule_params *base, const sweep_config *c, sweep_point *pts,
                     size_t count);
/* The passes of the layout: pass 0 (up) and 1 (down) start at first[] and hold count[]
 * points (0 when the direction has no such pass). Returns how many passes are non-empty. */
size_t sweep_passes(const sweep_config *c, size_t first[2], size_t count[2]);
/* Run the sweep; out is filled even on cancel (points not done have done = 0). */
int sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
              sweep_progress cb, void *user);
void sweep_result_free(sweep_result *r);

#endif
