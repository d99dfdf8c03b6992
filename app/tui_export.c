/*
 * The explorer's `e` key: the current view as a PNG through the shared plot layer
 * (render/plot.h, the same code as `capsule figure`): (a) the phase plot of the last periods
 * with the Poincare points in vermilion, or the live sweep's bifurcation diagram; (b) X(tau)
 * or theta(tau), as on screen, over the time plot's periods with the stuck intervals as amber
 * bands; a caption with the parameters and the status line.
 */
#include "plot.h"
#include "tui.h"

#include <cairo.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int fill_phase(plot_panel *a, const tui_view *v)
{
    size_t n4 = (size_t)((double)v->ntrail * 4.0 / (v->periods > 4 ? v->periods : 4));
    if (n4 < 2)
        n4 = v->ntrail;
    const tui_sample *ph = v->trail + (v->ntrail - n4);
    /* the part before the last change apart (grey), the motion since then in blue */
    size_t cut = 0;
    while (isfinite(v->change_tau) && cut < n4 && ph[cut].tau < v->change_tau)
        cut++;
    int ix = v->plot == 0 ? 0 : 2, iy = v->plot == 0 ? 1 : 3;
    double *x = malloc(n4 * sizeof *x), *y = malloc(n4 * sizeof *y);
    double *px = malloc((v->npc ? v->npc : 1) * sizeof *px);
    double *py = malloc((v->npc ? v->npc : 1) * sizeof *py);
    int st = PLOT_ENOMEM;
    if (x && y && px && py) {
        for (size_t k = 0; k < n4; k++) {
            x[k] = ph[k].y[ix];
            y[k] = ph[k].y[iy];
        }
        for (size_t k = 0; k < v->npc; k++) {
            px[k] = v->pc[k][ix];
            py[k] = v->pc[k][iy];
        }
        plot_style ls = plot_style_line(PLOT_BLUE, 2);
        plot_style gs = plot_style_line(PLOT_GREY, 1);
        plot_style ps = plot_style_points(PLOT_VERMILION, 12, 1);
        char lab[96];
        st = PLOT_OK;
        if (cut >= 2) {
            snprintf(lab, sizeof lab, "before %s",
                     v->change_label ? v->change_label : "the change");
            st = plot_line(a, x, y, cut + (cut < n4), &gs, lab);
        }
        snprintf(lab, sizeof lab, "%s",
                 cut ? "trajectory since the change" : "trajectory, last 4 periods");
        if (!st && n4 - cut >= 2)
            st = plot_line(a, x + cut, y + cut, n4 - cut, &ls, lab);
        if (!st && v->npc)
            st = plot_points(a, px, py, v->npc, &ps, "Poincaré points τ = nT since the change");
        if (v->plot == 0)
            plot_labels(a, "θ (rad)", "θ′ (rad per unit τ)");
        else
            plot_labels(a, "X = x/l", "X′ (l per unit τ)");
    }
    free(x);
    free(y);
    free(px);
    free(py);
    return st;
}

/* The points of pass d (+1 up, -1 down) of x, y with passes pd, into ox, oy: how many. */
static size_t pass_of(const double *x, const double *y, const signed char *pd, size_t n, int d,
                      double *ox, double *oy)
{
    size_t m = 0;
    for (size_t k = 0; k < n; k++)
        if ((pd ? (pd[k] < 0 ? -1 : 1) : 1) == d) {
            ox[m] = x[k];
            oy[m++] = y[k];
        }
    return m;
}

/* (a) with a sweep: theta at tau = nT against the parameter, each pass its colour. */
static int fill_sweep(plot_panel *a, const tui_view *v)
{
    double *x = malloc(v->nsweep * sizeof *x), *y = malloc(v->nsweep * sizeof *y);
    int st = PLOT_ENOMEM;
    if (x && y) {
        size_t nu = pass_of(v->sweep_x, v->sweep_y, v->sweep_d, v->nsweep, 1, x, y);
        plot_style ps = plot_style_points(PLOT_BLACK, 3, 0.5);
        int both = nu < v->nsweep;
        st = plot_points(a, x, y, nu, &ps, both ? "upward pass" : NULL);
        if (!st && both) {
            size_t nd = pass_of(v->sweep_x, v->sweep_y, v->sweep_d, v->nsweep, -1, x, y);
            plot_style pd = plot_style_points(PLOT_VERMILION, 3, 0.5);
            st = plot_points(a, x, y, nd, &pd, "downward pass");
        }
    }
    free(x);
    free(y);
    return st;
}

