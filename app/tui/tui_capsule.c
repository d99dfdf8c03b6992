/*
 * The explorer's capsule pane (tui_panes.h): a side view of the capsule on the ground with the
 * pendulum swinging about a pivot at its middle, drawn on a braille canvas. The box is as tall
 * as the pendulum's whole circle, so the ball stays inside at every angle (theta = pi hangs it
 * under the pivot; Table 1 PS2 swings it past 2 rad). The state and the forces are written
 * beside or above it where there is room, in fixed-width numbers with their units; under it the
 * track moves with X (a dot every 0.05 l, a bar every 0.5 l), and X in l and cm.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "status.h"
#include "tui_panes.h"
#include "tui_paint.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TEXT_COLS 18 /* the widest line of the state, in cells */

/* The state and forces: n lines of at most TEXT_COLS cells. */
static int state_lines(explorer *ex, const double y[4], int ph, char l[5][96])
{
    model_eval me;
    int mph = ph;
    if (ex->run.p.friction == FRICTION_SIGN)
        mph = y[3] > 0 ? PHASE_FWD : y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    int ok = model_eval_phase(&ex->run.p, sim_tau(ex->run.s), y, mph, &me) == 0;
    char a[32], b[32], c[32], d[32], e[32];
    tui_fmt_fixed(a, sizeof a, y[0], 8, 4);
    tui_fmt_fixed(b, sizeof b, y[1], 8, 4);
    tui_fmt_fixed(c, sizeof c, y[3], 8, 4);
    snprintf(l[0], sizeof l[0], "θ  %s rad", a);
    snprintf(l[1], sizeof l[1], "θ′ %s rad/τ", b);
    snprintf(l[2], sizeof l[2], "X′ %s l/τ", c);
    if (ok && isfinite(me.N) && isfinite(me.F)) {
        tui_fmt_fixed(d, sizeof d, me.N, 8, 4);
        tui_fmt_fixed(e, sizeof e, me.F, 8, 4);
        snprintf(l[3], sizeof l[3], "N/(m g) %s", d);
        snprintf(l[4], sizeof l[4], "F/(m g) %s", e);
    } else {
        snprintf(l[3], sizeof l[3], "N/(m g)      —");
        snprintf(l[4], sizeof l[4], "F/(m g)      —");
    }
    return 5;
}

