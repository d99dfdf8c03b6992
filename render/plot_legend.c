/*
 * Legends of the plot layer: the box's size from its entries, its place, and its drawing. An
 * automatic legend goes where it hides least, as matplotlib's "best" does: each of nine places
 * in the box (the corners, the middles of the sides, the centre, in matplotlib's order of
 * preference) is scored by the data under it (line vertices inside, line segments crossing it,
 * points inside, reference lines through it) and the first with the lowest score wins; the
 * layout (plot_layout.c) makes room above the data when even that one hides some.
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <stdlib.h>

int plot_has_legend(const plot_panel *p)
{
    if (p->legend == PLOT_LEGEND_NONE)
        return 0;
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].label && p->it[k].kind != IT_TEXT)
            return 1;
    return 0;
}

void plot_legend_size(cairo_t *cr, const fonts *F, const plot_panel *p, double *w, double *h)
{
    double tw = 0;
    int n = 0;
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].label && p->it[k].kind != IT_TEXT) {
            tw = fmax(tw, plot_text_width(cr, p->it[k].label, F->legend));
            n++;
        }
    *w = tw + 3.6 * F->legend;
    *h = n * 1.35 * F->legend + 0.6 * F->legend;
}

/* Width of one entry set in a row: sample, gap, text, gap to the next. */
static double entry_width(cairo_t *cr, const fonts *F, const item *it)
{
    return 3.0 * F->legend + plot_text_width(cr, it->label, F->legend) + 1.2 * F->legend;
}

/* Lay the entries out in a grid across maxw, row by row, in as many columns as fit, each
 * column as wide as its widest entry: the x offset and row of each labelled item k into xs[k]
 * and rows[k] when they are given; returns the number of rows. */
static int legend_rows(cairo_t *cr, const fonts *F, const plot_panel *p, double maxw, double *xs,
                       int *rows)
{
    enum { MAXCOLS = 8 };
    int n = 0;
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        n += p->it[k].label && p->it[k].kind != IT_TEXT;
    if (n == 0)
        return 0;
    double colw[MAXCOLS];
    int ncols = n < MAXCOLS ? n : MAXCOLS;
    for (; ncols > 1; ncols--) {
        double sum = 0;
        int idx = 0;
        for (int c = 0; c < ncols; c++)
            colw[c] = 0;
        for (size_t k = 0; k < p->n; k++)
            if (p->it[k].label && p->it[k].kind != IT_TEXT) {
                int c = idx++ % ncols;
                colw[c] = fmax(colw[c], entry_width(cr, F, &p->it[k]));
            }
        for (int c = 0; c < ncols; c++)
            sum += colw[c];
        if (sum <= maxw)
            break;
    }
    int idx = 0;
    for (size_t k = 0; k < p->n && xs; k++)
        if (p->it[k].label && p->it[k].kind != IT_TEXT) {
            double x = 0;
            for (int c = 0; c < idx % ncols; c++)
                x += colw[c];
            xs[k] = x;
            rows[k] = idx / ncols;
            idx++;
        }
    return (n + ncols - 1) / ncols;
}

double plot_legend_rows_height(cairo_t *cr, const fonts *F, const plot_panel *p, double maxw)
{
    return legend_rows(cr, F, p, maxw, NULL, NULL) * 1.35 * F->legend + 0.5 * F->legend;
}

/* Does the segment (x0, y0)-(x1, y1) meet the rectangle [rx0, rx1] x [ry0, ry1]? (Liang-Barsky) */
static int segment_meets(double x0, double y0, double x1, double y1, double rx0, double ry0,
                         double rx1, double ry1)
{
    double t0 = 0, t1 = 1, dx = x1 - x0, dy = y1 - y0;
    double p[4] = {-dx, dx, -dy, dy}, q[4] = {x0 - rx0, rx1 - x0, y0 - ry0, ry1 - y0};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double r = q[i] / p[i];
        if (p[i] < 0)
            t0 = fmax(t0, r);
        else
            t1 = fmin(t1, r);
        if (t0 > t1)
            return 0;
    }
    return 1;
}

long plot_legend_cover(const plot_panel *p, const layout *l, double x, double y, double w, double h)
{
    long n = 0;
    double x1 = x + w, y1 = y + h;
    for (size_t k = 0; k < p->n; k++) {
        const item *it = &p->it[k];
        if (it->kind == IT_LINE || it->kind == IT_POINTS || it->kind == IT_TILES) {
            double pxp = NAN, pyp = NAN;
            for (size_t i = 0; i < it->n; i++) {
                double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
                if (!isfinite(X) || !isfinite(Y)) {
                    pxp = pyp = NAN;
                    continue;
                }
                int in = X >= x && X <= x1 && Y >= y && Y <= y1;
                n += in;
                if (it->kind == IT_LINE && !in && isfinite(pxp) &&
                    segment_meets(pxp, pyp, X, Y, x, y, x1, y1))
                    n++;
                pxp = X;
                pyp = Y;
            }
        } else if (it->kind == IT_HLINE) {
            double Y = plot_py(l, it->a);
            n += Y >= y && Y <= y1;
        } else if (it->kind == IT_VLINE) {
            double X = plot_px(l, it->a);
            n += X >= x && X <= x1;
        }
    }
    return n;
}

