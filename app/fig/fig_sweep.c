/*
 * The bifurcation diagram (the paper's Figs. 3, 8): the Poincare theta of every value of a
 * swept parameter with the average progression under it, from one run per value through
 * capsule sweep's engine (the command's hooks->sweep; the result is kept for --data), and with
 * --follow the sweep that follows the attractor up and down beside it. Lines join only values
 * of the same motion (fig_same_motion: the same period, and never a motion and its mirror
 * image), each run of one attractor id named beside it; stopped runs are bands; a wide positive
 * range gets a log axis.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

int fig_same_motion(int pa, double mina, double maxa, int pb, double minb, double maxb)
{
    if (pa <= 0 || pa != pb)
        return 0;
    double same = fabs(mina - minb) + fabs(maxa - maxb);
    double mirror = fabs(mina + maxb) + fabs(maxa + minb);
    /* a self-symmetric neighbour is as near the one as its mirror image: join (the pitchfork
     * where both are born from it) */
    return same <= mirror + 1e-6 * (1 + fabs(mina) + fabs(maxa));
}

int fig_same_attractor(const sweep_point *a, const sweep_point *b)
{
    if (a->s.period <= 0 || b->s.period <= 0)
        return 1;
    return fig_same_motion(a->s.period, a->s.theta_min, a->s.theta_max, b->s.period, b->s.theta_min,
                           b->s.theta_max);
}

/* What a column of the bifurcation figure draws from: one sweep. */
typedef struct bif_column {
    const sweep_result *res;
    plot_panel *a, *b; /* Poincare theta, progression */
    const char *how;   /* "fresh start at each value", ... */
    plot_panel *leg;   /* the panel that carries the figure's legend (under all panels) */
    int *labelled;     /* legend entries made so far: enum bif_entry bits */
    int logx;          /* the swept parameter's axis is logarithmic */
    /* the attractor ids written beside the lines of this column */
    char (*ids)[ATTRACTOR_ID_LEN];
    int *nids;
    double ylo, yhi; /* the progression panels' range: labels stay inside it */
    int log_grid;    /* the values are evenly spaced in log: a band's step is in ln */
} bif_column;

#define BIF_MAX_IDS  16
#define BIF_MAX_SEGS 64

/* A stretch of one attractor id on a line of the progression: x[from..to-1], line its line. */
typedef struct bif_segment {
    const sweep_point *first;
    size_t from, to;
    int line;
} bif_segment;

/* The figure legend's entries, each made once. */
enum bif_entry {
    BIF_UP = 1,
    BIF_DOWN = 2,
    BIF_NOPERIOD = 4,
    BIF_STOPPED = 8,
    BIF_ENVELOPE = 16,
    BIF_POINCARE = 32
};

/* A legend entry without data in the legend panel, once per figure. */
static void legend_entry(const bif_column *c, int entry, int kind, const plot_style *st,
                         const char *label)
{
    if (*c->labelled & entry)
        return;
    *c->labelled |= entry;
    if (kind == 0)
        plot_line(c->leg, NULL, NULL, 0, st, label);
    else if (kind == 1)
        plot_points(c->leg, NULL, NULL, 0, st, label);
    else
        plot_band(c->leg, NAN, NAN, PLOT_GREY, 0.35, label);
}

/* The values where runs stopped, as bands of one sweep step in both panels, one legend entry
 * per kind of stop (lift-off, ...). */
static void stopped_bands(const bif_column *c, double step)
{
    for (size_t i = 0; i < c->res->n; i++) {
        const sweep_point *pt = &c->res->pts[i];
        if (pt->s.status == CAP_OK)
            continue;
        char lab[96];
        snprintf(lab, sizeof lab, "run stopped: %s",
                 pt->s.status == CAP_LIFTOFF ? "lift-off, N ≤ 0" : cap_status_name(pt->s.status));
        double v = pt->value;
        double a = c->log_grid ? v * exp(-0.5 * step) : v - 0.5 * step;
        double b = c->log_grid ? v * exp(0.5 * step) : v + 0.5 * step;
        plot_band(c->a, a, b, PLOT_GREY, 0.35, NULL);
        plot_band(c->b, a, b, PLOT_GREY, 0.35, NULL);
        legend_entry(c, BIF_STOPPED, 2, NULL, lab);
    }
}

