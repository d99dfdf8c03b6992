/*
 * The explorer's drawing on ncurses, in three files: tui_draw.c puts the screen together
 * (frame, title, parameter panel, status line, key bar, help overlay) and sets up the colours;
 * tui_plots.c draws the panes with plots (phase, sweep, capsule, time); tui_paint.c holds what
 * both use (text in the locale's characters, rules, a braille canvas on screen, axes).
 */
#ifndef CAPSULE_TUI_DRAW_H
#define CAPSULE_TUI_DRAW_H

#include <curses.h>
#include <stddef.h>

#include "tui_app.h"

/* ---- tui_draw.c ---- */

/* Colours (when the terminal has them): the CP_* pairs, Okabe-Ito with 256 colours. */
void tui_init_colors(explorer *ex);
/* The whole screen, from the explorer's state and records. */
void tui_draw(explorer *ex);
/* The status line's numbers, joined and cut to width (also the export's caption). */
void tui_status_text(explorer *ex, const tui_stats *st, int width, char *out, size_t len);

/* ---- tui_plots.c, tui_plot_sweep.c, tui_capsule.c: each pane inside its rect of ex->view.L ----
 */

/* Where a plot's canvas goes in its pane: the title row, the canvas, the x axis, its labels;
 * lw columns of y labels on the left. */
typedef struct tui_plot_box {
    int lw, col, row, cw, ch;
} tui_plot_box;
void tui_plot_area(const tui_rect *r, int lw, tui_plot_box *b);
/* The canvas at cw x ch cells, cleared. */
void tui_canvas_fit(tui_canvas *c, int cw, int ch);
/* The cursor of z (when on) as a cross on the plot and its values (names xs, ys) at the end of
 * title_row, ending before column x_end. */
void tui_draw_cursor(explorer *ex, const tui_zoom *z, const tui_plot_box *b, const char *xs,
                     const char *ys, int title_row, int x_end);
/* The phase plot of the last periods (fading) with the Poincare points and the state now. */
void tui_draw_phase(explorer *ex, const tui_stats *st);
/* X(tau) or theta(tau) over the last TIME_PERS periods, amber where stuck, tau ticks. */
void tui_draw_time(explorer *ex);
/* The average progression of each stretch between changes (time pane mode 5). */
void tui_draw_strip(explorer *ex);
/* The live sweep's bifurcation diagram, in the phase plot's place. */
void tui_draw_sweep(explorer *ex);
/* The live sweep's average progression against the parameter, in the time plot's place. */
void tui_draw_sweep_progress(explorer *ex);
/* The capsule on its track with the pendulum, STICK / SLIP, the state and the forces. */
void tui_draw_capsule(explorer *ex);

/* ---- tui_paint.c ---- */

/* Box-drawing pieces: horizontal, vertical, the corners, the tees. */
typedef struct tui_borders {
    const char *h, *v, *tl, *tr, *bl, *br, *lt, *rt, *tt, *bt;
} tui_borders;

/* The borders of the locale: Unicode box drawing, or + - | without UTF-8. */
const tui_borders *tui_borders_of(const explorer *ex);
/* The attribute of colour pair `pair` (bold, dim, reverse stand in without colours). */
attr_t tui_attr(const explorer *ex, int pair, attr_t extra);
/* Text at (row, col), at most maxw columns, converted to ASCII when the locale is not UTF-8. */
void tui_put(const explorer *ex, int row, int col, int maxw, attr_t a, const char *s);
/* The same, printf-style. */
void tui_putf(const explorer *ex, int row, int col, int maxw, attr_t a, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
/* Columns s takes once shown (ASCII conversion included). */
int tui_shown_width(const explorer *ex, const char *s);
/* A horizontal rule on row from column c0 to c1. */
void tui_hrule(const explorer *ex, int row, int c0, int c1, attr_t a);
/* A vertical rule on col from row r0 to r1. */
void tui_vrule(const explorer *ex, int col, int r0, int r1, attr_t a);
/* One character cell. */
void tui_glyph(const explorer *ex, int row, int col, const char *g, attr_t a);
/* A canvas at (row, col); dot layer k takes colour pair pairs[k]; without colours the dots of
 * layer pc_layer (if not 0) are drawn as a bullet. */
void tui_draw_canvas(const explorer *ex, const tui_canvas *c, int row, int col, const int *pairs,
                     int npairs, int pc_layer);
/* Axes around a canvas at (row, col) of cw x ch cells: y ticks with labels in the lw columns
 * to its left, and (xticks) x ticks on the row below with their labels under it, the axis's
 * name (xname, may be NULL) at the right end of that row, never overwritten. */
void tui_draw_axes(const explorer *ex, int row, int col, int cw, int ch, int lw, const tui_map *m,
                   int xticks, const char *xname);

#endif
