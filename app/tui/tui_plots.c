/*
 * The explorer's plots of the run (tui_panes.h): the phase plot, the time plot and the strip
 * of the average per change, each drawn every frame on its braille canvas from the run's
 * record (tui_record.h). Ranges grow at once and shrink slowly (theta, theta', X'), or page
 * in steps for the drifting X, so ticks do not slide; a zoomed window (tui_zoom.h) replaces
 * the automatic range, and the cursor is read out in the pane's title.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_panes.h"
#include "tui_paint.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void plot_coords(const explorer *ex, const double y[4], double *px, double *py)
{
    if (ex->view.ui.plot == 0) {
        *px = y[0];
        *py = y[1];
    } else {
        *px = y[2];
        *py = y[3];
    }
}

int tui_plot_begin(const tui_rect *r, int lw, int min_cw, int min_ch, tui_canvas *c,
                   tui_plot_box *b)
{
    b->lw = lw;
    b->col = r->x + lw + 1;
    b->row = r->y + 1;
    b->cw = r->w - lw - 2;
    b->ch = r->h - 3;
    if (b->cw < min_cw || b->ch < min_ch)
        return 0;
    if (c->w != b->cw || c->h != b->ch)
        tui_canvas_resize(c, b->cw, b->ch);
    else
        tui_canvas_clear(c);
    return 1;
}

void tui_draw_cursor(explorer *ex, const tui_zoom *z, const tui_plot_box *b, const char *xs,
                     const char *ys, int title_row, int x_end)
{
    if (!z->cursor)
        return;
    int px, py;
    if (tui_map_dot(&z->shown, z->cx, z->cy, &px, &py)) {
        int c = b->col + px / 2, r = b->row + py / 4;
        tui_glyph(ex, r, c, ex->view.utf8 ? "┼" : "+", tui_attr(ex, CP_CUR, A_BOLD));
    }
    char t[128];
    int left = b->col - b->lw; /* the pane's first column inside its border */
    snprintf(t, sizeof t, " cursor %s %.6g  %s %.6g ", xs, z->cx, ys, z->cy);
    if (tui_shown_width(ex, t) > x_end - left)
        snprintf(t, sizeof t, " %s %.4g %s %.4g ", xs, z->cx, ys, z->cy);
    int w = tui_shown_width(ex, t), at = x_end - w < left ? left : x_end - w;
    tui_put(ex, title_row, at, x_end - at, tui_attr(ex, CP_CUR, A_REVERSE), t);
}

