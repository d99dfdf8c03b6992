/*
 * The JSON writer of the commands' --json (json.h). It keeps only a stack of the open
 * containers (their kind, layout and member count) and writes every value at once: the comma,
 * newline and indentation before a member come from its container, so a caller never writes
 * punctuation. Misuse (a key in an array, none in an object, an end too many) is recorded and
 * reported by json_finish; the output stays well-formed as far as it goes.
 *
 * Written here rather than taken from Debian's jansson or json-c: both build the whole
 * document as a tree before writing it (a continuation or a sweep of many points held twice),
 * neither writes a non-finite number as null (jansson's json_real refuses NaN and infinities,
 * json-c writes NaN, which is not JSON), jansson writes every real with a fraction ("1.0"
 * where %.17g writes "1"), and neither lets a container choose one line or one member per
 * line; the program never reads JSON, which is most of what they offer.
 */
#include "json.h"

#include <math.h>

void json_begin(json_writer *w, FILE *f)
{
    w->f = f;
    w->depth = 0;
    w->values = 0;
    w->misuse = 0;
}

static void indent(json_writer *w)
{
    fputc('\n', w->f);
    for (int k = 0; k < w->depth; k++)
        fputs("  ", w->f);
}

int json_utf8_length(const unsigned char *s)
{
    static const unsigned min[5] = {0, 0, 0x80, 0x800, 0x10000};
    int n = s[0] < 0x80             ? 1
            : (s[0] & 0xE0) == 0xC0 ? 2
            : (s[0] & 0xF0) == 0xE0 ? 3
            : (s[0] & 0xF8) == 0xF0 ? 4
                                    : 0;
    if (n <= 1)
        return n;
    unsigned cp = s[0] & (0x7F >> n);
    for (int k = 1; k < n; k++) {
        if ((s[k] & 0xC0) != 0x80) /* the terminating NUL stops here too */
            return 0;
        cp = cp << 6 | (s[k] & 0x3F);
    }
    if (cp < min[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

static void write_string(FILE *f, const char *text)
{
    const unsigned char *s = (const unsigned char *)text;
    fputc('"', f);
    while (*s) {
        int n = json_utf8_length(s);
        if (n == 0) {
            fputs("\\ufffd", f);
            s++;
        } else if (*s == '"' || *s == '\\') {
            fprintf(f, "\\%c", *s++);
        } else if (*s < 0x20) {
            fprintf(f, "\\u%04x", *s++);
        } else {
            fwrite(s, 1, (size_t)n, f);
            s += n;
        }
    }
    fputc('"', f);
}

/* Before a member: its separator, line and key, checked against its container. */
static void member(json_writer *w, const char *key)
{
    if (w->depth == 0) {
        if (key || w->values++)
            w->misuse = 1;
        return;
    }
    int d = w->depth - 1;
    if (!w->object[d] != !key)
        w->misuse = 1;
    if (w->n[d]++)
        fputc(',', w->f);
    if (w->lines[d])
        indent(w);
    else if (w->n[d] > 1)
        fputc(' ', w->f);
    if (key) {
        write_string(w->f, key);
        fputs(": ", w->f);
    }
}

static void begin_container(json_writer *w, const char *key, int layout, int object)
{
    member(w, key);
    if (w->depth == JSON_MAX_DEPTH) {
        w->misuse = 1;
        fputs(object ? "{}" : "[]", w->f);
        return;
    }
    fputc(object ? '{' : '[', w->f);
    int inside_inline = w->depth > 0 && !w->lines[w->depth - 1];
    w->lines[w->depth] = layout == JSON_LINES && !inside_inline;
    w->object[w->depth] = (unsigned char)object;
    w->n[w->depth] = 0;
    w->depth++;
}

void json_object(json_writer *w, const char *key, int layout)
{
    begin_container(w, key, layout, 1);
}

void json_array(json_writer *w, const char *key, int layout)
{
    begin_container(w, key, layout, 0);
}

void json_end(json_writer *w)
{
    if (w->depth == 0) {
        w->misuse = 1;
        return;
    }
    w->depth--;
    if (w->lines[w->depth] && w->n[w->depth])
        indent(w);
    fputc(w->object[w->depth] ? '}' : ']', w->f);
}

int json_finish(json_writer *w)
{
    if (w->depth != 0 || w->values != 1)
        w->misuse = 1;
    while (w->depth > 0)
        json_end(w);
    fputc('\n', w->f);
    return w->misuse || ferror(w->f) ? -1 : 0;
}

void json_str(json_writer *w, const char *key, const char *s)
{
    member(w, key);
    if (s)
        write_string(w->f, s);
    else
        fputs("null", w->f);
}

void json_num(json_writer *w, const char *key, double v)
{
    member(w, key);
    if (isfinite(v))
        fprintf(w->f, "%.17g", v);
    else
        fputs("null", w->f);
}

void json_int(json_writer *w, const char *key, long long v)
{
    member(w, key);
    fprintf(w->f, "%lld", v);
}

void json_bool(json_writer *w, const char *key, int v)
{
    member(w, key);
    fputs(v ? "true" : "false", w->f);
}

void json_null(json_writer *w, const char *key)
{
    member(w, key);
    fputs("null", w->f);
}

void json_nums(json_writer *w, const char *key, const double *v, size_t n)
{
    json_array(w, key, JSON_INLINE);
    for (size_t k = 0; k < n; k++)
        json_num(w, NULL, v[k]);
    json_end(w);
}

void json_params(json_writer *w, const char *key, const capsule_params *p)
{
    json_object(w, key, JSON_INLINE);
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        if (e->kind == PK_CHOICE) {
            char buf[32];
            params_format(p, (int)k, buf, sizeof buf);
            json_str(w, e->name, buf);
        } else {
            json_num(w, e->name, params_get(p, (int)k));
        }
    }
    json_num(w, "omega_n", params_omega_n(p));
    json_num(w, "period_tau", params_period(p));
    json_end(w);
}
