/*
 * Drawing a laid-out plot figure with Cairo, in the house style (LOOK.md): per panel the grid
 * at major ticks, the items clipped to the box (tiles, bands, then reference lines, then lines,
 * then points, so data stays on top of shading; a marker whose centre is inside the box is drawn
 * whole, never cut by the box), text items, the closed box with inward ticks on all four sides
 * (and the minor ticks of a log axis), tick labels with the axis's exponent or offset note,
 * axis titles, the panel letter and title, and the legend where the layout placed it. A dense
 * scatter series is drawn as one path per opacity level (points closer than a quarter of the
 * marker merged, their count kept as opacity).
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Above this many points a scatter series is drawn merged (draw_dense). */
#define DENSE_POINTS 1500

/* Is a marker centre (X, Y) inside the box? */
static int inside(const layout *l, double X, double Y)
{
    double e = 1e-6 * (l->bw + l->bh);
    return isfinite(X) && isfinite(Y) && X >= l->bx - e && X <= l->bx + l->bw + e &&
           Y >= l->by - e && Y <= l->by + l->bh + e;
}

typedef struct cell {
    long ix, iy;
    double X, Y;
} cell;

static int cell_cmp(const void *a, const void *b)
{
    const cell *p = a, *q = b;
    if (p->ix != q->ix)
        return p->ix < q->ix ? -1 : 1;
    return (p->iy > q->iy) - (p->iy < q->iy);
}

/*
 * A dense scatter series: the points are binned on a grid of a quarter of the marker's
 * diameter; each occupied bin is one marker (at its first point) whose opacity is that of its
 * points laid over each other, 1 - (1 - alpha)^count; the markers of one opacity level (counts
 * 1..7, 8 and more) are one path. Falls back to point by point when out of memory.
 */
static int draw_dense(cairo_t *cr, const layout *l, const item *it, const fonts *F)
{
    double r = 0.5 * it->st.size * F->s, g = fmax(0.5 * r, 1e-3);
    cell *c = malloc(it->n * sizeof *c);
    if (!c)
        return -1;
    size_t m = 0;
    for (size_t i = 0; i < it->n; i++) {
        double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
        if (inside(l, X, Y))
            c[m++] = (cell){(long)floor(X / g), (long)floor(Y / g), X, Y};
    }
    qsort(c, m, sizeof *c, cell_cmp);
    cairo_set_dash(cr, NULL, 0, 0);
    for (int level = 1; level <= 8; level++) {
        int any = 0;
        for (size_t i = 0; i < m;) {
            size_t j = i + 1;
            while (j < m && c[j].ix == c[i].ix && c[j].iy == c[i].iy)
                j++;
            size_t count = j - i;
            if ((int)(count < 8 ? count : 8) == level) {
                plot_marker_path(cr, it->st.marker, c[i].X, c[i].Y, r);
                any = 1;
            }
            i = j;
        }
        if (any)
            plot_marker_finish(cr, &it->st, F, 1 - pow(1 - it->st.alpha, level));
        else
            cairo_new_path(cr);
    }
    free(c);
    return 0;
}

/* Tiles: one path of every cell of the series, filled without antialiasing (neighbouring cells
 * share their edge pixels exactly: no seams), then the hatch clipped to it. */
static void draw_tiles(cairo_t *cr, const layout *l, const item *it, const fonts *F)
{
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    plot_set_color(cr, it->st.color, 1.0);
    for (size_t i = 0; i < it->n; i++) {
        double x = it->x[i], y = it->y[i], a = 0.5 * it->a, b = 0.5 * it->b;
        /* on a log axis the cell's size is its step in ln: the cells of a log grid */
        double X0 = plot_px(l, l->xa.log ? x * exp(-a) : x - a);
        double X1 = plot_px(l, l->xa.log ? x * exp(a) : x + a);
        double Y0 = plot_py(l, l->ya.log ? y * exp(-b) : y - b);
        double Y1 = plot_py(l, l->ya.log ? y * exp(b) : y + b);
        if (isfinite(X0) && isfinite(X1) && isfinite(Y0) && isfinite(Y1))
            cairo_rectangle(cr, fmin(X0, X1), fmin(Y0, Y1), fabs(X1 - X0), fabs(Y1 - Y0));
    }
    if (it->hatch == PLOT_HATCH_NONE) {
        cairo_fill(cr);
    } else {
        cairo_fill_preserve(cr);
        cairo_clip(cr);
        cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
        plot_set_color(cr, plot_contrast(it->st.color), 0.8);
        cairo_set_line_width(cr, plot_line_width(F, it->st.width));
        cairo_set_dash(cr, NULL, 0, 0);
        plot_hatch_lines(cr, it->hatch, l->bx, l->by, l->bw, l->bh, 6.0 * F->s);
    }
    cairo_restore(cr);
}

