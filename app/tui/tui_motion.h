/*
 * What the status line says of the motion, from one source (issue 23.1): the run's record says
 * whether it has settled (the convergence test of capsule run, tui_record.h), the live stability
 * job what it has settled on (tui_stab.h); tui_motion_of joins them so that the period, the
 * multiplier and the attractor's name come from the same answer and never contradict each
 * other, and a run that is still settling says so (with its residual, its contraction per
 * period and the periods it expects to need) instead of "no period". No terminal.
 */
#ifndef CAPSULE_TUI_MOTION_H
#define CAPSULE_TUI_MOTION_H

#include <stddef.h>

#include "tui_record.h"
#include "tui_stab.h"

enum tui_motion_state {
    TMO_SETTLING = 0, /* the convergence test has not decided */
    TMO_PENDING,      /* settled on a period; the stability job has not answered yet */
    TMO_PERIODIC,     /* its periodic orbit, multipliers and attractor (the job's answer) */
    TMO_NOORBIT,      /* settled on a period, but Newton's method found no orbit there */
    TMO_NOPERIOD,     /* no period: nothing converged (the largest exponent once known) */
    TMO_NOLIN,        /* friction = sign: a period, but no stick events to linearise */
    TMO_STOPPED       /* the run stopped (lift-off, divergence) */
};

typedef struct tui_motion {
    int state;  /* enum tui_motion_state */
    int period; /* the job's least period when it answered, else the record's; 0 none */
    double multiplier, lyapunov;
    char attractor[ATTRACTOR_ID_LEN];
    int direction, chaotic;
    double residual, q, eta; /* settling: the convergence test's estimates (NAN: none yet) */
    long since;              /* periods since the change */
} tui_motion;

/* The motion from the record's stats st and the stability job's answer b (tui_stab_frame's
 * `shown`), with the run's friction mode and whether it stopped. */
void tui_motion_of(const tui_stats *st, const tui_stability *b, int friction, int stopped,
                   tui_motion *m);
/* The status line's piece: compact for 80 columns (else the full sentence), UTF-8 symbols or
 * ASCII; cut to TUI_MOTION_WIDTH (compact: TUI_MOTION_COMPACT) columns, which every text but
 * an unusual one (a period over 99) fits. */
#define TUI_MOTION_WIDTH   42
#define TUI_MOTION_COMPACT 22
void tui_motion_text(const tui_motion *m, int compact, int utf8, char *out, size_t len);

#endif
