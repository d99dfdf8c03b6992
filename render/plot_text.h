/*
 * The plot layer's text and tick-label helpers for other Cairo drawers (the 3D figures draw
 * their labels over an OpenGL image with these): DejaVu Sans, the "_{sub}" / "^{sup}" markup
 * of plot.h, tick values with a true minus sign, and the one rule for the labels of an axis
 * (a common exponent, an offset for a narrow range far from zero, decades on a log axis) that
 * every panel and every 3D box uses.
 */
#ifndef CAPSULE_PLOT_TEXT_H
#define CAPSULE_PLOT_TEXT_H

#include <stddef.h>

#include <cairo.h>

/* How the tick labels of one axis are written. */
typedef struct plot_tickfmt {
    int log;          /* a log axis: ticks are log10 of the values, labels the values */
    double offset;    /* labels are (v - offset) / 10^exp10; offset 0: none */
    int exp10;        /* common exponent, shown once beside the axis */
    int decimals;     /* of the labels */
    int off_decimals; /* of the offset */
} plot_tickfmt;

/*
 * The label rule for ticks t[0..n-1] spaced step apart: labels of at most about 4 significant
 * digits; a common exponent ×10^k when the values are below 1e-3 or from 1e5 in size; an offset
 * (a round value subtracted from every label, shown once) when the range is narrow against its
 * distance from zero, so 0.45276347884, ...86, ...88 read 4, 6, 8 with "×10^{−11} + 0.4527634788".
 */
void plot_tickfmt_of(const double *t, int n, double step, int log, plot_tickfmt *f);
/* Tick value v (log10 of the value on a log axis) as UTF-8 text with a true minus sign. */
void plot_tickfmt_text(const plot_tickfmt *f, double v, char *buf, size_t len);
/* The note shown once beside the axis ("×10^{−3}", "+0.4528", "×10^{−11} + 0.4527634788"), ""
 * when the labels need none. */
void plot_tickfmt_note(const plot_tickfmt *f, char *buf, size_t len);

/* Select DejaVu Sans, bold or regular. */
void plot_text_font(cairo_t *cr, int bold);
/* Advance width of marked-up text at a font size, px. */
double plot_text_width(cairo_t *cr, const char *s, double size);
/* Draw marked-up text with its baseline at y, anchored at x by ax (0 left, 0.5 centre, 1 right). */
void plot_text_draw(cairo_t *cr, const char *s, double size, double x, double y, double ax);
/*
 * Break marked-up text into lines of at most maxw at a font size, at spaces outside the
 * markup's braces, balanced (as few lines as fit, of even length): the start of each line into
 * starts, its length into lens (up to max lines, the last one taking the rest). Returns the
 * number of lines (0 for empty text).
 */
int plot_text_wrap(cairo_t *cr, const char *s, double size, double maxw, const char **starts,
                   size_t *lens, int max);
/* A tick value formatted for ticks spaced step apart (plot_tickfmt_of of that one value). */
void plot_tick_format(double v, double step, char *buf, size_t len);

#endif
