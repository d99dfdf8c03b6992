/*
 * The explorer's live bifurcation sweep (`b`): sweep_run (core/sweep.h) on a background thread,
 * each finished value copied, as the engine made it, into arrays the drawing, the cursor, the
 * export and the CSV read under the sweep's mutex. The configuration is the caller's
 * (tui_opts_sweep: capsule sweep's with the same options), so each value's attractor is the one
 * capsule sweep finds. Knows nothing of the explorer's screen.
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
    /* point i as sweep_run made it (its value, pass, status, progression, stick share,
     * period, attractor and multiplier), its theta_poincare pointing into theta (npts x per,
     * at most per of them); count[i]: values kept, -1 not done yet, 0 when the run stopped */
    sweep_point *pt;
    double *theta;
    int *count;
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
/* Stop (tui_job_stop on w->job: the values in progress end first), then release the arrays
 * and the mutex; -1 (nothing released) when the thread is still busy. */
int tui_sweep_free(tui_sweep *w, double secs);
/* The finished points, in the engine's order, as a sweep_result of their own (free with
 * sweep_result_free; points not done have done = 0): what the CSV and the figure take. 0, or
 * CAP_ENOMEM. Takes the mutex. */
int tui_sweep_result(tui_sweep *w, sweep_result *out);
/* Among the done points of pass dir (+1 up, -1 down, 0 either) the one whose value is the k-th
 * after (k > 0) or before (k < 0) value v in value order, stopping at the ends; k = 0: the
 * nearest to v. -1 when the pass has no done point. Call with the mutex held. */
int tui_sweep_step(const tui_sweep *w, int dir, double v, int k);

#endif
