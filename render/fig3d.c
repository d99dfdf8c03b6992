/*
 * 3D figures. An axes box maps data ranges onto a fixed world box (extents per axis), chooses
 * nice ticks, and draws in two passes: in GL the three back panes (the faces turned away from
 * the eye) with a light grid at the major ticks and the twelve edges; then, after rendering,
 * in Cairo the ticks and labels on the front floor edges and the leftmost vertical edge, at
 * the positions gl3d_project gives, each axis title beside its labels and turned along its
 * edge. The output surface follows the file's extension; the GL image is painted into it.
 */
#include "fig3d.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "gl3d.h"
#include "plot.h"
#include "plot_text.h"

#define MAXT 16

typedef struct axes3d {
    double lo[3], hi[3]; /* data */
    double E[3];         /* world extents; the world box is [-E/2, E/2] */
    double t[3][MAXT], step[3];
    int nt[3];
    const char *label[3];
} axes3d;

static void set_err(char *err, size_t len, const char *fmt, const char *a, const char *b)
{
    if (err && len)
        snprintf(err, len, fmt, a, b);
}

static void rgb_of(unsigned c, double *r, double *g, double *b)
{
    *r = ((c >> 16) & 255) / 255.0;
    *g = ((c >> 8) & 255) / 255.0;
    *b = (c & 255) / 255.0;
}

static unsigned mix(unsigned a, unsigned b, double t)
{
    double ar, ag, ab, br, bg, bb;
    rgb_of(a, &ar, &ag, &ab);
    rgb_of(b, &br, &bg, &bb);
    unsigned r = (unsigned)lround(255 * (ar + t * (br - ar)));
    unsigned g = (unsigned)lround(255 * (ag + t * (bg - ag)));
    unsigned bl = (unsigned)lround(255 * (ab + t * (bb - ab)));
    return (r << 16) | (g << 8) | bl;
}

/* ---- output ---- */

typedef struct out_file {
    cairo_surface_t *sf;
    cairo_t *cr;
    int fmt;
    char tmp[4200];
    const char *path;
} out_file;

static int out_open(out_file *o, const char *path, int w, int h, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->path = path;
    o->fmt = plot_format_of(path);
    if (o->fmt < 0) {
        set_err(err, errlen, "%s: unknown image format (use .png, .svg or .pdf)%s", path, "");
        return -1;
    }
    if (atomic_check_writable(path) != 0) {
        set_err(err, errlen, "%s: cannot write here: %s", path, strerror(errno));
        return -1;
    }
    atomic_tmpname(path, o->tmp, sizeof o->tmp);
    if (o->fmt == PLOT_PNG)
        o->sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    else if (o->fmt == PLOT_SVG)
        o->sf = cairo_svg_surface_create(o->tmp, w, h);
    else
        o->sf = cairo_pdf_surface_create(o->tmp, w, h);
    o->cr = cairo_create(o->sf);
    cairo_set_source_rgb(o->cr, 1, 1, 1);
    cairo_paint(o->cr);
    return 0;
}

static int out_close(out_file *o, int ok, char *err, size_t errlen)
{
    cairo_status_t st = cairo_status(o->cr);
    cairo_destroy(o->cr);
    if (ok && st == CAIRO_STATUS_SUCCESS) {
        if (o->fmt == PLOT_PNG)
            st = cairo_surface_write_to_png(o->sf, o->tmp);
        else {
            cairo_surface_finish(o->sf);
            st = cairo_surface_status(o->sf);
        }
    }
    cairo_surface_destroy(o->sf);
    if (!ok || st != CAIRO_STATUS_SUCCESS) {
        remove(o->tmp);
        if (ok)
            set_err(err, errlen, "%s: %s", o->path, cairo_status_to_string(st));
        return -1;
    }
    if (rename(o->tmp, o->path) != 0) {
        int e = errno;
        remove(o->tmp);
        set_err(err, errlen, "%s: cannot rename the finished file into place: %s", o->path,
                strerror(e));
        return -1;
    }
    return 0;
}

/* ---- axes box ---- */