/* The attractor's id (P1+, P1-) beside a run of 3 values or more x[from..to-1] of one line, at
 * the value nearest the middle of its range on the axis, above the line for the upward pass and
 * below it for the downward one (the other way in the top or bottom fifth of the panel, so it
 * stays inside the box); once per id and column. */
static void segment_label(const bif_column *c, int dir, const sweep_point *first, int by_direction,
                          const double *x, const double *y, size_t from, size_t to)
{
    if (!first || !first->attractor.id[0] || to < from + 3)
        return;
    /* a stretch of a line that changes direction of travel is named by that direction: P1+ and
     * P1- name mirror partners, never two stretches of one branch */
    const char *dirword = strchr(first->attractor.id, '+')   ? "forward"
                          : strchr(first->attractor.id, '-') ? "backward"
                                                             : NULL;
    const char *name = by_direction && dirword ? dirword : first->attractor.id;
    for (int k = 0; k < *c->nids; k++)
        if (!strcmp(c->ids[k], name))
            return;
    if (*c->nids < BIF_MAX_IDS)
        snprintf(c->ids[(*c->nids)++], ATTRACTOR_ID_LEN, "%s", name);
    double a = x[from], b = x[to - 1];
    double want = c->logx && a > 0 && b > 0 ? sqrt(a * b) : 0.5 * (a + b);
    size_t mid = from;
    for (size_t k = from; k < to; k++)
        if (fabs(x[k] - want) < fabs(x[mid] - want))
            mid = k;
    char lab[2 * ATTRACTOR_ID_LEN];
    /* a true minus sign for a backward motion */
    const char *minus = strchr(name, '-');
    if (minus)
        snprintf(lab, sizeof lab, "%.*s−%s", (int)(minus - name), name, minus + 1);
    else
        snprintf(lab, sizeof lab, "%s", name);
    int above = dir > 0;
    if (c->yhi > c->ylo) {
        double f = (y[mid] - c->ylo) / (c->yhi - c->ylo);
        if (f > 0.8)
            above = 0;
        else if (f < 0.2)
            above = 1;
    }
    plot_text(c->b, x[mid], y[mid], -4, above ? -10 : 16, lab);
}

/*
 * The progression of one direction of a sweep: a line through consecutive values of the same
 * attractor only (fig_same_attractor: points of different motions, a motion and its mirror image
 * among them, are never joined), a marker where a value has no neighbour of its kind, and open
 * grey circles for the values where no period was found.
 */
