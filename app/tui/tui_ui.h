/*
 * What the explorer's screen remembers besides the run, without a terminal: the rows of the
 * parameter panel and the selection, each row's step, the speed, the plot modes, the value
 * editor and the preset-name prompt, and the mouse. Keys arrive as code points or TK_* values;
 * the command keys are looked up in the key table (tui_keys.h), whose handlers call the
 * functions here. Everything that changes state reports a set of tui_effect for the main loop.
 */
#ifndef CAPSULE_TUI_UI_H
#define CAPSULE_TUI_UI_H

#include <stddef.h>

#include "params.h"
#include "tui_edit.h"
#include "tui_form.h"
#include "tui_hist.h"
#include "tui_layout.h"
#include "tui_setform.h"
#include "tui_zoom.h"

/* Keys other than characters (which are their code points). */
enum tui_key {
    TK_UP = 0x110000,
    TK_DOWN,
    TK_LEFT,
    TK_RIGHT,
    TK_ENTER,
    TK_ESC,
    TK_BACKSPACE,
    TK_RESIZE,
    TK_PGUP,
    TK_PGDN,
    TK_HOME,
    TK_END,
    TK_CTRL_C,
    TK_CTRL_L,
    TK_DELETE
};

/* Effects a key has, for the main loop to carry out (a bit set). */
enum tui_effect {
    TE_NONE = 0,
    TE_PARAMS = 1 << 0, /* parameters changed: continue from the current state */
    TE_RESET = 1 << 1,  /* back to the initial state */
    TE_QUIT = 1 << 2,
    TE_SWEEP = 1 << 3,  /* start the live sweep ui->sweep_req */
    TE_CANCEL = 1 << 4, /* Esc on the sweep view: stop the jobs running there, else close it */
    TE_EXPORT = 1 << 5, /* export the view to ui->epath (ui->export_force: overwrite) */
    TE_REDRAW = 1 << 6, /* repaint everything (layout, plot mode, help) */
    TE_PAUSE = 1 << 7,  /* pause state toggled */
    TE_SPEED = 1 << 8,
    TE_MESSAGE = 1 << 9,       /* ui->msg has something to say */
    TE_SAVE = 1 << 10,         /* save the run as preset ui->pname (ui->save_force: overwrite) */
    TE_SWEEP_FORM = 1 << 11,   /* open the sweep form (the explorer gives its defaults) */
    TE_VIEW = 1 << 12,         /* the upper pane's view changed to ui->plot (jobs it needs) */
    TE_SCURSOR = 1 << 13,      /* the sweep cursor moved: ui->scur.move, .click */
    TE_SCURSOR_RUN = 1 << 14,  /* run at the sweep cursor's point */
    TE_CONTINUE = 1 << 15,     /* follow the run's orbit in a parameter (continuation) */
    TE_START_AT = 1 << 16,     /* start from (ui->start_theta, ui->start_dtheta) */
    TE_STATE_INIT = 1 << 17,   /* the state at the last tau = nT becomes the initial state */
    TE_STEP = 1 << 18,         /* advance one forcing period, then pause */
    TE_SETTINGS = 1 << 19,     /* apply the settings form's ui->set_req */
    TE_CLEAR = 1 << 20,        /* clear the Poincare section's points */
    TE_EXPORT_BEGIN = 1 << 21, /* open the export prompt (the explorer offers a name) */
    TE_CURVES_FORM = 1 << 22,  /* open the curves' form (V; the explorer gives its defaults) */
    TE_CURVES = 1 << 23        /* follow the branch's special points in ui->curves_req */
};

#define TUI_NSPEEDS 15
/* Simulation speed i: multiple of real time (1/8 .. 1024), or 0 for "as fast as possible" (the
 * last). */
double tui_speed_factor(int i);
/* The index of speed f (1: real time), or -1. */
int tui_speed_index(double f);
/* "8x", "1/4x", "max". */
void tui_speed_label(int i, char *buf, size_t len);

/* The upper pane's views (1 2 6 7 8). */
enum tui_plot_mode {
    TP_THETA = 0, /* phase plot theta' against theta */
    TP_X = 1,     /* phase plot X' against X */
    TP_POINCARE,  /* the Poincare section alone, accumulating, a colour per attractor */
    TP_BASINS,    /* the basins of the parameters now over (theta0, theta0') */
    TP_SWEEP      /* the live sweep and the continuation's branches */
};

