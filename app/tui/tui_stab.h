/*
 * The explorer's live stability (issue 16; core/attractor.h): once the run has settled on a
 * period, a background thread converges to its periodic orbit (Newton's method on the map from
 * the newest Poincare point) and reports the leading Floquet multiplier and the attractor's id
 * and direction; when no period is found, the largest Lyapunov exponent over a few hundred
 * periods. The thread never holds up a frame and stops at the next step when asked (the cancel
 * hook of core's solvers). The job itself (tui_stab_compute) needs no terminal and no thread.
 */
#ifndef CAPSULE_TUI_STAB_H
#define CAPSULE_TUI_STAB_H

#include <stdatomic.h>

#include "attractor.h"
#include "params.h"
#include "sim.h"
#include "tui_job.h"
#include "tui_record.h"

#define TUI_STAB_LYAP_PERIODS 300 /* Benettin's periods when no period is found */

/* What the status line says of the motion's stability (NAN / "" / 0 while not known). */
typedef struct tui_stability {
    int known;                        /* the job answered (for the run and period asked) */
    double multiplier;                /* largest |Floquet multiplier| of the orbit (NAN: none) */
    double lyapunov;                  /* largest exponent per unit tau, no period (NAN: none) */
    char attractor[ATTRACTOR_ID_LEN]; /* the attractor's id, its kind ("P1+"); "" unknown */
    int direction;                    /* its direction of travel: +1, -1, 0 none or unknown */
    int period;                       /* its least period, 0 none */
    int chaotic;                      /* no period and lyapunov > ATTRACTOR_CHAOS */
} tui_stability;

/* The background job and what the explorer last asked of it. */
typedef struct tui_stab {
    tui_job job;
    /* the job: parameters, integration, start at a section tau = nT, the run's period */
    capsule_params p;
    sim_options opt;
    double y0[4];
    int period;
    long gen;
    tui_stability res; /* its result, valid once finished */
    /* the explorer's side (tui_stab_frame): the run's generation (a new one at every change of
     * the parameters or reset), what was asked and the last answer kept */
    tui_stability kept;
    long cur_gen, asked_gen, res_gen, seen_pc;
    int asked_period, res_period;
    capsule_params seen_p;
} tui_stab;

/* Nothing running, nothing known. */
void tui_stab_init(tui_stab *w);
/* The job, synchronously: the attractor reached from y0 (a state at tau = nT) with the run's
 * detected period (0: none, the Lyapunov exponent then). cancel (may be NULL) is asked after
 * every step; a cancelled job leaves out unknown. */
void tui_stab_compute(const capsule_params *p, const sim_options *opt, const double y0[4],
                      int period, int (*cancel)(void *), void *user, tui_stability *out);
/* Start the job on a thread; 0, or -1 when one is still running or the thread did not start. */
int tui_stab_start(tui_stab *w, const capsule_params *p, const sim_options *opt, const double y0[4],
                   int period, long gen);
/*
 * Once a frame, never waiting: a change of p or a reset (rec's Poincare count since a change
 * fell) starts a new generation and cancels a job of the old one; a finished job's answer is
 * kept; when the run's period is known (st->period >= 0, a Poincare point since the change, not
 * stopped) and nothing was asked for this generation and period, a job starts from the newest
 * Poincare point. *shown is the kept answer while it is of this generation and period, else
 * unknown.
 */
void tui_stab_frame(tui_stab *w, const capsule_params *p, const sim_options *opt,
                    const tui_record *rec, const tui_stats *st, int stopped, tui_stability *shown);

#endif
