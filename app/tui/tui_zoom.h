/*
 * Zoom, pan and a cursor on one of the explorer's plots, without a terminal: a window in data
 * coordinates that replaces the automatic range once the user zooms or pans, and a cursor
 * whose position is read out. The drawing hands over the map it used (tui_canvas.h) each
 * frame, so keys and the mouse act on what is on screen.
 */
#ifndef CAPSULE_TUI_ZOOM_H
#define CAPSULE_TUI_ZOOM_H

#include "tui_canvas.h"

typedef struct tui_zoom {
    int x_only;            /* zoom and pan the x axis only; y stays automatic (a sweep) */
    int on;                /* a fixed window (else the plot's automatic range) */
    double x0, x1, y0, y1; /* the window, when on */
    int cursor;            /* the cursor is shown */
    double cx, cy;         /* where, in data coordinates */
    tui_map shown;         /* the map of the last frame (set by the drawing) */
    int have_shown;
    int col, row; /* the screen cell of the canvas's top-left (set by the drawing) */
} tui_zoom;

/* Zoom by factor (2: in, 0.5: out) around the cursor, or the middle without one. */
void tui_zoom_by(tui_zoom *z, double factor);
/* Zoom by factor around the data point under the screen cell (col, row). */
void tui_zoom_at(tui_zoom *z, int col, int row, double factor);
/* Pan by fx, fy of the window's width and height (+x right, +y up). */
void tui_zoom_pan(tui_zoom *z, double fx, double fy);
/* Pan by a drag of dcol, drow screen cells (the data follows the pointer). */
void tui_zoom_drag(tui_zoom *z, int dcol, int drow);
/* Back to the automatic range. */
void tui_zoom_fit(tui_zoom *z);
/* The cursor on (in the middle of the window) or off. */
void tui_zoom_cursor_toggle(tui_zoom *z);
/* Move the cursor by dx, dy cells (a cell is 2 x 4 dots); at the edge the window pans. */
void tui_zoom_cursor_move(tui_zoom *z, int dx, int dy);
/* Put the cursor on the screen cell (col, row); 0 if the cell is not on the plot. */
int tui_zoom_cursor_at(tui_zoom *z, int col, int row);
/* Keep the window's x inside [lo, hi] (never wider: zooming out stops at the whole range). */
void tui_zoom_clamp_x(tui_zoom *z, double lo, double hi);
/* The window to draw: the zoomed one, or the automatic one given (y always, with x_only). */
void tui_zoom_window(const tui_zoom *z, double *x0, double *x1, double *y0, double *y1);
/* The drawing's map and the canvas's top-left screen cell, for the next keys and clicks. */
void tui_zoom_shown(tui_zoom *z, const tui_map *m, int col, int row);

#endif
