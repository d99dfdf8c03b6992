/*
 * The curves figure (capsule figure curves): the two-parameter continuation's curves
 * (core/curve.c) over a map of the same plane. Panel (a) classes every cell of the map by its
 * run's steady state, as the regions the curves bound: forward or backward progression, no
 * drift (the attractor is its own mirror image), each hatched where the capsule sticks part of
 * the period, chaotic (largest exponent above 0.005 per unit tau), and runs that stopped
 * (lift-off); panel (b) classes the cells by the largest Lyapunov exponent. Both carry the
 * curves, one colour and dash per kind, their codimension-two points as black diamonds named
 * beside them, and the line Q = start2 on which the branch in P was followed.
 *
 * fig_curves_draw draws given results (a map and a curve result), so the report and the
 * explorer can draw what they ran themselves.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "curve_cli.h"
#include "stability.h"
#include "status.h"

/* |average progression| below this, l per period, is no drift (a symmetric orbit's is ~1e-12) */
#define NO_DRIFT 1e-6

/* A colour c mixed with white: f of c. */
static unsigned tint(unsigned c, double f)
{
    unsigned r = (c >> 16) & 255, g = (c >> 8) & 255, b = c & 255;
    r = (unsigned)lround(255 - f * (255 - (double)r));
    g = (unsigned)lround(255 - f * (255 - (double)g));
    b = (unsigned)lround(255 - f * (255 - (double)b));
    return (r << 16) | (g << 8) | b;
}

/* A class of cells: colour, hatch, label. */
typedef struct cell_class {
    unsigned color;
    double f; /* the tint */
    int hatch;
    const char *label;
} cell_class;

enum { R_FWD, R_FWD_S, R_BWD, R_BWD_S, R_SYM, R_SYM_S, R_CHAOS, R_STOP, R_N };
static const cell_class regions[R_N] = {
    {PLOT_BLUE, 0.30, PLOT_HATCH_NONE, "forward progression"},
    {PLOT_BLUE, 0.30, PLOT_HATCH_DIAG, "forward, sticking part of the period"},
    {PLOT_VERMILION, 0.35, PLOT_HATCH_NONE, "backward progression"},
    {PLOT_VERMILION, 0.35, PLOT_HATCH_DIAG, "backward, sticking"},
    {PLOT_GREY, 0.20, PLOT_HATCH_HORIZ, "no drift: a self-symmetric orbit"},
    {PLOT_GREY, 0.20, PLOT_HATCH_CROSS, "no drift, sticking"},
    {PLOT_ORANGE, 0.55, PLOT_HATCH_BACK, "chaotic (λ_{max} > 0.005)"},
    {PLOT_BLACK, 0.55, PLOT_HATCH_NONE, "run stopped (lift-off)"},
};

enum { L_NEG, L_SMALL, L_ZERO, L_POS, L_STOP, L_N };
static const cell_class exponents[L_N] = {
    {PLOT_BLUE, 0.30, PLOT_HATCH_NONE, "λ_{max} < −0.05"},
    {PLOT_SKY, 0.35, PLOT_HATCH_DIAG, "−0.05 ≤ λ_{max} < −0.005"},
    {PLOT_ORANGE, 0.40, PLOT_HATCH_HORIZ, "|λ_{max}| ≤ 0.005"},
    {PLOT_VERMILION, 0.55, PLOT_HATCH_BACK, "λ_{max} > 0.005: chaotic"},
    {PLOT_BLACK, 0.55, PLOT_HATCH_NONE, "run stopped (lift-off)"},
};

static int region_of(const map_point *pt)
{
    if (pt->s.status != CAP_OK)
        return R_STOP;
    if (pt->lyapunov_max > FIG_LYAP_ZERO)
        return R_CHAOS;
    int stick = pt->s.stick_fraction > 1e-9;
    if (pt->s.avg_progression > NO_DRIFT)
        return stick ? R_FWD_S : R_FWD;
    if (pt->s.avg_progression < -NO_DRIFT)
        return stick ? R_BWD_S : R_BWD;
    return stick ? R_SYM_S : R_SYM;
}

static int exponent_of(const map_point *pt)
{
    if (pt->s.status != CAP_OK || isnan(pt->lyapunov_max))
        return L_STOP;
    double l = pt->lyapunov_max;
    return l < -0.05 ? L_NEG : l < -FIG_LYAP_ZERO ? L_SMALL : l <= FIG_LYAP_ZERO ? L_ZERO : L_POS;
}

