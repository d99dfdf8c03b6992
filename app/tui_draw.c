/*
 * The explorer's drawing: every frame the whole screen is rebuilt from the run's records
 * (ncurses sends only the cells that changed). Plots go through the braille canvas of
 * tui_model.c; borders and text fall back to ASCII without a UTF-8 locale, colours to bold,
 * dim and reverse video without colours.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "analysis.h"
#include "status.h"
#include "tui_app.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- drawing helpers ---- */

typedef struct borders {
    const char *h, *v, *tl, *tr, *bl, *br, *lt, *rt, *tt, *bt;
} borders;

static const borders B_UTF8 = {"─", "│", "┌", "┐", "└", "┘", "├", "┤", "┬", "┴"};
static const borders B_ASCII = {"-", "|", "+", "+", "+", "+", "+", "+", "+", "+"};

static attr_t attr_of(const explorer *ex, int pair, attr_t extra)
{
    static const attr_t mono[CP_COUNT] = {
        [CP_OLD] = A_DIM,  [CP_MID] = A_NORMAL,   [CP_NEW] = A_BOLD,    [CP_PC] = A_BOLD,
        [CP_CUR] = A_BOLD, [CP_STICK] = A_BOLD,   [CP_SLIP] = A_NORMAL, [CP_DIM] = A_NORMAL,
        [CP_ERR] = A_BOLD, [CP_SWEEP] = A_NORMAL, [CP_BALL] = A_BOLD,   [CP_TITLE] = A_BOLD,
    };
    if (pair <= 0 || pair >= CP_COUNT)
        return extra;
    if (!ex->color)
        return mono[pair] | extra;
    attr_t a = (attr_t)COLOR_PAIR(pair) | extra;
    if (pair == CP_NEW || pair == CP_PC || pair == CP_CUR || pair == CP_TITLE || pair == CP_ERR ||
        pair == CP_BALL)
        a |= A_BOLD;
    return a;
}

/* Text at (row, col), at most maxw columns, converted to ASCII when the locale is not UTF-8. */
static void put(const explorer *ex, int row, int col, int maxw, attr_t a, const char *s)
{
    char asc[1024], clip[1024];
    if (maxw <= 0)
        return;
    if (!ex->utf8) {
        tui_ascii(s, asc, sizeof asc);
        s = asc;
    }
    tui_utf8_clip(s, maxw, clip, sizeof clip);
    attrset(a);
    mvaddstr(row, col, clip);
    attrset(A_NORMAL);
}

