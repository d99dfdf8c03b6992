/*
 * Text for the plot layer and the other Cairo drawers (plot_text.h): DejaVu Sans through
 * Cairo's toy text API, with a tiny markup walked run by run: "_{...}" is a subscript and
 * "^{...}" a superscript at 0.7 of the size, shifted down or up. Tick labels follow one rule
 * (plot_tickfmt_of): (value - offset) / 10^exp10 with the axis's decimals and a true minus sign
 * (U+2212), never "-0"; log axes label their decades with the values.
 */
#include "plot_impl.h"
#include "plot_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FONT  "DejaVu Sans"
#define MINUS "\xe2\x88\x92"

/* buf = tmp with a true minus sign for a leading '-' and no "-0" (all digits zero). */
static void with_minus(const char *tmp, char *buf, size_t len)
{
    if (tmp[0] != '-') {
        snprintf(buf, len, "%.60s", tmp);
        return;
    }
    int zero = 1;
    for (const char *c = tmp + 1; *c; c++)
        if (*c >= '1' && *c <= '9')
            zero = 0;
    if (zero)
        snprintf(buf, len, "%.60s", tmp + 1);
    else
        snprintf(buf, len, MINUS "%.56s", tmp + 1);
}

void plot_tickfmt_of(const double *t, int n, double step, int log, plot_tickfmt *f)
{
    memset(f, 0, sizeof *f);
    f->log = log;
    if (log || n <= 0 || !(step > 0))
        return;
    double lo = t[0], hi = t[n - 1], big = fmax(fabs(lo), fabs(hi));
    if (big / step >= 1e4 && (lo > 0 || hi < 0)) {
        /* a narrow range far from zero: subtract the round value below it */
        double span = fmax(hi - lo, step), P = pow(10.0, floor(log10(span)) + 1);
        f->offset = floor(lo / P) * P;
        int d = (int)ceil(-log10(P) - 1e-9);
        f->off_decimals = d > 0 ? d : 0;
    }
    double bigd = 0;
    for (int i = 0; i < n; i++)
        bigd = fmax(bigd, fabs(t[i] - f->offset));
    if (bigd >= 1e5 || (bigd > 0 && bigd < 1e-3))
        f->exp10 = (int)floor(log10(bigd));
    double s = step / pow(10.0, f->exp10);
    int d = (int)ceil(-log10(s) - 1e-9);
    f->decimals = d > 0 ? d : 0;
}

/* "10^{k}" with a true minus sign in the exponent. */
static void power_text(int k, char *buf, size_t len)
{
    if (k < 0)
        snprintf(buf, len, "10^{" MINUS "%d}", -k);
    else
        snprintf(buf, len, "10^{%d}", k);
}

void plot_tickfmt_text(const plot_tickfmt *f, double v, char *buf, size_t len)
{
    char tmp[64];
    if (f->log) {
        double x = pow(10.0, v);
        int k = (int)floor(v + 1e-9);
        double mant = x / pow(10.0, k);
        if (x >= 1e-3 && x < 1e4) {
            int d = k < 0 ? -k : 0;
            snprintf(tmp, sizeof tmp, "%.*f", d, x);
            with_minus(tmp, buf, len);
        } else if (fabs(mant - 1) < 1e-6) {
            power_text(k, buf, len);
        } else {
            char p[32];
            power_text(k, p, sizeof p);
            snprintf(buf, len, "%.0f\xc3\x97%s", mant, p);
        }
        return;
    }
    double x = (v - f->offset) / pow(10.0, f->exp10);
    snprintf(tmp, sizeof tmp, "%.*f", f->decimals, x);
    with_minus(tmp, buf, len);
}

void plot_tickfmt_note(const plot_tickfmt *f, char *buf, size_t len)
{
    char e[48] = "", o[96] = "", tmp[64];
    if (f->log) {
        buf[0] = 0;
        return;
    }
    if (f->exp10) {
        char p[32];
        power_text(f->exp10, p, sizeof p);
        snprintf(e, sizeof e, "\xc3\x97%s", p);
    }
    if (f->offset != 0) {
        snprintf(tmp, sizeof tmp, "%.*f", f->off_decimals, fabs(f->offset));
        snprintf(o, sizeof o, "%s%s%s%s", e[0] ? " " : "", f->offset < 0 ? MINUS : "+",
                 e[0] ? " " : "", tmp);
    }
    snprintf(buf, len, "%s%s", e, o);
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
    plot_tickfmt f;
    memset(&f, 0, sizeof f);
    int d = step > 0 ? (int)ceil(-log10(step) - 1e-9) : 0;
    f.decimals = d > 0 ? d : 0;
    plot_tickfmt_text(&f, v, buf, len);
}

/* The longest prefix of s ending before a space outside braces (and, with parens, outside
 * parentheses and not beside an "=") that is at most maxw wide, or the shortest such prefix
 * when none is; *fits says which. */
static size_t longest_fit(cairo_t *cr, const char *s, double size, double maxw, int parens,
                          int *fits)
{
    char buf[1024];
    size_t len = strlen(s), best = 0;
    int depth = 0;
    *fits = 0;
    for (size_t i = 0; i <= len; i++) {
        if (s[i] == '{' || (parens && s[i] == '('))
            depth++;
        else if ((s[i] == '}' || (parens && s[i] == ')')) && depth > 0)
            depth--;
        /* strict: nor beside an "=", so "a = b" stays whole */
        int eq = parens && s[i] == ' ' && (s[i + 1] == '=' || (i > 0 && s[i - 1] == '='));
        if ((s[i] == ' ' && depth == 0 && !eq) || s[i] == 0) {
            size_t m = i < sizeof buf - 1 ? i : sizeof buf - 1;
            memcpy(buf, s, m);
            buf[m] = 0;
            int ok = plot_text_width(cr, buf, size) <= maxw;
            if (!ok && best > 0)
                break;
            best = i;
            *fits = ok;
        }
    }
    return best;
}

/* Greedy breaking at width maxw: at spaces outside parentheses and not beside an "=", so that
 * "(θ, θ′, X, X′)(0) = (1.047, 0, 0, 0)" stays on one line, unless no such break fits. */
static int wrap_greedy(cairo_t *cr, const char *s, double size, double maxw, const char **starts,
                       size_t *lens, int max)
{
    int n = 0;
    while (*s == ' ')
        s++;
    while (*s && n < max) {
        size_t best = strlen(s);
        if (n < max - 1) {
            int fits;
            best = longest_fit(cr, s, size, maxw, 1, &fits);
            if (!fits)
                best = longest_fit(cr, s, size, maxw, 0, &fits);
        }
        starts[n] = s;
        lens[n++] = best;
        s += best;
        while (*s == ' ')
            s++;
    }
    return n;
}

int plot_text_wrap(cairo_t *cr, const char *s, double size, double maxw, const char **starts,
                   size_t *lens, int max)
{
    int n = wrap_greedy(cr, s, size, maxw, starts, lens, max);
    if (n < 2 || n >= max)
        return n;
    /* balanced: the narrowest width that still needs no more lines, so the last line is not
     * a lone word */
    double lo = 0.3 * maxw, hi = maxw;
    for (int it = 0; it < 14; it++) {
        double m = 0.5 * (lo + hi);
        if (wrap_greedy(cr, s, size, m, starts, lens, max) <= n)
            hi = m;
        else
            lo = m;
    }
    return wrap_greedy(cr, s, size, hi, starts, lens, max);
}
