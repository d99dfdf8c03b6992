/*
 * The 3D figures' axes box and output. An axes box maps data ranges onto a fixed world box
 * (extents per axis), chooses nice ticks, and draws in two passes: in GL the three back panes
 * (the faces turned away from the eye) with a light grid at the major ticks and the twelve
 * edges; then, after rendering, in Cairo the ticks and labels on the front floor edges and the
 * leftmost vertical edge, at the positions gl3d_project gives, each axis title beside its
 * labels and turned along its edge. The output surface follows the file's extension; the GL
 * image is painted into it, and the file is written under a temporary name and renamed.
 */
#include "fig3d_impl.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <errno.h>
#include <math.h>
#include <string.h>

#include "fileio.h"
#include "pngfile.h"
#include "plot.h"
#include "plot_text.h"

void fig3d_set_err(char *err, size_t len, const char *fmt, const char *a, const char *b)
{
    if (err && len)
        snprintf(err, len, fmt, a, b);
}

void fig3d_rgb_of(unsigned c, double *r, double *g, double *b)
{
    *r = ((c >> 16) & 255) / 255.0;
    *g = ((c >> 8) & 255) / 255.0;
    *b = (c & 255) / 255.0;
}

unsigned fig3d_mix(unsigned a, unsigned b, double t)
{
    double ar, ag, ab, br, bg, bb;
    fig3d_rgb_of(a, &ar, &ag, &ab);
    fig3d_rgb_of(b, &br, &bg, &bb);
    unsigned r = (unsigned)lround(255 * (ar + t * (br - ar)));
    unsigned g = (unsigned)lround(255 * (ag + t * (bg - ag)));
    unsigned bl = (unsigned)lround(255 * (ab + t * (bb - ab)));
    return (r << 16) | (g << 8) | bl;
}

int fig3d_out_open(out_file *o, const char *path, int w, int h, double dpi, char *err,
                   size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->path = path;
    o->dpi = dpi;
    o->fmt = plot_format_of(path);
    if (o->fmt < 0) {
        fig3d_set_err(err, errlen, "%s: unknown image format (use .png, .svg or .pdf)%s", path, "");
        return -1;
    }
    if (fileio_check_writable(path) != 0) {
        fig3d_set_err(err, errlen, "%s: cannot write here: %s", path, fileio_strerror(errno));
        return -1;
    }
    fileio_tmpname(path, o->tmp, sizeof o->tmp);
    double k = dpi > 0 ? 72 / dpi : 1; /* points per px of a vector page */
    if (o->fmt == PLOT_PNG)
        o->sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    else if (o->fmt == PLOT_SVG)
        o->sf = cairo_svg_surface_create(o->tmp, w * k, h * k);
    else
        o->sf = cairo_pdf_surface_create(o->tmp, w * k, h * k);
    if (o->fmt == PLOT_PDF)
        cairo_pdf_surface_set_metadata(o->sf, CAIRO_PDF_METADATA_CREATOR, "capsule");
    o->cr = cairo_create(o->sf);
    if (o->fmt != PLOT_PNG)
        cairo_scale(o->cr, k, k);
    cairo_set_source_rgb(o->cr, 1, 1, 1);
    cairo_paint(o->cr);
    return 0;
}

int fig3d_out_close(out_file *o, int ok, char *err, size_t errlen)
{
    cairo_status_t st = cairo_status(o->cr);
    cairo_destroy(o->cr);
    if (ok && st == CAIRO_STATUS_SUCCESS) {
        if (o->fmt == PLOT_PNG)
            st = pngfile_write(o->sf, o->tmp, o->dpi > 0 ? o->dpi : 96);
        else {
            cairo_surface_finish(o->sf);
            st = cairo_surface_status(o->sf);
        }
    }
    cairo_surface_destroy(o->sf);
    if (!ok || st != CAIRO_STATUS_SUCCESS) {
        remove(o->tmp);
        if (ok)
            fig3d_set_err(err, errlen, "%s: %s", o->path, cairo_status_to_string(st));
        return -1;
    }
    if (fileio_place(o->tmp, o->path) != 0) {
        fig3d_set_err(err, errlen, "%s: cannot put the finished file in place: %s", o->path,
                      fileio_strerror(errno));
        return -1;
    }
    return 0;
}

