/*
 * The plotting layer: panels collect items (lines, points, bands, reference lines, text) with
 * copies of their data; plot_save draws everything in one pass onto a Cairo surface chosen by
 * the file extension. Layout per panel: the axis box sits inside its grid cell with margins
 * measured from the actual tick labels and titles (the left margins of a column and the bottom
 * margins of a row are shared so boxes line up). Ticks follow the 1-2-5 rule and thin out until
 * their labels no longer touch. Cairo's error state is checked once, at the end of the figure.
 */
#include "plot.h"
#include "plot_text.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"

#define FONT       "DejaVu Sans"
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

static char *dupstr(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

plot_style plot_style_series(int i)
{
    static const unsigned col[] = {PLOT_BLUE,   PLOT_VERMILION, PLOT_GREEN, PLOT_PURPLE,
                                   PLOT_ORANGE, PLOT_SKY,       PLOT_BLACK};
    static const int dash[] = {PLOT_SOLID, PLOT_DASHED, PLOT_DOTTED, PLOT_DASHDOT};
    static const int mark[] = {PLOT_MARK_CIRCLE, PLOT_MARK_SQUARE, PLOT_MARK_TRIANGLE,
                               PLOT_MARK_DIAMOND, PLOT_MARK_CROSS};
    if (i < 0)
        i = 0;
    plot_style s = {col[i % 7], 1.0, 2.5, dash[i % 4], mark[i % 5], 9.0, 0};
    return s;
}

plot_style plot_style_line(unsigned color, double width)
{
    plot_style s = {color, 1.0, width, PLOT_SOLID, PLOT_MARK_NONE, 8.0, 0};
    return s;
}

plot_style plot_style_points(unsigned color, double size, double alpha)
{
    plot_style s = {color, alpha, 1.5, PLOT_SOLID, PLOT_MARK_CIRCLE, size, 0};
    return s;
}

plot_figure *plot_new(int width, int height, int rows, int cols)
{
    if (width < 100 || height < 100 || width > 20000 || height > 20000 || rows < 1 || cols < 1 ||
        rows * cols > MAX_PANELS)
        return NULL;
    plot_figure *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->w = width;
    f->h = height;
    f->rows = rows;
    f->cols = cols;
    f->npanels = rows * cols;
    f->letters = f->npanels > 1;
    for (int i = 0; i < f->npanels; i++)
        f->p[i].legend = PLOT_LEGEND_AUTO;
    return f;
}

void plot_free(plot_figure *f)
{
    if (!f)
        return;
    for (int i = 0; i < f->npanels; i++) {
        plot_panel *p = &f->p[i];
        for (size_t k = 0; k < p->n; k++) {
            free(p->it[k].x);
            free(p->it[k].y);
            free(p->it[k].label);
        }
        free(p->it);
        free(p->xlabel);
        free(p->ylabel);
        free(p->title);
    }
    free(f->caption);
    free(f);
}

plot_panel *plot_get_panel(plot_figure *f, int i)
{
    return (f && i >= 0 && i < f->npanels) ? &f->p[i] : NULL;
}

static void setstr(char **dst, const char *s)
{
    free(*dst);
    *dst = dupstr(s);
}

void plot_caption(plot_figure *f, const char *text)
{
    setstr(&f->caption, text);
}

void plot_letters(plot_figure *f, int on)
{
    f->letters = on;
}

void plot_labels(plot_panel *p, const char *xlabel, const char *ylabel)
{
    setstr(&p->xlabel, xlabel);
    setstr(&p->ylabel, ylabel);
}

void plot_title(plot_panel *p, const char *title)
{
    setstr(&p->title, title);
}

void plot_xlim(plot_panel *p, double lo, double hi)
{
    if (!(hi > lo))
        return;
    p->xfix = 1;
    p->x0 = lo;
    p->x1 = hi;
}

void plot_ylim(plot_panel *p, double lo, double hi)
{
    if (!(hi > lo))
        return;
    p->yfix = 1;
    p->y0 = lo;
    p->y1 = hi;
}

void plot_legend(plot_panel *p, int pos)
{
    p->legend = pos;
}

static item *add_item(plot_panel *p, int kind, const plot_style *s, const char *label)
{
    if (p->n == p->cap) {
        size_t nc = p->cap ? 2 * p->cap : 8;
        item *ni = realloc(p->it, nc * sizeof *ni);
        if (!ni) {
            p->err = PLOT_ENOMEM;
            return NULL;
        }
        p->it = ni;
        p->cap = nc;
    }
    item *it = &p->it[p->n];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    if (s)
        it->st = *s;
    if (label) {
        it->label = dupstr(label);
        if (!it->label) {
            p->err = PLOT_ENOMEM;
            return NULL;
        }
    }
    p->n++;
    return it;
}

static int add_series(plot_panel *p, int kind, const double *x, const double *y, size_t n,
                      const plot_style *s, const char *label)
{
    if (!p || !s || (n > 0 && (!x || !y)))
        return PLOT_EINVAL;
    double *cx = malloc((n ? n : 1) * sizeof *cx);
    double *cy = malloc((n ? n : 1) * sizeof *cy);
    item *it = (cx && cy) ? add_item(p, kind, s, label) : NULL;
    if (!it) {
        free(cx);
        free(cy);
        p->err = PLOT_ENOMEM;
        return PLOT_ENOMEM;
    }
    if (n) {
        memcpy(cx, x, n * sizeof *cx);
        memcpy(cy, y, n * sizeof *cy);
    }
    it->x = cx;
    it->y = cy;
    it->n = n;
    return PLOT_OK;
}

int plot_line(plot_panel *p, const double *x, const double *y, size_t n, const plot_style *s,
              const char *label)
{
    return add_series(p, IT_LINE, x, y, n, s, label);
}

int plot_points(plot_panel *p, const double *x, const double *y, size_t n, const plot_style *s,
                const char *label)
{
    return add_series(p, IT_POINTS, x, y, n, s, label);
}

int plot_band(plot_panel *p, double x0, double x1, unsigned color, double alpha, const char *label)
{
    if (!p)
        return PLOT_EINVAL;
    plot_style s = plot_style_line(color, 0);
    s.alpha = alpha;
    /* one legend entry per label: later bands with the same label stay out of the legend */
    if (label)
        for (size_t k = 0; k < p->n; k++)
            if (p->it[k].kind == IT_BAND && p->it[k].label && !strcmp(p->it[k].label, label))
                label = NULL;
    item *it = add_item(p, IT_BAND, &s, label);
    if (!it)
        return PLOT_ENOMEM;
    it->a = fmin(x0, x1);
    it->b = fmax(x0, x1);
    return PLOT_OK;
}

int plot_hline(plot_panel *p, double y, const plot_style *s, const char *label)
{
    if (!p || !s)
        return PLOT_EINVAL;
    item *it = add_item(p, IT_HLINE, s, label);
    if (!it)
        return PLOT_ENOMEM;
    it->a = y;
    return PLOT_OK;
}

int plot_vline(plot_panel *p, double x, const plot_style *s, const char *label)
{
    if (!p || !s)
        return PLOT_EINVAL;
    item *it = add_item(p, IT_VLINE, s, label);
    if (!it)
        return PLOT_ENOMEM;
    it->a = x;
    return PLOT_OK;
}

int plot_text(plot_panel *p, double x, double y, double dx, double dy, const char *text)
{
    if (!p || !text)
        return PLOT_EINVAL;
    item *it = add_item(p, IT_TEXT, NULL, text);
    if (!it)
        return PLOT_ENOMEM;
    it->a = x;
    it->b = y;
    it->dx = dx;
    it->dy = dy;
    return PLOT_OK;
}

/* ---- ticks ---- */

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

/* Format tick value v of axis a as UTF-8 text with a true minus sign. */
static void tick_text(const axis *a, double v, char *buf, size_t len)
{
    double x = v / pow(10.0, a->exp10);
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*f", a->decimals, x);
    if (tmp[0] == '-') {
        int zero = 1;
        for (const char *c = tmp + 1; *c; c++)
            if (*c >= '1' && *c <= '9')
                zero = 0;
        if (zero)
            snprintf(buf, len, "%.60s", tmp + 1);
        else
            snprintf(buf, len, "\xe2\x88\x92%.56s", tmp + 1);
    } else
        snprintf(buf, len, "%.60s", tmp);
}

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

/* ---- text with _{sub} and ^{sup} ---- */

static void run_one(cairo_t *cr, const char *s, int level, double size, double *x, double y,
                    int draw)
{
    double fs = level ? 0.7 * size : size;
    double shift = level < 0 ? 0.22 * size : level > 0 ? -0.42 * size : 0;
    cairo_set_font_size(cr, fs);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    if (draw) {
        cairo_move_to(cr, *x, y + shift);
        cairo_show_text(cr, s);
    }
    *x += e.x_advance;
}

/* Walk the markup; returns the advance. Draws when draw != 0, with the left baseline at x, y. */
static double text_walk(cairo_t *cr, const char *s, double size, double x, double y, int draw)
{
    char buf[512];
    double x0 = x;
    while (*s) {
        int level = 0;
        size_t n = 0;
        if ((s[0] == '_' || s[0] == '^') && s[1] == '{') {
            level = s[0] == '_' ? -1 : 1;
            s += 2;
            while (s[n] && s[n] != '}')
                n++;
        } else {
            while (s[n] && !((s[n] == '_' || s[n] == '^') && s[n + 1] == '{'))
                n++;
        }
        size_t m = n < sizeof buf - 1 ? n : sizeof buf - 1;
        memcpy(buf, s, m);
        buf[m] = 0;
        if (m)
            run_one(cr, buf, level, size, &x, y, draw);
        s += n;
        if (level && *s == '}')
            s++;
    }
    return x - x0;
}

static double text_width(cairo_t *cr, const char *s, double size)
{
    return text_walk(cr, s, size, 0, 0, 0);
}

static void font(cairo_t *cr, int bold)
{
    cairo_select_font_face(cr, FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
}

/* Draw text with anchor ax (0 left, 0.5 centre, 1 right) and baseline y. */
static void text_at(cairo_t *cr, const char *s, double size, double x, double y, double ax)
{
    double w = text_width(cr, s, size);
    text_walk(cr, s, size, x - ax * w, y, 1);
}

/* The font size at which s fits into max px (size itself when it fits). */
static double fit_size(cairo_t *cr, const char *s, double size, double max)
{
    double w = text_width(cr, s, size);
    return w > max && w > 0 ? size * max / w : size;
}

/* ---- data ranges and layout ---- */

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
            font(cr, 0);
            for (int i = 0; i < a->nt; i++) {
                tick_text(a, a->t[i], b, sizeof b);
                wmax = fmax(wmax, text_width(cr, b, F->tick));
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
    font(cr, 0);
    for (int i = 0; i < a->nt; i++) {
        tick_text(a, a->t[i], b, sizeof b);
        w = fmax(w, text_width(cr, b, F->tick));
    }
    return w;
}

static int has_legend(const plot_panel *p)
{
    if (p->legend == PLOT_LEGEND_NONE)
        return 0;
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].label && p->it[k].kind != IT_TEXT)
            return 1;
    return 0;
}