static void world(const axes3d *a, const double d[3], double w[3])
{
    for (int k = 0; k < 3; k++)
        w[k] = (d[k] - a->lo[k]) / (a->hi[k] - a->lo[k]) * a->E[k] - 0.5 * a->E[k];
}

/* Ranges with a small margin, and their ticks. */
static void axes_range(axes3d *a, int k, double lo, double hi, double margin)
{
    if (!(hi > lo)) {
        double c = isfinite(lo) ? lo : 0, d = fmax(fabs(c) * 0.1, 0.5);
        lo = c - d;
        hi = c + d;
    } else {
        double d = (hi - lo) * margin;
        lo -= d;
        hi += d;
    }
    a->lo[k] = lo;
    a->hi[k] = hi;
    a->nt[k] = plot_nice_ticks(lo, hi, 6, a->t[k], MAXT, &a->step[k]);
}

static void wbox(const axes3d *a, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = -0.5 * a->E[k];
        hi[k] = 0.5 * a->E[k];
    }
}

/* GL part: back panes with the grid, and the twelve edges. */
static void axes_gl(gl3d_scene *sc, const axes3d *a)
{
    double e[3], lo[3], hi[3];
    gl3d_eye(sc, e);
    wbox(a, lo, hi);
    for (int k = 0; k < 3; k++) {
        double v = e[k] > 0 ? lo[k] : hi[k];
        int b = (k + 1) % 3, c = (k + 2) % 3;
        double q[4][3];
        for (int i = 0; i < 4; i++) {
            q[i][k] = v;
            q[i][b] = (i == 1 || i == 2) ? hi[b] : lo[b];
            q[i][c] = (i >= 2) ? hi[c] : lo[c];
        }
        gl3d_color(sc, 0xF4F4F4, 1);
        gl3d_quad(sc, (const double(*)[3])q);
        double seg[2 * 2 * MAXT][3];
        size_t n = 0;
        for (int pass = 0; pass < 2; pass++) {
            int ax = pass ? c : b, other = pass ? b : c;
            for (int i = 0; i < a->nt[ax]; i++) {
                double d[3] = {a->lo[0], a->lo[1], a->lo[2]}, w[3];
                d[ax] = a->t[ax][i];
                world(a, d, w);
                for (int end = 0; end < 2; end++) {
                    seg[n][k] = v;
                    seg[n][ax] = w[ax];
                    seg[n][other] = end ? hi[other] : lo[other];
                    n++;
                }
            }
        }
        gl3d_color(sc, 0xD0D0D0, 1);
        gl3d_lines(sc, (const double(*)[3])seg, n, 1.0, 0);
    }
    double ed[24][3];
    size_t n = 0;
    for (int k = 0; k < 3; k++) {
        int b = (k + 1) % 3, c = (k + 2) % 3;
        for (int i = 0; i < 4; i++)
            for (int end = 0; end < 2; end++) {
                ed[n][k] = end ? hi[k] : lo[k];
                ed[n][b] = (i & 1) ? hi[b] : lo[b];
                ed[n][c] = (i & 2) ? hi[c] : lo[c];
                n++;
            }
    }
    gl3d_color(sc, 0x6E6E6E, 1);
    gl3d_lines(sc, (const double(*)[3])ed, n, 1.1, 0);
}

/* The edge along axis k at the given values of the other two axes, in screen px. */
static void edge_screen(const gl3d_scene *sc, const axes3d *a, int k, const double at[3],
                        double s0[2], double s1[2])
{
    double lo[3], hi[3], p[3];
    wbox(a, lo, hi);
    memcpy(p, at, sizeof p);
    p[k] = lo[k];
    gl3d_project(sc, p, &s0[0], &s0[1], NULL);
    p[k] = hi[k];
    gl3d_project(sc, p, &s1[0], &s1[1], NULL);
}

static void text_rot(cairo_t *cr, const char *s, double size, double x, double y, double angle)
{
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    plot_text_draw(cr, s, size, 0, 0.36 * size, 0.5);
    cairo_restore(cr);
}