static void draw_item(cairo_t *cr, const layout *l, const item *it, const fonts *F)
{
    switch (it->kind) {
    case IT_TILES:
        draw_tiles(cr, l, it, F);
        break;
    case IT_BAND: {
        double a = plot_px(l, it->a), b = plot_px(l, it->b);
        if (!isfinite(a) || !isfinite(b))
            break;
        plot_set_color(cr, it->st.color, it->st.alpha);
        cairo_rectangle(cr, a, l->by, b - a, l->bh);
        cairo_fill(cr);
        break;
    }
    case IT_HLINE:
    case IT_VLINE: {
        double v = it->kind == IT_HLINE ? plot_py(l, it->a) : plot_px(l, it->a);
        if (!isfinite(v))
            break;
        plot_set_color(cr, it->st.color, it->st.alpha);
        double w = plot_line_width(F, it->st.width);
        cairo_set_line_width(cr, w);
        plot_set_dash(cr, it->st.dash, w);
        if (it->kind == IT_HLINE) {
            cairo_move_to(cr, l->bx, v);
            cairo_line_to(cr, l->bx + l->bw, v);
        } else {
            cairo_move_to(cr, v, l->by);
            cairo_line_to(cr, v, l->by + l->bh);
        }
        cairo_stroke(cr);
        break;
    }
    case IT_LINE: {
        cairo_save(cr);
        cairo_rectangle(cr, l->bx, l->by, l->bw, l->bh);
        cairo_clip(cr);
        plot_set_color(cr, it->st.color, it->st.alpha);
        double w = plot_line_width(F, it->st.width);
        cairo_set_line_width(cr, w);
        plot_set_dash(cr, it->st.dash, w);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        int pen = 0;
        for (size_t i = 0; i < it->n; i++) {
            double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
            if (!isfinite(X) || !isfinite(Y)) {
                pen = 0;
                continue;
            }
            if (pen)
                cairo_line_to(cr, X, Y);
            else
                cairo_move_to(cr, X, Y);
            pen = 1;
        }
        cairo_stroke(cr);
        cairo_restore(cr);
        if (it->st.marker != PLOT_MARK_NONE && it->n > 0) {
            /* markers as a second cue: about 12 along the line */
            size_t every = it->n / 12 + 1;
            for (size_t i = every / 2; i < it->n; i += every) {
                double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
                if (inside(l, X, Y))
                    plot_draw_marker(cr, &it->st, F, X, Y);
            }
        }
        break;
    }
    case IT_POINTS:
        if (it->n > DENSE_POINTS && draw_dense(cr, l, it, F) == 0)
            break;
        if (it->st.alpha >= 0.99) {
            /* opaque: one path for the whole series (overlaps look the same) */
            cairo_set_dash(cr, NULL, 0, 0);
            for (size_t i = 0; i < it->n; i++) {
                double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
                if (inside(l, X, Y))
                    plot_marker_path(cr, it->st.marker, X, Y, 0.5 * it->st.size * F->s);
            }
            plot_marker_finish(cr, &it->st, F, it->st.alpha);
            break;
        }
        for (size_t i = 0; i < it->n; i++) {
            double X = plot_px(l, it->x[i]), Y = plot_py(l, it->y[i]);
            if (inside(l, X, Y))
                plot_draw_marker(cr, &it->st, F, X, Y);
        }
        break;
    default:
        break;
    }
}