static void progression_series(const bif_column *c, int dir, const plot_style *ls)
{
    const sweep_result *res = c->res;
    size_t n = 0;
    for (size_t i = 0; i < res->n; i++)
        n += res->pts[i].dir == dir;
    double *x = malloc((2 * n + 1) * sizeof *x), *y = malloc((2 * n + 1) * sizeof *y);
    double *px = malloc((n + 1) * sizeof *px), *py = malloc((n + 1) * sizeof *py);
    double *nx = malloc((n + 1) * sizeof *nx), *ny = malloc((n + 1) * sizeof *ny);
    if (x && y && px && py && nx && ny) {
        size_t m = 0, np = 0, nn = 0, seg = 0, nseg = 0;
        bif_segment segs[BIF_MAX_SEGS];
        int line = 0;
        const sweep_point *prev = NULL, *first = NULL;
        for (size_t i = 0; i < res->n; i++) {
            const sweep_point *pt = &res->pts[i];
            if (pt->dir != dir)
                continue;
            if (pt->s.status != CAP_OK) {
                prev = NULL;
                continue;
            }
            if (!pt->s.period) {
                nx[nn] = pt->value;
                ny[nn++] = pt->s.avg_progression;
                prev = NULL;
                continue;
            }
            int joined = prev && fig_same_attractor(prev, pt);
            /* a new run of one id: where the line breaks, or where its id changes on it (a
             * branch whose progression passes through zero) */
            if (m > 0 && (!joined || strcmp(first->attractor.id, pt->attractor.id))) {
                if (nseg < BIF_MAX_SEGS)
                    segs[nseg++] = (bif_segment){first, seg, m, line};
                first = NULL;
            }
            if (!joined && m > 0) {
                x[m] = y[m] = NAN; /* break the line */
                m++;
                line++;
            }
            if (!first) {
                seg = m;
                first = pt;
            }
            x[m] = pt->value;
            y[m++] = pt->s.avg_progression;
            prev = pt;
        }
        if (m > 0 && nseg < BIF_MAX_SEGS)
            segs[nseg++] = (bif_segment){first, seg, m, line};
        for (size_t k = 0; k < nseg; k++) {
            int many = 0; /* its line has stretches of other ids */
            for (size_t j = 0; j < nseg; j++)
                many |= segs[j].line == segs[k].line && j != k;
            segment_label(c, dir, segs[k].first, many, x, y, segs[k].from, segs[k].to);
        }
        /* values alone between breaks get a marker */
        for (size_t k = 0; k < m; k++) {
            int alone = isfinite(x[k]) && (k == 0 || !isfinite(x[k - 1])) &&
                        (k + 1 == m || !isfinite(x[k + 1]));
            if (alone) {
                px[np] = x[k];
                py[np++] = y[k];
            }
        }
        plot_line(c->b, x, y, m, ls, NULL);
        plot_style ps = *ls;
        ps.size = 4;
        if (ps.marker == PLOT_MARK_NONE)
            ps.marker = PLOT_MARK_CIRCLE;
        plot_points(c->b, px, py, np, &ps, NULL);
        if (nn) {
            char lab[96];
            snprintf(lab, sizeof lab, "no period ≤ %d found", ANALYSIS_MAX_PERIOD);
            plot_style os = plot_style_points(0x555555, 6, 1);
            os.open = 1;
            plot_points(c->b, nx, ny, nn, &os, NULL);
            legend_entry(c, BIF_NOPERIOD, 1, &os, lab);
        }
    }
    free(x);
    free(y);
    free(px);
    free(py);
    free(nx);
    free(ny);
}

/* The swing's envelope of one direction of a sweep in the Poincare panel: theta_min and
 * theta_max over the steady window, thin lines broken where the motion changes. */
static void envelope_series(const bif_column *c, int dir, unsigned color)
{
    const sweep_result *res = c->res;
    double *x = malloc((2 * res->n + 1) * sizeof *x);
    double *y0 = malloc((2 * res->n + 1) * sizeof *y0), *y1 = malloc((2 * res->n + 1) * sizeof *y1);
    if (x && y0 && y1) {
        size_t m = 0;
        const sweep_point *prev = NULL;
        for (size_t i = 0; i < res->n; i++) {
            const sweep_point *pt = &res->pts[i];
            if (pt->dir != dir)
                continue;
            if (pt->s.status != CAP_OK || !isfinite(pt->s.theta_min)) {
                prev = NULL;
                continue;
            }
            if (m > 0 && !(prev && fig_same_attractor(prev, pt))) {
                x[m] = y0[m] = y1[m] = NAN;
                m++;
            }
            x[m] = pt->value;
            y0[m] = pt->s.theta_min;
            y1[m++] = pt->s.theta_max;
            prev = pt;
        }
        plot_style es = plot_style_line(color, 1.0);
        plot_line(c->a, x, y0, m, &es, NULL);
        plot_line(c->a, x, y1, m, &es, NULL);
        legend_entry(c, BIF_ENVELOPE, 0, &es, "θ_{min}, θ_{max} over the steady window");
    }
    free(x);
    free(y0);
    free(y1);
}

/* One column: the Poincare theta of every value and the progression under it, coloured by
 * direction when the column has both (dark dots and blue lines otherwise). */
