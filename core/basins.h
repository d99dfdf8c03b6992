/*
 * Basins of attraction: on an nx x ny grid of two initial-state values (theta0, dtheta0, X0,
 * dX0) or parameters, every cell is a steady-state run from its own start whose attractor is
 * identified (attractor.h); the catalogue of the attractors reached names each cell's. With
 * two initial-state axes every cell has the same parameters and the catalogue tells attractors
 * apart by their orbits; with a parameter axis it can only group them by kind.
 *
 * The census (starts >= 2, parameter axes): every cell is itself a coarse basin of starts x
 * starts initial states over theta0 x dtheta0 (the box), whose attractors are told apart by
 * their orbits and counted: how many coexist at those parameters, and of which kinds.
 *
 * Every run is an item of the runner (runner.h); the result does not depend on the thread
 * count or the backend.
 */
#ifndef CAPSULE_BASINS_H
#define CAPSULE_BASINS_H

#include <stddef.h>

#include "analysis.h"
#include "attractor.h"
#include "map.h"
#include "params.h"
#include "runner.h"

#define BASINS_KINDS_LEN 64

typedef struct basins_config {
    map_axis x, y; /* the axes (map.h): parameter indices, ranges, values (both ends in) */
    int threads;   /* >= 1 */
    run_config run;
    attractor_config attr;
    int starts;    /* 0 or 1: a run per cell; >= 2: the census, starts x starts per cell */
    double box[4]; /* the census's starts: theta0 from box[0] to box[1], dtheta0 from box[2]
                    * to box[3] (both ends in) */
    const runner_backend *backend; /* where the runs run (runner.h); NULL: threads */
} basins_config;

/* One cell: its start and what its run reached (the census: what its starts reached). */
typedef struct basins_cell {
    double x, y;
    int status;             /* the run's status (the census: of its first start); CAP_CANCELLED:
                             * not finished (stopped before), no attractor, values NAN */
    int cls;                /* enum attractor_class (the census: periodic when any is) */
    int entry;              /* its attractor in the catalogue, -1 none (the census: -1) */
    int period;             /* the attractor's least period, 0 none */
    double avg_progression; /* the run's own, over its recorded periods (l per period) */
    double lyapunov;        /* no period: the largest exponent when classed, else NAN */
    /* the census */
    int coexist;                  /* attractors its starts reached, told apart by orbit */
    char kinds[BASINS_KINDS_LEN]; /* their ids in canonical order, "P1+ P1-" */
    double forward;               /* share of its starts that go forward */
    double noperiod, stopped;     /* shares without a period, and stopped */
} basins_cell;

typedef struct basins_result {
    basins_cell *cells; /* row-major: cells[j * nx + i] is (x_i, y_j) */
    int nx, ny;
    int starts;              /* per cell: 1, or the census's starts x starts */
    attractor_catalogue cat; /* of every run (the census: by kind, over all starts) */
} basins_result;

/* Defaults: threads 1, analysis_config_default, attractor_config_default, no census, the box
 * theta0 in [-pi, pi] x dtheta0 in [-3, 3]; the axes are the caller's. */
void basins_config_default(basins_config *c);
/* 1 when both axes are initial-state values (the catalogue is by state), else 0. */
int basins_by_state(const basins_config *c);
/* Run the grid on c->backend (cb as in sweep.h, after each run and on the runner's ticks;
 * non-zero stops it) and build the catalogue. Returns CAP_OK, CAP_EINVAL (also: a census with
 * an axis theta0 or dtheta0), CAP_ENOMEM, CAP_EREMOTE or CAP_CANCELLED: out then holds the
 * cells finished (a census cell: all its starts) and the catalogue of their runs; the others
 * have status CAP_CANCELLED. */
int basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
               runner_progress cb, void *user);
void basins_result_free(basins_result *r);

#endif