static void legend_size(cairo_t *cr, const fonts *F, const plot_panel *p, double *w, double *h)
{
    double tw = 0;
    int n = 0;
    font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].label && p->it[k].kind != IT_TEXT) {
            tw = fmax(tw, text_width(cr, p->it[k].label, F->legend));
            n++;
        }
    *w = tw + 3.6 * F->legend;
    *h = n * 1.35 * F->legend + 0.6 * F->legend;
}

static void layout_all(cairo_t *cr, const plot_figure *f, const fonts *F, layout *L)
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
            if (has_legend(p) && p->legend == PLOT_LEGEND_OUTSIDE) {
                double lw, lh;
                legend_size(cr, F, p, &lw, &lh);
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

/* ---- drawing ---- */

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
    legend_size(cr, F, p, &lw, &lh);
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
    font(cr, 0);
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
        text_at(cr, it->label, F->legend, x + 3.0 * F->legend, yy + 0.36 * F->legend, 0);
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
    font(cr, 0);
    for (size_t k = 0; k < p->n; k++)
        if (p->it[k].kind == IT_TEXT)
            text_at(cr, p->it[k].label, F->legend, px(&t, p->it[k].a) + p->it[k].dx * s,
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
    font(cr, 0);
    for (int i = 0; i < l->xa.nt; i++) {
        tick_text(&l->xa, l->xa.t[i], b, sizeof b);
        text_at(cr, b, F->tick, px(&t, l->xa.t[i]), t.by + t.bh + 0.4 * F->tick + 0.9 * F->tick,
                0.5);
    }
    for (int i = 0; i < l->ya.nt; i++) {
        tick_text(&l->ya, l->ya.t[i], b, sizeof b);
        text_at(cr, b, F->tick, t.bx - 0.4 * F->tick, py(&t, l->ya.t[i]) + 0.36 * F->tick, 1.0);
    }
    if (l->xa.exp10) {
        snprintf(b, sizeof b,
                 "\xc3\x97"
                 "10^{%d}",
                 l->xa.exp10);
        text_at(cr, b, F->tick, t.bx + t.bw + 0.3 * F->tick, t.by + t.bh + 1.3 * F->tick, 0);
    }
    if (l->ya.exp10) {
        snprintf(b, sizeof b,
                 "\xc3\x97"
                 "10^{%d}",
                 l->ya.exp10);
        text_at(cr, b, F->tick, t.bx, t.by - 0.45 * F->tick, 0);
    }

    /* axis titles */
    if (p->xlabel)
        text_at(cr, p->xlabel, fit_size(cr, p->xlabel, F->label, t.bw), t.bx + 0.5 * t.bw,
                t.by + t.bh + 0.4 * F->tick + 1.2 * F->tick + 1.25 * F->label, 0.5);
    if (p->ylabel) {
        double xl = t.bx - 0.4 * F->tick - l->ytickw - 0.45 * F->label;
        cairo_save(cr);
        cairo_translate(cr, xl, t.by + 0.5 * t.bh);
        cairo_rotate(cr, -M_PI / 2);
        text_at(cr, p->ylabel, fit_size(cr, p->ylabel, F->label, t.bh), 0, 0, 0.5);
        cairo_restore(cr);
    }

    /* letter and title */
    double ty = t.by - 0.6 * F->letter;
    double lend = t.bx;
    if (f->letters) {
        snprintf(b, sizeof b, "(%c)", 'a' + idx);
        font(cr, 1);
        double lx =
            fmax(t.bx - l->ytickw - 0.4 * F->tick - (p->ylabel ? 1.3 * F->label : 0), 2 * s);
        text_at(cr, b, F->letter, lx, ty, 0);
        lend = fmax(lend, lx + text_width(cr, b, F->letter) + 0.6 * F->title);
        font(cr, 0);
    }
    if (p->title) {
        /* centred over the box, pushed right of the letter, shrunk to fit */
        double right = t.bx + t.bw;
        double size = fit_size(cr, p->title, F->title, right - lend);
        double w = text_width(cr, p->title, size);
        double x = fmax(lend, t.bx + 0.5 * t.bw - 0.5 * w);
        text_at(cr, p->title, size, x, ty, 0);
    }
    if (has_legend(p))
        draw_legend(cr, F, p, &t);
}

static void draw_figure(cairo_t *cr, const plot_figure *f)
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
    layout_all(cr, f, &F, L);
    for (int i = 0; i < f->npanels; i++)
        draw_panel(cr, f, &F, &L[i], i);
    if (f->caption) {
        font(cr, 0);
        double size = F.caption;
        double w = text_width(cr, f->caption, size);
        if (w > f->w - 2 * F.caption)
            size *= (f->w - 2 * F.caption) / w;
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text_at(cr, f->caption, size, f->w / 2.0, f->h - 0.7 * F.caption, 0.5);
    }
}