void fig3d_world(const axes3d *a, const double d[3], double w[3])
{
    for (int k = 0; k < 3; k++)
        w[k] = (d[k] - a->lo[k]) / (a->hi[k] - a->lo[k]) * a->E[k] - 0.5 * a->E[k];
}

/* Ranges with a small margin, and their ticks. */
void fig3d_axes_range(axes3d *a, int k, double lo, double hi, double margin)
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

void fig3d_wbox(const axes3d *a, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = -0.5 * a->E[k];
        hi[k] = 0.5 * a->E[k];
    }
}

double fig3d_axes_camera(gl3d_scene *sc, const axes3d *a, double az, double el, int iw, int ih,
                         double fs, double ts, int titled, double mr)
{
    double top = titled ? 2.2 * ts : 0.8 * ts;
    double wl[3], wh[3];
    fig3d_wbox(a, wl, wh);
    double ml = 5.2 * fs, mb = FIG3D_BOTTOM * fs;
    gl3d_camera(sc, az, el, wl, wh, ml, top, iw - ml - mr, ih - top - mb);
    fig3d_axes_gl(sc, a);
    return top;
}

/* GL part: back panes with the grid, and the twelve edges. */
void fig3d_axes_gl(gl3d_scene *sc, const axes3d *a)
{
    double e[3], lo[3], hi[3];
    gl3d_eye(sc, e);
    fig3d_wbox(a, lo, hi);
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
                fig3d_world(a, d, w);
                for (int end = 0; end < 2; end++) {
                    seg[n][k] = v;
                    seg[n][ax] = w[ax];
                    seg[n][other] = end ? hi[other] : lo[other];
                    n++;
                }
            }
        }
        gl3d_color(sc, 0xD0D0D0, 1);
        gl3d_lines(sc, (const double(*)[3])seg, n, 1.0 * (a->lw > 0 ? a->lw : 1), 0);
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
    gl3d_lines(sc, (const double(*)[3])ed, n, 1.1 * (a->lw > 0 ? a->lw : 1), 0);
}

/* The edge along axis k at the given values of the other two axes, in screen px. */
static void edge_screen(const gl3d_scene *sc, const axes3d *a, int k, const double at[3],
                        double s0[2], double s1[2])
{
    double lo[3], hi[3], p[3];
    fig3d_wbox(a, lo, hi);
    memcpy(p, at, sizeof p);
    p[k] = lo[k];
    gl3d_project(sc, p, &s0[0], &s0[1], NULL);
    p[k] = hi[k];
    gl3d_project(sc, p, &s1[0], &s1[1], NULL);
}

void fig3d_text_rot(cairo_t *cr, const char *s, double size, double x, double y, double angle)
{
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    plot_text_draw(cr, s, size, 0, 0.36 * size, 0.5);
    cairo_restore(cr);
}

/* Where tick i of axis k meets the screen, on the edge through at. */
static void tick_screen(const gl3d_scene *sc, const axes3d *a, int k, const double at[3], int i,
                        double *sx, double *sy)
{
    double dd[3] = {a->lo[0], a->lo[1], a->lo[2]}, w[3];
    dd[k] = a->t[k][i];
    fig3d_world(a, dd, w);
    w[(k + 1) % 3] = at[(k + 1) % 3];
    w[(k + 2) % 3] = at[(k + 2) % 3];
    gl3d_project(sc, w, sx, sy, NULL);
}

/* The edge an axis is labelled on, as seen on the screen. */
typedef struct axis_edge {
    double at[3];          /* a point of the edge (the other two coordinates) */
    double s0[2], s1[2];   /* its ends on the screen */
    double d[2], o[2];     /* along it, and outward (away from the box) */
    int ok, m, r, nlabels; /* labelled every m-th step from index r (label_stride), how many */
    plot_tickfmt fmt;
} axis_edge;

/* Is tick i of axis k one of those labelled: on step index r modulo m? */
static int labelled(const axes3d *a, int k, int i, int m, int r)
{
    long long j = llround(a->t[k][i] / a->step[k]) - r;
    return (j % m + m) % m == 0;
}

