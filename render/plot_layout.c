/*
 * Layout of a plot figure: per panel, the data range of its items (or the fixed limits) with a
 * small margin, ticks by the 1-2-5 rule thinned until their labels no longer touch, and the
 * axis box placed inside its grid cell with margins measured from the actual tick labels and
 * titles. The left margins of a column and the top and bottom margins of a row are shared so
 * boxes line up; a second pass redoes the ticks for the final box sizes.
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>

int plot_nice_ticks(double lo, double hi, int max_ticks, double *t, int cap, double *step)
{
    if (!(hi > lo) || !isfinite(lo) || !isfinite(hi) || max_ticks < 2)
        return 0;
    double range = hi - lo;
    int k0 = (int)floor(log10(range)) - 3;
    static const double m[] = {1, 2, 5};
    double st = 0;
    for (int k = k0; k < k0 + 8 && st == 0; k++)
        for (int j = 0; j < 3; j++) {
            double s = m[j] * pow(10.0, k);
            double c = floor(hi / s + 1e-9) - ceil(lo / s - 1e-9) + 1;
            if (c <= max_ticks) {
                st = s;
                break;
            }
        }
    if (st == 0)
        return 0;
    int n = 0;
    for (double v = ceil(lo / st - 1e-9) * st; v <= hi + st * 1e-9 && n < cap; v += st) {
        double r = round(v / st) * st; /* no drift */
        t[n++] = fabs(r) < st * 1e-9 ? 0.0 : r;
    }
    if (step)
        *step = st;
    return n;
}

/* Scale (x 10^k for very large or small values) and decimals of an axis's tick labels. */
static void axis_format(axis *a)
{
    double big = 0;
    for (int i = 0; i < a->nt; i++)
        big = fmax(big, fabs(a->t[i]));
    a->exp10 = 0;
    if (big >= 1e5 || (big > 0 && big < 1e-3))
        a->exp10 = (int)floor(log10(big));
    double s = a->step / pow(10.0, a->exp10);
    int d = (int)ceil(-log10(s) - 1e-9);
    a->decimals = d > 0 ? d : 0;
}

/* The data range of a panel along x or y, with a 4% margin (a degenerate range widened). */
static void data_range(const plot_panel *p, int want_y, double *lo, double *hi)
{
    double a = INFINITY, b = -INFINITY;
    for (size_t k = 0; k < p->n; k++) {
        const item *it = &p->it[k];
        if (it->kind == IT_LINE || it->kind == IT_POINTS) {
            const double *v = want_y ? it->y : it->x;
            for (size_t i = 0; i < it->n; i++)
                if (isfinite(v[i]) && isfinite(want_y ? it->x[i] : it->y[i])) {
                    a = fmin(a, v[i]);
                    b = fmax(b, v[i]);
                }
        } else if ((it->kind == IT_HLINE && want_y) || (it->kind == IT_VLINE && !want_y)) {
            a = fmin(a, it->a);
            b = fmax(b, it->a);
        } else if (it->kind == IT_BAND && !want_y) {
            a = fmin(a, it->a);
            b = fmax(b, it->b);
        }
    }
    if (!(a <= b)) {
        a = 0;
        b = 1;
    }
    if (b - a < 1e-12 * fmax(1.0, fabs(a))) {
        double d = fabs(a) > 0 ? 0.1 * fabs(a) : 1.0;
        a -= d;
        b += d;
    } else {
        double pad = 0.04 * (b - a);
        a -= pad;
        b += pad;
    }
    *lo = a;
    *hi = b;
}

/* Ticks for an axis of `pixels` length that do not collide: min_gap(label) px between labels. */
static void axis_ticks(cairo_t *cr, const fonts *F, axis *a, double pixels, int horizontal)
{
    for (int max = 8; max >= 2; max--) {
        a->nt = plot_nice_ticks(a->lo, a->hi, max, a->t, MAX_TICKS, &a->step);
        axis_format(a);
        if (a->nt < 2)
            return;
        double need;
        if (horizontal) {
            double wmax = 0;
            char b[64];
            plot_text_font(cr, 0);
            for (int i = 0; i < a->nt; i++) {
                plot_tick_text(a, a->t[i], b, sizeof b);
                wmax = fmax(wmax, plot_text_width(cr, b, F->tick));
            }
            need = wmax + 0.8 * F->tick;
        } else
            need = 1.8 * F->tick;
        if (a->step / (a->hi - a->lo) * pixels >= need)
            return;
    }
}

static double ytick_width(cairo_t *cr, const fonts *F, const axis *a)
{
    double w = 0;
    char b[64];
    plot_text_font(cr, 0);
    for (int i = 0; i < a->nt; i++) {
        plot_tick_text(a, a->t[i], b, sizeof b);
        w = fmax(w, plot_text_width(cr, b, F->tick));
    }
    return w;
}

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

void plot_layout_figure(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L)
{
    double caph = f->caption ? 1.9 * F->caption : 0;
    double cw = (double)f->w / f->cols, ch = (f->h - caph) / f->rows;
    double left[MAX_PANELS], bottom[MAX_PANELS], top[MAX_PANELS], right[MAX_PANELS];
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < f->npanels; i++) {
            const plot_panel *p = &f->p[i];
            layout *l = &L[i];
            if (pass == 0) {
                if (p->xfix) {
                    l->xa.lo = p->x0;
                    l->xa.hi = p->x1;
                } else
                    data_range(p, 0, &l->xa.lo, &l->xa.hi);
                if (p->yfix) {
                    l->ya.lo = p->y0;
                    l->ya.hi = p->y1;
                } else
                    data_range(p, 1, &l->ya.lo, &l->ya.hi);
                l->bw = cw * 0.75;
                l->bh = ch * 0.7;
            }
            axis_ticks(cr, F, &l->xa, l->bw, 1);
            axis_ticks(cr, F, &l->ya, l->bh, 0);
            l->ytickw = ytick_width(cr, F, &l->ya);
            left[i] = 0.5 * F->label + (p->ylabel ? 1.3 * F->label : 0) + l->ytickw + 0.5 * F->tick;
            bottom[i] =
                0.5 * F->tick + 1.2 * F->tick + (p->xlabel ? 1.5 * F->label : 0) + 0.4 * F->label;
            int head = (f->letters || p->title);
            top[i] = head ? 1.9 * F->letter : 1.0 * F->tick;
            if (l->ya.exp10)
                top[i] = fmax(top[i], 1.8 * F->tick);
            right[i] = 1.2 * F->tick;
            if (l->xa.exp10)
                right[i] += 3.0 * F->tick;
            if (plot_has_legend(p) && p->legend == PLOT_LEGEND_OUTSIDE) {
                double lw, lh;
                plot_legend_size(cr, F, p, &lw, &lh);
                right[i] += lw + 0.5 * F->tick;
            }
        }
        /* share margins along columns and rows */
        for (int i = 0; i < f->npanels; i++) {
            int r = i / f->cols, c = i % f->cols;
            double lm = 0, bm = 0, tm = 0;
            for (int j = 0; j < f->npanels; j++) {
                if (j % f->cols == c)
                    lm = fmax(lm, left[j]);
                if (j / f->cols == r) {
                    bm = fmax(bm, bottom[j]);
                    tm = fmax(tm, top[j]);
                }
            }
            layout *l = &L[i];
            l->bx = c * cw + lm;
            l->by = r * ch + tm;
            l->bw = fmax(10, cw - lm - right[i]);
            l->bh = fmax(10, ch - tm - bm);
        }
    }
}
