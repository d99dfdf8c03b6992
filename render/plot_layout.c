/*
 * Layout of a plot figure: per panel, the data range of its items (or the fixed limits) with a
 * small margin, in log10 on a log axis; ticks by the 1-2-5 rule (decades, with 2 and 5 between
 * them when there are few, on a log axis) thinned until their labels no longer touch; the
 * labels' exponent or offset (plot_tickfmt_of); and the axis box placed inside its grid cell
 * with margins measured from the actual tick labels, notes and titles. The left margins of a
 * column and the top and bottom margins of a row are shared so boxes line up; a second pass
 * redoes the ticks for the final box sizes. Then each legend is placed (plot_legend.c); where
 * an automatic one would hide data, the layout is redone with room above the data (or, with a
 * fixed y range or a legend too tall for that, with the legend right of the box). The type
 * sizes of a figure (fixed points in print, scaled on screen) and its caption's lines are here
 * too, since the layout measures with them.
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <string.h>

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

/* Ticks of a log axis (lo, hi in log10): every decade, or every 2nd, 5th ... when they would
 * be more than max; with 2 and 5 x 10^k labelled too when fewer than 3 decades show, and the
 * unlabelled 2..9 x 10^k as minor ticks. */
static void log_ticks(axis *a, int max)
{
    a->nt = a->nminor = 0;
    int k0 = (int)ceil(a->lo - 1e-9), k1 = (int)floor(a->hi + 1e-9);
    int nd = k1 - k0 + 1, every = 1;
    while (nd / every > max && every < 100)
        every = every == 1 ? 2 : every == 2 ? 5 : 2 * every;
    int dense = nd < 3;
    for (int k = (int)floor(a->lo); k <= (int)ceil(a->hi); k++)
        for (int m = 1; m <= 9; m++) {
            double v = k + log10((double)m);
            if (v < a->lo - 1e-9 || v > a->hi + 1e-9)
                continue;
            int major =
                m == 1 ? (((k % every) + every) % every == 0) : (dense && (m == 2 || m == 5));
            if (major && a->nt < MAX_TICKS)
                a->t[a->nt++] = v;
            else if (!major && every == 1 && a->nminor < MAX_TICKS)
                a->minor[a->nminor++] = v;
        }
    a->step = every;
    plot_tickfmt_of(a->t, a->nt, 1, 1, &a->fmt);
}

/* The data range of a panel along x or y (in axis coordinates: log10 on a log axis), with a 4%
 * margin (a degenerate range widened); headroom: that share of the range added on top. */
static void data_range(const plot_panel *p, int want_y, int log, double headroom, double *lo,
                       double *hi)
{
    double a = INFINITY, b = -INFINITY;
    axis ax = {.log = log};
    for (size_t k = 0; k < p->n; k++) {
        const item *it = &p->it[k];
        if (it->kind == IT_LINE || it->kind == IT_POINTS) {
            const double *v = want_y ? it->y : it->x, *o = want_y ? it->x : it->y;
            for (size_t i = 0; i < it->n; i++) {
                double c = plot_axis_coord(&ax, v[i]);
                if (isfinite(c) && isfinite(o[i])) {
                    a = fmin(a, c);
                    b = fmax(b, c);
                }
            }
        } else if ((it->kind == IT_HLINE && want_y) || (it->kind == IT_VLINE && !want_y)) {
            double c = plot_axis_coord(&ax, it->a);
            if (isfinite(c)) {
                a = fmin(a, c);
                b = fmax(b, c);
            }
        } else if (it->kind == IT_TILES) {
            const double *v = want_y ? it->y : it->x;
            double half = 0.5 * (want_y ? it->b : it->a);
            for (size_t i = 0; i < it->n; i++) {
                double c0 = plot_axis_coord(&ax, v[i] - half),
                       c1 = plot_axis_coord(&ax, v[i] + half);
                if (isfinite(c0) && isfinite(c1)) {
                    a = fmin(a, c0);
                    b = fmax(b, c1);
                }
            }
        } else if (it->kind == IT_BAND && !want_y) {
            double c0 = plot_axis_coord(&ax, it->a), c1 = plot_axis_coord(&ax, it->b);
            if (isfinite(c0) && isfinite(c1)) {
                a = fmin(a, c0);
                b = fmax(b, c1);
            }
        }
    }
    if (!(a <= b)) {
        a = 0;
        b = 1;
    }
    if (b - a < 1e-12 * fmax(1.0, fabs(a))) {
        double d = log ? 0.5 : fabs(a) > 0 ? 0.1 * fabs(a) : 1.0;
        a -= d;
        b += d;
    } else {
        double pad = 0.04 * (b - a);
        a -= pad;
        b += pad;
    }
    b += headroom * (b - a);
    *lo = a;
    *hi = b;
}

