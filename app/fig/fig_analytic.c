/*
 * The analytic figure kinds, from the stuck pendulum's closed forms (core/analytic.c, paper
 * Sect. 3): its potential well U(theta) with the exact equilibria and the Eq. 32
 * approximation (Fig. 12), and its phase portraits as level curves of the energy with the
 * separatrix (Fig. 13), for rho > 1, = 1 and < 1 or the rho values of --values.
 */
#include "fig.h"
#include "fig_panel.h"

#include <math.h>
#include <string.h>

#include "analytic.h"

/* Was parameter name (or one that sets it: k for rho) given with --set? The last such value
 * is in q->r.p. */
static int set_given(const fig_request *q, const char *name, const char *alias)
{
    for (int i = 0; i < q->r.nsets; i++) {
        const char *a = q->r.sets[i];
        size_t n = strlen(name), m = alias ? strlen(alias) : 0;
        if ((!strncmp(a, name, n) && a[n] == '=') ||
            (alias && !strncmp(a, alias, m) && a[m] == '='))
            return 1;
    }
    return 0;
}

/* The --set assignments that do not change the stuck pendulum's portrait (anything but rho
 * and what sets it), for a note; "" when none. */
static void unused_sets(const fig_request *q, char *buf, size_t len)
{
    static const char *const used[] = {"rho=", "k=", "m=", "l=", "g="};
    buf[0] = 0;
    for (int i = 0; i < q->r.nsets; i++) {
        int u = 0;
        for (size_t k = 0; k < sizeof used / sizeof used[0]; k++)
            u |= !strncmp(q->r.sets[i], used[k], strlen(used[k]));
        if (!u && strlen(buf) + strlen(q->r.sets[i]) + 3 < len) {
            strcat(buf, buf[0] ? ", " : "");
            strcat(buf, q->r.sets[i]);
        }
    }
}

/* The rho values of the figure: --values (of rho, > 0), else the rho of --set rho=... (or
 * k=...), else the ndef defaults; the count, or -1 with the message set. Notes what --set
 * gave that the figure does not use. */
static int rho_values(const fig_request *q, const double *def, int ndef, double *v, fig_result *out)
{
    char unused[300];
    unused_sets(q, unused, sizeof unused);
    int given = set_given(q, "rho", "k");
    if (unused[0])
        snprintf(out->note, sizeof out->note,
                 "figure %s: the unforced, undamped stuck pendulum depends on rho only; --set %s "
                 "does not change it",
                 q->kind, unused);
    if (q->nvalues) {
        if (params_find("rho") != q->r.sw.param && q->r.have_sweep_param) {
            fig_fail(out, FIG_EUSAGE, "figure %s: the values are of rho (--param rho)", q->kind);
            return -1;
        }
        for (int i = 0; i < q->nvalues; i++) {
            if (!(q->values[i] > 0)) {
                fig_fail(out, FIG_EUSAGE, "figure %s: rho must be > 0, not %g", q->kind,
                         q->values[i]);
                return -1;
            }
            v[i] = q->values[i];
        }
        if (given)
            snprintf(out->note, sizeof out->note,
                     "figure %s: --values gives the rho values; "
                     "--set rho (or k) is not used",
                     q->kind);
        return q->nvalues;
    }
    if (given) {
        v[0] = q->r.p.rho;
        return 1;
    }
    memcpy(v, def, (size_t)ndef * sizeof *v);
    return ndef;
}

/* The outer equilibrium theta* > 0 of rho (the root of sin theta = rho theta), 0 for rho >= 1. */
static double outer_equilibrium(double rho)
{
    double e[3], m = 0;
    int n = analytic_equilibria(rho, e);
    for (int k = 0; k < n; k++)
        m = fmax(m, fabs(e[k]));
    return m;
}

