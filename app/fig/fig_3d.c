/*
 * The 3D figure kinds (render/fig3d: an OSMesa image labelled with Cairo), returned as kept
 * 3D figures for the command to write: the time-contained phase diagram X' against X and tau
 * (the paper's Figs. 5, 10), the average progression over a two-parameter grid as a shaded
 * surface (core/map.c on all cores), and the mechanism at one instant or as frames over the
 * run's last period.
 */
#include "fig.h"
#include "fig_panel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"
#include "model.h"
#include "status.h"

void fig_phase3d_size(int nvalues, double *wcm, double *hcm)
{
    if (nvalues > 1) {
        *wcm = FIG_PAGE_CM;
        *hcm = 0.8 + 6.6 * ((nvalues + 1) / 2);
    }
}

/* One panel of the phase diagram: the run of p as (tau, X, X'), its title. */
static int phase3d_panel(const fig_request *q, int v, double (**pts)[3], fig3d_curve *curve,
                         char *title, size_t tlen, fig_result *out)
{
    capsule_params p = q->r.p;
    int st = q->nvalues ? fig_value_params(q, v, &p, out) : FIG_OK;
    if (st)
        return st;
    steady_summary s;
    trajectory t;
    fig_steady ss;
    if ((st = fig_steady_of(q, &p, &ss, out)))
        return st;
    st = fig_run(q, &p, &q->r.rc, 1, &s, &t, out);
    if (!st && !(*pts = malloc((t.n ? t.n : 1) * sizeof **pts)))
        st = fig_fail(out, FIG_EFAIL, "figure %s: out of memory", q->kind);
    if (!st) {
        double T = params_period(&p), tau_tr = q->r.rc.transient * T;
        /* X less the steady drift (l per unit tau), so the motion fills the box instead of a
         * band along its diagonal */
        double v_drift = q->raw_x ? 0 : ss.avg / T;
        size_t n0 = 0;
        for (size_t i = 0; i < t.n; i++) {
            (*pts)[i][0] = t.s[i].tau;
            (*pts)[i][1] = t.s[i].y[2] - v_drift * t.s[i].tau;
            (*pts)[i][2] = t.s[i].y[3];
            if (t.s[i].tau < tau_tr - 1e-9)
                n0 = i + 1;
        }
        *curve = (fig3d_curve){(const double(*)[3]) * pts, t.n, n0, PLOT_BLUE};
        char vl[96] = "", n1[64], w[64];
        if (q->nvalues)
            fig_value_label(q, v, vl, sizeof vl);
        snprintf(title, tlen, "%s%s%s (steady, %s)", vl, q->nvalues ? ": " : "",
                 fig_cm_text(n1, sizeof n1, &p, ss.avg), fig_window_text(w, sizeof w, &ss));
    }
    analysis_summary_free(&s);
    traj_free(&t);
    return st;
}

int fig_phase3d(fig_request *q, fig_result *out)
{
    int nv = q->nvalues ? q->nvalues : 1;
    fig3d_panel panels[FIG_MAX_VALUES];
    fig3d_curve curves[FIG_MAX_VALUES];
    double(*pts[FIG_MAX_VALUES])[3];
    char titles[FIG_MAX_VALUES][160];
    memset(pts, 0, sizeof pts);
    int st = FIG_OK;
    for (int v = 0; v < nv && !st; v++) {
        st = phase3d_panel(q, v, &pts[v], &curves[v], titles[v], sizeof titles[v], out);
        panels[v] = (fig3d_panel){&curves[v], 1, titles[v]};
    }
    if (!st) {
        char cap[512], cap2[720];
        fig_caption(&q->r.p, &q->r.rc, q->nvalues ? q->r.sw.param : -1, -1, cap, sizeof cap);
        snprintf(cap2, sizeof cap2, "%s; first %d periods (transient) lighter%s", cap,
                 q->r.rc.transient,
                 q->raw_x ? ""
                          : "; X less the steady drift v̄τ of the title's average, so the box "
                            "holds the motion, not the drift");
        fig3d_phase_spec sp = {
            panels,       nv,    FIG_LABEL_TAU, q->raw_x ? FIG_LABEL_X : "X − v̄τ",
            FIG_LABEL_DX, q->az, q->el,         cap2,
            q->w,         q->h,  q->dpi};
        st = fig_add_3d(out, fig3d_phase_new(&sp));
    }
    for (int v = 0; v < nv; v++)
        free(pts[v]);
    return st;
}

/* The edges of the surface's grid that join two points of one motion (fig_same_motion): the
 * masks of fig3d_surface_spec, or NULL when out of memory; how many edges were cut. */
static size_t surface_joins(const map_result *m, unsigned char **jx, unsigned char **jy)
{
    size_t nx = (size_t)m->nx, ny = (size_t)m->ny, cut = 0;
    *jx = malloc((nx - 1) * ny);
    *jy = malloc(nx * (ny - 1));
    if (!*jx || !*jy) {
        free(*jx);
        free(*jy);
        *jx = *jy = NULL;
        return 0;
    }
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            const map_point *a = &m->pts[j * nx + i];
            for (int d = 0; d < 2; d++) {
                if ((d == 0 && i + 1 == nx) || (d == 1 && j + 1 == ny))
                    continue;
                const map_point *b = d == 0 ? a + 1 : a + nx;
                /* runs without a period join each other, as in a sweep's line */
                int ok = a->s.status == CAP_OK && b->s.status == CAP_OK &&
                         ((a->s.period <= 0 && b->s.period <= 0) ||
                          fig_same_motion(a->s.period, a->s.theta_min, a->s.theta_max, b->s.period,
                                          b->s.theta_min, b->s.theta_max));
                /* edges at a stopped run are holes anyway: count only the cuts between values */
                cut += !ok && a->s.status == CAP_OK && b->s.status == CAP_OK;
                if (d == 0)
                    (*jx)[j * (nx - 1) + i] = (unsigned char)ok;
                else
                    (*jy)[j * nx + i] = (unsigned char)ok;
            }
        }
    return cut;
}