/* Do the labels of axis k on every m-th tick from step index r (in format fmt) stay apart on
 * the edge through at? Two boxes about as far apart as their ticks: apart in x or in y. */
static int labels_fit(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, int k, const double at[3],
                      int m, int r, double fs, const plot_tickfmt *fmt)
{
    double px = NAN, py = NAN, pw = 0, gap = 0.15 * fs, th = 0.72 * fs;
    for (int i = 0; i < a->nt[k]; i++) {
        if (!labelled(a, k, i, m, r))
            continue;
        char lab[64];
        double sx, sy;
        plot_tickfmt_text(fmt, a->t[k][i], lab, sizeof lab);
        tick_screen(sc, a, k, at, i, &sx, &sy);
        double w = plot_text_width(cr, lab, fs);
        if (isfinite(px) && fabs(sx - px) < 0.5 * (w + pw) + gap && fabs(sy - py) < th + gap)
            return 0;
        px = sx;
        py = sy;
        pw = w;
    }
    return 1;
}

/* Which ticks of axis k get a label: every m-th from step index r, for the least m whose labels
 * (two at least) do not overlap on the edge through at, a nice step apart where one fits, and
 * of its r the one on the roundest values (multiples of 2 and 5 steps, zero); the labels then
 * keep one step and one precision, their format into fmt. One label when no two fit. */
static void label_stride(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, int k,
                         const double at[3], double fs, axis_edge *e)
{
    int n = a->nt[k];
    for (int pass = 0; pass < 2; pass++) /* labels a nice step apart (1, 2, 5 x 10^k), else any */
        for (int m = 1; m < n; m++) {
            double v = m * a->step[k], mant = v / pow(10, floor(log10(v) + 1e-9));
            if (pass == 0 && fabs(mant - 1) > 1e-6 && fabs(mant - 2) > 1e-6 &&
                fabs(mant - 5) > 1e-6)
                continue;
            int best = -1, bscore = -1;
            for (int r = 0; r < m; r++) {
                double lt[MAXT];
                int nl = 0, score = 0;
                for (int i = 0; i < n; i++)
                    if (labelled(a, k, i, m, r)) {
                        long long j = llround(a->t[k][i] / a->step[k]);
                        lt[nl++] = a->t[k][i];
                        score += (j % 2 == 0) + (j % 5 == 0) + 2 * (j == 0);
                    }
                plot_tickfmt fmt;
                plot_tickfmt_of(lt, nl, m * a->step[k], 0, &fmt);
                if (nl >= 2 && score > bscore && labels_fit(cr, sc, a, k, at, m, r, fs, &fmt)) {
                    best = r;
                    bscore = score;
                    e->fmt = fmt;
                }
            }
            if (best >= 0) {
                e->m = m;
                e->r = best;
                return;
            }
        }
    /* one label: the tick nearest zero */
    int i0 = 0;
    for (int i = 1; i < n; i++)
        if (fabs(a->t[k][i]) < fabs(a->t[k][i0]))
            i0 = i;
    e->m = n > 0 ? n + 1 : 1;
    e->r = n > 0 ? (int)llround(a->t[k][i0] / a->step[k]) : 0;
    plot_tickfmt_of(a->t[k] + i0, n > 0, a->step[k], 0, &e->fmt);
}

/* Of the box's edges along axis k, the one to label: the lowest on the screen (the floor axes,
 * on the floor) or, for the vertical axis, the leftmost; e->ok = 0 when it is seen end on. */
static void choose_edge(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, int k, double fs,
                        axis_edge *e)
{
    double lo[3], hi[3], c3[3] = {0, 0, 0}, cs[2], score = -HUGE_VAL;
    fig3d_wbox(a, lo, hi);
    gl3d_project(sc, c3, &cs[0], &cs[1], NULL);
    int b = (k + 1) % 3, c = (k + 2) % 3;
    memset(e, 0, sizeof *e);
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
            memcpy(e->at, at, sizeof at);
            memcpy(e->s0, s0, sizeof s0);
            memcpy(e->s1, s1, sizeof s1);
        }
    }
    double *d = e->d, *o = e->o, len = hypot(e->s1[0] - e->s0[0], e->s1[1] - e->s0[1]);
    if (len < 1e-9)
        return;
    d[0] = (e->s1[0] - e->s0[0]) / len;
    d[1] = (e->s1[1] - e->s0[1]) / len;
    o[0] = -d[1];
    o[1] = d[0];
    double mid[2] = {0.5 * (e->s0[0] + e->s1[0]) - cs[0], 0.5 * (e->s0[1] + e->s1[1]) - cs[1]};
    if (o[0] * mid[0] + o[1] * mid[1] < 0) {
        o[0] = -o[0];
        o[1] = -o[1];
    }
    if (k == 2) {
        o[0] = -1;
        o[1] = 0;
    }
    e->ok = 1;
    label_stride(cr, sc, a, k, e->at, fs, e);
    for (int i = 0; i < a->nt[k]; i++)
        e->nlabels += labelled(a, k, i, e->m, e->r);
}

