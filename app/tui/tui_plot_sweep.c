/*
 * The live sweep's panes (tui_panes.h): the bifurcation diagram (theta at tau = nT against the
 * parameter) in the phase plot's place and the average progression against the parameter in
 * the time plot's, both read from the sweep's arrays under its mutex. With both directions the
 * upward pass is drawn blue and the downward one vermilion over it, so hysteresis shows; a
 * dotted column marks the parameter's value in the run; values whose periodic orbit is unstable
 * (tui_sweep.h) are drawn red, and the title says how many. The diagram zooms, pans and has a
 * cursor (tui_zoom.h); the progress plot follows its parameter range.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_panes.h"
#include "tui_paint.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Layer of point i: the pass it belongs to (1 up, 2 down); unstable points (when known) 3. */
static int layer_of(const tui_sweep *w, int i)
{
    if (w->stable[i] == 0)
        return 3;
    return w->dir[i] < 0 ? 2 : 1;
}

void tui_draw_sweep(explorer *ex)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_sweep *w = &ex->jobs.sw;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_plot;
    if (!ex->jobs.sweep_live || !tui_plot_begin(r, 6, 4, 2, c, &b))
        return;
    tui_zoom *z = &ex->view.ui.zsweep;
    double x0 = w->from, x1 = w->to, y0 = 0, y1 = 0;
    tui_zoom_window(z, &x0, &x1, &y0, &y1);
    pthread_mutex_lock(&w->mx);
    /* theta's range over the values in view, so a zoomed diagram fills its height */
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i < w->npts; i++)
        for (int k = 0; k < w->count[i] && w->value[i] >= x0 && w->value[i] <= x1; k++) {
            lo = fmin(lo, w->theta[i * w->per + k]);
            hi = fmax(hi, w->theta[i * w->per + k]);
        }
    if (ex->view.rsy_win[0] != x0 || ex->view.rsy_win[1] != x1) /* a new window: fit it at once */
        ex->view.rsy.valid = 0;
    ex->view.rsy_win[0] = x0;
    ex->view.rsy_win[1] = x1;
    if (lo <= hi)
        tui_range_update(&ex->view.rsy, lo, hi);
    else if (!ex->view.rsy.valid)
        ex->view.rsy = (tui_range){-1, 1, 0};
    tui_map m = {x0, x1, ex->view.rsy.lo, ex->view.rsy.hi, 2 * b.cw, 4 * b.ch};
    tui_zoom_window(z, &m.x0, &m.x1, &m.y0, &m.y1);
    tui_zoom_shown(z, &m, b.col, b.row);
    int both = w->cfg.direction == SWEEP_BOTH;
    for (int pass = 0; pass < 2; pass++) /* the down pass over the up pass */
        for (int i = 0; i < w->npts; i++) {
            if ((w->dir[i] < 0) != pass)
                continue;
            for (int k = 0; k < w->count[i]; k++) {
                int px, py;
                if (tui_map_dot(&m, w->value[i], w->theta[i * w->per + k], &px, &py))
                    tui_canvas_set(c, px, py, layer_of(w, i));
            }
        }
    int ndone = w->ndone, nfailed = w->nfailed, npts = w->npts, nstable = 0, nunstable = 0;
    for (int i = 0; i < w->npts; i++) {
        nstable += w->stable[i] == 1;
        nunstable += w->stable[i] == 0;
    }
    pthread_mutex_unlock(&w->mx);
    /* the parameter's value in the run, as a dotted column labelled at its top */
    int px, py, marker = tui_map_dot(&m, params_get(&ex->run.p, w->param), m.y0, &px, &py);
    if (marker)
        for (int y = 0; y < 4 * b.ch; y += 3)
            tui_canvas_set(c, px, y, 4);
    /* one pass in the plain colour; two: the upward blue, the downward vermilion */
    const int pairs[] = {0, both ? CP_NEW : CP_SWEEP, CP_PC, CP_ERR, CP_DIM};
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 5, 0);
    const param_info *e = params_info((size_t)w->param);
    const char *sym = ex->view.utf8 ? e->symbol : e->ascii;
    if (marker) {
        char lab[48];
        int mc = b.col + px / 2;
        snprintf(lab, sizeof lab, "← %s now", sym);
        int lw = tui_shown_width(ex, lab);
        if (mc + 1 + lw > b.col + b.cw) {
            snprintf(lab, sizeof lab, "%s now →", sym);
            mc -= lw + 1;
        }
        tui_put(ex, b.row, mc + 1, lw, tui_attr(ex, CP_DIM, A_BOLD), lab);
    }
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, sym);
    int fin = atomic_load(&w->job.finished);
    static const char *const arrows[] = {"", " ↑", " ↓", " ↑↓"};
    char p0[96], p2[64], p4[64], p5[64] = "";
    if (nunstable)
        snprintf(p5, sizeof p5, "%d unstable (%s)", nunstable, ex->view.color ? "red" : "bold");
    else if (nstable)
        snprintf(p5, sizeof p5, "orbits stable");
    snprintf(p0, sizeof p0, "sweep %s%s %d/%d%s", sym, arrows[w->cfg.direction & 3], ndone, npts,
             fin ? (atomic_load(&w->job.cancel) ? " cancelled" : " done") : "");
    char val[32];
    tui_fmt_short(val, sizeof val, params_get(&ex->run.p, w->param), 8);
    snprintf(p2, sizeof p2, "%s = %s now", sym, val);
    snprintf(p4, sizeof p4, "%s", fin ? "Esc closes" : "Esc stops");
    const char *pieces[7] = {p0,
                             "θ at τ=nT (rad)",
                             both ? "blue ↑, vermilion ↓" : "",
                             p5,
                             z->on ? "zoomed: b sweeps it" : "",
                             p2,
                             p4};
    char t[400] = "";
    for (int k = 0; k < 7; k++) {
        if (!pieces[k][0])
            continue;
        char n2[400];
        snprintf(n2, sizeof n2, "%.300s%s%.90s", t, t[0] ? " · " : "", pieces[k]);
        if (k > 0 && tui_shown_width(ex, n2) > r->w - 2)
            continue; /* this one does not fit: the next, shorter, may */
        snprintf(t, sizeof t, "%s", n2);
    }
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    if (z->cursor)
        tui_draw_cursor(ex, z, &b, sym, "θ", r->y, r->x + r->w);
    if (nfailed) {
        char f[64];
        snprintf(f, sizeof f, " %d stopped (lift-off, divergence) ", nfailed);
        int fw = tui_shown_width(ex, f);
        tui_put(ex, b.row, b.col + b.cw - fw, fw, tui_attr(ex, CP_ERR, 0), f);
    }
}

