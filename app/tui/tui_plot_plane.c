/*
 * The curves' plane (V in the sweep view, tui_panes.h): the special points of the branch in P
 * followed in Q (tui_curve.h) as lines in the plane (P across, Q up), each kind its colour and
 * letter (F fold, D period doubling, P pitchfork, T torus, S stick onset, G graze, R reversal,
 * L lift-off, 0 zero progression, O optimum) at the point it started from, the line Q = the
 * value the branch was followed at dashed, and where the run is now marked; 8 goes back to the
 * diagram.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "tui_paint.h"
#include "tui_panes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static char curve_letter(int kind)
{
    static const char letters[CURVE_NKINDS] = {'F', 'D', 'P', 'T', 'S', 'G', 'R', 'L', '0', 'O'};
    return kind >= 0 && kind < CURVE_NKINDS ? letters[kind] : '?';
}

/* A kind's colour among the attractors' (tui_colour.h), grey left for the branch's line. */
static int curve_colour(int kind)
{
    return kind % TC_GREY;
}

void tui_draw_plane(explorer *ex)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_plot;
    tui_curves *w = &ex->jobs.curves;
    if (!ex->jobs.curves_live || !tui_plot_begin(r, 6, 4, 2, c, &b))
        return;
    const curve_config *cf = &w->cfg;
    tui_map m = {w->h.lo, w->h.hi, cf->from2, cf->to2, 2 * b.cw, 4 * b.ch};
    tui_zoom_shown(&ex->view.ui.zsweep, &m, b.col, b.row);
    int px, py, ox = 0, oy = 0, phase = 0;
    tui_map_dot(&m, m.x0, cf->start2, &ox, &oy); /* the branch's line, dashed */
    tui_map_dot(&m, m.x1, cf->start2, &px, &py);
    tui_canvas_dashed(c, ox, oy, px, py, 1 + TC_GREY, 2, &phase);
    pthread_mutex_lock(&w->h.mx);
    int seen[CURVE_NKINDS] = {0};
    for (size_t k = 0; k < w->ncv; k++) {
        const curve_curve *cv = &w->cv[k];
        int layer = 1 + curve_colour(cv->kind);
        seen[cv->kind % CURVE_NKINDS] = 1;
        for (size_t i = 0; i < cv->npts; i++) {
            tui_map_dot(&m, cv->pts[i].p, cv->pts[i].q, &px, &py);
            if (i > 0)
                tui_canvas_line(c, ox, oy, px, py, layer);
            ox = px;
            oy = py;
        }
    }
    int pairs[1 + TC_COUNT];
    pairs[0] = 0;
    for (int k = 0; k < TC_COUNT; k++)
        pairs[1 + k] = CP_ATTR + k;
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 1 + TC_COUNT, 0);
    for (size_t k = 0; k < w->ncv; k++) /* each curve's letter where it started */
        if (tui_map_dot(&m, w->cv[k].p0, w->cv[k].q0, &px, &py)) {
            char t[2] = {curve_letter(w->cv[k].kind), 0};
            tui_put(ex, b.row + py / 4, b.col + px / 2, 1,
                    tui_attr(ex, CP_ATTR + curve_colour(w->cv[k].kind), A_BOLD), t);
        }
    int fin = atomic_load(&w->h.job.finished);
    size_t ncv = w->ncv;
    pthread_mutex_unlock(&w->h.mx);
    const param_info *ep = params_info((size_t)cf->cont.param),
                     *eq = params_info((size_t)cf->param2);
    const char *sp = ex->view.utf8 ? ep->symbol : ep->ascii,
               *sq = ex->view.utf8 ? eq->symbol : eq->ascii;
    if (tui_map_dot(&m, params_get(&ex->run.p, cf->cont.param), params_get(&ex->run.p, cf->param2),
                    &px, &py))
        tui_glyph(ex, b.row + py / 4, b.col + px / 2, ex->view.utf8 ? "◆" : "@",
                  tui_attr(ex, CP_CUR, A_BOLD | A_REVERSE));
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, sp);
    char t[200];
    snprintf(t, sizeof t, "curves in (%s, %s): %zu%s ·", sp, sq, ncv, fin ? "" : " …");
    int x = r->x + 1, x_end = r->x + r->w - 1;
    tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_TITLE, 0), t);
    x += tui_shown_width(ex, t);
    int named = 1; /* each kind its letter and name while they fit, then its letter alone */
    for (int k = 0; k < CURVE_NKINDS && x + 2 < x_end; k++)
        if (seen[k]) {
            char one[48];
            snprintf(one, sizeof one, " %c %s", curve_letter(k), curve_kind_name(k));
            named = named && x + tui_shown_width(ex, one) + 14 < x_end;
            if (!named)
                snprintf(one, sizeof one, " %c", curve_letter(k));
            tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_ATTR + curve_colour(k), A_BOLD), one);
            x += tui_shown_width(ex, one);
        }
    const char *tail = " · 8 diagram";
    if (x + tui_shown_width(ex, tail) < x_end)
        tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_DIM, 0), tail);
    /* Q's name on the y axis: at the top of its label gutter */
    tui_put(ex, b.row, r->x + 1, b.lw - 1, tui_attr(ex, CP_DIM, A_BOLD), sq);
}
