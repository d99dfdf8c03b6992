/*
 * The progression map (capsule figure progression-map): the average progression of a fresh
 * start at each point of a grid of two parameters (core/map.c, as capsule map and the surface
 * figure run it) as a flat map, so that no region hides behind another as on the 3D surface.
 * Each cell is coloured by its progression in cm per period in bins of a nice step, red
 * forward and blue backward, darker the faster, the backward bins hatched so the sign survives
 * greyscale; cells that do not travel (|progression| under 1e-6 cm, a self-symmetric motion)
 * white with horizontal lines, runs that stopped mid grey and cross-hatched. Over the cells: the
 * zero contour (marching squares on the cell centres, linear in each square, in ln on a log axis,
 * between cells of opposite sign) and the lines of the run's own values of the two parameters,
 * where the one-parameter sweeps lie (for Table 2 PS1 over rho and nu: the paper's Figs. 3 and 8).
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "status.h"

/* Below this (cm per period) a cell does not travel: the steady drift of a self-symmetric orbit
 * is zero to the integration's error. */
#define STILL_CM 1e-6
#define NBINS    5

/* Light to dark (ColorBrewer RdBu): forward, backward. */
static const unsigned fwd_colors[NBINS] = {0xFDDBC7, 0xF4A582, 0xD6604D, 0xB2182B, 0x67001F};
static const unsigned back_colors[NBINS] = {0xD1E5F0, 0x92C5DE, 0x4393C3, 0x2166AC, 0x053061};

/* The class of a value v (cm per period) for bins of width step: -NBINS..-1 backward, 0 still,
 * 1..NBINS forward; NBINS + 1: no value. */
static int cell_class(double v, double step)
{
    if (!isfinite(v))
        return NBINS + 1;
    if (fabs(v) < STILL_CM)
        return 0;
    int b = (int)ceil(fabs(v) / step - 1e-9);
    b = b < 1 ? 1 : b > NBINS ? NBINS : b;
    return v > 0 ? b : -b;
}

/* The cells of each class as tiles, one legend entry each, forward bins first. */
static void draw_cells(plot_panel *pp, const map_result *mr, const double *cm, double step,
                       double dx, double dy, double *px, double *py, int counts[2 * NBINS + 3])
{
    size_t n = (size_t)mr->nx * (size_t)mr->ny;
    for (int cls = NBINS; cls >= -NBINS - 1; cls--) {
        int c = cls == -NBINS - 1 ? NBINS + 1 : cls; /* the stopped runs last */
        size_t np = 0;
        for (size_t i = 0; i < n; i++)
            if (cell_class(cm[i], step) == c) {
                px[np] = mr->pts[i].x;
                py[np++] = mr->pts[i].y;
            }
        counts[c + NBINS + 1] = (int)np;
        if (!np)
            continue;
        unsigned col = c > NBINS ? PLOT_GREY
                       : c > 0   ? fwd_colors[c - 1]
                       : c < 0   ? back_colors[-c - 1]
                                 : 0xFFFFFF;
        plot_style s = plot_style_line(col, 0.8);
        char lab[128];
        if (c > NBINS)
            snprintf(lab, sizeof lab, "no value: the run stopped");
        else if (c == 0)
            snprintf(lab, sizeof lab, "≈ 0: does not travel");
        else
            snprintf(lab, sizeof lab, "%s%g to %s%g%s", c < 0 && abs(c) > 1 ? "−" : "",
                     (abs(c) - 1) * step, c < 0 ? "−" : "", abs(c) * step,
                     abs(c) == NBINS ? " or more" : "");
        int hatch = c > NBINS ? PLOT_HATCH_CROSS
                    : c < 0   ? PLOT_HATCH_DIAG
                    : c == 0  ? PLOT_HATCH_HORIZ
                              : PLOT_HATCH_NONE;
        plot_tiles(pp, px, py, np, dx, dy, &s, hatch, lab);
    }
}

/* A coordinate between grid values a and b at fraction t, in ln on a log axis. */
static double between(double a, double b, double t, int logax)
{
    return logax ? exp(log(a) + t * (log(b) - log(a))) : a + t * (b - a);
}

/* Where the segment (x0, y0)-(x1, y1) crosses y = yc (in ln on a log axis) into *xc; 0: it
 * does not. */
static int crossing(double x0, double y0, double x1, double y1, double yc, int lx, int ly,
                    double *xc)
{
    double a = ly ? log(y0) : y0, b = ly ? log(y1) : y1, c = ly ? log(yc) : yc;
    if (!((a - c) * (b - c) <= 0) || a == b)
        return 0;
    *xc = between(x0, x1, (c - a) / (b - a), lx);
    return 1;
}

