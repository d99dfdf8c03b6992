/*
 * The plot layer's drawing primitives, shared by the layout, the legend and the drawing
 * (plot_impl.h): axis coordinates (log10 on a log axis) and their place in a laid-out box,
 * colours, dashes, line widths (never under the figure's thinnest), markers and the hatch of
 * tiles.
 */
#include "plot_impl.h"

#include <math.h>

double plot_axis_coord(const axis *a, double v)
{
    if (!a->log)
        return v;
    return v > 0 ? log10(v) : NAN;
}

void plot_set_color(cairo_t *cr, unsigned c, double alpha)
{
    cairo_set_source_rgba(cr, ((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0,
                          (c & 255) / 255.0, alpha);
}

void plot_set_dash(cairo_t *cr, int dash, double w)
{
    double d[4];
    int n = 0;
    switch (dash) {
    case PLOT_DASHED:
        d[0] = 5 * w;
        d[1] = 3 * w;
        n = 2;
        break;
    case PLOT_DOTTED:
        d[0] = 0.01;
        d[1] = 2.2 * w;
        n = 2;
        break;
    case PLOT_DASHDOT:
        d[0] = 5 * w;
        d[1] = 2.2 * w;
        d[2] = 0.01;
        d[3] = 2.2 * w;
        n = 4;
        break;
    default:
        break;
    }
    cairo_set_dash(cr, d, n, 0);
    cairo_set_line_cap(cr, dash == PLOT_DOTTED || dash == PLOT_DASHDOT ? CAIRO_LINE_CAP_ROUND
                                                                       : CAIRO_LINE_CAP_BUTT);
}

double plot_line_width(const fonts *F, double w)
{
    return fmax(w * F->s, F->minw);
}

void plot_marker_path(cairo_t *cr, int m, double x, double y, double r)
{
    switch (m) {
    case PLOT_MARK_SQUARE:
        cairo_rectangle(cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
        break;
    case PLOT_MARK_TRIANGLE:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + r, y + 0.65 * r);
        cairo_line_to(cr, x - r, y + 0.65 * r);
        cairo_close_path(cr);
        break;
    case PLOT_MARK_TRIANGLE_DOWN:
        cairo_move_to(cr, x, y + 1.15 * r);
        cairo_line_to(cr, x + r, y - 0.65 * r);
        cairo_line_to(cr, x - r, y - 0.65 * r);
        cairo_close_path(cr);
        break;
    case PLOT_MARK_PLUS:
        cairo_move_to(cr, x - 1.15 * r, y);
        cairo_line_to(cr, x + 1.15 * r, y);
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x, y + 1.15 * r);
        break;
    case PLOT_MARK_DIAMOND:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    case PLOT_MARK_CROSS:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        break;
    default:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0, 2 * M_PI);
        break;
    }
}

void plot_marker_finish(cairo_t *cr, const plot_style *st, const fonts *F, double alpha)
{
    plot_set_color(cr, st->color, alpha);
    if (st->marker == PLOT_MARK_CROSS || st->marker == PLOT_MARK_PLUS || st->open) {
        cairo_set_line_width(cr, plot_line_width(F, 1.8));
        cairo_stroke(cr);
    } else {
        cairo_fill(cr);
    }
}

void plot_draw_marker(cairo_t *cr, const plot_style *st, const fonts *F, double x, double y)
{
    cairo_set_dash(cr, NULL, 0, 0);
    plot_marker_path(cr, st->marker, x, y, 0.5 * st->size * F->s);
    plot_marker_finish(cr, st, F, st->alpha);
}

double plot_cx(const layout *l, double c)
{
    return l->bx + (c - l->xa.lo) / (l->xa.hi - l->xa.lo) * l->bw;
}

double plot_cy(const layout *l, double c)
{
    return l->by + l->bh - (c - l->ya.lo) / (l->ya.hi - l->ya.lo) * l->bh;
}

double plot_px(const layout *l, double x)
{
    return plot_cx(l, plot_axis_coord(&l->xa, x));
}

double plot_py(const layout *l, double y)
{
    return plot_cy(l, plot_axis_coord(&l->ya, y));
}

void plot_hatch_lines(cairo_t *cr, int hatch, double x, double y, double w, double h, double gap)
{
    if (hatch == PLOT_HATCH_NONE || !(gap > 0))
        return;
    double d = w + h;
    if (hatch == PLOT_HATCH_HORIZ) {
        for (double v = y + 0.5 * gap; v < y + h; v += gap) {
            cairo_move_to(cr, x, v);
            cairo_line_to(cr, x + w, v);
        }
    }
    /* lines x + y = const (rising) and x - y = const (falling), anchored to whole multiples of
     * the gap so that neighbouring areas line up */
    double start = floor((x + y) / gap) * gap;
    for (double c = start;
         (hatch == PLOT_HATCH_DIAG || hatch == PLOT_HATCH_CROSS) && c <= x + y + d; c += gap) {
        cairo_move_to(cr, c - y, y);
        cairo_line_to(cr, c - y - h, y + h);
    }
    start = floor((x - y - h) / gap) * gap;
    for (double c = start;
         (hatch == PLOT_HATCH_BACK || hatch == PLOT_HATCH_CROSS) && c <= x + w - y; c += gap) {
        cairo_move_to(cr, c + y, y);
        cairo_line_to(cr, c + y + h, y + h);
    }
    cairo_stroke(cr);
}

unsigned plot_contrast(unsigned c)
{
    double r = ((c >> 16) & 255) / 255.0, g = ((c >> 8) & 255) / 255.0, b = (c & 255) / 255.0;
    return 0.299 * r + 0.587 * g + 0.114 * b < 0.45 ? 0xFFFFFFu : 0x000000u;
}
