/*
 * What the explorer remembers of its run, apart from the screen: the state sampled on a uniform
 * grid (SPP samples per forcing period, for the fading trail and the time plot), the Poincare
 * points at tau = nT with the time stuck in each period, and the averages of docs/MODEL.md 5 taken
 * over them. It watches a sim through core's step observer (observe.h), which takes the
 * samples and the Poincare points; pure C, no terminal, so it is tested against analysis_run
 * (tests/test_tui.c).
 */
#ifndef CAPSULE_TUI_RECORD_H
#define CAPSULE_TUI_RECORD_H

#include <stddef.h>

#include "converge.h"
#include "energy.h"
#include "observe.h"
#include "params.h"
#include "sim.h"
#include "tui.h"

#define TUI_RING 8192 /* recorded samples */
#define TUI_SPP  100  /* samples per forcing period */
#define TUI_NPC  512  /* Poincare points kept */
#define TUI_WIN  50   /* periods the averages are taken over */

typedef struct tui_record {
    observe obs; /* samples every T/TUI_SPP and the Poincare points, into the rings below */
    double T;    /* forcing period of the recorded parameters */
    tui_sample ring[TUI_RING];
    size_t rhead, rn;
    double pc[TUI_NPC][4], pc_tau[TUI_NPC], pc_stick[TUI_NPC];
    size_t pchead, pcn;
    long pc_since; /* Poincare points since the last change or reset */
    long gen;      /* resets and changes so far (a new count of pc_since each) */
    /* has the run settled? core/converge.c on the Poincare points since the change, as the
     * transient of capsule run ends (docs/MODEL.md 5): conv_tol (0: ANALYSIS_CONV_TOL), and
     * the fixed count and the longest wait of analysis_run (0: 100 and ANALYSIS_TRANSIENT_MAX) */
    converge cv;
    double conv_tol;
    int settle_min, settle_max;
    int cycle;     /* the cycle it converged to since the change (kept once found), 0: not yet */
    int gave_up;   /* the test gave up (kept until the next change) */
    energy_acc en; /* the energy integrals of the period under way (core/energy.c) */
    energy_period last; /* the last period's account since the change (valid 0: none) */
    int en_n;           /* periods closed since the change: the first may be part of one */
} tui_record;

typedef struct tui_stats {
    int n;        /* periods averaged (0: not one yet) */
    double avg;   /* average progression, l per period (NAN when n = 0) */
    double stick; /* share of those periods spent stuck */
    /* the period: the cycle the Poincare map converged to; once the convergence test has given
     * up as analysis_run does (nothing contracts after settle_min periods, or the tolerance is
     * out of reach within settle_max) the period the newest points repeat with (0: none);
     * -1 while it settles */
    int period;
    /* the least period the newest points repeat with (analysis_detect_period, as capsule run
     * names the period of a converged cycle: a 7-cycle of a period-1 orbit is period 1); 0:
     * none or still settling */
    int least;
    int settling;         /* 1: the convergence test has not decided yet */
    int converged;        /* 1: period is a converged cycle */
    double residual;      /* its estimated distance to the cycle (converge.h; NAN: no estimate) */
    double q;             /* the contraction per cycle of that estimate (NAN: none) */
    double eta;           /* periods it still expects to need (HUGE_VAL: nothing contracts) */
    long since;           /* Poincare points since the change */
    energy_period energy; /* the last whole period's energy account (valid 0: none yet) */
} tui_stats;

/* Start afresh at (tau, y) in `phase` (tau should be a multiple of T, as after a reset). */
void tui_record_reset(tui_record *r, const capsule_params *p, double tau, const double y[4],
                      int phase);
/* The parameters changed at tau (T may have): next Poincare time, averages start again. */
void tui_record_retime(tui_record *r, const capsule_params *p, double tau);
/* Step observer for sim_advance_to (user = the record). */
int tui_record_on_step(void *user, const sim *s, double t0, double t1);
/* Sample / Poincare point k back from the newest (0 = newest). */
const tui_sample *tui_record_sample(const tui_record *r, size_t k);
const double *tui_record_pc(const tui_record *r, size_t k);
/* Samples covering the last `periods` periods; Poincare points since the change, at most max. */
size_t tui_record_trail(const tui_record *r, double periods);
size_t tui_record_npc(const tui_record *r, size_t max);
/* Averages over the last TUI_WIN periods since the change, and whether the run has settled:
 * the converged cycle, or once the test gave up the period of the newest Poincare points
 * (windows of 8, 16, 32, 64, smallest first). */
void tui_record_stats(const tui_record *r, tui_stats *st);

#endif