/* The cursor of the sweep view: on a row of points (0: the upward pass or the only one, 1: the
 * downward pass, 2 + b: branch b of the continuation) at a value; the keys ask the explorer to
 * move it by `move` points of its row (or to the point nearest the click) and it snaps
 * value to the point it lands on. */
typedef struct tui_scursor {
    int on;
    int row;
    double value;
    int idx;     /* a branch row: the point's index along the branch */
    int move;    /* points to move by (+-1, +-10; 0 with `nearest`: snap) */
    int nearest; /* snap to the point nearest (value, or the click) */
    int click;   /* the mouse put it at (ccol, crow) */
    int ccol, crow;
} tui_scursor;

#define TUI_MAXROWS 48
#define TUI_EDITLEN 256 /* a preset's name or a file name */

/* Rows of the parameter panel: a parameter table index, or a section heading. */
typedef struct tui_panel_row {
    int param;           /* table index, or -1 for a heading */
    const char *heading; /* heading text when param < 0 */
} tui_panel_row;

/* Everything the UI remembers besides the simulation. */
typedef struct tui_ui {
    tui_panel_row rows[TUI_MAXROWS];
    int nrows;
    int sel;                   /* selected row (always a parameter row) */
    int top;                   /* first row shown in the panel */
    int step_exp[TUI_MAXROWS]; /* per row: the step is 10^step_exp (log: 10^step_exp decades) */
    int step_log[TUI_MAXROWS]; /* per row: the step multiplies (spans decades: nu, omega) */
    int speed;                 /* index into the speed table */
    int paused;
    int plot;        /* the upper pane's view: enum tui_plot_mode */
    int plot_before; /* the view to go back to from the sweep's (TP_THETA or another) */
    int timeplot;    /* 0: X(tau), 1: theta(tau) */
    int help;
    tui_form form;           /* the sweep's set-up form (b), while open */
    tui_sweep_req sweep_req; /* the sweep asked for (TE_SWEEP), or the one on screen */
    tui_setform setf;        /* the settings form (m), while open */
    tui_settings set_req;    /* what it asked for (TE_SETTINGS) */
    /* zoom, pan and cursor of the phase plot, the sweep's diagram and the basins */
    tui_zoom zphase, zsweep, zbasin;
    tui_scursor scur;
    int refit;                /* 0 was pressed: the plots' automatic ranges start afresh */
    int plane;                /* the sweep's view shows the curves' plane (P, Q), not the diagram */
    tui_sweep_req curves_req; /* TE_CURVES: Q, the second parameter, and its range */
    double start_theta, start_dtheta;      /* TE_START_AT */
    int drag, drag_col, drag_row, dragged; /* a mouse drag on a plot */
    int editing;
    tui_line ed; /* the value being typed */
    /* the last change TE_PARAMS reports: table index and the exact value set (the first of
     * chg), every setting it made (undo or the preset's values may make several), and what
     * made it ("" for a key or the mouse on one parameter, "undo", "redo", "preset values") */
    int last_param;
    double last_value;
    tui_change chg[TUI_CHG_MAX];
    int nchg;
    const char *chg_what;
    tui_hist hist;         /* undo / redo */
    capsule_params origin; /* the values the explorer started with (the preset's) */
    /* the prompt on the key line: enum tui_prompt */
    int prompt;
    tui_line pl;             /* the name being typed */
    char pname[TUI_EDITLEN]; /* the name to save as (the prompt's text at Enter) */
    int save_force;
    char epath[TUI_EDITLEN]; /* the file to export to */
    int export_force;
    int find_hit; /* the find prompt's first match: a panel row, -1 none */
    char msg[256];
} tui_ui;

/* What the key line is asking for. */
enum tui_prompt {
    TPR_NONE = 0,
    TPR_SAVE,        /* the preset's name (w) */
    TPR_OVERWRITE,   /* the preset exists: y / n */
    TPR_EXPORT,      /* the export's file name (e) */
    TPR_EXPORT_OVER, /* the file exists: y / n */
    TPR_FIND         /* a parameter's name (/) */
};

