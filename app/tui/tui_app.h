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
#include "tui_basin.h"
#include "tui_colour.h"
#include "tui_cont.h"
#include "tui_curve.h"
#include "tui_model.h"
#include "tui_motion.h"
#include "tui_msg.h"
#include "tui_opts.h"
#include "tui_record.h"
#include "tui_stab.h"
#include "tui_strobe.h"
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
    CP_ATTR, /* CP_ATTR + k: attractor colour k (tui_colour.h), TC_COUNT of them */
    CP_COUNT = CP_ATTR + TC_COUNT
};

/* The run: the model, its integration toward the goal, what it records and plays back. */
typedef struct explorer_run {
    capsule_params p;
    sim_options opt;
    tui_opts opts;  /* the options as given, and the settings' changes (opts.rc.opt = opt) */
    double step_to; /* n: the tau a one-period step goes to while paused (0: none) */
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
    tui_range rx, ry, rtx, rty, rsy, rpx, rpy; /* rpx, rpy: the Poincare section's */
    int range_mode;                            /* plot mode the ranges were made for */
    double rsy_win[2]; /* the sweep's parameter window its theta range was made for */
    int time_mode;     /* time plot mode its range was made for */
    tui_msgline msg;   /* the status line's message */
} explorer_view;

/* The background jobs: the live sweep, the continuation, the basins and the stability of the
 * run; and the Poincare section's points. */
typedef struct explorer_jobs {
    tui_sweep sw;
    int sweep_live;         /* sw holds data (kept when its view is left) */
    tui_sweep_req last_req; /* the last sweep asked for (its settings for the next form) */
    int have_req;
    tui_cont cont;
    int cont_live; /* cont holds branches */
    tui_basin basin;
    int basin_live; /* basin holds a job (of basin.p) */
    tui_curves curves;
    int curves_live; /* curves holds curves (in cont's parameter P and curves.cfg.param2) */
    /* the preset's own sweep (used by `b` on that parameter) */
    int ps_sweep_param;
    double ps_sweep_from, ps_sweep_to;
    int ps_sweep_ic, ps_sweep_steps, ps_sweep_dir;
    tui_strobe strobe;       /* the Poincare section (view 6) */
    capsule_params strobe_p; /* the parameters its points are of */
    tui_stability stab;      /* the stability job's answer for the run now (tui_stab.h) */
    tui_motion motion;       /* what the status line says of the motion (tui_motion.h) */
    tui_stab stabw;          /* the background job that finds it */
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
/* TE_START_AT: start from (theta0, theta0') = the UI's start (a click, the cursor's Enter). */
void tui_act_start_at(explorer *ex);
/* TE_STATE_INIT: the state at the last tau = nT becomes the initial state (X0 = 0). */
void tui_act_state_init(explorer *ex);
/* TE_STEP: one forcing period on from the run's tau, then paused. */
void tui_act_step(explorer *ex);
/* TE_SETTINGS: open the settings form on the run's settings, or (when it asked) apply them:
 * the run starts again with the new method and tolerance, the sweeps take the transient. */
void tui_act_settings(explorer *ex);
/* The method as the status line names it: "dop853 1e-11", "rk4 dt 0.0037". */
void tui_act_method_label(explorer *ex);
/* The settings of the run now (for the form, a saved preset). */
void tui_act_settings_now(const explorer *ex, tui_settings *s);
/* Would capsule run refuse the parameters now? 1 with its sentence on the status line (the
 * change is taken back: the UI's last change undone), else 0. */
int tui_act_refuse_work(explorer *ex, const capsule_params *before);

/* The jobs (tui_act_jobs.c). Open the sweep form with its defaults (the last sweep's settings,
 * the preset's [sweep], the zoomed range on screen). */
void tui_act_sweep_form(explorer *ex);
/* Start the live sweep the form asked for (ex->view.ui.sweep_req), replacing one. */
void tui_act_sweep(explorer *ex);
/* Esc on the sweep's or basins' view: stop what runs there (what was done stays), or close. */
void tui_act_cancel(explorer *ex);
/* The upper pane's view changed (TE_VIEW): what it needs (the basins' job, a sweep to show). */
void tui_act_view(explorer *ex);
/* The sweep cursor moved or snaps (TE_SCURSOR); Enter on it (TE_SCURSOR_RUN). */
void tui_act_scursor(explorer *ex);
void tui_act_scursor_run(explorer *ex);
/* TE_CONTINUE: follow the run's orbit in the sweep's or the selected parameter. */
void tui_act_continue(explorer *ex);
/* TE_CURVES_FORM (V): the curves' form, once C's branch has special points to follow. */
void tui_act_curves_form(explorer *ex);
/* TE_CURVES: the special points of that branch as curves against ui.curves_req's parameter. */
void tui_act_curves(explorer *ex);
/* Once a frame: reap finished jobs and say so, keep the basins of the parameters now, feed
 * the Poincare section. */
void tui_act_jobs_frame(explorer *ex);
/* The range the sweep form would offer for parameter i (r->from, r->to). */
void tui_act_sweep_range(explorer *ex, int i, tui_sweep_req *r);
/* The sweep view's parameter: the continuation's when it has branches, else the sweep's;
 * -1 when there is neither. */
int tui_act_view_param(const explorer *ex);
/* 1 when a and b differ at most in the initial state (the same attractors and basins). */
int tui_act_same_dynamics(const capsule_params *a, const capsule_params *b);
/* Stop every job (at exit): 0, or -1 when one does not end within secs. */
int tui_act_jobs_stop(explorer *ex, double secs);

/* The export (tui_act_export.c): TE_EXPORT_BEGIN offers a file name for the view; TE_EXPORT
 * writes ex->view.ui.epath: .png, .svg or .pdf the view as a figure, .csv the sweep. */
void tui_act_export_begin(explorer *ex);
int tui_act_export(explorer *ex);

#endif
