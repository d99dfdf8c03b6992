/*
 * The explorer's drawing primitives on ncurses (tui_paint.c): text in the locale's characters
 * clipped to its columns, rules and glyphs, colour attributes, a braille canvas on screen and
 * the axes around it.
 */
#ifndef CAPSULE_TUI_PAINT_H
#define CAPSULE_TUI_PAINT_H

#include <curses.h>

#include "tui_app.h"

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
