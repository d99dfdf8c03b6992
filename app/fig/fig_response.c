/*
 * The response figure: harmonic balance of the cubic stuck-pendulum equation (docs/MODEL.md 4)
 * against the full model's simulated amplitudes over a sweep of omega or rho. For rho < 1 the
 * upright theta = 0 is unstable and the pendulum swings in one of two wells, so the balance is
 * taken where the motion is, like with like: theta = c + A cos(omega tau + phi) with the offset
 * c of the well,
 *
 *   constant:  (rho - 1) c + c^3/6 + c A^2/4 = 0  ->  c^2 = 6 (1 - rho) - 3 A^2 / 2
 *   harmonic:  [(K - omega^2) A]^2 + (nu omega A)^2 = h^2,  K = 2 (1 - rho) - 5 A^2 / 8,
 *
 * while c^2 > 0, that is A < 2 sqrt(1 - rho); at that amplitude it joins the balance about
 * theta = 0 (c = 0, K = rho - 1 + A^2 / 8, the motion across both wells), which is the only one
 * for rho >= 1 (core/analytic.c solves both). Each family is drawn parametrised by A, stable and
 * unstable (the middle of three amplitudes) apart; the linear amplitude is taken about the well
 * too; simulated points are filled when the motion stays in one well and open when it crosses
 * theta = 0.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "analytic.h"
#include "status.h"

/* The curve of one family as points (x(A), A) for A up to Atop, both roots of x, split into
 * stable (ys) and unstable (yu) in one polyline (one root ascending in A, the other back). */
typedef struct hb_curve {
    double *x, *ys, *yu;
    size_t n;
} hb_curve;

/* x(A) of family fam on side (0 or 1): the omega or rho at which A is an amplitude, NaN where
 * there is none. */
static double hb_x(int fam, int isom, const capsule_params *p, int side, double A)
{
    return isom ? analytic_hb_omega(fam, p->rho, p->nu_p, p->h, A, side)
                : analytic_hb_rho(fam, p->nu_p, p->h, p->omega, A, side);
}

static int hb_curve_of(int fam, int isom, const capsule_params *p, double Atop, hb_curve *c)
{
    enum { NA = 3000 };
    c->x = malloc(2 * NA * sizeof *c->x);
    c->ys = malloc(2 * NA * sizeof *c->ys);
    c->yu = malloc(2 * NA * sizeof *c->yu);
    c->n = 0;
    if (!c->x || !c->ys || !c->yu)
        return -1;
    /* side 0 with A ascending, then side 1 with A descending, joined at the tip where the two
     * meet (the invalid amplitudes at the junction left out) */
    int last[2] = {-1, -1};
    for (int side = 0; side < 2; side++)
        for (int i = 0; i < NA; i++)
            if (!isnan(hb_x(fam, isom, p, side, Atop * (i + 1) / NA)))
                last[side] = i;
    int prev = -1;
    for (int side = 0; side < 2; side++)
        for (int j = 0; j <= last[side]; j++) {
            int i = side ? last[side] - j : j;
            double A = Atop * (i + 1) / NA, x = hb_x(fam, isom, p, side, A);
            size_t k = c->n++;
            c->x[k] = x;
            c->ys[k] = c->yu[k] = NAN;
            if (isnan(x)) {
                prev = -1;
                continue;
            }
            double r[3];
            int nr = isom ? analytic_hb_branch(fam, p->rho, p->nu_p, p->h, x, r)
                          : analytic_hb_branch(fam, x, p->nu_p, p->h, p->omega, r);
            int unst =
                nr == 3 && fabs(A - r[1]) < fabs(A - r[0]) && fabs(A - r[1]) < fabs(A - r[2]);
            (unst ? c->yu : c->ys)[k] = A;
            if (prev >= 0 && prev != unst) /* join the two pieces */
                (unst ? c->ys : c->yu)[k] = A;
            prev = unst;
        }
    return 0;
}

static void hb_curve_free(hb_curve *c)
{
    free(c->x);
    free(c->ys);
    free(c->yu);
}

/* The linear amplitude about the well (rho < 1) or about theta = 0. */
static double linear_amplitude(double rho, double nu, double h, double om)
{
    return analytic_hb_linear(rho < 1 ? ANALYTIC_HB_WELL : ANALYTIC_HB_ZERO, rho, nu, h, om);
}

/* Harmonic-balance amplitude against omega or rho, both families, with simulated amplitudes
 * ((theta_max - theta_min)/2 from the sweep) on top. */