/* (b) with a sweep: the average progression against the swept parameter, per pass. */
static int fill_progress(plot_panel *b, const tui_view *v)
{
    plot_style zs = plot_style_line(PLOT_GREY, 1);
    double *x = malloc(v->nsweep_avg * sizeof *x), *y = malloc(v->nsweep_avg * sizeof *y);
    int st = x && y ? PLOT_OK : PLOT_ENOMEM;
    for (int d = 1; d >= -1 && !st; d -= 2) {
        size_t n = pass_of(v->sweep_v, v->sweep_avg, v->sweep_avg_d, v->nsweep_avg, d, x, y);
        if (n == 0)
            continue;
        unsigned col = d > 0 ? PLOT_BLUE : PLOT_VERMILION;
        plot_style ls = plot_style_line(col, 2);
        plot_style ps = plot_style_points(col, 7, 1);
        st = plot_line(b, x, y, n, &ls, d > 0 ? (n < v->nsweep_avg ? "upward" : NULL) : "downward");
        if (!st)
            st = plot_points(b, x, y, n, &ps, NULL);
    }
    free(x);
    free(y);
    if (!st)
        st = plot_hline(b, 0, &zs, NULL);
    plot_labels(b, v->sweep_label ? v->sweep_label : "parameter",
                "average progression (l per period)");
    return st;
}

/* (b) X(tau) or theta(tau) over the trail, the stuck intervals as amber bands. */
static int fill_time(plot_panel *b, const tui_view *v)
{
    if (v->ntrail < 2)
        return PLOT_OK;
    double *t = malloc(v->ntrail * sizeof *t);
    double *X = malloc(v->ntrail * sizeof *X);
    int st = PLOT_ENOMEM;
    if (t && X) {
        st = PLOT_OK;
        for (size_t k = 0; k < v->ntrail; k++) {
            t[k] = v->trail[k].tau;
            X[k] = v->trail[k].y[v->timeplot ? 0 : 2];
        }
        /* Stuck intervals as bands, merged over consecutive stuck samples. */
        int labelled = 0;
        for (size_t k = 0; k + 1 < v->ntrail && !st;) {
            if (v->trail[k].phase != 0 || v->p->friction != FRICTION_EXACT) {
                k++;
                continue;
            }
            size_t e = k;
            while (e + 1 < v->ntrail && v->trail[e + 1].phase == 0)
                e++;
            st = plot_band(b, t[k], t[e < v->ntrail - 1 ? e + 1 : e], PLOT_AMBER, 0.8,
                           labelled ? NULL : "stuck");
            labelled = 1;
            k = e + 1;
        }
        plot_style ls = plot_style_line(PLOT_BLACK, 2);
        if (!st)
            st = plot_line(b, t, X, v->ntrail, &ls, NULL);
        if (!st && isfinite(v->change_tau) && v->change_tau > t[0]) {
            plot_style cs = plot_style_line(PLOT_VERMILION, 1.5);
            char lab[96];
            snprintf(lab, sizeof lab, "change: %s", v->change_label ? v->change_label : "");
            st = plot_vline(b, v->change_tau, &cs, lab);
        }
        plot_labels(b, "τ = ω_{n} t", v->timeplot ? "θ (rad)" : "X = x/l");
    }
    free(t);
    free(X);
    return st;
}

int tui_export_png(const tui_view *v, const char *path, char *err, size_t errlen)
{
    if (v->ntrail < 2 && v->nsweep == 0) {
        snprintf(err, errlen, "nothing to export yet (run for a moment first)");
        return -1;
    }
    plot_figure *f = plot_new(1200, 900, 2, 1);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    int st;
    if (v->nsweep > 0) {
        st = fill_sweep(a, v);
        char xl[64];
        snprintf(xl, sizeof xl, "%s", v->sweep_label ? v->sweep_label : "parameter");
        plot_labels(a, xl, "θ at τ = nT (rad)");
        plot_title(a, "bifurcation diagram");
    } else {
        st = fill_phase(a, v);
    }
    if (isfinite(v->xlim[0]) && isfinite(v->xlim[1]) && v->xlim[1] > v->xlim[0])
        plot_xlim(a, v->xlim[0], v->xlim[1]);
    if (isfinite(v->ylim[0]) && isfinite(v->ylim[1]) && v->ylim[1] > v->ylim[0])
        plot_ylim(a, v->ylim[0], v->ylim[1]);
    if (!st && v->nsweep > 0 && v->nsweep_avg > 0)
        st = fill_progress(b, v);
    else if (!st)
        st = fill_time(b, v);
    char cap[768];
    snprintf(cap, sizeof cap, "%s: ρ = %g, ν = %g, h = %g, ω = %g, λ = %g, μ = %g; %s; τ = %.2f",
             v->preset, v->p->rho, v->p->nu_p, v->p->h, v->p->omega, v->p->lambda, v->p->mu_p,
             v->method, v->tau);
    plot_caption(f, cap);
    if (st) {
        snprintf(err, errlen, "could not build the figure (plot status %d)", st);
        plot_free(f);
        return -1;
    }
    st = plot_save(f, path, err, errlen);
    plot_free(f);
    return st ? -1 : 0;
}

void tui_export_cleanup(void)
{
    cairo_debug_reset_static_data();
}

/*
 * LeakSanitizer (make asan) calls this hook if it exists: fontconfig keeps its configuration
 * for the life of the process once Cairo has looked up a font, which LSan reports as a leak.
 */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}
