/*
 * Drawing a laid-out plot figure with Cairo, in the house style (LOOK.md): per panel the grid
 * at major ticks, the items clipped to the box (bands, then reference lines, then lines, then
 * points, so data stays on top of shading), text items, the closed box with inward ticks on
 * all four sides, tick labels, axis titles, the panel letter and title, and the legend in the
 * requested corner or the one covering the fewest data points. Sizes scale with the figure.
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <stdio.h>

static void set_color(cairo_t *cr, unsigned c, double alpha)
{
    cairo_set_source_rgba(cr, ((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0,
                          (c & 255) / 255.0, alpha);
}

static void set_dash(cairo_t *cr, int dash, double w)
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

static void marker_path(cairo_t *cr, int m, double x, double y, double r)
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

static void draw_marker(cairo_t *cr, const plot_style *st, double s, double x, double y)
{
    double r = 0.5 * st->size * s;
    cairo_set_dash(cr, NULL, 0, 0);
    marker_path(cr, st->marker, x, y, r);
    if (st->marker == PLOT_MARK_CROSS) {
        set_color(cr, st->color, st->alpha);
        cairo_set_line_width(cr, 1.8 * s);
        cairo_stroke(cr);
    } else if (st->open) {
        set_color(cr, st->color, st->alpha);
        cairo_set_line_width(cr, 1.8 * s);
        cairo_stroke(cr);
    } else {
        set_color(cr, st->color, st->alpha);
        cairo_fill(cr);
    }
}

typedef struct xform {
    double bx, by, bw, bh, x0, x1, y0, y1;
} xform;

static double px(const xform *t, double x)
{
    return t->bx + (x - t->x0) / (t->x1 - t->x0) * t->bw;
}

static double py(const xform *t, double y)
{
    return t->by + t->bh - (y - t->y0) / (t->y1 - t->y0) * t->bh;
}

static void draw_item(cairo_t *cr, const xform *t, const item *it, double s)
{
    switch (it->kind) {
    case IT_BAND:
        set_color(cr, it->st.color, it->st.alpha);
        cairo_rectangle(cr, px(t, it->a), t->by, px(t, it->b) - px(t, it->a), t->bh);
        cairo_fill(cr);
        break;
    case IT_HLINE:
    case IT_VLINE:
        set_color(cr, it->st.color, it->st.alpha);
        cairo_set_line_width(cr, it->st.width * s);
        set_dash(cr, it->st.dash, it->st.width * s);
        if (it->kind == IT_HLINE) {
            cairo_move_to(cr, t->bx, py(t, it->a));
            cairo_line_to(cr, t->bx + t->bw, py(t, it->a));
        } else {
            cairo_move_to(cr, px(t, it->a), t->by);
            cairo_line_to(cr, px(t, it->a), t->by + t->bh);
        }
        cairo_stroke(cr);
        break;
    case IT_LINE: {
        set_color(cr, it->st.color, it->st.alpha);
        cairo_set_line_width(cr, it->st.width * s);
        set_dash(cr, it->st.dash, it->st.width * s);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        int pen = 0;
        for (size_t i = 0; i < it->n; i++) {
            if (!isfinite(it->x[i]) || !isfinite(it->y[i])) {
                pen = 0;
                continue;
            }
            double X = px(t, it->x[i]), Y = py(t, it->y[i]);
            if (pen)
                cairo_line_to(cr, X, Y);
            else
                cairo_move_to(cr, X, Y);
            pen = 1;
        }
        cairo_stroke(cr);
        if (it->st.marker != PLOT_MARK_NONE && it->n > 0) {
            /* markers as a second cue: about 12 along the line */
            size_t every = it->n / 12 + 1;
            for (size_t i = every / 2; i < it->n; i += every)
                if (isfinite(it->x[i]) && isfinite(it->y[i]))
                    draw_marker(cr, &it->st, s, px(t, it->x[i]), py(t, it->y[i]));
        }
        break;
    }
    case IT_POINTS:
        for (size_t i = 0; i < it->n; i++)
            if (isfinite(it->x[i]) && isfinite(it->y[i]))
                draw_marker(cr, &it->st, s, px(t, it->x[i]), py(t, it->y[i]));
        break;
    default:
        break;
    }
}

