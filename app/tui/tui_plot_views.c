/*
 * The upper pane's views of where the motions go (tui_panes.h): the basins of the parameters
 * now over the plane of starts (theta0, theta0'), a cell a character in its attractor's colour
 * (or its letter without colours), the start of the run marked; and the Poincare section, the
 * points at tau = nT of every run since the parameters changed, each in the colour of the
 * attractor its run settled on (grey while settling). A click on the basins starts there
 * (tui_ui.c); the cursor reads out the basin under it.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_paint.h"
#include "tui_panes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The colour of a basins cell (its attractor's; stopped black, no period grey). */
static int cell_colour(const basins_result *b, const basins_cell *c)
{
    if (c->entry >= 0)
        return tui_attractor_colour(b->cat.e[c->entry].id);
    return c->cls == ATTR_STOPPED ? TC_BLACK : TC_GREY;
}

/* A cell's letter without colours: a, b, c, ... by catalogue entry, '.' no period, 'x'
 * stopped. */
static char cell_letter(const basins_cell *c)
{
    if (c->entry >= 0)
        return (char)('a' + c->entry % 26);
    return c->cls == ATTR_STOPPED ? 'x' : '.';
}

/* The legend: each attractor with its share (and its letter without colours), from column x
 * of row to x_end. */
static void basins_legend(explorer *ex, const basins_result *b, int row, int x, int x_end)
{
    size_t n = (size_t)b->nx * (size_t)b->ny;
    for (int k = 0; k <= b->cat.n && x < x_end; k++) {
        char one[64];
        int colour;
        if (k < b->cat.n) {
            double share = 100.0 * (double)b->cat.e[k].count / (double)n;
            if (ex->view.color)
                snprintf(one, sizeof one, " %s %.0f%%", b->cat.e[k].id, share);
            else
                snprintf(one, sizeof one, " %c=%s %.0f%%", 'a' + k % 26, b->cat.e[k].id, share);
            colour = tui_attractor_colour(b->cat.e[k].id);
        } else {
            if (!b->cat.stopped)
                break;
            snprintf(one, sizeof one, " stopped %.0f%%",
                     100.0 * (double)b->cat.stopped / (double)n);
            colour = TC_BLACK;
        }
        int w = tui_shown_width(ex, one);
        if (x + w > x_end)
            break;
        tui_put(ex, row, x, w, tui_attr(ex, CP_ATTR + colour, A_BOLD), one);
        x += w;
    }
}

/* The basins' cells, one a character: the cell centred on each character's middle. */
static void basins_cells(explorer *ex, const tui_plot_box *bx, const tui_map *m)
{
    const tui_basin *w = &ex->jobs.basin;
    for (int j = 0; j < bx->ch; j++)
        for (int i = 0; i < bx->cw; i++) {
            double x = m->x0 + (m->x1 - m->x0) * (2.0 * i + 0.5) / (m->pw - 1);
            double y = m->y0 + (m->y1 - m->y0) * (1.0 - (4.0 * j + 1.5) / (m->ph - 1));
            int cell;
            tui_basin_at(w, x, y, &cell);
            if (cell < 0)
                continue;
            const basins_cell *c = &w->shown.cells[cell];
            char g[8] = {cell_letter(c), 0};
            if (ex->view.color)
                snprintf(g, sizeof g, "%s", ex->view.utf8 ? "█" : "#");
            tui_put(ex, bx->row + j, bx->col + i, 1,
                    tui_attr(ex, CP_ATTR + cell_colour(&w->shown, c), 0), g);
        }
}

