/*
 * The explorer's figures of its run (tui.h), through the shared plot layer and the panel
 * builders of `capsule figure` (fig_panel.h), PNG, SVG or PDF by the file's extension: (a) the
 * phase plot of the last periods with the Poincare points in vermilion (the motion before the
 * last change apart, in grey); (b) X(tau) or theta(tau), as on screen, over the time plot's
 * periods with the stuck intervals as amber bands and the last change marked; a caption with
 * the parameters. The Poincare section alone, a colour per attractor. (The sweep, the branches
 * and the basins are `capsule figure`'s own kinds: tui_act_export.c hands them over.)
 */
#include "fig_panel.h"
#include "plot.h"
#include "tui.h"
#include "tui_colour.h"

#include <cairo.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "model.h"

/* The trail as a track: stuck bands come from its samples' phases. */
static int track_of_view(fig_track *k, const tui_view *v)
{
    if (fig_track_init(k, v->ntrail, v->p->friction == FRICTION_EXACT))
        return PLOT_ENOMEM;
    for (size_t i = 0; i < v->ntrail; i++) {
        k->tau[i] = v->trail[i].tau;
        for (int j = 0; j < 4; j++)
            k->y[j][i] = v->trail[i].y[j];
        k->phase[i] = v->trail[i].phase;
    }
    return PLOT_OK;
}

/* (a) the last 4 periods of the trail in the plane on screen, with the Poincare points; the
 * part before the last change (when it is in them) apart, in grey. */
static int fill_phase(plot_panel *a, const tui_view *v, const fig_track *k)
{
    size_t n4 = (size_t)((double)v->ntrail * 4.0 / (v->periods > 4 ? v->periods : 4));
    if (n4 < 2)
        n4 = v->ntrail;
    fig_track last = fig_track_slice(k, v->ntrail - n4, n4);
    int split = isfinite(v->change_tau) && n4 > 0 && last.tau[0] < v->change_tau;
    char before[96];
    snprintf(before, sizeof before, "before %s", v->change_label ? v->change_label : "the change");
    fig_phase_style ps = {plot_style_line(PLOT_BLUE, 2),
                          plot_style_line(PLOT_GREY, 1),
                          plot_style_points(PLOT_VERMILION, 12, 1),
                          split ? "trajectory since the change" : "trajectory, last 4 periods",
                          split ? before : NULL,
                          "Poincaré points τ = nT since the change",
                          split ? v->change_tau : -INFINITY,
                          split};
    int st =
        fig_panel_phase(a, &last, v->plot == 0 ? 0 : 2, v->plot == 0 ? 1 : 3, &ps, v->pc, v->npc);
    if (v->plot == 0)
        plot_labels(a, FIG_LABEL_THETA, FIG_LABEL_DTHETA);
    else
        plot_labels(a, FIG_LABEL_X, "X′ (l per unit τ)");
    return st;
}

/* (b) X(tau) or theta(tau) over the trail, the stuck intervals as amber bands, the last
 * change (when it is in the trail) as a vermilion line. */
static int fill_time(plot_panel *b, const tui_view *v, const fig_track *k)
{
    if (v->ntrail < 2)
        return PLOT_OK;
    fig_time_style ts = {
        plot_style_line(PLOT_BLACK, 2), plot_style_line(PLOT_BLACK, 2), NULL, NULL, -INFINITY, 0.8};
    int st =
        fig_panel_time(b, k, v->timeplot ? 0 : 2, &ts, v->timeplot ? FIG_LABEL_THETA : FIG_LABEL_X);
    if (!st && isfinite(v->change_tau) && v->change_tau > v->trail[0].tau) {
        plot_style cs = plot_style_line(PLOT_VERMILION, 1.5);
        char lab[96];
        snprintf(lab, sizeof lab, "change: %s", v->change_label ? v->change_label : "");
        st = plot_vline(b, v->change_tau, &cs, lab);
    }
    return st;
}

int tui_export_view(const tui_view *v, const char *path, char *err, size_t errlen)
{
    if (v->ntrail < 2) {
        snprintf(err, errlen, "nothing to export yet (run for a moment first)");
        return -1;
    }
    plot_figure *f = plot_new(1200, 900, 2, 1);
    fig_track k;
    if (!f || track_of_view(&k, v)) {
        plot_free(f);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    int st = fill_phase(a, v, &k);
    /* what the screen shows of the upper plot: the zoomed window */
    if (isfinite(v->xlim[0]) && isfinite(v->xlim[1]) && v->xlim[1] > v->xlim[0])
        plot_xlim(a, v->xlim[0], v->xlim[1]);
    if (isfinite(v->ylim[0]) && isfinite(v->ylim[1]) && v->ylim[1] > v->ylim[0])
        plot_ylim(a, v->ylim[0], v->ylim[1]);
    if (!st)
        st = fill_time(b, v, &k);
    char cap[768];
    snprintf(cap, sizeof cap, "%s: ρ = %g, ν = %g, h = %g, ω = %g, λ = %g, μ = %g; %s; τ = %.2f",
             v->preset, v->p->rho, v->p->nu_p, v->p->h, v->p->omega, v->p->lambda, v->p->mu_p,
             v->method, v->tau);
    plot_caption(f, cap);
    fig_track_free(&k);
    if (st) {
        snprintf(err, errlen, "could not build the figure (plot status %d)", st);
        plot_free(f);
        return -1;
    }
    st = plot_save(f, path, err, errlen);
    plot_free(f);
    return st ? -1 : 0;
}

int tui_export_section(const double *th, const double *dth, const char *const *id, size_t n,
                       const char *caption, const char *path, char *err, size_t errlen)
{
    if (n == 0) {
        snprintf(err, errlen, "nothing to export yet (no Poincaré points)");
        return -1;
    }
    plot_figure *f = plot_new(1200, 900, 1, 1);
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    int st = f && x && y ? PLOT_OK : PLOT_ENOMEM;
    plot_panel *a = f ? plot_get_panel(f, 0) : NULL;
    /* the transients (grey) first, then each attractor in its colour, named in the legend */
    for (int c = -1; !st && c < TC_COUNT; c++) {
        size_t m = 0;
        const char *name = NULL;
        for (size_t k = 0; k < n; k++) {
            int ck = id[k][0] ? tui_attractor_colour(id[k]) : -1;
            if (ck != c)
                continue;
            x[m] = th[k];
            y[m++] = dth[k];
            name = id[k][0] ? id[k] : "settling";
        }
        if (m == 0)
            continue;
        plot_style ps = plot_style_points(c < 0 ? PLOT_GREY : tui_colour_rgb(c), c < 0 ? 4 : 7,
                                          c < 0 ? 0.5 : 0.9);
        st = plot_points(a, x, y, m, &ps, name);
    }
    free(x);
    free(y);
    if (st) {
        plot_free(f);
        snprintf(err, errlen, "could not build the figure (plot status %d)", st);
        return -1;
    }
    plot_labels(a, FIG_LABEL_THETA, FIG_LABEL_DTHETA);
    plot_title(a, "Poincaré section τ = nT, coloured by attractor");
    plot_legend(a, PLOT_LEGEND_BELOW);
    plot_caption(f, caption);
    st = plot_save(f, path, err, errlen);
    plot_free(f);
    return st ? -1 : 0;
}

void tui_export_cleanup(void)
{
    cairo_debug_reset_static_data();
}
