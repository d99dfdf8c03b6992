/*
 * Heat-map PNGs. Each grid point is a cell centred on its parameter values; the axes span
 * the cells' outer edges. The colour scale runs from the smallest to the largest finite value
 * (a single value gets a unit range around it), or for a signed quantity symmetrically about
 * zero, so white is zero and blue and red say the sign; a positive quantity spanning more than
 * ten times (log_z) is coloured by its logarithm. The colours are the 3D surface's
 * (fig3d_sequential, fig3d_diverging). The file is written to a temporary name and
 * renamed, so a failed write leaves nothing behind.
 */
#include "heatmap.h"
#include "fig3d.h"
#include "fileio.h"
#include "plot.h"
#include "pngfile.h"

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* The colour of value z on the map: viridis over [zmin, zmax], or the diverging map over
 * [-zmax, zmax] (zmin = -zmax) for a signed quantity. */
static void colormap(double z, double zmin, double zmax, int diverging, double *r, double *g,
                     double *b)
{
    unsigned c =
        diverging ? fig3d_diverging(z / zmax) : fig3d_sequential((z - zmin) / (zmax - zmin));
    *r = ((c >> 16) & 255) / 255.0;
    *g = ((c >> 8) & 255) / 255.0;
    *b = (c & 255) / 255.0;
}

static void text_at(cairo_t *cr, double x, double y, double ax, double ay, const char *s)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_move_to(cr, x - ax * e.width - e.x_bearing, y - ay * e.height - e.y_bearing);
    cairo_show_text(cr, s);
}

static void fmt_tick(char *buf, size_t n, double v, double step)
{
    if (fabs(v) < 1e-12 * step)
        v = 0;
    snprintf(buf, n, "%.4g", v);
}

