/*
 * The plotting layer's figures: panels collect items (lines, points, bands, reference lines,
 * text) with copies of their data; plot_save lays everything out (plot_layout.c), draws it in
 * one pass (plot_draw.c) onto a Cairo surface chosen by the file extension and renames the
 * finished file into place. A print figure is drawn in points: its PDF and SVG page is its size,
 * its PNG surface is dpi/72 times larger with the drawing scaled to it, written with a pHYs
 * chunk (pngfile.c). Cairo's error state is checked once, at the end of the figure.
 */
#include "plot.h"
#include "plot_impl.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "pngfile.h"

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

/* A figure of w x h drawing units; no checks. */
static plot_figure *figure_new(double w, double h, double dpi, int rows, int cols)
{
    plot_figure *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->w = w;
    f->h = h;
    f->dpi = dpi;
    f->rows = rows;
    f->cols = cols;
    f->npanels = rows * cols;
    f->letters = f->npanels > 1;
    for (int i = 0; i < f->npanels; i++)
        f->p[i].legend = PLOT_LEGEND_AUTO;
    return f;
}

plot_figure *plot_new(int width, int height, int rows, int cols)
{
    if (width < 100 || height < 100 || width > 20000 || height > 20000 || rows < 1 || cols < 1 ||
        rows * cols > MAX_PANELS)
        return NULL;
    return figure_new(width, height, 0, rows, cols);
}

plot_figure *plot_new_print(double width_pt, double height_pt, double dpi, int rows, int cols)
{
    if (!(width_pt >= 36 && height_pt >= 36 && width_pt <= 2000 && height_pt <= 2000) ||
        !(dpi >= 72 && dpi <= 2400) || width_pt * dpi / 72 > 20000 ||
        height_pt * dpi / 72 > 20000 || rows < 1 || cols < 1 || rows * cols > MAX_PANELS)
        return NULL;
    return figure_new(width_pt, height_pt, dpi, rows, cols);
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

void plot_xlog(plot_panel *p, int on)
{
    p->xlog = on != 0;
}

void plot_ylog(plot_panel *p, int on)
{
    p->ylog = on != 0;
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

int plot_tiles(plot_panel *p, const double *x, const double *y, size_t n, double w, double h,
               const plot_style *s, int hatch, const char *label)
{
    if (!p || !(w > 0) || !(h > 0) || hatch < PLOT_HATCH_NONE || hatch > PLOT_HATCH_HORIZ)
        return PLOT_EINVAL;
    int st = add_series(p, IT_TILES, x, y, n, s, label);
    if (st != PLOT_OK)
        return st;
    item *it = &p->it[p->n - 1];
    it->a = w;
    it->b = h;
    it->hatch = hatch;
    return PLOT_OK;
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
    if (fileio_check_writable(path) != 0) {
        snprintf(err, errlen, "%s: cannot write here: %s", path, fileio_strerror(errno));
        return PLOT_EIO;
    }
    char tmp[4200];
    fileio_tmpname(path, tmp, sizeof tmp);
    cairo_surface_t *sf;
    int pw, ph;
    plot_png_size(f, &pw, &ph);
    if (fmt == PLOT_PNG)
        sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pw, ph);
    else if (fmt == PLOT_SVG)
        sf = cairo_svg_surface_create(tmp, f->w, f->h);
    else
        sf = cairo_pdf_surface_create(tmp, f->w, f->h);
    if (fmt == PLOT_PDF)
        cairo_pdf_surface_set_metadata(sf, CAIRO_PDF_METADATA_CREATOR, "capsule");
    cairo_t *cr = cairo_create(sf);
    if (fmt == PLOT_PNG && f->dpi > 0)
        cairo_scale(cr, pw / f->w, ph / f->h);
    plot_draw_figure(cr, f);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) {
        if (fmt == PLOT_PNG)
            st = pngfile_write(sf, tmp, f->dpi > 0 ? f->dpi : 96);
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
    if (fileio_place(tmp, path) != 0) {
        snprintf(err, errlen, "%s: cannot put the finished file in place: %s", path,
                 fileio_strerror(errno));
        return PLOT_EIO;
    }
    return PLOT_OK;
}

void plot_png_size(const plot_figure *f, int *w, int *h)
{
    double k = f->dpi > 0 ? f->dpi / 72 : 1;
    *w = (int)lround(f->w * k);
    *h = (int)lround(f->h * k);
}

long plot_legend_covered(plot_figure *f, int i)
{
    if (!f || i < 0 || i >= f->npanels)
        return -1;
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 16, 16);
    cairo_t *cr = cairo_create(sf);
    fonts F;
    plot_fonts(f, &F);
    layout L[MAX_PANELS];
    plot_layout_figure(cr, f, &F, L);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return L[i].has_legend ? L[i].covered : -1;
}
