/*
 * The continuation figure (capsule figure continuation): the branches of core/continue.c over
 * the brute-force sweeps that follow the attractor up and down (core/sweep.c), (a) the theta of
 * each orbit at tau = nT and (b) its average progression against the parameter. A branch is a
 * solid line where its orbit is stable and a dashed one where it is not, in the colour of its
 * kind: self-symmetric orbits (no progression), mirror images (with --mirror) and the branches
 * born at period doublings each have theirs; each kind of special point has its marker and
 * fill, named in the legend in plain words (with where it is, when once and short).
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont_cli.h"
#include "status.h"

/* How each kind of special point is marked, by kind (enum cont_kind), and its name in the
 * legend: every kind a shape and fill of its own (greyscale), the kinds a figure usually shows
 * together (the optimum, the pitchfork and the changes of the motion's stick and slip) in
 * colours of their own too. */
static const struct {
    int marker, open;
    unsigned color;
    const char *label;
} marks[CONT_NKINDS] = {
    [CONT_FOLD] = {PLOT_MARK_TRIANGLE, 0, PLOT_VERMILION, "fold"},
    [CONT_PD] = {PLOT_MARK_SQUARE, 0, PLOT_GREEN, "period doubling"},
    [CONT_TORUS] = {PLOT_MARK_DIAMOND, 1, PLOT_PURPLE, "torus bifurcation"},
    [CONT_PITCHFORK] = {PLOT_MARK_DIAMOND, 0, PLOT_BLUE, "pitchfork"},
    [CONT_BRANCH_POINT] = {PLOT_MARK_TRIANGLE_DOWN, 1, PLOT_BLUE, "branch point"},
    [CONT_STICK] = {PLOT_MARK_CIRCLE, 1, PLOT_VERMILION, "stick onset"},
    [CONT_GRAZE_BAND] = {PLOT_MARK_TRIANGLE_DOWN, 0, PLOT_ORANGE, "stuck interval splits"},
    [CONT_REVERSAL] = {PLOT_MARK_SQUARE, 1, PLOT_GREEN, "X′ touches 0 in a slide"},
    [CONT_SEQUENCE] = {PLOT_MARK_PLUS, 0, PLOT_VERMILION, "other stick-slip change"},
    [CONT_OPTIMUM] = {PLOT_MARK_CIRCLE, 0, PLOT_BLACK, "extremum of progression"},
    [CONT_LIFTOFF] = {PLOT_MARK_CROSS, 0, PLOT_BLACK, "lift-off: branch ends"},
    [CONT_DELTA] = {PLOT_MARK_TRIANGLE, 1, PLOT_PURPLE, "Δ = 0: branch ends"},
};
/* The order of the legend: the bifurcations, the changes of stick and slip, the rest. */
static const int mark_order[CONT_NKINDS] = {
    CONT_FOLD,       CONT_PITCHFORK, CONT_BRANCH_POINT, CONT_PD,      CONT_TORUS,   CONT_STICK,
    CONT_GRAZE_BAND, CONT_REVERSAL,  CONT_SEQUENCE,     CONT_OPTIMUM, CONT_LIFTOFF, CONT_DELTA};
/* Legend labels up to this many bytes keep three columns of entries at a page's width. */
#define LABEL_MAX 32

/* The colour of a branch: self-symmetric orbits blue, mirror images purple, the first one's
 * period black, twice it green, longer ones orange. */
static unsigned branch_color(const cont_result *res, const cont_branch *b)
{
    if (b->symmetric)
        return PLOT_BLUE;
    if (b->mirror_of >= 0)
        return PLOT_PURPLE;
    int K0 = res->nbr ? res->br[0].period : 1;
    return b->period == K0 ? PLOT_BLACK : b->period == 2 * K0 ? PLOT_GREEN : PLOT_ORANGE;
}

/* One quantity of a branch (what = 0..K-1: theta at section j; what = -1: the progression)
 * as two lines: the segments between two stable points solid (named label), the others dashed. */