static void draw_legend(cairo_t *cr, const fonts *F, const plot_panel *p, const xform *t)
{
    double lw, lh;
    plot_legend_size(cr, F, p, &lw, &lh);
    double m = 0.5 * F->tick;
    double cx[4] = {t->bx + m, t->bx + t->bw - m - lw, t->bx + m, t->bx + t->bw - m - lw};
    double cy[4] = {t->by + m, t->by + m, t->by + t->bh - m - lh, t->by + t->bh - m - lh};
    int pos;
    double x, y;
    if (p->legend == PLOT_LEGEND_OUTSIDE) {
        x = t->bx + t->bw + 0.5 * F->tick;
        y = t->by;
    } else {
        switch (p->legend) {
        case PLOT_LEGEND_TL:
            pos = 0;
            break;
        case PLOT_LEGEND_TR:
            pos = 1;
            break;
        case PLOT_LEGEND_BL:
            pos = 2;
            break;
        case PLOT_LEGEND_BR:
            pos = 3;
            break;
        default: {
            /* the corner that covers the fewest data points; ties prefer top right */
            static const int order[4] = {1, 0, 3, 2};
            long best = -1;
            pos = 1;
            for (int o = 0; o < 4; o++) {
                int c = order[o];
                long cnt = 0;
                for (size_t k = 0; k < p->n; k++) {
                    const item *it = &p->it[k];
                    if (it->kind != IT_LINE && it->kind != IT_POINTS)
                        continue;
                    for (size_t i = 0; i < it->n; i++) {
                        double X = px(t, it->x[i]), Y = py(t, it->y[i]);
                        if (X >= cx[c] - m && X <= cx[c] + lw + m && Y >= cy[c] - m &&
                            Y <= cy[c] + lh + m)
                            cnt++;
                    }
                }
                if (best < 0 || cnt < best) {
                    best = cnt;
                    pos = c;
                }
            }
        }
        }
        x = cx[pos];
        y = cy[pos];
    }
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_rectangle(cr, x, y, lw, lh);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1.0 * F->s);
    cairo_stroke(cr);
    double row = 1.35 * F->legend;
    double yy = y + 0.3 * F->legend + 0.5 * row;
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++) {
        const item *it = &p->it[k];
        if (!it->label || it->kind == IT_TEXT)
            continue;
        double sx0 = x + 0.4 * F->legend, sx1 = x + 2.6 * F->legend;
        if (it->kind == IT_BAND) {
            set_color(cr, it->st.color, fmax(it->st.alpha, 0.6));
            cairo_rectangle(cr, sx0, yy - 0.4 * F->legend, sx1 - sx0, 0.8 * F->legend);
            cairo_fill(cr);
        } else {
            if (it->kind != IT_POINTS) {
                set_color(cr, it->st.color, it->st.alpha);
                cairo_set_line_width(cr, it->st.width * F->s);
                set_dash(cr, it->st.dash, it->st.width * F->s);
                cairo_move_to(cr, sx0, yy);
                cairo_line_to(cr, sx1, yy);
                cairo_stroke(cr);
            }
            if (it->st.marker != PLOT_MARK_NONE && it->kind != IT_HLINE && it->kind != IT_VLINE) {
                plot_style st = it->st;
                st.alpha = fmax(st.alpha, 0.8);
                draw_marker(cr, &st, F->s, 0.5 * (sx0 + sx1), yy);
            }
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        plot_text_draw(cr, it->label, F->legend, x + 3.0 * F->legend, yy + 0.36 * F->legend, 0);
        yy += row;
    }
}

