/*
 * What the figure builders share (fig.h): results that own their images, runs and --values
 * with their error sentences, numbers with a true minus sign, parameter axis titles and the
 * caption line that names every parameter a figure does not vary.
 */
#include "fig.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "status.h"

int fig_fail(fig_result *out, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out->msg, sizeof out->msg, fmt, ap);
    va_end(ap);
    return status;
}

/* Append one image slot; NULL when out of memory. */
static fig_image *add_image(fig_result *out)
{
    fig_image *ni = realloc(out->img, (size_t)(out->nimg + 1) * sizeof *ni);
    if (!ni)
        return NULL;
    out->img = ni;
    ni[out->nimg] = (fig_image){0};
    return &ni[out->nimg++];
}

plot_figure *fig_plot_new(const fig_request *q, int rows, int cols)
{
    return plot_new_print(q->wcm * PLOT_PT_PER_CM, q->hcm * PLOT_PT_PER_CM, q->dpi, rows, cols);
}

/* A made figure, 2D or 3D, as the next image; freed when there is no room for it. */
static int add_made(fig_result *out, plot_figure *p, fig3d_figure *g)
{
    fig_image *im = p || g ? add_image(out) : NULL;
    if (!im) {
        plot_free(p);
        fig3d_free(g);
        return fig_fail(out, FIG_EFAIL, "figure: out of memory");
    }
    im->plot = p;
    im->fig3d = g;
    return FIG_OK;
}

int fig_add_plot(fig_result *out, plot_figure *f)
{
    return add_made(out, f, NULL);
}

int fig_add_3d(fig_result *out, fig3d_figure *f)
{
    return add_made(out, NULL, f);
}

void fig_result_free(fig_result *out)
{
    for (int i = 0; i < out->nimg; i++) {
        plot_free(out->img[i].plot);
        fig3d_free(out->img[i].fig3d);
    }
    free(out->img);
    out->img = NULL;
    out->nimg = 0;
    if (out->have_sweep)
        sweep_result_free(&out->sweep);
    out->have_sweep = 0;
}

int fig_run(const fig_request *q, const capsule_params *p, const run_config *rc0,
            int record_transient, steady_summary *s, trajectory *t, fig_result *out)
{
    run_config rc = *rc0;
    rc.record_transient = record_transient;
    if (rc.samples <= 0)
        rc.samples = 100;
    traj_init(t);
    int st = analysis_run(p, &rc, NULL, s, t);
    if (st != CAP_OK)
        return fig_fail(out, FIG_EFAIL, "figure %s: the run stopped at tau = %.6g: %s", q->kind,
                        s->status_tau, cap_status_str(st));
    return FIG_OK;
}

int fig_sweep_of(const fig_request *q, const cli_run *r, sweep_result *res, fig_result *out)
{
    int st = q->hooks->sweep(r, res);
    if (st != CAP_OK) {
        sweep_result_free(res);
        return fig_fail(out, FIG_EFAIL, "figure %s: the sweep failed: %s", q->kind,
                        cap_status_str(st));
    }
    return FIG_OK;
}

int fig_sweep(const fig_request *q, fig_result *out)
{
    int st = fig_sweep_of(q, &q->r, &out->sweep, out);
    out->have_sweep = st == FIG_OK;
    return st;
}

int fig_follow_sweep(const fig_request *q, sweep_result *res, fig_result *out)
{
    cli_run r = q->r;
    r.sw.ic = SWEEP_FOLLOW;
    r.sw.direction = SWEEP_BOTH;
    r.sw.run = r.rc;
    return fig_sweep_of(q, &r, res, out);
}

int fig_steady_of(const fig_request *q, const capsule_params *p, fig_steady *s, fig_result *out)
{
    run_config rc = q->r.rc;
    rc.transient = rc.transient > 100 ? rc.transient : 100;
    rc.periods = 100;
    rc.samples = 0;
    rc.record_transient = 0;
    steady_summary sum;
    int st = analysis_run(p, &rc, NULL, &sum, NULL);
    if (st == CAP_OK) {
        s->avg = sum.avg_progression;
        s->from = rc.transient + 1;
        s->to = rc.transient + rc.periods;
        s->period = sum.period;
        s->stick = sum.stick_fraction;
    }
    analysis_summary_free(&sum);
    if (st != CAP_OK)
        return fig_fail(out, FIG_EFAIL, "figure %s: the steady-state run stopped: %s", q->kind,
                        cap_status_str(st));
    return FIG_OK;
}

const char *fig_cm_text(char *buf, size_t len, const capsule_params *p, double avg)
{
    double cm = analysis_cm_per_period(p, avg);
    char n[64];
    if (fabs(cm) < 1e-6)
        snprintf(buf, len, "≈ 0 cm per period");
    else
        snprintf(buf, len, "%s cm per period", fig_num(n, sizeof n, cm, 3));
    return buf;
}

