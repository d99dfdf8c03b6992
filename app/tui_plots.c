/*
 * The explorer's plot panes (tui_draw.h): each is drawn every frame on its braille canvas
 * from the run's record (tui_record.h) or the live sweep's arrays (read under its mutex), with
 * an axis range that grows at once and shrinks slowly so the plots do not jump.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_draw.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void plot_coords(const explorer *ex, const double y[4], double *px, double *py)
{
    if (ex->ui.plot == 0) {
        *px = y[0];
        *py = y[1];
    } else {
        *px = y[2];
        *py = y[3];
    }
}

void tui_draw_phase(explorer *ex, const tui_stats *st)
{
    const tui_rect *r = &ex->L.plot;
    int lw = 6;
    int col = r->x + lw + 1, row = r->y + 1;
    int cw = r->w - lw - 2, ch = r->h - 3;
    if (cw < 4 || ch < 2)
        return;
    tui_canvas *c = &ex->cv_plot;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    if (ex->range_mode != ex->ui.plot) {
        ex->rx.valid = ex->ry.valid = 0;
        ex->range_mode = ex->ui.plot;
    }
    double periods = st->period > 0 ? 2.0 * st->period : 4.0;
    if (periods < 4)
        periods = 4;
    if (periods > 32)
        periods = 32;
    size_t n = tui_record_trail(&ex->rec, periods);
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (size_t k = 0; k < n; k++) {
        double x, y;
        plot_coords(ex, tui_record_sample(&ex->rec, k)->y, &x, &y);
        xlo = fmin(xlo, x);
        xhi = fmax(xhi, x);
        ylo = fmin(ylo, y);
        yhi = fmax(yhi, y);
    }
    size_t npc = tui_record_npc(&ex->rec, NPC_SHOWN);
    if (n > 0) {
        if (ex->ui.plot == 1)
            ex->rx.valid = 0; /* X drifts: follow it */
        tui_range_update(&ex->rx, xlo, xhi);
        tui_range_update(&ex->ry, ylo, yhi);
    }
    tui_map m = {ex->rx.lo, ex->rx.hi, ex->ry.lo, ex->ry.hi, 2 * cw, 4 * ch};
    int ox = 0, oy = 0;
    for (size_t k = n; k-- > 0;) {
        int px, py;
        double x, y;
        plot_coords(ex, tui_record_sample(&ex->rec, k)->y, &x, &y);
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
        plot_coords(ex, tui_record_pc(&ex->rec, k), &x, &y);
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
        plot_coords(ex, tui_record_sample(&ex->rec, 0)->y, &x, &y);
        tui_map_dot(&m, x, y, &px, &py);
        for (int d = -1; d <= 1; d++) {
            tui_canvas_set(c, px + d, py, 5);
            tui_canvas_set(c, px, py + d, 5);
        }
    }
    static const int pairs[] = {0, CP_OLD, CP_MID, CP_NEW, CP_PC, CP_CUR};
    tui_draw_canvas(ex, c, row, col, pairs, 6, 4);
    tui_draw_axes(ex, row, col, cw, ch, lw, &m, 1);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0),
            ex->ui.plot == 0 ? "phase θ–θ′" : "phase X′–X");
    char leg[96];
    snprintf(leg, sizeof leg, "%s Poincaré τ=nT",
             ex->utf8 && ex->color ? "⣿"
             : ex->utf8            ? "•"
                                   : "o");
    int lwid = tui_shown_width(ex, leg);
    if (r->w - lwid - 1 > 22)
        tui_put(ex, r->y, r->x + r->w - lwid - 1, lwid, tui_attr(ex, CP_PC, 0), leg);
    tui_put(ex, r->y + r->h - 1, r->x + r->w - 3, 3, dim, ex->ui.plot == 0 ? "θ" : "X");
}