static int bif_draw(const fig_request *q, const bif_column *c, double step)
{
    const sweep_result *res = c->res;
    size_t cap = 0;
    for (size_t i = 0; i < res->n; i++)
        cap += (size_t)res->pts[i].npoincare;
    double *bx = malloc((cap ? cap : 1) * sizeof *bx), *by = malloc((cap ? cap : 1) * sizeof *by);
    if (!bx || !by) {
        free(bx);
        free(by);
        return PLOT_ENOMEM;
    }
    int both = 0;
    for (size_t i = 0; i < res->n; i++)
        both |= res->pts[i].dir < 0;
    stopped_bands(c, step);
    for (int dir = 1; dir >= -1; dir -= 2) {
        size_t nb = 0;
        for (size_t i = 0; i < res->n; i++) {
            const sweep_point *pt = &res->pts[i];
            if (pt->dir != dir || pt->s.status != CAP_OK)
                continue;
            for (int k = 0; k < pt->npoincare; k++) {
                bx[nb] = pt->value;
                by[nb++] = pt->theta_poincare[k];
            }
        }
        if (!nb)
            continue;
        plot_style ps = plot_style_points(dir < 0 ? PLOT_VERMILION
                                          : both  ? PLOT_BLUE
                                                  : 0x202020,
                                          3.2, 0.45);
        if (dir < 0) {
            ps.marker = PLOT_MARK_SQUARE;
            ps.size = 2.6;
        }
        plot_points(c->a, bx, by, nb, &ps, NULL);
        if (!both)
            legend_entry(c, BIF_POINCARE, 1, &ps, "Poincaré θ (τ = nT)");
        plot_style ls = plot_style_series(dir > 0 ? 0 : 1);
        ls.width = 2.2;
        ls.marker = PLOT_MARK_NONE;
        progression_series(c, dir, &ls);
        envelope_series(c, dir, dir > 0 ? 0x404040 : PLOT_VERMILION);
        if (both) {
            char lab[64];
            snprintf(lab, sizeof lab, "%s %s (Poincaré θ above, progression below)",
                     dir > 0 ? "increasing" : "decreasing",
                     params_info((size_t)q->r.sw.param)->symbol);
            plot_style es = ls;
            es.marker = ps.marker;
            legend_entry(c, dir > 0 ? BIF_UP : BIF_DOWN, 0, &es, lab);
        }
    }
    free(bx);
    free(by);
    plot_style z = plot_style_line(PLOT_GREY, 1.2);
    z.dash = PLOT_DASHED;
    plot_hline(c->b, 0, &z, NULL);
    char xl[96], t[160];
    fig_param_axis(q->r.sw.param, xl, sizeof xl);
    plot_labels(c->a, xl, "θ (rad)");
    plot_labels(c->b, xl, "ΔX per period (l)");
    snprintf(t, sizeof t, "θ at τ = nT and its range, %s", c->how);
    plot_title(c->a, t);
    snprintf(t, sizeof t, "average progression, %s", c->how);
    plot_title(c->b, t);
    return PLOT_OK;
}

/* The range of the Poincare theta (what = 0) or the progression (1) of a sweep. */
static void sweep_range(const sweep_result *r, int what, double *lo, double *hi)
{
    for (size_t i = 0; i < r->n; i++) {
        const sweep_point *pt = &r->pts[i];
        if (pt->s.status != CAP_OK)
            continue;
        if (what) {
            *lo = fmin(*lo, pt->s.avg_progression);
            *hi = fmax(*hi, pt->s.avg_progression);
        } else {
            for (int k = 0; k < pt->npoincare; k++) {
                *lo = fmin(*lo, pt->theta_poincare[k]);
                *hi = fmax(*hi, pt->theta_poincare[k]);
            }
            if (isfinite(pt->s.theta_min)) {
                *lo = fmin(*lo, pt->s.theta_min);
                *hi = fmax(*hi, pt->s.theta_max);
            }
        }
    }
}

/* Poincare theta and average progression against the swept parameter (Figs. 3, 8); with
 * --follow, the sweep following the attractor up and down in a second column, on the same
 * axes. */
