/*
 * The design figures (issue 25): speed against cost of transport of every design of a map
 * over --x and --y (core/design.c: a stable periodic forward motion without lift-off), each
 * point coloured by its attractor's kind with a marker per kind as the second cue, hollow
 * where the rod swings below the horizontal (a motion a real capsule's body would stop); the
 * Pareto front (speed up, cost down) as a line through its points, and the front of the
 * motions a capsule could make dashed; the fastest design, the fastest and the cheapest with
 * the rod above the horizontal (each refined by the search), and the run's own parameters
 * marked and named. The cost axis is logarithmic when it spans more than 20 times.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_design.h"
#include "status.h"

#define KINDS_MAX 6

/* The search of q's grid with both ends of the front refined. */
static int design_of(const fig_request *q, design_config *c, design_result *res, fig_result *out)
{
    design_config_default(c);
    c->nparams = 2;
    c->ax[0] = (design_axis){q->x.param, q->x.from, q->x.to};
    c->ax[1] = (design_axis){q->y.param, q->y.from, q->y.to};
    c->n[0] = q->x.n;
    c->n[1] = q->y.n;
    c->run = q->r.rc;
    c->run.samples = 0;
    c->attr.opt = q->r.rc.opt;
    c->starts = 2;
    c->pareto = 1;
    c->theta_lo = -M_PI / 2; /* best and other: motions a capsule could make */
    c->theta_hi = M_PI / 2;
    c->threads = q->r.sw.threads > 0 ? q->r.sw.threads : 1;
    int st = cli_design_run(&q->r, c, res);
    if (st != CAP_OK) {
        design_result_free(res);
        return fig_fail(out, FIG_EFAIL, "figure %s: the search failed: %s", q->kind,
                        cap_status_str(st));
    }
    return FIG_OK;
}

/* The designs of one kind and swing as a scatter series. */
static void kind_series(plot_panel *pn, const design_point *pts, size_t n, const char *kind,
                        int below, int style, double *x, double *y)
{
    size_t m = 0;
    char id[ATTRACTOR_ID_LEN], lab[96];
    for (size_t i = 0; i < n; i++)
        if (pts[i].verdict == DESIGN_OK &&
            !strcmp(attractor_kind(&pts[i].orbit, id, sizeof id), kind) &&
            (design_swing(&pts[i]) > 0) == below) {
            x[m] = pts[i].orbit.energy.cost;
            y[m++] = 100 * pts[i].speed;
        }
    if (!m)
        return;
    plot_style s = plot_style_series(style);
    s.size = 7;
    s.open = below;
    snprintf(lab, sizeof lab, "%s%s", kind, below ? ", rod below the horizontal" : "");
    plot_points(pn, x, y, m, &s, lab);
}

/* The front of pts (of every design, or of the capsule's motions) as a line, cost ascending. */
static void front_line(plot_panel *pn, design_point *pts, size_t n, int capsule_only, double *x,
                       double *y, size_t *idx)
{
    for (size_t i = 0; i < n; i++)
        pts[i].ok = pts[i].verdict == DESIGN_OK && capsule_only && design_swing(&pts[i]) > 0
                        ? DESIGN_SWING
                        : pts[i].verdict;
    size_t m = design_pareto(pts, n, idx);
    for (size_t k = 0; k < m; k++) { /* by decreasing speed is by increasing cost */
        x[k] = pts[idx[k]].orbit.energy.cost;
        y[k] = 100 * pts[idx[k]].speed;
    }
    /* the capsule's front first, wider and green: where the two agree it shows round the
     * black line of the other */
    plot_style s = plot_style_line(capsule_only ? PLOT_GREEN : PLOT_BLACK, capsule_only ? 4 : 1.5);
    s.dash = capsule_only ? PLOT_DASHED : PLOT_SOLID;
    if (m)
        plot_line(pn, x, y, m, &s,
                  capsule_only ? "Pareto front, rod above the horizontal" : "Pareto front");
}

/* A marked design with its name beside it. */
static void mark(plot_panel *pn, const design_config *c, const design_point *pt, int marker,
                 const char *what)
{
    double x = pt->orbit.energy.cost, y = 100 * pt->speed;
    plot_style s = plot_style_points(PLOT_BLACK, 11, 1.0);
    s.marker = marker;
    s.open = 1;
    s.width = 1.5;
    char lab[160], n0[32], n1[32];
    snprintf(lab, sizeof lab, "%s: %s = %s, %s = %s", what,
             params_info((size_t)c->ax[0].param)->symbol, fig_num(n0, sizeof n0, pt->x[0], 4),
             params_info((size_t)c->ax[1].param)->symbol, fig_num(n1, sizeof n1, pt->x[1], 4));
    plot_points(pn, &x, &y, 1, &s, lab);
}

