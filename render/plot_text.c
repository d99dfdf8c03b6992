/*
 * Text for the plot layer and the other Cairo drawers (plot_text.h): DejaVu Sans through
 * Cairo's toy text API, with a tiny markup walked run by run: "_{...}" is a subscript and
 * "^{...}" a superscript at 0.7 of the size, shifted down or up. Tick labels are value /
 * 10^exp10 with the axis's decimals and a true minus sign (U+2212), never "-0".
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FONT "DejaVu Sans"

/* Format tick value v of axis a as UTF-8 text with a true minus sign. */
void plot_tick_text(const axis *a, double v, char *buf, size_t len)
{
    double x = v / pow(10.0, a->exp10);
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*f", a->decimals, x);
    if (tmp[0] == '-') {
        int zero = 1;
        for (const char *c = tmp + 1; *c; c++)
            if (*c >= '1' && *c <= '9')
                zero = 0;
        if (zero)
            snprintf(buf, len, "%.60s", tmp + 1);
        else
            snprintf(buf, len, "\xe2\x88\x92%.56s", tmp + 1);
    } else
        snprintf(buf, len, "%.60s", tmp);
}

static void run_one(cairo_t *cr, const char *s, int level, double size, double *x, double y,
                    int draw)
{
    double fs = level ? 0.7 * size : size;
    double shift = level < 0 ? 0.22 * size : level > 0 ? -0.42 * size : 0;
    cairo_set_font_size(cr, fs);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    if (draw) {
        cairo_move_to(cr, *x, y + shift);
        cairo_show_text(cr, s);
    }
    *x += e.x_advance;
}

/* Walk the markup; returns the advance. Draws when draw != 0, with the left baseline at x, y. */
static double text_walk(cairo_t *cr, const char *s, double size, double x, double y, int draw)
{
    char buf[512];
    double x0 = x;
    while (*s) {
        int level = 0;
        size_t n = 0;
        if ((s[0] == '_' || s[0] == '^') && s[1] == '{') {
            level = s[0] == '_' ? -1 : 1;
            s += 2;
            while (s[n] && s[n] != '}')
                n++;
        } else {
            while (s[n] && !((s[n] == '_' || s[n] == '^') && s[n + 1] == '{'))
                n++;
        }
        size_t m = n < sizeof buf - 1 ? n : sizeof buf - 1;
        memcpy(buf, s, m);
        buf[m] = 0;
        if (m)
            run_one(cr, buf, level, size, &x, y, draw);
        s += n;
        if (level && *s == '}')
            s++;
    }
    return x - x0;
}

double plot_text_width(cairo_t *cr, const char *s, double size)
{
    return text_walk(cr, s, size, 0, 0, 0);
}

void plot_text_font(cairo_t *cr, int bold)
{
    cairo_select_font_face(cr, FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
}

void plot_text_draw(cairo_t *cr, const char *s, double size, double x, double y, double ax)
{
    double w = plot_text_width(cr, s, size);
    text_walk(cr, s, size, x - ax * w, y, 1);
}

double plot_text_fit(cairo_t *cr, const char *s, double size, double max)
{
    double w = plot_text_width(cr, s, size);
    return w > max && w > 0 ? size * max / w : size;
}

void plot_tick_format(double v, double step, char *buf, size_t len)
{
    axis a;
    memset(&a, 0, sizeof a);
    a.step = step;
    int d = step > 0 ? (int)ceil(-log10(step) - 1e-9) : 0;
    a.decimals = d > 0 ? d : 0;
    plot_tick_text(&a, v, buf, len);
}
