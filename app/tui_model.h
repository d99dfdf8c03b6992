/*
 * The explorer's screen model, kept apart from ncurses so it can be tested without a
 * terminal: the layout of the panes for a terminal size, the key and mouse handling (a key
 * changes the UI state and the parameters and reports what the main loop must do), the
 * braille canvas the plots are drawn on, nice axis ticks and fixed-width number formatting.
 */
#ifndef CAPSULE_TUI_MODEL_H
#define CAPSULE_TUI_MODEL_H

#include <stddef.h>

#include "params.h"

#define TUI_MIN_COLS 80
#define TUI_MIN_ROWS 24

/* ---- layout ---- */

typedef struct tui_rect {
    int x, y, w, h; /* column, row of the top-left cell; width and height in cells */
} tui_rect;

/* Content areas (inside the borders) of every pane; ok = 0 when the terminal is too small. */
typedef struct tui_layout {
    int ok;
    int cols, rows;
    tui_rect params;   /* parameter panel (left, full height of the upper part) */
    tui_rect plot;     /* phase plot or bifurcation diagram */
    tui_rect capsule;  /* side view, STICK/SLIP, track */
    tui_rect timeplot; /* X(tau) or theta(tau) */
    tui_rect status;   /* one row of numbers */
    tui_rect keys;     /* one row: the keys a newcomer needs, or the edit prompt */
    int sep_row;       /* row of the border between the phase plot and the time plot */
} tui_layout;

/* Compute the layout for a cols x rows terminal. Returns L->ok. */
int tui_layout_compute(int cols, int rows, tui_layout *L);
/* 1 if (col, row) lies in r. */
int tui_rect_contains(const tui_rect *r, int col, int row);

/* ---- keys ---- */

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

/* What a key means outside the value editor. */
enum tui_action {
    TA_NONE = 0,
    TA_QUIT,
    TA_PREV,
    TA_NEXT,
    TA_INC,
    TA_DEC,
    TA_FINER,
    TA_COARSER,
    TA_EDIT,
    TA_PAUSE,
    TA_RESET,
    TA_FASTER,
    TA_SLOWER,
    TA_PLOT_THETA,
    TA_PLOT_X,
    TA_TIME_X,
    TA_TIME_THETA,
    TA_HELP,
    TA_SWEEP,
    TA_CANCEL,
    TA_EXPORT,
    TA_REDRAW,
    TA_FIRST,
    TA_LAST,
    TA_SAVE
};

/* The action bound to a key (TA_NONE for unbound keys). */
int tui_key_action(int key);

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
/* After TE_SAVE found the preset exists: ask whether to overwrite (y saves with force). */
void tui_ui_ask_overwrite(tui_ui *u);
/* The table index of the selected parameter. */
int tui_ui_param(const tui_ui *u);
/* The step of row r (10^step_exp). */
double tui_ui_step(const tui_ui *u, int r);
/* Select the row showing table index `param` (ignored if not a parameter row). */
void tui_ui_select(tui_ui *u, int row);
/* Keep the selection visible in a panel of `height` rows. */
void tui_ui_scroll(tui_ui *u, int height);
/*
 * Handle one key: changes u and p, returns a set of tui_effect. Errors (a value out of range,
 * text that is not a number) leave p unchanged and set TE_MESSAGE with u->msg saying why.
 */
int tui_ui_key(tui_ui *u, capsule_params *p, int key);

enum tui_mouse { TM_CLICK = 1, TM_WHEEL_UP, TM_WHEEL_DOWN };
/* Handle a mouse event at (col, row): a click on a parameter selects it; the wheel over the
 * panel selects the row under the pointer and changes it by its step. */
int tui_ui_mouse(tui_ui *u, capsule_params *p, const tui_layout *L, int col, int row, int what);

/* The help text: every key and what it does (the ? overlay and capsule tui --help). */
const char *const *tui_help_lines(size_t *n);

/* ---- braille canvas ---- */

/*
 * A canvas of w x h cells, 2 x 4 dots each (Unicode braille). Each dot holds a layer number
 * (0 = empty); a cell shows the dots set and takes the colour of its highest layer.
 */
typedef struct tui_canvas {
    int w, h;           /* cells */
    unsigned char *dot; /* (2w) x (4h) */
} tui_canvas;

int tui_canvas_init(tui_canvas *c, int w, int h);
void tui_canvas_free(tui_canvas *c);
/* Resize (clears); returns 0 or CAP_ENOMEM. */
int tui_canvas_resize(tui_canvas *c, int w, int h);
void tui_canvas_clear(tui_canvas *c);
/* Set dot (px, py), px in [0, 2w), py in [0, 4h) from the top; keeps the higher layer. */
void tui_canvas_set(tui_canvas *c, int px, int py, int layer);
/* A straight line of dots (Bresenham), clipped to the canvas. */
void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer);
/* Dot bits of cell (cx, cy) in braille order (U+2800 + bits) and its highest layer. */
unsigned tui_canvas_cell(const tui_canvas *c, int cx, int cy, int *layer);
/* UTF-8 of the braille character with these dot bits (3 bytes + NUL). */
void tui_braille_utf8(unsigned bits, char out[4]);
/* ASCII stand-in for a cell: ' ', '.', '\'' or ':' (lower, upper, both halves). */
char tui_braille_ascii(unsigned bits);

/* Maps data coordinates to dots of a canvas. */
typedef struct tui_map {
    double x0, x1, y0, y1; /* data range shown */
    int pw, ph;            /* dots */
} tui_map;
/* Dot coordinates of (x, y); returns 0 if outside the canvas (the dot is still computed). */
int tui_map_dot(const tui_map *m, double x, double y, int *px, int *py);

/* An axis range that grows at once and shrinks slowly, so plots do not jump. */
typedef struct tui_range {
    double lo, hi;
    int valid;
} tui_range;
/* Feed the data range [lo, hi] of this frame. */
void tui_range_update(tui_range *r, double lo, double hi);

/* Up to max "nice" ticks (1, 2 or 5 times a power of ten) inside [lo, hi]; returns how many. */
int tui_nice_ticks(double lo, double hi, int max, double *ticks);

/* ---- text ---- */

/*
 * Format v right-aligned in exactly width columns with `decimals` digits after the point, so
 * columns of numbers line up on the point; falls back to fewer decimals, then to %e, when it
 * would not fit. Returns buf.
 */
char *tui_fmt_fixed(char *buf, size_t len, double v, int width, int decimals);
/* Format v with sig significant digits in at most width columns (%g style, no jitter of width
 * in the common range). */
char *tui_fmt_short(char *buf, size_t len, double v, int width);
/* Display width of a UTF-8 string (every code point one column, combining marks none). */
int tui_utf8_width(const char *s);
/* Copy s into out, replacing the non-ASCII characters the program uses by ASCII ones. */
void tui_ascii(const char *s, char *out, size_t len);
/* Copy at most `cols` display columns of s into out (UTF-8 aware); returns columns copied. */
int tui_utf8_clip(const char *s, int cols, char *out, size_t len);

#endif
