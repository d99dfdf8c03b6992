/*
 * The explorer's session: what `capsule tui` (cmd_tui.c) hands it, and what it hands back.
 * It owns the terminal from start to end and prints nothing; the command does the talking.
 */
#ifndef CAPSULE_TUI_RUN_H
#define CAPSULE_TUI_RUN_H

#include <stddef.h>

#include "params.h"
#include "preset.h"
#include "sim.h"
#include "tui_opts.h"

/* How to start the explorer. */
typedef struct tui_config {
    capsule_params p; /* the parameters to start from */
    tui_opts opts;    /* the run options as given (method, tolerance, transient, ...) */
    const char *name; /* shown in the title: the preset's name, "custom", ... */
    const preset *ps; /* the preset given (its sweep range, its timeline), or NULL */
    int speed;        /* index into the speed table (tui_ui.h), -1 for the default */
    double fps;       /* frames per second */
    double bench;     /* > 0: headless on a virtual 120x36 screen for this many seconds */
    int ascii, mono;  /* ASCII even in a UTF-8 locale; no colours */
} tui_config;

/* What the session ended with. */
typedef struct tui_outcome {
    int signal; /* the signal that ended it (SIGINT, SIGTERM, ...), or 0 */
    /* --bench: the measurement */
    double wall, cpu; /* seconds of wall time and of CPU time */
    double tau;       /* tau simulated */
    double realtime;  /* simulated time per wall time, as a multiple of real time */
    long frames;
    int cols, rows;
    char speed[16]; /* the speed chosen: "1x", "max" */
    int stopped;    /* the run stopped (lift-off, divergence) */
} tui_outcome;

/*
 * Run the explorer until q, a signal or the end of --bench; the terminal is restored on every
 * way out. Returns 0 with *out filled, or -1 with a sentence in err (nothing was shown).
 */
int tui_run(const tui_config *c, tui_outcome *out, char *err, size_t errlen);

#endif