void tui_draw_phase(explorer *ex, const tui_stats *st)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_plot;
    if (ex->view.range_mode != ex->view.ui.plot) {
        ex->view.rx.valid = ex->view.ry.valid = 0;
        ex->view.range_mode = ex->view.ui.plot;
    }
    (void)st;
    int per = ex->jobs.motion.period;
    double periods = per > 0 ? 2.0 * per : 4.0;
    if (periods < 4)
        periods = 4;
    if (periods > 32)
        periods = 32;
    size_t n = tui_record_trail(&ex->run.rec, periods);
    /* the motion since the last change only (the old orbit is another motion's) */
    const tui_strip *sp = &ex->run.strip;
    double since = sp->n ? sp->seg[sp->n - 1].tau : -HUGE_VAL;
    while (n > 1 && tui_record_sample(&ex->run.rec, n - 1)->tau < since)
        n--;
    if (ex->view.ui.refit) {
        ex->view.rx.valid = ex->view.ry.valid = ex->view.rty.valid = ex->view.rsy.valid = 0;
        ex->view.rpx.valid = ex->view.rpy.valid = 0;
        ex->view.ui.refit = 0;
    }
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (size_t k = 0; k < n; k++) {
        double x, y;
        plot_coords(ex, tui_record_sample(&ex->run.rec, k)->y, &x, &y);
        xlo = fmin(xlo, x);
        xhi = fmax(xhi, x);
        ylo = fmin(ylo, y);
        yhi = fmax(yhi, y);
    }
    size_t npc = tui_record_npc(&ex->run.rec, NPC_SHOWN);
    if (n > 0) {
        if (ex->view.ui.plot == 1)
            tui_range_page(&ex->view.rx, xlo, xhi); /* X drifts: a window that jumps, not slides */
        else
            tui_range_update(&ex->view.rx, xlo, xhi);
        tui_range_update(&ex->view.ry, ylo, yhi);
    }
    tui_map m = {ex->view.rx.lo, ex->view.rx.hi, ex->view.ry.lo, ex->view.ry.hi, 0, 0};
    tui_zoom *z = &ex->view.ui.zphase;
    tui_zoom_window(z, &m.x0, &m.x1, &m.y0, &m.y1);
    /* a gutter as wide as the y labels need (a motion at rest: 8.2345e-06) */
    int lw = tui_tick_labels_width(m.y0, m.y1, 5);
    if (!tui_plot_begin(r, lw > 6 ? (lw < 12 ? lw : 12) : 6, 4, 2, c, &b))
        return;
    m.pw = 2 * b.cw;
    m.ph = 4 * b.ch;
    tui_zoom_shown(z, &m, b.col, b.row);
    int ox = 0, oy = 0;
    for (size_t k = n; k-- > 0;) {
        int px, py;
        double x, y;
        plot_coords(ex, tui_record_sample(&ex->run.rec, k)->y, &x, &y);
        tui_map_dot(&m, x, y, &px, &py);
        int layer = k < n / 3 ? 3 : k < 2 * n / 3 ? 2 : 1;
        if (k + 1 < n)
            tui_canvas_line(c, ox, oy, px, py, layer);
        ox = px;
        oy = py;
    }
    for (size_t k = 0; k < npc; k++) {
        double x, y;
        int px, py;
        plot_coords(ex, tui_record_pc(&ex->run.rec, k), &x, &y);
        if (tui_map_dot(&m, x, y, &px, &py)) {
            tui_canvas_set(c, px, py, 4);
            tui_canvas_set(c, px + 1, py, 4);
            tui_canvas_set(c, px, py + 1, 4);
            tui_canvas_set(c, px + 1, py + 1, 4);
        }
    }
    if (n > 0) {
        int px, py;
        double x, y;
        plot_coords(ex, tui_record_sample(&ex->run.rec, 0)->y, &x, &y);
        tui_map_dot(&m, x, y, &px, &py);
        for (int d = -1; d <= 1; d++) {
            tui_canvas_set(c, px + d, py, 5);
            tui_canvas_set(c, px, py + d, 5);
        }
    }
    static const int pairs[] = {0, CP_OLD, CP_MID, CP_NEW, CP_PC, CP_CUR};
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 6, 4);
    int th = ex->view.ui.plot == 0;
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, th ? "θ (rad)" : "X (l)");
    char t[96];
    snprintf(t, sizeof t, "%s%s", th ? "phase: θ′ (rad/τ) against θ" : "phase: X′ (l/τ) against X",
             z->on ? " · zoomed, 0 fits" : "");
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    if (z->cursor) {
        tui_draw_cursor(ex, z, &b, th ? "θ" : "X", th ? "θ′" : "X′", r->y, r->x + r->w);
        return;
    }
    char leg[96];
    snprintf(leg, sizeof leg, "%s Poincaré τ=nT",
             ex->view.utf8 && ex->view.color ? "⣿"
             : ex->view.utf8                 ? "•"
                                             : "o");
    int lwid = tui_shown_width(ex, leg), tw = tui_shown_width(ex, t);
    if (r->w - lwid - 2 > tw + 1)
        tui_put(ex, r->y, r->x + r->w - lwid - 1, lwid, tui_attr(ex, CP_PC, 0), leg);
}

