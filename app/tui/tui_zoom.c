/*
 * Zoom, pan and cursor (tui_zoom.h). Everything starts from the window last drawn: the first
 * zoom or pan freezes the automatic range into a fixed window, which then only moves when the
 * user moves it. Screen cells map to data through the drawn map (2 x 4 dots per cell).
 */
#include "tui_zoom.h"

#include <math.h>

/* The window now: the fixed one, or the one last drawn. */
static int current(const tui_zoom *z, double w[4])
{
    if (z->on) {
        w[0] = z->x0, w[1] = z->x1, w[2] = z->y0, w[3] = z->y1;
        return 1;
    }
    if (!z->have_shown)
        return 0;
    w[0] = z->shown.x0, w[1] = z->shown.x1, w[2] = z->shown.y0, w[3] = z->shown.y1;
    return 1;
}

static void set(tui_zoom *z, const double in[4])
{
    double w[4] = {in[0], in[1], in[2], in[3]};
    if (z->x_only && z->have_shown) { /* y follows the data: only x is the user's */
        w[2] = z->shown.y0;
        w[3] = z->shown.y1;
    }
    if (!(w[1] > w[0]) || !(w[3] > w[2]) || !isfinite(w[1] - w[0]) || !isfinite(w[3] - w[2]))
        return;
    /* not below what a double can tell apart */
    if (w[1] - w[0] < 1e-12 * (fabs(w[0]) + fabs(w[1])) ||
        w[3] - w[2] < 1e-12 * (fabs(w[2]) + fabs(w[3])))
        return;
    z->x0 = w[0], z->x1 = w[1], z->y0 = w[2], z->y1 = w[3];
    z->on = 1;
}

static void zoom_about(tui_zoom *z, double cx, double cy, double factor)
{
    double w[4];
    if (!current(z, w) || !(factor > 0))
        return;
    double n[4] = {cx - (cx - w[0]) / factor, cx + (w[1] - cx) / factor, cy - (cy - w[2]) / factor,
                   cy + (w[3] - cy) / factor};
    set(z, n);
}

void tui_zoom_by(tui_zoom *z, double factor)
{
    double w[4];
    if (!current(z, w))
        return;
    double cx = z->cursor ? z->cx : 0.5 * (w[0] + w[1]);
    double cy = z->cursor ? z->cy : 0.5 * (w[2] + w[3]);
    zoom_about(z, cx, cy, factor);
}

/* Data coordinates of the middle of screen cell (col, row) in the shown map. */
static int cell_data(const tui_zoom *z, int col, int row, double *x, double *y)
{
    if (!z->have_shown)
        return 0;
    const tui_map *m = &z->shown;
    double px = 2.0 * (col - z->col) + 0.5, py = 4.0 * (row - z->row) + 1.5;
    if (px < 0 || py < 0 || px >= m->pw || py >= m->ph)
        return 0;
    *x = m->x0 + (m->x1 - m->x0) * px / (m->pw - 1);
    *y = m->y0 + (m->y1 - m->y0) * (1.0 - py / (m->ph - 1));
    return 1;
}

void tui_zoom_at(tui_zoom *z, int col, int row, double factor)
{
    double x, y;
    if (cell_data(z, col, row, &x, &y))
        zoom_about(z, x, y, factor);
}

void tui_zoom_pan(tui_zoom *z, double fx, double fy)
{
    double w[4];
    if (!current(z, w))
        return;
    double dx = fx * (w[1] - w[0]), dy = fy * (w[3] - w[2]);
    double n[4] = {w[0] + dx, w[1] + dx, w[2] + dy, w[3] + dy};
    set(z, n);
}

void tui_zoom_drag(tui_zoom *z, int dcol, int drow)
{
    if (!z->have_shown || z->shown.pw < 2 || z->shown.ph < 2)
        return;
    /* dragging right moves the data right: the window goes left */
    tui_zoom_pan(z, -2.0 * dcol / (z->shown.pw - 1), 4.0 * drow / (z->shown.ph - 1));
}

void tui_zoom_fit(tui_zoom *z)
{
    z->on = 0;
}

void tui_zoom_cursor_toggle(tui_zoom *z)
{
    double w[4];
    if (z->cursor) {
        z->cursor = 0;
        return;
    }
    if (!current(z, w))
        return;
    z->cursor = 1;
    z->cx = 0.5 * (w[0] + w[1]);
    z->cy = 0.5 * (w[2] + w[3]);
}

void tui_zoom_cursor_move(tui_zoom *z, int dx, int dy)
{
    double w[4];
    if (!z->cursor || !current(z, w) || !z->have_shown)
        return;
    double sx = (w[1] - w[0]) * 2.0 / (z->shown.pw > 1 ? z->shown.pw - 1 : 1);
    double sy = (w[3] - w[2]) * 4.0 / (z->shown.ph > 1 ? z->shown.ph - 1 : 1);
    z->cx += dx * sx;
    z->cy += dy * sy;
    /* past the edge: the window follows */
    double px = 0, py = 0;
    if (z->cx < w[0])
        px = (z->cx - w[0]) / (w[1] - w[0]);
    else if (z->cx > w[1])
        px = (z->cx - w[1]) / (w[1] - w[0]);
    if (z->cy < w[2])
        py = (z->cy - w[2]) / (w[3] - w[2]);
    else if (z->cy > w[3])
        py = (z->cy - w[3]) / (w[3] - w[2]);
    if (px != 0 || py != 0)
        tui_zoom_pan(z, px, py);
}

int tui_zoom_cursor_at(tui_zoom *z, int col, int row)
{
    double x, y;
    if (!cell_data(z, col, row, &x, &y))
        return 0;
    z->cursor = 1;
    z->cx = x;
    z->cy = y;
    return 1;
}

void tui_zoom_window(const tui_zoom *z, double *x0, double *x1, double *y0, double *y1)
{
    if (!z->on)
        return;
    *x0 = z->x0, *x1 = z->x1;
    if (!z->x_only)
        *y0 = z->y0, *y1 = z->y1;
}

void tui_zoom_shown(tui_zoom *z, const tui_map *m, int col, int row)
{
    z->shown = *m;
    z->have_shown = 1;
    z->col = col;
    z->row = row;
}

void tui_zoom_clamp_x(tui_zoom *z, double lo, double hi)
{
    if (!z->on || !(hi > lo))
        return;
    double w = z->x1 - z->x0;
    if (w >= hi - lo) {
        z->x0 = lo;
        z->x1 = hi;
    } else if (z->x0 < lo) {
        z->x0 = lo;
        z->x1 = lo + w;
    } else if (z->x1 > hi) {
        z->x1 = hi;
        z->x0 = hi - w;
    }
}