void tui_draw_sweep(explorer *ex)
{
    const tui_rect *r = &ex->L.plot;
    tui_sweep *w = &ex->sw;
    int lw = 6;
    int col = r->x + lw + 1, row = r->y + 1;
    int cw = r->w - lw - 2, ch = r->h - 3;
    if (cw < 4 || ch < 2 || !ex->sweep_live)
        return;
    tui_canvas *c = &ex->cv_plot;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    pthread_mutex_lock(&w->mx);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i < w->npts; i++)
        for (int k = 0; k < w->count[i]; k++) {
            lo = fmin(lo, w->theta[i * w->per + k]);
            hi = fmax(hi, w->theta[i * w->per + k]);
        }
    if (lo <= hi)
        tui_range_update(&ex->rsy, lo, hi);
    else
        ex->rsy = (tui_range){-1, 1, 0};
    tui_map m = {w->from, w->to, ex->rsy.lo, ex->rsy.hi, 2 * cw, 4 * ch};
    for (int i = 0; i < w->npts; i++)
        for (int k = 0; k < w->count[i]; k++) {
            int px, py;
            if (tui_map_dot(&m, w->value[i], w->theta[i * w->per + k], &px, &py))
                tui_canvas_set(c, px, py, 1);
        }
    int ndone = w->ndone, nfailed = w->nfailed, npts = w->npts;
    pthread_mutex_unlock(&w->mx);
    /* The current value of the parameter as a marker column. */
    int px, py;
    if (tui_map_dot(&m, params_get(&ex->p, w->param), m.y0, &px, &py))
        for (int y = 0; y < 4 * ch; y += 3)
            tui_canvas_set(c, px, y, 2);
    static const int pairs[] = {0, CP_SWEEP, CP_DIM};
    tui_draw_canvas(ex, c, row, col, pairs, 3, 0);
    tui_draw_axes(ex, row, col, cw, ch, lw, &m, 1);
    const param_info *e = params_info((size_t)w->param);
    char t[256];
    int fin = atomic_load(&w->finished);
    snprintf(t, sizeof t, "sweep %s: θ at τ=nT · %d/%d%s%s", ex->utf8 ? e->symbol : e->ascii, ndone,
             npts, fin ? (atomic_load(&w->cancel) ? " cancelled" : " done") : "",
             fin ? " · Esc closes" : " · Esc cancels");
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    if (nfailed) {
        char f[64];
        snprintf(f, sizeof f, "%d stopped (lift-off/divergence)", nfailed);
        tui_put(ex, r->y + r->h - 1, r->x + 1, r->w - 4, tui_attr(ex, CP_ERR, 0), f);
    }
    tui_put(ex, r->y + r->h - 1, r->x + r->w - 3, 3, tui_attr(ex, CP_DIM, 0),
            ex->utf8 ? e->symbol : e->ascii);
}

