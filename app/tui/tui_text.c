/*
 * Text for the explorer (tui_text.h): numbers are printed with printf and checked against the
 * width, falling back to fewer decimals and then to %e; widths count code points (combining
 * marks take none), which is right for the characters the program draws.
 */
#include "tui_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

char *tui_fmt_fixed(char *buf, size_t len, double v, int width, int decimals)
{
    if (!isfinite(v)) {
        snprintf(buf, len, "%*s", width, isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
        return buf;
    }
    if (v == 0)
        v = 0; /* -0 prints as 0 (issue 23.8: -0.0000); small values go to %e below */
    for (int d = decimals; d >= 0; d--) {
        int n = snprintf(buf, len, "%*.*f", width, d, v);
        /* Too many digits before the point, or a small value that shows as zero. */
        int lost = d == decimals && v != 0 && fabs(v) < 0.5 * pow(10.0, -d);
        if (n <= width && !lost)
            return buf;
        if (lost)
            break;
    }
    for (int d = width - 6; d >= 0; d--) {
        int n = snprintf(buf, len, "%*.*e", width, d, v);
        if (n <= width)
            return buf;
    }
    snprintf(buf, len, "%*s", width, "#");
    return buf;
}

char *tui_fmt_short(char *buf, size_t len, double v, int width)
{
    for (int prec = 4; prec >= 1; prec--) {
        int n = snprintf(buf, len, "%.*g", prec, v);
        if (n <= width)
            return buf;
    }
    snprintf(buf, len, "%.0e", v);
    return buf;
}

char *tui_fmt_compact(char *buf, size_t len, double v)
{
    char t[40];
    snprintf(t, sizeof t, "%.4g", v == 0 ? 0.0 : v);
    char *e = strchr(t, 'e');
    if (e) { /* e-09 -> e-9, e+06 -> e6 */
        char *d = e + 1, sign = *d == '-' ? '-' : 0;
        if (*d == '-' || *d == '+')
            d++;
        while (*d == '0' && d[1])
            d++;
        char digits[8];
        snprintf(digits, sizeof digits, "%s", d);
        snprintf(e + 1, sizeof t - (size_t)(e + 1 - t), "%s%s", sign ? "-" : "", digits);
    }
    snprintf(buf, len, "%s", t);
    return buf;
}

int tui_utf8_width(const char *s)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if ((*p & 0xc0) == 0x80)
            continue;
        /* U+0300..U+036F combining marks take no column: 0xcc 0x80 .. 0xcd 0xaf */
        if (*p == 0xcc || (*p == 0xcd && (p[1] & 0xff) < 0xb0))
            continue;
        w++;
    }
    return w;
}

int tui_utf8_clip(const char *s, int cols, char *out, size_t len)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t o = 0;
    int w = 0;
    while (*p) {
        size_t n = 1;
        while ((p[n] & 0xc0) == 0x80)
            n++;
        int cw = (*p == 0xcc || (*p == 0xcd && p[1] < 0xb0)) ? 0 : 1;
        if (w + cw > cols || o + n + 1 > len)
            break;
        memcpy(out + o, p, n);
        o += n;
        p += n;
        w += cw;
    }
    if (len)
        out[o] = '\0';
    return w;
}

void tui_ascii(const char *s, char *out, size_t len)
{
    static const struct {
        const char *u, *a;
    } map[] = {
        {"ρ", "rho"}, {"ν", "nu"},  {"λ", "lambda"}, {"μ", "mu"},  {"ω", "omega"},  {"Ω", "Omega"},
        {"θ", "th"},  {"τ", "tau"}, {"′", "'"},      {"₀", "0"},   {"·", "*"},      {"²", "^2"},
        {"–", "-"},   {"—", "-"},   {"→", "->"},     {"←", "<-"},  {"▸", ">"},      {"…", "..."},
        {"◆", "o"},   {"•", "o"},   {"⏎", "Enter"},  {"␣", "spc"}, {"↑↓", "up/dn"}, {"←→", "<-/->"},
        {"±", "+-"},  {"×", "x"},   {"≥", ">="},     {"≤", "<="},  {"▶", ">"},      {"❚❚", "||"},
        {"│", "|"},   {"─", "-"},   {"▴", "^"},      {"▾", "v"},   {"●", "O"},      {"⣿", "o"},
        {"é", "e"},   {"‹", "<"},   {"›", ">"},      {"↑", "^"},   {"↓", "v"},      {"┼", "+"},
        {"⡇", ":"},   {"₁", "1"},   {"π", "pi"},     {"┄", ".."},  {"█", "#"},
    };
    size_t o = 0;
    while (*s && o + 1 < len) {
        size_t best = 0, bi = 0;
        for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
            size_t n = strlen(map[i].u);
            if (n > best && strncmp(s, map[i].u, n) == 0) {
                best = n;
                bi = i;
            }
        }
        if (best) {
            for (const char *a = map[bi].a; *a && o + 1 < len; a++)
                out[o++] = *a;
            s += best;
        } else if ((unsigned char)*s < 0x80) {
            out[o++] = *s++;
        } else {
            /* Unknown character: one '?' for the whole sequence. */
            s++;
            while ((*s & 0xc0) == 0x80)
                s++;
            out[o++] = '?';
        }
    }
    if (len)
        out[o] = '\0';
}