static void putf(const explorer *ex, int row, int col, int maxw, attr_t a, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

static void putf(const explorer *ex, int row, int col, int maxw, attr_t a, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    put(ex, row, col, maxw, a, buf);
}

/* Columns s takes once shown (ASCII conversion included). */
static int shown_width(const explorer *ex, const char *s)
{
    if (ex->utf8)
        return tui_utf8_width(s);
    char asc[1024];
    tui_ascii(s, asc, sizeof asc);
    return (int)strlen(asc);
}

static void hrule(const explorer *ex, int row, int c0, int c1, attr_t a)
{
    const borders *b = ex->utf8 ? &B_UTF8 : &B_ASCII;
    attrset(a);
    for (int c = c0; c <= c1; c++)
        mvaddstr(row, c, b->h);
    attrset(A_NORMAL);
}

static void vrule(const explorer *ex, int col, int r0, int r1, attr_t a)
{
    const borders *b = ex->utf8 ? &B_UTF8 : &B_ASCII;
    attrset(a);
    for (int r = r0; r <= r1; r++)
        mvaddstr(r, col, b->v);
    attrset(A_NORMAL);
}

static void glyph(const explorer *ex, int row, int col, const char *g, attr_t a)
{
    (void)ex;
    attrset(a);
    mvaddstr(row, col, g);
    attrset(A_NORMAL);
}

/* Draw a canvas at (row, col); layer -> colour pair through pairs[]. */
static void draw_canvas(const explorer *ex, const tui_canvas *c, int row, int col, const int *pairs,
                        int npairs, int pc_layer)
{
    for (int cy = 0; cy < c->h; cy++)
        for (int cx = 0; cx < c->w; cx++) {
            int layer;
            unsigned bits = tui_canvas_cell(c, cx, cy, &layer);
            if (!bits)
                continue;
            int pair = layer < npairs ? pairs[layer] : 0;
            attr_t a = attr_of(ex, pair, 0);
            char g[4];
            if (!ex->color && pc_layer && layer == pc_layer) {
                /* Without colour the Poincare points need their own glyph. */
                glyph(ex, row + cy, col + cx, ex->utf8 ? "•" : "o", a);
                continue;
            }
            if (ex->utf8)
                tui_braille_utf8(bits, g);
            else {
                g[0] = tui_braille_ascii(bits);
                g[1] = '\0';
            }
            glyph(ex, row + cy, col + cx, g, a);
        }
}

/* Tick label for v, short. */
static void tick_label(char *buf, size_t len, double v)
{
    if (v == 0)
        snprintf(buf, len, "0");
    else if (fabs(v) >= 1e4 || fabs(v) < 1e-3)
        snprintf(buf, len, "%.0e", v);
    else
        snprintf(buf, len, "%g", v);
}

/*
 * Axes around a canvas placed at (row, col) of cw x ch cells: y ticks on the column left of it
 * (labels right-aligned in lw columns before), x ticks on the row below and labels under that.
 */
static void draw_axes(const explorer *ex, int row, int col, int cw, int ch, int lw,
                      const tui_map *m, int xticks)
{
    const borders *b = ex->utf8 ? &B_UTF8 : &B_ASCII;
    attr_t dim = attr_of(ex, CP_DIM, 0);
    vrule(ex, col - 1, row, row + ch - 1, dim);
    hrule(ex, row + ch, col, col + cw - 1, dim);
    glyph(ex, row + ch, col - 1, b->bl, dim);
    double t[12];
    int n = tui_nice_ticks(m->y0, m->y1, ch >= 8 ? 5 : 3, t);
    for (int i = 0; i < n; i++) {
        int px, py;
        tui_map_dot(m, m->x0, t[i], &px, &py);
        int r = row + py / 4;
        if (r < row || r >= row + ch)
            continue;
        char lab[32];
        tick_label(lab, sizeof lab, t[i]);
        int w = (int)strlen(lab);
        if (w > lw)
            continue;
        put(ex, r, col - 1 - w, w, dim, lab);
        glyph(ex, r, col - 1, b->rt, dim);
    }
    if (!xticks)
        return;
    n = tui_nice_ticks(m->x0, m->x1, cw >= 40 ? 6 : 4, t);
    int last_end = col - lw - 1; /* labels may reach into the y labels' gutter */
    for (int i = 0; i < n; i++) {
        int px, py;
        tui_map_dot(m, t[i], m->y0, &px, &py);
        int c = col + px / 2;
        if (c < col || c >= col + cw)
            continue;
        glyph(ex, row + ch, c, b->tt, dim);
        char lab[32];
        tick_label(lab, sizeof lab, t[i]);
        int w = (int)strlen(lab);
        int c0 = c - w / 2;
        if (c0 <= last_end || c0 + w > col + cw)
            continue;
        put(ex, row + ch + 1, c0, w, dim, lab);
        last_end = c0 + w;
    }
}

/* ---- panes ---- */

static void draw_frame(explorer *ex, const tui_stats *st)
{
    const tui_layout *L = &ex->L;
    const borders *b = ex->utf8 ? &B_UTF8 : &B_ASCII;
    attr_t dim = attr_of(ex, CP_DIM, 0);
    int C = L->cols, R = L->rows;
    int pcol = L->params.x + L->params.w;
    int ccol = L->plot.x + L->plot.w;
    hrule(ex, 0, 1, C - 2, dim);
    hrule(ex, R - 1, 1, C - 2, dim);
    hrule(ex, R - 4, 1, C - 2, dim);
    hrule(ex, L->sep_row, pcol + 1, C - 2, dim);
    vrule(ex, 0, 1, R - 2, dim);
    vrule(ex, C - 1, 1, R - 2, dim);
    vrule(ex, pcol, 1, R - 5, dim);
    vrule(ex, ccol, 1, L->sep_row - 1, dim);
    glyph(ex, 0, 0, b->tl, dim);
    glyph(ex, 0, C - 1, b->tr, dim);
    glyph(ex, R - 1, 0, b->bl, dim);
    glyph(ex, R - 1, C - 1, b->br, dim);
    glyph(ex, R - 4, 0, b->lt, dim);
    glyph(ex, R - 4, C - 1, b->rt, dim);
    glyph(ex, 0, pcol, b->tt, dim);
    glyph(ex, R - 4, pcol, b->bt, dim);
    glyph(ex, 0, ccol, b->tt, dim);
    glyph(ex, L->sep_row, pcol, b->lt, dim);
    glyph(ex, L->sep_row, ccol, b->bt, dim);
    glyph(ex, L->sep_row, C - 1, b->rt, dim);
    /* Title left, clock right. */
    char left[200];
    snprintf(left, sizeof left, " capsule %s %s%s ", b->h, ex->preset[0] ? ex->preset : "custom",
             ex->changed ? " (changed)" : "");
    put(ex, 0, 2, C - 4, attr_of(ex, CP_TITLE, 0), left);
    char sp[32], right[200];
    tui_speed_label(ex->ui.speed, sp, sizeof sp);
    long periods = (long)floor(sim_tau(ex->s) / ex->rec.T + 1e-9);
    const char *run =
        ex->ui.paused ? (ex->utf8 ? "❚❚ paused" : "|| paused") : (ex->utf8 ? "▶" : ">");
    char actual[48] = "";
    double want = tui_speed_factor(ex->ui.speed);
    if (!ex->ui.paused && !ex->status && (want == 0 || ex->speed_now < 0.8 * want))
        snprintf(actual, sizeof actual, " (%.0fx)", ex->speed_now);
    snprintf(right, sizeof right, " τ %9.2f · period %5ld · %s %s%s ", sim_tau(ex->s), periods, run,
             sp, actual);
    (void)st;
    int rw = shown_width(ex, right);
    int rc = C - 2 - rw;
    int lw = shown_width(ex, left) + 2;
    if (rc < lw) {
        snprintf(right, sizeof right, " τ %.2f · %s %s ", sim_tau(ex->s), run, sp);
        rw = shown_width(ex, right);
        rc = C - 2 - rw;
    }
    put(ex, 0, rc, rw, attr_of(ex, CP_TITLE, 0), right);
}

/* Words of s that fit in cols (no word cut in half). */
static void word_clip(const char *s, int cols, char *out, size_t len)
{
    size_t o = 0;
    int w = 0;
    const char *p = s;
    out[0] = '\0';
    while (*p) {
        const char *e = strchr(p, ' ');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        int ww = (int)n;
        if (strchr(p, '/') && (!e || strchr(p, '/') < e))
            break; /* stop at formulas */
        if (w + (w ? 1 : 0) + ww > cols || o + n + 2 > len)
            break;
        if (w)
            out[o++] = ' ', w++;
        memcpy(out + o, p, n);
        o += n;
        w += ww;
        out[o] = '\0';
        if (!e)
            break;
        p = e + 1;
    }
}

static void draw_panel(explorer *ex)
{
    const tui_rect *r = &ex->L.params;
    tui_ui *u = &ex->ui;
    attr_t dim = attr_of(ex, CP_DIM, 0);
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0), "PARAMETERS");
    int height = r->h - 2;
    tui_ui_scroll(u, height);
    if (u->top > 0)
        put(ex, r->y, r->x + r->w - 2, 1, dim, ex->utf8 ? "▴" : "^");
    int symw = ex->utf8 ? 3 : 7;
    for (int k = 0; k < height && u->top + k < u->nrows; k++) {
        int row = u->top + k, y = r->y + 1 + k;
        const tui_panel_row *pr = &u->rows[row];
        if (pr->param < 0) {
            char h[128];
            snprintf(h, sizeof h, "%s %s ", ex->utf8 ? "─" : "-", pr->heading);
            int w = shown_width(ex, h);
            put(ex, y, r->x + 1, r->w - 1, dim, h);
            hrule(ex, y, r->x + 1 + w, r->x + r->w - 2, dim);
            continue;
        }
        const param_info *e = params_info((size_t)pr->param);
        int sel = row == u->sel;
        attr_t a = sel ? (A_REVERSE | A_BOLD) : A_NORMAL;
        char val[64], sym[32];
        double v = params_get(&ex->p, pr->param);
        if (e->kind == PK_CHOICE) {
            params_format(&ex->p, pr->param, val, sizeof val);
            char t[64];
            snprintf(t, sizeof t, "%9s", val);
            snprintf(val, sizeof val, "%s", t);
        } else {
            int dec = -u->step_exp[row];
            if (dec < 4)
                dec = 4;
            if (dec > 9)
                dec = 9;
            tui_fmt_fixed(val, sizeof val, v, 9, dec);
        }
        const char *s = ex->utf8 ? e->symbol : e->ascii;
        int sw = ex->utf8 ? tui_utf8_width(s) : (int)strlen(s);
        snprintf(sym, sizeof sym, "%s%*s", s, sw < symw ? symw - sw : 0, "");
        char line[256];
        const char *unit = strcmp(e->unit, "-") == 0 ? "" : e->unit;
        snprintf(line, sizeof line, "%s%s %s ", sel ? (ex->utf8 ? "▸" : ">") : " ", sym, val);
        int used = shown_width(ex, line);
        char tail[128];
        if (unit[0])
            snprintf(tail, sizeof tail, "%s", unit);
        else if (e->kind == PK_CHOICE)
            snprintf(tail, sizeof tail, "%s", e->name);
        else
            word_clip(e->help, r->w - used, tail, sizeof tail);
        char full[400];
        snprintf(full, sizeof full, "%s%-*s", line, r->w, tail);
        put(ex, y, r->x, r->w, a, full);
        if (!sel && !unit[0])
            put(ex, y, r->x + used, r->w - used, dim, tail);
    }
    if (u->top + height < u->nrows)
        put(ex, r->y + r->h - 2, r->x + r->w - 2, 1, dim, ex->utf8 ? "▾" : "v");
    /* Bottom row: the selected parameter's step and what it is. */
    int i = tui_ui_param(u);
    if (i >= 0) {
        const param_info *e = params_info((size_t)i);
        char b[256], st[32];
        tui_fmt_short(st, sizeof st, tui_ui_step(u, u->sel), 8);
        if (e->kind == PK_CHOICE)
            snprintf(b, sizeof b, " %s: %s", e->choices, e->help);
        else
            snprintf(b, sizeof b, " step %s · %s", st, e->help);
        put(ex, r->y + r->h - 1, r->x, r->w, dim, b);
    }
}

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