/* The step of a map's grid across (axis 0) or along (1): in ln on a log grid (plot_tiles). */
static double grid_step(const map_result *mr, int axis, int log_spaced)
{
    size_t k = axis ? (size_t)mr->nx : 1;
    if ((axis ? mr->ny : mr->nx) < 2)
        return log_spaced ? 0.1 : 1.0;
    double a = axis ? mr->pts[0].y : mr->pts[0].x, b = axis ? mr->pts[k].y : mr->pts[k].x;
    return log_spaced ? fabs(log(b / a)) : fabs(b - a);
}

/* The cells of mr in classes cls (count n) by classify, as tiles; the counts into counts. */
static int tiles(const fig_request *q, plot_panel *pp, const map_result *mr, const cell_class *cls,
                 int n, int (*classify)(const map_point *), int *counts)
{
    size_t m = (size_t)mr->nx * (size_t)mr->ny;
    double *x = malloc(m * sizeof *x), *y = malloc(m * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return -1;
    }
    double dx = grid_step(mr, 0, q->x_spacing), dy = grid_step(mr, 1, q->y_spacing);
    for (int k = 0; k < n; k++) {
        size_t np = 0;
        for (size_t i = 0; i < m; i++)
            if (classify(&mr->pts[i]) == k) {
                x[np] = mr->pts[i].x;
                y[np++] = mr->pts[i].y;
            }
        counts[k] = (int)np;
        plot_style s = plot_style_line(tint(cls[k].color, cls[k].f), 0.8);
        char lab[160];
        snprintf(lab, sizeof lab, "%s (%zu)", cls[k].label, np);
        if (np)
            plot_tiles(pp, x, y, np, dx, dy, &s, cls[k].hatch, lab);
    }
    free(x);
    free(y);
    return 0;
}

/* The look of a kind of curve: colour, dash, width (half-points). */
static plot_style curve_style(int kind)
{
    static const struct {
        unsigned color;
        int dash;
        double width;
    } look[CURVE_NKINDS] = {
        [CURVE_FOLD] = {PLOT_BLACK, PLOT_DOTTED, 3.0},
        [CURVE_PD] = {PLOT_PURPLE, PLOT_DASHED, 3.0},
        [CURVE_PITCHFORK] = {PLOT_BLACK, PLOT_SOLID, 3.5},
        [CURVE_TORUS] = {PLOT_GREEN, PLOT_DOTTED, 3.0},
        [CURVE_STICK] = {PLOT_VERMILION, PLOT_DASHED, 3.0},
        [CURVE_GRAZE] = {PLOT_PURPLE, PLOT_DOTTED, 3.0},
        [CURVE_REVERSAL] = {PLOT_ORANGE, PLOT_DASHDOT, 3.0},
        [CURVE_LIFTOFF] = {PLOT_GREY, PLOT_SOLID, 3.5},
        [CURVE_ZERO] = {PLOT_BLUE, PLOT_SOLID, 3.0},
        [CURVE_OPTIMUM] = {PLOT_GREEN, PLOT_DASHDOT, 3.0},
    };
    plot_style s = plot_style_line(look[kind].color, look[kind].width);
    s.dash = look[kind].dash;
    return s;
}

/* The curves of cr on a panel (labelled once per kind when label), their codimension-two points
 * named; how many such points. */
