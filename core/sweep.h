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
#include "runner.h"

enum sweep_ic { SWEEP_FRESH = 0, SWEEP_FOLLOW = 1 };
enum sweep_dir { SWEEP_UP = 1, SWEEP_DOWN = 2, SWEEP_BOTH = 3 };
/* How the values lie between from and to: evenly, or evenly in log (from, to > 0). */
enum sweep_spacing { SWEEP_LINEAR = 0, SWEEP_LOG = 1 };

typedef struct sweep_config {
    int param; /* index in the parameter table */
    double from, to;
    int steps;      /* number of values, >= 1 */
    int spacing;    /* enum sweep_spacing */
    int ic;         /* enum sweep_ic */
    int direction;  /* enum sweep_dir */
    int threads;    /* >= 1 */
    int stability;  /* enum stability_mode: also each point's max_multiplier and lyapunov_max */
    int attractors; /* 1: also each point's attractor (attractor.h: its kind, P1+, ...) */
    run_config run;
    const runner_backend *backend; /* where the points run (runner.h); NULL: threads */
} sweep_config;

typedef struct sweep_point {
    double value;
    int dir;        /* +1 computed on the upward pass, -1 on the downward pass */
    steady_brief s; /* the run's */
    double status_tau;
    int npoincare;
    double *theta_poincare; /* theta at each recorded tau = nT (npoincare of them) */
    double final_state[4];
    double max_multiplier, lyapunov_max; /* with sweep_config.stability, else NAN */
    attractor_brief attractor;           /* with sweep_config.attractors, else zero */
    int done;
} sweep_point;

typedef struct sweep_result {
    sweep_point *pts; /* upward values ascending, then downward values descending */
    size_t n;
} sweep_result;

/* Value i of n from `from` to `to`, ends exact. */
double sweep_value(double from, double to, int steps, int i);
/* The same, spaced by enum sweep_spacing (SWEEP_LOG: from * (to/from)^(i/(n-1))). */
double sweep_value_spaced(double from, double to, int steps, int i, int spacing);
/* Can from..to be spaced so (log: both > 0)? */
int sweep_spacing_ok(double from, double to, int spacing);
/* Lay the points out (values and directions, nothing run): what sweep_run starts from and
 * what the explorer draws before any is done. CAP_EINVAL / CAP_ENOMEM. */
int sweep_layout(const sweep_config *c, sweep_result *out);
/*
 * Run the sweep on c->backend: in fresh mode every point is an item, in follow mode every pass
 * (up, down) is one, a chain whose points start from the previous point's final state (a
 * failed run hands no state on: the next starts fresh). cb (may be NULL) is called after each
 * point (index into out->pts) and on the runner's ticks; non-zero stops the sweep within a
 * step of each run in progress. Returns CAP_OK, CAP_EINVAL, CAP_ENOMEM, CAP_CANCELLED (out
 * holds the points done, the others have done = 0) or the backend's CAP_EREMOTE.
 */
int sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
              runner_progress cb, void *user);
void sweep_result_free(sweep_result *r);

#endif
