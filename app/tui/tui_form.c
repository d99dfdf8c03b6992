/*
 * The sweep set-up form (tui_form.h). Choice fields cycle; number fields are line editors
 * (tui_edit.h) opened with their text selected, so typing replaces a value. Changing the
 * parameter takes that parameter's defaults for the range and steps. Enter reads the
 * numbers (blanks around them ignored) and checks them against the parameter's range. The
 * curves' form (V) is the same form cut after `to`: the second parameter and its range.
 */
#include "tui_form.h"
#include "params.h"
#include "status.h"
#include "sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void fill_text(tui_form *f, const tui_sweep_req *r)
{
    char b[64];
    snprintf(b, sizeof b, "%.6g", r->from);
    tui_line_set(&f->from, b, 1);
    snprintf(b, sizeof b, "%.6g", r->to);
    tui_line_set(&f->to, b, 1);
    snprintf(b, sizeof b, "%d", r->steps);
    tui_line_set(&f->steps, b, 1);
}

void tui_form_open(tui_form *f, const tui_sweep_req *r)
{
    f->open = 1;
    f->field = TF_PARAM;
    f->param = r->param;
    f->direction = r->direction;
    f->ic = r->ic;
    f->curves = 0;
    fill_text(f, r);
}

void tui_form_open_curves(tui_form *f, const tui_sweep_req *r)
{
    tui_form_open(f, r);
    f->curves = 1;
}

/* The fields the form shows. */
static int field_count(const tui_form *f)
{
    return f->curves ? TF_STEPS : TF_COUNT;
}

static tui_line *line_of(tui_form *f)
{
    return f->field == TF_FROM    ? &f->from
           : f->field == TF_TO    ? &f->to
           : f->field == TF_STEPS ? &f->steps
                                  : NULL;
}

/* The next numeric (not choice) parameter after `from` in direction dir; a model parameter
 * (not an initial value) for the curves. */
static int next_param(int from, int dir, int curves)
{
    int n = (int)params_count();
    for (int k = 1; k <= n; k++) {
        int i = ((from + dir * k) % n + n) % n, kind = params_info((size_t)i)->kind;
        if (kind != PK_CHOICE && !(curves && kind == PK_INITIAL))
            return i;
    }
    return from;
}

static int number_char(int ch)
{
    return (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' || ch == 'e' ||
           ch == 'E' || ch == ' ';
}

/* Read a number field: 0, or -1 when it is not one. */
static int read_number(const tui_line *l, double *v)
{
    char t[TUI_LINELEN], *end;
    tui_line_trimmed(l, t, sizeof t);
    *v = strtod(t, &end);
    return t[0] && !*end && isfinite(*v) ? 0 : -1;
}

static int check(tui_form *f, tui_sweep_req *out, char *msg, size_t len)
{
    const param_info *e = params_info((size_t)f->param);
    const char *what = f->curves ? "curves" : "sweep";
    double from, to, steps = 2;
    if (read_number(&f->from, &from) != 0) {
        f->field = TF_FROM;
        snprintf(msg, len, "%s: 'from' is not a number", what);
        return -1;
    }
    if (read_number(&f->to, &to) != 0) {
        f->field = TF_TO;
        snprintf(msg, len, "%s: 'to' is not a number", what);
        return -1;
    }
    if (!f->curves && (read_number(&f->steps, &steps) != 0 || steps != floor(steps) || steps < 2 ||
                       steps > TUI_FORM_MAXSTEPS)) {
        f->field = TF_STEPS;
        snprintf(msg, len, "sweep: steps must be a whole number from 2 to %d", TUI_FORM_MAXSTEPS);
        return -1;
    }
    if (!(to > from)) {
        f->field = TF_TO;
        snprintf(msg, len, "%s: 'to' must be above 'from'%s", what,
                 f->curves ? "" : " (the direction says which way)");
        return -1;
    }
    capsule_params q;
    params_default(&q);
    double ends[2] = {from, to};
    for (int k = 0; k < 2; k++)
        if (params_set(&q, f->param, ends[k]) != CAP_OK) {
            f->field = k ? TF_TO : TF_FROM;
            snprintf(msg, len, "%s: %s cannot be %g (out of its range)", what, e->name, ends[k]);
            return -1;
        }
    out->param = f->param;
    out->from = from;
    out->to = to;
    out->steps = (int)steps;
    out->direction = f->direction;
    out->ic = f->ic;
    return 1;
}

int tui_form_common(int *open, int *field, int count, int key, const tui_form_keys *k,
                    tui_form_check check, tui_line *(*line)(void *form, int field), void *form,
                    void *out, char *msg, size_t len)
{
    if (key == k->esc) {
        *open = 0;
        return 2;
    }
    if (key == k->enter) {
        int r = check(form, out, msg, len);
        if (r == 1)
            *open = 0;
        return r;
    }
    if (key == k->up || key == k->down || key == '\t') {
        *field = (*field + (key == k->up ? -1 : 1) + count) % count;
        tui_line *l = line(form, *field);
        if (l) {
            l->selected = l->len > 0;
            l->cur = l->len;
        }
        return 0;
    }
    return -3;
}

static int check_of(void *form, void *out, char *msg, size_t len)
{
    return check(form, out, msg, len);
}

static tui_line *line_at(void *form, int field)
{
    tui_form *f = form;
    (void)field;
    return line_of(f);
}

int tui_form_key(tui_form *f, int key, const tui_form_keys *k, tui_sweep_req *out, char *msg,
                 size_t len)
{
    int r = tui_form_common(&f->open, &f->field, field_count(f), key, k, check_of, line_at, f, out,
                            msg, len);
    if (r != -3)
        return r;
    int lr = key == k->line.left ? -1 : key == k->line.right ? 1 : 0;
    if (f->field == TF_PARAM && lr) {
        f->param = next_param(f->param, lr, f->curves);
        if (f->defaults) {
            tui_sweep_req r = {f->param, 0, 1, 2, f->direction, f->ic};
            f->defaults(f->user, f->param, &r);
            fill_text(f, &r);
        }
        return 0;
    }
    if (f->field == TF_DIR && (lr || key == ' ')) {
        static const int order[3] = {SWEEP_UP, SWEEP_DOWN, SWEEP_BOTH};
        int j = f->direction == SWEEP_DOWN ? 1 : f->direction == SWEEP_BOTH ? 2 : 0;
        f->direction = order[(j + (lr ? lr : 1) + 3) % 3];
        return 0;
    }
    if (f->field == TF_IC && (lr || key == ' ')) {
        f->ic = f->ic == SWEEP_FOLLOW ? SWEEP_FRESH : SWEEP_FOLLOW;
        return 0;
    }
    tui_line *l = line_of(f);
    if (l)
        tui_line_key(l, key, &k->line, number_char);
    return 0;
}
