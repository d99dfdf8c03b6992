/*
 * The settings form (tui_setform.h). The method cycles through the stepper registry; the
 * numbers are line editors opened selected. Enter reads them with the command line's option
 * ranges (cli_run_specs: --tol, --dt, --transient, --periods), so a value the command line
 * refuses is refused here with the same sentence.
 */
#include "tui_setform.h"
#include "cli.h"
#include "parse.h"

#include <stdio.h>
#include <string.h>

static const opt_spec *spec_of(const char *name)
{
    for (const opt_spec *s = cli_run_specs; s->name; s++)
        if (strcmp(s->name, name) == 0)
            return s;
    return NULL;
}

void tui_setform_open(tui_setform *f, const tui_settings *s)
{
    memset(f, 0, sizeof *f);
    f->open = 1;
    for (size_t i = 0; i < stepper_count(); i++)
        if (stepper_at(i) == s->method)
            f->method = (int)i;
    char b[64];
    snprintf(b, sizeof b, "%.6g", s->tol);
    tui_line_set(&f->tol, b, 1);
    if (s->dt > 0)
        snprintf(b, sizeof b, "%.6g", s->dt);
    else
        snprintf(b, sizeof b, "T/1000");
    tui_line_set(&f->dt, b, 1);
    if (s->transient >= 0)
        snprintf(b, sizeof b, "%d", s->transient);
    else
        snprintf(b, sizeof b, "auto");
    tui_line_set(&f->transient, b, 1);
    snprintf(b, sizeof b, "%d", s->periods);
    tui_line_set(&f->periods, b, 1);
}

const tui_line *tui_setform_line(const tui_setform *f, int k)
{
    return k == TS_TOL         ? &f->tol
           : k == TS_DT        ? &f->dt
           : k == TS_TRANSIENT ? &f->transient
           : k == TS_PERIODS   ? &f->periods
                               : NULL;
}

/* Field k's number with the option's range and sentence; 0, or -1 (msg set, field chosen). */
static int read_field(tui_setform *f, int k, const char *opt, double *d, int *i, char *msg,
                      size_t len)
{
    char t[TUI_LINELEN], label[32];
    tui_line_trimmed(tui_setform_line(f, k), t, sizeof t);
    const opt_spec *s = spec_of(opt);
    snprintf(label, sizeof label, "--%s", opt);
    int st = d ? parse_double_in(label, t, s->lo, s->lo_open, s->hi, d, msg, len)
               : parse_int_in(label, t, (long)s->lo, (long)s->hi, i, msg, len);
    if (st != PARSE_OK) {
        f->field = k;
        return -1;
    }
    return 0;
}

static int check(tui_setform *f, tui_settings *out, char *msg, size_t len)
{
    tui_settings s;
    memset(&s, 0, sizeof s);
    s.method = stepper_at((size_t)f->method);
    char t[TUI_LINELEN];
    if (s.method->adaptive && read_field(f, TS_TOL, "tol", &s.tol, NULL, msg, len))
        return -1;
    if (!s.method->adaptive && read_field(f, TS_TOL, "tol", &s.tol, NULL, msg, len))
        s.tol = 0; /* not used by a fixed step */
    tui_line_trimmed(&f->dt, t, sizeof t);
    if (!s.method->adaptive && strcmp(t, "T/1000") != 0 &&
        read_field(f, TS_DT, "dt", &s.dt, NULL, msg, len))
        return -1;
    tui_line_trimmed(&f->transient, t, sizeof t);
    s.transient = -1;
    if (strcmp(t, "auto") != 0 &&
        read_field(f, TS_TRANSIENT, "transient", NULL, &s.transient, msg, len))
        return -1;
    if (read_field(f, TS_PERIODS, "periods", NULL, &s.periods, msg, len))
        return -1;
    *out = s;
    return 1;
}

static int number_char(int ch)
{
    return (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' || ch == 'e' ||
           ch == 'E' || ch == ' ' || (ch >= 'a' && ch <= 'z') || ch == '/' || ch == 'T';
}

static int check_of(void *form, void *out, char *msg, size_t len)
{
    return check(form, out, msg, len);
}

static tui_line *line_at(void *form, int field)
{
    return (tui_line *)tui_setform_line(form, field);
}

int tui_setform_key(tui_setform *f, int key, const tui_form_keys *k, tui_settings *out, char *msg,
                    size_t len)
{
    int r =
        tui_form_common(&f->open, &f->field, TS_COUNT, key, k, check_of, line_at, f, out, msg, len);
    if (r != -3)
        return r;
    int lr = key == k->line.left ? -1 : key == k->line.right ? 1 : 0;
    if (f->field == TS_METHOD && (lr || key == ' ')) {
        int n = (int)stepper_count();
        f->method = (f->method + (lr ? lr : 1) + n) % n;
        return 0;
    }
    tui_line *l = (tui_line *)tui_setform_line(f, f->field);
    if (l)
        tui_line_key(l, key, &k->line, number_char);
    return 0;
}