static void draw_phase(explorer *ex, const tui_stats *st)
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
    draw_canvas(ex, c, row, col, pairs, 6, 4);
    draw_axes(ex, row, col, cw, ch, lw, &m, 1);
    attr_t dim = attr_of(ex, CP_DIM, 0);
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0),
        ex->ui.plot == 0 ? "phase θ–θ′" : "phase X′–X");
    char leg[96];
    snprintf(leg, sizeof leg, "%s Poincaré τ=nT",
             ex->utf8 && ex->color ? "⣿"
             : ex->utf8            ? "•"
                                   : "o");
    int lwid = shown_width(ex, leg);
    if (r->w - lwid - 1 > 22)
        put(ex, r->y, r->x + r->w - lwid - 1, lwid, attr_of(ex, CP_PC, 0), leg);
    put(ex, r->y + r->h - 1, r->x + r->w - 3, 3, dim, ex->ui.plot == 0 ? "θ" : "X");
}

static void draw_sweep(explorer *ex)
{
    const tui_rect *r = &ex->L.plot;
    live_sweep *w = &ex->sw;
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
    draw_canvas(ex, c, row, col, pairs, 3, 0);
    draw_axes(ex, row, col, cw, ch, lw, &m, 1);
    const param_info *e = params_info((size_t)w->param);
    char t[256];
    int fin = atomic_load(&w->finished);
    snprintf(t, sizeof t, "sweep %s: θ at τ=nT · %d/%d%s%s", ex->utf8 ? e->symbol : e->ascii, ndone,
             npts, fin ? (atomic_load(&w->cancel) ? " cancelled" : " done") : "",
             fin ? " · Esc closes" : " · Esc cancels");
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0), t);
    if (nfailed) {
        char f[64];
        snprintf(f, sizeof f, "%d stopped (lift-off/divergence)", nfailed);
        put(ex, r->y + r->h - 1, r->x + 1, r->w - 4, attr_of(ex, CP_ERR, 0), f);
    }
    put(ex, r->y + r->h - 1, r->x + r->w - 3, 3, attr_of(ex, CP_DIM, 0),
        ex->utf8 ? e->symbol : e->ascii);
}