/* While a sweep is shown: its average progression against the parameter, in the time plot's
 * place (the paper's Figs. 7 and 11), over the diagram's parameter range. */
void tui_draw_sweep_progress(explorer *ex)
{
    const tui_rect *r = &ex->view.L.timeplot;
    tui_sweep *w = &ex->jobs.sw;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_time;
    if (!tui_plot_begin(r, 8, 4, 1, c, &b))
        return;
    double x0 = w->from, x1 = w->to, y0 = 0, y1 = 0;
    tui_zoom_window(&ex->view.ui.zsweep, &x0, &x1, &y0, &y1);
    pthread_mutex_lock(&w->mx);
    double lo = HUGE_VAL, hi = -HUGE_VAL, best = -HUGE_VAL, at = NAN;
    /* the attractors in view and the parameter range of each */
    enum { NA = 4 };
    char ids[NA][ATTRACTOR_ID_LEN];
    double alo[NA], ahi[NA];
    int na = 0;
    for (int i = 0; i < w->npts; i++)
        if (w->count[i] >= 0 && w->attr[i][0] && w->value[i] >= x0 && w->value[i] <= x1) {
            int k = 0;
            while (k < na && strcmp(ids[k], w->attr[i]))
                k++;
            if (k == na && na < NA) {
                snprintf(ids[na], sizeof ids[na], "%s", w->attr[i]);
                alo[na] = ahi[na] = w->value[i];
                na++;
            } else if (k < na) {
                alo[k] = fmin(alo[k], w->value[i]);
                ahi[k] = fmax(ahi[k], w->value[i]);
            }
        }
    for (int i = 0; i < w->npts; i++)
        if (isfinite(w->avg[i]) && w->value[i] >= x0 && w->value[i] <= x1) {
            lo = fmin(lo, w->avg[i]);
            hi = fmax(hi, w->avg[i]);
            if (w->avg[i] > best) {
                best = w->avg[i];
                at = w->value[i];
            }
        }
    if (lo > hi)
        lo = -1e-3, hi = 1e-3;
    if (lo > 0)
        lo = 0; /* keep zero progression in view */
    if (hi < 0)
        hi = 0;
    double pad = 0.06 * (hi - lo > 0 ? hi - lo : 1e-3);
    tui_map m = {x0, x1, lo - pad, hi + pad, 2 * b.cw, 4 * b.ch};
    int px, py;
    for (int x = 0; x < 2 * b.cw; x += 2)
        if (tui_map_dot(&m, x0 + (x1 - x0) * x / (2.0 * b.cw - 1), 0, &px, &py))
            tui_canvas_set(c, px, py, 1);
    for (int pass = 0; pass < 2; pass++) {
        int ox = 0, oy = 0, have = 0, last = -1;
        for (int i = 0; i < w->npts; i++) {
            if ((w->dir[i] < 0) != pass || w->count[i] < 0)
                continue;
            if (!isfinite(w->avg[i])) {
                have = 0;
                continue;
            }
            tui_map_dot(&m, w->value[i], w->avg[i], &px, &py);
            /* no line from one attractor to another (a motion and its mirror image), nor
             * from a value without one */
            if (have && w->attr[i][0] && strcmp(w->attr[i], w->attr[last]) == 0)
                tui_canvas_line(c, ox, oy, px, py, 2 + pass);
            last = i;
            tui_canvas_set(c, px, py, 2 + pass);
            ox = px;
            oy = py;
            have = 1;
        }
    }
    pthread_mutex_unlock(&w->mx);
    static const int pairs[] = {0, CP_DIM, CP_NEW, CP_PC};
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 4, 0);
    const param_info *e = params_info((size_t)w->param);
    const char *sym = ex->view.utf8 ? e->symbol : e->ascii;
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, sym);
    char t[400], list[200] = "";
    for (int k = 0; k < na; k++) {
        char one[80];
        snprintf(one, sizeof one, "%s%s %s %.3g–%.3g", k ? ", " : " · ", ids[k], sym, alo[k],
                 ahi[k]);
        if (!ex->view.utf8)
            snprintf(one, sizeof one, "%s%s %s %.3g-%.3g", k ? ", " : " . ", ids[k], sym, alo[k],
                     ahi[k]);
        strncat(list, one, sizeof list - strlen(list) - 1);
    }
    if (isfinite(at))
        snprintf(t, sizeof t, "average progression (l/period)%s · largest %+.5f at %s = %g", list,
                 best, sym, at);
    else
        snprintf(t, sizeof t, "average progression (l/period) against %s%s", sym, list);
    const char *leg = ex->view.color ? " ↑ blue  ↓ vermilion" : " ↑ and ↓ overlaid";
    int both_ways = w->cfg.direction == SWEEP_BOTH, lg = both_ways ? tui_shown_width(ex, leg) : 0;
    /* the title stops short of the legend */
    tui_put(ex, r->y, r->x + 1, r->w - 1 - (lg ? lg + 1 : 0), tui_attr(ex, CP_TITLE, 0), t);
    if (both_ways) /* which pass is which, at the right end */
        tui_put(ex, r->y, r->x + r->w - lg, lg, tui_attr(ex, CP_DIM, A_BOLD), leg);
}
