/*
 * The time-series figure kinds, each from single runs of the full model (analysis_run):
 * time histories of theta and X (the paper's Fig. 2a, c), phase portraits with the Poincare
 * points (Fig. 2b, d; one row per value: Figs. 4, 9), the capsule's displacement for several
 * values of a parameter (Figs. 6, 7, 11) and the stick-slip cycles with the Eq. 36 margin
 * (Fig. 14). Curves and bands are drawn by the shared panel builders (fig_panel.h).
 */
#include "fig.h"
#include "fig_panel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic.h"
#include "model.h"

/* The run of p recorded from tau = 0, as a track; FIG_OK or FIG_EFAIL (everything freed). */
static int run_track(const fig_request *q, const capsule_params *p, int record_transient,
                     steady_summary *s, trajectory *t, fig_track *k, fig_result *out)
{
    int st = fig_run(q, p, &q->r.rc, record_transient, s, t, out);
    if (!st && fig_track_of_traj(k, t, p))
        st = fig_fail(out, FIG_EFAIL, "figure: out of memory");
    if (st) {
        analysis_summary_free(s);
        traj_free(t);
    }
    return st;
}

/* What the time-series kinds draw of one run: its steady state over the standard window and
 * the run itself, recorded from tau = 0, as a track. */
typedef struct steady_run {
    fig_steady ss;
    steady_summary s;
    trajectory t;
    fig_track k;
} steady_run;

/* The steady state of p and its run; FIG_OK, or a status with nothing left to free. */
static int steady_run_of(const fig_request *q, const capsule_params *p, int record_transient,
                         steady_run *r, fig_result *out)
{
    int st = fig_steady_of(q, p, &r->ss, out);
    return st ? st : run_track(q, p, record_transient, &r->s, &r->t, &r->k, out);
}

static void steady_run_free(steady_run *r)
{
    fig_track_free(&r->k);
    analysis_summary_free(&r->s);
    traj_free(&r->t);
}

/* X of a track in cm (x = X l), for the figures whose titles and legends give cm. */
static void track_x_cm(fig_track *k, const capsule_params *p)
{
    for (size_t i = 0; i < k->n; i++)
        k->y[2][i] *= 100 * p->l;
}

int fig_time(fig_request *q, fig_result *out)
{
    steady_run r;
    int st = steady_run_of(q, &q->r.p, 1, &r, out);
    if (st)
        return st;
    track_x_cm(&r.k, &q->r.p);
    plot_figure *f = fig_plot_new(q, 2, 1);
    if (f) {
        /* the transient in a lighter colour, the recorded periods in blue: solid lines, as
         * dashes break up on a curve that turns every few tau */
        char l1[64], l2[64];
        snprintf(l1, sizeof l1, "periods %d–%d", q->r.rc.transient + 1,
                 q->r.rc.transient + q->r.rc.periods);
        snprintf(l2, sizeof l2, "periods 1–%d (transient)", q->r.rc.transient);
        fig_time_style ts = {plot_style_line(PLOT_BLUE, 2.0),
                             plot_style_line(PLOT_SKY, 1.8),
                             l1,
                             q->r.rc.transient ? l2 : NULL,
                             r.s.tau_start,
                             0.55};
        double tend = r.k.tau[r.k.n - 1];
        for (int i = 0; i < 2; i++) {
            plot_panel *pp = plot_get_panel(f, i);
            fig_panel_time(pp, &r.k, i ? 2 : 0, &ts, i ? "x (cm)" : FIG_LABEL_THETA);
            plot_xlim(pp, 0, tend);
            plot_legend(pp, i ? PLOT_LEGEND_AUTO : PLOT_LEGEND_NONE);
        }
        char title[200], n2[64], w[64];
        snprintf(title, sizeof title, "capsule: steady average %s (%s)",
                 fig_cm_text(n2, sizeof n2, &q->r.p, r.ss.avg),
                 fig_window_text(w, sizeof w, &r.ss));
        plot_title(plot_get_panel(f, 1), title);
        plot_title(plot_get_panel(f, 0), "driving pendulum");
        fig_set_caption(q, f, -1);
    }
    steady_run_free(&r);
    return fig_add_plot(out, f);
}

