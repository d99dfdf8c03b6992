/*
 * The explorer's basins view (7): the basins of attraction of the parameters now over the
 * plane of initial states theta0 x theta0' (core/basins.h, with capsule basins' run options),
 * computed on a background thread on a coarse grid first and refined twice, each finished grid
 * replacing the last one on screen: which motion a start leads to, told apart by orbit (the
 * mirror images P1+ and P1- are different attractors there). The job stops at its next run when
 * asked. No terminal.
 */
#ifndef CAPSULE_TUI_BASIN_H
#define CAPSULE_TUI_BASIN_H

#include <pthread.h>

#include "basins.h"
#include "params.h"
#include "tui_job.h"

#define TUI_BASIN_LEVELS 3

typedef struct tui_basin {
    tui_job job;
    pthread_mutex_t mx;
    capsule_params p; /* the parameters it is of */
    basins_config cfg;
    int nx[TUI_BASIN_LEVELS], ny[TUI_BASIN_LEVELS]; /* the grids, coarse to fine */
    int level;           /* the grid being computed (TUI_BASIN_LEVELS: all done) */
    basins_result shown; /* the finest grid finished, when have */
    int have;
    size_t done, total; /* runs of the grid in progress */
    int status;         /* CAP_OK, or the last grid's failure (CAP_ENOMEM, ...) */
    double t_start, t_end;
} tui_basin;

/* Start the basins of p over theta0 in [x0, x1] x theta0' in [y0, y1], the finest grid nx x ny
 * (the coarser ones a quarter and half of it, at least 4 x 3), each cell run with rc and its
 * attractor identified with rc's integration, on `threads` threads. 0, or -1 (nothing started).
 * w must not hold a job (tui_basin_free first). */
int tui_basin_start(tui_basin *w, const capsule_params *p, const run_config *rc, int threads,
                    const double box[4], int nx, int ny);
/* Stop, then release what it holds; -1 when the thread is still busy. */
int tui_basin_free(tui_basin *w, double secs);
/* The attractor entry (its index in shown.cat) of the cell under (theta0, dtheta0), -1 none
 * (outside the box, no grid yet, no attractor); *cell its index. Call with the mutex held. */
int tui_basin_at(const tui_basin *w, double theta0, double dtheta0, int *cell);

#endif
