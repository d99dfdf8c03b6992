/*
 * The explorer's Poincare section (view 6): the stroboscopic points (theta, theta') at
 * tau = nT of every run since the parameters last changed, accumulating across resets and
 * starts, each run's points after it settled coloured by the attractor it settled on (the
 * transients grey), so starts chosen by hand show which attractor each reaches. Fed from the
 * run's record; no terminal.
 */
#ifndef CAPSULE_TUI_STROBE_H
#define CAPSULE_TUI_STROBE_H

#include "attractor.h"
#include "tui_record.h"

#define TUI_STROBE_MAX  16384 /* points kept (the oldest go) */
#define TUI_STROBE_RUNS 64    /* runs whose attractor is remembered */

typedef struct tui_strobe {
    float th[TUI_STROBE_MAX], dth[TUI_STROBE_MAX];
    int tag[TUI_STROBE_MAX]; /* run * 2, + 1 when the run had settled */
    int n, head;
    long seen, seen_gen; /* the record's points taken (its pc_since) of its count gen */
    int run;             /* the run now */
    char id[TUI_STROBE_RUNS][ATTRACTOR_ID_LEN]; /* run k's attractor (k mod TUI_STROBE_RUNS) */
} tui_strobe;

/* No points, no runs. */
void tui_strobe_clear(tui_strobe *s);
/* A new run (a reset, a start chosen by hand): its points are told apart from the last's. */
void tui_strobe_new_run(tui_strobe *s);
/* Take the record's points since the last call (settled: the run has settled). */
void tui_strobe_feed(tui_strobe *s, const tui_record *r, int settled);
/* The run now settled on attractor id ("" or NULL: none). */
void tui_strobe_name(tui_strobe *s, const char *id);
/* Point k, oldest first: theta, theta', and its attractor ("" for a transient or unknown). */
const char *tui_strobe_point(const tui_strobe *s, int k, double *th, double *dth);

#endif