int plot_format_of(const char *path)
{
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (!dot || strchr(dot, '/'))
        return -1;
    if (!strcmp(dot, ".png") || !strcmp(dot, ".PNG"))
        return PLOT_PNG;
    if (!strcmp(dot, ".svg") || !strcmp(dot, ".SVG"))
        return PLOT_SVG;
    if (!strcmp(dot, ".pdf") || !strcmp(dot, ".PDF"))
        return PLOT_PDF;
    return -1;
}

int plot_save(plot_figure *f, const char *path, char *err, size_t errlen)
{
    if (!f || !path) {
        snprintf(err, errlen, "no figure or no file name");
        return PLOT_EINVAL;
    }
    for (int i = 0; i < f->npanels; i++)
        if (f->p[i].err) {
            snprintf(err, errlen, "out of memory while building the figure");
            return PLOT_ENOMEM;
        }
    int fmt = plot_format_of(path);
    if (fmt < 0) {
        const char *dot = strrchr(path, '.');
        if (dot && !strchr(dot, '/'))
            snprintf(err, errlen, "%s: unknown image format '%s' (use .png, .svg or .pdf)", path,
                     dot);
        else
            snprintf(err, errlen, "%s: no image extension (use .png, .svg or .pdf)", path);
        return PLOT_EFORMAT;
    }
    if (atomic_check_writable(path) != 0) {
        snprintf(err, errlen, "%s: cannot write here: %s", path, strerror(errno));
        return PLOT_EIO;
    }
    char tmp[4200];
    atomic_tmpname(path, tmp, sizeof tmp);
    cairo_surface_t *sf;
    if (fmt == PLOT_PNG)
        sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, f->w, f->h);
    else if (fmt == PLOT_SVG)
        sf = cairo_svg_surface_create(tmp, f->w, f->h);
    else
        sf = cairo_pdf_surface_create(tmp, f->w, f->h);
    cairo_t *cr = cairo_create(sf);
    draw_figure(cr, f);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) {
        if (fmt == PLOT_PNG)
            st = cairo_surface_write_to_png(sf, tmp);
        else {
            cairo_surface_finish(sf);
            st = cairo_surface_status(sf);
        }
    }
    cairo_surface_destroy(sf);
    if (st != CAIRO_STATUS_SUCCESS) {
        remove(tmp);
        snprintf(err, errlen, "%s: %s", path, cairo_status_to_string(st));
        return st == CAIRO_STATUS_WRITE_ERROR ? PLOT_EIO : PLOT_ECAIRO;
    }
    if (rename(tmp, path) != 0) {
        int e = errno;
        remove(tmp);
        snprintf(err, errlen, "%s: cannot rename the finished file into place: %s", path,
                 strerror(e));
        return PLOT_EIO;
    }
    return PLOT_OK;
}

/* ---- text helpers for other Cairo drawers (plot_text.h) ---- */

void plot_text_font(cairo_t *cr, int bold)
{
    font(cr, bold);
}

double plot_text_width(cairo_t *cr, const char *s, double size)
{
    return text_width(cr, s, size);
}

void plot_text_draw(cairo_t *cr, const char *s, double size, double x, double y, double ax)
{
    text_at(cr, s, size, x, y, ax);
}

void plot_tick_format(double v, double step, char *buf, size_t len)
{
    axis a;
    memset(&a, 0, sizeof a);
    a.step = step;
    int d = step > 0 ? (int)ceil(-log10(step) - 1e-9) : 0;
    a.decimals = d > 0 ? d : 0;
    tick_text(&a, v, buf, len);
}