/* Initial UI state for parameters p: first parameter selected, steps from the values. */
void tui_ui_init(tui_ui *u, const capsule_params *p);
/* The table index of the selected parameter. */
int tui_ui_param(const tui_ui *u);
/* The step of row r (10^step_exp). */
double tui_ui_step(const tui_ui *u, int r);
/* Select panel row `row` (ignored if it is not a parameter row). */
void tui_ui_select(tui_ui *u, int row);
/* Keep the selection visible in a panel of `height` rows. */
void tui_ui_scroll(tui_ui *u, int height);
/* Move the selection dir rows (headings skipped; stays put at either end). */
void tui_ui_move(tui_ui *u, int dir);
/* Change the selected parameter by dir steps (a choice cycles): TE_PARAMS, or TE_MESSAGE
 * with u->msg saying why the value is out of range. */
/* A change of parameter i to v (p, from before) made by a key: reported (what: how it was set,
 * or ""), and a step that can be undone; returns TE_PARAMS. */
int tui_ui_one_change(tui_ui *u, const capsule_params *before, const capsule_params *p, int i,
                      double v, const char *what);
int tui_ui_change(tui_ui *u, capsule_params *p, int dir);
/* * on the selected row: log steps (x 10^(10^step_exp) a press) or linear ones. */
int tui_ui_toggle_log(tui_ui *u);
/* Undo / redo the last change, or go back to the values the explorer started with (one step
 * that can be undone): TE_PARAMS with u->chg the settings made, or TE_MESSAGE (nothing to do). */
int tui_ui_undo(tui_ui *u, capsule_params *p);
int tui_ui_redo(tui_ui *u, capsule_params *p);
int tui_ui_origin(tui_ui *u, capsule_params *p);

/* The editor's keys in the explorer's codes (arrows, Home, End, Backspace, Delete). */
extern const tui_line_keys tui_ui_line_keys;
/* Open the value editor on the selected parameter with the shortest text that reads back as
 * its value, selected: typing replaces it, the arrows edit it. */
int tui_ui_edit_begin(tui_ui *u, const capsule_params *p);
/* A key while the value editor is open: line editing (tui_edit.h), Enter sets (TE_PARAMS, or
 * TE_MESSAGE when the text is refused; blanks around it do not count; empty: nothing), Esc
 * cancels. */
int tui_ui_edit_key(tui_ui *u, capsule_params *p, int key);
/* Open the preset-name prompt, offering the last name saved (selected). */
int tui_ui_prompt_begin(tui_ui *u);
/* A key while the prompt is open: the name, Enter (TE_SAVE), Esc; or y / n to overwrite. */
int tui_ui_prompt_key(tui_ui *u, int key);
/* Open the export prompt with the name offered (selected); Enter asks for TE_EXPORT. */
void tui_ui_export_begin(tui_ui *u, const char *name);
/* After TE_EXPORT found the file exists: ask whether to overwrite (y exports with force). */
void tui_ui_ask_export_overwrite(tui_ui *u);
/* Open the find prompt (/): typing shows the first parameter that matches, Enter selects it. */
int tui_ui_find_begin(tui_ui *u);
/* The panel row of the first parameter whose name, symbol or description matches text
 * (case-insensitive; names that start with it first), -1 none. */
int tui_ui_find(const tui_ui *u, const char *text);
/* After TE_SAVE found the preset exists: ask whether to overwrite (y saves with force). */
void tui_ui_ask_overwrite(tui_ui *u);
/* After TE_SAVE was refused for the name itself (a shipped preset's): the prompt again, the
 * name selected, for another one. */
void tui_ui_ask_another_name(tui_ui *u);

/* The zoom of the plot on screen: the sweep's diagram while it is shown, else the phase plot. */
tui_zoom *tui_ui_zoom(tui_ui *u);

enum tui_mouse { TM_CLICK = 1, TM_WHEEL_UP, TM_WHEEL_DOWN, TM_PRESS, TM_DRAG, TM_RELEASE };
/* Handle a mouse event at (col, row): a click on a parameter selects it; the wheel over the
 * panel selects the row under the pointer and changes it by its step. On the plot: the wheel
 * zooms about the pointer, a drag (press, moves, release) pans, a click puts the cursor. */
int tui_ui_mouse(tui_ui *u, capsule_params *p, const tui_layout *L, int col, int row, int what);

#endif