static int draw_curves(plot_panel *pp, const curve_result *cr, int label, double xlo, double xhi,
                       double ylo, double yhi)
{
    int seen[CURVE_NKINDS] = {0}, ncd2 = 0;
    for (size_t k = 0; k < cr->ncv; k++) {
        const curve_curve *cv = &cr->cv[k];
        double *x = malloc(cv->npts * sizeof *x), *y = malloc(cv->npts * sizeof *y);
        if (!x || !y) {
            free(x);
            free(y);
            return ncd2;
        }
        for (size_t i = 0; i < cv->npts; i++) {
            x[i] = cv->pts[i].p;
            y[i] = cv->pts[i].q;
        }
        plot_style s = curve_style(cv->kind);
        char lab[96];
        snprintf(lab, sizeof lab, "%s curve", curve_kind_name(cv->kind));
        plot_line(pp, x, y, cv->npts, &s, label && !seen[cv->kind]++ ? lab : NULL);
        free(x);
        free(y);
    }
    /* a marker per kind of point, named in the legend; the name beside the first of a group */
    static const struct {
        int marker;
        const char *label;
    } marks[] = {{PLOT_MARK_DIAMOND, "where two curves meet"},
                 {PLOT_MARK_TRIANGLE, "cusp"},
                 {PLOT_MARK_CROSS, "the condition degenerates"},
                 {PLOT_MARK_CIRCLE, "other codimension-two points"}};
    int shown[4] = {0};
    double named[64][2];
    int nnamed = 0;
    for (size_t k = 0; k < cr->ncv; k++)
        for (size_t i = 0; i < cr->cv[k].nsp; i++) {
            const curve_special *sp = &cr->cv[k].sp[i];
            int m = sp->kind == CD2_MEETS        ? 0
                    : sp->kind == CD2_CUSP       ? 1
                    : sp->kind == CD2_DEGENERATE ? 2
                                                 : 3;
            plot_style d = plot_style_points(PLOT_BLACK, m == 2 ? 11 : 9, 0.9);
            d.marker = marks[m].marker;
            d.width = 2.0;
            plot_points(pp, &sp->p, &sp->q, 1, &d, label && !shown[m]++ ? marks[m].label : NULL);
            ncd2++;
            int near = 0;
            for (int j = 0; j < nnamed && !near; j++)
                near = fabs(named[j][0] - sp->p) < 0.2 * (xhi - xlo) &&
                       fabs(named[j][1] - sp->q) < 0.04 * (yhi - ylo);
            if (near || nnamed >= 64)
                continue;
            named[nnamed][0] = sp->p;
            named[nnamed++][1] = sp->q;
            char name[64];
            if (sp->kind == CD2_MEETS)
                snprintf(name, sizeof name, "meets %s",
                         sp->other >= 0 ? curve_kind_name(sp->other) : "a sequence change");
            else
                snprintf(name, sizeof name, "%s", curve_cd2_name(sp->kind));
            /* on the side with room: left of points in the right third of the box */
            int left = sp->p > xlo + 0.66 * (xhi - xlo);
            plot_text(pp, sp->p, sp->q, left ? -8.0 - 5.0 * (double)strlen(name) : 6.0, -5.0, name);
        }
    return ncd2;
}