static int branch_lines(plot_panel *pp, const cont_branch *b, int what, unsigned color,
                        const char *label)
{
    size_t n = b->npts;
    double *x = malloc((3 * n + 1) * sizeof *x), *y = malloc((3 * n + 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return PLOT_ENOMEM;
    }
    for (int stable = 1; stable >= 0; stable--) {
        size_t m = 0;
        int open = 0;
        for (size_t i = 0; i + 1 < n; i++) {
            int seg = b->pts[i].stable && b->pts[i + 1].stable;
            if (seg != stable) {
                if (open)
                    x[m] = y[m] = NAN, m++;
                open = 0;
                continue;
            }
            for (size_t j = open ? i + 1 : i; j <= i + 1; j++) {
                const cont_point *p = &b->pts[j];
                x[m] = p->param;
                y[m++] = what < 0 ? p->progression : p->theta_sec[what];
            }
            open = 1;
        }
        plot_style s = plot_style_line(color, stable ? 1.6 : 1.3);
        s.dash = stable ? PLOT_SOLID : PLOT_DASHED;
        plot_line(pp, x, y, m, &s, stable ? label : NULL);
    }
    free(x);
    free(y);
    return PLOT_OK;
}

/* The sweep's Poincare thetas (what = 0) or progressions (1) of one direction as dots. */
static int sweep_dots(plot_panel *pp, const sweep_result *res, int dir, int what, const char *lab)
{
    size_t cap = 1;
    for (size_t i = 0; i < res->n; i++)
        cap += what ? 1 : (size_t)res->pts[i].npoincare;
    double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return PLOT_ENOMEM;
    }
    size_t m = 0;
    for (size_t i = 0; i < res->n; i++) {
        const sweep_point *pt = &res->pts[i];
        if (pt->dir != dir || pt->s.status != CAP_OK)
            continue;
        if (what) {
            x[m] = pt->value;
            y[m++] = pt->s.avg_progression;
        } else {
            for (int k = 0; k < pt->npoincare; k++) {
                x[m] = pt->value;
                y[m++] = pt->theta_poincare[k];
            }
        }
    }
    plot_style s = plot_style_points(dir > 0 ? PLOT_SKY : PLOT_GREY, dir > 0 ? 6.5 : 4.5, 0.6);
    s.marker = dir > 0 ? PLOT_MARK_CIRCLE : PLOT_MARK_SQUARE;
    plot_points(pp, x, y, m, &s, lab);
    free(x);
    free(y);
    return PLOT_OK;
}

/* The special points of every branch on both panels, one legend entry per kind (with where,
 * when the branches not mirrored have one). */
static void special_marks(plot_panel *a, plot_panel *b, const cont_result *res, int param)
{
    for (int o = 0; o < CONT_NKINDS; o++) {
        int k = mark_order[o];
        double xs[64], ya[64], yb[64], where[2];
        size_t n = 0, nw = 0;
        for (size_t bi = 0; bi < res->nbr; bi++) {
            const cont_branch *br = &res->br[bi];
            for (size_t i = 0; i < br->nsp && n < 64; i++) {
                const cont_special *s = &br->sp[i];
                if (s->kind != k || s->point < 0 || (size_t)s->point >= br->npts)
                    continue;
                const cont_point *p = &br->pts[s->point];
                xs[n] = s->param;
                ya[n] = p->theta_sec[0];
                yb[n++] = s->kind == CONT_OPTIMUM ? s->value : p->progression;
                if (br->mirror_of < 0 && nw < 2)
                    where[nw++] = s->param;
                else if (br->mirror_of < 0)
                    nw = 3;
            }
        }
        if (!n)
            continue;
        char lab[160];
        snprintf(lab, sizeof lab, "%s", marks[k].label);
        char at[160];
        snprintf(at, sizeof at, "%s at %s = %.4g", marks[k].label,
                 params_info((size_t)param)->symbol, where[0]);
        if (nw == 1 && strlen(at) <= LABEL_MAX)
            snprintf(lab, sizeof lab, "%s", at);
        plot_style s = plot_style_points(marks[k].color, 8, 1.0);
        s.marker = marks[k].marker;
        s.open = marks[k].open;
        s.width = 1.2;
        plot_points(a, xs, ya, n, &s, lab);
        plot_points(b, xs, yb, n, &s, NULL);
    }
}

int fig_cont_run(const fig_request *q, cont_result *res, fig_result *out)
{
    cont_cli_opts o = {.period = q->cont_period, .mirror = q->cont_mirror};
    cont_cli_start start;
    char err[400];
    if (cont_cli_run(&q->r, &o, res, &start, err, sizeof err) != CAP_OK) {
        cont_result_free(res);
        return fig_fail(out, FIG_EFAIL, "figure %s: %s", q->kind, err);
    }
    return FIG_OK;
}

