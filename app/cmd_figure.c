/*
 * capsule figure KIND: the program's figures, each matching one of the paper's (Liu, Yu & Cang
 * 2018), drawn with render/plot. A table maps each kind to its builder, its default run length
 * and whether it sweeps. The builders run the core (analysis_run, sweep_run through capsule
 * sweep's own engine, the analytic companions), put the data into plot panels and save the
 * image atomically; the output name is checked (format, writable directory) before any work.
 */
#include "cli.h"
#include "commands.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analytic.h"
#include "fig3d.h"
#include "fileio.h"
#include "gl3d.h"
#include "model.h"
#include "plot.h"
#include "status.h"

#define MAX_VALUES 8

typedef struct fig {
    cli_run r;
    const char *kind, *out, *data;
    int w, h, size_given;
    double values[MAX_VALUES];
    int nvalues;
    /* 3D kinds */
    double az, el, tau;
    int az_given, el_given, tau_given, frames;
    const char *xspec, *yspec;
} fig;

typedef int (*fig_fn)(fig *g, plot_figure **out);

typedef struct kind_info {
    const char *name;
    fig_fn fn;
    int transient, periods; /* defaults (a preset or the command line wins) */
    int sweeps;             /* takes the sweep options of capsule sweep */
    const char *help;
} kind_info;

/* ---- labels ---- */

static const char *param_axis(int k)
{
    const param_info *e = params_info((size_t)k);
    static const struct {
        const char *name, *label;
    } t[] = {{"rho", "ρ = k/(m g l)"},
             {"nu", "ν = c/(m l^{2} ω_{n})"},
             {"nu_p", "ν_{+} = c_{+}/(m l^{2} ω_{n})"},
             {"nu_m", "ν_{−} = c_{−}/(m l^{2} ω_{n})"},
             {"h", "h = A/(m g l)"},
             {"omega", "ω = Ω/ω_{n}"},
             {"lambda", "λ = M/m"},
             {"mu", "μ"}};
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        if (!strcmp(e->name, t[i].name))
            return t[i].label;
    return NULL;
}

static void param_axis_text(int k, char *buf, size_t len)
{
    const char *l = param_axis(k);
    const param_info *e = params_info((size_t)k);
    if (l)
        snprintf(buf, len, "%s", l);
    else if (strcmp(e->unit, "-"))
        snprintf(buf, len, "%s (%s)", e->symbol, e->unit);
    else
        snprintf(buf, len, "%s", e->symbol);
}

#define L_TAU    "τ = ω_{n} t"
#define L_THETA  "θ (rad)"
#define L_DTHETA "θ′ (rad per unit τ)"
#define L_X      "X = x/l"
#define L_DX     "X′ = dX/dτ"

/* The caption line: every parameter but skip and skip2 (the ones a figure varies; -1: none). */
static void figure_caption2(const capsule_params *p, const run_config *rc, int skip, int skip2,
                            char *buf, size_t len)
{
    char nu[64], mu[64];
    if (p->nu_p == p->nu_m)
        snprintf(nu, sizeof nu, "ν = %g", p->nu_p);
    else
        snprintf(nu, sizeof nu, "ν_{+} = %g, ν_{−} = %g", p->nu_p, p->nu_m);
    if (p->mu_p == p->mu_m)
        snprintf(mu, sizeof mu, "μ = %g", p->mu_p);
    else
        snprintf(mu, sizeof mu, "μ_{+} = %g, μ_{−} = %g", p->mu_p, p->mu_m);
    int ki = params_find("rho"), kn = params_find("nu"), kh = params_find("h"),
        ko = params_find("omega");
    char rho[32] = "", h[32] = "", om[32] = "";
    if (skip != ki && skip2 != ki)
        snprintf(rho, sizeof rho, "ρ = %g, ", p->rho);
    if (skip == kn || skip == params_find("nu_p") || skip == params_find("nu_m") || skip2 == kn ||
        skip2 == params_find("nu_p") || skip2 == params_find("nu_m"))
        nu[0] = 0;
    if (skip != kh && skip2 != kh)
        snprintf(h, sizeof h, "h = %g, ", p->h);
    if (skip != ko && skip2 != ko)
        snprintf(om, sizeof om, "ω = %g, ", p->omega);
    snprintf(
        buf, len,
        "λ = %.4g, %s%s%s%s%s%s; (θ, θ′, X, X′)(0) = (%.4g, %g, %g, %g); %s%s, tol %g; %d + %d "
        "periods",
        p->lambda, rho, nu[0] ? nu : "", nu[0] ? ", " : "", h, om, mu, p->theta0, p->dtheta0, p->X0,
        p->dX0, rc->opt.method ? rc->opt.method->name : "dopri5",
        p->friction == FRICTION_SIGN ? " (Sign mode)" : "", rc->opt.tol, rc->transient,
        rc->periods);
}

static void figure_caption(const capsule_params *p, const run_config *rc, int skip, char *buf,
                           size_t len)
{
    figure_caption2(p, rc, skip, -1, buf, len);
}

static void set_caption(fig *g, plot_figure *f, int skip)
{
    char c[512];
    figure_caption(&g->r.p, &g->r.rc, skip, c, sizeof c);
    plot_caption(f, c);
}

/* %.Ng with a true minus sign, and 0 for values below 1e-9 in size. */
static const char *num(char *buf, size_t len, double v, int digits)
{
    char t[64];
    if (fabs(v) < 1e-9)
        v = 0;
    snprintf(t, sizeof t, "%.*g", digits, v);
    if (t[0] == '-')
        snprintf(buf, len, "\xe2\x88\x92%.60s", t + 1);
    else
        snprintf(buf, len, "%.63s", t);
    return buf;
}

/* ---- runs ---- */

static int run_one(fig *g, const capsule_params *p, int record_transient, steady_summary *s,
                   trajectory *t)
{
    run_config rc = g->r.rc;
    rc.record_transient = record_transient;
    if (rc.samples <= 0)
        rc.samples = 100;
    traj_init(t);
    int st = analysis_run(p, &rc, NULL, s, t);
    if (st != CAP_OK)
        cli_error("figure %s: the run stopped at tau = %.6g: %s", g->kind, s->status_tau,
                  cap_status_str(st));
    return st;
}