void tui_draw_capsule(explorer *ex)
{
    const tui_rect *r = &ex->L.capsule;
    double y[4];
    sim_state(ex->s, y);
    int ph = sim_phase(ex->s);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), "CAPSULE");
    char ind[32];
    int pair;
    if (ex->status) {
        snprintf(ind, sizeof ind, "STOPPED");
        pair = CP_ERR;
    } else if (ph == PHASE_STICK && ex->p.friction == FRICTION_EXACT) {
        snprintf(ind, sizeof ind, "STICK");
        pair = CP_STICK;
    } else {
        snprintf(ind, sizeof ind, "SLIP %s", y[3] >= 0 ? "→" : "←");
        pair = CP_SLIP;
    }
    int iw = tui_shown_width(ex, ind);
    tui_put(ex, r->y, r->x + r->w - iw - 1, iw, tui_attr(ex, pair, A_BOLD), ind);
    int ch = r->h - 3, cw = r->w;
    if (ch < 2)
        return;
    /* The state and the forces, in the sky above the pendulum when there is room. */
    int free_rows = (int)((4 * ch - 2 - 1.45 * fmin(2 * cw / 2.3, 4 * ch / 1.6)) / 4) - 1;
    if (free_rows >= 2) {
        model_eval me;
        int mph = ph;
        if (ex->p.friction == FRICTION_SIGN)
            mph = y[3] > 0 ? PHASE_FWD : y[3] < 0 ? PHASE_BWD : PHASE_STICK;
        int ok = model_eval_phase(&ex->p, sim_tau(ex->s), y, mph, &me) == 0;
        char l[5][96];
        snprintf(l[0], sizeof l[0], "θ  %+8.4f rad", y[0]);
        snprintf(l[1], sizeof l[1], "θ′ %+8.4f", y[1]);
        snprintf(l[2], sizeof l[2], "X′ %+8.4f", y[3]);
        if (ok) {
            snprintf(l[3], sizeof l[3], "N  %8.4f mg", me.N);
            snprintf(l[4], sizeof l[4], "F  %+8.4f mg", me.F);
        } else {
            snprintf(l[3], sizeof l[3], "N  —");
            snprintf(l[4], sizeof l[4], "F  —");
        }
        for (int k = 0; k < 5 && k < free_rows; k++)
            tui_put(ex, r->y + 1 + k, r->x + 1, r->w - 2, k < 3 ? A_NORMAL : dim, l[k]);
    }
    tui_canvas *c = &ex->cv_cap;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    int pw = 2 * cw, ph_ = 4 * ch;
    double s = fmin(pw / 2.3, ph_ / 1.6); /* dots per l */
    double ground = ph_ - 2;
    double cx = pw / 2.0;
    double bw = 0.9 * s, bh = 0.35 * s;
    int gy = (int)ground;
    tui_canvas_line(c, 0, gy, pw - 1, gy, 1);
    /* Hatching under the ground moves with X so the motion shows. */
    double spacing = 0.2;
    double first = ceil((y[2] - cx / s) / spacing) * spacing;
    for (double xw = first; (xw - y[2]) * s + cx < pw; xw += spacing) {
        int hx = (int)floor((xw - y[2]) * s + cx);
        tui_canvas_line(c, hx, gy + 1, hx - 1, gy + 2, 1);
    }
    int x0 = (int)(cx - bw / 2), x1 = (int)(cx + bw / 2);
    int y0 = (int)(ground - bh), y1 = gy - 1;
    tui_canvas_line(c, x0, y0, x1, y0, 2);
    tui_canvas_line(c, x0, y1, x1, y1, 2);
    tui_canvas_line(c, x0, y0, x0, y1, 2);
    tui_canvas_line(c, x1, y0, x1, y1, 2);
    /* Pendulum: pivot on the top of the capsule, ball at (-sin th, cos th) l (MODEL.md 3's
     * energy has the coupling -X' th' cos th, so theta > 0 leans the ball backward). */
    double pxv = cx, pyv = ground - bh;
    double bx = pxv - s * sin(y[0]) * 0.95, by = pyv - s * cos(y[0]) * 0.95;
    tui_canvas_line(c, (int)pxv, (int)pyv, (int)lround(bx), (int)lround(by), 3);
    double rad = fmax(1.5, 0.09 * s);
    for (int dy = -(int)rad; dy <= (int)rad; dy++)
        for (int dx = -(int)rad; dx <= (int)rad; dx++)
            if (dx * dx + dy * dy <= rad * rad + 0.5)
                tui_canvas_set(c, (int)lround(bx) + dx, (int)lround(by) + dy, 4);
    int boxpair = pair == CP_ERR ? CP_ERR : pair;
    const int pairs[] = {0, CP_DIM, boxpair, 0, CP_BALL};
    tui_draw_canvas(ex, c, r->y + 1, r->x, pairs, 5, 0);
    /* Track: one character per 0.05 l, a bar at every half l, the capsule in the middle. */
    int tr = r->y + r->h - 2, mid = r->w / 2;
    for (int j = 0; j < r->w; j++) {
        double a = y[2] + (j - mid - 0.5) * 0.05, b = a + 0.05;
        int bar = floor(b / 0.5) != floor(a / 0.5);
        const char *g = j == mid ? (ex->utf8 ? "●" : "O") : bar ? "|" : (ex->utf8 ? "·" : ".");
        tui_glyph(ex, tr, r->x + j, g, j == mid ? tui_attr(ex, pair, A_BOLD) : dim);
    }
    tui_putf(ex, r->y + r->h - 1, r->x + 1, r->w - 1, A_NORMAL, "X %.3f l · %.1f cm", y[2],
             y[2] * ex->p.l * 100);
}

/* While a sweep is shown: its average progression against the parameter, in the time plot's
 * place (the paper's Figs. 7 and 11). */
