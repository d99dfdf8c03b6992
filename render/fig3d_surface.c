/*
 * Colour maps (viridis; ColorBrewer RdBu, both colour-blind safe) and the shaded surface of a
 * scalar over a two-parameter grid: a lit mesh with per-vertex colours and a light grid on it,
 * holes where a value is missing, in an axes box, with a colour bar on the right.
 */
#include "fig3d.h"
#include "fig3d_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "plot_text.h"

static unsigned lerp_table(const unsigned *c, int n, double t)
{
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    double u = t * (n - 1);
    int k = (int)u;
    if (k > n - 2)
        k = n - 2;
    return fig3d_mix(c[k], c[k + 1], u - k);
}

unsigned fig3d_sequential(double t)
{
    /* viridis */
    static const unsigned c[9] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                  0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
    return lerp_table(c, 9, t);
}

unsigned fig3d_diverging(double t)
{
    /* ColorBrewer RdBu (colour-blind safe): blue for negative, red for positive */
    static const unsigned c[9] = {0x2166AC, 0x4393C3, 0x92C5DE, 0xD1E5F0, 0xF7F7F7,
                                  0xFDDBC7, 0xF4A582, 0xD6604D, 0xB2182B};
    return lerp_table(c, 9, 0.5 * (t + 1));
}

/* The surface: its colour map, colour bar and drawing. */

typedef struct cmap {
    int diverging;
    double lo, hi; /* value range of the bar */
} cmap;

static unsigned cmap_color(const cmap *m, double v)
{
    if (m->diverging)
        return fig3d_diverging(v / m->hi);
    return fig3d_sequential((v - m->lo) / (m->hi - m->lo));
}

static void colour_bar(cairo_t *cr, const cmap *m, const char *label, double x, double y, double w,
                       double h, double fs, double ts)
{
    int n = (int)h;
    for (int i = 0; i < n; i++) {
        double v = m->hi - (m->hi - m->lo) * (i + 0.5) / n, r, g, b;
        fig3d_rgb_of(cmap_color(m, v), &r, &g, &b);
        cairo_set_source_rgb(cr, r, g, b);
        cairo_rectangle(cr, x, y + i, w, 1.2);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(1, fs / 16));
    cairo_rectangle(cr, x, y, w, h);
    cairo_stroke(cr);
    double t[MAXT], step = 1;
    int nt = plot_nice_ticks(m->lo, m->hi, 6, t, MAXT, &step);
    plot_tickfmt fmt;
    plot_tickfmt_of(t, nt, step, 0, &fmt);
    double maxw = 0;
    plot_text_font(cr, 0);
    for (int i = 0; i < nt; i++) {
        double yy = y + h * (m->hi - t[i]) / (m->hi - m->lo);
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 0.4 * fs, yy);
        cairo_stroke(cr);
        char lab[64];
        plot_tickfmt_text(&fmt, t[i], lab, sizeof lab);
        plot_text_draw(cr, lab, fs, x + w + 0.6 * fs, yy + 0.36 * fs, 0);
        maxw = fmax(maxw, plot_text_width(cr, lab, fs));
    }
    char title[256], note[96];
    plot_tickfmt_note(&fmt, note, sizeof note);
    snprintf(title, sizeof title, "%s%s%s%s", label ? label : "", note[0] ? "  (" : "", note,
             note[0] ? ")" : "");
    if (title[0])
        fig3d_text_rot(cr, title, ts, x + w + 0.9 * fs + maxw + 0.8 * ts, y + h / 2, -M_PI / 2);
}