/* Cairo part: ticks, tick labels and titles. fs: tick label size; ts: title size. */
static void axes_labels(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, double fs, double ts,
                        double pw, double ph)
{
    double lo[3], hi[3], c3[3] = {0, 0, 0}, cs[2];
    wbox(a, lo, hi);
    gl3d_project(sc, c3, &cs[0], &cs[1], NULL);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(1, fs / 16));
    /* tick labels drawn so far: where two axes meet at a corner, a label that would overlap
     * one already drawn is left out */
    double boxes[64][4];
    int nbox = 0;
    for (int k = 0; k < 3; k++) {
        int b = (k + 1) % 3, c = (k + 2) % 3;
        double best[3] = {0, 0, 0}, bs0[2] = {0, 0}, bs1[2] = {0, 0}, score = -HUGE_VAL;
        for (int i = 0; i < 4; i++) {
            double at[3] = {0, 0, 0}, s0[2], s1[2];
            at[b] = (i & 1) ? hi[b] : lo[b];
            at[c] = (i & 2) ? hi[c] : lo[c];
            if (k != 2 && at[2] != lo[2])
                continue; /* floor axes on the floor */
            edge_screen(sc, a, k, at, s0, s1);
            double m = k == 2 ? -0.5 * (s0[0] + s1[0]) : 0.5 * (s0[1] + s1[1]);
            if (m > score) {
                score = m;
                memcpy(best, at, sizeof best);
                memcpy(bs0, s0, sizeof bs0);
                memcpy(bs1, s1, sizeof bs1);
            }
        }
        double d[2] = {bs1[0] - bs0[0], bs1[1] - bs0[1]}, len = hypot(d[0], d[1]);
        if (len < 1e-9)
            continue;
        d[0] /= len;
        d[1] /= len;
        double o[2] = {-d[1], d[0]};
        double mid[2] = {0.5 * (bs0[0] + bs1[0]) - cs[0], 0.5 * (bs0[1] + bs1[1]) - cs[1]};
        if (o[0] * mid[0] + o[1] * mid[1] < 0) {
            o[0] = -o[0];
            o[1] = -o[1];
        }
        if (k == 2) {
            o[0] = -1;
            o[1] = 0;
        }
        double tick = 0.45 * fs, gap = 0.35 * fs, far = 0;
        plot_text_font(cr, 0);
        for (int i = 0; i < a->nt[k]; i++) {
            double dd[3] = {a->lo[0], a->lo[1], a->lo[2]}, w[3], sx, sy;
            dd[k] = a->t[k][i];
            world(a, dd, w);
            w[b] = best[b];
            w[c] = best[c];
            gl3d_project(sc, w, &sx, &sy, NULL);
            cairo_move_to(cr, sx, sy);
            cairo_line_to(cr, sx + tick * o[0], sy + tick * o[1]);
            cairo_stroke(cr);
            char lab[64];
            plot_tick_format(a->t[k][i], a->step[k], lab, sizeof lab);
            double tw = plot_text_width(cr, lab, fs), th = 0.72 * fs;
            double ext = fabs(o[0]) * tw / 2 + fabs(o[1]) * th / 2;
            double r = tick + gap + ext;
            double cx = sx + r * o[0], cy = sy + r * o[1], pad = 0.15 * fs;
            double bx[4] = {cx - tw / 2 - pad, cy - th / 2 - pad, cx + tw / 2 + pad,
                            cy + th / 2 + pad};
            int clash = 0;
            for (int j = 0; j < nbox && !clash; j++)
                clash = bx[0] < boxes[j][2] && boxes[j][0] < bx[2] && bx[1] < boxes[j][3] &&
                        boxes[j][1] < bx[3];
            if (clash)
                continue;
            if (nbox < 64)
                memcpy(boxes[nbox++], bx, sizeof bx);
            plot_text_draw(cr, lab, fs, cx, cy + 0.36 * fs, 0.5);
            far = fmax(far, r + ext);
        }
        double ang = k == 2 ? -M_PI / 2 : atan2(d[1], d[0]);
        if (ang > M_PI / 2)
            ang -= M_PI;
        if (ang < -M_PI / 2 - 1e-9)
            ang += M_PI;
        double r = far + gap + 0.6 * ts;
        double mx = 0.5 * (bs0[0] + bs1[0]), my = 0.5 * (bs0[1] + bs1[1]);
        /* keep the title inside the panel */
        double tx = mx + r * o[0], ty = my + r * o[1];
        plot_text_font(cr, 0);
        double half = a->label[k] ? 0.5 * plot_text_width(cr, a->label[k], ts) : 0;
        double hx = fabs(cos(ang)) * half + fabs(sin(ang)) * 0.6 * ts;
        double hy = fabs(sin(ang)) * half + fabs(cos(ang)) * 0.6 * ts;
        tx = fmin(fmax(tx, hx + 2), pw - hx - 2);
        ty = fmin(fmax(ty, hy + 2), ph - hy - 2);
        if (a->label[k])
            text_rot(cr, a->label[k], ts, tx, ty, ang);
    }
}

