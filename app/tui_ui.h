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
#include "tui_layout.h"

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
    TK_CTRL_L
};

/* Effects a key has, for the main loop to carry out (a bit set). */
enum tui_effect {
    TE_NONE = 0,
    TE_PARAMS = 1 << 0, /* parameters changed: continue from the current state */
    TE_RESET = 1 << 1,  /* back to the initial state */
    TE_QUIT = 1 << 2,
    TE_SWEEP = 1 << 3,  /* start a live sweep of the selected parameter */
    TE_CANCEL = 1 << 4, /* cancel the sweep */
    TE_EXPORT = 1 << 5,
    TE_REDRAW = 1 << 6, /* repaint everything (layout, plot mode, help) */
    TE_PAUSE = 1 << 7,  /* pause state toggled */
    TE_SPEED = 1 << 8,
    TE_MESSAGE = 1 << 9, /* ui->msg has something to say */
    TE_SAVE = 1 << 10    /* save the run as preset ui->pname (ui->save_force: overwrite) */
};

#define TUI_NSPEEDS 12
/* Simulation speed i: multiple of real time, or 0 for "as fast as possible" (the last). */
double tui_speed_factor(int i);
/* "8x", "max". */
void tui_speed_label(int i, char *buf, size_t len);

#define TUI_MAXROWS 48
#define TUI_EDITLEN 64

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
    int step_exp[TUI_MAXROWS]; /* per row: the step is 10^step_exp */
    int speed;                 /* index into the speed table */
    int paused;
    int plot;     /* 0: theta-theta', 1: X'-X */
    int timeplot; /* 0: X(tau), 1: theta(tau) */
    int help;
    int sweeping; /* a sweep is running or its diagram is on screen */
    int editing;
    char edit[TUI_EDITLEN];
    int edit_len;
    /* the last change TE_PARAMS reports: table index and the exact value set */
    int last_param;
    double last_value;
    /* saving a preset (w): 1 typing its name, 2 asking whether to overwrite */
    int prompt;
    char pname[TUI_EDITLEN];
    int pname_len;
    int pname_fresh; /* the name is the one offered: typing replaces it */
    int save_force;
    char msg[256];
} tui_ui;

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
int tui_ui_change(tui_ui *u, capsule_params *p, int dir);

/* Open the value editor on the selected parameter, with the shortest text that reads back
 * as its value. */
int tui_ui_edit_begin(tui_ui *u, const capsule_params *p);
/* A key while the value editor is open: text, Backspace, Enter sets (TE_PARAMS, or
 * TE_MESSAGE when the text is refused), Esc cancels. */
int tui_ui_edit_key(tui_ui *u, capsule_params *p, int key);
/* Open the preset-name prompt, offering the last name saved. */
int tui_ui_prompt_begin(tui_ui *u);
/* A key while the prompt is open: the name, Enter (TE_SAVE), Esc; or y / n to overwrite. */
int tui_ui_prompt_key(tui_ui *u, int key);
/* After TE_SAVE found the preset exists: ask whether to overwrite (y saves with force). */
void tui_ui_ask_overwrite(tui_ui *u);

enum tui_mouse { TM_CLICK = 1, TM_WHEEL_UP, TM_WHEEL_DOWN };
/* Handle a mouse event at (col, row): a click on a parameter selects it; the wheel over the
 * panel selects the row under the pointer and changes it by its step. */
int tui_ui_mouse(tui_ui *u, capsule_params *p, const tui_layout *L, int col, int row, int what);

#endif
