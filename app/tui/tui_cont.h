/*
 * The explorer's continuation (C): the branch of the orbit the run has settled on, followed in
 * one parameter by core/continue.c (cont_run) on a background thread, from the value now up to
 * the range's top and then down to its bottom, with the branches it meets (period doublings,
 * pitchforks) and their special points. After every point the branches found so far are copied
 * under the mutex, so the drawing and the cursor see them grow; the job stops at the next point
 * when asked. No terminal.
 */
#ifndef CAPSULE_TUI_CONT_H
#define CAPSULE_TUI_CONT_H

#include <pthread.h>

#include "continue.h"
#include "params.h"
#include "sim.h"
#include "tui_job.h"

typedef struct tui_cont {
    tui_halves h; /* the job, its lock, the value now and the range (h.status: cont_run's) */
    capsule_params base;
    cont_config cfg; /* the upward half's (the downward one differs in from, to) */
    double y0[4];    /* the orbit's point at tau = nT at the value now */
    int param, period;
    cont_result shown; /* the upward half's branches, then the downward half's */
    int nup;           /* branches of the upward half in shown */
} tui_cont;

/* Start following the period-K orbit through y0 (a state at tau = nT, at param = its value in
 * base) in param over [lo, hi], with integration opt. 0, or -1 (nothing started: a bad range,
 * no memory, no thread). w must not hold a job (tui_cont_free first). */
int tui_cont_start(tui_cont *w, const capsule_params *base, int param, double lo, double hi,
                   const double y0[4], int period, const sim_options *opt);
/* Stop, then release what it holds; -1 (nothing released) when the thread is still busy. */
int tui_cont_free(tui_cont *w, double secs);
/* A copy of the branches so far, for a figure (free with cont_result_free). 0 or CAP_ENOMEM. */
int tui_cont_copy(tui_cont *w, cont_result *out);
/* The points and special points of every branch so far. */
size_t tui_cont_points(const tui_cont *w);

#endif
