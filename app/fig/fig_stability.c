/*
 * The stability figure kinds, from the sweep or map engines with their stability columns
 * (core/stability.c): `lyapunov`, the largest Lyapunov exponent against a swept parameter, with
 * ln(max |multiplier|) / (K T) of the periodic orbits on top (the two agree where the motion is
 * periodic) and the largest |multiplier| under it, the lines broken where the attractor changes;
 * `lyapunov-map`, the largest exponent over a grid of two parameters, a cell per run in four
 * classes, chaotic (lambda > 0) in vermilion, so that chaotic windows stand out. Both are of the
 * reduced state (theta, theta', X').
 */
#include "fig.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

#define LYAP_ZERO FIG_LYAP_ZERO

int fig_lyapunov(fig_request *q, fig_result *out)
{
    if (q->r.p.friction == FRICTION_SIGN)
        return fig_fail(out, FIG_EUSAGE, "figure %s: needs friction=exact", q->kind);
    q->r.sw.stability = 1;
    int st = q->hooks->sweep(&q->r, &out->sweep);
    if (st != CAP_OK) {
        sweep_result_free(&out->sweep);
        return fig_fail(out, FIG_EFAIL, "figure %s: the sweep failed: %s", q->kind,
                        cap_status_str(st));
    }
    out->have_sweep = 1;
    const sweep_result *res = &out->sweep;
    plot_figure *f = fig_plot_new(q, 2, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    size_t n = res->n ? res->n : 1;
    double *x = malloc(2 * n * sizeof *x), *l = malloc(2 * n * sizeof *l),
           *m = malloc(2 * n * sizeof *m);
    double *fx = malloc(n * sizeof *fx), *fl = malloc(n * sizeof *fl);
    double *cx = malloc(n * sizeof *cx), *cl = malloc(n * sizeof *cl);
    int both = q->r.sw.direction == SWEEP_BOTH, chaotic = 0;
    if (x && l && m && fx && fl && cx && cl) {
        /* pale bands behind the values with a positive exponent, half way to their neighbours */
        for (size_t i = 0; i < res->n; i++) {
            const sweep_point *pt = &res->pts[i];
            if (!(pt->lyapunov_max > LYAP_ZERO) || pt->dir < 0)
                continue;
            double lo = pt->value, hi = pt->value;
            if (i > 0 && res->pts[i - 1].dir == pt->dir)
                lo = 0.5 * (pt->value + res->pts[i - 1].value);
            if (i + 1 < res->n && res->pts[i + 1].dir == pt->dir)
                hi = 0.5 * (pt->value + res->pts[i + 1].value);
            plot_band(a, fmin(lo, hi), fmax(lo, hi), PLOT_VERMILION, 0.15,
                      chaotic++ ? NULL : "λ_{max} > 0: chaotic");
        }
        for (int dir = 1; dir >= -1; dir -= 2) {
            size_t nv = 0, nf = 0, nc = 0;
            const sweep_point *prev = NULL;
            for (size_t i = 0; i < res->n; i++) {
                const sweep_point *pt = &res->pts[i];
                if (pt->dir != dir)
                    continue;
                if (prev && !fig_same_attractor(prev, pt)) {
                    x[nv] = l[nv] = m[nv] = NAN; /* no line across attractors */
                    nv++;
                }
                prev = pt;
                x[nv] = pt->value;
                l[nv] = pt->s.status == CAP_OK ? pt->lyapunov_max : NAN;
                m[nv++] = pt->s.status == CAP_OK ? pt->max_multiplier : NAN;
                if (pt->lyapunov_max > LYAP_ZERO) {
                    cx[nc] = pt->value;
                    cl[nc++] = pt->lyapunov_max;
                }
                if (pt->s.period > 0 && pt->max_multiplier > 0) {
                    capsule_params p = q->r.p;
                    params_set(&p, q->r.sw.param, pt->value);
                    fx[nf] = pt->value;
                    fl[nf++] = log(pt->max_multiplier) / (pt->s.period * params_period(&p));
                }
            }
            if (!nv)
                continue;
            const char *dl = both ? (dir > 0 ? ", increasing sweep" : ", decreasing sweep") : "";
            char lab[160];
            plot_style ls = plot_style_series(dir > 0 ? 0 : 1);
            ls.width = 2.2;
            ls.size = 7;
            if (nv > 60)
                ls.marker = PLOT_MARK_NONE;
            snprintf(lab, sizeof lab, "λ_{max}, Benettin%s", dl);
            plot_line(a, x, l, nv, &ls, lab);
            plot_style fs = plot_style_points(PLOT_GREEN, nv > 60 ? 5 : 9, 0.9);
            fs.marker = PLOT_MARK_CIRCLE;
            fs.open = 1;
            snprintf(lab, sizeof lab, "ln max |μ| / (K T), Floquet%s", dl);
            plot_points(a, fx, fl, nf, &fs, nf ? lab : NULL);
            plot_style cs = plot_style_points(PLOT_VERMILION, nv > 60 ? 6 : 10, 1.0);
            plot_points(a, cx, cl, nc, &cs, NULL);
            snprintf(lab, sizeof lab, "max |μ|%s", dl);
            plot_line(b, x, m, nv, &ls, both ? lab : NULL); /* the exponent's line style */
        }
    }
    free(x);
    free(l);
    free(m);
    free(fx);
    free(fl);
    free(cx);
    free(cl);
    plot_style z = plot_style_line(PLOT_GREY, 1.2);
    z.dash = PLOT_DASHED;
    plot_hline(a, 0, &z, NULL);
    plot_hline(b, 1, &z, "|μ| = 1");
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(a, xl, "λ_{max} (per unit τ)");
    plot_labels(b, xl, "max |μ| (Floquet)");
    plot_title(a, "largest Lyapunov exponent of the reduced state (θ, θ′, X′)");
    plot_title(b, "largest Floquet multiplier of the periodic orbit (none: no period found)");
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    if (hi > lo) { /* a little room at the ends: the end values' circles inside the frame */
        double pad = 0.015 * (hi - lo);
        plot_xlim(a, lo - pad, hi + pad);
        plot_xlim(b, lo - pad, hi + pad);
    }
    plot_letters(f, 1);
    fig_set_caption(q, f, q->r.sw.param);
    if (chaotic)
        snprintf(out->note, sizeof out->note, "figure %s: %d value%s with lambda_max > %g", q->kind,
                 chaotic, chaotic > 1 ? "s" : "", LYAP_ZERO);
    return fig_add_plot(out, f);
}

/* The step of a grid of n values from a to b, in ln when log (plot_tiles' cell size). */
/* The classes of the map, most negative first. */
static const struct {
    double below; /* lambda < below */
    unsigned color;
    const char *label;
} classes[] = {
    {-0.05, PLOT_BLUE, "λ_{max} < −0.05"},
    {-LYAP_ZERO, PLOT_SKY, "−0.05 ≤ λ_{max} < −0.005"},
    {LYAP_ZERO, PLOT_ORANGE, "|λ_{max}| ≤ 0.005"},
    {HUGE_VAL, PLOT_VERMILION, "λ_{max} > 0.005: chaotic"},
};
enum { NCLASSES = sizeof classes / sizeof classes[0] };

int fig_lyapunov_map(fig_request *q, fig_result *out)
{
    if (q->r.p.friction == FRICTION_SIGN)
        return fig_fail(out, FIG_EUSAGE, "figure %s: needs friction=exact", q->kind);
    map_result mr;
    int st = fig_map_of(q, 1, &mr, out);
    if (st != FIG_OK)
        return st;
    size_t n = (size_t)mr.nx * (size_t)mr.ny;
    double *px = malloc(n * sizeof *px), *py = malloc(n * sizeof *py);
    plot_figure *f = fig_plot_new(q, 1, 1);
    if (!px || !py || !f) {
        free(px);
        free(py);
        plot_free(f);
        map_result_free(&mr);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory", q->kind);
    }
    plot_panel *pp = plot_get_panel(f, 0);
    /* a cell per run, filling the grid's step (in ln on a log grid), the box holding the outer
     * cells whole */
    double dx, dy;
    fig_map_cells(pp, q, &mr, &dx, &dy);
    int counts[NCLASSES + 1] = {0};
    for (int k = 0; k <= NCLASSES; k++) {
        size_t np = 0;
        for (size_t i = 0; i < n; i++) {
            const map_point *pt = &mr.pts[i];
            int cls = NCLASSES;
            if (pt->s.status == CAP_OK && !isnan(pt->lyapunov_max))
                for (cls = 0; cls < NCLASSES - 1 && !(pt->lyapunov_max < classes[cls].below);)
                    cls++;
            if (cls != k)
                continue;
            px[np] = pt->x;
            py[np++] = pt->y;
        }
        counts[k] = (int)np;
        plot_style s = plot_style_line(k < NCLASSES ? classes[k].color : PLOT_GREY, 0.8);
        char lab[160];
        snprintf(lab, sizeof lab, "%s (%d)",
                 k < NCLASSES ? classes[k].label : "run stopped (lift-off)", (int)np);
        if (np)
            plot_tiles(pp, px, py, np, dx, dy, &s, k == NCLASSES - 1 ? PLOT_HATCH_CROSS : 0, lab);
    }
    plot_legend(pp, PLOT_LEGEND_OUTSIDE);
    char xl[96], yl[96], cap[512], cap2[700];
    fig_param_axis(q->x.param, xl, sizeof xl);
    fig_param_axis(q->y.param, yl, sizeof yl);
    plot_labels(pp, xl, yl);
    plot_title(pp, "largest Lyapunov exponent of the reduced state (θ, θ′, X′), per unit τ");
    fig_caption(&q->r.p, &q->r.rc, q->x.param, q->y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2, "%s, then %d periods of Benettin's method; grid %d x %d", cap,
             q->r.rc.periods, mr.nx, mr.ny);
    plot_caption(f, cap2);
    double all = (double)n / 100.0;
    snprintf(out->note, sizeof out->note,
             "figure %s: %d chaotic, %d near zero, %d + %d periodic, %d stopped (of %zu): "
             "%.1f%% periodic, %.1f%% near zero, %.1f%% chaotic, %.1f%% lift off",
             q->kind, counts[3], counts[2], counts[1], counts[0], counts[4], n,
             (counts[0] + counts[1]) / all, counts[2] / all, counts[3] / all, counts[4] / all);
    free(px);
    free(py);
    map_result_free(&mr);
    return fig_add_plot(out, f);
}