int fig_pareto(fig_request *q, fig_result *out)
{
    design_config c;
    design_result res;
    int st = design_of(q, &c, &res, out);
    if (st != FIG_OK)
        return st;
    size_t n = res.ngrid;
    design_point *pts = malloc((n + 4) * sizeof *pts);
    double *x = malloc((n + 4) * sizeof *x), *y = malloc((n + 4) * sizeof *y);
    size_t *idx = malloc((n + 4) * sizeof *idx);
    plot_figure *f = pts && x && y && idx ? fig_plot_new(q, 1, 1) : NULL;
    if (!f) {
        free(pts), free(x), free(y), free(idx);
        design_result_free(&res);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory or a bad size", q->kind);
    }
    memcpy(pts, res.grid, n * sizeof *pts);
    if (res.have_best)
        pts[n++] = res.best;
    if (res.have_free && !res.free_same)
        pts[n++] = res.free_best;
    if (res.have_other)
        pts[n++] = res.other;
    /* the run's own parameters, as a design */
    design_point own;
    double xv[2] = {params_get(&q->r.p, c.ax[0].param), params_get(&q->r.p, c.ax[1].param)};
    int have_own =
        design_eval(&q->r.p, &c, xv, NULL, 0, &own) == CAP_OK && own.verdict == DESIGN_OK;
    plot_panel *pn = plot_get_panel(f, 0);
    /* the kinds, in order of first appearance */
    char kinds[KINDS_MAX][ATTRACTOR_ID_LEN];
    int nk = 0;
    size_t designs = 0;
    double cmin = HUGE_VAL, cmax = 0;
    for (size_t i = 0; i < n; i++) {
        char id[ATTRACTOR_ID_LEN];
        if (pts[i].verdict != DESIGN_OK)
            continue;
        designs += i < res.ngrid;
        cmin = fmin(cmin, pts[i].orbit.energy.cost);
        cmax = fmax(cmax, pts[i].orbit.energy.cost);
        attractor_kind(&pts[i].orbit, id, sizeof id);
        int k = 0;
        while (k < nk && strcmp(kinds[k], id))
            k++;
        if (k == nk && nk < KINDS_MAX)
            snprintf(kinds[nk++], ATTRACTOR_ID_LEN, "%s", id);
    }
    for (int k = 0; k < nk; k++)
        for (int below = 0; below < 2; below++)
            kind_series(pn, pts, n, kinds[k], below, k, x, y);
    front_line(pn, pts, n, 1, x, y, idx);
    front_line(pn, pts, n, 0, x, y, idx);
    if (res.have_free)
        mark(pn, &c, &res.free_best, PLOT_MARK_DIAMOND, "fastest");
    if (res.have_best && !res.free_same)
        mark(pn, &c, &res.best, PLOT_MARK_TRIANGLE, "fastest, rod above the horizontal");
    if (res.have_other)
        mark(pn, &c, &res.other, PLOT_MARK_SQUARE, "cheapest, rod above the horizontal");
    if (have_own)
        mark(pn, &c, &own, PLOT_MARK_CROSS, "the run's parameters");
    plot_labels(pn, "cost of transport W_{in} / ((M + m) g Δx)", "average speed (cm/s)");
    if (cmax > 20 * cmin)
        plot_xlog(pn, 1);
    char title[200];
    snprintf(title, sizeof title, "speed and cost of the %zu designs of a %d × %d map", designs,
             res.n[0], res.n[1]);
    plot_title(pn, title);
    plot_legend(pn, PLOT_LEGEND_BELOW);
    char cap[400];
    fig_caption(&q->r.p, &q->r.rc, c.ax[0].param, c.ax[1].param, cap, sizeof cap);
    plot_caption(f, cap);
    free(pts), free(x), free(y), free(idx);
    design_result_free(&res);
    if (!designs)
        snprintf(out->note, sizeof out->note,
                 "figure %s: no point of the map is a stable periodic forward motion", q->kind);
    return fig_add_plot(out, f);
}
