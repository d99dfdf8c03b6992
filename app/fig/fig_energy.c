/*
 * The energy figure (issue 25): the average input power (W) and the cost of transport of every
 * value of a swept parameter, in two stacked panels, from the same sweep as the bifurcation
 * diagram (the command's hooks->sweep with the attractors; kept for --data). Each point is
 * coloured by its attractor's kind (P1+, P1-, P1s, ...) with a marker per kind as the second cue,
 * in order of first appearance; values without a period are open grey circles. The cost panel
 * leaves out the motions that do not travel (their cost is infinite) and the footer counts
 * them; its axis is logarithmic when the costs span more than a decade.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

#define ENERGY_KINDS 8

int fig_energy_value(const sweep_point *pt, int what, double *v)
{
    if (pt->s.status != CAP_OK || !pt->s.energy.valid)
        return 0;
    if (what == FIG_ENERGY_POWER) {
        *v = pt->s.energy.power_W;
        return isfinite(*v);
    }
    *v = pt->s.energy.cost;
    return pt->s.energy.travels && isfinite(*v);
}

/* The points of one kind ("" : no period) in panel pn: power (what 0) or cost (1). */
static void kind_points(plot_panel *pn, const sweep_result *res, const char *kind, int style,
                        int what, double *x, double *y)
{
    size_t m = 0;
    for (size_t i = 0; i < res->n; i++) {
        const sweep_point *pt = &res->pts[i];
        if (strcmp(pt->attractor.id, kind) || !fig_energy_value(pt, what, &y[m]))
            continue;
        x[m++] = pt->value;
    }
    if (!m)
        return;
    plot_style s = plot_style_series(style);
    s.size = 5;
    s.width = 1.0;
    if (!kind[0]) {
        s = plot_style_points(0x555555, 5, 1);
        s.open = 1;
    }
    char lab[96];
    snprintf(lab, sizeof lab, "%s", kind[0] ? kind : "no period found");
    plot_points(pn, x, y, m, &s, what == FIG_ENERGY_POWER ? lab : NULL);
}

int fig_energy(fig_request *q, fig_result *out)
{
    int st = fig_sweep(q, out);
    if (st)
        return st;
    const sweep_result *res = &out->sweep;
    double *x = malloc((res->n + 1) * sizeof *x), *y = malloc((res->n + 1) * sizeof *y);
    plot_figure *f = x && y ? fig_plot_new(q, 2, 1) : NULL;
    if (!f) {
        free(x), free(y);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory or a bad size", q->kind);
    }
    char kinds[ENERGY_KINDS][ATTRACTOR_ID_LEN];
    int nk = 0;
    size_t stopped = 0, still = 0;
    double cmin = HUGE_VAL, cmax = 0, v;
    for (size_t i = 0; i < res->n; i++) {
        const sweep_point *pt = &res->pts[i];
        if (pt->s.status != CAP_OK) {
            stopped++;
            continue;
        }
        if (fig_energy_value(pt, FIG_ENERGY_COST, &v)) {
            cmin = fmin(cmin, v);
            cmax = fmax(cmax, v);
        } else {
            still++;
        }
        int k = 0;
        while (k < nk && strcmp(kinds[k], pt->attractor.id))
            k++;
        if (k == nk && nk < ENERGY_KINDS)
            snprintf(kinds[nk++], ATTRACTOR_ID_LEN, "%s", pt->attractor.id);
    }
    plot_panel *pw = plot_get_panel(f, 0), *pc = plot_get_panel(f, 1);
    for (int k = 0; k < nk; k++) {
        kind_points(pw, res, kinds[k], k, FIG_ENERGY_POWER, x, y);
        kind_points(pc, res, kinds[k], k, FIG_ENERGY_COST, x, y);
    }
    free(x), free(y);
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(pw, xl, "input power (W)");
    plot_labels(pc, xl, "cost of transport (–)");
    plot_title(pw, "average input power of the drive torque");
    plot_title(pc, "cost of transport W_{in} / ((M + m) g |Δx|) of the motions that travel");
    if (cmax > 10 * cmin)
        plot_ylog(pc, 1);
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    int logx =
        q->xscale == FIG_XSCALE_LOG || (q->xscale == FIG_XSCALE_AUTO && lo > 0 && hi >= 50 * lo);
    if (logx && !(lo > 0)) {
        plot_free(f);
        return fig_fail(out, FIG_EUSAGE, "figure %s: --xscale log needs a range above 0", q->kind);
    }
    /* both panels over the sweep, half a step beyond its ends */
    double step = q->r.sw.steps > 1 ? (logx ? log(hi / lo) : hi - lo) / (q->r.sw.steps - 1) : 0;
    for (int i = 0; i < 2 && hi > lo; i++) {
        plot_panel *pp = i ? pc : pw;
        plot_xlim(pp, logx ? lo * exp(-0.5 * step) : lo - 0.5 * step,
                  logx ? hi * exp(0.5 * step) : hi + 0.5 * step);
        plot_xlog(pp, logx);
    }
    plot_legend(pw, PLOT_LEGEND_BELOW);
    plot_legend(pc, PLOT_LEGEND_NONE);
    char cap[512], cap2[800], win[96];
    fig_caption(&q->r.p, &q->r.rc, q->r.sw.param, -1, cap, sizeof cap);
    snprintf(cap2, sizeof cap2,
             "%s; %d values; %s; %zu that do not travel left out of the cost panel; %zu runs "
             "stopped",
             cap, q->r.sw.steps, fig_window(&q->r.rc, win, sizeof win), still, stopped);
    plot_caption(f, cap2);
    return fig_add_plot(out, f);
}
