/*
 * The sweep view's panes (tui_panes.h): the bifurcation diagram (theta at tau = nT against the
 * parameter) in the phase plot's place and the average progression against the parameter in
 * the time plot's, from the live sweep's arrays and the continuation's branches, each read
 * under its mutex. Every point takes its attractor's colour (tui_colour.h), as every view does;
 * with both directions the upward pass is drawn on the left dot of a cell's pair and the
 * downward one on the right, so hysteresis shows where the passes differ. Points of two
 * attractors are never joined. The branches are drawn over them, solid where the orbit is
 * stable and dashed where it is not, their special points marked by a letter. The cursor goes
 * from point to point (tui_act_cursor.c) and reads the point out on the title row.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_paint.h"
#include "tui_panes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { L_BRANCH = TC_COUNT + 1, L_NOW, L_LAYERS }; /* canvas layers after the colours' */

/* The canvas colour pairs of the layers: the attractors', the branches', the marker's. */
static void layer_pairs(int *pairs)
{
    pairs[0] = 0;
    for (int k = 0; k < TC_COUNT; k++)
        pairs[1 + k] = CP_ATTR + k;
    pairs[L_BRANCH] = CP_CUR;
    pairs[L_NOW] = CP_DIM;
}

/* The letter marking a special point's kind on the plots. */
static char special_letter(int kind)
{
    switch (kind) {
    case CONT_FOLD:
        return 'F';
    case CONT_PD:
        return 'D';
    case CONT_TORUS:
        return 'T';
    case CONT_PITCHFORK:
        return 'P';
    case CONT_BRANCH_POINT:
        return 'B';
    case CONT_OPTIMUM:
        return 'O';
    case CONT_LIFTOFF:
    case CONT_DELTA:
        return 'X';
    default:
        return 'e'; /* a change of the event sequence */
    }
}

/* The view's parameter range and what shows of it. */
typedef struct sweep_view {
    int param;
    int have_sweep; /* the sweep is of this parameter */
    int both;       /* both passes */
    double x0, x1;  /* the range (the sweep's, else the continuation's) */
} sweep_view;

static int view_of(explorer *ex, sweep_view *v)
{
    v->param = tui_act_view_param(ex);
    if (v->param < 0)
        return 0;
    v->have_sweep = ex->jobs.sweep_live && ex->jobs.sw.param == v->param;
    v->both = v->have_sweep && ex->jobs.sw.cfg.direction == SWEEP_BOTH;
    const explorer_jobs *j = &ex->jobs;
    v->x0 = v->have_sweep ? j->sw.from : j->cont_live ? j->cont.h.lo : j->curves.h.lo;
    v->x1 = v->have_sweep ? j->sw.to : j->cont_live ? j->cont.h.hi : j->curves.h.hi;
    if (ex->jobs.cont_live && v->have_sweep) {
        v->x0 = fmin(v->x0, ex->jobs.cont.h.lo);
        v->x1 = fmax(v->x1, ex->jobs.cont.h.hi);
    }
    return v->x1 > v->x0;
}

/* Lock what the view reads (the sweep's, then the continuation's mutex). */
static void lock(explorer *ex, const sweep_view *v, int on)
{
    if (on) {
        if (v->have_sweep)
            pthread_mutex_lock(&ex->jobs.sw.mx);
        if (ex->jobs.cont_live)
            pthread_mutex_lock(&ex->jobs.cont.h.mx);
    } else {
        if (ex->jobs.cont_live)
            pthread_mutex_unlock(&ex->jobs.cont.h.mx);
        if (v->have_sweep)
            pthread_mutex_unlock(&ex->jobs.sw.mx);
    }
}

/* A point's dot with its pass's offset: the left dot of the pair up, the right one down. */
static int pass_dot(const tui_map *m, const sweep_view *v, double x, double y, int dir, int *px,
                    int *py)
{
    int in = tui_map_dot(m, x, y, px, py);
    if (v->both)
        *px = (*px & ~1) | (dir < 0);
    return in && *px < m->pw;
}

/* One quantity along every branch (what >= 0: theta at section what; -1: the progression),
 * solid between stable points and dashed elsewhere. */