static int value_param(fig *g, int i, capsule_params *q)
{
    *q = g->r.p;
    if (params_set(q, g->r.sw.param, g->values[i]) != CAP_OK) {
        cli_error("figure %s: %s = %g is out of range", g->kind,
                  params_info((size_t)g->r.sw.param)->name, g->values[i]);
        return -1;
    }
    return 0;
}

static void value_label(fig *g, int i, char *buf, size_t len)
{
    char v[64];
    snprintf(buf, len, "%s = %s", params_info((size_t)g->r.sw.param)->symbol,
             num(v, sizeof v, g->values[i], 6));
}

/* Stick intervals of a trajectory (phase 0 in exact mode) as bands, times shifted by -t0. */
static void stick_bands(plot_panel *pp, const trajectory *t, const capsule_params *p, double t0,
                        double ta, double tb)
{
    if (p->friction != FRICTION_EXACT || t->n == 0)
        return;
    int cur = t->s[0].phase;
    double start = t->s[0].tau, end = t->s[t->n - 1].tau;
    for (size_t k = 0; k <= t->nev; k++) {
        double tau = k < t->nev ? t->ev_tau[k] : end;
        if (k < t->nev && tau <= start)
            continue;
        if (tau > end)
            tau = end;
        if (cur == PHASE_STICK) {
            double a = fmax(start, ta), b = fmin(tau, tb);
            if (b > a)
                plot_band(pp, a - t0, b - t0, PLOT_AMBER, 0.55, "stuck");
        }
        if (k < t->nev)
            cur = t->ev_phase[k];
        start = tau;
        if (tau >= end)
            break;
    }
}

static int column(const trajectory *t, int what, double **out)
{
    double *v = malloc((t->n ? t->n : 1) * sizeof *v);
    if (!v)
        return -1;
    for (size_t i = 0; i < t->n; i++)
        v[i] = what < 0 ? t->s[i].tau : t->s[i].y[what];
    *out = v;
    return 0;
}

/* ---- kinds ---- */

/* Time histories of theta and X (Fig. 2a, c). */
static int fig_time(fig *g, plot_figure **out)
{
    steady_summary s;
    trajectory t;
    int st = run_one(g, &g->r.p, 1, &s, &t);
    if (st) {
        summary_free(&s);
        traj_free(&t);
        return EXIT_FAIL;
    }
    plot_figure *f = plot_new(g->w, g->h, 2, 1);
    double *tau = NULL, *th = NULL, *X = NULL;
    if (!f || column(&t, -1, &tau) || column(&t, 0, &th) || column(&t, 2, &X)) {
        cli_error("figure: out of memory");
        st = EXIT_FAIL;
        goto done;
    }
    /* the transient in a lighter dashed line, the recorded steady state in solid blue */
    size_t n0 = 0;
    while (n0 < t.n && tau[n0] < s.tau_start)
        n0++;
    plot_style tr = plot_style_line(PLOT_SKY, 1.8), ss = plot_style_line(PLOT_BLUE, 2.0);
    tr.dash = PLOT_DASHED;
    for (int k = 0; k < 2; k++) {
        plot_panel *pp = plot_get_panel(f, k);
        double *y = k ? X : th;
        stick_bands(pp, &t, &g->r.p, 0, 0, tau[t.n - 1]);
        if (n0 > 0)
            plot_line(pp, tau, y, n0 + (n0 < t.n), &tr, "transient");
        plot_line(pp, tau + n0, y + n0, t.n - n0, &ss, "steady state");
        plot_labels(pp, L_TAU, k ? L_X : L_THETA);
        plot_xlim(pp, 0, tau[t.n - 1]);
        plot_legend(pp, k ? PLOT_LEGEND_TL : PLOT_LEGEND_NONE);
    }
    char title[160], n1[64], n2[64];
    snprintf(title, sizeof title, "capsule: average progression %s l = %s cm per period",
             num(n1, sizeof n1, s.avg_progression, 4),
             num(n2, sizeof n2, analysis_cm_per_period(&g->r.p, s.avg_progression), 3));
    plot_title(plot_get_panel(f, 1), title);
    plot_title(plot_get_panel(f, 0), "driving pendulum");
    set_caption(g, f, -1);
    *out = f;
    f = NULL;
    st = 0;
done:
    free(tau);
    free(th);
    free(X);
    plot_free(f);
    summary_free(&s);
    traj_free(&t);
    return st;
}

