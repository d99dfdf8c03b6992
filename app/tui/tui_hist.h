/*
 * The explorer's history, without a terminal: undo and redo of parameter changes (each step
 * remembers the parameters before and after it), the list of single-parameter settings that
 * takes one parameter set to another (what a multi-parameter step records in the run's
 * timeline, so a replay applies the same operations), and the strip of the average
 * progression of each stretch between changes, so a user sees whether a change helped.
 */
#ifndef CAPSULE_TUI_HIST_H
#define CAPSULE_TUI_HIST_H

#include "params.h"

#define TUI_HIST_MAX  128 /* undo steps kept */
#define TUI_CHG_MAX   24  /* settings in one step */
#define TUI_STRIP_MAX 48  /* stretches in the strip */

/* One setting: parameter `param` (table index) to value, as params_set does it. */
typedef struct tui_change {
    int param;
    double value;
} tui_change;

/*
 * The settings that take `from` to `to`, in an order that params_set can apply (the mass
 * base before lambda): at most max, into c; the count is returned and *result is `from` with
 * them applied (equal to `to` unless M, m and lambda disagree by a rounding).
 */
int tui_params_diff(const capsule_params *from, const capsule_params *to, tui_change *c, int max,
                    capsule_params *result);

/* Undo and redo: steps 0..pos-1 can be undone, pos..n-1 redone. */
typedef struct tui_hist {
    capsule_params before[TUI_HIST_MAX], after[TUI_HIST_MAX];
    int n, pos;
} tui_hist;

/* A new step (drops the steps that could be redone; the oldest go when full). */
void tui_hist_push(tui_hist *h, const capsule_params *before, const capsule_params *after);
/* Take back the last step when it ended at `after` (a change that was refused). */
void tui_hist_pop(tui_hist *h, const capsule_params *after);
/* The parameters to go back to (undo) or forward to (redo): 0, or -1 with nothing to do. */
int tui_hist_undo(tui_hist *h, capsule_params *target);
int tui_hist_redo(tui_hist *h, capsule_params *target);

/* A stretch of the run between two changes and its average progression (l per period). */
typedef struct tui_segment {
    char what[48]; /* what started it: "ν 1.3", "reset", "undo" */
    double tau;    /* where it started */
    double avg;    /* its average so far (NAN before a whole period) */
    int n;         /* whole periods it was taken over */
} tui_segment;

typedef struct tui_strip {
    tui_segment seg[TUI_STRIP_MAX];
    int n;
} tui_strip;

/* A new stretch from tau (the oldest goes when full). */
void tui_strip_begin(tui_strip *s, double tau, const char *what);
/* The current stretch's average after n whole periods. */
void tui_strip_update(tui_strip *s, double avg, int n);

#endif
