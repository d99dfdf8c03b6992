/*
 * Internals of the plot layer shared by its files (render/plot*.c, nothing else): the retained
 * figure (panels holding items with copies of their data), the laid-out geometry of a panel,
 * and the font sizes of a figure.
 *   plot.c         styles, building figures and panels, plot_save
 *   plot_text.c    text with the _{sub} / ^{sup} markup, fonts, tick labels
 *   plot_layout.c  nice ticks, data ranges, margins and box positions
 *   plot_draw.c    drawing a laid-out figure with Cairo
 */
#ifndef CAPSULE_PLOT_IMPL_H
#define CAPSULE_PLOT_IMPL_H

#include <cairo.h>
#include <stddef.h>

#include "plot.h"

#define MAX_PANELS 16
#define MAX_TICKS  64

enum item_kind { IT_LINE, IT_POINTS, IT_BAND, IT_HLINE, IT_VLINE, IT_TEXT };

typedef struct item {
    int kind;
    plot_style st;
    double *x, *y;
    size_t n;
    double a, b;   /* band x0, x1; hline/vline value; text position */
    double dx, dy; /* text offset */
    char *label;   /* legend entry or text */
} item;

struct plot_panel {
    char *xlabel, *ylabel, *title;
    int xfix, yfix;
    double x0, x1, y0, y1;
    int legend;
    item *it;
    size_t n, cap;
    int err;
};

struct plot_figure {
    int w, h, rows, cols, npanels;
    plot_panel p[MAX_PANELS];
    char *caption;
    int letters;
};

/* Geometry of one laid-out panel. */
typedef struct axis {
    double lo, hi;
    double t[MAX_TICKS];
    int nt;
    double step;
    int exp10; /* labels are value / 10^exp10 */
    int decimals;
} axis;

typedef struct layout {
    double bx, by, bw, bh; /* box */
    axis xa, ya;
    double ytickw;
} layout;

typedef struct fonts {
    double s, tick, label, letter, title, legend, caption;
} fonts;

/* Draw the whole figure (white background, panels, caption) onto cr (plot_draw.c). */
void plot_draw_figure(cairo_t *cr, const plot_figure *f);

/* Ranges, ticks and box of every panel of f into L[0..npanels-1] (plot_layout.c). */
void plot_layout_figure(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L);
/* Does the panel show a legend (some labelled item, legend not turned off)? */
int plot_has_legend(const plot_panel *p);
/* Width and height of the panel's legend box, px. */
void plot_legend_size(cairo_t *cr, const fonts *F, const plot_panel *p, double *w, double *h);

/* The font size at which marked-up s fits into max px (size itself when it fits). */
double plot_text_fit(cairo_t *cr, const char *s, double size, double max);
/* Tick value v of axis a as UTF-8 text with a true minus sign (plot_text.c). */
void plot_tick_text(const axis *a, double v, char *buf, size_t len);

#endif
