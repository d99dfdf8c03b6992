/*
 * The explorer's drawing primitives (tui_paint.h): every piece of text goes through tui_put,
 * which converts it to ASCII without a UTF-8 locale and clips it to its columns, so a pane
 * never writes into its neighbour; colours fall back to attributes without colours. Axes put
 * nice ticks (tui_canvas.h) on the braille canvas's dot grid.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "tui_paint.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const tui_borders B_UTF8 = {"─", "│", "┌", "┐", "└", "┘", "├", "┤", "┬", "┴"};
static const tui_borders B_ASCII = {"-", "|", "+", "+", "+", "+", "+", "+", "+", "+"};

const tui_borders *tui_borders_of(const explorer *ex)
{
    return ex->view.utf8 ? &B_UTF8 : &B_ASCII;
}

attr_t tui_attr(const explorer *ex, int pair, attr_t extra)
{
    static const attr_t mono[CP_COUNT] = {
        [CP_OLD] = A_DIM,  [CP_MID] = A_NORMAL,   [CP_NEW] = A_BOLD,    [CP_PC] = A_BOLD,
        [CP_CUR] = A_BOLD, [CP_STICK] = A_BOLD,   [CP_SLIP] = A_NORMAL, [CP_DIM] = A_NORMAL,
        [CP_ERR] = A_BOLD, [CP_SWEEP] = A_NORMAL, [CP_BALL] = A_BOLD,   [CP_TITLE] = A_BOLD,
    };
    if (pair <= 0 || pair >= CP_COUNT)
        return extra;
    if (!ex->view.color)
        return mono[pair] | extra;
    attr_t a = (attr_t)COLOR_PAIR(pair) | extra;
    if (pair == CP_NEW || pair == CP_PC || pair == CP_CUR || pair == CP_TITLE || pair == CP_ERR ||
        pair == CP_BALL)
        a |= A_BOLD;
    return a;
}

/* Text at (row, col), at most maxw columns, converted to ASCII when the locale is not UTF-8. */
void tui_put(const explorer *ex, int row, int col, int maxw, attr_t a, const char *s)
{
    char asc[1024], clip[1024];
    if (maxw <= 0)
        return;
    if (!ex->view.utf8) {
        tui_ascii(s, asc, sizeof asc);
        s = asc;
    }
    tui_utf8_clip(s, maxw, clip, sizeof clip);
    attrset(a);
    mvaddstr(row, col, clip);
    attrset(A_NORMAL);
}

/* Columns s takes once shown (ASCII conversion included). */
int tui_shown_width(const explorer *ex, const char *s)
{
    if (ex->view.utf8)
        return tui_utf8_width(s);
    char asc[1024];
    tui_ascii(s, asc, sizeof asc);
    return (int)strlen(asc);
}

void tui_hrule(const explorer *ex, int row, int c0, int c1, attr_t a)
{
    const tui_borders *b = tui_borders_of(ex);
    attrset(a);
    for (int c = c0; c <= c1; c++)
        mvaddstr(row, c, b->h);
    attrset(A_NORMAL);
}

void tui_vrule(const explorer *ex, int col, int r0, int r1, attr_t a)
{
    const tui_borders *b = tui_borders_of(ex);
    attrset(a);
    for (int r = r0; r <= r1; r++)
        mvaddstr(r, col, b->v);
    attrset(A_NORMAL);
}

void tui_glyph(const explorer *ex, int row, int col, const char *g, attr_t a)
{
    (void)ex;
    attrset(a);
    mvaddstr(row, col, g);
    attrset(A_NORMAL);
}

/* Draw a canvas at (row, col); layer -> colour pair through pairs[]. */
void tui_draw_canvas(const explorer *ex, const tui_canvas *c, int row, int col, const int *pairs,
                     int npairs, int pc_layer)
{
    for (int cy = 0; cy < c->h; cy++)
        for (int cx = 0; cx < c->w; cx++) {
            int layer;
            unsigned bits = tui_canvas_cell(c, cx, cy, &layer);
            if (!bits)
                continue;
            int pair = layer < npairs ? pairs[layer] : 0;
            attr_t a = tui_attr(ex, pair, 0);
            char g[4];
            if (!ex->view.color && pc_layer && layer == pc_layer) {
                /* Without colour the Poincare points need their own glyph. */
                tui_glyph(ex, row + cy, col + cx, ex->view.utf8 ? "•" : "o", a);
                continue;
            }
            if (ex->view.utf8)
                tui_braille_utf8(bits, g);
            else {
                g[0] = tui_braille_ascii(bits);
                g[1] = '\0';
            }
            tui_glyph(ex, row + cy, col + cx, g, a);
        }
}

/*
 * Axes around a canvas placed at (row, col) of cw x ch cells: y ticks on the column left of it
 * (labels right-aligned in lw columns before), x ticks on the row below and labels under that;
 * the x axis's name at the right end of the label row, where no tick label is put over it.
 */
void tui_draw_axes(const explorer *ex, int row, int col, int cw, int ch, int lw, const tui_map *m,
                   int xticks, const char *xname)
{
    const tui_borders *b = tui_borders_of(ex);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_vrule(ex, col - 1, row, row + ch - 1, dim);
    tui_hrule(ex, row + ch, col, col + cw - 1, dim);
    tui_glyph(ex, row + ch, col - 1, b->bl, dim);
    double t[12];
    int n = tui_nice_ticks(m->y0, m->y1, ch >= 8 ? 5 : ch >= 3 ? 3 : 2, t);
    int last_row = -1;
    for (int i = 0; i < n; i++) {
        int px, py;
        tui_map_dot(m, m->x0, t[i], &px, &py);
        int r = row + py / 4;
        if (r < row || r >= row + ch || r == last_row)
            continue;
        char lab[32];
        tui_tick_label(lab, sizeof lab, t[i], m->y1 - m->y0);
        int w = (int)strlen(lab);
        tui_glyph(ex, r, col - 1, b->rt, dim);
        if (w > lw)
            continue;
        tui_put(ex, r, col - 1 - w, w, dim, lab);
        last_row = r;
    }
    int name_at = col + cw; /* the x name's first column */
    if (xname && xname[0]) {
        int nw = tui_shown_width(ex, xname);
        name_at = col + cw - nw;
        tui_put(ex, row + ch + 1, name_at, nw, dim, xname);
    }
    if (!xticks)
        return;
    n = tui_nice_ticks(m->x0, m->x1, cw >= 40 ? 6 : cw >= 20 ? 4 : 3, t);
    int last_end = col - lw - 1; /* labels may reach into the y labels' gutter */
    for (int i = 0; i < n; i++) {
        int px, py;
        tui_map_dot(m, t[i], m->y0, &px, &py);
        int c = col + px / 2;
        if (c < col || c >= col + cw)
            continue;
        tui_glyph(ex, row + ch, c, b->tt, dim);
        char lab[32];
        tui_tick_label(lab, sizeof lab, t[i], m->x1 - m->x0);
        int w = (int)strlen(lab);
        int c0 = c - w / 2;
        if (c0 <= last_end || c0 + w > name_at - 1)
            continue;
        tui_put(ex, row + ch + 1, c0, w, dim, lab);
        last_end = c0 + w;
    }
}