void tui_draw_sweep_progress(explorer *ex)
{
    const tui_rect *r = &ex->L.timeplot;
    tui_sweep *w = &ex->sw;
    int lw = 8;
    int col = r->x + lw + 1, row = r->y + 1;
    int cw = r->w - lw - 2, ch = r->h - 1;
    if (cw < 4 || ch < 1)
        return;
    tui_canvas *c = &ex->cv_time;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    pthread_mutex_lock(&w->mx);
    double lo = HUGE_VAL, hi = -HUGE_VAL, best = -HUGE_VAL, at = NAN;
    for (int i = 0; i < w->npts; i++)
        if (isfinite(w->avg[i])) {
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
    tui_map m = {w->from, w->to, lo - pad, hi + pad, 2 * cw, 4 * ch};
    int px, py, ox = 0, oy = 0, have = 0;
    for (int x = 0; x < 2 * cw; x += 2)
        if (tui_map_dot(&m, w->from + (w->to - w->from) * x / (2.0 * cw - 1), 0, &px, &py))
            tui_canvas_set(c, px, py, 1);
    for (int i = 0; i < w->npts; i++) {
        if (!isfinite(w->avg[i])) {
            have = 0;
            continue;
        }
        tui_map_dot(&m, w->value[i], w->avg[i], &px, &py);
        if (have)
            tui_canvas_line(c, ox, oy, px, py, 2);
        tui_canvas_set(c, px, py, 2);
        ox = px;
        oy = py;
        have = 1;
    }
    pthread_mutex_unlock(&w->mx);
    static const int pairs[] = {0, CP_DIM, CP_NEW};
    tui_draw_canvas(ex, c, row, col, pairs, 3, 0);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_vrule(ex, col - 1, row, row + ch - 1, dim);
    char a[32], b[32];
    tui_fmt_short(a, sizeof a, m.y1, lw - 1);
    tui_fmt_short(b, sizeof b, m.y0, lw - 1);
    tui_put(ex, row, col - 1 - (int)strlen(a), lw, dim, a);
    if (ch > 1)
        tui_put(ex, row + ch - 1, col - 1 - (int)strlen(b), lw, dim, b);
    const param_info *e = params_info((size_t)w->param);
    const char *sym = ex->utf8 ? e->symbol : e->ascii;
    char t[200];
    if (isfinite(at))
        snprintf(t, sizeof t,
                 "average progression (l/period) against %s · largest %+.5f at %s = %g", sym, best,
                 sym, at);
    else
        snprintf(t, sizeof t, "average progression (l/period) against %s", sym);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
}

void tui_draw_time(explorer *ex)
{
    const tui_rect *r = &ex->L.timeplot;
    int lw = 7;
    int col = r->x + lw + 1, row = r->y + 1;
    int cw = r->w - lw - 2, ch = r->h - 1;
    if (cw < 4 || ch < 1)
        return;
    tui_canvas *c = &ex->cv_time;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    int k_th = ex->ui.timeplot == 1 ? 0 : 2;
    size_t n = tui_record_trail(&ex->rec, TIME_PERS);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t k = 0; k < n; k++) {
        double v = tui_record_sample(&ex->rec, k)->y[k_th];
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    if (ex->time_mode != ex->ui.timeplot) {
        ex->rty.valid = 0;
        ex->time_mode = ex->ui.timeplot;
    }
    /* The window scrolls and X drifts: fit the data of this frame (no slow shrinking). */
    ex->rty.valid = 0;
    if (n > 0)
        tui_range_update(&ex->rty, lo, hi);
    double tau = sim_tau(ex->s);
    tui_map m = {tau - TIME_PERS * ex->rec.T, tau, ex->rty.lo, ex->rty.hi, 2 * cw, 4 * ch};
    int ox = 0, oy = 0;
    for (size_t k = n; k-- > 0;) {
        const tui_sample *sm = tui_record_sample(&ex->rec, k);
        int px, py;
        tui_map_dot(&m, sm->tau, sm->y[k_th], &px, &py);
        int stuck = sm->phase == PHASE_STICK && ex->p.friction == FRICTION_EXACT;
        if (k + 1 < n)
            tui_canvas_line(c, ox, oy, px, py, stuck ? 2 : 1);
        ox = px;
        oy = py;
    }
    static const int pairs[] = {0, CP_MID, CP_STICK};
    tui_draw_canvas(ex, c, row, col, pairs, 3, 0);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_vrule(ex, col - 1, row, row + ch - 1, dim);
    char a[32], b[32];
    tui_fmt_short(a, sizeof a, ex->rty.hi, lw - 1);
    tui_fmt_short(b, sizeof b, ex->rty.lo, lw - 1);
    tui_put(ex, row, col - 1 - (int)strlen(a), lw, dim, a);
    if (ch > 1)
        tui_put(ex, row + ch - 1, col - 1 - (int)strlen(b), lw, dim, b);
    char t[160];
    snprintf(t, sizeof t, "%s(τ), last %d periods", ex->ui.timeplot ? "θ" : "X", TIME_PERS);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    char leg[64];
    snprintf(leg, sizeof leg, "amber: stuck · 3/4 switch X/θ");
    int lw2 = tui_shown_width(ex, leg);
    if (r->w > lw2 + 40)
        tui_put(ex, r->y, r->x + r->w - lw2 - 1, lw2, ex->color ? tui_attr(ex, CP_STICK, 0) : dim,
                ex->color ? leg : "bold: stuck · 3/4 switch X/θ");
}