static void draw_capsule(explorer *ex)
{
    const tui_rect *r = &ex->L.capsule;
    double y[4];
    sim_state(ex->s, y);
    int ph = sim_phase(ex->s);
    attr_t dim = attr_of(ex, CP_DIM, 0);
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0), "CAPSULE");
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
    int iw = shown_width(ex, ind);
    put(ex, r->y, r->x + r->w - iw - 1, iw, attr_of(ex, pair, A_BOLD), ind);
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
            put(ex, r->y + 1 + k, r->x + 1, r->w - 2, k < 3 ? A_NORMAL : dim, l[k]);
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
    draw_canvas(ex, c, r->y + 1, r->x, pairs, 5, 0);
    /* Track: one character per 0.05 l, a bar at every half l, the capsule in the middle. */
    int tr = r->y + r->h - 2, mid = r->w / 2;
    for (int j = 0; j < r->w; j++) {
        double a = y[2] + (j - mid - 0.5) * 0.05, b = a + 0.05;
        int bar = floor(b / 0.5) != floor(a / 0.5);
        const char *g = j == mid ? (ex->utf8 ? "●" : "O") : bar ? "|" : (ex->utf8 ? "·" : ".");
        glyph(ex, tr, r->x + j, g, j == mid ? attr_of(ex, pair, A_BOLD) : dim);
    }
    putf(ex, r->y + r->h - 1, r->x + 1, r->w - 1, A_NORMAL, "X %.3f l · %.1f cm", y[2],
         y[2] * ex->p.l * 100);
}

