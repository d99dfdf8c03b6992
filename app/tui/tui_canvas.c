/*
 * The braille canvas (tui_canvas.h): dots are bytes holding a layer number; a cell's character
 * is U+2800 plus the bits of its set dots (braille order), and its colour that of the highest
 * layer among them, so newer parts of a trail draw over older ones. Lines are Bresenham's.
 */
#include "tui_canvas.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tui_canvas_init(tui_canvas *c, int w, int h)
{
    c->w = c->h = 0;
    c->dot = NULL;
    return tui_canvas_resize(c, w, h);
}

void tui_canvas_free(tui_canvas *c)
{
    free(c->dot);
    c->dot = NULL;
    c->w = c->h = 0;
}

int tui_canvas_resize(tui_canvas *c, int w, int h)
{
    if (w < 1)
        w = 1;
    if (h < 1)
        h = 1;
    if (w != c->w || h != c->h || !c->dot) {
        unsigned char *d = calloc((size_t)(2 * w) * (size_t)(4 * h), 1);
        if (!d)
            return CAP_ENOMEM;
        free(c->dot);
        c->dot = d;
        c->w = w;
        c->h = h;
    }
    tui_canvas_clear(c);
    return CAP_OK;
}

void tui_canvas_clear(tui_canvas *c)
{
    memset(c->dot, 0, (size_t)(2 * c->w) * (size_t)(4 * c->h));
}

void tui_canvas_set(tui_canvas *c, int px, int py, int layer)
{
    if (px < 0 || py < 0 || px >= 2 * c->w || py >= 4 * c->h)
        return;
    unsigned char *d = &c->dot[(size_t)py * (size_t)(2 * c->w) + (size_t)px];
    if (layer > *d)
        *d = (unsigned char)layer;
}

void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer)
{
    tui_canvas_dashed(c, x0, y0, x1, y1, layer, 0, NULL);
}

void tui_canvas_dashed(tui_canvas *c, int x0, int y0, int x1, int y1, int layer, int dash,
                       int *phase)
{
    int ph = phase ? *phase : 0;
    int dx = abs(x1 - x0), dy = -abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    /* A line far off the canvas (a diverging state) is not worth walking. */
    if (dx > 8 * (2 * c->w + 4 * c->h) || -dy > 8 * (2 * c->w + 4 * c->h))
        return;
    for (;;) {
        if (!dash || ph++ % (2 * dash) < dash)
            tui_canvas_set(c, x0, y0, layer);
        if (x0 == x1 && y0 == y1)
            break;
        int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
    if (phase)
        *phase = ph - 1; /* the end dot starts the next segment */
}

unsigned tui_canvas_cell(const tui_canvas *c, int cx, int cy, int *layer)
{
    static const unsigned bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    unsigned bits = 0;
    int top = 0;
    if (cx < 0 || cy < 0 || cx >= c->w || cy >= c->h) {
        if (layer)
            *layer = 0;
        return 0;
    }
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 2; k++) {
            int d = c->dot[(size_t)(4 * cy + r) * (size_t)(2 * c->w) + (size_t)(2 * cx + k)];
            if (d) {
                bits |= bit[r][k];
                if (d > top)
                    top = d;
            }
        }
    if (layer)
        *layer = top;
    return bits;
}

void tui_braille_utf8(unsigned bits, char out[4])
{
    unsigned cp = 0x2800 + (bits & 0xff);
    out[0] = (char)(0xe0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3f));
    out[2] = (char)(0x80 | (cp & 0x3f));
    out[3] = '\0';
}

char tui_braille_ascii(unsigned bits)
{
    int upper = (bits & (0x01 | 0x08 | 0x02 | 0x10)) != 0;
    int lower = (bits & (0x04 | 0x20 | 0x40 | 0x80)) != 0;
    return upper && lower ? ':' : upper ? '\'' : lower ? '.' : ' ';
}

int tui_map_dot(const tui_map *m, double x, double y, int *px, int *py)
{
    double fx = (x - m->x0) / (m->x1 - m->x0), fy = (y - m->y0) / (m->y1 - m->y0);
    if (!isfinite(fx) || !isfinite(fy)) {
        *px = *py = -1000000;
        return 0;
    }
    fx = fmax(-1e5, fmin(1e5, fx));
    fy = fmax(-1e5, fmin(1e5, fy));
    *px = (int)floor(fx * (m->pw - 1) + 0.5);
    *py = (int)floor((1.0 - fy) * (m->ph - 1) + 0.5);
    return *px >= 0 && *px < m->pw && *py >= 0 && *py < m->ph;
}

