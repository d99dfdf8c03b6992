/*
 * The explorer's live bifurcation sweep (`b`): sweep_run (core/sweep.h) on a background thread,
 * each finished value copied into arrays the drawing reads under the sweep's mutex. Knows
 * nothing of the explorer: the caller chooses the range and says what happened.
 */
#ifndef CAPSULE_TUI_SWEEP_H
#define CAPSULE_TUI_SWEEP_H

#include <pthread.h>
#include <stdatomic.h>

#include "attractor.h"
#include "params.h"
#include "sweep.h"
#include "tui_job.h"

typedef struct tui_sweep {
    tui_job job; /* the thread; job.cancel stops it, within a step of the values in progress */
    pthread_mutex_t mx;
    capsule_params base;
    sweep_config cfg;
    const sweep_result *res; /* the sweep's points while it runs (the thread's) */
    int param;
    double from, to;
    int npts; /* points: cfg.steps, twice that for both directions (up, then down) */
    int per;  /* Poincare values kept per point */
    double *value;
    signed char *dir; /* +1 computed on the upward pass, -1 on the downward one */
    /* the point's stability: 1 its periodic orbit is stable (every Floquet multiplier inside
     * the unit circle), 0 unstable, -1 not known (no period, or Newton's method failed) */
    signed char *stable;
    char (*attr)[ATTRACTOR_ID_LEN]; /* the point's attractor (its kind, "P1+"); "" none */
    double *avg;   /* average progression per point, l per period (NAN: not done or failed) */
    double *theta; /* npts x per */
    int *count;    /* values stored per point; -1 not done; -2 failed */
    int ndone, nfailed;
    double t_start, t_end; /* tui_now() at the start and the end */
} tui_sweep;

/* What tui_sweep_start can report besides 0. */
enum tui_sweep_status {
    TUI_SWEEP_ENOMEM = 1, /* no memory for the arrays: w holds nothing */
    TUI_SWEEP_ETHREAD     /* the thread did not start: w holds an empty, finished sweep */
};

/* Start sweeping cfg (cfg->steps values of cfg->param from base) on a thread, keeping per
 * Poincare values of each. w must not hold a sweep (tui_sweep_free first). */
int tui_sweep_start(tui_sweep *w, const capsule_params *base, const sweep_config *cfg, int per);
/* If the thread has finished, join it; returns 1 just that once. */
int tui_sweep_reap(tui_sweep *w);
/* Cancel (after the values in progress) and join, waiting at most secs: 0, or -1 when a value
 * in progress has not ended by then (the thread goes on; w is left as it is). */
int tui_sweep_stop(tui_sweep *w, double secs);
/* Stop as above, then release the arrays and the mutex; -1 (nothing released) when the thread
 * is still busy. */
int tui_sweep_free(tui_sweep *w, double secs);

#endif