/* While a sweep is shown: its average progression against the parameter, in the time plot's
 * place (the paper's Figs. 7 and 11). */
static void draw_sweep_progress(explorer *ex)
{
    const tui_rect *r = &ex->L.timeplot;
    live_sweep *w = &ex->sw;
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
    draw_canvas(ex, c, row, col, pairs, 3, 0);
    attr_t dim = attr_of(ex, CP_DIM, 0);
    vrule(ex, col - 1, row, row + ch - 1, dim);
    char a[32], b[32];
    tui_fmt_short(a, sizeof a, m.y1, lw - 1);
    tui_fmt_short(b, sizeof b, m.y0, lw - 1);
    put(ex, row, col - 1 - (int)strlen(a), lw, dim, a);
    if (ch > 1)
        put(ex, row + ch - 1, col - 1 - (int)strlen(b), lw, dim, b);
    const param_info *e = params_info((size_t)w->param);
    const char *sym = ex->utf8 ? e->symbol : e->ascii;
    char t[200];
    if (isfinite(at))
        snprintf(t, sizeof t,
                 "average progression (l/period) against %s · largest %+.5f at %s = %g", sym, best,
                 sym, at);
    else
        snprintf(t, sizeof t, "average progression (l/period) against %s", sym);
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0), t);
}