/* The widest of a's tick labels, px. */
static double tick_label_width(cairo_t *cr, const fonts *F, const axis *a)
{
    double w = 0;
    char b[64];
    plot_text_font(cr, 0);
    for (int i = 0; i < a->nt; i++) {
        plot_tickfmt_text(&a->fmt, a->t[i], b, sizeof b);
        w = fmax(w, plot_text_width(cr, b, F->tick));
    }
    return w;
}

/* Ticks for an axis of `pixels` length that do not collide: min_gap(label) px between labels. */
static void axis_ticks(cairo_t *cr, const fonts *F, axis *a, double pixels, int horizontal)
{
    for (int max = 8; max >= 2; max--) {
        if (a->log)
            log_ticks(a, max);
        else {
            a->nt = plot_nice_ticks(a->lo, a->hi, max, a->t, MAX_TICKS, &a->step);
            a->nminor = 0;
            plot_tickfmt_of(a->t, a->nt, a->step, 0, &a->fmt);
        }
        if (a->nt < 2)
            return;
        double gap = HUGE_VAL;
        for (int i = 1; i < a->nt; i++)
            gap = fmin(gap, (a->t[i] - a->t[i - 1]) / (a->hi - a->lo) * pixels);
        double need = horizontal ? tick_label_width(cr, F, a) + 0.8 * F->tick : 1.8 * F->tick;
        if (gap >= need)
            return;
    }
}

/* An automatic linear y range whose end tick lies within half a label's height of the box's
 * top or bottom edge (its label would touch the frame's corner) widened there until it does
 * not: the label then sits clear of the frame. */
static void clear_end_ticks(axis *a, double pixels, double need)
{
    if (a->log || a->nt < 2 || !(a->hi > a->lo) || pixels <= need)
        return;
    double per = (a->hi - a->lo) / pixels; /* data per px */
    double dlo = (a->t[0] - a->lo) / per, dhi = (a->hi - a->t[a->nt - 1]) / per;
    double lo = a->lo, hi = a->hi;
    if (dlo >= 0 && dlo < need)
        lo -= (need - dlo) * per;
    if (dhi >= 0 && dhi < need)
        hi += (need - dhi) * per;
    a->lo = lo;
    a->hi = hi;
}

/* Does the axis show a note (exponent or offset) beside it? */
static int has_note(const axis *a)
{
    return !a->log && (a->fmt.exp10 != 0 || a->fmt.offset != 0);
}

/* One layout of every panel, with the given headroom and legends-outside per panel. */
/* Do two panels' legends have the same entries (labels, in order)? */
static int same_entries(const plot_panel *a, const plot_panel *b)
{
    size_t i = 0, j = 0;
    for (;;) {
        while (i < a->n && (!a->it[i].label || a->it[i].kind == IT_TEXT))
            i++;
        while (j < b->n && (!b->it[j].label || b->it[j].kind == IT_TEXT))
            j++;
        if (i == a->n || j == b->n)
            return i == a->n && j == b->n;
        if (strcmp(a->it[i].label, b->it[j].label))
            return 0;
        i++;
        j++;
    }
}