/* Axis k's ticks, labels and title on its edge e; a label that would overlap one of the nbox
 * boxes already drawn (another axis's, where two meet at a corner) is left out. */
static void draw_axis(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, int k, const axis_edge *e,
                      double fs, double ts, double pw, double ph, double (*boxes)[4], int *nbox)
{
    const double *d = e->d, *o = e->o;
    double tick = 0.45 * fs, gap = 0.35 * fs, far = 0;
    plot_text_font(cr, 0);
    for (int i = 0; i < a->nt[k]; i++) {
        double sx, sy;
        tick_screen(sc, a, k, e->at, i, &sx, &sy);
        cairo_move_to(cr, sx, sy);
        cairo_line_to(cr, sx + tick * o[0], sy + tick * o[1]);
        cairo_stroke(cr);
        if (!labelled(a, k, i, e->m, e->r))
            continue;
        char lab[64];
        plot_tickfmt_text(&e->fmt, a->t[k][i], lab, sizeof lab);
        double tw = plot_text_width(cr, lab, fs), th = 0.72 * fs;
        double ext = fabs(o[0]) * tw / 2 + fabs(o[1]) * th / 2;
        double r = tick + gap + ext;
        double cx = sx + r * o[0], cy = sy + r * o[1], pad = 0.4 * fs;
        double bx[4] = {cx - tw / 2 - pad, cy - th / 2 - pad, cx + tw / 2 + pad, cy + th / 2 + pad};
        int clash = 0;
        for (int j = 0; j < *nbox && !clash; j++)
            clash = bx[0] < boxes[j][2] && boxes[j][0] < bx[2] && bx[1] < boxes[j][3] &&
                    boxes[j][1] < bx[3];
        if (clash)
            continue;
        if (*nbox < 64)
            memcpy(boxes[(*nbox)++], bx, sizeof bx);
        plot_text_draw(cr, lab, fs, cx, cy + 0.36 * fs, 0.5);
        far = fmax(far, r + ext);
    }
    double ang = k == 2 ? -M_PI / 2 : atan2(d[1], d[0]);
    if (ang > M_PI / 2)
        ang -= M_PI;
    if (ang < -M_PI / 2 - 1e-9)
        ang += M_PI;
    double r = far + gap + 0.6 * ts;
    double mx = 0.5 * (e->s0[0] + e->s1[0]), my = 0.5 * (e->s0[1] + e->s1[1]);
    double tx = mx + r * o[0], ty = my + r * o[1];
    /* the title, with the labels' exponent or offset after it, kept inside the panel */
    char title[256], note[96];
    plot_tickfmt_note(&e->fmt, note, sizeof note);
    snprintf(title, sizeof title, "%s%s%s%s", a->label[k] ? a->label[k] : "", note[0] ? "  (" : "",
             note, note[0] ? ")" : "");
    plot_text_font(cr, 0);
    double half = title[0] ? 0.5 * plot_text_width(cr, title, ts) : 0;
    double hx = fabs(cos(ang)) * half + fabs(sin(ang)) * 0.6 * ts;
    double hy = fabs(sin(ang)) * half + fabs(cos(ang)) * 0.6 * ts;
    tx = fmin(fmax(tx, hx + 2), pw - hx - 2);
    ty = fmin(fmax(ty, hy + 2), ph - hy - 2);
    if (title[0])
        fig3d_text_rot(cr, title, ts, tx, ty, ang);
}