/* The zero contour of v (l per period, NaN: none) as one line broken by NaN: in each square of
 * four cell centres, the points where v changes sign along its edges, joined in pairs (the
 * first two and the last two where there are four); where it crosses y = yc into xc (at most
 * *nxc, sorted; their count back in *nxc). */
static int zero_contour(plot_panel *pp, const map_result *mr, const double *v, int lx, int ly,
                        double yc, double *xc, int *nxc)
{
    int nx = mr->nx, ny = mr->ny, cap_xc = *nxc;
    size_t cap = 3 * (size_t)(nx > 1 ? nx - 1 : 1) * (size_t)(ny > 1 ? ny - 1 : 1) * 2 + 1;
    double *x = malloc(2 * cap * sizeof *x); /* x, then y */
    if (!x)
        return PLOT_ENOMEM;
    double *y = x + cap;
    size_t m = 0;
    *nxc = 0;
    for (int j = 0; j + 1 < ny; j++)
        for (int i = 0; i + 1 < nx; i++) {
            /* the corners counter-clockwise, and the edges between them */
            int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
            double cx[4], cy[4];
            int nc = 0;
            for (int e = 0; e < 4; e++) {
                int ka = cj[e] * nx + ci[e], kb = cj[(e + 1) % 4] * nx + ci[(e + 1) % 4];
                if (!(v[ka] * v[kb] < 0))
                    continue;
                double t = v[ka] / (v[ka] - v[kb]);
                cx[nc] = between(mr->pts[ka].x, mr->pts[kb].x, t, lx);
                cy[nc++] = between(mr->pts[ka].y, mr->pts[kb].y, t, ly);
            }
            for (int k = 0; k + 1 < nc; k += 2) {
                double xk;
                if (*nxc < cap_xc && crossing(cx[k], cy[k], cx[k + 1], cy[k + 1], yc, lx, ly, &xk))
                    xc[(*nxc)++] = xk;
                x[m] = cx[k], y[m++] = cy[k];
                x[m] = cx[k + 1], y[m++] = cy[k + 1];
                x[m] = y[m] = NAN, m++;
            }
        }
    for (int i = 1; i < *nxc; i++) /* sorted, few */
        for (int k = i; k > 0 && xc[k] < xc[k - 1]; k--) {
            double t = xc[k];
            xc[k] = xc[k - 1];
            xc[k - 1] = t;
        }
    plot_style s = plot_style_line(PLOT_BLACK, 1.8);
    int st = plot_line(pp, x, y, m, &s, m ? "zero progression" : NULL);
    free(x);
    return st;
}

/* The lines of the run's own values of the two parameters, where they lie in the grid. */
static void run_lines(plot_panel *pp, const fig_request *q)
{
    double xv = params_get(&q->r.p, q->x.param), yv = params_get(&q->r.p, q->y.param);
    const char *xs = params_info((size_t)q->x.param)->symbol,
               *ys = params_info((size_t)q->y.param)->symbol;
    char lab[96];
    if (yv >= fmin(q->y.from, q->y.to) && yv <= fmax(q->y.from, q->y.to)) {
        plot_style s = plot_style_line(PLOT_BLACK, 1.4);
        s.dash = PLOT_DASHED;
        snprintf(lab, sizeof lab, "%s = %g: the sweep over %s", ys, yv, xs);
        plot_hline(pp, yv, &s, lab);
    }
    if (xv >= fmin(q->x.from, q->x.to) && xv <= fmax(q->x.from, q->x.to)) {
        plot_style s = plot_style_line(PLOT_BLACK, 1.4);
        s.dash = PLOT_DOTTED;
        snprintf(lab, sizeof lab, "%s = %g: the sweep over %s", xs, xv, ys);
        plot_vline(pp, xv, &s, lab);
    }
}

/* A grid step of n values from a to b: in ln when log spaced. */
static double grid_step(double a, double b, int n, int log_spaced)
{
    if (n < 2)
        return log_spaced ? 0.1 : fmax(fabs(a) * 0.1, 1e-3);
    return log_spaced ? fabs(log(b / a)) / (n - 1) : fabs(b - a) / (n - 1);
}

void fig_map_cells(plot_panel *pp, const fig_request *q, const map_result *mr, double *dx,
                   double *dy)
{
    int lx = q->x_spacing == SWEEP_LOG, ly = q->y_spacing == SWEEP_LOG;
    *dx = grid_step(q->x.from, q->x.to, mr->nx, lx);
    *dy = grid_step(q->y.from, q->y.to, mr->ny, ly);
    double xlo = fmin(q->x.from, q->x.to), xhi = fmax(q->x.from, q->x.to);
    double ylo = fmin(q->y.from, q->y.to), yhi = fmax(q->y.from, q->y.to);
    plot_xlog(pp, lx);
    plot_ylog(pp, ly);
    plot_xlim(pp, lx ? xlo * exp(-0.5 * *dx) : xlo - 0.5 * *dx,
              lx ? xhi * exp(0.5 * *dx) : xhi + 0.5 * *dx);
    plot_ylim(pp, ly ? ylo * exp(-0.5 * *dy) : ylo - 0.5 * *dy,
              ly ? yhi * exp(0.5 * *dy) : yhi + 0.5 * *dy);
}