int fig_bifurcation(fig_request *q, fig_result *out)
{
    /* the sweep from the fresh start (kept for --data when computed here) and the follow
     * sweep: given or run */
    const sweep_result *fresh = q->given ? q->given->sweep : NULL;
    int st;
    if (!fresh) {
        if ((st = fig_sweep(q, out)))
            return st;
        fresh = &out->sweep;
    }
    sweep_result own = {0}; /* the follow sweep, when it is not given */
    const sweep_result *fol = q->given ? q->given->follow : NULL;
    if (q->follow && !fol) {
        if ((st = fig_follow_sweep(q, &own, out)))
            return st;
        fol = &own;
    }
    int cols = q->follow ? 2 : 1;
    plot_figure *f = fig_plot_new(q, 2, cols);
    if (!f) {
        sweep_result_free(&own);
        return fig_fail(out, FIG_EFAIL, "figure: bad figure size");
    }
    double lo = fmin(q->r.sw.from, q->r.sw.to), hi = fmax(q->r.sw.from, q->r.sw.to);
    int log_grid = q->r.sw.spacing == SWEEP_LOG && lo > 0;
    double lstep = q->r.sw.steps > 1 && lo > 0 ? log(hi / lo) / (q->r.sw.steps - 1) : 0.01;
    double step = q->r.sw.steps > 1 ? (log_grid ? log(hi / lo) : hi - lo) / (q->r.sw.steps - 1)
                                    : fmax(0.01 * hi, 1e-6);
    int logx =
        q->xscale == FIG_XSCALE_LOG || (q->xscale == FIG_XSCALE_AUTO && lo > 0 && hi >= 50 * lo);
    if (logx && !(lo > 0)) {
        plot_free(f);
        sweep_result_free(&own);
        return fig_fail(out, FIG_EUSAGE, "figure bifurcation: --xscale log needs a range above 0");
    }
    static const char *how[2][2] = {{"fresh start at each value", "following the attractor"},
                                    {"fresh start at each value", "following, up and down"}};
    double ylo[2] = {INFINITY, INFINITY}, yhi[2] = {-INFINITY, -INFINITY};
    for (int c = 0; c < cols; c++)
        for (int w = 0; w < 2; w++)
            sweep_range(c ? fol : fresh, w, &ylo[w], &yhi[w]);
    int labelled = 0;
    plot_panel *leg = plot_get_panel(f, 2 * cols - 1);
    for (int c = 0; c < cols; c++) {
        const sweep_result *res = c ? fol : fresh;
        char ids[BIF_MAX_IDS][ATTRACTOR_ID_LEN];
        int nids = 0;
        bif_column col = {res,
                          plot_get_panel(f, c),
                          plot_get_panel(f, cols + c),
                          how[q->follow][c],
                          leg,
                          &labelled,
                          logx,
                          ids,
                          &nids,
                          ylo[1],
                          yhi[1],
                          log_grid};
        if (!c && q->r.sw.ic == SWEEP_FOLLOW)
            col.how = "following the attractor";
        if (bif_draw(q, &col, step) != PLOT_OK) {
            plot_free(f);
            sweep_result_free(&own);
            return fig_fail(out, FIG_EFAIL, "figure: out of memory");
        }
    }
    for (int i = 0; i < 2 * cols; i++) {
        plot_panel *pp = plot_get_panel(f, i);
        plot_legend(pp, pp == leg ? PLOT_LEGEND_BELOW : PLOT_LEGEND_NONE);
        if (hi > lo) /* half a step beyond the ends: their markers whole inside the box */
            plot_xlim(pp, log_grid || logx ? lo * exp(-0.5 * lstep) : lo - 0.5 * step,
                      log_grid || logx ? hi * exp(0.5 * lstep) : hi + 0.5 * step);
        plot_xlog(pp, logx);
        int w = i >= cols;
        if (cols > 1 && yhi[w] > ylo[w]) /* the same scale side by side */
            plot_ylim(pp, ylo[w] - 0.05 * (yhi[w] - ylo[w]), yhi[w] + 0.05 * (yhi[w] - ylo[w]));
    }
    sweep_result_free(&own);
    char cap[512], cap2[640];
    fig_caption(&q->r.p, &q->r.rc, q->r.sw.param, -1, cap, sizeof cap);
    char win[96];
    snprintf(cap2, sizeof cap2, "%s; %d values; %s", cap, q->r.sw.steps,
             fig_window(&q->r.rc, win, sizeof win));
    plot_caption(f, cap2);
    return fig_add_plot(out, f);
}