static double font_unit(int w, int h)
{
    return fmin(w / 1200.0, h / 900.0);
}

static void draw_caption(cairo_t *cr, const char *cap, int w, int h, double u)
{
    if (!cap || !*cap)
        return;
    double size = 17 * u;
    plot_text_font(cr, 0);
    double tw = plot_text_width(cr, cap, size);
    if (tw > w * 0.96)
        size *= w * 0.96 / tw;
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    plot_text_draw(cr, cap, size, w / 2.0, h - 0.7 * size, 0.5);
}

static void draw_title(cairo_t *cr, const char *t, double x, double y, double maxw, double size)
{
    if (!t || !*t)
        return;
    plot_text_font(cr, 0);
    double tw = plot_text_width(cr, t, size);
    if (tw > maxw)
        size *= maxw / tw;
    cairo_set_source_rgb(cr, 0, 0, 0);
    plot_text_draw(cr, t, size, x, y, 0.5);
}

/* ---- phase3d ---- */

/* Render the scene and open the output file with the 3D image painted on it, ready for the
 * labels. Returns 0, or -1 with err set (nothing left open). */
static int open_rendered(gl3d_scene *sc, const char *path, int W, int H, out_file *of, char *err,
                         size_t errlen)
{
    char gerr[256];
    cairo_surface_t *img = NULL;
    if (gl3d_render(sc, &img, gerr, sizeof gerr) != GL3D_OK) {
        set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    if (out_open(of, path, W, H, err, errlen)) {
        cairo_surface_destroy(img);
        return -1;
    }
    cairo_set_source_surface(of->cr, img, 0, 0);
    cairo_paint(of->cr);
    cairo_surface_destroy(img);
    return 0;
}

int fig3d_phase(const fig3d_phase_spec *s, const char *path, char *err, size_t errlen)
{
    if (!s || s->npanels < 1 || s->npanels > 8) {
        set_err(err, errlen, "%s: a 3D phase figure needs 1 to 8 panels%s", path, "");
        return -1;
    }
    int cols = s->npanels > 1 ? 2 : 1, rows = (s->npanels + cols - 1) / cols;
    int W = s->width, H = s->height;
    double u = fmin(font_unit(W / cols, H / rows), 1.6 * font_unit(W, H));
    double capH = s->caption ? 34 * font_unit(W, H) : 0;
    double pw = (double)W / cols, ph = (H - capH) / rows;
    char gerr[256];
    int gst;
    gl3d_scene *probe = gl3d_new(W, H, &gst, gerr, sizeof gerr);
    if (!probe) {
        set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    gl3d_free(probe);
    out_file of;
    if (out_open(&of, path, W, H, err, errlen))
        return -1;
    int ok = 1;
    for (int pi = 0; pi < s->npanels && ok; pi++) {
        const fig3d_panel *P = &s->panels[pi];
        double px0 = (pi % cols) * pw, py0 = (pi / cols) * ph;
        int iw = (int)floor(pw), ih = (int)floor(ph);
        axes3d A;
        memset(&A, 0, sizeof A);
        A.E[0] = 1.75;
        A.E[1] = 1.0;
        A.E[2] = 0.8;
        A.label[0] = s->xlabel;
        A.label[1] = s->ylabel;
        A.label[2] = s->zlabel;
        for (int k = 0; k < 3; k++) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            for (int c = 0; c < P->ncurves; c++)
                for (size_t i = 0; i < P->curves[c].n; i++)
                    if (isfinite(P->curves[c].p[i][k])) {
                        lo = fmin(lo, P->curves[c].p[i][k]);
                        hi = fmax(hi, P->curves[c].p[i][k]);
                    }
            axes_range(&A, k, lo, hi, k == 0 ? 0 : 0.04);
        }
        gl3d_scene *sc = gl3d_new(iw, ih, &gst, gerr, sizeof gerr);
        if (!sc) {
            set_err(err, errlen, "%s: %s", path, gerr);
            ok = 0;
            break;
        }
        double fs = 21 * u, ts = 25 * u;
        double top = P->title ? 2.2 * ts : 0.8 * ts;
        double wl[3], wh[3];
        wbox(&A, wl, wh);
        double ml = 5.2 * fs, mr = 2.6 * fs, mb = 5.0 * fs;
        gl3d_camera(sc, s->az, s->el, wl, wh, ml, top, iw - ml - mr, ih - top - mb);
        axes_gl(sc, &A);
        double scale = gl3d_scale(sc);
        for (int c = 0; c < P->ncurves; c++) {
            const fig3d_curve *C = &P->curves[c];
            double(*w)[3] = malloc((C->n ? C->n : 1) * sizeof *w);
            if (!w) {
                set_err(err, errlen, "%s: out of memory%s", path, "");
                ok = 0;
                break;
            }
            for (size_t i = 0; i < C->n; i++)
                world(&A, C->p[i], w[i]);
            size_t n0 = C->n_transient < C->n ? C->n_transient : C->n;
            if (n0 > 0) {
                gl3d_color(sc, mix(C->color, 0xFFFFFF, 0.6), 1);
                gl3d_tube(sc, (const double(*)[3])w, n0 + (n0 < C->n), 1.3 * u / scale);
            }
            gl3d_color(sc, C->color, 1);
            gl3d_tube(sc, (const double(*)[3])(w + n0), C->n - n0, 2.0 * u / scale);
            free(w);
        }
        cairo_surface_t *img = NULL;
        if (ok && gl3d_render(sc, &img, gerr, sizeof gerr) != GL3D_OK) {
            set_err(err, errlen, "%s: %s", path, gerr);
            ok = 0;
        }
        if (ok) {
            cairo_t *cr = of.cr;
            cairo_save(cr);
            cairo_set_source_surface(cr, img, px0, py0);
            cairo_paint(cr);
            cairo_restore(cr);
            cairo_save(cr);
            cairo_translate(cr, px0, py0);
            axes_labels(cr, sc, &A, fs, ts, iw, ih);
            draw_title(cr, P->title, iw / 2.0, 1.3 * ts, iw - 6 * ts, ts);
            if (s->npanels > 1) {
                char let[8];
                snprintf(let, sizeof let, "(%c)", 'a' + pi);
                plot_text_font(cr, 1);
                cairo_set_source_rgb(cr, 0, 0, 0);
                plot_text_draw(cr, let, ts, 0.6 * ts, 1.3 * ts, 0);
            }
            cairo_restore(cr);
        }
        if (img)
            cairo_surface_destroy(img);
        gl3d_free(sc);
    }
    if (ok)
        draw_caption(of.cr, s->caption, W, H, font_unit(W, H));
    return out_close(&of, ok, err, errlen);
}

/* ---- colour maps ---- */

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
    return mix(c[k], c[k + 1], u - k);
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

/* ---- surface ---- */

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
        rgb_of(cmap_color(m, v), &r, &g, &b);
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
    double maxw = 0;
    plot_text_font(cr, 0);
    for (int i = 0; i < nt; i++) {
        double yy = y + h * (m->hi - t[i]) / (m->hi - m->lo);
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 0.4 * fs, yy);
        cairo_stroke(cr);
        char lab[64];
        plot_tick_format(t[i], step, lab, sizeof lab);
        plot_text_draw(cr, lab, fs, x + w + 0.6 * fs, yy + 0.36 * fs, 0);
        maxw = fmax(maxw, plot_text_width(cr, lab, fs));
    }
    if (label)
        text_rot(cr, label, ts, x + w + 0.9 * fs + maxw + 0.8 * ts, y + h / 2, -M_PI / 2);
}