static void draw_branches(explorer *ex, tui_canvas *c, const tui_map *m, int what)
{
    const cont_result *r = &ex->jobs.cont.shown;
    for (size_t k = 0; ex->jobs.cont_live && k < r->nbr; k++) {
        const cont_branch *b = &r->br[k];
        for (int j = what < 0 ? 0 : 0; j < (what < 0 ? 1 : b->period) && j < CONT_MAX_PERIOD; j++) {
            int ox = 0, oy = 0, phase = 0;
            for (size_t i = 0; i < b->npts; i++) {
                const cont_point *p = &b->pts[i];
                int px, py;
                tui_map_dot(m, p->param, what < 0 ? p->progression : p->theta_sec[j], &px, &py);
                if (i > 0) {
                    int stable = p->stable && b->pts[i - 1].stable;
                    tui_canvas_dashed(c, ox, oy, px, py, L_BRANCH, stable ? 0 : 2, &phase);
                }
                ox = px;
                oy = py;
            }
        }
    }
}

/* The letters of the special points, over the canvas at (row, col). */
static void draw_specials(explorer *ex, const tui_map *m, int row, int col, int what)
{
    const cont_result *r = &ex->jobs.cont.shown;
    for (size_t k = 0; ex->jobs.cont_live && k < r->nbr; k++)
        for (size_t i = 0; i < r->br[k].nsp; i++) {
            const cont_special *sp = &r->br[k].sp[i];
            if (sp->point < 0 || (size_t)sp->point >= r->br[k].npts)
                continue;
            const cont_point *p = &r->br[k].pts[sp->point];
            int px, py;
            if (tui_map_dot(m, sp->param, what < 0 ? p->progression : p->theta_sec[0], &px, &py)) {
                char t[2] = {special_letter(sp->kind), 0};
                tui_put(ex, row + py / 4, col + px / 2, 1, tui_attr(ex, CP_TITLE, A_BOLD), t);
            }
        }
}

/* theta's range over the points in [x0, x1] (the sweep's and the branches'). */
static void theta_range(explorer *ex, const sweep_view *v, double x0, double x1, double *lo,
                        double *hi)
{
    *lo = HUGE_VAL;
    *hi = -HUGE_VAL;
    const tui_sweep *w = &ex->jobs.sw;
    for (int i = 0; v->have_sweep && i < w->npts; i++)
        for (int k = 0; k < w->count[i] && w->pt[i].value >= x0 && w->pt[i].value <= x1; k++) {
            *lo = fmin(*lo, w->theta[i * w->per + k]);
            *hi = fmax(*hi, w->theta[i * w->per + k]);
        }
    const cont_result *r = &ex->jobs.cont.shown;
    for (size_t k = 0; ex->jobs.cont_live && k < r->nbr; k++)
        for (size_t i = 0; i < r->br[k].npts; i++)
            for (int j = 0; j < r->br[k].period && j < CONT_MAX_PERIOD; j++)
                if (r->br[k].pts[i].param >= x0 && r->br[k].pts[i].param <= x1) {
                    *lo = fmin(*lo, r->br[k].pts[i].theta_sec[j]);
                    *hi = fmax(*hi, r->br[k].pts[i].theta_sec[j]);
                }
}

/* The cursor's point: its screen position on the diagram (what >= 0) or the progress plot
 * (-1), and its read-out. 0 when the cursor is not on a point. */
