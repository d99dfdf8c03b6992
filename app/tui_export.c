/*
 * The explorer's `e` key: the current view as a 1200x900 PNG in the house style of LOOK.md
 * (white background, boxed axes, nice ticks, DejaVu Sans, Okabe-Ito colours): (a) the phase
 * plot of the last periods with the Poincare points, (b) X(tau) or theta(tau) with the stuck
 * intervals as pale amber bands, and a caption with the parameters. Written atomically.
 */
#include "fileio.h"
#include "tui.h"
#include "tui_model.h"

#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct box {
    double x, y, w, h;     /* plot box in pixels */
    double x0, x1, y0, y1; /* data range */
} box;

static double bx(const box *b, double x)
{
    return b->x + (x - b->x0) / (b->x1 - b->x0) * b->w;
}

static double by(const box *b, double y)
{
    return b->y + b->h - (y - b->y0) / (b->y1 - b->y0) * b->h;
}

static void text(cairo_t *cr, double x, double y, double size, int bold, double ax, double ay,
                 const char *s)
{
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_move_to(cr, x - ax * e.x_advance, y + ay * e.height);
    cairo_show_text(cr, s);
}

static void range_of(double *lo, double *hi)
{
    if (!(*hi > *lo)) {
        double m = 0.5 * (*lo + *hi), d = 0.05 * (1 + fabs(m));
        *lo = m - d;
        *hi = m + d;
    }
    double pad = 0.06 * (*hi - *lo);
    *lo -= pad;
    *hi += pad;
}

static void axes(cairo_t *cr, const box *b, const char *xt, const char *yt, const char *letter)
{
    double t[12];
    char lab[32];
    int n = tui_nice_ticks(b->x0, b->x1, 7, t);
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    for (int i = 0; i < n; i++) {
        cairo_move_to(cr, bx(b, t[i]), b->y);
        cairo_line_to(cr, bx(b, t[i]), b->y + b->h);
    }
    double ty[12];
    int m = tui_nice_ticks(b->y0, b->y1, 6, ty);
    for (int i = 0; i < m; i++) {
        cairo_move_to(cr, b->x, by(b, ty[i]));
        cairo_line_to(cr, b->x + b->w, by(b, ty[i]));
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, b->x, b->y, b->w, b->h);
    cairo_stroke(cr);
    for (int i = 0; i < n; i++) {
        snprintf(lab, sizeof lab, "%g", t[i]);
        text(cr, bx(b, t[i]), b->y + b->h + 8, 22, 0, 0.5, 1.0, lab);
    }
    for (int i = 0; i < m; i++) {
        snprintf(lab, sizeof lab, "%g", ty[i]);
        text(cr, b->x - 10, by(b, ty[i]), 22, 0, 1.0, 0.5, lab);
    }
    text(cr, b->x + b->w / 2, b->y + b->h + 44, 26, 0, 0.5, 1.0, xt);
    cairo_save(cr);
    cairo_translate(cr, b->x - 90, b->y + b->h / 2);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, 26, 0, 0.5, 0.5, yt);
    cairo_restore(cr);
    text(cr, b->x - 110, b->y - 14, 26, 1, 0, 0, letter);
}