static void draw_time(explorer *ex)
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
    draw_canvas(ex, c, row, col, pairs, 3, 0);
    attr_t dim = attr_of(ex, CP_DIM, 0);
    vrule(ex, col - 1, row, row + ch - 1, dim);
    char a[32], b[32];
    tui_fmt_short(a, sizeof a, ex->rty.hi, lw - 1);
    tui_fmt_short(b, sizeof b, ex->rty.lo, lw - 1);
    put(ex, row, col - 1 - (int)strlen(a), lw, dim, a);
    if (ch > 1)
        put(ex, row + ch - 1, col - 1 - (int)strlen(b), lw, dim, b);
    char t[160];
    snprintf(t, sizeof t, "%s(τ), last %d periods", ex->ui.timeplot ? "θ" : "X", TIME_PERS);
    put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, CP_TITLE, 0), t);
    char leg[64];
    snprintf(leg, sizeof leg, "amber: stuck · 3/4 switch X/θ");
    int lw2 = shown_width(ex, leg);
    if (r->w > lw2 + 40)
        put(ex, r->y, r->x + r->w - lw2 - 1, lw2, ex->color ? attr_of(ex, CP_STICK, 0) : dim,
            ex->color ? leg : "bold: stuck · 3/4 switch X/θ");
}

/* Status text: pieces by priority, joined and cut to width. */
void tui_status_text(explorer *ex, const tui_stats *st, int width, char *out, size_t len)
{
    char piece[6][160];
    int np = 0;
    if (st->n >= 1) {
        snprintf(piece[np++], sizeof piece[0], "avg %+.5f l/period · %+.3f cm/period · %+.3f cm/s",
                 st->avg, analysis_cm_per_period(&ex->p, st->avg),
                 analysis_velocity_cm_s(&ex->p, st->avg));
        snprintf(piece[np++], sizeof piece[0], "stuck %5.1f%%", 100 * st->stick);
    } else {
        snprintf(piece[np++], sizeof piece[0], "avg —  (after the first period)");
        snprintf(piece[np++], sizeof piece[0], "stuck   —");
    }
    if (st->period > 0)
        snprintf(piece[np++], sizeof piece[0], "period-%-2d     ", st->period);
    else if (st->period == 0)
        snprintf(piece[np++], sizeof piece[0], "no period ≤%d", ANALYSIS_MAX_PERIOD);
    else
        snprintf(piece[np++], sizeof piece[0], "period …     ");
    snprintf(piece[np++], sizeof piece[0], "%s", ex->method);
    snprintf(piece[np++], sizeof piece[0], "%3.0f fps", ex->fps);
    /* All pieces; a medium form; the compact one, dropping pieces from the end. */
    for (int pass = 0; pass < 3; pass++) {
        if (pass == 1 && st->n >= 1) {
            snprintf(piece[0], sizeof piece[0], "avg %+.5f l/T · %+.3f cm/T · %+.3f cm/s", st->avg,
                     analysis_cm_per_period(&ex->p, st->avg),
                     analysis_velocity_cm_s(&ex->p, st->avg));
            snprintf(piece[1], sizeof piece[0], "stuck %4.1f%%", 100 * st->stick);
        }
        if (pass == 2) {
            /* The compact form, for 80 columns. */
            int k = 0;
            if (st->n >= 1) {
                snprintf(piece[k++], sizeof piece[0], "avg %+.5f l/T %+.3f cm/s", st->avg,
                         analysis_velocity_cm_s(&ex->p, st->avg));
                snprintf(piece[k++], sizeof piece[0], "stuck %3.0f%%", 100 * st->stick);
            } else {
                k = 2;
            }
            if (st->period > 0)
                snprintf(piece[k++], sizeof piece[0], "P%d", st->period);
            else
                snprintf(piece[k++], sizeof piece[0], "%s", st->period == 0 ? "P?" : "P…");
            snprintf(piece[k++], sizeof piece[0], "%s",
                     ex->opt.method ? ex->opt.method->name : "dopri5");
            snprintf(piece[k++], sizeof piece[0], "%.0ffps", ex->fps);
        }
        for (int keep = np; keep >= (pass < 2 ? np : 1); keep--) {
            char buf[1024] = "";
            for (int i = 0; i < keep; i++) {
                if (i)
                    strcat(buf, " │ ");
                strcat(buf, piece[i]);
            }
            if (shown_width(ex, buf) <= width || keep == 1) {
                snprintf(out, len, " %s", buf);
                return;
            }
        }
    }
}