static int cursor_point(explorer *ex, const sweep_view *v, int what, double *x, double *y,
                        char *out, size_t len, int width)
{
    const tui_scursor *c = &ex->view.ui.scur;
    if (!c->on)
        return 0;
    const param_info *e = params_info((size_t)v->param);
    const char *sym = ex->view.utf8 ? e->symbol : e->ascii, *mu = ex->view.utf8 ? "|μ₁|" : "|mu1|";
    int np = v->have_sweep ? (v->both ? 2 : 1) : 0;
    if (c->row < np) {
        const tui_sweep *w = &ex->jobs.sw;
        int dir = c->row == 1 || w->cfg.direction == SWEEP_DOWN ? -1 : 1;
        int i = tui_sweep_step(w, dir, c->value, 0);
        if (i < 0)
            return 0;
        const sweep_point *p = &w->pt[i];
        *x = p->value;
        *y = what < 0 ? p->s.avg_progression : w->count[i] > 0 ? w->theta[i * w->per] : NAN;
        const char *arrow = dir > 0 ? "↑" : "↓", *id = p->attractor.id[0] ? p->attractor.id : "-";
        if (p->s.status != CAP_OK)
            snprintf(out, len, " %s %.6g %s: stopped (%s) ", sym, p->value, arrow,
                     cap_status_name(p->s.status));
        else {
            snprintf(out, len, " %s %.6g %s: %s period-%d %s %.4f avg %+.5f l/T stuck %.1f%% ", sym,
                     p->value, arrow, id, p->s.period, mu, p->attractor.max_multiplier,
                     p->s.avg_progression, 100 * p->s.stick_fraction);
            if (tui_shown_width(ex, out) > width) /* the id says the period */
                snprintf(out, len, " %s %.5g %s %s %s%.3f %+.5f stuck %.0f%% ", sym, p->value,
                         arrow, id, mu, p->attractor.max_multiplier, p->s.avg_progression,
                         100 * p->s.stick_fraction);
        }
        return 1;
    }
    const cont_result *r = &ex->jobs.cont.shown;
    int b = c->row - np;
    if (!ex->jobs.cont_live || b >= (int)r->nbr || c->idx >= (int)r->br[b].npts)
        return 0;
    const cont_point *p = &r->br[b].pts[c->idx];
    *x = p->param;
    *y = what < 0 ? p->progression : p->theta_sec[0];
    snprintf(out, len, " %s %.8g branch %d (P%d, %s) %s %.4f avg %+.5f l/T stuck %.1f%% ", sym,
             p->param, b, r->br[b].period, p->stable ? "stable" : "unstable", mu, p->mod[0],
             p->progression, 100 * p->stick_fraction);
    if (tui_shown_width(ex, out) > width)
        snprintf(out, len, " %s %.7g branch %d P%d %s %s%.3f %+.5f ", sym, p->param, b,
                 r->br[b].period, p->stable ? "stable" : "unstable", mu, p->mod[0], p->progression);
    return 1;
}

/* A read-out that does not fit the diagram's title row (w columns, 80 columns) goes on the
 * wider progress pane's title row instead. */
static int readout_below(explorer *ex, const char *cur, int w)
{
    return tui_shown_width(ex, cur) > w && ex->view.L.timeplot.w - 1 > w;
}

/* The diagram's title: what is swept and how far it got, shortened to fit w columns. */
static void diagram_title(explorer *ex, const sweep_view *v, int w, char *t, size_t len)
{
    const param_info *e = params_info((size_t)v->param);
    const char *sym = ex->view.utf8 ? e->symbol : e->ascii;
    static const char *const arrows[] = {"", " ↑", " ↓", " ↑↓"};
    char p0[128] = "", p1[96] = "", p2[64], p3[64];
    int running = 0;
    if (v->have_sweep) {
        const tui_sweep *sw = &ex->jobs.sw;
        int fin = atomic_load(&sw->job.finished);
        running |= !fin;
        char range[64] = ""; /* the axis shows it: left out to make room for the branch */
        if (!ex->jobs.cont_live)
            snprintf(range, sizeof range, " %g–%g", sw->from, sw->to);
        snprintf(p0, sizeof p0, "sweep %s%s%s %d/%d%s", sym, range, arrows[sw->cfg.direction & 3],
                 sw->ndone, sw->npts, fin ? (sw->ndone < sw->npts ? " stopped" : " done") : "");
    }
    if (ex->jobs.cont_live) {
        int fin = atomic_load(&ex->jobs.cont.h.job.finished);
        running |= !fin;
        snprintf(p1, sizeof p1, "branch%s ─ stable ┄ unstable", fin ? "" : " …");
    }
    char val[32];
    tui_fmt_short(val, sizeof val, params_get(&ex->run.p, v->param), 8);
    snprintf(p2, sizeof p2, "%s = %s now", sym, val);
    snprintf(p3, sizeof p3, "%s", running ? "Esc stops" : "Esc closes");
    const char *pieces[6] = {p0, p1, v->both ? "←dot ↑ →dot ↓" : "", p2, "c cursor", p3};
    char p0s[64];
    if (v->have_sweep && tui_shown_width(ex, p0) > w) { /* 80 columns: the count at least */
        snprintf(p0s, sizeof p0s, "%s%s %d/%d", sym, arrows[ex->jobs.sw.cfg.direction & 3],
                 ex->jobs.sw.ndone, ex->jobs.sw.npts);
        pieces[0] = p0s;
    }
    t[0] = '\0';
    for (int k = 0; k < 6; k++) {
        if (!pieces[k][0])
            continue;
        char n2[400];
        snprintf(n2, sizeof n2, "%.300s%s%.90s", t, t[0] ? " · " : "", pieces[k]);
        if (tui_shown_width(ex, n2) > w)
            continue; /* this one does not fit: the next, shorter, may */
        snprintf(t, len, "%s", n2);
    }
}