/* Cairo part: ticks, tick labels and titles. fs: tick label size; ts: title size. The axis
 * with the fewest labels is drawn first: where two axes meet at a corner and their end labels
 * would overlap, the one with more labels to spare gives way. */
void fig3d_axes_labels(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, double fs, double ts,
                       double pw, double ph)
{
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(fmax(1, fs / 16), a->lw));
    axis_edge e[3];
    int order[3] = {0, 1, 2};
    for (int k = 0; k < 3; k++)
        choose_edge(cr, sc, a, k, fs, &e[k]);
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && e[order[j]].nlabels < e[order[j - 1]].nlabels; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    double boxes[64][4];
    int nbox = 0;
    for (int i = 0; i < 3; i++)
        if (e[order[i]].ok)
            draw_axis(cr, sc, a, order[i], &e[order[i]], fs, ts, pw, ph, boxes, &nbox);
}

void fig3d_units(int w, int h, double dpi, units3d *U)
{
    U->dpi = dpi;
    if (dpi > 0) {
        double k = dpi / 72; /* px per pt */
        U->fs = 8 * k;
        U->ts = 9 * k;
        U->cs = 8 * k;
        U->u = U->fs / 21;
        U->lw = fmax(1.0, 0.5 * k);
        return;
    }
    U->u = fmin(w / 1200.0, h / 900.0);
    U->fs = 21 * U->u;
    U->ts = 25 * U->u;
    U->cs = 17 * U->u;
    U->lw = 1;
}

/* The caption's lines (print: wrapped to the width; screen: one). */
static int caption_lines(cairo_t *cr, const char *cap, int w, const units3d *U, const char **starts,
                         size_t *lens)
{
    if (!cap || !*cap)
        return 0;
    plot_text_font(cr, 0);
    if (U->dpi <= 0) {
        starts[0] = cap;
        lens[0] = strlen(cap);
        return 1;
    }
    return plot_text_wrap(cr, cap, U->cs, w - 2 * U->cs, starts, lens, 6);
}

double fig3d_caption_height(const char *cap, int w, const units3d *U)
{
    if (!cap || !*cap)
        return 0;
    if (U->dpi <= 0)
        return 34 * U->u;
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 4, 4);
    cairo_t *cr = cairo_create(sf);
    const char *st[6];
    size_t ln[6];
    int n = caption_lines(cr, cap, w, U, st, ln);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return (n * 1.25 + 0.7) * U->cs;
}

void fig3d_draw_caption(cairo_t *cr, const char *cap, int w, int h, const units3d *U)
{
    const char *st[6];
    size_t ln[6];
    int n = caption_lines(cr, cap, w, U, st, ln);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    for (int k = 0; k < n; k++) {
        char line[1024];
        snprintf(line, sizeof line, "%.*s", (int)ln[k], st[k]);
        double size = U->cs, tw = plot_text_width(cr, line, size);
        if (tw > w * 0.96)
            size *= w * 0.96 / tw;
        plot_text_draw(cr, line, size, w / 2.0, h - (n - 1 - k) * 1.25 * U->cs - 0.7 * U->cs, 0.5);
    }
}

void fig3d_draw_title(cairo_t *cr, const char *t, double x, double y, double maxw, double size)
{
    if (!t || !*t)
        return;
    plot_text_font(cr, 0);
    double tw = plot_text_width(cr, t, size);
    if (tw > maxw) /* shrink to fit, but not under 8/9 of the size (8 pt in print) */
        size *= fmax(maxw / tw, 8.0 / 9.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    plot_text_draw(cr, t, size, x, y, 0.5);
}

int fig3d_open_rendered(gl3d_scene *sc, const char *path, int W, int H, double dpi, out_file *of,
                        char *err, size_t errlen)
{
    char gerr[256];
    cairo_surface_t *img = NULL;
    if (gl3d_render(sc, &img, gerr, sizeof gerr) != GL3D_OK) {
        fig3d_set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    if (fig3d_out_open(of, path, W, H, dpi, err, errlen)) {
        cairo_surface_destroy(img);
        return -1;
    }
    cairo_set_source_surface(of->cr, img, 0, 0);
    cairo_paint(of->cr);
    cairo_surface_destroy(img);
    return 0;
}
