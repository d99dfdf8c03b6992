/*
 * Two-parameter maps: the steady state (average progression per period and friends) on an
 * nx x ny grid of two parameters, every point an independent run from the initial state, an
 * item of the runner (runner.h). Results do not depend on the thread count or the backend.
 */
#ifndef CAPSULE_MAP_H
#define CAPSULE_MAP_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "params.h"
#include "runner.h"

typedef struct map_axis {
    int param; /* index in the parameter table */
    double from, to;
    int n; /* values, >= 1; both ends included (sweep_value) */
} map_axis;

typedef struct map_config {
    map_axis x, y;
    int threads;    /* >= 1 */
    int stability;  /* enum stability_mode: also each point's max_multiplier and lyapunov_max */
    int attractors; /* 1: also each point's attractor (attractor.h: its kind, P1+, ...) */
    run_config run;
    int x_spacing, y_spacing;      /* enum sweep_spacing of each axis (sweep.h): 0 evenly */
    const runner_backend *backend; /* where the points run (runner.h); NULL: threads */
} map_config;

typedef struct map_point {
    double x, y;
    steady_brief s;                      /* the run's */
    double max_multiplier, lyapunov_max; /* with map_config.stability, else NAN */
    attractor_brief attractor;           /* with map_config.attractors, else zero */
} map_point;

typedef struct map_result {
    map_point *pts; /* row-major: pts[j * nx + i] is (x_i, y_j) */
    int nx, ny;
} map_result;

/* Run the map on c->backend (cb as in sweep.h: after each point, index row-major, and on the
 * runner's ticks; non-zero stops it). out is filled even on cancel (CAP_CANCELLED: the points
 * not finished have status CAP_CANCELLED). CAP_EINVAL, CAP_ENOMEM, CAP_EREMOTE. */
int map_run(const capsule_params *base, const map_config *c, map_result *out, runner_progress cb,
            void *user);
void map_result_free(map_result *r);
/* h with the axis folded in (runner_hash_*): for a backend's configuration hash. */
uint64_t map_axis_hash(uint64_t h, const map_axis *a);

#endif