/* The potential well U(theta) for rho > 1, = 1, < 1, equilibria exact and Eq. 32 (Fig. 12). */
int fig_well(fig_request *q, fig_result *out)
{
    double def[3] = {1.5, 1.0, 0.5}, rho[FIG_MAX_VALUES];
    int nr = rho_values(q, def, 3, rho, out);
    if (nr < 0)
        return FIG_EUSAGE;
    plot_figure *f = fig_plot_new(q, 1, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *pp = plot_get_panel(f, 0);
    enum { N = 601 };
    double th[N], U[N], Ut[N], umin = 0, umax = 0;
    /* the range: the wells and their walls (1.8 theta* for rho < 1), at least pi when a value
     * has no well or there are several values */
    double lim = 0;
    int nowell = 0;
    for (int v = 0; v < nr; v++) {
        double e = outer_equilibrium(rho[v]);
        lim = fmax(lim, 1.8 * e);
        nowell |= e == 0;
    }
    if (nowell || nr > 1)
        lim = fmax(lim, M_PI);
    lim = fmax(lim, 0.5);
    static const unsigned col[] = {PLOT_VERMILION, PLOT_BLUE, PLOT_GREEN, PLOT_PURPLE,
                                   PLOT_ORANGE,    PLOT_SKY,  PLOT_BLACK, PLOT_GREY};
    static const int dash[] = {PLOT_SOLID, PLOT_DASHED, PLOT_DOTTED, PLOT_DASHDOT};
    double ex[3 * FIG_MAX_VALUES], ey[3 * FIG_MAX_VALUES], ax[3 * FIG_MAX_VALUES],
        ay[3 * FIG_MAX_VALUES];
    size_t ne = 0, na = 0;
    for (int v = 0; v < nr; v++) {
        for (int i = 0; i < N; i++) {
            th[i] = -lim + 2 * lim * i / (N - 1);
            U[i] = analytic_potential(rho[v], th[i]);
            Ut[i] = analytic_potential_taylor(rho[v], th[i]);
            umin = fmin(umin, U[i]);
            umax = fmax(umax, U[i]);
        }
        char lab[64];
        snprintf(lab, sizeof lab, "ρ = %g%s", rho[v],
                 rho[v] > 1   ? " (k > mgl)"
                 : rho[v] < 1 ? " (k < mgl)"
                              : " (k = mgl)");
        plot_style st = plot_style_line(col[v % 8], 2.8);
        st.dash = dash[v % 4];
        plot_line(pp, th, U, N, &st, lab);
        plot_style tt = plot_style_line(col[v % 8], 1.3);
        tt.alpha = 0.55;
        plot_line(pp, th, Ut, N, &tt, NULL);
        double e[3];
        int n = analytic_equilibria(rho[v], e);
        for (int k = 0; k < n; k++) {
            ex[ne] = e[k];
            ey[ne++] = analytic_potential(rho[v], e[k]);
        }
        n = analytic_equilibria_approx(rho[v], e);
        for (int k = 0; k < n; k++)
            if (e[k] != 0) {
                ax[na] = e[k];
                ay[na++] = analytic_potential(rho[v], e[k]);
            }
    }
    plot_style tg = plot_style_line(PLOT_GREY, 1.3);
    plot_line(pp, th, Ut, 0, &tg, "thin: Taylor form, Eq. 27");
    plot_style pe = plot_style_points(PLOT_BLACK, 12, 1.0);
    plot_points(pp, ex, ey, ne, &pe, "equilibria, sin θ = ρθ");
    plot_style pa = plot_style_points(PLOT_BLACK, 14, 1.0);
    pa.marker = PLOT_MARK_DIAMOND;
    pa.open = 1;
    plot_points(pp, ax, ay, na, &pa, "±√(6(1 − ρ)), Eq. 32");
    plot_labels(pp, FIG_LABEL_THETA, "U (units of m g l)");
    /* up to four well depths above zero (1.6 without a well), never above the curves */
    double top = umin < 0 ? fmax(4 * -umin, nr > 1 ? 1.6 : 0) : 1.6;
    top = fmin(top, umax);
    double span = top - umin;
    plot_xlim(pp, -lim, lim);
    plot_ylim(pp, umin - 0.08 * span, top + 0.04 * span);
    plot_legend(pp, PLOT_LEGEND_AUTO);
    plot_title(pp, "stuck pendulum: U = ½ρθ^{2} + cos θ − 1");
    plot_letters(f, 0);
    return fig_add_plot(out, f);
}

/* Closed level curves E = theta'^2/2 + U(theta) of the unforced, undamped stuck pendulum. */
static void level_curve(plot_panel *pp, double rho, double E, double lim, const plot_style *st,
                        const char *label)
{
    enum { G = 4001, M = 400 };
    double a = -1.4 * lim, b = 1.4 * lim;
    double prev = analytic_potential(rho, a) - E;
    double lo = a;
    int inside = prev <= 0;
    for (int i = 1; i < G; i++) {
        double x = a + (b - a) * i / (G - 1);
        double fx = analytic_potential(rho, x) - E;
        int in = fx <= 0;
        if (in != inside || i == G - 1) {
            /* a root between the previous grid point and x */
            double l = a + (b - a) * (i - 1) / (G - 1), r = x;
            if (in != inside)
                for (int k = 0; k < 60; k++) {
                    double m = 0.5 * (l + r);
                    if ((analytic_potential(rho, m) - E <= 0) == inside)
                        l = m;
                    else
                        r = m;
                }
            double root = in != inside ? 0.5 * (l + r) : x;
            if (inside) {
                /* an interval [lo, root] where the orbit lives: upper then lower branch */
                double xs[2 * M + 1], ys[2 * M + 1];
                for (int k = 0; k <= 2 * M; k++) {
                    double s = M_PI * k / M;
                    double th = 0.5 * (lo + root) - 0.5 * (root - lo) * cos(s);
                    double w = 2 * (E - analytic_potential(rho, th));
                    xs[k] = th;
                    ys[k] = (k <= M ? 1 : -1) * sqrt(w > 0 ? w : 0);
                }
                plot_line(pp, xs, ys, 2 * M + 1, st, label);
                label = NULL;
            }
            lo = root;
            inside = in;
        }
        prev = fx;
    }
    (void)prev;
}

/* Phase portraits of the stuck pendulum for rho > 1, < 1, = 1 (Fig. 13). */
int fig_portrait(fig_request *q, fig_result *out)
{
    double def[3] = {1.5, 0.5, 1.0}, rho[FIG_MAX_VALUES];
    int nr = rho_values(q, def, 3, rho, out);
    if (nr < 0)
        return FIG_EUSAGE;
    plot_figure *f = fig_plot_new(q, 1, nr);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    for (int v = 0; v < nr; v++) {
        plot_panel *pp = plot_get_panel(f, v);
        /* the wells and the separatrix around them for rho < 1, else 3 rad */
        double eq = outer_equilibrium(rho[v]);
        double lim = eq > 0 ? fmax(1.2, 1.75 * eq) : 3.0;
        double e[3];
        int n = analytic_equilibria(rho[v], e);
        double emin = 0;
        for (int k = 0; k < n; k++)
            emin = fmin(emin, analytic_potential(rho[v], e[k]));
        double emax = analytic_potential(rho[v], 0.97 * lim);
        plot_style st = plot_style_line(PLOT_BLUE, 1.6);
        int first = 1;
        for (int k = 1; k <= 9; k++) {
            double E = emin + (emax - emin) * k / 9.0;
            if (n == 3 && fabs(E) < 0.02 * (emax - emin))
                continue;
            level_curve(pp, rho[v], E, lim, &st, first ? "orbits, E = const" : NULL);
            first = 0;
        }
        if (n == 3) {
            for (int k = 1; k <= 3; k++) /* orbits inside each well */
                level_curve(pp, rho[v], emin * (1 - k / 4.0), lim, &st, NULL);
            plot_style sx = plot_style_line(PLOT_VERMILION, 2.6);
            sx.dash = PLOT_DASHED;
            level_curve(pp, rho[v], 0.0, lim, &sx, "separatrix");
        }
        double sx_[3], sy_[3], ux[3], uy[3];
        size_t ns = 0, nu = 0;
        for (int k = 0; k < n; k++) {
            /* stable where U'' = rho - cos theta > 0 */
            if (rho[v] - cos(e[k]) > 0 || (n == 1 && rho[v] >= 1)) {
                sx_[ns] = e[k];
                sy_[ns++] = 0;
            } else {
                ux[nu] = e[k];
                uy[nu++] = 0;
            }
        }
        plot_style ps = plot_style_points(PLOT_BLACK, 13, 1.0);
        plot_points(pp, sx_, sy_, ns, &ps, "stable equilibrium");
        ps.open = 1;
        plot_points(pp, ux, uy, nu, &ps, nu ? "unstable equilibrium" : NULL);
        char t[64];
        snprintf(t, sizeof t, "ρ = %g%s", rho[v], rho[v] > 1 ? " > 1" : rho[v] < 1 ? " < 1" : "");
        plot_title(pp, t);
        plot_labels(pp, FIG_LABEL_THETA, FIG_LABEL_DTHETA);
        plot_xlim(pp, -lim, lim);
        double ym = sqrt(2 * (emax - emin)) * 1.08;
        plot_ylim(pp, -ym, ym);
        plot_legend(pp, PLOT_LEGEND_NONE);
    }
    plot_caption(f, "unforced, undamped stuck pendulum θ″ = sin θ − ρθ (Eq. 20, h = ν = 0): "
                    "orbits E = ½θ′^{2} + U(θ) = const (blue), separatrix (dashed), "
                    "stable ● and unstable ○ equilibria");
    return fig_add_plot(out, f);
}