/* theta over the last recorded periods (at most 10) with the Poincare samples in them. */
static void last_periods(plot_panel *b, const fig_request *q, const capsule_params *p,
                         const fig_track *k, const steady_summary *s)
{
    double T = params_period(p);
    int last = q->r.rc.periods < 10 ? q->r.rc.periods : 10;
    double ta = s->tau_end - last * T;
    size_t i0 = 0;
    while (i0 < k->n && k->tau[i0] < ta - 1e-9)
        i0++;
    fig_track w = fig_track_slice(k, i0, k->n - i0);
    fig_time_style ts = {
        plot_style_line(PLOT_BLUE, 2.0), plot_style_line(PLOT_BLUE, 2.0), NULL, NULL, -INFINITY, 0};
    fig_panel_time(b, &w, 0, &ts, FIG_LABEL_THETA);
    double px[ANALYSIS_MAX_PERIOD * 10], py[ANALYSIS_MAX_PERIOD * 10];
    size_t np = 0;
    for (int i = 0; i < s->npoincare && np < sizeof px / sizeof px[0]; i++) {
        double tk = s->tau_start + (i + 1) * T;
        if (tk >= ta - 1e-9) {
            px[np] = tk;
            py[np++] = s->poincare[i][0];
        }
    }
    plot_style ps = plot_style_points(PLOT_VERMILION, 8, 1.0);
    plot_points(b, px, py, np, &ps, NULL);
    double pad = 0.015 * (s->tau_end - ta); /* the samples at the ends inside the frame */
    plot_xlim(b, ta - pad, s->tau_end + pad);
    char lab[64];
    snprintf(lab, sizeof lab, "last %d periods, period-%d", last, s->period);
    if (!s->period)
        snprintf(lab, sizeof lab, "last %d periods, no period ≤ %d", last, ANALYSIS_MAX_PERIOD);
    plot_title(b, lab);
}

void fig_phase_size(int nvalues, double *wcm, double *hcm)
{
    (void)wcm;
    if (nvalues > 1)
        *hcm = 1.6 + 4.4 * nvalues; /* four rows and a caption fit a page (19.2 cm) */
}

int fig_phase(fig_request *q, fig_result *out)
{
    int rows = q->nvalues ? q->nvalues : 1;
    plot_figure *f = fig_plot_new(q, rows, 2);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    /* transient in light grey, steady orbit in blue, Poincare points on top */
    fig_phase_style ps = {plot_style_line(PLOT_BLUE, 2.2),
                          plot_style_line(0xBBBBBB, 1.2),
                          plot_style_points(PLOT_VERMILION, 9, 1.0),
                          "steady state",
                          "transient",
                          "Poincaré points, τ = nT",
                          0,
                          1};
    for (int v = 0; v < rows; v++) {
        capsule_params p = q->r.p;
        int st = q->nvalues ? fig_value_params(q, v, &p, out) : FIG_OK;
        steady_summary s;
        trajectory t;
        fig_track k;
        if (!st)
            st = run_track(q, &p, 1, &s, &t, &k, out);
        if (st) {
            plot_free(f);
            return st;
        }
        plot_panel *a = plot_get_panel(f, 2 * v), *b = plot_get_panel(f, 2 * v + 1);
        ps.split = s.tau_start;
        ps.show_transient = 1;
        fig_panel_phase(a, &k, 0, 1, &ps, (const double(*)[4])s.poincare, (size_t)s.npoincare);
        plot_labels(a, FIG_LABEL_THETA, FIG_LABEL_DTHETA);
        if (!q->nvalues) {
            ps.show_transient = 0;
            fig_panel_phase(b, &k, 2, 3, &ps, (const double(*)[4])s.poincare, (size_t)s.npoincare);
            plot_labels(b, FIG_LABEL_X, FIG_LABEL_DX);
            plot_title(a, "driving pendulum");
            plot_title(b, "capsule (steady state)");
            plot_legend(b, PLOT_LEGEND_NONE);
        } else {
            char lab[64];
            fig_value_label(q, v, lab, sizeof lab);
            plot_title(a, lab);
            plot_legend(a, v == 0 ? PLOT_LEGEND_AUTO : PLOT_LEGEND_NONE);
            last_periods(b, q, &p, &k, &s);
        }
        fig_track_free(&k);
        analysis_summary_free(&s);
        traj_free(&t);
    }
    fig_set_caption(q, f, q->nvalues ? q->r.sw.param : -1);
    return fig_add_plot(out, f);
}