void tui_draw_capsule(explorer *ex)
{
    const tui_rect *r = &ex->view.L.capsule;
    double y[4];
    sim_state(ex->run.s, y);
    int ph = sim_phase(ex->run.s);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), "CAPSULE");
    char ind[32];
    int pair;
    if (ex->run.status) {
        snprintf(ind, sizeof ind, "STOPPED");
        pair = CP_ERR;
    } else if (ph == PHASE_STICK && ex->run.p.friction == FRICTION_EXACT) {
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
    int pw = 2 * cw, pht = 4 * ch;
    /* where the state goes: above the capsule, beside it, or (no room) nowhere */
    /* above it (as many lines as leave the drawing over half its size: 5 theta, theta', X',
     * N, F; 3 theta, theta', X'), or beside it when that leaves it bigger */
    double s_none = fmin(pw / 2.6, (pht - 3) / 2.4);
    int nt = ch >= 5 ? 5 : ch, where = 0;
    double s = s_none;
    double s_beside = fmin((pw - 2.0 * (TEXT_COLS + 1)) / 2.6, (pht - 3) / 2.4);
    for (; nt >= 2; nt--) {
        double s_above = fmin(pw / 2.6, (pht - 3 - 4.0 * nt) / 2.4);
        if (s_above >= 0.55 * s_none) {
            where = 1;
            s = s_above;
            break;
        }
    }
    if (s_beside >= 0.55 * s_none && s_beside > s) {
        where = 2;
        s = s_beside;
        nt = ch >= 5 ? 5 : ch;
    }
    if (where) {
        char l[5][96];
        state_lines(ex, y, ph, l);
        for (int k = 0; k < nt; k++)
            tui_put(ex, r->y + 1 + k, r->x + 1, where == 2 ? TEXT_COLS : r->w - 2,
                    k < 3 ? A_NORMAL : dim, l[k]);
    }
    tui_canvas *c = &ex->view.cv_cap;
    if (c->w != cw || c->h != ch)
        tui_canvas_resize(c, cw, ch);
    else
        tui_canvas_clear(c);
    tui_capsule_geom g;
    tui_capsule_geometry(pw, pht, where == 2 ? 2.0 * (TEXT_COLS + 1) : 0, s, y[0], &g);
    int gy = (int)g.ground;
    tui_canvas_line(c, 0, gy, pw - 1, gy, 1);
    /* Hatching under the ground moves with X so the motion shows. */
    double spacing = 0.2, cx = g.px;
    double first = ceil((y[2] - cx / s) / spacing) * spacing;
    if (isfinite(first))
        for (double xw = first; (xw - y[2]) * s + cx < pw; xw += spacing) {
            int hx = (int)floor((xw - y[2]) * s + cx);
            tui_canvas_line(c, hx, gy + 1, hx - 1, gy + 2, 1);
        }
    int x0 = (int)lround(g.x0), x1 = (int)lround(g.x1);
    int y0 = (int)lround(g.y0), y1 = (int)lround(g.y1);
    tui_canvas_line(c, x0, y0, x1, y0, 2);
    tui_canvas_line(c, x0, y1, x1, y1, 2);
    tui_canvas_line(c, x0, y0, x0, y1, 2);
    tui_canvas_line(c, x1, y0, x1, y1, 2);
    if (isfinite(g.bx) && isfinite(g.by)) {
        tui_canvas_line(c, (int)lround(g.px), (int)lround(g.py), (int)lround(g.bx),
                        (int)lround(g.by), 3);
        for (int dy = -(int)g.br; dy <= (int)g.br; dy++)
            for (int dx = -(int)g.br; dx <= (int)g.br; dx++)
                if (dx * dx + dy * dy <= g.br * g.br + 0.5)
                    tui_canvas_set(c, (int)lround(g.bx) + dx, (int)lround(g.by) + dy, 4);
    }
    tui_canvas_set(c, (int)lround(g.px), (int)lround(g.py), 2);
    const int pairs[] = {0, CP_DIM, pair, 0, CP_BALL};
    tui_draw_canvas(ex, c, r->y + 1, r->x, pairs, 5, 0);
    /* Track: one character per 0.05 l, a bar at every half l, the capsule in the middle. */
    int tr = r->y + r->h - 2, mid = r->w / 2;
    for (int j = 0; j < r->w; j++) {
        double a = y[2] + (j - mid - 0.5) * 0.05, b = a + 0.05;
        int bar = floor(b / 0.5) != floor(a / 0.5);
        const char *g = j == mid ? (ex->view.utf8 ? "●" : "O")
                        : bar    ? "|"
                                 : (ex->view.utf8 ? "·" : ".");
        tui_glyph(ex, tr, r->x + j, g, j == mid ? tui_attr(ex, pair, A_BOLD) : dim);
    }
    /* X, and what the track's marks are: the cm go first when both do not fit */
    char xs[32], line[128];
    tui_fmt_short(xs, sizeof xs, y[2], 9);
    const char *key = "| = 0.5 l";
    int kw = tui_shown_width(ex, key);
    snprintf(line, sizeof line, "X %s l = %.4g cm", xs, y[2] * ex->run.p.l * 100);
    if (tui_shown_width(ex, line) + kw + 3 > r->w)
        snprintf(line, sizeof line, "X %s l", xs);
    int lw = tui_shown_width(ex, line);
    tui_put(ex, r->y + r->h - 1, r->x + 1, r->w - 1, A_NORMAL, line);
    if (r->w - 2 - lw >= kw)
        tui_put(ex, r->y + r->h - 1, r->x + r->w - kw - 1, kw, dim, key);
}