int fig3d_surface(const fig3d_surface_spec *s, const char *path, char *err, size_t errlen)
{
    if (!s || !s->z || s->nx < 2 || s->ny < 2) {
        set_err(err, errlen, "%s: a surface needs at least 2 x 2 points%s", path, "");
        return -1;
    }
    int W = s->width, H = s->height;
    double u = font_unit(W, H), fs = 21 * u, ts = 25 * u;
    double capH = s->caption ? 34 * u : 0;
    double barW = 2.0 * fs + 4.5 * fs + 1.6 * ts;
    int iw = (int)floor(W - barW), ih = (int)floor(H - capH);
    char gerr[256];
    int gst;
    gl3d_scene *sc = gl3d_new(iw > 16 ? iw : 16, ih > 16 ? ih : 16, &gst, gerr, sizeof gerr);
    if (!sc) {
        set_err(err, errlen, "%s: %s", path, gerr);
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
        set_err(err, errlen, "%s: no point of the grid has a value%s", path, "");
        return -1;
    }
    axes3d A;
    memset(&A, 0, sizeof A);
    A.E[0] = 1.3;
    A.E[1] = 1.3;
    A.E[2] = 0.75;
    A.label[0] = s->xlabel;
    A.label[1] = s->ylabel;
    A.label[2] = s->zlabel;
    axes_range(&A, 0, fmin(s->x0, s->x1), fmax(s->x0, s->x1), 0);
    axes_range(&A, 1, fmin(s->y0, s->y1), fmax(s->y0, s->y1), 0);
    axes_range(&A, 2, zlo, zhi, 0.04);
    cmap m = {0, zlo, zhi};
    if (zlo < 0 && zhi > 0) {
        m.diverging = 1;
        m.hi = fmax(-zlo, zhi);
        m.lo = -m.hi;
    } else if (!(zhi > zlo)) {
        m.lo = zlo - 0.5;
        m.hi = zhi + 0.5;
    }
    double top = s->title ? 2.2 * ts : 0.8 * ts;
    double wl[3], wh[3];
    wbox(&A, wl, wh);
    double ml = 5.2 * fs, mr = 1.0 * fs, mb = 5.0 * fs;
    gl3d_camera(sc, s->az, s->el, wl, wh, ml, top, iw - ml - mr, ih - top - mb);
    axes_gl(sc, &A);
    double *xyz = malloc(n * 3 * sizeof *xyz);
    unsigned *rgb = malloc(n * sizeof *rgb);
    int ok = xyz && rgb;
    if (!ok)
        set_err(err, errlen, "%s: out of memory%s", path, "");
    for (int j = 0; ok && j < s->ny; j++)
        for (int i = 0; i < s->nx; i++) {
            size_t k = (size_t)j * (size_t)s->nx + (size_t)i;
            double d[3] = {s->x0 + (s->x1 - s->x0) * i / (s->nx - 1),
                           s->y0 + (s->y1 - s->y0) * j / (s->ny - 1), s->z[k]};
            world(&A, d, xyz + 3 * k);
            if (!isfinite(s->z[k]))
                xyz[3 * k + 2] = NAN;
            rgb[k] = isfinite(s->z[k]) ? cmap_color(&m, s->z[k]) : 0x999999;
        }
    if (ok) {
        gl3d_shine(sc, 0.15);
        gl3d_color(sc, 0xFFFFFF, 1);
        gl3d_mesh(sc, xyz, rgb, s->nx, s->ny);
        /* grid lines on the surface, every few points, slightly lifted */
        int every = s->nx > 24 ? s->nx / 12 : 1;
        double(*ln)[3] = malloc(((size_t)s->nx + (size_t)s->ny + 2) * 2 * sizeof *ln);
        gl3d_color(sc, 0x404040, 0.35);
        for (int pass = 0; ln && pass < 2; pass++) {
            int na = pass ? s->ny : s->nx, nb = pass ? s->nx : s->ny;
            int ev = pass ? (s->ny > 24 ? s->ny / 12 : 1) : every;
            for (int a = 0; a < na; a += ev) {
                size_t q = 0;
                for (int b = 0; b < nb; b++) {
                    int i = pass ? b : a, j = pass ? a : b;
                    const double *v = xyz + 3 * ((size_t)j * (size_t)s->nx + (size_t)i);
                    ln[q][0] = v[0];
                    ln[q][1] = v[1];
                    ln[q][2] = v[2] + 0.002;
                    q++;
                }
                gl3d_lines(sc, (const double(*)[3])ln, q, 0.8, 1);
            }
        }
        free(ln);
    }
    free(xyz);
    free(rgb);
    out_file of;
    if (!ok || open_rendered(sc, path, W, H, &of, err, errlen)) {
        gl3d_free(sc);
        return -1;
    }
    cairo_t *cr = of.cr;
    axes_labels(cr, sc, &A, fs, ts, iw, ih);
    draw_title(cr, s->title, W / 2.0, 1.3 * ts, W - 2 * ts, ts);
    colour_bar(cr, &m, s->zlabel, iw + 0.5 * fs, top + 0.5 * ts, 1.4 * fs,
               ih - top - mb * 0.6 - 0.5 * ts, fs, ts);
    draw_caption(cr, s->caption, W, H, u);
    gl3d_free(sc);
    return out_close(&of, 1, err, errlen);
}

