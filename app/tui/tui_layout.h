/*
 * The explorer's layout: where each pane goes for a terminal size (arithmetic only, no
 * terminal), so it is tested without one.
 */
#ifndef CAPSULE_TUI_LAYOUT_H
#define CAPSULE_TUI_LAYOUT_H

#define TUI_MIN_COLS 80
#define TUI_MIN_ROWS 24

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

/* The capsule's side view on a canvas of pw x ph dots: the scale s (dots per l), the box that
 * holds the pendulum's whole circle (pivot at its middle) standing on the ground line, and the
 * ball for angle theta (theta > 0 leans it backward, to the left). left: dots kept free on the
 * left (the state written beside it). */
typedef struct tui_capsule_geom {
    double s, ground;      /* dots per l; the ground line's dot row */
    double x0, x1, y0, y1; /* the box */
    double px, py;         /* the pivot */
    double bx, by, br;     /* the ball and its radius */
} tui_capsule_geom;
void tui_capsule_geometry(int pw, int ph, double left, double s, double theta, tui_capsule_geom *g);

/* Compute the layout for a cols x rows terminal. Returns L->ok. */
int tui_layout_compute(int cols, int rows, tui_layout *L);
/* 1 if (col, row) lies in r. */
int tui_rect_contains(const tui_rect *r, int col, int row);

#endif
