/*
 * The explorer's internals shared by its files: tui.c (the command, the loop, the run),
 * tui_draw.c (the ncurses drawing), tui_sweep.c (the live sweep thread). The parts without
 * ncurses: the screen model (tui_model.h), the run's record (tui_record.h), the PNG export
 * (tui.h).
 */
#ifndef CAPSULE_TUI_APP_H
#define CAPSULE_TUI_APP_H

#include "preset.h"
#include "sim.h"
#include "sweep.h"
#include "tui.h"
#include "tui_model.h"
#include "tui_record.h"

#include <curses.h>
#include <pthread.h>
#include <stdatomic.h>

#define TIME_PERS 10 /* periods in the time plot */
#define NPC_SHOWN 64 /* Poincare points drawn */

enum {
    CP_OLD = 1,
    CP_MID,
    CP_NEW,
    CP_PC,
    CP_CUR,
    CP_STICK,
    CP_SLIP,
    CP_DIM,
    CP_ERR,
    CP_SWEEP,
    CP_BALL,
    CP_TITLE,
    CP_COUNT
};

typedef struct live_sweep {
    pthread_t th;
    int started;
    atomic_int cancel, finished;
    pthread_mutex_t mx;
    capsule_params base;
    sweep_config cfg;
    int param;
    double from, to;
    int npts;
    int per; /* Poincare values kept per point */
    double *value;
    double *avg;   /* average progression per point, l per period (NAN: not done or failed) */
    double *theta; /* npts x per */
    int *count;    /* values stored per point; -1 not done; -2 failed */
    int ndone, nfailed;
    double t_start, t_end;
} live_sweep;

typedef struct explorer {
    capsule_params p;
    sim_options opt;
    sim *s;
    char preset[128];
    char method[48];
    int utf8, color, bench;
    int changed;                        /* a parameter was changed since the start */
    int exported;                       /* a PNG was written (Cairo's caches to release) */
    int sweep_transient, sweep_periods; /* periods per swept value (--transient, --periods) */
    /* the preset's own sweep (used by `b` on that parameter) */
    int ps_sweep_param;
    double ps_sweep_from, ps_sweep_to;
    int ps_sweep_ic;
    tui_record rec; /* what the screen shows of the run */
    int status;
    double status_tau;
    /* timing */
    double goal;   /* tau the run should have reached */
    double t_meas; /* start of the measuring window */
    double tau_meas;
    int frames_meas;
    double fps, speed_now;
    long frames;
    /* screen */
    tui_ui ui;
    tui_layout L;
    tui_canvas cv_plot, cv_cap, cv_time;
    tui_range rx, ry, rtx, rty, rsy;
    int range_mode; /* plot mode the ranges were made for */
    int time_mode;  /* time plot mode its range was made for */
    char msg[256];
    double msg_until;
    int msg_err;
    live_sweep sw;
    int sweep_live; /* sw holds data */
    /* presets: what `w` saves (the parameters at the last reset and every change since, at
     * the tau it was made), and a loaded preset's timeline being played back */
    preset recp;
    preset playps;
    size_t play_next;
    int playing;
} explorer;

/* Monotonic wall clock, seconds. */
double tui_now(void);
/* Message on the status line for secs seconds (0: until the next message); err in red. */
void tui_msg(explorer *ex, int err, double secs, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Colours (when the terminal has them), the whole screen, the status line's text. */
void tui_init_colors(explorer *ex);
void tui_draw(explorer *ex);
void tui_status_text(explorer *ex, const tui_stats *st, int width, char *out, size_t len);

/* The live sweep of the selected parameter: start (replacing one), cancel and join, free. */
void tui_sweep_start(explorer *ex);
void tui_sweep_stop(live_sweep *w);
void tui_sweep_free(live_sweep *w);

#endif
