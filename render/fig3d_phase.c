/*
 * Time-contained phase diagrams (the paper's Figs. 5 and 10): each panel an axes box with its
 * trajectories as lit tubes, the transient part thinner and lighter; up to 8 panels in up to
 * two columns, each rendered as its own OSMesa image and labelled with Cairo.
 */
#include "fig3d.h"
#include "fig3d_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_text.h"

int fig3d_phase(const fig3d_phase_spec *s, const char *path, char *err, size_t errlen)
{
    if (!s || s->npanels < 1 || s->npanels > 8) {
        fig3d_set_err(err, errlen, "%s: a 3D phase figure needs 1 to 8 panels%s", path, "");
        return -1;
    }
    int cols = s->npanels > 1 ? 2 : 1, rows = (s->npanels + cols - 1) / cols;
    int W = s->width, H = s->height;
    units3d U, Up;
    fig3d_units(W, H, s->dpi, &U);
    fig3d_units(W / cols, H / rows, s->dpi, &Up);
    double u = s->dpi > 0 ? U.u : fmin(Up.u, 1.6 * U.u);
    double capH = fig3d_caption_height(s->caption, W, &U);
    double pw = (double)W / cols, ph = (H - capH) / rows;
    char gerr[256];
    int gst;
    gl3d_scene *probe = gl3d_new(W, H, &gst, gerr, sizeof gerr);
    if (!probe) {
        fig3d_set_err(err, errlen, "%s: %s", path, gerr);
        return -1;
    }
    gl3d_free(probe);
    out_file of;
    if (fig3d_out_open(&of, path, W, H, s->dpi, err, errlen))
        return -1;
    int ok = 1;
    for (int pi = 0; pi < s->npanels && ok; pi++) {
        const fig3d_panel *P = &s->panels[pi];
        double px0 = (pi % cols) * pw, py0 = (pi / cols) * ph;
        int iw = (int)floor(pw), ih = (int)floor(ph);
        axes3d A = FIG3D_AXES(1.75, 1.0, 0.8, s, U.lw);
        for (int k = 0; k < 3; k++) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            for (int c = 0; c < P->ncurves; c++)
                for (size_t i = 0; i < P->curves[c].n; i++)
                    if (isfinite(P->curves[c].p[i][k])) {
                        lo = fmin(lo, P->curves[c].p[i][k]);
                        hi = fmax(hi, P->curves[c].p[i][k]);
                    }
            fig3d_axes_range(&A, k, lo, hi, k == 0 ? 0 : 0.04);
        }
        gl3d_scene *sc = gl3d_new(iw, ih, &gst, gerr, sizeof gerr);
        if (!sc) {
            fig3d_set_err(err, errlen, "%s: %s", path, gerr);
            ok = 0;
            break;
        }
        double fs = s->dpi > 0 ? U.fs : 21 * u, ts = s->dpi > 0 ? U.ts : 25 * u;
        fig3d_axes_camera(sc, &A, s->az, s->el, iw, ih, fs, ts, P->title != NULL, 2.6 * fs);
        double scale = gl3d_scale(sc);
        for (int c = 0; c < P->ncurves; c++) {
            const fig3d_curve *C = &P->curves[c];
            double(*w)[3] = malloc((C->n ? C->n : 1) * sizeof *w);
            if (!w) {
                fig3d_set_err(err, errlen, "%s: out of memory%s", path, "");
                ok = 0;
                break;
            }
            for (size_t i = 0; i < C->n; i++)
                fig3d_world(&A, C->p[i], w[i]);
            size_t n0 = C->n_transient < C->n ? C->n_transient : C->n;
            if (n0 > 0) {
                gl3d_color(sc, fig3d_mix(C->color, 0xFFFFFF, 0.6), 1);
                gl3d_tube(sc, (const double(*)[3])w, n0 + (n0 < C->n), 1.3 * u / scale);
            }
            gl3d_color(sc, C->color, 1);
            gl3d_tube(sc, (const double(*)[3])(w + n0), C->n - n0, 2.0 * u / scale);
            free(w);
        }
        cairo_surface_t *img = NULL;
        if (ok && gl3d_render(sc, &img, gerr, sizeof gerr) != GL3D_OK) {
            fig3d_set_err(err, errlen, "%s: %s", path, gerr);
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
            fig3d_axes_labels(cr, sc, &A, fs, ts, iw, ih);
            /* the letter at the left, the title centred in the room right of it */
            double left = 0.6 * ts;
            if (s->npanels > 1) {
                char let[8];
                snprintf(let, sizeof let, "(%c)", 'a' + pi);
                plot_text_font(cr, 1);
                cairo_set_source_rgb(cr, 0, 0, 0);
                plot_text_draw(cr, let, ts, 0.6 * ts, 1.3 * ts, 0);
                left += plot_text_width(cr, let, ts) + 0.6 * ts;
            }
            double room = iw - left - 0.6 * ts;
            fig3d_draw_title(cr, P->title, left + 0.5 * room, 1.3 * ts, room, ts);
            cairo_restore(cr);
        }
        if (img)
            cairo_surface_destroy(img);
        gl3d_free(sc);
    }
    if (ok)
        fig3d_draw_caption(of.cr, s->caption, W, H, &U);
    return fig3d_out_close(&of, ok, err, errlen);
}