int tui_export_png(const tui_view *v, const char *path, char *err, size_t errlen)
{
    const int W = 1200, H = 900;
    if (v->ntrail < 2) {
        snprintf(err, errlen, "nothing to export yet (run for a moment first)");
        return -1;
    }
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(sf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);

    /* (a) phase plot: the last 4 of the periods in the trail */
    size_t n4 = (size_t)((double)v->ntrail * 4.0 / (v->periods > 4 ? v->periods : 4));
    if (n4 < 2)
        n4 = v->ntrail;
    const tui_sample *ph = v->trail + (v->ntrail - n4);
    int ix = v->plot == 0 ? 0 : 2, iy = v->plot == 0 ? 1 : 3;
    box a = {150, 50, 1000, 440, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    for (size_t k = 0; k < n4; k++) {
        a.x0 = fmin(a.x0, ph[k].y[ix]);
        a.x1 = fmax(a.x1, ph[k].y[ix]);
        a.y0 = fmin(a.y0, ph[k].y[iy]);
        a.y1 = fmax(a.y1, ph[k].y[iy]);
    }
    range_of(&a.x0, &a.x1);
    range_of(&a.y0, &a.y1);
    cairo_save(cr);
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, 0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0);
    cairo_set_line_width(cr, 2);
    for (size_t k = 0; k < n4; k++) {
        double x = bx(&a, ph[k].y[ix]), y = by(&a, ph[k].y[iy]);
        if (k == 0)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0xD5 / 255.0, 0x5E / 255.0, 0x00);
    for (size_t k = 0; k < v->npc; k++) {
        cairo_arc(cr, bx(&a, v->pc[k][ix]), by(&a, v->pc[k][iy]), 6, 0, 2 * M_PI);
        cairo_fill(cr);
    }
    cairo_restore(cr);
    axes(cr, &a, v->plot == 0 ? "θ (rad)" : "X = x/l",
         v->plot == 0 ? "θ′ (rad per unit τ)" : "X′ = dX/dτ", "(a)");

    /* (b) X(tau) over the trail, stuck intervals shaded */
    box b = {150,      600,      1000, 190, v->trail[0].tau, v->trail[v->ntrail - 1].tau,
             HUGE_VAL, -HUGE_VAL};
    for (size_t k = 0; k < v->ntrail; k++) {
        b.y0 = fmin(b.y0, v->trail[k].y[2]);
        b.y1 = fmax(b.y1, v->trail[k].y[2]);
    }
    if (!(b.x1 > b.x0))
        b.x1 = b.x0 + 1;
    range_of(&b.y0, &b.y1);
    cairo_save(cr);
    cairo_rectangle(cr, b.x, b.y, b.w, b.h);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, 1.0, 0.93, 0.75);
    for (size_t k = 0; k + 1 < v->ntrail; k++)
        if (v->trail[k].phase == 0 && v->p->friction == FRICTION_EXACT) {
            double x0 = bx(&b, v->trail[k].tau), x1 = bx(&b, v->trail[k + 1].tau);
            cairo_rectangle(cr, x0, b.y, x1 - x0 + 0.5, b.h);
        }
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 2);
    for (size_t k = 0; k < v->ntrail; k++) {
        double x = bx(&b, v->trail[k].tau), y = by(&b, v->trail[k].y[2]);
        if (k == 0)
            cairo_move_to(cr, x, y);
        else
            cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
    axes(cr, &b, "τ = ω_n t", "X = x/l", "(b)");

    char cap[512];
    snprintf(cap, sizeof cap, "%s: ρ = %g, ν = %g, h = %g, ω = %g, λ = %g, μ = %g; %s; τ = %.2f",
             v->preset, v->p->rho, v->p->nu_p, v->p->h, v->p->omega, v->p->lambda, v->p->mu_p,
             v->method, v->tau);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, 40, 868, 18, 0, 0, 0, cap);

    int rc = 0;
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
        rc = -1;
    }
    cairo_destroy(cr);
    if (rc == 0) {
        char tmp[4200];
        atomic_tmpname(path, tmp, sizeof tmp);
        cairo_status_t cs = cairo_surface_write_to_png(sf, tmp);
        if (cs != CAIRO_STATUS_SUCCESS) {
            snprintf(err, errlen, "cannot write %s: %s", path, cairo_status_to_string(cs));
            remove(tmp);
            rc = -1;
        } else if (rename(tmp, path) != 0) {
            snprintf(err, errlen, "cannot rename onto %s: %s", path, strerror(errno));
            remove(tmp);
            rc = -1;
        }
    }
    cairo_surface_destroy(sf);
    return rc;
}
