/*
 * Internals shared by the explorer's files: the recorded run the screen shows and the figures
 * of it (tui_export.c). The command itself is cmd_tui (commands.h).
 */
#ifndef CAPSULE_TUI_H
#define CAPSULE_TUI_H

#include <stddef.h>

#include "params.h"

/* One recorded state on the uniform sampling grid. */
typedef struct tui_sample {
    double tau;
    double y[4];
    int phase;
} tui_sample;

/* What an export draws: the trail (oldest first), the Poincare points, the plot mode. */
typedef struct tui_view {
    const capsule_params *p;
    const char *preset;
    const tui_sample *trail; /* n samples, oldest first */
    size_t ntrail;
    const double (*pc)[4]; /* Poincare points */
    size_t npc;
    int plot;           /* 0: theta-theta', 1: X'-X */
    int timeplot;       /* 0: X(tau), 1: theta(tau) */
    double tau;         /* now */
    double periods;     /* periods shown in the time plot */
    const char *method; /* "dopri5 1e-10" */
    const char *stats;  /* the status line text */
    /* the last change inside the trail (NAN: none): the trail before it is drawn apart and
     * the time plot marks it, so old and new motion are not mixed unmarked */
    double change_tau;
    const char *change_label; /* "ν 1.3" */
    /* the window of the upper plot when the screen's is zoomed (NAN: automatic) */
    double xlim[2], ylim[2];
} tui_view;

/*
 * Write the view through the shared plot layer (render/plot.h), PNG, SVG or PDF by path's
 * extension: the phase plot with its Poincare points above the time plot X(tau) with the
 * stuck intervals shaded. Returns 0, or -1 with a sentence in err.
 */
int tui_export_view(const tui_view *v, const char *path, char *err, size_t errlen);
/* The Poincare section's points (n of them, theta and theta', each with its attractor's id, ""
 * for a transient) in the attractors' colours, with caption; 0, or -1 with a sentence. */
int tui_export_section(const double *th, const double *dth, const char *const *id, size_t n,
                       const char *caption, const char *path, char *err, size_t errlen);
/* Release Cairo's font caches at exit (after an export), so leak checkers stay quiet. */
void tui_export_cleanup(void);

#endif