int fig_response(fig_request *q, fig_result *out)
{
    int kom = params_find("omega"), kro = params_find("rho");
    if (q->r.sw.param != kom && q->r.sw.param != kro)
        return fig_fail(out, FIG_EUSAGE, "figure response: --param must be omega or rho");
    int isom = q->r.sw.param == kom;
    int st = fig_sweep(q, out);
    if (st)
        return st;
    const sweep_result *res = &out->sweep;
    plot_figure *f = fig_plot_new(q, 1, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *pp = plot_get_panel(f, 0);
    const capsule_params *p = &q->r.p;
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    double amax_sim = 0;
    for (size_t i = 0; i < res->n; i++)
        if (res->pts[i].s.status == CAP_OK)
            amax_sim = fmax(amax_sim, 0.5 * (res->pts[i].s.theta_max - res->pts[i].s.theta_min));
    double Atop = fmax(0.5, 1.3 * amax_sim);
    /* the wells exist where rho < 1: for the omega sweep at this rho, for the rho sweep below 1 */
    int wells = isom ? p->rho < 1 : lo < 1, any_unstable = 0, *unstable = &any_unstable,
        any_cross = 0, any_filled = 0;
    /* the well's family first (where there are wells), then the one about theta = 0 */
    static const int fams[2] = {ANALYTIC_HB_WELL, ANALYTIC_HB_ZERO};
    static const char *lab[2] = {"harmonic balance in one well",
                                 "harmonic balance about θ = 0, across the wells"};
    for (int k = wells ? 0 : 1; k < 2; k++) {
        int fam = fams[k];
        hb_curve c;
        if (hb_curve_of(fam, isom, p, Atop, &c)) {
            hb_curve_free(&c);
            plot_free(f);
            return fig_fail(out, FIG_EFAIL, "figure: out of memory");
        }
        unsigned col = fam == ANALYTIC_HB_WELL ? PLOT_BLUE : (wells ? PLOT_PURPLE : PLOT_BLUE);
        plot_style stb = plot_style_line(col, 2.6), uns = plot_style_line(col, 2.0);
        uns.dash = PLOT_DASHED;
        int any_s = 0;
        for (size_t i = 0; i < c.n; i++) {
            any_s |= !isnan(c.ys[i]);
            *unstable |= !isnan(c.yu[i]);
        }
        plot_line(pp, c.x, c.ys, c.n, &stb, any_s ? (wells ? lab[k] : "harmonic balance") : NULL);
        plot_line(pp, c.x, c.yu, c.n, &uns, NULL);
        hb_curve_free(&c);
    }
    /* the linear amplitude, about the well where there is one */
    enum { NL = 800 };
    double lx[NL], ly[NL];
    for (int i = 0; i < NL; i++) {
        lx[i] = lo + (hi - lo) * i / (NL - 1);
        ly[i] = isom ? linear_amplitude(p->rho, p->nu_p, p->h, lx[i])
                     : linear_amplitude(lx[i], p->nu_p, p->h, p->omega);
    }
    plot_style lin = plot_style_line(0x666666, 1.8);
    lin.dash = PLOT_DOTTED;
    plot_line(pp, lx, ly, NL, &lin, wells ? "linear, about the well (θ = 0 for ρ ≥ 1)" : "linear");
    for (int dir = 1; dir >= -1; dir -= 2)
        for (int cross = 0; cross < 2; cross++) {
            double *sx = malloc((res->n ? res->n : 1) * sizeof *sx);
            double *sy = malloc((res->n ? res->n : 1) * sizeof *sy);
            size_t ns = 0;
            for (size_t i = 0; sx && sy && i < res->n; i++) {
                const sweep_point *pt = &res->pts[i];
                int crosses = pt->s.theta_min < 0 && pt->s.theta_max > 0;
                if (pt->dir == dir && pt->s.status == CAP_OK && crosses == cross) {
                    sx[ns] = pt->value;
                    sy[ns++] = 0.5 * (pt->s.theta_max - pt->s.theta_min);
                }
            }
            if (ns) {
                plot_style ps = plot_style_points(dir > 0 ? PLOT_VERMILION : PLOT_GREEN, 8, 0.9);
                if (dir < 0)
                    ps.marker = PLOT_MARK_TRIANGLE;
                ps.open = cross;
                any_cross |= cross;
                any_filled |= !cross;
                char l[96];
                snprintf(l, sizeof l, "model, %s %s", dir > 0 ? "increasing" : "decreasing",
                         params_info((size_t)q->r.sw.param)->symbol);
                plot_points(pp, sx, sy, ns, &ps, cross ? NULL : l);
            }
            free(sx);
            free(sy);
        }
    if (any_cross && any_filled) /* what open and filled say, as legend entries alone */
        for (int open = 1; open >= 0; open--) {
            plot_style e = plot_style_points(0x555555, 8, 1.0);
            e.open = open;
            plot_points(pp, NULL, NULL, 0, &e,
                        open ? "open: the motion crosses θ = 0" : "filled: it does not");
        }
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(pp, xl, "amplitude of θ (rad)");
    double pad = 0.015 * (hi - lo); /* the end values' markers inside the frame */
    plot_xlim(pp, lo - pad, hi + pad);
    plot_ylim(pp, 0, Atop);
    plot_legend(pp, PLOT_LEGEND_AUTO);
    plot_title(pp, "the pendulum with the capsule held still (sin θ to third order) against the "
                   "full model");
    plot_letters(f, 0);
    char cap[512], cap2[900];
    fig_caption(&q->r.p, &q->r.rc, q->r.sw.param, -1, cap, sizeof cap);
    snprintf(
        cap2, sizeof cap2,
        "%s; harmonic balance of θ″ + (ρ−1)θ + θ^{3}/6 + νθ′ = h cos ωτ%s%s; model: (θ_{max} − "
        "θ_{min})/2%s",
        cap,
        wells ? " with θ = c + A cos(ωτ + φ) in one well (c^{2} = 6(1 − ρ) − 3A^{2}/2), c = 0 "
                "across both"
              : "",
        any_unstable ? " (dashed: unstable)" : "",
        any_cross ? ", open markers where the motion crosses θ = 0" : "");
    plot_caption(f, cap2);
    return fig_add_plot(out, f);
}