/* ---- mechanism ---- */

/* The scene in units of l: ground z = 0, the body a low box, the pivot on its top, the ball at
 * (-sin theta, cos theta) l from the pivot (MODEL.md 3's sign: theta > 0 leans it backward). */
int fig3d_mechanism(const fig3d_mech_spec *s, const char *path, char *err, size_t errlen)
{
    int W = s->width, H = s->height;
    double u = font_unit(W, H), fs = 21 * u, ts = 25 * u;
    double capH = s->caption ? 34 * u : 0;
    int ih = (int)floor(H - capH);
    char gerr[256];
    int gst;
    gl3d_scene *sc = gl3d_new(W, ih, &gst, gerr, sizeof gerr);
    if (!sc) {
        set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    const double X = s->X, V = s->view_X;
    const double bw = 0.8, bd = 0.45, bz0 = 0.04, bz1 = 0.5; /* body half-width, half-depth */
    double flo[3] = {V - 1.5, -0.7, 0}, fhi[3] = {V + 1.5, 0.7, 1.75};
    double top = s->title ? 2.2 * ts : 0.8 * ts;
    gl3d_camera(sc, s->az, s->el, flo, fhi, 1.5 * fs, top, W - 3 * fs, ih - top - 2.5 * fs);
    /* ground: a slab with a scale every 0.1 l, longer marks every 0.5 l */
    double glo[3] = {V - 4, -0.75, -0.06}, ghi[3] = {V + 4, 0.75, 0};
    gl3d_shine(sc, 0.05);
    gl3d_color(sc, 0xE8E4DC, 1);
    gl3d_cuboid(sc, glo, ghi);
    double(*mk)[3] = malloc(2 * 81 * sizeof *mk);
    size_t nm = 0;
    for (int k = (int)floor((V - 4) * 10); mk && k <= (int)ceil((V + 4) * 10); k++) {
        double x = k / 10.0;
        if (x < V - 4 || x > V + 4 || nm + 2 > 162)
            continue;
        double len = k % 10 == 0 ? 0.3 : k % 5 == 0 ? 0.2 : 0.1;
        mk[nm][0] = x, mk[nm][1] = -0.75, mk[nm][2] = 0.001;
        mk[nm + 1][0] = x, mk[nm + 1][1] = -0.75 + len, mk[nm + 1][2] = 0.001;
        nm += 2;
    }
    gl3d_color(sc, 0x555555, 1);
    if (mk)
        gl3d_lines(sc, (const double(*)[3])mk, nm, 1.2, 0);
    free(mk);
    /* body: green when slipping, amber when stuck (LOOK.md) */
    gl3d_shine(sc, 0.35);
    double blo[3] = {X - bw, -bd, bz0}, bhi[3] = {X + bw, bd, bz1};
    gl3d_color(sc, s->stuck ? 0xE69F00 : 0x009E73, 1);
    gl3d_cuboid(sc, blo, bhi);
    /* feet */
    gl3d_color(sc, 0x444444, 1);
    for (int f = 0; f < 4; f++) {
        double fx = X + ((f & 1) ? 0.6 : -0.6), fy = (f & 2) ? 0.3 : -0.3;
        double a[3] = {fx, fy, 0}, b[3] = {fx, fy, bz0};
        gl3d_cylinder(sc, a, b, 0.05);
    }
    /* pivot posts and axle along y */
    const double pz = bz1 + 0.16;
    gl3d_color(sc, 0x666666, 1);
    for (int k = 0; k < 2; k++) {
        double y = k ? 0.2 : -0.2;
        double plo[3] = {X - 0.04, y - 0.03, bz1}, phi[3] = {X + 0.04, y + 0.03, pz + 0.04};
        gl3d_cuboid(sc, plo, phi);
    }
    double a0[3] = {X, -0.24, pz}, a1[3] = {X, 0.24, pz};
    gl3d_cylinder(sc, a0, a1, 0.025);
    /* torsion spring: a coil around the axle, legs to the post and the rod */
    enum { NC = 400 };
    double(*coil)[3] = malloc((NC + 2) * sizeof *coil);
    if (coil) {
        for (int i = 0; i <= NC; i++) {
            double t = (double)i / NC, ang = 2 * M_PI * 4 * t + s->theta * t;
            coil[i][0] = X + 0.075 * sin(ang);
            coil[i][1] = -0.14 + 0.28 * t;
            coil[i][2] = pz + 0.075 * cos(ang);
        }
        gl3d_color(sc, 0x8A8A8A, 1);
        gl3d_shine(sc, 0.6);
        gl3d_tube(sc, (const double(*)[3])coil, NC + 1, 0.012);
        free(coil);
    }
    /* rod and ball */
    double ball[3] = {X - sin(s->theta), 0, pz + cos(s->theta)}, piv[3] = {X, 0, pz};
    gl3d_color(sc, 0x333333, 1);
    gl3d_cylinder(sc, piv, ball, 0.022);
    gl3d_color(sc, 0xD55E00, 1);
    gl3d_sphere(sc, ball, 0.11);
    out_file of;
    if (open_rendered(sc, path, W, H, &of, err, errlen)) {
        gl3d_free(sc);
        return -1;
    }
    cairo_t *cr = of.cr;
    /* scale numbers at every l on the front edge of the ground, its name at the right */
    plot_text_font(cr, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const char *name = "X = x/l";
    double nw = plot_text_width(cr, name, fs);
    for (int k = (int)ceil(V - 4); k <= (int)floor(V + 4); k++) {
        double p[3] = {k, -0.75, -0.06}, x, y;
        gl3d_project(sc, p, &x, &y, NULL);
        if (x < fs || x > W - nw - 2.5 * fs || y > ih - 0.2 * fs)
            continue;
        char lab[32];
        plot_tick_format(k, 1, lab, sizeof lab);
        plot_text_draw(cr, lab, fs, x, y + 1.1 * fs, 0.5);
    }
    double p[3] = {V + 4, -0.75, -0.06}, x, y;
    gl3d_project(sc, p, &x, &y, NULL);
    (void)x;
    plot_text_draw(cr, name, fs, W - 0.6 * fs, fmin(fmax(y, 0) + 1.1 * fs, ih - 0.3 * fs), 1);
    draw_title(cr, s->title, W / 2.0, 1.3 * ts, W - 2 * ts, ts);
    draw_caption(cr, s->caption, W, H, u);
    gl3d_free(sc);
    return out_close(&of, 1, err, errlen);
}