void tui_draw_time(explorer *ex)
{
    const tui_rect *r = &ex->view.L.timeplot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_time;
    if (!tui_plot_begin(r, 7, 4, 1, c, &b))
        return;
    int k_th = ex->view.ui.timeplot == 1 ? 0 : 2;
    size_t n = tui_record_trail(&ex->run.rec, TIME_PERS);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t k = 0; k < n; k++) {
        double v = tui_record_sample(&ex->run.rec, k)->y[k_th];
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    if (ex->view.time_mode != ex->view.ui.timeplot) {
        ex->view.rty.valid = 0;
        ex->view.time_mode = ex->view.ui.timeplot;
    }
    /* X drifts: a window that jumps by quarters; theta: grows at once, shrinks slowly */
    if (n > 0 && k_th == 2)
        tui_range_page(&ex->view.rty, lo, hi);
    else if (n > 0)
        tui_range_update(&ex->view.rty, lo, hi);
    double tau = sim_tau(ex->run.s), t0 = tau - TIME_PERS * ex->run.rec.T;
    /* never before the first sample kept (omega -> 0: ten periods reach back before tau = 0) */
    if (n > 0 && tui_record_sample(&ex->run.rec, n - 1)->tau > t0)
        t0 = tui_record_sample(&ex->run.rec, n - 1)->tau;
    if (!(tau > t0))
        t0 = tau - 1;
    tui_map m = {t0, tau, ex->view.rty.lo, ex->view.rty.hi, 2 * b.cw, 4 * b.ch};
    int ox = 0, oy = 0;
    for (size_t k = n; k-- > 0;) {
        const tui_sample *sm = tui_record_sample(&ex->run.rec, k);
        int px, py;
        tui_map_dot(&m, sm->tau, sm->y[k_th], &px, &py);
        int stuck = sm->phase == PHASE_STICK && ex->run.p.friction == FRICTION_EXACT;
        if (k + 1 < n)
            tui_canvas_line(c, ox, oy, px, py, stuck ? 2 : 1);
        ox = px;
        oy = py;
    }
    static const int pairs[] = {0, CP_MID, CP_STICK};
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 3, 0);
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, "τ");
    char t[160];
    snprintf(t, sizeof t, "%s against τ, the last %d periods", k_th ? "X (l)" : "θ (rad)",
             TIME_PERS);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    const char *leg =
        ex->view.color ? "amber: stuck · 3 4 5: X θ avg" : "bold: stuck · 3 4 5: X θ avg";
    int lw2 = tui_shown_width(ex, leg);
    if (r->w > lw2 + tui_shown_width(ex, t) + 3)
        tui_put(ex, r->y, r->x + r->w - lw2 - 1, lw2,
                ex->view.color ? tui_attr(ex, CP_STICK, 0) : 0, leg);
}

/* The average progression of each stretch between changes, as bars over zero, the newest
 * (still being measured) last; under each bar what started it. */
void tui_draw_strip(explorer *ex)
{
    const tui_rect *r = &ex->view.L.timeplot;
    const tui_strip *s = &ex->run.strip;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_time;
    if (!tui_plot_begin(r, 8, 8, 1, c, &b))
        return;
    /* as many stretches as fit at 8 columns each (a label of 7: "ω 1e-9"), the newest */
    int fit = b.cw / 8, first = s->n > fit ? s->n - fit : 0, shown = s->n - first;
    double lo = 0, hi = 0;
    for (int k = first; k < s->n; k++)
        if (isfinite(s->seg[k].avg)) {
            lo = fmin(lo, s->seg[k].avg);
            hi = fmax(hi, s->seg[k].avg);
        }
    if (hi - lo <= 0)
        hi = lo + 1e-3;
    double pad = 0.08 * (hi - lo);
    tui_map m = {
        0,       shown > 0 ? shown : 1, lo - (lo < 0 ? pad : 0), hi + (hi > 0 ? pad : 0), 2 * b.cw,
        4 * b.ch};
    int colw = shown > 0 ? b.cw / shown : b.cw;
    if (colw > 14)
        colw = 14;
    int zx, zy;
    tui_map_dot(&m, 0, 0, &zx, &zy);
    for (int k = first; k < s->n; k++) {
        int j = k - first;
        const tui_segment *g = &s->seg[k];
        int x0 = 2 * j * colw + 1, x1 = 2 * (j + 1) * colw - 3;
        if (isfinite(g->avg)) {
            int px, py;
            tui_map_dot(&m, 0, g->avg, &px, &py);
            int y0 = zy < py ? zy : py, y1 = zy < py ? py : zy;
            for (int x = x0; x <= x1; x++)
                tui_canvas_line(c, x, y0, x, y1, k == s->n - 1 ? 2 : 1);
        }
    }
    static const int pairs[] = {0, CP_MID, CP_NEW};
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 3, 0);
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 0, NULL);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    for (int k = first; k < s->n; k++) {
        int j = k - first;
        char lab[64];
        snprintf(lab, sizeof lab, "%s", s->seg[k].what);
        tui_put(ex, b.row + b.ch + 1, b.col + j * colw, colw - 1,
                k == s->n - 1 ? tui_attr(ex, CP_NEW, 0) : dim, lab);
    }
    char t[200];
    const tui_segment *g = s->n ? &s->seg[s->n - 1] : NULL;
    if (g && s->n >= 2 && isfinite(g->avg) && isfinite(s->seg[s->n - 2].avg))
        snprintf(t, sizeof t, "average (l/period) per change · now %+.5f over %d T, before %+.5f",
                 g->avg, g->n, s->seg[s->n - 2].avg);
    else
        snprintf(t, sizeof t, "average progression (l/period) of each stretch between changes");
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
}