void tui_draw_sweep(explorer *ex)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_plot;
    sweep_view v;
    if (!view_of(ex, &v) || !tui_plot_begin(r, 6, 4, 2, c, &b))
        return;
    tui_zoom *z = &ex->view.ui.zsweep;
    tui_zoom_clamp_x(z, v.x0, v.x1); /* never wider than what was computed (issue 23.7) */
    double x0 = v.x0, x1 = v.x1, y0 = 0, y1 = 0;
    tui_zoom_window(z, &x0, &x1, &y0, &y1);
    lock(ex, &v, 1);
    double lo, hi;
    theta_range(ex, &v, x0, x1, &lo, &hi);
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
    const tui_sweep *w = &ex->jobs.sw;
    for (int i = 0; v.have_sweep && i < w->npts; i++) {
        int layer = 1 + tui_attractor_colour(w->pt[i].attractor.id);
        for (int k = 0; k < w->count[i]; k++) {
            int px, py;
            if (pass_dot(&m, &v, w->pt[i].value, w->theta[i * w->per + k], w->pt[i].dir, &px, &py))
                tui_canvas_set(c, px, py, layer);
        }
    }
    draw_branches(ex, c, &m, 0);
    /* the parameter's value in the run, as a dotted column */
    int px, py;
    if (tui_map_dot(&m, params_get(&ex->run.p, v.param), m.y0, &px, &py))
        for (int y = 0; y < 4 * b.ch; y += 3)
            tui_canvas_set(c, px, y, L_NOW);
    int pairs[L_LAYERS];
    layer_pairs(pairs);
    tui_draw_canvas(ex, c, b.row, b.col, pairs, L_LAYERS, 0);
    draw_specials(ex, &m, b.row, b.col, 0);
    const param_info *e = params_info((size_t)v.param);
    const char *sym = ex->view.utf8 ? e->symbol : e->ascii;
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, sym);
    char t[400], cur[300];
    double cx, cy;
    int have_cur = cursor_point(ex, &v, 0, &cx, &cy, cur, sizeof cur, r->w - 1);
    int nfailed = v.have_sweep ? w->nfailed : 0;
    lock(ex, &v, 0);
    if (have_cur && readout_below(ex, cur, r->w - 1)) {
        diagram_title(ex, &v, r->w - 2, t, sizeof t);
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
        if (tui_map_dot(&m, cx, isfinite(cy) ? cy : m.y0, &px, &py))
            tui_glyph(ex, b.row + py / 4, b.col + px / 2, ex->view.utf8 ? "┼" : "+",
                      tui_attr(ex, CP_CUR, A_BOLD));
    } else if (have_cur) {
        /* the cursor's read-out takes the title row: nothing to collide with */
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_CUR, A_REVERSE), cur);
        if (tui_map_dot(&m, cx, isfinite(cy) ? cy : m.y0, &px, &py))
            tui_glyph(ex, b.row + py / 4, b.col + px / 2, ex->view.utf8 ? "┼" : "+",
                      tui_attr(ex, CP_CUR, A_BOLD));
    } else {
        diagram_title(ex, &v, r->w - 2, t, sizeof t);
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    }
    if (nfailed) {
        char f[64];
        snprintf(f, sizeof f, " %d stopped (lift-off, divergence) ", nfailed);
        int fw = tui_shown_width(ex, f);
        tui_put(ex, b.row, b.col + b.cw - fw, fw, tui_attr(ex, CP_ERR, 0), f);
    }
}

/* A run of consecutive values of one pass with the same attractor. */
typedef struct att_run {
    char id[ATTRACTOR_ID_LEN];
    double lo, hi;
} att_run;

#define MAX_RUNS 24

/* The runs of pass dir in value order, within [x0, x1]; how many. */
static int pass_runs(const tui_sweep *w, int dir, double x0, double x1, att_run *out)
{
    int n = 0, start = dir > 0 ? 0 : w->npts - 1, step = dir > 0 ? 1 : -1;
    for (int i = start; i >= 0 && i < w->npts; i += step) {
        const sweep_point *p = &w->pt[i];
        if (p->dir != dir || w->count[i] < 0 || p->value < x0 || p->value > x1)
            continue;
        const char *id = p->s.status ? "stopped" : p->attractor.id[0] ? p->attractor.id : "-";
        if (n > 0 && strcmp(out[n - 1].id, id) == 0) {
            out[n - 1].lo = fmin(out[n - 1].lo, p->value);
            out[n - 1].hi = fmax(out[n - 1].hi, p->value);
        } else if (n < MAX_RUNS) {
            snprintf(out[n].id, sizeof out[n].id, "%s", id);
            out[n].lo = out[n].hi = p->value;
            n++;
        }
    }
    return n;
}

