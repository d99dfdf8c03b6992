/*
 * Basins of attraction: on an nx x ny grid of two initial-state values (theta0, dtheta0, X0,
 * dX0) or parameters, every cell is a steady-state run from its own start whose attractor is
 * identified (attractor.h); the catalogue of the attractors reached names each cell's. With
 * two initial-state axes every cell has the same parameters and the catalogue tells attractors
 * apart by their orbits; with a parameter axis it can only group them by kind. Cells are spread
 * over threads; the result does not depend on the thread count.
 */
#ifndef CAPSULE_BASINS_H
#define CAPSULE_BASINS_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "map.h"
#include "params.h"

typedef struct basins_config {
    map_axis x, y; /* the axes (map.h): parameter indices, ranges, values (both ends in) */
    int threads;   /* >= 1 */
    run_config run;
    attractor_config attr;
} basins_config;

/* One cell: its start and what its run reached. */
typedef struct basins_cell {
    double x, y;
    int status;             /* the run's status */
    int cls;                /* enum attractor_class */
    int entry;              /* its attractor in the catalogue, -1 none */
    int period;             /* the attractor's least period, 0 none */
    double avg_progression; /* the run's own, over its recorded periods (l per period) */
    double lyapunov;        /* no period: the largest exponent when classed, else NAN */
} basins_cell;

typedef struct basins_result {
    basins_cell *cells; /* row-major: cells[j * nx + i] is (x_i, y_j) */
    int nx, ny;
    attractor_catalogue cat;
} basins_result;

/* 1 when both axes are initial-state values (the catalogue is by state), else 0. */
int basins_by_state(const basins_config *c);
/* Run the grid (cb as in map.h, after each cell, serialised; non-zero cancels) and build the
 * catalogue. Returns CAP_OK, CAP_EINVAL, CAP_ENOMEM or CAP_CANCELLED (out holds what was
 * done, no catalogue). */
int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               map_progress cb, void *user);
void basins_result_free(basins_result *r);

#endif