int fig_progression_map(fig_request *q, fig_result *out)
{
    map_result mr;
    int st = fig_map_of(q, 0, &mr, out);
    if (st != FIG_OK)
        return st;
    size_t n = (size_t)mr.nx * (size_t)mr.ny;
    /* per cell: cm per period, the value the contour follows, and room for tile centres */
    double *cm = malloc(4 * n * sizeof *cm), *v = cm + n, *px = cm + 2 * n, *py = cm + 3 * n;
    plot_figure *f = cm ? fig_plot_new(q, 1, 1) : NULL;
    if (!f) {
        free(cm);
        map_result_free(&mr);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory", q->kind);
    }
    double vmax = 0;
    for (size_t i = 0; i < n; i++) {
        int ok = mr.pts[i].s.status == CAP_OK && isfinite(mr.pts[i].s.avg_progression);
        cm[i] = ok ? analysis_cm_per_period(&q->r.p, mr.pts[i].s.avg_progression) : NAN;
        v[i] = ok && fabs(cm[i]) >= STILL_CM ? cm[i] : ok ? 0 : NAN;
        vmax = ok ? fmax(vmax, fabs(cm[i])) : vmax;
    }
    /* bins of a nice step, about NBINS - 1 of them to the largest speed */
    double t[16], step = 1;
    if (vmax > STILL_CM)
        plot_nice_ticks(0, vmax, NBINS, t, 16, &step);
    plot_panel *pp = plot_get_panel(f, 0);
    int lx = q->x_spacing == SWEEP_LOG, ly = q->y_spacing == SWEEP_LOG;
    double dx, dy;
    fig_map_cells(pp, q, &mr, &dx, &dy);
    int counts[2 * NBINS + 3] = {0};
    draw_cells(pp, &mr, cm, step, dx, dy, px, py, counts);
    double yv = params_get(&q->r.p, q->y.param), xc[8];
    int nxc = 8;
    st = zero_contour(pp, &mr, v, lx, ly, yv, xc, &nxc);
    run_lines(pp, q);
    plot_legend(pp, PLOT_LEGEND_OUTSIDE);
    char xl[96], yl[96], title[200], cap[512], cap2[900], win[96];
    fig_param_axis(q->x.param, xl, sizeof xl);
    fig_param_axis(q->y.param, yl, sizeof yl);
    plot_labels(pp, xl, yl);
    snprintf(title, sizeof title, "average progression (cm per period) over %s and %s",
             params_info((size_t)q->x.param)->symbol, params_info((size_t)q->y.param)->symbol);
    plot_title(pp, title);
    fig_caption(&q->r.p, &q->r.rc, q->x.param, q->y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2,
             "%s; each point of a %d x %d grid run from the initial state%s; %s; hatched: "
             "backward; the zero contour also marks where neighbouring points, each from the "
             "initial state, land on a motion and its mirror image",
             cap, mr.nx, mr.ny, ly || lx ? " (evenly in log on a log axis)" : "",
             fig_window(&q->r.rc, win, sizeof win));
    plot_caption(f, cap2);
    int fwd = 0, back = 0;
    for (int c = 1; c <= NBINS; c++) {
        fwd += counts[NBINS + 1 + c];
        back += counts[NBINS + 1 - c];
    }
    int len = snprintf(out->note, sizeof out->note,
                       "figure %s: %d forward, %d backward, %d still, %d stopped (of %zu); "
                       "fastest %.4g cm per period; the zero contour crosses %s = %g at %s =",
                       q->kind, fwd, back, counts[NBINS + 1], counts[2 * NBINS + 2], n, vmax,
                       params_info((size_t)q->y.param)->symbol, yv,
                       params_info((size_t)q->x.param)->symbol);
    for (int i = 0; i < nxc && len > 0 && (size_t)len < sizeof out->note; i++)
        len += snprintf(out->note + len, sizeof out->note - (size_t)len, "%s %.6g", i ? "," : "",
                        xc[i]);
    if (!nxc && len > 0 && (size_t)len < sizeof out->note)
        snprintf(out->note + len, sizeof out->note - (size_t)len, " (nowhere)");
    free(cm);
    map_result_free(&mr);
    if (st != PLOT_OK) {
        plot_free(f);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory", q->kind);
    }
    return fig_add_plot(out, f);
}