/* The hatched white of a +inf cell (a second cue beside the colour that survives greyscale). */
static void nodata_cell(cairo_t *cr, double x, double y, double w, double h)
{
    cairo_save(cr);
    cairo_rectangle(cr, x, y, w, h);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    cairo_set_line_width(cr, 1.0);
    double d = 8.0;
    for (double u = -h; u < w; u += d) {
        cairo_move_to(cr, x + u, y + h);
        cairo_line_to(cr, x + u + h, y);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* The value on the colour scale (log10 z on a log scale; NaN: no colour). */
static double scale_of(double z, int logz)
{
    if (!isfinite(z))
        return NAN;
    return logz ? (z > 0 ? log10(z) : NAN) : z;
}

/* Ticks of a log colour bar, in log10: 1, 2, 5 times the powers of ten inside [lo, hi] (the
 * powers alone over four decades, every digit when those are fewer than three); how many. */
static int log_ticks(double lo, double hi, double *t, int max)
{
    static const int some[] = {1, 2, 5}, every[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    int n = 0;
    for (int pass = 0; pass < 2 && n < 3; pass++) {
        const int *m = pass ? every : some;
        int nm = pass ? 9 : hi - lo > 4 ? 1 : 3; /* powers of ten alone over four decades */
        n = 0;
        for (int e = (int)floor(lo) - 1; e <= (int)ceil(hi) && n < max; e++)
            for (int k = 0; k < nm && n < max; k++) {
                double v = log10(m[k]) + e;
                if (v >= lo - 1e-9 && v <= hi + 1e-9)
                    t[n++] = v;
            }
    }
    return n;
}

/* The legend under the colour bar: the no-data colours the map shows. */
static void nodata_legend(cairo_t *cr, const heatmap_spec *s, int have_inf, int have_nan, double x,
                          double y, double fs)
{
    double sw = 1.6 * fs, sh = 1.1 * fs;
    cairo_set_font_size(cr, fs);
    if (have_inf) {
        nodata_cell(cr, x, y, sw, sh);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_rectangle(cr, x, y, sw, sh);
        cairo_stroke(cr);
        text_at(cr, x + sw + 0.5 * fs, y + 0.5 * sh, 0.0, 0.5, s->inf_label);
        y += 1.6 * sh;
    }
    if (have_nan) {
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_rectangle(cr, x, y, sw, sh);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_stroke(cr);
        text_at(cr, x + sw + 0.5 * fs, y + 0.5 * sh, 0.0, 0.5, "run stopped");
    }
}

static void set_err(char *err, size_t len, const char *msg, const char *path)
{
    if (err && len)
        snprintf(err, len, "%s: %s", path, msg);
}

/* The colour bar right of the box at z[0]..z[1] (log10 when logz), its ticks and label, and
 * the no-data legend under it; box: the plot's right, top and bottom edges and the image's size. */
static void colour_bar(cairo_t *cr, const heatmap_spec *s, const double *z, int logz, int have_inf,
                       int have_nan, const double *box)
{
    double zmin = z[0], zmax = z[1], R = box[0], T = box[1], B = box[2], W = box[3], H = box[4];
    double fs = 0.018 * H, t[64], step;
    char buf[64];
    int nt;
    double bx = R + 0.04 * W, bw = 0.03 * W;
    for (int k = 0; k < 256; k++) {
        double r, g, b;
        colormap(zmin + (zmax - zmin) * k / 255.0, zmin, zmax, s->signed_z, &r, &g, &b);
        cairo_set_source_rgb(cr, r, g, b);
        double y0 = B - (k + 1) * (B - T) / 256.0;
        cairo_rectangle(cr, bx, y0, bw, (B - T) / 256.0 + 0.5);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, bx, T, bw, B - T);
    cairo_stroke(cr);
    cairo_set_font_size(cr, fs);
    nt = logz ? log_ticks(zmin, zmax, t, 64) : plot_nice_ticks(zmin, zmax, 8, t, 64, &step);
    for (int k = 0; k < nt; k++) {
        double py = B - (t[k] - zmin) / (zmax - zmin) * (B - T);
        cairo_move_to(cr, bx + bw, py);
        cairo_line_to(cr, bx + bw + 5, py);
        cairo_stroke(cr);
        if (logz)
            snprintf(buf, sizeof buf, "%.4g", pow(10, t[k]));
        else
            fmt_tick(buf, sizeof buf, t[k], step);
        text_at(cr, bx + bw + 8, py, 0.0, 0.5, buf);
    }
    if (s->inf_label && (have_inf || have_nan))
        nodata_legend(cr, s, have_inf, have_nan, bx - 0.02 * W, B + 0.045 * H, fs);
    cairo_set_font_size(cr, 1.1 * fs);
    cairo_save(cr);
    cairo_translate(cr, W - 0.02 * W, 0.5 * (T + B));
    cairo_rotate(cr, -M_PI / 2);
    text_at(cr, 0, 0, 0.5, 1.0, s->zlabel ? s->zlabel : "z");
    cairo_restore(cr);
}

int heatmap_png(const heatmap_spec *s, const char *path, char *err, size_t errlen)
{
    if (!s || !s->z || s->nx < 1 || s->ny < 1) {
        set_err(err, errlen, "nothing to draw", path);
        return -1;
    }
    int W = s->width > 0 ? s->width : 1000, H = s->height > 0 ? s->height : 800;
    double zmin = HUGE_VAL, zmax = -HUGE_VAL;
    size_t n = (size_t)s->nx * s->ny;
    int have_inf = 0, have_nan = 0;
    for (size_t k = 0; k < n; k++) {
        double z = scale_of(s->z[k], s->log_z);
        have_inf |= s->z[k] == HUGE_VAL;
        have_nan |= isnan(z) && s->z[k] != HUGE_VAL;
        if (isfinite(z)) {
            zmin = fmin(zmin, z);
            zmax = fmax(zmax, z);
        }
    }
    /* a log scale only where it spans more than a decade */
    int logz = s->log_z && zmin <= zmax && zmax - zmin > 1;
    if (s->log_z && !logz && zmin <= zmax) {
        zmin = pow(10, zmin);
        zmax = pow(10, zmax);
    }
    if (!(zmin <= zmax)) {
        zmin = 0;
        zmax = 1;
    } else if (s->signed_z) {
        zmax = fmax(fabs(zmin), fabs(zmax));
        if (!(zmax > 0))
            zmax = 1;
        zmin = -zmax;
    } else if (zmax - zmin <= 1e-300 * fmax(1.0, fabs(zmax))) {
        zmin -= 0.5;
        zmax += 0.5;
    }
    /* cell edges in parameter units */
    double dx = s->nx > 1 ? (s->x1 - s->x0) / (s->nx - 1) : 1.0;
    double dy = s->ny > 1 ? (s->y1 - s->y0) / (s->ny - 1) : 1.0;
    double xa = s->x0 - 0.5 * dx, xb = s->x1 + 0.5 * dx;
    double ya = s->y0 - 0.5 * dy, yb = s->y1 + 0.5 * dy;
    double L = 0.10 * W, R = W - 0.20 * W, T = 0.08 * H, B = H - 0.12 * H;
    char tmp[4200];
    fileio_tmpname(path, tmp, sizeof tmp);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(sf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    /* cells */
    double cw = (R - L) / s->nx, ch = (B - T) / s->ny;
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (int j = 0; j < s->ny; j++)
        for (int i = 0; i < s->nx; i++) {
            double z0 = s->z[(size_t)j * s->nx + i], r = 0.6, g = 0.6, b = 0.6;
            double z = scale_of(z0, logz);
            if (isfinite(z))
                colormap(z, zmin, zmax, s->signed_z, &r, &g, &b);
            /* row 0 at the bottom; cell edges on whole pixels, no antialiasing: no seams */
            double xa0 = floor(L + i * cw + 0.5), xa1 = floor(L + (i + 1) * cw + 0.5);
            double yb0 = floor(B - (j + 1) * ch + 0.5), yb1 = floor(B - j * ch + 0.5);
            if (z0 == HUGE_VAL && s->inf_label) {
                nodata_cell(cr, xa0, yb0, xa1 - xa0, yb1 - yb0);
                continue;
            }
            cairo_set_source_rgb(cr, r, g, b);
            cairo_rectangle(cr, xa0, yb0, xa1 - xa0, yb1 - yb0);
            cairo_fill(cr);
        }
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    double fs = 0.018 * H;
    cairo_set_font_size(cr, fs);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, L, T, R - L, B - T);
    cairo_stroke(cr);
    double t[64], step;
    char buf[64];
    int nt = plot_nice_ticks(xa, xb, 8, t, 64, &step);
    for (int k = 0; k < nt; k++) {
        double px = L + (t[k] - xa) / (xb - xa) * (R - L);
        cairo_move_to(cr, px, B);
        cairo_line_to(cr, px, B + 6);
        cairo_stroke(cr);
        fmt_tick(buf, sizeof buf, t[k], step);
        text_at(cr, px, B + 10, 0.5, 0.0, buf);
    }
    nt = plot_nice_ticks(ya, yb, 8, t, 64, &step);
    for (int k = 0; k < nt; k++) {
        double py = B - (t[k] - ya) / (yb - ya) * (B - T);
        cairo_move_to(cr, L - 6, py);
        cairo_line_to(cr, L, py);
        cairo_stroke(cr);
        fmt_tick(buf, sizeof buf, t[k], step);
        text_at(cr, L - 10, py, 1.0, 0.5, buf);
    }
    cairo_set_font_size(cr, 1.2 * fs);
    text_at(cr, 0.5 * (L + R), H - 0.035 * H, 0.5, 1.0, s->xlabel ? s->xlabel : "x");
    cairo_save(cr);
    cairo_translate(cr, 0.025 * W, 0.5 * (T + B));
    cairo_rotate(cr, -M_PI / 2);
    text_at(cr, 0, 0, 0.5, 0.0, s->ylabel ? s->ylabel : "y");
    cairo_restore(cr);
    if (s->title)
        text_at(cr, 0.5 * (L + R), 0.5 * T, 0.5, 0.5, s->title);
    colour_bar(cr, s, (double[]){zmin, zmax}, logz, have_inf, have_nan, (double[]){R, T, B, W, H});
    cairo_status_t cst = cairo_status(cr);
    cairo_destroy(cr);
    if (cst != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(sf);
        set_err(err, errlen, cairo_status_to_string(cst), path);
        return -1;
    }
    cst = pngfile_write(sf, tmp, s->dpi > 0 ? s->dpi : 96);
    cairo_surface_destroy(sf);
    if (cst != CAIRO_STATUS_SUCCESS) {
        remove(tmp);
        set_err(err, errlen, "cannot write the PNG", path);
        return -1;
    }
    if (fileio_place(tmp, path) != 0) {
        set_err(err, errlen, "cannot rename the PNG into place", path);
        return -1;
    }
    return 0;
}