const char *fig_window_text(char *buf, size_t len, const fig_steady *s)
{
    snprintf(buf, len, "periods %d–%d", s->from, s->to);
    return buf;
}

int fig_value_params(const fig_request *q, int i, capsule_params *p, fig_result *out)
{
    *p = q->r.p;
    if (params_set(p, q->r.sw.param, q->values[i]) != CAP_OK)
        return fig_fail(out, FIG_EUSAGE, "figure %s: %s = %g is out of range", q->kind,
                        params_info((size_t)q->r.sw.param)->name, q->values[i]);
    return FIG_OK;
}

void fig_value_label(const fig_request *q, int i, char *buf, size_t len)
{
    char v[64];
    snprintf(buf, len, "%s = %s", params_info((size_t)q->r.sw.param)->symbol,
             fig_num(v, sizeof v, q->values[i], 6));
}

const char *fig_num(char *buf, size_t len, double v, int digits)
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

void fig_param_axis(int k, char *buf, size_t len)
{
    params_axis_label(k, buf, len);
}

void fig_caption(const capsule_params *p, const run_config *rc, int skip, int skip2, char *buf,
                 size_t len)
{
    /* every parameter but the varied ones, joined by ", " */
    int kmu = params_find("mu"), kmp = params_find("mu_p"), kmm = params_find("mu_m");
    int ki = params_find("rho"), kn = params_find("nu"), knp = params_find("nu_p"),
        knm = params_find("nu_m"), kh = params_find("h"), ko = params_find("omega");
#define VARIED(k) (skip == (k) || skip2 == (k))
    char list[256];
    size_t u = 0;
    list[0] = '\0';
#define ADD(...)                                                                                   \
    do {                                                                                           \
        if (u < sizeof list)                                                                       \
            u += (size_t)snprintf(list + u, sizeof list - u, ", " __VA_ARGS__);                    \
    } while (0)
    if (!VARIED(ki))
        ADD("ρ = %g", p->rho);
    if (!VARIED(kn) && !VARIED(knp) && !VARIED(knm)) {
        if (p->nu_p == p->nu_m)
            ADD("ν = %g", p->nu_p);
        else
            ADD("ν_{+} = %g, ν_{−} = %g", p->nu_p, p->nu_m);
    }
    if (!VARIED(kh))
        ADD("h = %g", p->h);
    if (!VARIED(ko))
        ADD("ω = %g", p->omega);
    if (VARIED(kmp))
        ADD("μ_{−} = %g", p->mu_m);
    else if (VARIED(kmm))
        ADD("μ_{+} = %g", p->mu_p);
    else if (!VARIED(kmu)) {
        if (p->mu_p == p->mu_m)
            ADD("μ = %g", p->mu_p);
        else
            ADD("μ_{+} = %g, μ_{−} = %g", p->mu_p, p->mu_m);
    }
#undef ADD
#undef VARIED
    char tr[64];
    if (rc->converge && rc->transient > 0)
        snprintf(tr, sizeof tr, "transient to convergence");
    else
        snprintf(tr, sizeof tr, "%d", rc->transient);
    snprintf(buf, len,
             "λ = %.4g%s; (θ, θ′, X, X′)(0) = (%.4g, %g, %g, %g); %s%s, tol %g; %s + %d periods",
             p->lambda, list, p->theta0, p->dtheta0, p->X0, p->dX0,
             rc->opt.method ? rc->opt.method->name : "dop853",
             p->equations == EQUATIONS_EQ18 ? " (Eq. 18 as printed, Sign mode)"
             : p->friction == FRICTION_SIGN ? " (Sign mode)"
                                            : "",
             rc->opt.tol, tr, rc->periods);
}

const char *fig_window(const run_config *rc, char *buf, size_t len)
{
    if (rc->converge && rc->transient > 0)
        snprintf(buf, len, "averages over the %d periods after each run's transient", rc->periods);
    else
        snprintf(buf, len, "averages over periods %d–%d of each run", rc->transient + 1,
                 rc->transient + rc->periods);
    return buf;
}

void fig_set_caption(const fig_request *q, plot_figure *f, int skip)
{
    char c[512];
    fig_caption(&q->r.p, &q->r.rc, skip, -1, c, sizeof c);
    plot_caption(f, c);
}

int fig_map_of(const fig_request *q, int stability, map_result *mr, fig_result *out)
{
    map_config c;
    memset(&c, 0, sizeof c);
    c.x = q->x;
    c.y = q->y;
    c.threads = q->r.sw.threads > 0 ? q->r.sw.threads : cli_cores();
    c.run = q->r.rc;
    c.run.samples = 0;
    c.stability = stability;
    int st = map_run(&q->r.p, &c, mr, q->hooks->progress, q->hooks->user);
    if (st == CAP_OK)
        return FIG_OK;
    map_result_free(mr);
    return fig_fail(out, FIG_EFAIL, "figure %s: the map failed: %s", q->kind, cap_status_str(st));
}