static void layout_once(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L,
                        const double *headroom, const int *outside, int below_auto,
                        const int *hidden)
{
    double caph = 0;
    if (f->caption) {
        const char *st[8];
        size_t ln[8];
        caph = (plot_caption_lines(cr, f, F, st, ln, 8) * 1.25 + 0.6) * F->caption;
    }
    /* a figure legend (PLOT_LEGEND_BELOW): a strip of rows above the caption */
    int below = -1;
    double striph = 0, stripw = f->w - 2 * F->legend;
    for (int i = 0; i < f->npanels && below < 0; i++)
        if ((f->p[i].legend == PLOT_LEGEND_BELOW || i == below_auto) && plot_has_legend(&f->p[i])) {
            below = i;
            striph = plot_legend_rows_height(cr, F, &f->p[i], stripw);
        }
    double cw = f->w / f->cols, ch = (f->h - caph - striph) / f->rows;
    double left[MAX_PANELS], bottom[MAX_PANELS], top[MAX_PANELS], right[MAX_PANELS];
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < f->npanels; i++) {
            const plot_panel *p = &f->p[i];
            layout *l = &L[i];
            if (pass == 0) {
                memset(l, 0, sizeof *l);
                l->xa.log = p->xlog;
                l->ya.log = p->ylog;
                if (p->xfix) {
                    l->xa.lo = plot_axis_coord(&l->xa, p->x0);
                    l->xa.hi = plot_axis_coord(&l->xa, p->x1);
                }
                if (!p->xfix || !(l->xa.hi > l->xa.lo))
                    data_range(p, 0, p->xlog, 0, &l->xa.lo, &l->xa.hi);
                if (p->yfix) {
                    l->ya.lo = plot_axis_coord(&l->ya, p->y0);
                    l->ya.hi = plot_axis_coord(&l->ya, p->y1);
                }
                if (!p->yfix || !(l->ya.hi > l->ya.lo))
                    data_range(p, 1, p->ylog, headroom[i], &l->ya.lo, &l->ya.hi);
                l->bw = cw * 0.75;
                l->bh = ch * 0.7;
                l->has_legend = plot_has_legend(p) && !hidden[i];
                l->legend_outside =
                    l->has_legend && (p->legend == PLOT_LEGEND_OUTSIDE ||
                                      (p->legend == PLOT_LEGEND_AUTO && outside[i]));
                l->legend_below = i == below;
                if (l->has_legend && (p->legend == PLOT_LEGEND_BELOW || i == below_auto) &&
                    i != below)
                    l->has_legend = 0; /* one figure legend */
                if (l->legend_below) {
                    l->lw = stripw;
                    l->lh = striph;
                    l->lx = F->legend;
                    l->ly = f->h - caph - striph;
                } else if (l->has_legend)
                    plot_legend_size(cr, F, p, &l->lw, &l->lh);
            }
            axis_ticks(cr, F, &l->xa, l->bw, 1);
            axis_ticks(cr, F, &l->ya, l->bh, 0);
            if (!p->yfix) {
                clear_end_ticks(&l->ya, l->bh, 0.6 * F->tick);
                axis_ticks(cr, F, &l->ya, l->bh, 0);
            }
            l->ytickw = tick_label_width(cr, F, &l->ya);
            left[i] = 0.5 * F->label + (p->ylabel ? 1.3 * F->label : 0) + l->ytickw + 0.5 * F->tick;
            bottom[i] = 0.5 * F->tick + 1.2 * F->tick + (p->xlabel ? 1.5 * F->label : 0) +
                        0.4 * F->label + (has_note(&l->xa) ? 1.3 * F->tick : 0);
            int head = (f->letters || p->title);
            top[i] = head ? 1.9 * F->letter : 1.0 * F->tick;
            if (has_note(&l->ya))
                top[i] += 1.4 * F->tick;
            right[i] = 1.2 * F->tick;
            if (l->legend_outside)
                right[i] += l->lw + 0.5 * F->tick;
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
    for (int i = 0; i < f->npanels; i++)
        if (L[i].has_legend)
            plot_legend_place(&f->p[i], F, &L[i]);
}