/* One phase-plane panel: transient in light grey, steady orbit, Poincare points on top. */
static void phase_panel(plot_panel *pp, const trajectory *t, const steady_summary *s, int xi,
                        int yi, int transient)
{
    size_t n = t->n;
    double *x = malloc((n ? n : 1) * sizeof *x), *y = malloc((n ? n : 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        x[i] = t->s[i].y[xi];
        y[i] = t->s[i].y[yi];
    }
    size_t n0 = 0;
    while (n0 < n && t->s[n0].tau < s->tau_start)
        n0++;
    plot_style tr = plot_style_line(0xBBBBBB, 1.2), ss = plot_style_line(PLOT_BLUE, 2.2);
    if (n0 > 0 && transient)
        plot_line(pp, x, y, n0 + (n0 < n), &tr, "transient");
    plot_line(pp, x + n0, y + n0, n - n0, &ss, "steady state");
    int np = s->npoincare;
    double *px = malloc((np ? np : 1) * sizeof *px), *py = malloc((np ? np : 1) * sizeof *py);
    if (px && py) {
        for (int i = 0; i < np; i++) {
            px[i] = s->poincare[i][xi];
            py[i] = s->poincare[i][yi];
        }
        plot_style ps = plot_style_points(PLOT_VERMILION, 13, 1.0);
        plot_points(pp, px, py, (size_t)np, &ps, "Poincaré points, τ = nT");
    }
    free(px);
    free(py);
    free(x);
    free(y);
}

/* Phase portraits theta-theta' and X-X' (Fig. 2b, d); with --values, theta-theta' and the
 * time history of theta for each value (Figs. 4, 9). */
static int fig_phase(fig *g, plot_figure **out)
{
    int rows = g->nvalues ? g->nvalues : 1;
    plot_figure *f = plot_new(g->w, g->h, rows, 2);
    if (!f) {
        cli_error("figure: bad figure size");
        return EXIT_FAIL;
    }
    for (int v = 0; v < rows; v++) {
        capsule_params q = g->r.p;
        if (g->nvalues && value_param(g, v, &q)) {
            plot_free(f);
            return EXIT_USAGE;
        }
        steady_summary s;
        trajectory t;
        if (run_one(g, &q, 1, &s, &t)) {
            summary_free(&s);
            traj_free(&t);
            plot_free(f);
            return EXIT_FAIL;
        }
        plot_panel *a = plot_get_panel(f, 2 * v), *b = plot_get_panel(f, 2 * v + 1);
        phase_panel(a, &t, &s, 0, 1, 1);
        plot_labels(a, L_THETA, L_DTHETA);
        if (!g->nvalues) {
            phase_panel(b, &t, &s, 2, 3, 0);
            plot_labels(b, L_X, L_DX);
            plot_title(a, "driving pendulum");
            plot_title(b, "capsule (steady state)");
            plot_legend(b, PLOT_LEGEND_NONE);
        } else {
            char lab[64];
            value_label(g, v, lab, sizeof lab);
            plot_title(a, lab);
            plot_legend(a, v == 0 ? PLOT_LEGEND_AUTO : PLOT_LEGEND_NONE);
            /* theta over the last recorded periods (at most 10) */
            double T = params_period(&q);
            int last = g->r.rc.periods < 10 ? g->r.rc.periods : 10;
            double ta = s.tau_end - last * T;
            size_t i0 = 0;
            while (i0 < t.n && t.s[i0].tau < ta - 1e-9)
                i0++;
            size_t m = t.n - i0;
            double *x = malloc((m ? m : 1) * sizeof *x), *y = malloc((m ? m : 1) * sizeof *y);
            if (x && y) {
                for (size_t i = 0; i < m; i++) {
                    x[i] = t.s[i0 + i].tau;
                    y[i] = t.s[i0 + i].y[0];
                }
                plot_style ss = plot_style_line(PLOT_BLUE, 2.0);
                plot_line(b, x, y, m, &ss, NULL);
                double px[ANALYSIS_MAX_PERIOD * 10], py[ANALYSIS_MAX_PERIOD * 10];
                size_t np = 0;
                for (int k = 0; k < s.npoincare && np < sizeof px / sizeof px[0]; k++) {
                    double tk = s.tau_start + (k + 1) * T;
                    if (tk >= ta - 1e-9) {
                        px[np] = tk;
                        py[np++] = s.poincare[k][0];
                    }
                }
                plot_style ps = plot_style_points(PLOT_VERMILION, 11, 1.0);
                plot_points(b, px, py, np, &ps, NULL);
                plot_xlim(b, ta, s.tau_end);
            }
            free(x);
            free(y);
            plot_labels(b, L_TAU, L_THETA);
            snprintf(lab, sizeof lab, "last %d periods, period-%d", last, s.period);
            if (!s.period)
                snprintf(lab, sizeof lab, "last %d periods, no period ≤ %d", last,
                         ANALYSIS_MAX_PERIOD);
            plot_title(b, lab);
        }
        summary_free(&s);
        traj_free(&t);
    }
    set_caption(g, f, g->nvalues ? g->r.sw.param : -1);
    *out = f;
    return 0;
}

/* Capsule displacement against time, one curve per value (Figs. 6, 7, 11). */
static int fig_displacement(fig *g, plot_figure **out)
{
    if (!g->nvalues) {
        cli_error("figure displacement: give --param NAME --values a,b,c");
        return EXIT_USAGE;
    }
    plot_figure *f = plot_new(g->w, g->h, 1, 1);
    if (!f)
        return EXIT_FAIL;
    plot_panel *pp = plot_get_panel(f, 0);
    double tmax = 0;
    for (int v = 0; v < g->nvalues; v++) {
        capsule_params q;
        if (value_param(g, v, &q)) {
            plot_free(f);
            return EXIT_USAGE;
        }
        steady_summary s;
        trajectory t;
        if (run_one(g, &q, 1, &s, &t)) {
            summary_free(&s);
            traj_free(&t);
            plot_free(f);
            return EXIT_FAIL;
        }
        double *tau = NULL, *X = NULL;
        if (!column(&t, -1, &tau) && !column(&t, 2, &X)) {
            char lab[128], vl[64], n1[64];
            value_label(g, v, vl, sizeof vl);
            snprintf(lab, sizeof lab, "%s: %s cm per period", vl,
                     num(n1, sizeof n1, analysis_cm_per_period(&q, s.avg_progression), 3));
            plot_style st = plot_style_series(v);
            plot_line(pp, tau, X, t.n, &st, lab);
            tmax = fmax(tmax, tau[t.n - 1]);
        }
        free(tau);
        free(X);
        summary_free(&s);
        traj_free(&t);
    }
    plot_labels(pp, L_TAU, L_X);
    plot_xlim(pp, 0, tmax);
    plot_legend(pp, PLOT_LEGEND_TL);
    plot_title(pp, "capsule displacement");
    set_caption(g, f, g->r.sw.param);
    *out = f;
    return 0;
}

static int rho_values(fig *g, double *def, int ndef, double *v)
{
    if (g->nvalues) {
        if (params_find("rho") != g->r.sw.param && g->r.have_sweep_param) {
            cli_error("figure %s: the values are of rho (--param rho)", g->kind);
            return -1;
        }
        for (int i = 0; i < g->nvalues; i++) {
            if (!(g->values[i] > 0)) {
                cli_error("figure %s: rho must be > 0, not %g", g->kind, g->values[i]);
                return -1;
            }
            v[i] = g->values[i];
        }
        return g->nvalues;
    }
    memcpy(v, def, (size_t)ndef * sizeof *v);
    return ndef;
}

/* The potential well U(theta) for rho > 1, = 1, < 1, equilibria exact and Eq. 32 (Fig. 12). */
static int fig_well(fig *g, plot_figure **out)
{
    double def[3] = {1.5, 1.0, 0.5}, rho[MAX_VALUES];
    int nr = rho_values(g, def, 3, rho);
    if (nr < 0)
        return EXIT_USAGE;
    plot_figure *f = plot_new(g->w, g->h, 1, 1);
    if (!f)
        return EXIT_FAIL;
    plot_panel *pp = plot_get_panel(f, 0);
    enum { N = 601 };
    double th[N], U[N], Ut[N], umin = 0;
    static const unsigned col[] = {PLOT_VERMILION, PLOT_BLUE, PLOT_GREEN, PLOT_PURPLE,
                                   PLOT_ORANGE,    PLOT_SKY,  PLOT_BLACK, PLOT_GREY};
    static const int dash[] = {PLOT_SOLID, PLOT_DASHED, PLOT_DOTTED, PLOT_DASHDOT};
    double ex[3 * MAX_VALUES], ey[3 * MAX_VALUES], ax[3 * MAX_VALUES], ay[3 * MAX_VALUES];
    size_t ne = 0, na = 0;
    for (int v = 0; v < nr; v++) {
        for (int i = 0; i < N; i++) {
            th[i] = -M_PI + 2 * M_PI * i / (N - 1);
            U[i] = analytic_potential(rho[v], th[i]);
            Ut[i] = analytic_potential_taylor(rho[v], th[i]);
            umin = fmin(umin, U[i]);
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
    plot_labels(pp, L_THETA, "U = ½ρθ^{2} + cos θ − 1 (units of m g l)");
    plot_xlim(pp, -M_PI, M_PI);
    plot_ylim(pp, umin - 0.25, 1.6);
    plot_legend(pp, PLOT_LEGEND_TR);
    plot_title(pp, "potential well of the stuck pendulum");
    plot_letters(f, 0);
    *out = f;
    return 0;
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
static int fig_portrait(fig *g, plot_figure **out)
{
    double def[3] = {1.5, 0.5, 1.0}, rho[MAX_VALUES];
    int nr = rho_values(g, def, 3, rho);
    if (nr < 0)
        return EXIT_USAGE;
    plot_figure *f = plot_new(g->w, g->h, 1, nr);
    if (!f)
        return EXIT_FAIL;
    double lim = 3.0;
    for (int v = 0; v < nr; v++) {
        plot_panel *pp = plot_get_panel(f, v);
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
        plot_labels(pp, L_THETA, L_DTHETA);
        plot_xlim(pp, -lim, lim);
        double ym = sqrt(2 * (emax - emin)) * 1.08;
        plot_ylim(pp, -ym, ym);
        plot_legend(pp, PLOT_LEGEND_NONE);
    }
    plot_caption(f, "unforced, undamped stuck pendulum θ″ = sin θ − ρθ (Eq. 20, h = ν = 0): "
                    "orbits E = ½θ′^{2} + U(θ) = const (blue), separatrix (dashed), "
                    "stable ● and unstable ○ equilibria");
    *out = f;
    return 0;
}

/* Run the figure's sweep (as capsule sweep does) and, with --data, write it as capsule sweep
 * --csv does. Returns 0, or -1 with the error printed and res freed. */
static int figure_sweep(fig *g, const char *kind, sweep_result *res)
{
    int st = cli_sweep_run(&g->r, res);
    if (st != CAP_OK) {
        cli_error("figure %s: the sweep failed: %s", kind, cap_status_str(st));
        sweep_result_free(res);
        return -1;
    }
    if (g->data && cli_write_sweep_csv(g->data, &g->r, res)) {
        sweep_result_free(res);
        return -1;
    }
    return 0;
}

/* Poincare theta and average progression against the swept parameter (Figs. 3, 8). */
static int fig_bifurcation(fig *g, plot_figure **out)
{
    sweep_result res;
    if (figure_sweep(g, "bifurcation", &res))
        return EXIT_FAIL;
    plot_figure *f = plot_new(g->w, g->h, 2, 1);
    if (!f) {
        sweep_result_free(&res);
        return EXIT_FAIL;
    }
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    size_t cap = 0;
    for (size_t i = 0; i < res.n; i++)
        cap += (size_t)res.pts[i].npoincare;
    double *bx = malloc((cap ? cap : 1) * sizeof *bx), *by = malloc((cap ? cap : 1) * sizeof *by);
    double *vx = malloc((res.n ? res.n : 1) * sizeof *vx);
    double *vy = malloc((res.n ? res.n : 1) * sizeof *vy);
    double fx[4096], fy[4096];
    size_t nf = 0;
    int both = g->r.sw.direction == SWEEP_BOTH;
    if (bx && by && vx && vy) {
        for (int dir = 1; dir >= -1; dir -= 2) {
            size_t nb = 0, nv = 0;
            for (size_t i = 0; i < res.n; i++) {
                const sweep_point *pt = &res.pts[i];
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
    param_axis_text(g->r.sw.param, xl, sizeof xl);
    plot_labels(a, xl, "Poincaré θ (rad)");
    plot_labels(b, xl, "progression (l per period)");
    plot_title(a, "angular displacement at τ = nT");
    plot_title(b, "average capsule progression per period");
    double lo = fmin(g->r.sw.from, g->r.sw.to), hi = fmax(g->r.sw.from, g->r.sw.to);
    if (hi > lo) {
        plot_xlim(a, lo, hi);
        plot_xlim(b, lo, hi);
    }
    set_caption(g, f, g->r.sw.param);
    sweep_result_free(&res);
    *out = f;
    return 0;
}

/* One cycle and ten cycles of progression with the stick intervals, and the Eq. 36 margin
 * underneath (Fig. 14). */
static int fig_stickslip(fig *g, plot_figure **out)
{
    steady_summary s;
    trajectory t;
    capsule_params *p = &g->r.p;
    if (run_one(g, p, 0, &s, &t)) {
        summary_free(&s);
        traj_free(&t);
        return EXIT_FAIL;
    }
    plot_figure *f = plot_new(g->w, g->h, 2, 2);
    double T = params_period(p);
    int ncyc[2] = {1, g->r.rc.periods < 10 ? g->r.rc.periods : 10};
    double t0 = s.tau_start, X0 = s.X_start;
    size_t n = t.n;
    double *x = malloc((n ? n : 1) * sizeof *x), *y = malloc((n ? n : 1) * sizeof *y),
           *m = malloc((n ? n : 1) * sizeof *m);
    if (!f || !x || !y || !m) {
        free(x);
        free(y);
        free(m);
        plot_free(f);
        summary_free(&s);
        traj_free(&t);
        return EXIT_FAIL;
    }
    for (size_t i = 0; i < n; i++) {
        x[i] = t.s[i].tau - t0;
        y[i] = t.s[i].y[2] - X0;
        m[i] = analytic_eq36_margin(p, t.s[i].y, t.s[i].thdd);
    }
    double cm = analysis_cm_per_period(p, s.avg_progression);
    double vel = analysis_velocity_cm_s(p, s.avg_progression);
    for (int c = 0; c < 2; c++) {
        size_t k = 0;
        while (k < n && x[k] <= ncyc[c] * T + 1e-9)
            k++;
        plot_panel *up = plot_get_panel(f, c), *dn = plot_get_panel(f, 2 + c);
        stick_bands(up, &t, p, t0, t0, t0 + ncyc[c] * T);
        stick_bands(dn, &t, p, t0, t0, t0 + ncyc[c] * T);
        plot_style ls = plot_style_line(PLOT_BLUE, 2.4);
        plot_line(up, x, y, k, &ls, "X − X_{0}");
        plot_style ms = plot_style_line(PLOT_GREEN, 2.2);
        plot_line(dn, x, m, k, &ms, "Eq. 36 margin");
        plot_style z = plot_style_line(PLOT_BLACK, 1.3);
        z.dash = PLOT_DASHED;
        plot_hline(dn, 0, &z, NULL);
        plot_xlim(up, 0, ncyc[c] * T);
        plot_xlim(dn, 0, ncyc[c] * T);
        plot_labels(up, "τ − τ_{0}", "X − X_{0} (units of l)");
        plot_labels(dn, "τ − τ_{0}", "Eq. 36 margin (units of m g)");
        char tt[160], n1[64], n2[64];
        if (c == 0)
            snprintf(tt, sizeof tt, "first cycle: %s cm; %s cm per cycle over %d",
                     num(n1, sizeof n1, (k ? y[k - 1] : 0) * p->l * 100, 3),
                     num(n2, sizeof n2, cm, 3), ncyc[1]);
        else
            snprintf(tt, sizeof tt, "%d cycles: %s cm/s, stuck %.0f%% of the time", ncyc[c],
                     num(n1, sizeof n1, vel, 3), 100 * s.stick_fraction);
        plot_title(up, tt);
        plot_title(dn, c == 0 ? "≥ 0: Eq. 36 predicts no sliding" : "Eq. 36 margin");
        plot_legend(up, PLOT_LEGEND_TL);
        plot_legend(dn, c == 0 ? PLOT_LEGEND_BR : PLOT_LEGEND_NONE);
    }
    set_caption(g, f, -1);
    free(x);
    free(y);
    free(m);
    summary_free(&s);
    traj_free(&t);
    *out = f;
    return 0;
}

/* Harmonic-balance amplitude against omega or rho, every branch, with simulated amplitudes
 * ((theta_max - theta_min)/2 from the sweep) on top. */
static int fig_response(fig *g, plot_figure **out)
{
    int kom = params_find("omega"), kro = params_find("rho");
    if (g->r.sw.param != kom && g->r.sw.param != kro) {
        cli_error("figure response: --param must be omega or rho");
        return EXIT_USAGE;
    }
    int isom = g->r.sw.param == kom;
    sweep_result res;
    if (figure_sweep(g, "response", &res))
        return EXIT_FAIL;
    plot_figure *f = plot_new(g->w, g->h, 1, 1);
    if (!f) {
        sweep_result_free(&res);
        return EXIT_FAIL;
    }
    plot_panel *pp = plot_get_panel(f, 0);
    const capsule_params *p = &g->r.p;
    double nu = p->nu_p, h = p->h;
    double lo = fmin(g->r.sw.from, g->r.sw.to), hi = fmax(g->r.sw.from, g->r.sw.to);
    /* the curve parametrised by the amplitude A: two sides, each split stable/unstable */
    enum { NA = 3000 };
    static double cx[2][NA], cs[2][NA], cu[2][NA];
    double amax_sim = 0;
    for (size_t i = 0; i < res.n; i++)
        if (res.pts[i].status == CAP_OK)
            amax_sim = fmax(amax_sim, 0.5 * (res.pts[i].theta_max - res.pts[i].theta_min));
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
        double *sx = malloc((res.n ? res.n : 1) * sizeof *sx);
        double *sy = malloc((res.n ? res.n : 1) * sizeof *sy);
        size_t ns = 0;
        if (sx && sy)
            for (size_t i = 0; i < res.n; i++)
                if (res.pts[i].dir == dir && res.pts[i].status == CAP_OK) {
                    sx[ns] = res.pts[i].value;
                    sy[ns++] = 0.5 * (res.pts[i].theta_max - res.pts[i].theta_min);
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
    param_axis_text(g->r.sw.param, xl, sizeof xl);
    plot_labels(pp, xl, "amplitude of θ (rad)");
    plot_xlim(pp, lo, hi);
    plot_ylim(pp, 0, Atop);
    plot_title(pp, "θ″ + (ρ−1)θ + θ^{3}/6 + νθ′ = h cos ωτ against the full model");
    plot_letters(f, 0);
    set_caption(g, f, g->r.sw.param);
    sweep_result_free(&res);
    *out = f;
    return 0;
}

/* ---- 3D kinds (render/fig3d: OSMesa image, Cairo labels); they write the file themselves ---- */

static int check_3d_size(fig *g)
{
    if (g->w > GL3D_MAX_SIZE || g->h > GL3D_MAX_SIZE) {
        cli_error("figure %s: --size %dx%d: 3D figures are at most %dx%d px", g->kind, g->w, g->h,
                  GL3D_MAX_SIZE, GL3D_MAX_SIZE);
        return -1;
    }
    return 0;
}

/* Time-contained phase diagram: (tau, X, X') with the transient lighter (Figs. 5, 10). */
static int fig_phase3d(fig *g, plot_figure **out)
{
    (void)out;
    if (check_3d_size(g))
        return EXIT_USAGE;
    int nv = g->nvalues ? g->nvalues : 1;
    fig3d_panel panels[MAX_VALUES];
    fig3d_curve curves[MAX_VALUES];
    double(*pts[MAX_VALUES])[3];
    char titles[MAX_VALUES][160];
    memset(pts, 0, sizeof pts);
    int rc = 0;
    for (int v = 0; v < nv && !rc; v++) {
        capsule_params q = g->r.p;
        if (g->nvalues && value_param(g, v, &q)) {
            rc = EXIT_USAGE;
            break;
        }
        steady_summary s;
        trajectory t;
        if (run_one(g, &q, 1, &s, &t)) {
            summary_free(&s);
            traj_free(&t);
            rc = EXIT_FAIL;
            break;
        }
        pts[v] = malloc((t.n ? t.n : 1) * sizeof *pts[v]);
        if (!pts[v]) {
            summary_free(&s);
            traj_free(&t);
            cli_error("figure %s: out of memory", g->kind);
            rc = EXIT_FAIL;
            break;
        }
        double tau_tr = g->r.rc.transient * params_period(&q);
        size_t n0 = 0;
        for (size_t i = 0; i < t.n; i++) {
            pts[v][i][0] = t.s[i].tau;
            pts[v][i][1] = t.s[i].y[2];
            pts[v][i][2] = t.s[i].y[3];
            if (t.s[i].tau < tau_tr - 1e-9)
                n0 = i + 1;
        }
        curves[v] = (fig3d_curve){(const double(*)[3])pts[v], t.n, n0, PLOT_BLUE};
        char vl[96] = "", n1[32], n2[32];
        if (g->nvalues)
            value_label(g, v, vl, sizeof vl);
        snprintf(titles[v], sizeof titles[v], "%s%s%s%s l = %s cm per period", vl,
                 g->nvalues ? ": " : "", g->nvalues ? "" : "average progression ",
                 num(n1, sizeof n1, s.avg_progression, 3),
                 num(n2, sizeof n2, analysis_cm_per_period(&q, s.avg_progression), 3));
        panels[v] = (fig3d_panel){&curves[v], 1, titles[v]};
        summary_free(&s);
        traj_free(&t);
    }
    if (!rc) {
        char cap[512], err[512];
        figure_caption(&g->r.p, &g->r.rc, g->nvalues ? g->r.sw.param : -1, cap, sizeof cap);
        char cap2[600];
        snprintf(cap2, sizeof cap2, "%s; first %d periods (transient) lighter", cap,
                 g->r.rc.transient);
        fig3d_phase_spec sp = {panels, nv, L_TAU, L_X, L_DX, g->az, g->el, cap2, g->w, g->h};
        if (fig3d_phase(&sp, g->out, err, sizeof err)) {
            cli_error("figure: %s", err);
            rc = EXIT_FAIL;
        }
    }
    for (int v = 0; v < nv; v++)
        free(pts[v]);
    return rc;
}

typedef struct map_progress_state {
    int tty;
} map_progress_state;

static int surface_progress(void *user, size_t done, size_t total)
{
    map_progress_state *ps = user;
    if (ps->tty && (done % 16 == 0 || done == total))
        fprintf(stderr, "\rsurface %zu/%zu%s", done, total, done == total ? "\r\033[K" : "");
    return 0;
}

/* Average progression over a 2-parameter grid (core/map.c on all cores) as a shaded surface. */
static int fig_surface(fig *g, plot_figure **out)
{
    (void)out;
    if (check_3d_size(g))
        return EXIT_USAGE;
    map_config c;
    memset(&c, 0, sizeof c);
    if (!g->xspec || !g->yspec) {
        cli_error("figure surface: give --x NAME:FROM:TO:N and --y NAME:FROM:TO:N");
        return EXIT_USAGE;
    }
    if (cli_map_axis("--x", g->xspec, &c.x) || cli_map_axis("--y", g->yspec, &c.y))
        return EXIT_USAGE;
    if (c.x.param == c.y.param) {
        cli_error("figure surface: --x and --y are both '%s'",
                  params_info((size_t)c.x.param)->name);
        return EXIT_USAGE;
    }
    if (c.x.n < 2 || c.y.n < 2) {
        cli_error("figure surface: a surface needs at least 2 values on each axis");
        return EXIT_USAGE;
    }
    c.threads = g->r.sw.threads > 0 ? g->r.sw.threads : cli_cores();
    c.run = g->r.rc;
    c.run.samples = 0;
    map_result m;
    map_progress_state ps = {isatty(2)};
    int st = map_run(&g->r.p, &c, &m, surface_progress, &ps);
    if (st != CAP_OK) {
        cli_error("figure surface: the map failed: %s", cap_status_str(st));
        map_result_free(&m);
        return EXIT_FAIL;
    }
    size_t n = (size_t)m.nx * (size_t)m.ny, failed = 0;
    double *z = malloc(n * sizeof *z);
    if (!z) {
        map_result_free(&m);
        cli_error("figure surface: out of memory");
        return EXIT_FAIL;
    }
    for (size_t k = 0; k < n; k++) {
        z[k] = m.pts[k].status == CAP_OK ? m.pts[k].avg_progression : NAN;
        failed += m.pts[k].status != CAP_OK;
    }
    char xl[96], yl[96], cap[512], cap2[700], title[200], err[512];
    param_axis_text(c.x.param, xl, sizeof xl);
    param_axis_text(c.y.param, yl, sizeof yl);
    figure_caption2(&g->r.p, &g->r.rc, c.x.param, c.y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2, "%s; grid %d x %d%s", cap, m.nx, m.ny,
             failed ? " (grey: runs that stopped)" : "");
    snprintf(title, sizeof title, "average progression over %s and %s, fresh start at each point",
             params_info((size_t)c.x.param)->symbol, params_info((size_t)c.y.param)->symbol);
    fig3d_surface_spec sp = {
        z,        m.nx,   m.ny,  c.x.from, c.x.to,
        c.y.from, c.y.to, xl,    yl,       "average progression (l per period)",
        title,    cap2,   g->az, g->el,    g->w,
        g->h};
    int rc = 0;
    if (fig3d_surface(&sp, g->out, err, sizeof err)) {
        cli_error("figure: %s", err);
        rc = EXIT_FAIL;
    }
    if (failed)
        fprintf(stderr, "capsule: figure surface: %zu of %zu points stopped early\n", failed, n);
    free(z);
    map_result_free(&m);
    return rc;
}

/* The state at tau by linear interpolation between trajectory samples (nearest phase). */
static void state_at(const trajectory *t, double tau, double y[4], int *phase)
{
    size_t k = 0;
    while (k + 1 < t->n && t->s[k + 1].tau <= tau)
        k++;
    const traj_sample *a = &t->s[k], *b = k + 1 < t->n ? &t->s[k + 1] : a;
    double f = b->tau > a->tau ? (tau - a->tau) / (b->tau - a->tau) : 0;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    for (int i = 0; i < 4; i++)
        y[i] = a->y[i] + f * (b->y[i] - a->y[i]);
    *phase = f < 0.5 ? a->phase : b->phase;
}

static int mech_frame(fig *g, const trajectory *t, double tau, double view_X, const char *path)
{
    double y[4];
    int ph;
    state_at(t, tau, y, &ph);
    int exact = g->r.p.friction == FRICTION_EXACT;
    char title[256], n1[32], n2[32], n3[32], cap[600], err[512];
    snprintf(title, sizeof title, "τ = %s,  θ = %s rad,  X = %s l:  %s", num(n1, sizeof n1, tau, 5),
             num(n2, sizeof n2, y[0], 3), num(n3, sizeof n3, y[2], 4),
             exact && ph == PHASE_STICK ? "stuck"
             : ph == PHASE_FWD          ? "slipping forward"
             : ph == PHASE_BWD          ? "slipping backward"
                                        : "slipping");
    char cap0[512];
    figure_caption(&g->r.p, &g->r.rc, -1, cap0, sizeof cap0);
    snprintf(cap, sizeof cap, "%.400s; body green: slipping, amber: stuck", cap0);
    fig3d_mech_spec sp = {y[0],  y[2], exact && ph == PHASE_STICK, view_X,
                          title, cap,  g->az_given ? g->az : -25,  g->el_given ? g->el : 14,
                          g->w,  g->h};
    if (fig3d_mechanism(&sp, path, err, sizeof err)) {
        cli_error("figure: %s", err);
        return EXIT_FAIL;
    }
    return 0;
}

/* The capsule, pendulum, spring and ground at one tau, or --frames N over one period. */
static int fig_mechanism(fig *g, plot_figure **out)
{
    (void)out;
    if (check_3d_size(g))
        return EXIT_USAGE;
    double T = params_period(&g->r.p);
    if (g->tau_given && g->frames) {
        cli_error("figure mechanism: give --tau or --frames, not both");
        return EXIT_USAGE;
    }
    capsule_params q = g->r.p;
    run_config save = g->r.rc;
    if (g->tau_given) {
        if (g->tau < 0 || g->tau > 1e6) {
            cli_error("figure mechanism: --tau %g is outside 0..1e6", g->tau);
            return EXIT_USAGE;
        }
        g->r.rc.transient = 0;
        g->r.rc.periods = (int)ceil(g->tau / T + 1e-9);
        if (g->r.rc.periods < 1)
            g->r.rc.periods = 1;
    } else {
        g->r.rc.periods = 1;
    }
    g->r.rc.samples = 400;
    steady_summary s;
    trajectory t;
    int rc = run_one(g, &q, 1, &s, &t) ? EXIT_FAIL : 0;
    g->r.rc = save;
    if (!rc && t.n == 0) {
        cli_error("figure mechanism: the run recorded no samples");
        rc = EXIT_FAIL;
    }
    if (!rc) {
        double t_end = t.s[t.n - 1].tau;
        if (!g->frames) {
            double tau = g->tau_given ? g->tau : t_end;
            double y[4];
            int ph;
            state_at(&t, tau, y, &ph);
            rc = mech_frame(g, &t, tau, y[2], g->out);
        } else {
            /* one period ending at the end of the run, the view fixed on its mean X */
            double t0 = t_end - T, xm = 0;
            for (int k = 0; k < 16; k++) {
                double y[4];
                int ph;
                state_at(&t, t0 + T * k / 16, y, &ph);
                xm += y[2] / 16;
            }
            const char *dot = strrchr(g->out, '.');
            int stem = (int)(dot ? dot - g->out : (long)strlen(g->out));
            for (int k = 0; k < g->frames && !rc; k++) {
                char path[4200];
                snprintf(path, sizeof path, "%.*s-%04d%s", stem, g->out, k + 1, dot ? dot : "");
                rc = mech_frame(g, &t, t0 + T * k / g->frames, xm, path);
            }
        }
    }
    summary_free(&s);
    traj_free(&t);
    return rc;
}

static const kind_info kinds[] = {
    {"time", fig_time, 20, 10, 0, "time histories of theta and X (Fig. 2a, c)"},
    {"phase", fig_phase, 100, 10, 0,
     "phase portraits with Poincare points (Fig. 2b, d); with --values: Figs. 4, 9"},
    {"displacement", fig_displacement, 0, 40, 0,
     "X against time for --param NAME --values a,b,c (Figs. 6, 7, 11)"},
    {"well", fig_well, 0, 1, 0, "potential U(theta) for rho > 1, = 1, < 1 (Fig. 12)"},
    {"portrait", fig_portrait, 0, 1, 0, "phase portraits of the stuck pendulum (Fig. 13)"},
    {"bifurcation", fig_bifurcation, 100, 100, 1,
     "Poincare theta and average progression against a swept parameter (Figs. 3, 8)"},
    {"stickslip", fig_stickslip, 0, 10, 0,
     "first and ten cycles with stick intervals and the Eq. 36 margin (Fig. 14)"},
    {"response", fig_response, 100, 50, 1,
     "harmonic-balance amplitude against omega or rho, with simulated amplitudes"},
    {"phase3d", fig_phase3d, 30, 20, 0,
     "X' against X and tau, transient lighter (Figs. 5, 10); --azimuth, --elevation"},
    {"surface", fig_surface, 100, 50, 0,
     "average progression over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N, shaded 3D"},
    {"mechanism", fig_mechanism, 20, 1, 0,
     "the capsule, pendulum, spring and ground at --tau T (default: the end of the run);\n"
     "                --frames N: N images FILE-0001.png ... over the run's last period"},
};

static const kind_info *find_kind(const char *name)
{
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (!strcmp(kinds[i].name, name))
            return &kinds[i];
    return NULL;
}

static void help(FILE *f)
{
    fputs("usage: capsule figure KIND [run options] [sweep options] [--param NAME --values "
          "a,b,c]\n"
          "                      [--size WxH] [--data FILE] -o FILE.png|.svg|.pdf\n"
          "Kinds:\n",
          f);
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        fprintf(f, "  %-13s %s\n", kinds[i].name, kinds[i].help);
    fputs("Options:\n"
          "  -o, --output FILE    the image; its extension picks PNG, SVG or PDF\n"
          "  --size WxH           size in pixels (points for SVG/PDF); default 1200x900\n"
          "                       (portrait 1500x600; phase with --values: 900 high per 2 rows)\n"
          "  --values a,b,c       values of --param, one curve or row each (up to 8)\n"
          "  --data FILE          bifurcation/response: also write the sweep as capsule sweep "
          "--csv does\n"
          "Each kind has its own default run length (e.g. time 20 + 10 periods, phase 100 + 10);\n"
          "--transient/--periods and presets override it.\n",
          f);
    cli_sweep_help(f);
    cli_run_help(f);
}

static int parse_size(const char *v, int *w, int *h)
{
    char *e;
    long a = strtol(v, &e, 10);
    if (e == v || (*e != 'x' && *e != 'X'))
        return -1;
    const char *s = e + 1;
    long b = strtol(s, &e, 10);
    if (e == s || *e || a < 100 || b < 100 || a > 20000 || b > 20000)
        return -1;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

static int parse_values(const char *v, fig *g)
{
    g->nvalues = 0;
    const char *s = v;
    while (*s) {
        char *e;
        double x = strtod(s, &e);
        if (e == s || !isfinite(x) || (*e && *e != ',')) {
            cli_error("--values: '%s' is not a comma-separated list of numbers", v);
            return -1;
        }
        if (g->nvalues == MAX_VALUES) {
            cli_error("--values: at most %d values", MAX_VALUES);
            return -1;
        }
        g->values[g->nvalues++] = x;
        s = *e ? e + 1 : e;
    }
    if (!g->nvalues) {
        cli_error("--values: no values given");
        return -1;
    }
    return 0;
}

int cmd_figure(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        help(argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_USAGE : EXIT_OK;
    }
    const kind_info *k = find_kind(argv[1]);
    if (!k) {
        char list[256] = "";
        for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
            strcat(list, i ? ", " : "");
            strcat(list, kinds[i].name);
        }
        cli_error("figure: unknown kind '%s' (known: %s)", argv[1], list);
        return EXIT_USAGE;
    }
    fig g;
    memset(&g, 0, sizeof g);
    cli_run_init(&g.r);
    g.kind = k->name;
    g.r.rc.transient = k->transient;
    g.r.rc.periods = k->periods;
    g.w = 1200;
    g.h = 900;
    g.az = -40;
    g.el = 22;
    int rc = EXIT_USAGE;
    for (int i = 2; i < argc; i++) {
        int c = cli_run_option(argc, argv, &i, &g.r);
        if (c == 0)
            c = cli_sweep_option(argc, argv, &i, &g.r);
        if (c < 0)
            goto out;
        if (c > 0)
            continue;
        const char *v;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            help(stdout);
            rc = EXIT_OK;
            goto out;
        } else if (!strcmp(argv[i], "-o") || !strcmp(argv[i], "--output")) {
            if (!(g.out = cli_value(argc, argv, &i)))
                goto out;
        } else if (!strcmp(argv[i], "--size")) {
            if (!(v = cli_value(argc, argv, &i)))
                goto out;
            if (parse_size(v, &g.w, &g.h)) {
                cli_error("--size: '%s' is not WxH with 100 <= W, H <= 20000", v);
                goto out;
            }
            g.size_given = 1;
        } else if (!strcmp(argv[i], "--values")) {
            if (!(v = cli_value(argc, argv, &i)) || parse_values(v, &g))
                goto out;
        } else if (!strcmp(argv[i], "--tau")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--tau", v, &g.tau))
                goto out;
            g.tau_given = 1;
        } else if (!strcmp(argv[i], "--frames")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_int("--frames", v, 1, 10000, &g.frames))
                goto out;
        } else if (!strcmp(argv[i], "--x")) {
            if (!(g.xspec = cli_value(argc, argv, &i)))
                goto out;
        } else if (!strcmp(argv[i], "--y")) {
            if (!(g.yspec = cli_value(argc, argv, &i)))
                goto out;
        } else if (!strcmp(argv[i], "--azimuth")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--azimuth", v, &g.az))
                goto out;
            g.az_given = 1;
        } else if (!strcmp(argv[i], "--elevation")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--elevation", v, &g.el))
                goto out;
            if (g.el < -90 || g.el > 90) {
                cli_error("--elevation: %g is outside -90..90 degrees", g.el);
                goto out;
            }
            g.el_given = 1;
        } else if (!strcmp(argv[i], "--data")) {
            if (!(g.data = cli_value(argc, argv, &i)))
                goto out;
        } else {
            cli_error("figure: unknown option '%s' (try capsule figure --help)", argv[i]);
            goto out;
        }
    }
    if (!g.out) {
        cli_error("figure: give the output file with -o FILE.png|.svg|.pdf");
        goto out;
    }
    if (plot_format_of(g.out) < 0) {
        const char *dot = strrchr(g.out, '.');
        if (dot && !strchr(dot, '/'))
            cli_error("figure: %s: unknown image format '%s' (use .png, .svg or .pdf)", g.out, dot);
        else
            cli_error("figure: %s: no image extension (use .png, .svg or .pdf)", g.out);
        goto out;
    }
    if (atomic_check_writable(g.out) != 0) {
        cli_error("figure: %s: cannot write there: %s", g.out, strerror(errno));
        goto out;
    }
    if (g.data && atomic_check_writable(g.data) != 0) {
        cli_error("figure: --data %s: cannot write there: %s", g.data, strerror(errno));
        goto out;
    }
    if (g.nvalues && !g.r.have_sweep_param && k->fn != fig_well && k->fn != fig_portrait) {
        cli_error("figure %s: --values needs --param NAME", k->name);
        goto out;
    }
    if (cli_run_finish(&g.r))
        goto out;
    if (k->sweeps && cli_sweep_check(&g.r))
        goto out;
    if (!g.size_given) {
        if (k->fn == fig_portrait) {
            g.w = 1500;
            g.h = 600;
        } else if (k->fn == fig_phase && g.nvalues > 2) {
            g.h = 450 * g.nvalues;
        } else if (k->fn == fig_phase3d && g.nvalues > 1) {
            g.w = 2000;
            g.h = g.nvalues > 2 ? 750 * ((g.nvalues + 1) / 2) : 800;
        }
    }
    plot_figure *f = NULL;
    rc = k->fn(&g, &f);
    if (rc == 0 && f) {
        char err[512];
        int st = plot_save(f, g.out, err, sizeof err);
        if (st != PLOT_OK) {
            cli_error("figure: %s", err);
            rc = (st == PLOT_EFORMAT || st == PLOT_EIO) ? EXIT_USAGE : EXIT_FAIL;
        }
    }
    plot_free(f);
out:
    cli_run_free(&g.r);
    return rc;
}
