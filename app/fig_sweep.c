/*
 * The sweep-based figure kinds, from one run per value of a parameter through capsule sweep's
 * engine (the command's hooks->sweep; the result is kept for --data): the bifurcation diagram
 * of the Poincare theta with the average progression under it (the paper's Figs. 3, 8), and
 * the harmonic-balance response of the cubic stuck-pendulum equation (MODEL.md 4, every
 * branch, stable and unstable) against the simulated amplitudes.
 */
#include "fig.h"

#include <math.h>
#include <stdlib.h>

#include "analytic.h"
#include "status.h"

/* Run the request's sweep into out->sweep; FIG_EFAIL with the reason when it fails. */
static int run_sweep(const fig_request *q, fig_result *out)
{
    int st = q->hooks->sweep(&q->r, &out->sweep);
    if (st != CAP_OK) {
        sweep_result_free(&out->sweep);
        return fig_fail(out, FIG_EFAIL, "figure %s: the sweep failed: %s", q->kind,
                        cap_status_str(st));
    }
    out->have_sweep = 1;
    return FIG_OK;
}

/* Poincare theta and average progression against the swept parameter (Figs. 3, 8). */
int fig_bifurcation(fig_request *q, fig_result *out)
{
    int st = run_sweep(q, out);
    if (st)
        return st;
    const sweep_result *res = &out->sweep;
    plot_figure *f = fig_plot_new(q, 2, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    size_t cap = 0;
    for (size_t i = 0; i < res->n; i++)
        cap += (size_t)res->pts[i].npoincare;
    double *bx = malloc((cap ? cap : 1) * sizeof *bx), *by = malloc((cap ? cap : 1) * sizeof *by);
    double *vx = malloc((res->n ? res->n : 1) * sizeof *vx);
    double *vy = malloc((res->n ? res->n : 1) * sizeof *vy);
    double fx[4096], fy[4096];
    size_t nf = 0;
    int both = q->r.sw.direction == SWEEP_BOTH;
    if (bx && by && vx && vy) {
        for (int dir = 1; dir >= -1; dir -= 2) {
            size_t nb = 0, nv = 0;
            for (size_t i = 0; i < res->n; i++) {
                const sweep_point *pt = &res->pts[i];
                if (pt->dir != dir)
                    continue;
                if (pt->status != CAP_OK) {
                    if (nf < 4096) {
                        fx[nf] = pt->value;
                        fy[nf++] = 0;
                    }
                    vx[nv] = pt->value;
                    vy[nv++] = NAN;
                    continue;
                }
                for (int k = 0; k < pt->npoincare; k++) {
                    bx[nb] = pt->value;
                    by[nb++] = pt->theta_poincare[k];
                }
                vx[nv] = pt->value;
                vy[nv++] = pt->avg_progression;
            }
            if (!nv)
                continue;
            plot_style ps = plot_style_points(dir > 0 ? 0x202020 : PLOT_VERMILION, 6, 0.45);
            if (dir < 0) {
                ps.marker = PLOT_MARK_SQUARE;
                ps.size = 4;
            }
            plot_points(a, bx, by, nb, &ps,
                        both ? (dir > 0 ? "increasing sweep" : "decreasing sweep") : NULL);
            plot_style ls = plot_style_series(dir > 0 ? 0 : 1);
            ls.width = 2.2;
            ls.size = 7;
            if (nv > 60)
                ls.marker = PLOT_MARK_NONE;
            plot_line(b, vx, vy, nv, &ls,
                      both ? (dir > 0 ? "increasing sweep" : "decreasing sweep") : NULL);
        }
        if (nf) {
            plot_style fs = plot_style_points(PLOT_PURPLE, 10, 1.0);
            fs.marker = PLOT_MARK_CROSS;
            plot_points(b, fx, fy, nf, &fs, "run stopped (see capsule sweep)");
        }
    }
    free(bx);
    free(by);
    free(vx);
    free(vy);
    plot_style z = plot_style_line(PLOT_GREY, 1.2);
    z.dash = PLOT_DASHED;
    plot_hline(b, 0, &z, NULL);
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(a, xl, "Poincaré θ (rad)");
    plot_labels(b, xl, "progression (l per period)");
    plot_title(a, "angular displacement at τ = nT");
    plot_title(b, "average capsule progression per period");
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    if (hi > lo) {
        plot_xlim(a, lo, hi);
        plot_xlim(b, lo, hi);
    }
    fig_set_caption(q, f, q->r.sw.param);
    return fig_add_plot(out, f);
}

/* Harmonic-balance amplitude against omega or rho, every branch, with simulated amplitudes
 * ((theta_max - theta_min)/2 from the sweep) on top. */
int fig_response(fig_request *q, fig_result *out)
{
    int kom = params_find("omega"), kro = params_find("rho");
    if (q->r.sw.param != kom && q->r.sw.param != kro)
        return fig_fail(out, FIG_EUSAGE, "figure response: --param must be omega or rho");
    int isom = q->r.sw.param == kom;
    int st = run_sweep(q, out);
    if (st)
        return st;
    const sweep_result *res = &out->sweep;
    plot_figure *f = fig_plot_new(q, 1, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *pp = plot_get_panel(f, 0);
    const capsule_params *p = &q->r.p;
    double nu = p->nu_p, h = p->h;
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    /* the curve parametrised by the amplitude A: two sides, each split stable/unstable */
    enum { NA = 3000 };
    static double cx[2][NA], cs[2][NA], cu[2][NA];
    double amax_sim = 0;
    for (size_t i = 0; i < res->n; i++)
        if (res->pts[i].status == CAP_OK)
            amax_sim = fmax(amax_sim, 0.5 * (res->pts[i].theta_max - res->pts[i].theta_min));
    double Atop = fmax(1.5, 1.3 * amax_sim);
    for (int side = 0; side < 2; side++) {
        int prev_unst = -1;
        for (int i = 0; i < NA; i++) {
            double A = Atop * (i + 1) / NA, x = NAN;
            if (isom) {
                double c = (p->rho - 1) * A + A * A * A / 8;
                double B = nu * nu * A * A - 2 * c * A, C = c * c - h * h;
                double disc = B * B - 4 * A * A * C;
                if (disc >= 0) {
                    double s = (-B + (side ? 1 : -1) * sqrt(disc)) / (2 * A * A);
                    if (s > 0)
                        x = sqrt(s);
                }
            } else {
                double om = p->omega, w = h * h - nu * nu * om * om * A * A;
                if (w >= 0)
                    x = 1 + om * om - A * A / 8 + (side ? 1 : -1) * sqrt(w) / A;
                if (!(x > 0))
                    x = NAN;
            }
            cx[side][i] = x;
            cs[side][i] = cu[side][i] = NAN;
            if (isnan(x))
                continue;
            double r[3];
            int nr = isom ? analytic_hb_amplitudes(p->rho, nu, h, x, r)
                          : analytic_hb_amplitudes(x, nu, h, p->omega, r);
            int unst =
                nr == 3 && fabs(A - r[1]) < fabs(A - r[0]) && fabs(A - r[1]) < fabs(A - r[2]);
            (unst ? cu : cs)[side][i] = A;
            if (prev_unst >= 0 && prev_unst != unst) /* join the two pieces */
                (unst ? cs : cu)[side][i] = A;
            prev_unst = unst;
        }
    }
    /* one polyline: side 0 with A ascending, then side 1 with A descending, joined at the
     * tip where the two sides meet (invalid points at the junction dropped) */
    static double jx[2 * NA], js[2 * NA], ju[2 * NA];
    size_t nj = 0;
    int last0 = NA - 1, first1 = NA - 1;
    while (last0 >= 0 && isnan(cx[0][last0]))
        last0--;
    while (first1 >= 0 && isnan(cx[1][first1]))
        first1--;
    for (int i = 0; i <= last0; i++, nj++) {
        jx[nj] = cx[0][i];
        js[nj] = cs[0][i];
        ju[nj] = cu[0][i];
    }
    for (int i = first1; i >= 0; i--, nj++) {
        jx[nj] = cx[1][i];
        js[nj] = cs[1][i];
        ju[nj] = cu[1][i];
    }
    plot_style stb = plot_style_line(PLOT_BLUE, 2.6), uns = plot_style_line(PLOT_BLUE, 2.0);
    uns.dash = PLOT_DASHED;
    plot_line(pp, jx, js, nj, &stb, "harmonic balance, stable");
    int any_unstable = 0;
    for (size_t i = 0; i < nj; i++)
        any_unstable |= !isnan(ju[i]);
    plot_line(pp, jx, ju, nj, &uns, any_unstable ? "harmonic balance, unstable" : NULL);
    /* linear stuck amplitude (MODEL.md 3) */
    enum { NL = 800 };
    double lx[NL], ly[NL];
    for (int i = 0; i < NL; i++) {
        lx[i] = lo + (hi - lo) * i / (NL - 1);
        ly[i] = isom ? analytic_linear_amplitude(p->rho, nu, h, lx[i])
                     : analytic_linear_amplitude(lx[i], nu, h, p->omega);
    }
    plot_style lin = plot_style_line(0x666666, 1.8);
    lin.dash = PLOT_DOTTED;
    plot_line(pp, lx, ly, NL, &lin, "linear, h/√((ρ−1−ω^{2})^{2} + (νω)^{2})");
    for (int dir = 1; dir >= -1; dir -= 2) {
        double *sx = malloc((res->n ? res->n : 1) * sizeof *sx);
        double *sy = malloc((res->n ? res->n : 1) * sizeof *sy);
        size_t ns = 0;
        if (sx && sy)
            for (size_t i = 0; i < res->n; i++)
                if (res->pts[i].dir == dir && res->pts[i].status == CAP_OK) {
                    sx[ns] = res->pts[i].value;
                    sy[ns++] = 0.5 * (res->pts[i].theta_max - res->pts[i].theta_min);
                }
        if (ns) {
            plot_style ps = plot_style_points(dir > 0 ? PLOT_VERMILION : PLOT_GREEN, 10, 0.9);
            if (dir < 0) {
                ps.marker = PLOT_MARK_TRIANGLE;
                ps.open = 1;
            }
            plot_points(pp, sx, sy, ns, &ps,
                        dir > 0 ? "simulated, (θ_{max} − θ_{min})/2, increasing"
                                : "simulated, decreasing");
        }
        free(sx);
        free(sy);
    }
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(pp, xl, "amplitude of θ (rad)");
    plot_xlim(pp, lo, hi);
    plot_ylim(pp, 0, Atop);
    plot_title(pp, "θ″ + (ρ−1)θ + θ^{3}/6 + νθ′ = h cos ωτ against the full model");
    plot_letters(f, 0);
    fig_set_caption(q, f, q->r.sw.param);
    return fig_add_plot(out, f);
}