/* The progress pane's legend: the attractors of each pass and where ("↑↓ P1+ 0.01 · P5s 0.02 ·
 * P1- 0.03–0.04 ..."), as pieces of text in their attractor's colour (-1: the title's). */
typedef struct legend_piece {
    char text[96];
    int colour;
} legend_piece;

#define MAX_PIECES (2 * MAX_RUNS + 2)

static int add_runs(legend_piece *pc, int n, const char *head, const att_run *a, int na)
{
    snprintf(pc[n].text, sizeof pc[n].text, "%s", head);
    pc[n++].colour = -1;
    for (int k = 0; k < na && n < MAX_PIECES; k++, n++) {
        if (a[k].lo == a[k].hi)
            snprintf(pc[n].text, sizeof pc[n].text, "%s%s %.3g", k ? " · " : " ", a[k].id, a[k].lo);
        else
            snprintf(pc[n].text, sizeof pc[n].text, "%s%s %.3g–%.3g", k ? " · " : " ", a[k].id,
                     a[k].lo, a[k].hi);
        pc[n].colour = strcmp(a[k].id, "stopped") ? tui_attractor_colour(a[k].id) : TC_BLACK;
    }
    return n;
}

/* The legend's pieces over [x0, x1] (under the sweep's mutex); how many. */
static int legend_pieces(const explorer *ex, const sweep_view *v, double x0, double x1,
                         legend_piece *pc)
{
    att_run up[MAX_RUNS], dn[MAX_RUNS];
    const tui_sweep *w = &ex->jobs.sw;
    int dir = w->cfg.direction == SWEEP_DOWN ? -1 : 1;
    int nu = pass_runs(w, dir, x0, x1, up), nd = v->both ? pass_runs(w, -1, x0, x1, dn) : 0;
    int same = nd == nu;
    for (int k = 0; same && k < nu; k++)
        same = !strcmp(up[k].id, dn[k].id) && up[k].lo == dn[k].lo && up[k].hi == dn[k].hi;
    /* both passes alike (no hysteresis): one list for both */
    int n = add_runs(pc, 0, !v->both ? "avg:" : same ? "↑↓" : "↑", up, nu);
    return v->both && !same ? add_runs(pc, n, " · ↓", dn, nd) : n;
}

/* Lay the pieces out from (row, col) in w columns, a piece that does not fit going on to the
 * next of at most `rows` rows, " …" where they run out; drawn when draw. The rows used. */
static int legend_layout(explorer *ex, const legend_piece *pc, int n, int row, int col, int w,
                         int rows, int draw)
{
    int x = col, r = 0;
    for (int k = 0; k < n; k++) {
        const char *t = pc[k].text;
        int tw = tui_shown_width(ex, t);
        if (x + tw > col + w && x > col) {
            if (r + 1 >= rows) {
                if (draw)
                    tui_put(ex, row + r, x, col + w - x, tui_attr(ex, CP_DIM, 0), " …");
                return r + 1;
            }
            r++;
            x = col;
            if (!strncmp(t, " · ", strlen(" · "))) { /* a new row starts without its separator */
                t += strlen(" · ");
                tw = tui_shown_width(ex, t);
            }
        }
        if (draw)
            tui_put(ex, row + r, x, col + w - x,
                    pc[k].colour < 0 ? tui_attr(ex, CP_TITLE, 0)
                                     : tui_attr(ex, CP_ATTR + pc[k].colour, A_BOLD),
                    t);
        x += tw;
    }
    return r + 1;
}

/* While a sweep is shown: its average progression against the parameter, in the time plot's
 * place (the paper's Figs. 7 and 11), over the diagram's parameter range; the branches'. */