void plot_layout_figure(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L)
{
    double headroom[MAX_PANELS] = {0};
    int outside[MAX_PANELS] = {0}, settled[MAX_PANELS] = {0}, hidden[MAX_PANELS] = {0};
    int below_auto = -1, has_below = 0;
    double cw = f->w / f->cols;
    for (int i = 0; i < f->npanels; i++)
        has_below |= f->p[i].legend == PLOT_LEGEND_BELOW;
    for (int round = 0; round < 6; round++) {
        layout_once(cr, f, F, L, headroom, outside, below_auto, hidden);
        int again = 0;
        for (int i = 0; i < f->npanels; i++) {
            const layout *l = &L[i];
            if (!l->has_legend || settled[i] || l->covered <= 0 || l->legend_below ||
                f->p[i].legend != PLOT_LEGEND_AUTO)
                continue;
            /* the legend and a gap above the data: the share of the box to keep free */
            double need = (l->lh + 1.5 * F->tick) / l->bh;
            if (!outside[i] && !f->p[i].yfix && need <= 0.45 && headroom[i] <= 1.0) {
                headroom[i] = headroom[i] == 0 ? need / (1 - need) : headroom[i] + need;
            } else if (!outside[i] && l->lw + 0.5 * F->tick < 0.35 * cw) {
                outside[i] = 1; /* right of the box, when that leaves the box most of the cell */
                headroom[i] = 0;
            } else if (!has_below && below_auto < 0) {
                /* no room in or beside the box: the figure's legend, under the panels */
                outside[i] = 0;
                headroom[i] = 0;
                below_auto = i;
                settled[i] = 1;
            } else if (below_auto >= 0 && same_entries(&f->p[i], &f->p[below_auto])) {
                /* the strip already says it: no second copy */
                outside[i] = 0;
                headroom[i] = 0;
                hidden[i] = 1;
                settled[i] = 1;
            } else {
                /* the strip is taken: the place inside that hides least */
                outside[i] = 0;
                settled[i] = 1;
            }
            again = 1;
        }
        if (!again)
            break;
    }
}

void plot_fonts(const plot_figure *f, fonts *F)
{
    if (f->dpi > 0) {
        /* print: points; type at 8-9 pt, style sizes in half-points */
        F->s = 0.5;
        F->minw = 0.5;
        F->minfont = 8;
        F->tick = 8;
        F->label = 9;
        F->letter = 9;
        F->title = 9;
        F->legend = 8;
        F->caption = 8;
        return;
    }
    F->s = fmin(f->w / 1200.0, f->h / (f->rows == 1 && f->cols > 2 ? 650.0 : 900.0));
    if (f->rows > 2)
        F->s = fmin(F->s, f->w / 1200.0) * 0.95;
    F->s = fmax(F->s, 0.3);
    F->minw = 0;
    F->minfont = 0;
    F->tick = 22 * F->s;
    F->label = 26 * F->s;
    F->letter = 28 * F->s;
    F->title = 24 * F->s;
    F->legend = 20 * F->s;
    F->caption = 20 * F->s;
}

int plot_caption_lines(cairo_t *cr, const plot_figure *f, const fonts *F, const char **starts,
                       size_t *lens, int max)
{
    if (!f->caption || !f->caption[0])
        return 0;
    plot_text_font(cr, 0);
    if (f->dpi <= 0 || max < 2) {
        /* a screen figure: one line, shrunk to fit when drawn */
        starts[0] = f->caption;
        lens[0] = 0;
        while (f->caption[lens[0]])
            lens[0]++;
        return 1;
    }
    return plot_text_wrap(cr, f->caption, F->caption, f->w - 2 * F->caption, starts, lens, max);
}
