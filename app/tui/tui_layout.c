/*
 * The explorer's layout (tui_layout.h): the parameter panel on the left over the full height
 * of the upper part, the phase plot and the capsule to its right, the time plot under them,
 * the status and key rows at the bottom. Sizes are clamped so 80x24 keeps every part.
 */
#include "tui_layout.h"

#include <math.h>
#include <string.h>

static int clampi(int v, int lo, int hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

int tui_layout_compute(int cols, int rows, tui_layout *L)
{
    memset(L, 0, sizeof *L);
    L->cols = cols;
    L->rows = rows;
    if (cols < TUI_MIN_COLS || rows < TUI_MIN_ROWS)
        return L->ok = 0;
    /* Row 0 and rows-1 are borders; rows-4 separates the status lines from the panes. */
    int upper_top = 1, upper_bot = rows - 5; /* inclusive */
    int pw = clampi(cols / 4, 24, 34);
    int right_x = 1 + pw + 1;
    int right_w = cols - 1 - right_x;
    int cw = clampi(cols / 4, 22, 48);
    int th = clampi((rows - 5) / 3, 6, 12); /* title, 3+ canvas rows, the tau axis and labels */
    L->sep_row = upper_bot - th;
    L->params = (tui_rect){1, upper_top, pw, upper_bot - upper_top + 1};
    L->plot = (tui_rect){right_x, upper_top, right_w - cw - 1, L->sep_row - upper_top};
    L->capsule = (tui_rect){right_x + right_w - cw, upper_top, cw, L->sep_row - upper_top};
    L->timeplot = (tui_rect){right_x, L->sep_row + 1, right_w, th};
    L->status = (tui_rect){1, rows - 3, cols - 2, 1};
    L->keys = (tui_rect){1, rows - 2, cols - 2, 1};
    return L->ok = 1;
}

int tui_rect_contains(const tui_rect *r, int col, int row)
{
    return col >= r->x && col < r->x + r->w && row >= r->y && row < r->y + r->h;
}

void tui_capsule_geometry(int pw, int ph, double left, double s, double theta, tui_capsule_geom *g)
{
    g->s = s;
    g->ground = ph - 2;
    double cx = left + (pw - left) / 2.0, half = 1.15 * s;
    g->x0 = cx - half;
    g->x1 = cx + half;
    g->y1 = g->ground - 1;
    g->y0 = g->y1 - 2 * half;
    g->px = cx;
    g->py = g->y1 - half;
    g->bx = g->px - 0.9 * s * sin(theta);
    g->by = g->py - 0.9 * s * cos(theta);
    g->br = fmax(1.5, 0.12 * s);
}
