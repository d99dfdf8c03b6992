/*
 * The explorer's plotting surface without a terminal: a braille dot canvas (2 x 4 dots per
 * cell, each dot a layer number that picks its colour), the map from data to dots, an axis
 * range that does not jump, and nice axis ticks.
 */
#ifndef CAPSULE_TUI_CANVAS_H
#define CAPSULE_TUI_CANVAS_H

#include <stddef.h>

/*
 * A canvas of w x h cells, 2 x 4 dots each (Unicode braille). Each dot holds a layer number
 * (0 = empty); a cell shows the dots set and takes the colour of its highest layer.
 */
typedef struct tui_canvas {
    int w, h;           /* cells */
    unsigned char *dot; /* (2w) x (4h) */
} tui_canvas;

/* A cleared canvas of w x h cells (at least 1 x 1); returns 0 or CAP_ENOMEM. */
int tui_canvas_init(tui_canvas *c, int w, int h);
/* Release the dots. */
void tui_canvas_free(tui_canvas *c);
/* Resize (clears); returns 0 or CAP_ENOMEM. */
int tui_canvas_resize(tui_canvas *c, int w, int h);
/* Every dot empty. */
void tui_canvas_clear(tui_canvas *c);
/* Set dot (px, py), px in [0, 2w), py in [0, 4h) from the top; keeps the higher layer. */
void tui_canvas_set(tui_canvas *c, int px, int py, int layer);
/* A straight line of dots (Bresenham), clipped to the canvas. */
void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer);
/* The same line dashed: dash dots on, dash off (0: solid), the pattern going on from *phase
 * (NULL: from the start) and left there for the next segment of a polyline. */
void tui_canvas_dashed(tui_canvas *c, int x0, int y0, int x1, int y1, int layer, int dash,
                       int *phase);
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
/* A tick's label: as many decimals as the axis's span needs (0.25, 1.5, 412), %e for very
 * large or small values. */
void tui_tick_label(char *buf, size_t len, double v, double span);
/* The widest label of the nice ticks (at most max) of [lo, hi]: the gutter a y axis needs. */
int tui_tick_labels_width(double lo, double hi, int max);
/* An axis range for data that drifts (X): a window about 2.5 times the data's span, a nice
 * width on nice quarters, that stays put while the data is inside and jumps when it leaves
 * (the data then at the end it came from), so the ticks do not slide. */
void tui_range_page(tui_range *r, double lo, double hi);

#endif