int fig3d_surface(const fig3d_surface_spec *s, const char *path, char *err, size_t errlen)
{
    if (!s || !s->z || s->nx < 2 || s->ny < 2) {
        fig3d_set_err(err, errlen, "%s: a surface needs at least 2 x 2 points%s", path, "");
        return -1;
    }
    int W = s->width, H = s->height;
    units3d U;
    fig3d_units(W, H, s->dpi, &U);
    double fs = U.fs, ts = U.ts;
    double capH = fig3d_caption_height(s->caption, W, &U);
    double barW = 2.0 * fs + 4.5 * fs + 1.6 * ts;
    int iw = (int)floor(W - barW), ih = (int)floor(H - capH);
    char gerr[256];
    int gst;
    gl3d_scene *sc = gl3d_new(iw > 16 ? iw : 16, ih > 16 ? ih : 16, &gst, gerr, sizeof gerr);
    if (!sc) {
        fig3d_set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    size_t n = (size_t)s->nx * (size_t)s->ny;
    double zlo = HUGE_VAL, zhi = -HUGE_VAL;
    for (size_t k = 0; k < n; k++)
        if (isfinite(s->z[k])) {
            zlo = fmin(zlo, s->z[k]);
            zhi = fmax(zhi, s->z[k]);
        }
    if (!(zlo <= zhi)) {
        gl3d_free(sc);
        fig3d_set_err(err, errlen, "%s: no point of the grid has a value%s", path, "");
        return -1;
    }
    axes3d A = FIG3D_AXES(1.3, 1.3, 0.75, s, U.lw);
    fig3d_axes_range(&A, 0, fmin(s->x0, s->x1), fmax(s->x0, s->x1), 0);
    fig3d_axes_range(&A, 1, fmin(s->y0, s->y1), fmax(s->y0, s->y1), 0);
    fig3d_axes_range(&A, 2, zlo, zhi, 0.04);
    cmap m = {0, zlo, zhi};
    if ((zlo < 0 && zhi > 0) || (s->signed_z && (zlo != 0 || zhi != 0))) {
        m.diverging = 1;
        m.hi = fmax(-zlo, zhi);
        m.lo = -m.hi;
    } else if (!(zhi > zlo)) {
        m.lo = zlo - 0.5;
        m.hi = zhi + 0.5;
    }
    double top =
        fig3d_axes_camera(sc, &A, s->az, s->el, iw, ih, fs, ts, s->title != NULL, 1.0 * fs);
    double mb = FIG3D_BOTTOM * fs;
    double *xyz = malloc(n * 3 * sizeof *xyz);
    unsigned *rgb = malloc(n * sizeof *rgb);
    int ok = xyz && rgb;
    if (!ok)
        fig3d_set_err(err, errlen, "%s: out of memory%s", path, "");
    for (int j = 0; ok && j < s->ny; j++)
        for (int i = 0; i < s->nx; i++) {
            size_t k = (size_t)j * (size_t)s->nx + (size_t)i;
            double d[3] = {s->x0 + (s->x1 - s->x0) * i / (s->nx - 1),
                           s->y0 + (s->y1 - s->y0) * j / (s->ny - 1), s->z[k]};
            fig3d_world(&A, d, xyz + 3 * k);
            if (!isfinite(s->z[k]))
                xyz[3 * k + 2] = NAN;
            rgb[k] = isfinite(s->z[k]) ? cmap_color(&m, s->z[k]) : 0x999999;
        }
    if (ok) {
        gl3d_shine(sc, 0.15);
        gl3d_color(sc, 0xFFFFFF, 1);
        gl3d_mesh(sc, xyz, rgb, s->nx, s->ny, s->join_x, s->join_y);
        /* grid lines on the surface, every few points, slightly lifted, as separate segments
         * so that they break where the surface does */
        /* the cells the mesh draws (all four edges joined, all corners finite): a grid line
         * is drawn along an edge of a drawn cell only */
        unsigned char *cell = calloc((size_t)(s->nx - 1) * (size_t)(s->ny - 1), 1);
        for (int j = 0; cell && j + 1 < s->ny; j++)
            for (int i = 0; i + 1 < s->nx; i++) {
                size_t k = (size_t)j * (size_t)s->nx + (size_t)i;
                int d = isfinite(s->z[k]) && isfinite(s->z[k + 1]) &&
                        isfinite(s->z[k + (size_t)s->nx]) && isfinite(s->z[k + (size_t)s->nx + 1]);
                if (s->join_x)
                    d = d && s->join_x[(size_t)j * (size_t)(s->nx - 1) + (size_t)i] &&
                        s->join_x[(size_t)(j + 1) * (size_t)(s->nx - 1) + (size_t)i];
                if (s->join_y)
                    d = d && s->join_y[k] && s->join_y[k + 1];
                cell[(size_t)j * (size_t)(s->nx - 1) + (size_t)i] = (unsigned char)d;
            }
        int every = s->nx > 24 ? s->nx / 12 : 1;
        size_t nseg = 2 * ((size_t)s->nx * (size_t)s->ny + 1);
        double(*ln)[3] = malloc(nseg * 2 * sizeof *ln);
        gl3d_color(sc, 0x404040, 0.35);
        for (int pass = 0; ln && pass < 2; pass++) {
            int na = pass ? s->ny : s->nx, nb = pass ? s->nx : s->ny;
            int ev = pass ? (s->ny > 24 ? s->ny / 12 : 1) : every;
            size_t q = 0;
            for (int a = 0; a < na; a += ev)
                for (int b = 0; b + 1 < nb; b++) {
                    int i = pass ? b : a, j = pass ? a : b;
                    size_t k0 = (size_t)j * (size_t)s->nx + (size_t)i;
                    size_t k1 = pass ? k0 + 1 : k0 + (size_t)s->nx;
                    /* the cells on either side of the edge */
                    size_t cw = (size_t)(s->nx - 1);
                    int side = 0;
                    if (cell && pass) {
                        side = (j > 0 && cell[(size_t)(j - 1) * cw + (size_t)i]) ||
                               (j + 1 < s->ny && cell[(size_t)j * cw + (size_t)i]);
                    } else if (cell) {
                        side = (i > 0 && cell[(size_t)j * cw + (size_t)(i - 1)]) ||
                               (i + 1 < s->nx && cell[(size_t)j * cw + (size_t)i]);
                    }
                    if (!side)
                        continue;
                    for (int t = 0; t < 2; t++) {
                        const double *v = xyz + 3 * (t ? k1 : k0);
                        ln[q][0] = v[0];
                        ln[q][1] = v[1];
                        ln[q][2] = v[2] + 0.002;
                        q++;
                    }
                }
            if (q)
                gl3d_lines(sc, (const double(*)[3])ln, q, 0.8 * U.lw, 0);
        }
        free(ln);
        free(cell);
    }
    free(xyz);
    free(rgb);
    out_file of;
    if (!ok || fig3d_open_rendered(sc, path, W, H, s->dpi, &of, err, errlen)) {
        gl3d_free(sc);
        return -1;
    }
    cairo_t *cr = of.cr;
    fig3d_axes_labels(cr, sc, &A, fs, ts, iw, ih);
    fig3d_draw_title(cr, s->title, W / 2.0, 1.3 * ts, W - 2 * ts, ts);
    colour_bar(cr, &m, s->zlabel, iw + 0.5 * fs, top + 0.5 * ts, 1.4 * fs,
               ih - top - mb * 0.6 - 0.5 * ts, fs, ts);
    fig3d_draw_caption(cr, s->caption, W, H, &U);
    gl3d_free(sc);
    return fig3d_out_close(&of, 1, err, errlen);
}
