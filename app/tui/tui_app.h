/*
 * The explorer's state, shared by its files, in three parts: the run (the model, its
 * integration, record and playback), the view (the terminal, layout, canvases, ranges, keys)
 * and the background jobs (the live sweep, the stability); and what it does to its run
 * (tui_act.c): reset, a parameter change, playback of a preset's timeline, integration toward
 * the goal, saving the run as a preset, the live sweep, the PNG export. The session and its
 * loop are tui_run.c, the drawing tui_draw.h (the screen), tui_panes.h and tui_paint.h; the
 * parts without a terminal are the screen model (tui_model.h), the run's record
 * (tui_record.h), the sweep (tui_sweep.h), the message line (tui_msg.h) and the clock
 * (tui_clock.h).
 */
#ifndef CAPSULE_TUI_APP_H
#define CAPSULE_TUI_APP_H

#include "preset.h"
#include "sim.h"
#include "tui.h"
#include "tui_model.h"
#include "tui_msg.h"
#include "tui_record.h"
#include "tui_motion.h"
#include "tui_stab.h"
#include "tui_sweep.h"

#define TIME_PERS 10 /* periods in the time plot */
#define NPC_SHOWN 64 /* Poincare points drawn */

/* Colour pairs (tui_draw.c sets them up; without colours each has an attribute instead). */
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

/* The run: the model, its integration toward the goal, what it records and plays back. */
typedef struct explorer_run {
    capsule_params p;
    sim_options opt;
    sim *s;
    char preset[128];
    char method[48];
    int changed;    /* a parameter was changed since the start */
    tui_record rec; /* what the screen shows of the run */
    int status;
    double status_tau;
    /* timing */
    double goal;   /* tau the run should have reached */
    double t_meas; /* start of the measuring window */
    double tau_meas;
    int frames_meas;
    double fps, speed_now;
    /* presets: what `w` saves (the parameters at the last reset and every change since, at
     * the tau it was made), and a loaded preset's timeline being played back */
    preset recp;
    preset playps;
    size_t play_next;
    int playing;
    /* the last quantum of the stop grid was cut by a frame's deadline (sim.h CAP_PAUSED) and
     * is finished before anything is applied; off_grid: a change had to be applied between
     * grid points, so a replay of what w saves matches only to rounding */
    int midq, off_grid;
    int rec_stopped; /* the run stopped (lift-off, ...) since the last reset */
    tui_strip strip; /* the average progression of each stretch between changes */
} explorer_run;

/* The view: the terminal, the screen's layout, canvases and ranges, the keys' state. */
typedef struct explorer_view {
    int utf8, color, bench;
    int exported; /* a PNG was written (Cairo's caches to release) */
    tui_ui ui;
    tui_layout L;
    tui_canvas cv_plot, cv_cap, cv_time;
    tui_range rx, ry, rtx, rty, rsy;
    int range_mode;    /* plot mode the ranges were made for */
    double rsy_win[2]; /* the sweep's parameter window its theta range was made for */
    int time_mode;     /* time plot mode its range was made for */
    tui_msgline msg;   /* the status line's message */
} explorer_view;

/* The background jobs: the live sweep and the stability of the run. */
typedef struct explorer_jobs {
    tui_sweep sw;
    int sweep_live;                     /* sw holds data */
    int sweep_threads;                  /* threads of a live sweep */
    int sweep_transient, sweep_periods; /* periods per swept value (--transient, --periods) */
    /* the preset's own sweep (used by `b` on that parameter) */
    int ps_sweep_param;
    double ps_sweep_from, ps_sweep_to;
    int ps_sweep_ic, ps_sweep_steps, ps_sweep_dir;
    tui_stability stab; /* the stability job's answer for the run now (tui_stab.h) */
    tui_motion motion;  /* what the status line says of the motion (tui_motion.h) */
    tui_stab stabw;     /* the background job that finds it */
} explorer_jobs;

typedef struct explorer {
    explorer_run run;
    explorer_view view;
    explorer_jobs jobs;
} explorer;

/* Back to the initial state of the current parameters (the recording starts again). */
void tui_act_reset(explorer *ex);
/* The parameters were changed by a key: apply them from the current state, record it. */
void tui_act_params_changed(explorer *ex);
/* What the last change set, short: "ν 1.3", "ρ 0.9 …" (several). */
void tui_act_change_label(const explorer *ex, char *out, size_t len);
/* The pause key was pressed: the goal starts again from the run; resuming after a stop
 * tries again from where it stopped. */
void tui_act_pause(explorer *ex);
/* Integrate toward ex->run.goal until there or until the wall clock reaches deadline (no call
 * outlives it: a quantum cut short is finished in the next frames). */
void tui_act_integrate(explorer *ex, double deadline);
/* Finish a quantum cut short within secs of wall time: 0 when the run stands on the stop
 * grid, -1 when it does not (still between points, or stopped). */
int tui_act_finish_quantum(explorer *ex, double secs);
/* Save the run as preset ex->view.ui.pname (asks first when it exists). */
void tui_act_save(explorer *ex);
/* Open the sweep form with its defaults (the preset's [sweep], the zoomed range on screen). */
void tui_act_sweep_form(explorer *ex);
/* Start the live sweep the form asked for (ex->view.ui.sweep_req), replacing one. */
void tui_act_sweep(explorer *ex);
/* Stop a running sweep after the values in progress, saying how far it got. */
void tui_act_cancel_sweep(explorer *ex);
/* Write the view as a PNG in the working directory, named on the status line. */
int tui_act_export(explorer *ex);

#endif