static void draw_status(explorer *ex, const tui_stats *st)
{
    const tui_rect *r = &ex->L.status;
    double t = tui_now();
    if (ex->msg[0] && (t < ex->msg_until || ex->msg_err)) {
        put(ex, r->y, r->x + 1, r->w - 1, attr_of(ex, ex->msg_err ? CP_ERR : CP_TITLE, 0), ex->msg);
        return;
    }
    char buf[1024];
    tui_status_text(ex, st, r->w - 1, buf, sizeof buf);
    put(ex, r->y, r->x, r->w, A_NORMAL, buf);
}

static void draw_keys(explorer *ex)
{
    const tui_rect *r = &ex->L.keys;
    tui_ui *u = &ex->ui;
    attr_t dim = attr_of(ex, CP_DIM, 0);
    if (u->prompt) {
        char b[256];
        if (u->prompt == 2)
            snprintf(b, sizeof b, " %s exists: overwrite it? y / n", u->pname);
        else
            snprintf(b, sizeof b, " save preset as: %s", u->pname);
        put(ex, r->y, r->x, r->w, A_BOLD, b);
        int w = shown_width(ex, b);
        if (u->prompt == 1) {
            put(ex, r->y, r->x + w, 1, A_REVERSE, " ");
            put(ex, r->y, r->x + w + 2, r->w - w - 2, dim,
                "a name (your presets) or a path · ⏎ saves · Esc cancels");
        }
        return;
    }
    if (u->editing) {
        int i = tui_ui_param(u);
        const param_info *e = params_info((size_t)i);
        char b[256];
        snprintf(b, sizeof b, " %s = %s", ex->utf8 ? e->symbol : e->ascii, u->edit);
        put(ex, r->y, r->x, r->w, A_BOLD, b);
        int w = shown_width(ex, b);
        put(ex, r->y, r->x + w, 1, A_REVERSE, " ");
        put(ex, r->y, r->x + w + 2, r->w - w - 2, dim, "type a value · ⏎ sets · Esc cancels");
        return;
    }
    char buf[512];
    tui_keys_bar(r->w, !ex->utf8, buf, sizeof buf);
    put(ex, r->y, r->x, r->w, A_NORMAL, buf);
}