static void draw_panel(cairo_t *cr, const plot_figure *f, const fonts *F, const layout *l, int idx)
{
    const plot_panel *p = &f->p[idx];
    xform t = {l->bx, l->by, l->bw, l->bh, l->xa.lo, l->xa.hi, l->ya.lo, l->ya.hi};
    double s = F->s;
    char b[64];

    /* grid at major ticks */
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_set_line_width(cr, 1.0 * s);
    for (int i = 0; i < l->xa.nt; i++) {
        double X = px(&t, l->xa.t[i]);
        cairo_move_to(cr, X, t.by);
        cairo_line_to(cr, X, t.by + t.bh);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        double Y = py(&t, l->ya.t[i]);
        cairo_move_to(cr, t.bx, Y);
        cairo_line_to(cr, t.bx + t.bw, Y);
    }
    cairo_stroke(cr);

    /* data, clipped to the box: bands first, then lines, then points */
    cairo_save(cr);
    cairo_rectangle(cr, t.bx, t.by, t.bw, t.bh);
    cairo_clip(cr);
    static const int order[] = {IT_BAND, IT_HLINE, IT_VLINE, IT_LINE, IT_POINTS};
    for (int o = 0; o < 5; o++)
        for (size_t k = 0; k < p->n; k++)
            if (p->it[k].kind == order[o])
                draw_item(cr, &t, &p->it[k], s);
    cairo_restore(cr);

    /* text items */
    cairo_set_source_rgb(cr, 0, 0, 0);
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].kind == IT_TEXT)
            plot_text_draw(cr, p->it[k].label, F->legend, px(&t, p->it[k].a) + p->it[k].dx * s,
                           py(&t, p->it[k].b) + p->it[k].dy * s, 0);

    /* box and ticks */
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.6 * s);
    cairo_rectangle(cr, t.bx, t.by, t.bw, t.bh);
    cairo_stroke(cr);
    double tl = 0.35 * F->tick;
    cairo_set_line_width(cr, 1.3 * s);
    for (int i = 0; i < l->xa.nt; i++) {
        double X = px(&t, l->xa.t[i]);
        cairo_move_to(cr, X, t.by + t.bh);
        cairo_line_to(cr, X, t.by + t.bh - tl);
        cairo_move_to(cr, X, t.by);
        cairo_line_to(cr, X, t.by + tl);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        double Y = py(&t, l->ya.t[i]);
        cairo_move_to(cr, t.bx, Y);
        cairo_line_to(cr, t.bx + tl, Y);
        cairo_move_to(cr, t.bx + t.bw, Y);
        cairo_line_to(cr, t.bx + t.bw - tl, Y);
    }
    cairo_stroke(cr);
    plot_text_font(cr, 0);
    for (int i = 0; i < l->xa.nt; i++) {
        plot_tick_text(&l->xa, l->xa.t[i], b, sizeof b);
        plot_text_draw(cr, b, F->tick, px(&t, l->xa.t[i]),
                       t.by + t.bh + 0.4 * F->tick + 0.9 * F->tick, 0.5);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        plot_tick_text(&l->ya, l->ya.t[i], b, sizeof b);
        plot_text_draw(cr, b, F->tick, t.bx - 0.4 * F->tick, py(&t, l->ya.t[i]) + 0.36 * F->tick,
                       1.0);
    }
    if (l->xa.exp10) {
        snprintf(b, sizeof b,
                 "\xc3\x97"
                 "10^{%d}",
                 l->xa.exp10);
        plot_text_draw(cr, b, F->tick, t.bx + t.bw + 0.3 * F->tick, t.by + t.bh + 1.3 * F->tick, 0);
    }
    if (l->ya.exp10) {
        snprintf(b, sizeof b,
                 "\xc3\x97"
                 "10^{%d}",
                 l->ya.exp10);
        plot_text_draw(cr, b, F->tick, t.bx, t.by - 0.45 * F->tick, 0);
    }

    /* axis titles */
    if (p->xlabel)
        plot_text_draw(cr, p->xlabel, plot_text_fit(cr, p->xlabel, F->label, t.bw),
                       t.bx + 0.5 * t.bw,
                       t.by + t.bh + 0.4 * F->tick + 1.2 * F->tick + 1.25 * F->label, 0.5);
    if (p->ylabel) {
        double xl = t.bx - 0.4 * F->tick - l->ytickw - 0.45 * F->label;
        cairo_save(cr);
        cairo_translate(cr, xl, t.by + 0.5 * t.bh);
        cairo_rotate(cr, -M_PI / 2);
        plot_text_draw(cr, p->ylabel, plot_text_fit(cr, p->ylabel, F->label, t.bh), 0, 0, 0.5);
        cairo_restore(cr);
    }

    /* letter and title */
    double ty = t.by - 0.6 * F->letter;
    double lend = t.bx;
    if (f->letters) {
        snprintf(b, sizeof b, "(%c)", 'a' + idx);
        plot_text_font(cr, 1);
        double lx =
            fmax(t.bx - l->ytickw - 0.4 * F->tick - (p->ylabel ? 1.3 * F->label : 0), 2 * s);
        plot_text_draw(cr, b, F->letter, lx, ty, 0);
        lend = fmax(lend, lx + plot_text_width(cr, b, F->letter) + 0.6 * F->title);
        plot_text_font(cr, 0);
    }
    if (p->title) {
        /* centred over the box, pushed right of the letter, shrunk to fit */
        double right = t.bx + t.bw;
        double size = plot_text_fit(cr, p->title, F->title, right - lend);
        double w = plot_text_width(cr, p->title, size);
        double x = fmax(lend, t.bx + 0.5 * t.bw - 0.5 * w);
        plot_text_draw(cr, p->title, size, x, ty, 0);
    }
    if (plot_has_legend(p))
        draw_legend(cr, F, p, &t);
}

void plot_draw_figure(cairo_t *cr, const plot_figure *f)
{
    fonts F;
    F.s = fmin(f->w / 1200.0, f->h / (f->rows == 1 && f->cols > 2 ? 650.0 : 900.0));
    if (f->rows > 2)
        F.s = fmin(F.s, f->w / 1200.0) * 0.95;
    F.s = fmax(F.s, 0.3);
    F.tick = 22 * F.s;
    F.label = 26 * F.s;
    F.letter = 28 * F.s;
    F.title = 24 * F.s;
    F.legend = 20 * F.s;
    F.caption = 20 * F.s;

    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    layout L[MAX_PANELS];
    plot_layout_figure(cr, f, &F, L);
    for (int i = 0; i < f->npanels; i++)
        draw_panel(cr, f, &F, &L[i], i);
    if (f->caption) {
        plot_text_font(cr, 0);
        double size = F.caption;
        double w = plot_text_width(cr, f->caption, size);
        if (w > f->w - 2 * F.caption)
            size *= (f->w - 2 * F.caption) / w;
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        plot_text_draw(cr, f->caption, size, f->w / 2.0, f->h - 0.7 * F.caption, 0.5);
    }
}