int fig_displacement(fig_request *q, fig_result *out)
{
    plot_figure *f = fig_plot_new(q, 1, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *pp = plot_get_panel(f, 0);
    double tmax = 0;
    fig_steady ss = {0};
    for (int v = 0; v < q->nvalues; v++) {
        capsule_params p;
        steady_run r;
        int st = fig_value_params(q, v, &p, out);
        if (!st)
            st = steady_run_of(q, &p, 1, &r, out);
        if (st) {
            plot_free(f);
            return st;
        }
        ss = r.ss;
        track_x_cm(&r.k, &p);
        char lab[128], vl[64], n1[64];
        fig_value_label(q, v, vl, sizeof vl);
        snprintf(lab, sizeof lab, "%s: %s", vl, fig_cm_text(n1, sizeof n1, &p, ss.avg));
        /* solid lines told apart by colour and by their markers (about 12 along each) */
        plot_style ls = plot_style_series(v);
        ls.dash = PLOT_SOLID;
        plot_line(pp, r.k.tau, r.k.y[2], r.k.n, &ls, lab);
        tmax = fmax(tmax, r.k.tau[r.k.n - 1]);
        steady_run_free(&r);
    }
    plot_labels(pp, FIG_LABEL_TAU, "x (cm)");
    plot_xlim(pp, 0, tmax);
    plot_legend(pp, PLOT_LEGEND_AUTO);
    char title[128], w[64];
    snprintf(title, sizeof title, "legend: steady averages, %s", fig_window_text(w, sizeof w, &ss));
    plot_title(pp, title);
    fig_set_caption(q, f, q->r.sw.param);
    return fig_add_plot(out, f);
}

/* One and ten cycles of X - X0 from the start of the recorded window, over the Eq. 36 margin,
 * with the stick intervals behind both: the first cycle is the transient from rest; the steady
 * drift (a separate run over the standard window) is what the capsule keeps doing. */
static void stickslip_panels(plot_figure *f, const fig_request *q, const fig_track *k,
                             const steady_summary *s, const fig_steady *ss, const double *x,
                             const double *y, const double *m)
{
    const capsule_params *p = &q->r.p;
    double T = params_period(p), t0 = s->tau_start;
    int ncyc[2] = {1, q->r.rc.periods < 10 ? q->r.rc.periods : 10};
    for (int c = 0; c < 2; c++) {
        size_t n = 0;
        while (n < k->n && x[n] <= ncyc[c] * T + 1e-9)
            n++;
        plot_panel *up = plot_get_panel(f, c), *dn = plot_get_panel(f, 2 + c);
        fig_panel_stick_bands(up, k, t0, t0, t0 + ncyc[c] * T, 0.55);
        fig_panel_stick_bands(dn, k, t0, t0, t0 + ncyc[c] * T, 0.55);
        plot_style ls = plot_style_line(PLOT_BLUE, 2.4);
        plot_line(up, x, y, n, &ls, "x − x_{0}");
        plot_style ms = plot_style_line(PLOT_GREEN, 2.2);
        plot_line(dn, x, m, n, &ms, "Eq. 36 margin");
        plot_style z = plot_style_line(PLOT_BLACK, 1.3);
        z.dash = PLOT_DASHED;
        plot_hline(dn, 0, &z, NULL);
        plot_xlim(up, 0, ncyc[c] * T);
        plot_xlim(dn, 0, ncyc[c] * T);
        plot_labels(up, "τ − τ_{0}", "x − x_{0} (cm)");
        plot_labels(dn, "τ − τ_{0}", "Eq. 36 margin (units of m g)");
        char tt[160], n1[64], n2[64];
        const char *from = q->r.rc.transient ? "cycle" : "cycle from rest";
        if (c == 0)
            snprintf(tt, sizeof tt, "first %s (transient): %s cm", from,
                     fig_num(n1, sizeof n1, n ? y[n - 1] : 0, 3));
        else {
            fig_cm_text(n2, sizeof n2, p, ss->avg);
            char *per = strstr(n2, " per period");
            if (per)
                snprintf(per, sizeof n2 - (size_t)(per - n2), " per cycle");
            snprintf(tt, sizeof tt, "%d cycles; steady drift %s", ncyc[c], n2);
        }
        plot_title(up, tt);
        if (c == 0)
            snprintf(tt, sizeof tt, "≥ 0: Eq. 36 predicts no sliding");
        else
            snprintf(tt, sizeof tt, "Eq. 36 margin; stuck %.0f%% of these %d cycles",
                     100 * s->stick_fraction, ncyc[1]);
        plot_title(dn, tt);
        plot_legend(up, PLOT_LEGEND_AUTO);
        plot_legend(dn, c == 0 ? PLOT_LEGEND_AUTO : PLOT_LEGEND_NONE);
    }
}

int fig_stickslip(fig_request *q, fig_result *out)
{
    const capsule_params *p = &q->r.p;
    steady_run r;
    int st = steady_run_of(q, p, 0, &r, out);
    if (st)
        return st;
    plot_figure *f = fig_plot_new(q, 2, 2);
    size_t n = r.t.n;
    double *x = malloc((n ? n : 1) * sizeof *x), *y = malloc((n ? n : 1) * sizeof *y),
           *m = malloc((n ? n : 1) * sizeof *m);
    if (f && x && y && m) {
        for (size_t i = 0; i < n; i++) {
            x[i] = r.t.s[i].tau - r.s.tau_start;
            y[i] = (r.t.s[i].y[2] - r.s.X_start) * 100 * p->l;
            m[i] = analytic_eq36_margin(p, r.t.s[i].y, r.t.s[i].thdd);
        }
        stickslip_panels(f, q, &r.k, &r.s, &r.ss, x, y, m);
        char cap[512], cap2[700], w[64];
        fig_caption(&q->r.p, &q->r.rc, -1, -1, cap, sizeof cap);
        char per[32] = "no period found";
        if (r.ss.period)
            snprintf(per, sizeof per, "period %d", r.ss.period);
        snprintf(cap2, sizeof cap2, "%s; steady drift over %s (%s, stuck %.0f%%)", cap,
                 fig_window_text(w, sizeof w, &r.ss), per, 100 * r.ss.stick);
        plot_caption(f, cap2);
        snprintf(out->note, sizeof out->note, "figure %s: stuck %.1f%% of %s (%s)", q->kind,
                 100 * r.ss.stick, w, per);
    } else {
        plot_free(f);
        f = NULL;
    }
    free(x);
    free(y);
    free(m);
    steady_run_free(&r);
    return fig_add_plot(out, f);
}