static void draw_help(explorer *ex)
{
    size_t nl;
    const char *const *lines = tui_help_lines(&nl);
    int n = (int)nl;
    int w = 0;
    for (int i = 0; i < n; i++) {
        int lw = shown_width(ex, lines[i]);
        if (lw > w)
            w = lw;
    }
    w += 4;
    if (w > ex->L.cols - 2)
        w = ex->L.cols - 2;
    int h = n + 2;
    if (h > ex->L.rows - 2)
        h = ex->L.rows - 2;
    int x0 = (ex->L.cols - w) / 2, y0 = (ex->L.rows - h) / 2;
    const borders *b = ex->utf8 ? &B_UTF8 : &B_ASCII;
    attr_t a = attr_of(ex, CP_TITLE, 0);
    for (int y = y0; y < y0 + h; y++) {
        move(y, x0);
        attrset(A_NORMAL);
        for (int x = 0; x < w; x++)
            addch(' ');
    }
    hrule(ex, y0, x0, x0 + w - 1, a);
    hrule(ex, y0 + h - 1, x0, x0 + w - 1, a);
    vrule(ex, x0, y0, y0 + h - 1, a);
    vrule(ex, x0 + w - 1, y0, y0 + h - 1, a);
    glyph(ex, y0, x0, b->tl, a);
    glyph(ex, y0, x0 + w - 1, b->tr, a);
    glyph(ex, y0 + h - 1, x0, b->bl, a);
    glyph(ex, y0 + h - 1, x0 + w - 1, b->br, a);
    put(ex, y0, x0 + 2, w - 4, a, " help ");
    for (int i = 0; i < n && i < h - 2; i++)
        put(ex, y0 + 1 + i, x0 + 2, w - 4, i == 0 ? a : A_NORMAL, lines[i]);
}

void tui_draw(explorer *ex)
{
    erase();
    if (!ex->L.ok) {
        char b[200];
        snprintf(b, sizeof b, "capsule needs at least %dx%d (this is %dx%d)", TUI_MIN_COLS,
                 TUI_MIN_ROWS, ex->L.cols, ex->L.rows);
        int r = ex->L.rows / 2;
        put(ex, r > 0 ? r - 1 : 0, 0, ex->L.cols, A_BOLD, b);
        put(ex, r, 0, ex->L.cols, A_NORMAL, "enlarge the terminal, or press q to quit");
        refresh();
        return;
    }
    tui_stats st;
    tui_record_stats(&ex->rec, &st);
    draw_frame(ex, &st);
    draw_panel(ex);
    if (ex->ui.sweeping && ex->sweep_live)
        draw_sweep(ex);
    else
        draw_phase(ex, &st);
    draw_capsule(ex);
    if (ex->ui.sweeping && ex->sweep_live)
        draw_sweep_progress(ex);
    else
        draw_time(ex);
    draw_status(ex, &st);
    draw_keys(ex);
    if (ex->ui.help)
        draw_help(ex);
    refresh();
}

void tui_init_colors(explorer *ex)
{
    ex->color = ex->color && has_colors() && start_color() == OK;
    if (!ex->color)
        return;
    /* The terminal's own colours (-1) where it allows, so a light background works too. */
    short bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
    short fg = bg == -1 ? -1 : COLOR_WHITE;
    int rich = COLORS >= 256;
    /* Okabe-Ito where the terminal has 256 colours (LOOK.md), the nearest basic ones otherwise. */
    init_pair(CP_OLD, rich ? 24 : COLOR_BLUE, bg);
    init_pair(CP_MID, rich ? 25 : COLOR_BLUE, bg);
    init_pair(CP_NEW, rich ? 74 : COLOR_CYAN, bg);
    init_pair(CP_PC, rich ? 166 : COLOR_RED, bg);
    init_pair(CP_CUR, fg, bg);
    init_pair(CP_STICK, rich ? 178 : COLOR_YELLOW, bg);
    init_pair(CP_SLIP, rich ? 36 : COLOR_GREEN, bg);
    init_pair(CP_DIM, rich ? 244 : fg, bg);
    init_pair(CP_ERR, rich ? 196 : COLOR_RED, bg);
    init_pair(CP_SWEEP, fg, bg);
    init_pair(CP_BALL, rich ? 32 : COLOR_CYAN, bg);
    init_pair(CP_TITLE, fg, bg);
}