void tui_range_update(tui_range *r, double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi))
        return;
    if (hi - lo < 1e-9 * (1 + fabs(lo) + fabs(hi))) {
        double mid = 0.5 * (lo + hi), half = 0.05 * (1 + fabs(mid));
        lo = mid - half;
        hi = mid + half;
    }
    double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    if (!r->valid) {
        r->lo = lo;
        r->hi = hi;
        r->valid = 1;
        return;
    }
    if (lo < r->lo)
        r->lo = lo;
    if (hi > r->hi)
        r->hi = hi;
    /* Shrink toward the data by a few percent per frame. */
    r->lo += 0.03 * (lo - r->lo);
    r->hi += 0.03 * (hi - r->hi);
}

int tui_nice_ticks(double lo, double hi, int max, double *ticks)
{
    if (!(hi > lo) || max < 1 || !isfinite(lo) || !isfinite(hi))
        return 0;
    double span = hi - lo, raw = span / max;
    double p = pow(10.0, floor(log10(raw)));
    double step = p;
    static const double mult[] = {1, 2, 5, 10};
    for (int i = 0; i < 4; i++) {
        step = mult[i] * p;
        if (span / step <= max)
            break;
    }
    int n = 0;
    for (double t = ceil(lo / step) * step; t <= hi + 1e-9 * step && n < max; t += step) {
        ticks[n++] = fabs(t) < 1e-9 * step ? 0.0 : t;
    }
    return n;
}

void tui_tick_label(char *buf, size_t len, double v, double span)
{
    if (v == 0 || fabs(v) < 1e-9 * fabs(span)) {
        snprintf(buf, len, "0");
        return;
    }
    /* a large value with a small span (tau late in a long run) needs more digits than two,
     * or neighbouring ticks print alike: as many as the tick step needs */
    double step = span > 0 ? span / 5.0 : fabs(v);
    if (fabs(v) >= 1e5 && step >= 1e-2 * fabs(v)) {
        snprintf(buf, len, "%.1e", v);
        return;
    }
    if (fabs(v) >= 1e9 || fabs(v) < 1e-4) {
        int sig = (int)floor(log10(fabs(v))) - (int)floor(log10(step)) + 1;
        sig = sig < 2 ? 2 : sig > 10 ? 10 : sig;
        snprintf(buf, len, "%.*e", sig - 1, v);
        return;
    }
    /* the decimals the tick step needs (a fifth of the span rounds up to it) */
    int dec = span > 0 ? (int)ceil(-log10(span / 5.0)) + 1 : 2;
    if (dec < 0)
        dec = 0;
    if (dec > 6)
        dec = 6;
    snprintf(buf, len, "%.*f", dec, v);
    /* no trailing zeros after the point */
    char *dot = strchr(buf, '.');
    if (dot) {
        char *e = buf + strlen(buf) - 1;
        while (e > dot && *e == '0')
            *e-- = '\0';
        if (e == dot)
            *e = '\0';
    }
}

/* The nice number (1, 2, 5 times a power of ten) at or above x > 0. */
static double nice_ceil(double x)
{
    double p = pow(10.0, floor(log10(x)));
    static const double mult[] = {1, 2, 5, 10};
    for (int i = 0; i < 4; i++)
        if (mult[i] * p >= x * (1 - 1e-12))
            return mult[i] * p;
    return 10 * p;
}

void tui_range_page(tui_range *r, double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi) || hi < lo)
        return;
    double span = hi - lo;
    if (span < 1e-9 * (1 + fabs(lo) + fabs(hi)))
        span = 0.05 * (1 + fabs(0.5 * (lo + hi)));
    double w = r->hi - r->lo;
    if (r->valid && lo >= r->lo && hi <= r->hi && span >= 0.2 * w)
        return;
    double width = nice_ceil(2.5 * span), q = width / 4, mid = 0.5 * (lo + hi);
    double a = floor((mid - 0.5 * width) / q) * q;
    /* left at the top (drifting up): the data at the bottom of the new window, so it has the
     * whole window to drift through before the next jump; likewise downward */
    if (r->valid && hi > r->hi && span < 0.5 * width)
        a = floor(lo / q) * q;
    else if (r->valid && lo < r->lo && span < 0.5 * width)
        a = ceil(hi / q) * q - width;
    while (a > lo)
        a -= q;
    while (a + width < hi)
        a += q;
    r->lo = a;
    r->hi = a + width;
    r->valid = 1;
}

int tui_tick_labels_width(double lo, double hi, int max)
{
    double t[12];
    int n = tui_nice_ticks(lo, hi, max > 12 ? 12 : max, t), w = 0;
    for (int i = 0; i < n; i++) {
        char lab[32];
        tui_tick_label(lab, sizeof lab, t[i], hi - lo);
        w = (int)strlen(lab) > w ? (int)strlen(lab) : w;
    }
    return w;
}
