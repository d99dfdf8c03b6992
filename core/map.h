/*
 * Two-parameter maps: the steady state (average progression per period and friends) on an
 * nx x ny grid of two parameters, every point an independent run from the initial state,
 * spread over threads. Results do not depend on the thread count.
 */
#ifndef CAPSULE_MAP_H
#define CAPSULE_MAP_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "params.h"

typedef struct map_axis {
    int param; /* index in the parameter table */
    double from, to;
    int n; /* values, >= 1; both ends included (sweep_value) */
} map_axis;

typedef struct map_config {
    map_axis x, y;
    int threads;    /* >= 1 */
    int stability;  /* 1: also each point's max_multiplier and lyapunov_max (stability.h) */
    int attractors; /* 1: also each point's attractor (attractor.h: its kind, P1+, ...) */
    run_config run;
    int x_spacing, y_spacing; /* enum sweep_spacing of each axis (sweep.h): 0 evenly */
} map_config;

typedef struct map_point {
    double x, y;
    int status;
    double avg_progression, stick_fraction, theta_min, theta_max;
    int period;
    long evals;
    double max_multiplier, lyapunov_max; /* with map_config.stability, else NAN */
    attractor_brief attractor;           /* with map_config.attractors, else zero */
    /* the transient (steady_summary): periods used, converged cycle (0: none), residual */
    int transient_used, cycle;
    double residual;
} map_point;

typedef struct map_result {
    map_point *pts; /* row-major: pts[j * nx + i] is (x_i, y_j) */
    int nx, ny;
} map_result;

/* Called (serialised) after each point; return non-zero to cancel. */
typedef int (*map_progress)(void *user, size_t done, size_t total);

/* Lay out the grid (x, y of every point, nothing run): what map_run starts from and what a
 * distributed runner shares between its processes. CAP_EINVAL / CAP_ENOMEM. */
int map_layout(const map_config *c, map_result *out);
/* Run one point at its (x, y) from the initial state, filling every result field of pt: the
 * one place a summary becomes a point, so a new column is one line here. */
void map_point_run(const capsule_params *base, const map_config *c, map_point *pt);
/* Run the map; out is filled even on cancel (returns CAP_CANCELLED). */
int map_run(const capsule_params *base, const map_config *c, map_result *out, map_progress cb,
            void *user);
void map_result_free(map_result *r);

#endif