int fig_curves_draw(const fig_request *q, const map_result *mr, const curve_result *cr,
                    double start2, fig_result *out)
{
    plot_figure *f = fig_plot_new(q, 2, 1);
    if (!f)
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    int reg[R_N], lyap[L_N];
    if (tiles(q, a, mr, regions, R_N, region_of, reg) ||
        tiles(q, b, mr, exponents, L_N, exponent_of, lyap)) {
        plot_free(f);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory", q->kind);
    }
    double dx = grid_step(mr, 0, q->x_spacing), dy = grid_step(mr, 1, q->y_spacing);
    double xlo = fmin(q->x.from, q->x.to), xhi = fmax(q->x.from, q->x.to);
    double ylo = fmin(q->y.from, q->y.to), yhi = fmax(q->y.from, q->y.to);
    /* the box holds the outer cells whole */
    xlo = q->x_spacing ? xlo * exp(-0.5 * dx) : xlo - 0.5 * dx;
    xhi = q->x_spacing ? xhi * exp(0.5 * dx) : xhi + 0.5 * dx;
    ylo = q->y_spacing ? ylo * exp(-0.5 * dy) : ylo - 0.5 * dy;
    yhi = q->y_spacing ? yhi * exp(0.5 * dy) : yhi + 0.5 * dy;
    int ncd2 = draw_curves(a, cr, 1, xlo, xhi, ylo, yhi);
    draw_curves(b, cr, 0, xlo, xhi, ylo, yhi);
    plot_style st = plot_style_line(PLOT_GREY, 1.5);
    st.dash = PLOT_DASHED;
    const param_info *ex = params_info((size_t)q->x.param), *ey = params_info((size_t)q->y.param);
    char lab[160], xl[96], yl[96];
    snprintf(lab, sizeof lab, "the branch in %s, followed at %s = %.4g", ex->symbol, ey->symbol,
             start2);
    plot_hline(a, start2, &st, lab);
    plot_hline(b, start2, &st, NULL);
    /* the parameter set's own P: the line a sweep in Q at that P follows */
    double p0 = params_get(&q->r.p, q->x.param);
    if (p0 > xlo && p0 < xhi) {
        plot_style sv = plot_style_line(PLOT_GREY, 1.5);
        sv.dash = PLOT_DOTTED;
        snprintf(lab, sizeof lab, "%s = %.4g, the parameter set's own", ex->symbol, p0);
        plot_vline(a, p0, &sv, lab);
        plot_vline(b, p0, &sv, NULL);
    }
    fig_param_axis(q->x.param, xl, sizeof xl);
    fig_param_axis(q->y.param, yl, sizeof yl);
    plot_panel *pp[2] = {a, b};
    for (int k = 0; k < 2; k++) {
        plot_labels(pp[k], xl, yl);
        plot_xlog(pp[k], q->x_spacing == SWEEP_LOG);
        plot_ylog(pp[k], q->y_spacing == SWEEP_LOG);
        plot_xlim(pp[k], xlo, xhi);
        plot_ylim(pp[k], ylo, yhi);
        plot_legend(pp[k], PLOT_LEGEND_OUTSIDE);
    }
    plot_title(a, "regions of the map (each cell a run) and the curves that bound them");
    plot_title(b, "largest Lyapunov exponent (per unit τ) and the same curves");
    plot_letters(f, 1);
    char cap[512], cap2[800];
    fig_caption(&q->r.p, &q->r.rc, q->x.param, q->y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2,
             "%s; grid %d x %d; curves by two-parameter continuation from the branch in %s at "
             "%s = %.4g; exponent of a periodic cell ln|μ₁|/(KT) from its largest Floquet "
             "multiplier, of the others by Benettin's method over %d periods",
             cap, mr->nx, mr->ny, ex->symbol, ey->symbol, start2, q->r.rc.periods);
    plot_caption(f, cap2);
    double all = (double)mr->nx * (double)mr->ny / 100.0;
    snprintf(out->note, sizeof out->note,
             "figure %s: %zu curves, %d codimension-two points; cells: %d forward, %d backward, "
             "%d no drift, %d chaotic, %d stopped; largest exponent of the %d cells: %.1f%% "
             "periodic (below -0.005), %.1f%% within 0.005 of zero, %.1f%% chaotic (above 0.005), "
             "%.1f%% stopped (lift-off)",
             q->kind, cr->ncv, ncd2, reg[R_FWD] + reg[R_FWD_S], reg[R_BWD] + reg[R_BWD_S],
             reg[R_SYM] + reg[R_SYM_S], reg[R_CHAOS], reg[R_STOP], mr->nx * mr->ny,
             (lyap[L_NEG] + lyap[L_SMALL]) / all, lyap[L_ZERO] / all, lyap[L_POS] / all,
             lyap[L_STOP] / all);
    return fig_add_plot(out, f);
}

static int cancel_never(void *user, const curve_result *r)
{
    (void)user;
    (void)r;
    return 0;
}

int fig_curves(fig_request *q, fig_result *out)
{
    if (q->r.p.friction == FRICTION_SIGN)
        return fig_fail(out, FIG_EUSAGE, "figure %s: needs friction=exact", q->kind);
    cli_run r = q->r;
    r.sw.param = q->x.param;
    r.sw.from = q->x.from;
    r.sw.to = q->x.to;
    r.have_sweep_param = 1;
    int kind = q->cont_curve_name ? curve_kind_find(q->cont_curve_name) : -1;
    if (q->cont_curve_name && kind < 0)
        return fig_fail(out, FIG_EUSAGE,
                        "figure %s: --curve: '%s' is not a kind of curve (fold, period-doubling, "
                        "pitchfork, torus, stick-onset, graze, reversal, lift-off, zero, optimum)",
                        q->kind, q->cont_curve_name);
    cont_cli_opts o = {.period = q->cont_period, .step_max = q->cont_step_max};
    curve_cli_opts co = {q->y.param, q->y.from, q->y.to, kind};
    char msg[500];
    if (curve_cli_work_text(&r, &o, &co, msg, sizeof msg))
        return fig_fail(out, FIG_EUSAGE, "figure %s: %s", q->kind, msg);
    map_result mr;
    int st = fig_map_of(q, STABILITY_FLOQUET, &mr, out);
    if (st != FIG_OK)
        return st;
    curve_result cr;
    cont_cli_start start;
    if (curve_cli_run(&r, &o, &co, cancel_never, NULL, &cr, &start, msg, sizeof msg) != CAP_OK) {
        map_result_free(&mr);
        curve_result_free(&cr);
        return fig_fail(out, FIG_EFAIL, "figure %s: %s", q->kind, msg);
    }
    st = fig_curves_draw(q, &mr, &cr, curve_cli_start2(&r, &co), out);
    map_result_free(&mr);
    curve_result_free(&cr);
    return st;
}