int fig_surface(fig_request *q, fig_result *out)
{
    map_result m;
    int st = fig_map_of(q, 0, &m, out);
    if (st != FIG_OK)
        return st;
    size_t n = (size_t)m.nx * (size_t)m.ny, failed = 0;
    double *z = malloc(n * sizeof *z);
    if (!z) {
        map_result_free(&m);
        return fig_fail(out, FIG_EFAIL, "figure surface: out of memory");
    }
    for (size_t k = 0; k < n; k++) {
        z[k] = m.pts[k].s.status == CAP_OK ? m.pts[k].s.avg_progression : NAN;
        failed += m.pts[k].s.status != CAP_OK;
    }
    unsigned char *jx, *jy;
    size_t cut = surface_joins(&m, &jx, &jy);
    if (!jx) {
        free(z);
        map_result_free(&m);
        return fig_fail(out, FIG_EFAIL, "figure surface: out of memory");
    }
    char xl[96], yl[96], cap[512], cap2[900], title[200], win[96];
    fig_param_axis(q->x.param, xl, sizeof xl);
    fig_param_axis(q->y.param, yl, sizeof yl);
    fig_caption(&q->r.p, &q->r.rc, q->x.param, q->y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2,
             "%s; grid %d x %d%s; %s; the surface joins only "
             "neighbours on one motion (the same period, not its mirror image): gaps are jumps "
             "between motions%s",
             cap, m.nx, m.ny, failed ? " (holes: runs that stopped)" : "",
             fig_window(&q->r.rc, win, sizeof win), cut ? "" : " (none here)");
    snprintf(title, sizeof title,
             "average progression over %s and %s, each point from the initial state",
             params_info((size_t)q->x.param)->symbol, params_info((size_t)q->y.param)->symbol);
    fig3d_surface_spec sp = {
        z,         m.nx,    m.ny,  q->x.from, q->x.to,
        q->y.from, q->y.to, xl,    yl,        "average progression (l per period)",
        title,     cap2,    q->az, q->el,     q->w,
        q->h,      q->dpi,  1,     jx,        jy};
    st = fig_add_3d(out, fig3d_surface_new(&sp));
    free(jx);
    free(jy);
    if (failed)
        snprintf(out->note, sizeof out->note, "figure surface: %zu of %zu points stopped early",
                 failed, n);
    free(z);
    map_result_free(&m);
    return st;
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

/* The mechanism at tau, the ground drawn around view_X. */
static int mech_frame(const fig_request *q, const trajectory *t, double tau, double view_X,
                      fig_result *out)
{
    double y[4];
    int ph;
    state_at(t, tau, y, &ph);
    int exact = q->r.p.friction == FRICTION_EXACT;
    char title[256], n1[32], n2[32], n3[32], cap[600];
    snprintf(title, sizeof title, "τ = %s,  θ = %s rad,  X = %s l:  %s",
             fig_num(n1, sizeof n1, tau, 5), fig_num(n2, sizeof n2, y[0], 3),
             fig_num(n3, sizeof n3, y[2], 4),
             exact && ph == PHASE_STICK ? "stuck"
             : ph == PHASE_FWD          ? "slipping forward"
             : ph == PHASE_BWD          ? "slipping backward"
                                        : "slipping");
    char cap0[512];
    fig_caption(&q->r.p, &q->r.rc, -1, -1, cap0, sizeof cap0);
    snprintf(cap, sizeof cap, "%.400s; body green: slipping, amber: stuck", cap0);
    fig3d_mech_spec sp = {
        y[0], y[2],  exact && ph == PHASE_STICK, view_X, title, cap, q->az, q->el, q->w,
        q->h, q->dpi};
    return fig_add_3d(out, fig3d_mechanism_new(&sp));
}

int fig_mechanism(fig_request *q, fig_result *out)
{
    double T = params_period(&q->r.p);
    int at_tau = !isnan(q->tau);
    if (at_tau && q->frames)
        return fig_fail(out, FIG_EUSAGE, "figure mechanism: give --tau or --frames, not both");
    run_config rc = q->r.rc;
    if (at_tau) {
        rc.transient = 0;
        rc.periods = (int)ceil(q->tau / T + 1e-9);
        if (rc.periods < 1)
            rc.periods = 1;
    } else {
        rc.periods = 1;
    }
    rc.samples = 400;
    steady_summary s;
    trajectory t;
    int st = fig_run(q, &q->r.p, &rc, 1, &s, &t, out);
    if (!st && t.n == 0)
        st = fig_fail(out, FIG_EFAIL, "figure mechanism: the run recorded no samples");
    if (!st) {
        double t_end = t.s[t.n - 1].tau;
        if (!q->frames) {
            double tau = at_tau ? q->tau : t_end;
            double y[4];
            int ph;
            state_at(&t, tau, y, &ph);
            st = mech_frame(q, &t, tau, y[2], out);
        } else {
            /* one period ending at the end of the run, the view fixed on its mean X */
            double t0 = t_end - T, xm = 0;
            for (int k = 0; k < 16; k++) {
                double y[4];
                int ph;
                state_at(&t, t0 + T * k / 16, y, &ph);
                xm += y[2] / 16;
            }
            out->numbered = 1;
            for (int k = 0; k < q->frames && !st; k++)
                st = mech_frame(q, &t, t0 + T * k / q->frames, xm, out);
        }
    }
    analysis_summary_free(&s);
    traj_free(&t);
    return st;
}
