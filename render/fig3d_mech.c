/*
 * The mechanism at one instant: the capsule body (green while slipping, amber while stuck),
 * its feet, the pivot posts and axle with the torsion spring's coil, the rod and ball, and the
 * ground with a scale in units of l, numbered with Cairo over the OSMesa image.
 */
#include "fig3d.h"
#include "fig3d_impl.h"

#include <math.h>
#include <stdlib.h>

#include "plot.h"
#include "plot_text.h"

/* The scene in units of l: ground z = 0, the body a low box, the pivot on its top, the ball at
 * (-sin theta, cos theta) l from the pivot (docs/MODEL.md 1's sign: theta > 0 leans it backward).
 */
int fig3d_mechanism(const fig3d_mech_spec *s, const char *path, char *err, size_t errlen)
{
    int W = s->width, H = s->height;
    units3d U;
    fig3d_units(W, H, s->dpi, &U);
    double fs = U.fs, ts = U.ts;
    double capH = fig3d_caption_height(s->caption, W, &U);
    int ih = (int)floor(H - capH);
    char gerr[256];
    int gst;
    gl3d_scene *sc = gl3d_new(W, ih, &gst, gerr, sizeof gerr);
    if (!sc) {
        fig3d_set_err(err, errlen, "%s: %s", path, gerr);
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
        gl3d_lines(sc, (const double(*)[3])mk, nm, 1.2 * U.lw, 0);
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
    if (fig3d_open_rendered(sc, path, W, H, s->dpi, &of, err, errlen)) {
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
    fig3d_draw_title(cr, s->title, W / 2.0, 1.3 * ts, W - 2 * ts, ts);
    fig3d_draw_caption(cr, s->caption, W, H, &U);
    gl3d_free(sc);
    return fig3d_out_close(&of, 1, err, errlen);
}