void tui_draw_basins(explorer *ex)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_plot_box bx;
    tui_canvas *c = &ex->view.cv_plot;
    if (!tui_plot_begin(r, 6, 4, 2, c, &bx))
        return;
    tui_basin *w = &ex->jobs.basin;
    tui_map m = {-M_PI, M_PI, -3.0, 3.0, 2 * bx.cw, 4 * bx.ch};
    if (ex->jobs.basin_live) {
        const basins_config *cf = &w->cfg;
        m.x0 = cf->x.from, m.x1 = cf->x.to, m.y0 = cf->y.from, m.y1 = cf->y.to;
    }
    tui_zoom *z = &ex->view.ui.zbasin;
    tui_zoom_shown(z, &m, bx.col, bx.row);
    tui_draw_canvas(ex, c, bx.row, bx.col, (const int[]){0}, 1, 0);
    char t[300] = "basins: the attractor each start (θ₀, θ′₀) reaches";
    if (ex->jobs.basin_live) {
        pthread_mutex_lock(&w->mx);
        if (w->have)
            basins_cells(ex, &bx, &m);
        int lv = w->level;
        if (lv < TUI_BASIN_LEVELS)
            snprintf(t, sizeof t, "basins θ₀–θ′₀ %dx%d: %zu/%zu%s", w->nx[lv], w->ny[lv], w->done,
                     w->total, w->have ? " (refining)" : "");
        else if (w->have)
            snprintf(t, sizeof t, "basins θ₀–θ′₀ %dx%d", w->shown.nx, w->shown.ny);
        int tw = tui_shown_width(ex, t);
        if (!z->cursor) {
            tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
            if (w->have)
                basins_legend(ex, &w->shown, r->y, r->x + 2 + tw, r->x + r->w - 1);
        }
        pthread_mutex_unlock(&w->mx);
    } else {
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), t);
    }
    /* the run's start */
    int px, py;
    if (tui_map_dot(&m, ex->run.p.theta0, ex->run.p.dtheta0, &px, &py))
        tui_glyph(ex, bx.row + py / 4, bx.col + px / 2, ex->view.utf8 ? "◆" : "@",
                  tui_attr(ex, CP_CUR, A_BOLD | A_REVERSE));
    tui_draw_axes(ex, bx.row, bx.col, bx.cw, bx.ch, bx.lw, &m, 1, "θ₀");
    if (z->cursor) { /* the read-out takes the title row */
        int cell = -1, e = -1;
        char id[48] = "?";
        if (ex->jobs.basin_live) {
            pthread_mutex_lock(&w->mx);
            e = tui_basin_at(w, z->cx, z->cy, &cell);
            if (cell >= 0 && e >= 0)
                snprintf(id, sizeof id, "%s", w->shown.cat.e[e].id);
            else if (cell >= 0 && w->shown.cells[cell].cls == ATTR_STOPPED)
                snprintf(id, sizeof id, "stopped (%s)",
                         cap_status_name(w->shown.cells[cell].status)); /* as capsule basins */
            else if (cell >= 0)
                snprintf(id, sizeof id, "no period");
            pthread_mutex_unlock(&w->mx);
        }
        char c[160];
        snprintf(c, sizeof c, " cursor θ₀ %.4f θ′₀ %.4f → %s · ⏎ starts there ", z->cx, z->cy, id);
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_CUR, A_REVERSE), c);
        if (tui_map_dot(&m, z->cx, z->cy, &px, &py))
            tui_glyph(ex, bx.row + py / 4, bx.col + px / 2, ex->view.utf8 ? "┼" : "+",
                      tui_attr(ex, CP_CUR, A_BOLD));
    }
}

void tui_draw_strobe(explorer *ex)
{
    const tui_rect *r = &ex->view.L.plot;
    tui_plot_box b;
    tui_canvas *c = &ex->view.cv_plot;
    if (!tui_plot_begin(r, 6, 4, 2, c, &b))
        return;
    const tui_strobe *s = &ex->jobs.strobe;
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (int k = 0; k < s->n; k++) {
        double x, y;
        tui_strobe_point(s, k, &x, &y);
        xlo = fmin(xlo, x), xhi = fmax(xhi, x), ylo = fmin(ylo, y), yhi = fmax(yhi, y);
    }
    if (s->n > 0) {
        tui_range_update(&ex->view.rpx, xlo, xhi);
        tui_range_update(&ex->view.rpy, ylo, yhi);
    } else {
        ex->view.rpx = (tui_range){-1, 1, 0};
        ex->view.rpy = (tui_range){-1, 1, 0};
    }
    tui_map m = {ex->view.rpx.lo, ex->view.rpx.hi, ex->view.rpy.lo,
                 ex->view.rpy.hi, 2 * b.cw,        4 * b.ch};
    tui_zoom *z = &ex->view.ui.zphase;
    tui_zoom_window(z, &m.x0, &m.x1, &m.y0, &m.y1);
    tui_zoom_shown(z, &m, b.col, b.row);
    int seen[TC_COUNT] = {0};
    char ids[TC_COUNT][ATTRACTOR_ID_LEN];
    for (int k = 0; k < s->n; k++) { /* the transients first, so the attractors lie on top */
        double x, y;
        const char *id = tui_strobe_point(s, k, &x, &y);
        int col = id[0] ? tui_attractor_colour(id) : TC_GREY, px, py;
        if (id[0] && !seen[col]++)
            snprintf(ids[col], sizeof ids[col], "%s", id);
        if (tui_map_dot(&m, x, y, &px, &py))
            tui_canvas_set(c, px, py, id[0] ? 2 + col : 1);
    }
    int pairs[2 + TC_COUNT] = {0, CP_ATTR + TC_GREY};
    for (int k = 0; k < TC_COUNT; k++)
        pairs[2 + k] = CP_ATTR + k;
    tui_draw_canvas(ex, c, b.row, b.col, pairs, 2 + TC_COUNT, 0);
    tui_draw_axes(ex, b.row, b.col, b.cw, b.ch, b.lw, &m, 1, "θ (rad)");
    char t[200];
    snprintf(t, sizeof t,
             r->w >= 52 ? "Poincaré θ–θ′ at τ = nT: %d points, %d run%s"
                        : "section: %d pts, %d run%s",
             s->n, s->run, s->run == 1 ? "" : "s");
    int x = r->x + 1, x_end = r->x + r->w - 1;
    tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_TITLE, 0), t);
    x += tui_shown_width(ex, t);
    for (int k = 0; k < TC_COUNT && x < x_end; k++)
        if (seen[k]) {
            char one[160];
            snprintf(one, sizeof one, " %s", ids[k]);
            int w = tui_shown_width(ex, one);
            tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_ATTR + k, A_BOLD), one);
            x += w;
        }
    const char *tail = " · grey settling · x clears";
    if (x + tui_shown_width(ex, tail) < x_end)
        tui_put(ex, r->y, x, x_end - x, tui_attr(ex, CP_DIM, 0), tail);
    if (z->cursor)
        tui_draw_cursor(ex, z, &b, "θ", "θ′", r->y, r->x + r->w);
}