void tui_draw_sweep_progress(explorer *ex)
{
    const tui_rect *r = &ex->view.L.timeplot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_time;
    sweep_view v;
    if (!view_of(ex, &v))
        return;
    double x0 = v.x0, x1 = v.x1, y0 = 0, y1 = 0;
    tui_zoom_window(&ex->view.ui.zsweep, &x0, &x1, &y0, &y1);
    lock(ex, &v, 1);
    /* the legend takes a second row (from the plot) when it does not fit one and the plot
     * keeps two rows */
    legend_piece pc[MAX_PIECES];
    int npc = v.have_sweep ? legend_pieces(ex, &v, x0, x1, pc) : 0;
    int lrows = npc && r->h >= 6 ? legend_layout(ex, pc, npc, 0, 0, r->w - 2, 2, 0) : 1;
    tui_rect pr = *r;
    pr.y += lrows - 1;
    pr.h -= lrows - 1;
    if (!tui_plot_begin(&pr, 8, 4, 1, c, &b)) {
        lock(ex, &v, 0);
        return;
    }
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    const tui_sweep *w = &ex->jobs.sw;
    for (int i = 0; v.have_sweep && i < w->npts; i++)
        if (w->count[i] > 0 && w->pt[i].value >= x0 && w->pt[i].value <= x1) {
            lo = fmin(lo, w->pt[i].s.avg_progression);
            hi = fmax(hi, w->pt[i].s.avg_progression);
        }
    const cont_result *cr = &ex->jobs.cont.shown;
    for (size_t k = 0; ex->jobs.cont_live && k < cr->nbr; k++)
        for (size_t i = 0; i < cr->br[k].npts; i++)
            if (cr->br[k].pts[i].param >= x0 && cr->br[k].pts[i].param <= x1) {
                lo = fmin(lo, cr->br[k].pts[i].progression);
                hi = fmax(hi, cr->br[k].pts[i].progression);
            }
    if (lo > hi)
        lo = -1e-3, hi = 1e-3;
    lo = fmin(lo, 0); /* keep zero progression in view */
    hi = fmax(hi, 0);
    double pad = 0.06 * (hi - lo > 0 ? hi - lo : 1e-3);
    tui_map m = {x0, x1, lo - pad, hi + pad, 2 * b.cw, 4 * b.ch};
    int px, py;
    for (int x = 0; x < 2 * b.cw; x += 2)
        if (tui_map_dot(&m, x0 + (x1 - x0) * x / (2.0 * b.cw - 1), 0, &px, &py))
            tui_canvas_set(c, px, py, L_NOW);
    for (int pass = 1; v.have_sweep && pass >= -1; pass -= 2) {
        int ox = 0, oy = 0, last = -1;
        for (int i = 0; i < w->npts; i++) {
            if (w->pt[i].dir != pass || w->count[i] <= 0)
                continue;
            int layer = 1 + tui_attractor_colour(w->pt[i].attractor.id);
            pass_dot(&m, &v, w->pt[i].value, w->pt[i].s.avg_progression, pass, &px, &py);
            /* no line from one attractor to another (a motion and its mirror image) */
            if (last >= 0 && w->pt[i].attractor.id[0] &&
                !strcmp(w->pt[i].attractor.id, w->pt[last].attractor.id))
                tui_canvas_line(c, ox, oy, px, py, layer);
            tui_canvas_set(c, px, py, layer);
            last = i;
            ox = px;
            oy = py;
        }
    }
    draw_branches(ex, c, &m, -1);
    int pairs[L_LAYERS];
    layer_pairs(pairs);
    tui_draw_canvas(ex, c, b.row, b.col, pairs, L_LAYERS, 0);
    draw_specials(ex, &m, b.row, b.col, -1);
    const param_info *e = params_info((size_t)v.param);
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, ex->view.utf8 ? e->symbol : e->ascii);
    double cx, cy, ux, uy;
    char cur[300], above[300];
    const tui_rect *up = &ex->view.L.plot;
    int have_cur = cursor_point(ex, &v, -1, &cx, &cy, cur, sizeof cur, r->w - 1);
    /* the diagram's read-out, when it did not fit there, takes the legend's first row */
    int below = have_cur && cursor_point(ex, &v, 0, &ux, &uy, above, sizeof above, up->w - 1) &&
                readout_below(ex, above, up->w - 1);
    if (below)
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_CUR, A_REVERSE), cur);
    if (npc && lrows > below)
        legend_layout(ex, pc, npc, r->y + below, r->x + 1, r->w - 2, lrows - below, 1);
    else if (!npc && !below)
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0),
                "average progression (l/period) along the branches · O: its optimum");
    if (have_cur && tui_map_dot(&m, cx, cy, &px, &py))
        tui_glyph(ex, b.row + py / 4, b.col + px / 2, ex->view.utf8 ? "┼" : "+",
                  tui_attr(ex, CP_CUR, A_BOLD));
    lock(ex, &v, 0);
}