/* Tick marks of length len at axis coordinates t[0..n-1] on all four sides. */
static void tick_marks(cairo_t *cr, const layout *l, const double *tx, int nx, const double *ty,
                       int ny, double len)
{
    for (int i = 0; i < nx; i++) {
        double X = plot_cx(l, tx[i]);
        cairo_move_to(cr, X, l->by + l->bh);
        cairo_line_to(cr, X, l->by + l->bh - len);
        cairo_move_to(cr, X, l->by);
        cairo_line_to(cr, X, l->by + len);
    }
    for (int i = 0; i < ny; i++) {
        double Y = plot_cy(l, ty[i]);
        cairo_move_to(cr, l->bx, Y);
        cairo_line_to(cr, l->bx + len, Y);
        cairo_move_to(cr, l->bx + l->bw, Y);
        cairo_line_to(cr, l->bx + l->bw - len, Y);
    }
    cairo_stroke(cr);
}

static void draw_panel(cairo_t *cr, const plot_figure *f, const fonts *F, const layout *l, int idx)
{
    const plot_panel *p = &f->p[idx];
    char b[128];

    /* grid at major ticks */
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_set_line_width(cr, plot_line_width(F, 1.0));
    for (int i = 0; i < l->xa.nt; i++) {
        cairo_move_to(cr, plot_cx(l, l->xa.t[i]), l->by);
        cairo_line_to(cr, plot_cx(l, l->xa.t[i]), l->by + l->bh);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        cairo_move_to(cr, l->bx, plot_cy(l, l->ya.t[i]));
        cairo_line_to(cr, l->bx + l->bw, plot_cy(l, l->ya.t[i]));
    }
    cairo_stroke(cr);

    /* data: bands and reference lines clipped to the box, then lines, then points (markers
     * whole where their centre is inside, so clipped to the box widened by the largest) */
    double rmax = 0;
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].kind == IT_POINTS || p->it[k].kind == IT_LINE)
            rmax = fmax(rmax, 0.5 * p->it[k].st.size * F->s + F->minw + 1);
    static const int order[] = {IT_TILES, IT_BAND, IT_HLINE, IT_VLINE, IT_LINE, IT_POINTS};
    for (int o = 0; o < 6; o++) {
        cairo_save(cr);
        double r = order[o] == IT_LINE || order[o] == IT_POINTS ? rmax : 0;
        cairo_rectangle(cr, l->bx - r, l->by - r, l->bw + 2 * r, l->bh + 2 * r);
        cairo_clip(cr);
        for (size_t k = 0; k < p->n; k++)
            if (p->it[k].kind == order[o])
                draw_item(cr, l, &p->it[k], F);
        cairo_restore(cr);
    }

    /* text items */
    cairo_set_source_rgb(cr, 0, 0, 0);
    plot_text_font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].kind == IT_TEXT)
            plot_text_draw(cr, p->it[k].label, F->legend,
                           plot_px(l, p->it[k].a) + p->it[k].dx * F->s,
                           plot_py(l, p->it[k].b) + p->it[k].dy * F->s, 0);

    /* box and ticks */
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, plot_line_width(F, 1.6));
    cairo_rectangle(cr, l->bx, l->by, l->bw, l->bh);
    cairo_stroke(cr);
    cairo_set_line_width(cr, plot_line_width(F, 1.3));
    tick_marks(cr, l, l->xa.t, l->xa.nt, l->ya.t, l->ya.nt, 0.35 * F->tick);
    cairo_set_line_width(cr, plot_line_width(F, 1.0));
    tick_marks(cr, l, l->xa.minor, l->xa.nminor, l->ya.minor, l->ya.nminor, 0.2 * F->tick);
    plot_text_font(cr, 0);
    double xrow = l->by + l->bh + 0.4 * F->tick + 0.9 * F->tick;
    for (int i = 0; i < l->xa.nt; i++) {
        plot_tickfmt_text(&l->xa.fmt, l->xa.t[i], b, sizeof b);
        plot_text_draw(cr, b, F->tick, plot_cx(l, l->xa.t[i]), xrow, 0.5);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        plot_tickfmt_text(&l->ya.fmt, l->ya.t[i], b, sizeof b);
        plot_text_draw(cr, b, F->tick, l->bx - 0.4 * F->tick,
                       plot_cy(l, l->ya.t[i]) + 0.36 * F->tick, 1.0);
    }
    /* the notes: the x one under the tick labels at the right end, the y one over the box */
    double xnote = 0, ynote = 0;
    plot_tickfmt_note(&l->xa.fmt, b, sizeof b);
    if (b[0]) {
        xnote = 1.3 * F->tick;
        plot_text_draw(cr, b, F->tick, l->bx + l->bw, xrow + xnote, 1.0);
    }
    plot_tickfmt_note(&l->ya.fmt, b, sizeof b);
    if (b[0]) {
        ynote = 1.4 * F->tick;
        plot_text_draw(cr, b, F->tick, l->bx, l->by - 0.45 * F->tick, 0);
    }

    /* axis titles */
    if (p->xlabel)
        plot_text_draw(
            cr, p->xlabel, fmax(plot_text_fit(cr, p->xlabel, F->label, l->bw), F->minfont),
            l->bx + 0.5 * l->bw,
            l->by + l->bh + 0.4 * F->tick + 1.2 * F->tick + xnote + 1.25 * F->label, 0.5);
    if (p->ylabel) {
        double xl = l->bx - 0.4 * F->tick - l->ytickw - 0.45 * F->label;
        cairo_save(cr);
        cairo_translate(cr, xl, l->by + 0.5 * l->bh);
        cairo_rotate(cr, -M_PI / 2);
        plot_text_draw(cr, p->ylabel,
                       fmax(plot_text_fit(cr, p->ylabel, F->label, l->bh), F->minfont), 0, 0, 0.5);
        cairo_restore(cr);
    }

    /* letter and title */
    double ty = l->by - ynote - 0.6 * F->letter;
    double lend = l->bx;
    if (f->letters) {
        snprintf(b, sizeof b, "(%c)", 'a' + idx);
        plot_text_font(cr, 1);
        double lx =
            fmax(l->bx - l->ytickw - 0.4 * F->tick - (p->ylabel ? 1.3 * F->label : 0), 2 * F->s);
        plot_text_draw(cr, b, F->letter, lx, ty, 0);
        lend = fmax(lend, lx + plot_text_width(cr, b, F->letter) + 0.6 * F->title);
        plot_text_font(cr, 0);
    }
    if (p->title) {
        /* centred over the box, pushed right of the letter, shrunk to fit */
        double right = l->bx + l->bw;
        double size = fmax(plot_text_fit(cr, p->title, F->title, right - lend), F->minfont);
        double w = plot_text_width(cr, p->title, size);
        double x = fmax(lend, l->bx + 0.5 * l->bw - 0.5 * w);
        plot_text_draw(cr, p->title, size, x, ty, 0);
    }
    if (l->has_legend)
        plot_legend_draw(cr, F, p, l);
}

void plot_draw_figure(cairo_t *cr, const plot_figure *f)
{
    fonts F;
    plot_fonts(f, &F);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    layout L[MAX_PANELS];
    plot_layout_figure(cr, f, &F, L);
    for (int i = 0; i < f->npanels; i++)
        draw_panel(cr, f, &F, &L[i], i);
    const char *st[8];
    size_t ln[8];
    int n = plot_caption_lines(cr, f, &F, st, ln, 8);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    for (int k = 0; k < n; k++) {
        char line[1024];
        snprintf(line, sizeof line, "%.*s", (int)ln[k], st[k]);
        double size = F.caption;
        double w = plot_text_width(cr, line, size);
        if (w > f->w - 2 * F.caption)
            size *= (f->w - 2 * F.caption) / w;
        double y = f->h - (n - 1 - k) * 1.25 * F.caption - 0.7 * F.caption;
        plot_text_draw(cr, line, size, f->w / 2.0, y, 0.5);
    }
}
