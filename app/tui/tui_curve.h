/*
 * The explorer's curves (V, issue 26): the special points of the branch of
 * the run's orbit in one parameter P, followed in a second one Q as curves in the plane (P, Q)
 * by core/curve.c (curve_run), from the value of P now up to the range's top and then down to
 * its bottom, on a background thread; after every point the curves so far are copied under the
 * mutex for the drawing. No terminal.
 */
#ifndef CAPSULE_TUI_CURVE_H
#define CAPSULE_TUI_CURVE_H

#include <pthread.h>

#include "curve.h"
#include "tui_job.h"
#include "tui_opts.h"

typedef struct tui_curves {
    tui_halves h; /* the job, its lock, P now and its range (h.status: the branch's) */
    capsule_params base;
    curve_config cfg; /* the upward half's (the downward one differs in cont.from, cont.to) */
    double y0[4];     /* the orbit's point at tau = nT at (P, Q) now */
    curve_curve *cv;  /* the curves so far: the upward half's, then the downward half's */
    size_t ncv;
    int nup; /* curves of the upward half */
} tui_curves;

/* The curves' configuration as capsule continue --param P --from v --to hi --param2 Q --from2
 * q->from --to2 q->to would make it with the explorer's options o (v: P's value in p, every
 * special point's curve), its work limit checked: 0, or -1 with the sentence in msg (Q now
 * outside its range, the work refused). */
int tui_curves_config(const tui_opts *o, const capsule_params *p, int param, double hi, int period,
                      const tui_sweep_req *q, curve_config *c, char *msg, size_t len);
/* Start the curves of the period-K orbit through y0 (at tau = nT, at base's P and Q) with
 * configuration c (its cont's param, period and options; param2, from2, to2, start2): P over
 * [lo, hi] from its value in base. 0, or -1 (nothing started). w must hold no job. */
int tui_curves_start(tui_curves *w, const capsule_params *base, const curve_config *c, double lo,
                     double hi, const double y0[4]);
/* Stop (at the next point) and release what it holds, waiting at most secs; -1 when the
 * thread is still busy (nothing released). */
int tui_curves_free(tui_curves *w, double secs);

#endif