void plot_legend_place(const plot_panel *p, const fonts *F, layout *l)
{
    double m = 0.5 * F->tick, lw = l->lw, lh = l->lh;
    if (l->legend_below) { /* placed by the layout */
        l->covered = 0;
        return;
    }
    if (l->legend_outside) {
        l->lx = l->bx + l->bw + 0.5 * F->tick;
        l->ly = l->by;
        l->covered = 0;
        return;
    }
    double xl = l->bx + m, xr = l->bx + l->bw - m - lw, xc = l->bx + 0.5 * (l->bw - lw);
    double yt = l->by + m, yb = l->by + l->bh - m - lh, yc = l->by + 0.5 * (l->bh - lh);
    /* matplotlib's order: upper right, upper left, lower left, lower right, right, center
     * left, lower center, upper center, center */
    double cx[9] = {xr, xl, xl, xr, xr, xl, xc, xc, xc};
    double cy[9] = {yt, yt, yb, yb, yc, yc, yb, yt, yc};
    int first = 0, last = 8;
    switch (p->legend) {
    case PLOT_LEGEND_TR:
        last = 0;
        break;
    case PLOT_LEGEND_TL:
        first = last = 1;
        break;
    case PLOT_LEGEND_BL:
        first = last = 2;
        break;
    case PLOT_LEGEND_BR:
        first = last = 3;
        break;
    default:
        break;
    }
    long best = -1;
    for (int c = first; c <= last; c++) {
        long n = plot_legend_cover(p, l, cx[c] - 0.5 * m, cy[c] - 0.5 * m, lw + m, lh + m);
        if (best < 0 || n < best) {
            best = n;
            l->lx = cx[c];
            l->ly = cy[c];
        }
    }
    l->covered = best;
}

void plot_legend_draw(cairo_t *cr, const fonts *F, const plot_panel *p, const layout *l)
{
    double x = l->lx, y = l->ly, lw = l->lw, lh = l->lh;
    double row = 1.35 * F->legend;
    double *xs = NULL, x0 = x;
    int *rows = NULL;
    if (l->legend_below) {
        /* rows of entries, centred under the panels, no frame */
        xs = calloc(p->n ? p->n : 1, sizeof *xs);
        rows = calloc(p->n ? p->n : 1, sizeof *rows);
        if (!xs || !rows) {
            free(xs);
            free(rows);
            return;
        }
        legend_rows(cr, F, p, lw, xs, rows);
        /* centre the block of rows: shift by half the room the widest row leaves */
        double widest = 0;
        plot_text_font(cr, 0);
        for (size_t k = 0; k < p->n; k++)
            if (p->it[k].label && p->it[k].kind != IT_TEXT)
                widest = fmax(widest, xs[k] + entry_width(cr, F, &p->it[k]));
        x0 = l->lx + 0.5 * (lw - widest);
    } else {
        cairo_set_dash(cr, NULL, 0, 0);
        cairo_rectangle(cr, x, y, lw, lh);
        cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_set_line_width(cr, plot_line_width(F, 1.0));
        cairo_stroke(cr);
    }
    double yy = y + 0.3 * F->legend + 0.5 * row;
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++) {
        const item *it = &p->it[k];
        if (!it->label || it->kind == IT_TEXT)
            continue;
        if (l->legend_below) {
            x = x0 + xs[k];
            yy = y + 0.3 * F->legend + (rows[k] + 0.5) * row;
        }
        double sx0 = x + 0.4 * F->legend, sx1 = x + 2.6 * F->legend;
        if (it->kind == IT_BAND) {
            plot_set_color(cr, it->st.color, fmax(it->st.alpha, 0.6));
            cairo_rectangle(cr, sx0, yy - 0.4 * F->legend, sx1 - sx0, 0.8 * F->legend);
            cairo_fill(cr);
        } else if (it->kind == IT_TILES) {
            double sy = yy - 0.45 * F->legend, sw = sx1 - sx0, sh = 0.9 * F->legend;
            cairo_save(cr);
            plot_set_color(cr, it->st.color, 1.0);
            cairo_rectangle(cr, sx0, sy, sw, sh);
            cairo_fill_preserve(cr);
            cairo_clip(cr);
            plot_set_color(cr, plot_contrast(it->st.color), 0.8);
            cairo_set_line_width(cr, plot_line_width(F, it->st.width));
            cairo_set_dash(cr, NULL, 0, 0);
            plot_hatch_lines(cr, it->hatch, sx0, sy, sw, sh, 6.0 * F->s);
            cairo_restore(cr);
            cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
            cairo_set_line_width(cr, plot_line_width(F, 0.5));
            cairo_rectangle(cr, sx0, sy, sw, sh);
            cairo_stroke(cr);
        } else {
            if (it->kind != IT_POINTS) {
                plot_set_color(cr, it->st.color, it->st.alpha);
                double w = plot_line_width(F, it->st.width);
                cairo_set_line_width(cr, w);
                plot_set_dash(cr, it->st.dash, w);
                cairo_move_to(cr, sx0, yy);
                cairo_line_to(cr, sx1, yy);
                cairo_stroke(cr);
            }
            if (it->st.marker != PLOT_MARK_NONE && it->kind != IT_HLINE && it->kind != IT_VLINE) {
                plot_style st = it->st;
                st.alpha = fmax(st.alpha, 0.8);
                st.size = fmax(st.size, 7); /* a dot of a dense cloud, big enough to see */
                plot_draw_marker(cr, &st, F, 0.5 * (sx0 + sx1), yy);
            }
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        plot_text_draw(cr, it->label, F->legend, x + 3.0 * F->legend, yy + 0.36 * F->legend, 0);
        yy += row;
    }
    free(xs);
    free(rows);
}
