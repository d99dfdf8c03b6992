/*
 * Internals of the plot layer shared by its files (render/plot*.c, nothing else): the retained
 * figure (panels holding items with copies of their data), the laid-out geometry of a panel,
 * and the font sizes of a figure.
 *   plot.c         styles, building figures and panels, plot_save
 *   plot_text.c    text with the _{sub} / ^{sup} markup, fonts, tick labels
 *   plot_layout.c  nice ticks, log axes, data ranges, margins and box positions
 *   plot_prim.c    axis coordinates, colours, dashes, line widths, markers
 *   plot_legend.c  legend size, placement (the position that hides the least data) and drawing
 *   plot_draw.c    drawing a laid-out figure with Cairo
 * Each file uses only those listed above it (plot.c uses them all).
 *
 * Drawing units: a screen figure (plot_new) is drawn in pixels and its sizes scale with the
 * figure; a print figure (plot_new_print) is drawn in points at fixed type sizes, and its PNG is
 * the same drawing scaled by dpi/72.
 */
#ifndef CAPSULE_PLOT_IMPL_H
#define CAPSULE_PLOT_IMPL_H

#include <cairo.h>
#include <stddef.h>

#include "plot.h"
#include "plot_text.h"

#define MAX_PANELS 16
#define MAX_TICKS  64

enum item_kind { IT_LINE, IT_POINTS, IT_BAND, IT_HLINE, IT_VLINE, IT_TEXT, IT_TILES };

typedef struct item {
    int kind;
    plot_style st;
    double *x, *y;
    size_t n;
    double a, b;   /* band x0, x1; hline/vline value; text position; tile width, height */
    int hatch;     /* tiles: enum plot_hatch */
    double dx, dy; /* text offset */
    char *label;   /* legend entry or text */
} item;

struct plot_panel {
    char *xlabel, *ylabel, *title;
    int xfix, yfix;
    double x0, x1, y0, y1;
    int xlog, ylog;
    int legend;
    item *it;
    size_t n, cap;
    int err;
};

struct plot_figure {
    double w, h; /* drawing units: px (screen) or pt (print) */
    double dpi;  /* print figures: the PNG's resolution; 0: a screen figure */
    int rows, cols, npanels;
    plot_panel p[MAX_PANELS];
    char *caption;
    int letters;
};

/* Geometry of one laid-out axis. On a log axis lo, hi and the ticks are log10 of the values. */
typedef struct axis {
    double lo, hi;
    int log;
    double t[MAX_TICKS];
    int nt;
    double step;
    double minor[MAX_TICKS]; /* log axes: the 2..9 x 10^k between the labelled ticks */
    int nminor;
    plot_tickfmt fmt;
} axis;

typedef struct layout {
    double bx, by, bw, bh; /* box */
    axis xa, ya;
    double ytickw;
    /* the legend: where it goes (outside: right of the box), its size, the data it covers */
    int has_legend, legend_outside, legend_below;
    double lx, ly, lw, lh;
    long covered;
} layout;

typedef struct fonts {
    double s;       /* drawing units per style unit (plot_style sizes) */
    double minw;    /* the thinnest line drawn: 0.5 pt in print, none on screen */
    double minfont; /* titles shrink to fit down to this: 8 pt in print, no limit on screen */
    double tick, label, letter, title, legend, caption;
} fonts;

/* Draw the whole figure (white background, panels, caption) onto cr (plot_draw.c). */
void plot_draw_figure(cairo_t *cr, const plot_figure *f);

/* The fonts and line scale of a figure (plot_layout.c). */
void plot_fonts(const plot_figure *f, fonts *F);
/* The caption's lines at the figure's width; returns their count. */
int plot_caption_lines(cairo_t *cr, const plot_figure *f, const fonts *F, const char **starts,
                       size_t *lens, int max);
/* Ranges, ticks, boxes and legends of every panel of f into L[0..npanels-1]. */
void plot_layout_figure(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L);

/* Does the panel show a legend (some labelled item, legend not turned off)? (plot_legend.c) */
int plot_has_legend(const plot_panel *p);
/* Width and height of the panel's legend box. */
void plot_legend_size(cairo_t *cr, const fonts *F, const plot_panel *p, double *w, double *h);
/* Height of the panel's legend set in rows across width maxw (PLOT_LEGEND_BELOW). */
double plot_legend_rows_height(cairo_t *cr, const fonts *F, const plot_panel *p, double maxw);
/* Place the legend of laid-out panel p in l (lx, ly, covered): its fixed corner, or the one of
 * nine positions that covers the least data (ties: the first in matplotlib's order). */
void plot_legend_place(const plot_panel *p, const fonts *F, layout *l);
/* How much data of panel p the rectangle (x, y, w, h) covers: line vertices and segments
 * crossing it, points inside it, reference lines through it. */
long plot_legend_cover(const plot_panel *p, const layout *l, double x, double y, double w,
                       double h);
/* Draw the placed legend. */
void plot_legend_draw(cairo_t *cr, const fonts *F, const plot_panel *p, const layout *l);

/* Axis coordinate of data value v: log10(v) on a log axis (NaN for v <= 0), else v
 * (plot_prim.c). */
double plot_axis_coord(const axis *a, double v);
/* Screen position of data x (y) in laid-out panel l, and of an axis coordinate c. */
double plot_px(const layout *l, double x);
double plot_py(const layout *l, double y);
double plot_cx(const layout *l, double c);
double plot_cy(const layout *l, double c);
/* Colour, dash and the line width of a style width (at least F->minw). */
void plot_set_color(cairo_t *cr, unsigned c, double alpha);
void plot_set_dash(cairo_t *cr, int dash, double w);
double plot_line_width(const fonts *F, double w);
/* The path of marker m of radius r at (x, y); fill or stroke the path made, in st at alpha;
 * one marker of style st centred at (x, y). */
void plot_marker_path(cairo_t *cr, int m, double x, double y, double r);
void plot_marker_finish(cairo_t *cr, const plot_style *st, const fonts *F, double alpha);
void plot_draw_marker(cairo_t *cr, const plot_style *st, const fonts *F, double x, double y);

/* The hatch lines of pattern `hatch` over the current clip region, spaced `gap`, in the
 * current source and line width, within the rectangle (x, y, w, h) (plot_prim.c). */
void plot_hatch_lines(cairo_t *cr, int hatch, double x, double y, double w, double h, double gap);
/* Black or white, whichever stands out on colour c (by its luminance). */
unsigned plot_contrast(unsigned c);

/* The font size at which marked-up s fits into max px (size itself when it fits). */
double plot_text_fit(cairo_t *cr, const char *s, double size, double max);

#endif