int fig_continuation(fig_request *q, fig_result *out)
{
    if (q->r.p.friction == FRICTION_SIGN)
        return fig_fail(out, FIG_EUSAGE, "figure %s: needs friction=exact", q->kind);
    char err[400];
    if (cont_cli_range_check(&q->r, err, sizeof err))
        return fig_fail(out, FIG_EUSAGE, "figure %s: %s", q->kind, err);
    if (!(q->given && q->given->cont)) {
        cont_cli_opts o = {.period = q->cont_period, .mirror = q->cont_mirror};
        char msg[400];
        if (cont_cli_work_text(&q->r, &o, msg, sizeof msg))
            return fig_fail(out, FIG_EUSAGE, "figure %s: %s", q->kind, msg);
    }
    /* the follow sweeps (kept for --data when computed here) and the branches: given or run */
    const sweep_result *fol = q->given ? q->given->follow : NULL;
    const cont_result *given = q->given ? q->given->cont : NULL;
    int st;
    if (!fol) {
        if ((st = fig_follow_sweep(q, &out->sweep, out)))
            return st;
        out->have_sweep = 1;
        fol = &out->sweep;
    }
    cont_result own;
    memset(&own, 0, sizeof own);
    if (!given && (st = fig_cont_run(q, &own, out)))
        return st;
    const cont_result *res = given ? given : &own;
    plot_figure *f = fig_plot_new(q, 2, 1);
    if (!f) {
        cont_result_free(&own);
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    }
    plot_panel *a = plot_get_panel(f, 0), *b = plot_get_panel(f, 1);
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    int logx =
        q->xscale == FIG_XSCALE_LOG || (q->xscale == FIG_XSCALE_AUTO && lo > 0 && hi >= 50 * lo);
    char lab1[96], lab2[96];
    const char *how =
        q->given && q->given->follow_how ? q->given->follow_how : "from previous state";
    snprintf(lab1, sizeof lab1, "sweep up %s", how);
    snprintf(lab2, sizeof lab2, "sweep down %s", how);
    int bad = 0;
    for (int w = 0; w < 2; w++) {
        bad |= sweep_dots(w ? b : a, fol, 1, w, w ? NULL : lab1);
        bad |= sweep_dots(w ? b : a, fol, -1, w, w ? NULL : lab2);
    }
    /* one legend entry per kind of branch (its colour), solid; one for the dashes */
    unsigned said[8];
    int nsaid = 0, unstable = 0;
    for (size_t k = 0; k < res->nbr; k++)
        for (size_t i = 0; i + 1 < res->br[k].npts; i++)
            unstable |= !(res->br[k].pts[i].stable && res->br[k].pts[i + 1].stable);
    for (size_t k = 0; k < res->nbr; k++) {
        const cont_branch *br = &res->br[k];
        unsigned c = branch_color(res, br);
        const char *ls = NULL;
        char l1[96];
        int seen = 0;
        for (int i = 0; i < nsaid; i++)
            seen |= said[i] == c;
        if (!seen && nsaid < 8) {
            said[nsaid++] = c;
            if (br->symmetric)
                snprintf(l1, sizeof l1, "self-symmetric, no progression");
            else if (br->mirror_of >= 0)
                snprintf(l1, sizeof l1, "its mirror image");
            else
                snprintf(l1, sizeof l1, "periodic orbit, period %d", br->period);
            ls = l1;
        }
        for (int j = 0; j < br->period && j < CONT_MAX_PERIOD; j++)
            bad |= branch_lines(a, br, j, c, j ? NULL : ls);
        bad |= branch_lines(b, br, -1, c, NULL);
    }
    if (unstable) {
        plot_style d = plot_style_line(PLOT_GREY, 1.3);
        d.dash = PLOT_DASHED;
        bad |= plot_line(a, NULL, NULL, 0, &d, "dashed: unstable");
    }
    special_marks(a, b, res, q->r.sw.param);
    if (bad) {
        plot_free(f);
        cont_result_free(&own);
        return fig_fail(out, FIG_EFAIL, "figure: out of memory");
    }
    plot_style z = plot_style_line(PLOT_GREY, 1.0);
    z.dash = PLOT_DOTTED;
    plot_hline(b, 0, &z, NULL);
    char xl[96];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(a, xl, "θ at τ = nT (rad)");
    plot_labels(b, xl, "ΔX per period (l)");
    plot_title(a, "continuation (lines), sweeps (dots)");
    plot_title(b, "average progression along the branches");
    for (int i = 0; i < 2; i++) {
        plot_panel *pp = plot_get_panel(f, i);
        plot_legend(pp, i ? PLOT_LEGEND_NONE : PLOT_LEGEND_BELOW);
        if (hi > lo) /* a little room at the ends: the end values' dots inside the frame */
            plot_xlim(pp, logx ? lo * pow(hi / lo, -0.015) : lo - 0.015 * (hi - lo),
                      logx ? hi * pow(hi / lo, 0.015) : hi + 0.015 * (hi - lo));
        plot_xlog(pp, logx);
    }
    plot_letters(f, 1);
    char cap[512], cap2[900];
    fig_caption(&q->r.p, &q->r.rc, q->r.sw.param, -1, cap, sizeof cap);
    char runs[96]; /* how long each run went: the start's and the sweeps' */
    if (q->r.rc.converge)
        snprintf(runs, sizeof runs, "a transient to convergence + %d periods", q->r.rc.periods);
    else
        snprintf(runs, sizeof runs, "%d + %d periods", q->r.rc.transient, q->r.rc.periods);
    snprintf(cap2, sizeof cap2,
             "%s; continuation from %s = %g (the state after %s), %zu branch%s; sweeps: %d "
             "values each way, %s",
             cap, params_info((size_t)q->r.sw.param)->symbol,
             q->given && q->given->cont_start ? *q->given->cont_start : q->r.sw.from, runs,
             res->nbr, res->nbr == 1 ? "" : "es", q->r.sw.steps, runs);
    plot_caption(f, cap2);
    size_t nsp = 0;
    for (size_t k = 0; k < res->nbr; k++)
        nsp += res->br[k].mirror_of < 0 ? res->br[k].nsp : 0;
    snprintf(out->note, sizeof out->note, "figure %s: %zu branch%s, %zu special point%s", q->kind,
             res->nbr, res->nbr == 1 ? "" : "es", nsp, nsp == 1 ? "" : "s");
    cont_result_free(&own);
    return fig_add_plot(out, f);
}
