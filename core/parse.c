/*
 * Text to numbers and choices (parse.h). The number readers wrap strtod and strtol and insist
 * on the whole text; the checked forms add the range and the one-sentence message every
 * reader of typed values uses, so the command line and the preset files word their errors
 * alike. Choices are "a|b|c" strings, as in the parameter table.
 */
#include "parse.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int parse_number(const char *text, double *v)
{
    char *end = NULL;
    errno = 0;
    double x = strtod(text, &end);
    if (end == text || *end != '\0')
        return PARSE_ESYNTAX;
    if (!isfinite(x))
        return PARSE_ENONFINITE;
    /* a number written non-zero that would be read as 0 or a subnormal (losing digits) */
    if (errno == ERANGE && fabs(x) < DBL_MIN)
        return PARSE_EUNDERFLOW;
    *v = x;
    return PARSE_OK;
}

int parse_whole(const char *text, long *v)
{
    char *end = NULL;
    errno = 0;
    long x = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno)
        return PARSE_ESYNTAX;
    *v = x;
    return PARSE_OK;
}

int parse_double_in(const char *label, const char *text, double lo, int lo_open, double hi,
                    double *v, char *err, size_t errlen)
{
    double x;
    int st = parse_number(text, &x);
    char qb[64];
    text = parse_quote(text, qb, sizeof qb);
    if (st == PARSE_ESYNTAX) {
        snprintf(err, errlen, "%s: '%s' is not a number", label, text);
        return st;
    }
    if (st == PARSE_ENONFINITE) {
        snprintf(err, errlen, "%s: '%s' is not a finite number", label, text);
        return st;
    }
    if (st == PARSE_EUNDERFLOW) {
        snprintf(err, errlen, "%s: '%s' is too small to hold (%s)", label, text, PARSE_TINY);
        return st;
    }
    int below = lo_open ? !(x > lo) : !(x >= lo);
    if (below || !(x <= hi)) {
        if (isinf(hi))
            snprintf(err, errlen, "%s: %s is out of range (must be %s %g)", label, text,
                     lo_open ? ">" : ">=", lo);
        else if (lo_open)
            snprintf(err, errlen, "%s: %s is out of range (must be > %g and <= %g)", label, text,
                     lo, hi);
        else
            snprintf(err, errlen, "%s: %s is out of range (must be in [%g, %g])", label, text, lo,
                     hi);
        return PARSE_ERANGE;
    }
    *v = x;
    return PARSE_OK;
}

int parse_int_in(const char *label, const char *text, long lo, long hi, int *v, char *err,
                 size_t errlen)
{
    long x;
    char qb[64];
    if (parse_whole(text, &x) != PARSE_OK) {
        text = parse_quote(text, qb, sizeof qb);
        snprintf(err, errlen, "%s: '%s' is not a whole number", label, text);
        return PARSE_ESYNTAX;
    }
    if (x < lo || x > hi) {
        snprintf(err, errlen, "%s: %ld is out of range (must be %ld to %ld)", label, x, lo, hi);
        return PARSE_ERANGE;
    }
    *v = (int)x;
    return PARSE_OK;
}

/* Choice k of choices: its start and length; 0 when there is no choice k. */
static int choice_at(const char *choices, int k, const char **s, size_t *n)
{
    const char *p = choices;
    for (int i = 0; p; i++) {
        const char *bar = strchr(p, '|');
        if (i == k) {
            *s = p;
            *n = bar ? (size_t)(bar - p) : strlen(p);
            return 1;
        }
        p = bar ? bar + 1 : NULL;
    }
    return 0;
}

int parse_choice(const char *choices, const char *text)
{
    size_t len = strlen(text), n;
    const char *s;
    for (int k = 0; choice_at(choices, k, &s, &n); k++)
        if (n == len && strncmp(s, text, n) == 0)
            return k;
    return -1;
}

int parse_choice_count(const char *choices)
{
    int k = 0;
    const char *s;
    size_t n;
    while (choice_at(choices, k, &s, &n))
        k++;
    return k;
}

void parse_choice_name(const char *choices, int k, char *buf, size_t len)
{
    const char *s;
    size_t n;
    if (!choice_at(choices, k, &s, &n)) {
        s = "";
        n = 0;
    }
    snprintf(buf, len, "%.*s", (int)n, s);
}

void parse_choice_list(const char *choices, char *buf, size_t len)
{
    int count = parse_choice_count(choices);
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; k < count && used < len; k++) {
        const char *s = "";
        size_t n = 0;
        choice_at(choices, k, &s, &n);
        const char *sep = k == 0 ? "" : k == count - 1 ? " or " : ", ";
        int w = snprintf(buf + used, len - used, "%s%.*s", sep, (int)n, s);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

const char *parse_quote(const char *text, char *buf, size_t len)
{
    size_t n = strlen(text);
    if (n <= 80 || len < 64)
        return text;
    snprintf(buf, len, "%.48s...%s", text, text + n - 8);
    return buf;
}

void parse_shorten(char *msg)
{
    char *w = msg;
    const char *r = msg;
    while (*r) {
        size_t n = strcspn(r, " \t\n");
        if (n > 80) {
            size_t head = 48, tail = 8;
            /* do not cut a UTF-8 character in two (at most 3 bytes back: not invalid text,
             * which may have any number of continuation bytes, so the result stays shorter) */
            while (head > 45 && ((unsigned char)r[head] & 0xC0) == 0x80)
                head--;
            while (tail < 11 && ((unsigned char)r[n - tail] & 0xC0) == 0x80)
                tail++;
            memmove(w, r, head);
            memcpy(w + head, "...", 3);
            memmove(w + head + 3, r + n - tail, tail);
            w += head + 3 + tail;
        } else {
            memmove(w, r, n);
            w += n;
        }
        r += n;
        size_t sp = strspn(r, " \t\n");
        memmove(w, r, sp);
        w += sp;
        r += sp;
    }
    *w = '\0';
}
