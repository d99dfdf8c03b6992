/*
 * Presets: load, save, find and list the INI files of app/preset.h.
 *
 * Loading reads the whole file, then hands it to libinih through a line reader of our own
 * (ini_parse_stream). The reader counts lines and keeps the raw text, so every error, whether
 * inih's (a line without '=') or ours (unknown key, bad number, ...), names the file, the line
 * and the offending text. The reader also checks section headers (unknown or repeated
 * sections), indented lines (inih would take them as continuations: only `description` may
 * continue) and over-long lines, and stops the parse at the first error.
 *
 * Parameters: primary fields (rho, nu_p, ..., the initial state, the choices) are set directly
 * in file order, so a saved preset (every primary field with up to 17 digits, the fewest that
 * read back to the same double) loads back bit for bit.
 * Derived keys (nu, mu, k, c, A, Omega) are applied after the section through params_set, so
 * the dimensional ones use the file's M, m, l, g whatever the order. lambda, M and m: any
 * two determine the third; all three must agree to 1e-12. Two keys that set the same field
 * (rho and k, nu and nu_p, ...) are an error, like a key given twice.
 */
#include "preset.h"
#include "fileio.h"
#include "status.h"
#include "stepper.h"

#include <ini.h>

#include <ctype.h>
#include <stdarg.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PRESET_DIR
#define PRESET_DIR "/usr/local/share/capsule/presets"
#endif

enum { SEC_NONE, SEC_PRESET, SEC_MODEL, SEC_INITIAL, SEC_SOLVER, SEC_RUN, SEC_SWEEP, SEC_TIMELINE };
static const char *const section_names[] = {"",       "preset", "model", "initial",
                                            "solver", "run",    "sweep", "timeline"};
#define NSECTIONS ((int)(sizeof section_names / sizeof section_names[0]))

/* Fields a parameter key writes, for telling rho from k etc. apart (conflict detection). */
enum {
    F_RHO = 1 << 0,
    F_NUP = 1 << 1,
    F_NUM = 1 << 2,
    F_H = 1 << 3,
    F_OMEGA = 1 << 4,
    F_MUP = 1 << 5,
    F_MUM = 1 << 6,
};
#define NFIELDS 7

#define MAX_KEYS     128
#define MAX_DEFERRED 16

typedef struct deferred {
    int param;
    double value;
} deferred;

typedef struct parse_ctx {
    const char *file;
    const char *buf;
    size_t len, pos;
    int line;       /* number of the line last handed to inih (1-based) */
    char raw[1024]; /* that line, trimmed, for messages */
    int indented;   /* it starts with white space (inih takes it as a continuation) */
    int section;    /* SEC_* of the current section */
    int section_line[NSECTIONS];
    char last_key[64]; /* last key in the current section (for continuations) */
    preset *ps;
    char *err;
    size_t errlen;
    int failed, err_line;
    /* keys seen: "section.key" and their line */
    char keys[MAX_KEYS][48];
    int key_line[MAX_KEYS];
    int nkeys;
    /* which key set which field */
    const char *field_key[NFIELDS];
    int field_line[NFIELDS];
    deferred def[MAX_DEFERRED];
    int ndef;
    int line_M, line_m, line_lambda;
    int have_param, have_from, have_to, have_steps;
    int desc_cont; /* description continuation lines so far */
} parse_ctx;

static void fail(parse_ctx *c, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void fail(parse_ctx *c, int line, const char *fmt, ...)
{
    if (c->failed)
        return;
    c->failed = 1;
    c->err_line = line;
    char msg[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line > 0)
        snprintf(c->err, c->errlen, "%s:%d: %s", c->file, line, msg);
    else
        snprintf(c->err, c->errlen, "%s: %s", c->file, msg);
}

static void copy_str(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src);
}

static const char *trim_left(const char *s)
{
    while (*s && isspace((unsigned char)*s))
        s++;
    return s;
}

/* The ini_reader: hands inih one line at a time, checking what inih cannot report well. */
static char *reader(char *str, int num, void *stream)
{
    parse_ctx *c = stream;
    if (c->failed || c->pos >= c->len || num < 2)
        return NULL;
    const char *s = c->buf + c->pos;
    const char *nl = memchr(s, '\n', c->len - c->pos);
    size_t n = nl ? (size_t)(nl - s) + 1 : c->len - c->pos;
    c->pos += n;
    c->line++;
    /* the raw line, without the newline, trimmed, for messages */
    size_t rn = n;
    while (rn > 0 && (s[rn - 1] == '\n' || s[rn - 1] == '\r'))
        rn--;
    const char *b = s;
    if (c->line == 1 && rn >= 3 && (unsigned char)b[0] == 0xEF && (unsigned char)b[1] == 0xBB &&
        (unsigned char)b[2] == 0xBF) {
        b += 3;
        rn -= 3;
    }
    c->indented = rn > 0 && isspace((unsigned char)b[0]);
    const char *t = b;
    while (t < b + rn && isspace((unsigned char)*t))
        t++;
    size_t tn = rn - (size_t)(t - b);
    while (tn > 0 && isspace((unsigned char)t[tn - 1]))
        tn--;
    snprintf(c->raw, sizeof c->raw, "%.*s", (int)(tn > 200 ? 200 : tn), t);
    if (memchr(s, '\0', n)) {
        fail(c, c->line, "the line contains a NUL byte (is this a text file?)");
        return NULL;
    }
    if (n > (size_t)num - 1) {
        fail(c, c->line,
             "line longer than %d characters (split a description over indented "
             "continuation lines): '%.40s...'",
             num - 2, c->raw);
        return NULL;
    }
    int blank = tn == 0 || t[0] == '#' || t[0] == ';';
    if (!blank && c->indented) {
        if (!(c->section == SEC_PRESET && strcmp(c->last_key, "description") == 0)) {
            fail(c, c->line,
                 "indented line (only a description may continue on indented lines): '%s'", c->raw);
            return NULL;
        }
    } else if (!blank && t[0] == '[') {
        const char *close = memchr(t, ']', tn);
        if (close) {
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(close - t - 1), t + 1);
            int k;
            for (k = 1; k < NSECTIONS; k++)
                if (strcmp(name, section_names[k]) == 0)
                    break;
            if (k == NSECTIONS) {
                fail(c, c->line,
                     "unknown section (known: [preset], [model], [initial], [solver], [run], "
                     "[sweep], [timeline]): '%s'",
                     c->raw);
                return NULL;
            }
            if (c->section_line[k]) {
                fail(c, c->line, "section [%s] repeated (first at line %d): '%s'", name,
                     c->section_line[k], c->raw);
                return NULL;
            }
            c->section = k;
            c->section_line[k] = c->line;
            c->last_key[0] = '\0';
        }
    }
    memcpy(str, s, n);
    str[n] = '\0';
    return str;
}

/* Record key in the current section; fail if it was already given. */
static int note_key(parse_ctx *c, const char *name)
{
    char full[48];
    snprintf(full, sizeof full, "%s.%s", section_names[c->section], name);
    for (int i = 0; i < c->nkeys; i++)
        if (strcmp(c->keys[i], full) == 0) {
            fail(c, c->line, "duplicate key '%s' in [%s] (first at line %d): '%s'", name,
                 section_names[c->section], c->key_line[i], c->raw);
            return -1;
        }
    if (c->nkeys == MAX_KEYS) {
        fail(c, c->line, "too many keys: '%s'", c->raw);
        return -1;
    }
    copy_str(c->keys[c->nkeys], sizeof c->keys[0], full);
    c->key_line[c->nkeys++] = c->line;
    return 0;
}

static unsigned field_mask(const char *name)
{
    static const struct {
        const char *name;
        unsigned mask;
    } m[] = {{"rho", F_RHO},
             {"k", F_RHO},
             {"nu", F_NUP | F_NUM},
             {"c", F_NUP | F_NUM},
             {"nu_p", F_NUP},
             {"nu_m", F_NUM},
             {"h", F_H},
             {"A", F_H},
             {"omega", F_OMEGA},
             {"Omega", F_OMEGA},
             {"mu", F_MUP | F_MUM},
             {"mu_p", F_MUP},
             {"mu_m", F_MUM}};
    for (size_t i = 0; i < sizeof m / sizeof m[0]; i++)
        if (strcmp(m[i].name, name) == 0)
            return m[i].mask;
    return 0;
}

static int is_derived(const char *name)
{
    static const char *const d[] = {"nu", "mu", "k", "c", "A", "Omega"};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (strcmp(d[i], name) == 0)
            return 1;
    return 0;
}

/* Parse a parameter value through the table (number, range, choice); fail with the text. */
static int param_value(parse_ctx *c, int i, const char *value, double *v)
{
    const param_info *e = params_info((size_t)i);
    capsule_params scratch;
    params_default(&scratch);
    char msg[300];
    if (params_set_text(&scratch, e->name, value, msg, sizeof msg) != CAP_OK) {
        fail(c, c->line, "%s: '%s'", msg, c->raw);
        return -1;
    }
    if (e->kind == PK_CHOICE)
        *v = params_get(&scratch, i);
    else
        *v = strtod(value, NULL);
    return 0;
}

static int model_key(parse_ctx *c, const char *name, const char *value)
{
    int i = params_find(name);
    const param_info *e = i >= 0 ? params_info((size_t)i) : NULL;
    int want_initial = c->section == SEC_INITIAL;
    if (!e || (e->kind == PK_INITIAL) != want_initial) {
        if (e && e->kind == PK_INITIAL)
            fail(c, c->line, "'%s' is an initial-state key: it belongs in [initial]: '%s'", name,
                 c->raw);
        else if (e)
            fail(c, c->line, "'%s' is a model parameter: it belongs in [model]: '%s'", name,
                 c->raw);
        else
            fail(c, c->line, "unknown key '%s' in [%s] (see capsule run --help): '%s'", name,
                 section_names[c->section], c->raw);
        return -1;
    }
    if (note_key(c, name))
        return -1;
    double v;
    if (param_value(c, i, value, &v))
        return -1;
    unsigned mask = field_mask(name);
    for (int f = 0; f < NFIELDS; f++) {
        if (!(mask & (1u << f)))
            continue;
        if (c->field_key[f]) {
            fail(c, c->line, "'%s' sets the same parameter as '%s' (line %d): give one: '%s'", name,
                 c->field_key[f], c->field_line[f], c->raw);
            return -1;
        }
        c->field_key[f] = e->name;
        c->field_line[f] = c->line;
    }
    capsule_params *p = &c->ps->p;
    if (is_derived(name)) {
        c->def[c->ndef].param = i;
        c->def[c->ndef++].value = v;
    } else if (strcmp(name, "M") == 0) {
        p->M = v;
        c->line_M = c->line;
    } else if (strcmp(name, "m") == 0) {
        p->m = v;
        c->line_m = c->line;
    } else if (strcmp(name, "lambda") == 0) {
        p->lambda = v;
        c->line_lambda = c->line;
    } else if (params_set(p, i, v) != CAP_OK) { /* a primary field: stored as given */
        fail(c, c->line, "cannot set '%s': '%s'", name, c->raw);
        return -1;
    }
    return 0;
}

static int str_key(parse_ctx *c, char *dst, size_t n, const char *value)
{
    if (strlen(value) >= n) {
        fail(c, c->line, "text longer than %zu characters: '%s'", n - 1, c->raw);
        return -1;
    }
    copy_str(dst, n, value);
    return 0;
}

static int num_key(parse_ctx *c, const char *name, const char *value, double lo, double hi,
                   double *v)
{
    char *end = NULL;
    double x = strtod(value, &end);
    if (end == value || *end != '\0' || !isfinite(x)) {
        fail(c, c->line, "%s: '%s' is not a number: '%s'", name, value, c->raw);
        return -1;
    }
    if (!(x >= lo && x <= hi)) {
        fail(c, c->line, "%s: %s is out of range (must be in [%g, %g]): '%s'", name, value, lo, hi,
             c->raw);
        return -1;
    }
    *v = x;
    return 0;
}

/* "theta theta' X X'": the state a recorded run reached at tau_end. */
static int state_key(parse_ctx *c, const char *name, const char *value, preset *ps)
{
    const char *q = value;
    for (int k = 0; k < 4; k++) {
        char *end = NULL;
        double x = strtod(q, &end);
        if (end == q || !isfinite(x) || (k < 3 && *end != ' ' && *end != '\t')) {
            fail(c, c->line, "%s: '%s' is not four numbers (theta theta' X X'): '%s'", name, value,
                 c->raw);
            return -1;
        }
        ps->final_state[k] = x;
        q = end;
    }
    while (*q == ' ' || *q == '\t')
        q++;
    if (*q != '\0') {
        fail(c, c->line, "%s: '%s' is not four numbers (theta theta' X X'): '%s'", name, value,
             c->raw);
        return -1;
    }
    ps->has_final_state = 1;
    return 0;
}

static int int_key(parse_ctx *c, const char *name, const char *value, long lo, long hi, int *v)
{
    char *end = NULL;
    errno = 0;
    long x = strtol(value, &end, 10);
    if (end == value || *end != '\0' || errno) {
        fail(c, c->line, "%s: '%s' is not a whole number: '%s'", name, value, c->raw);
        return -1;
    }
    if (x < lo || x > hi) {
        fail(c, c->line, "%s: %ld is out of range (must be %ld to %ld): '%s'", name, x, lo, hi,
             c->raw);
        return -1;
    }
    *v = (int)x;
    return 0;
}

static int unknown(parse_ctx *c, const char *name, const char *known)
{
    fail(c, c->line, "unknown key '%s' in [%s] (known: %s): '%s'", name, section_names[c->section],
         known, c->raw);
    return -1;
}

static int timeline_key(parse_ctx *c, const char *name, const char *value)
{
    if (strcmp(name, "change") != 0)
        return unknown(c, name, "change = TAU NAME VALUE");
    char tau_s[64], pname[64], vtext[128], extra[8];
    int n = sscanf(value, "%63s %63s %127s %7s", tau_s, pname, vtext, extra);
    if (n != 3) {
        fail(c, c->line, "a change is 'change = TAU NAME VALUE': '%s'", c->raw);
        return -1;
    }
    char *end = NULL;
    double tau = strtod(tau_s, &end);
    if (end == tau_s || *end != '\0' || !isfinite(tau) || tau < 0) {
        fail(c, c->line, "change: tau '%s' is not a number >= 0: '%s'", tau_s, c->raw);
        return -1;
    }
    int i = params_find(pname);
    if (i < 0) {
        fail(c, c->line, "change: unknown parameter '%s': '%s'", pname, c->raw);
        return -1;
    }
    if (params_info((size_t)i)->kind == PK_INITIAL) {
        fail(c, c->line, "change: '%s' is an initial-state value and cannot change in a run: '%s'",
             pname, c->raw);
        return -1;
    }
    double v;
    if (param_value(c, i, vtext, &v))
        return -1;
    preset *ps = c->ps;
    if (ps->timeline.n > 0 && tau < ps->timeline.entries[ps->timeline.n - 1].tau) {
        fail(c, c->line, "timeline not sorted by tau: %s comes after %.17g: '%s'", tau_s,
             ps->timeline.entries[ps->timeline.n - 1].tau, c->raw);
        return -1;
    }
    if (timeline_add(&ps->timeline, tau, i, v) != 0) {
        fail(c, c->line, "out of memory: '%s'", c->raw);
        return -1;
    }
    return 0;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *c = user;
    (void)section; /* the reader tracks the section (and checks it) */
    preset *ps = c->ps;
    if (c->failed)
        return 0;
    if (c->indented) { /* a continuation line: the reader allows it for description only */
        char v[256];
        copy_str(v, sizeof v, value);
        for (char *q = v; *q; q++) /* inih leaves inline comments on continuations */
            if (*q == ';' && q > v && isspace((unsigned char)q[-1])) {
                *q = '\0';
                break;
            }
        for (size_t k = strlen(v); k > 0 && isspace((unsigned char)v[k - 1]); k--)
            v[k - 1] = '\0';
        value = v;
        size_t have = strlen(ps->description);
        if (have + 1 + strlen(value) >= sizeof ps->description) {
            fail(c, c->line, "description longer than %zu characters: '%s'",
                 sizeof ps->description - 1, c->raw);
            return 0;
        }
        if (have)
            strcat(ps->description, " ");
        strcat(ps->description, value);
        return 1;
    }
    if (c->section == SEC_NONE) {
        fail(c, c->line, "key outside any section (start with [preset] or [model]): '%s'", c->raw);
        return 0;
    }
    copy_str(c->last_key, sizeof c->last_key, name);
    if (c->section != SEC_TIMELINE && c->section != SEC_MODEL && c->section != SEC_INITIAL &&
        note_key(c, name))
        return 0;
    int r = 0;
    switch (c->section) {
    case SEC_PRESET:
        if (strcmp(name, "name") == 0)
            r = str_key(c, ps->name, sizeof ps->name, value);
        else if (strcmp(name, "description") == 0)
            r = str_key(c, ps->description, sizeof ps->description, value);
        else if (strcmp(name, "figures") == 0)
            r = str_key(c, ps->figures, sizeof ps->figures, value);
        else
            r = unknown(c, name, "name, description, figures");
        break;
    case SEC_MODEL:
    case SEC_INITIAL:
        r = model_key(c, name, value);
        break;
    case SEC_SOLVER:
        if (strcmp(name, "method") == 0) {
            if (!stepper_find(value)) {
                char list[128] = "";
                for (size_t k = 0; k < stepper_count(); k++) {
                    strcat(list, k ? ", " : "");
                    strcat(list, stepper_at(k)->name);
                }
                fail(c, c->line, "method: unknown method '%s' (known: %s): '%s'", value, list,
                     c->raw);
                r = -1;
            } else {
                r = str_key(c, ps->method, sizeof ps->method, value);
            }
        } else if (strcmp(name, "tol") == 0) {
            r = num_key(c, name, value, 1e-15, 1e-2, &ps->tol);
        } else if (strcmp(name, "dt") == 0) {
            r = num_key(c, name, value, 1e-9, 10, &ps->dt);
        } else {
            r = unknown(c, name, "method, tol, dt");
        }
        break;
    case SEC_RUN:
        if (strcmp(name, "transient") == 0)
            r = int_key(c, name, value, 0, 100000000, &ps->transient);
        else if (strcmp(name, "periods") == 0)
            r = int_key(c, name, value, 1, 100000000, &ps->periods);
        else if (strcmp(name, "tau_end") == 0)
            r = num_key(c, name, value, 0, 1e12, &ps->tau_end);
        else if (strcmp(name, "final_state") == 0)
            r = state_key(c, name, value, ps);
        else
            r = unknown(c, name, "transient, periods, tau_end, final_state");
        break;
    case SEC_SWEEP:
        ps->has_sweep = 1;
        if (strcmp(name, "param") == 0) {
            int k = params_find(value);
            if (k < 0 || params_info((size_t)k)->kind == PK_CHOICE) {
                fail(c, c->line, "param: '%s' is not a numeric parameter: '%s'", value, c->raw);
                r = -1;
            } else {
                r = str_key(c, ps->sweep_param, sizeof ps->sweep_param, value);
                c->have_param = 1;
            }
        } else if (strcmp(name, "from") == 0) {
            r = num_key(c, name, value, -HUGE_VAL, HUGE_VAL, &ps->sweep_from);
            c->have_from = 1;
        } else if (strcmp(name, "to") == 0) {
            r = num_key(c, name, value, -HUGE_VAL, HUGE_VAL, &ps->sweep_to);
            c->have_to = 1;
        } else if (strcmp(name, "steps") == 0) {
            r = int_key(c, name, value, 1, 1000000, &ps->sweep_steps);
            c->have_steps = 1;
        } else if (strcmp(name, "ic") == 0) {
            if (strcmp(value, "fresh") == 0)
                ps->sweep_ic = SWEEP_FRESH;
            else if (strcmp(value, "follow") == 0)
                ps->sweep_ic = SWEEP_FOLLOW;
            else {
                fail(c, c->line, "ic: '%s' is not fresh or follow: '%s'", value, c->raw);
                r = -1;
            }
        } else if (strcmp(name, "direction") == 0) {
            if (strcmp(value, "up") == 0)
                ps->sweep_direction = SWEEP_UP;
            else if (strcmp(value, "down") == 0)
                ps->sweep_direction = SWEEP_DOWN;
            else if (strcmp(value, "both") == 0)
                ps->sweep_direction = SWEEP_BOTH;
            else {
                fail(c, c->line, "direction: '%s' is not up, down or both: '%s'", value, c->raw);
                r = -1;
            }
        } else {
            r = unknown(c, name, "param, from, to, steps, ic, direction");
        }
        break;
    case SEC_TIMELINE:
        r = timeline_key(c, name, value);
        break;
    }
    return r == 0 && !c->failed;
}

/* The text of line n of buf (for inih's own syntax errors). */
static void line_text(const char *buf, size_t len, int n, char *out, size_t outlen)
{
    const char *s = buf, *end = buf + len;
    for (int i = 1; i < n && s < end; i++) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        s = nl ? nl + 1 : end;
    }
    const char *nl = memchr(s, '\n', (size_t)(end - s));
    size_t k = nl ? (size_t)(nl - s) : (size_t)(end - s);
    while (k > 0 && isspace((unsigned char)s[k - 1]))
        k--;
    const char *t = s;
    while (t < s + k && isspace((unsigned char)*t))
        t++;
    k -= (size_t)(t - s);
    snprintf(out, outlen, "%.*s", (int)(k > 200 ? 200 : k), t);
}

/* After the parse: lambda/M/m, derived keys, sweep completeness, the parameters' ranges. */
static int finish(parse_ctx *c)
{
    preset *ps = c->ps;
    capsule_params *p = &ps->p;
    if (!c->section_line[SEC_MODEL]) {
        fail(c, c->line, "no [model] section (every preset needs one, with its parameters): '%s'",
             c->raw);
        return -1;
    }
    int hM = c->line_M > 0, hm = c->line_m > 0, hl = c->line_lambda > 0;
    if (hl && hM && hm) {
        double r = p->M / p->m;
        if (!(fabs(p->lambda - r) <= 1e-12 * fabs(r))) {
            char t[256];
            line_text(c->buf, c->len, c->line_lambda, t, sizeof t);
            fail(c, c->line_lambda, "lambda = %.17g disagrees with M/m = %.17g: '%s'", p->lambda, r,
                 t);
            return -1;
        }
    } else if (hl && hM) {
        p->m = p->M / p->lambda;
    } else if (hl) {
        p->M = p->lambda * p->m;
    } else {
        p->lambda = p->M / p->m;
    }
    for (int i = 0; i < c->ndef; i++)
        if (params_set(p, c->def[i].param, c->def[i].value) != CAP_OK) {
            fail(c, 0, "cannot set '%s' to %.17g", params_info((size_t)c->def[i].param)->name,
                 c->def[i].value);
            return -1;
        }
    char msg[300];
    if (params_validate(p, msg, sizeof msg) != CAP_OK) {
        fail(c, c->section_line[SEC_MODEL], "%s: '[model]'", msg);
        return -1;
    }
    if (ps->has_sweep) {
        if (!(c->have_param && c->have_from && c->have_to && c->have_steps)) {
            fail(c, c->section_line[SEC_SWEEP],
                 "[sweep] needs param, from, to and steps: '[sweep]'");
            return -1;
        }
        capsule_params s = *p;
        int k = params_find(ps->sweep_param);
        if (params_set(&s, k, ps->sweep_from) != CAP_OK ||
            params_set(&s, k, ps->sweep_to) != CAP_OK) {
            fail(c, c->section_line[SEC_SWEEP],
                 "[sweep] range %.17g..%.17g is outside what '%s' "
                 "allows: '[sweep]'",
                 ps->sweep_from, ps->sweep_to, ps->sweep_param);
            return -1;
        }
        if (!ps->sweep_direction)
            ps->sweep_direction = SWEEP_UP;
    }
    return 0;
}

void preset_init(preset *ps)
{
    memset(ps, 0, sizeof *ps);
    params_default(&ps->p);
    ps->transient = -1;
    ps->periods = -1;
    ps->sweep_ic = SWEEP_FRESH;
}

void preset_free(preset *ps)
{
    timeline_free(&ps->timeline);
}

static int is_path(const char *s)
{
    size_t n = strlen(s);
    return strchr(s, '/') != NULL || (n >= 4 && strcmp(s + n - 4, ".ini") == 0);
}

static int read_all(const char *path, char **out, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    size_t cap = 4096, n = 0;
    char *b = malloc(cap);
    if (!b) {
        fclose(f);
        return -1;
    }
    size_t k;
    while ((k = fread(b + n, 1, cap - n, f)) > 0) {
        n += k;
        if (n == cap) {
            if (cap > (1u << 24)) {
                free(b);
                fclose(f);
                errno = EFBIG;
                return -1;
            }
            char *nb = realloc(b, cap *= 2);
            if (!nb) {
                free(b);
                fclose(f);
                return -1;
            }
            b = nb;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(b);
        errno = EIO;
        return -1;
    }
    *out = b;
    *len = n;
    return 0;
}

int preset_parse(const char *file, const char *text, size_t len, preset *ps, char *err,
                 size_t errlen)
{
    preset tmp;
    preset_init(&tmp);
    parse_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "%s: out of memory", file);
        return PRESET_ENOMEM;
    }
    c->file = file;
    c->buf = text;
    c->len = len;
    c->ps = &tmp;
    c->err = err;
    c->errlen = errlen;
    int r = ini_parse_stream(reader, c, handler, c);
    if (r > 0 && (!c->failed || r < c->err_line)) {
        char t[256];
        line_text(text, len, r, t, sizeof t);
        c->failed = 0;
        fail(c, r, "not a section, a comment or 'key = value': '%s'", t);
    } else if (r < 0 && !c->failed) {
        fail(c, 0, "cannot parse (inih error %d)", r);
    }
    if (!c->failed)
        finish(c);
    int failed = c->failed;
    free(c);
    if (failed) {
        preset_free(&tmp);
        return PRESET_EPARSE;
    }
    preset_free(ps);
    *ps = tmp;
    return 0;
}

static int load_file(const char *path, preset *ps, char *err, size_t errlen)
{
    char *buf;
    size_t len;
    if (read_all(path, &buf, &len) != 0) {
        snprintf(err, errlen, "%s: cannot read: %s", path, strerror(errno));
        return errno == ENOENT ? PRESET_ENOTFOUND : PRESET_EIO;
    }
    preset tmp;
    preset_init(&tmp);
    int r = preset_parse(path, buf, len, &tmp, err, errlen);
    free(buf);
    if (r)
        return r;
    copy_str(tmp.path, sizeof tmp.path, path);
    if (!tmp.name[0]) {
        const char *b = strrchr(path, '/');
        b = b ? b + 1 : path;
        size_t n = strlen(b);
        if (n > 4 && strcmp(b + n - 4, ".ini") == 0)
            n -= 4;
        snprintf(tmp.name, sizeof tmp.name, "%.*s", (int)(n < 127 ? n : 127), b);
    }
    preset_free(ps);
    *ps = tmp;
    return 0;
}

void preset_user_dir(char *buf, size_t len)
{
    const char *x = getenv("XDG_DATA_HOME");
    if (x && x[0] == '/') {
        snprintf(buf, len, "%s/capsule/presets", x);
        return;
    }
    const char *home = getenv("HOME");
    snprintf(buf, len, "%s/.local/share/capsule/presets", home && *home ? home : ".");
}

int preset_search_dirs(char dirs[][4096], int max)
{
    int n = 0;
    const char *env = getenv("CAPSULE_PRESET_DIR");
    if (env && *env && n < max)
        copy_str(dirs[n++], sizeof dirs[0], env);
    char exe[4096];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (k > 0 && n < max) {
        exe[k] = '\0';
        char *s = strrchr(exe, '/');
        if (s) {
            *s = '\0';
            s = strrchr(exe, '/');
            if (s) {
                *s = '\0';
                if (snprintf(dirs[n], sizeof dirs[0], "%s/presets", exe) < (int)sizeof dirs[0])
                    n++;
            }
        }
    }
    if (n < max)
        copy_str(dirs[n++], sizeof dirs[0], PRESET_DIR);
    if (n < max)
        preset_user_dir(dirs[n++], sizeof dirs[0]);
    return n;
}

int preset_find(const char *name, char *path, size_t len)
{
    char dirs[4][4096];
    int n = preset_search_dirs(dirs, 4);
    for (int i = 0; i < n; i++) {
        int w = snprintf(path, len, "%s/%s.ini", dirs[i], name);
        if (w >= 0 && (size_t)w < len && access(path, R_OK) == 0)
            return 0;
    }
    return PRESET_ENOTFOUND;
}

int preset_load(const char *name_or_path, preset *ps, char *err, size_t errlen)
{
    if (is_path(name_or_path))
        return load_file(name_or_path, ps, err, errlen);
    char path[4200];
    if (!*name_or_path || preset_find(name_or_path, path, sizeof path) != 0) {
        char user[4096];
        preset_user_dir(user, sizeof user);
        snprintf(err, errlen,
                 "no preset named '%s' (shipped presets or %s; `capsule presets` lists them)",
                 name_or_path, user);
        return PRESET_ENOTFOUND;
    }
    return load_file(path, ps, err, errlen);
}

/* Write a description, wrapped onto indented continuation lines, with no inline comments. */
static void write_description(FILE *f, const char *d)
{
    char buf[sizeof((preset *)0)->description];
    copy_str(buf, sizeof buf, d);
    for (char *s = buf; *s; s++) {
        if (*s == '\n' || *s == '\r' || *s == '\t')
            *s = ' ';
    }
    /* " ;" would start an inline comment: drop the space before it */
    char out[sizeof buf];
    size_t o = 0;
    for (size_t i = 0; buf[i]; i++) {
        if (isspace((unsigned char)buf[i]) && (buf[i + 1] == ';' || buf[i + 1] == ' '))
            continue;
        out[o++] = buf[i];
    }
    out[o] = '\0';
    const char *s = trim_left(out);
    fputs("description =", f);
    size_t col = 13;
    while (*s) {
        const char *sp = strchr(s, ' ');
        size_t w = sp ? (size_t)(sp - s) : strlen(s);
        if (col + 1 + w > 96 && col > 20 && *s != '#' && *s != ';') {
            fputs("\n   ", f);
            col = 3;
        }
        fprintf(f, " %.*s", (int)w, s);
        col += 1 + w;
        s += w;
        s = trim_left(s);
    }
    fputc('\n', f);
}

/* The shortest of %.15g, %.16g, %.17g that reads back to the same double (bit exact). */
static void format_exact(double x, char *buf, size_t len)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, x);
        double back = strtod(buf, NULL);
        if (memcmp(&back, &x, sizeof x) == 0)
            return;
    }
}

static void write_param(FILE *f, const capsule_params *p, const char *name)
{
    int i = params_find(name);
    const param_info *e = params_info((size_t)i);
    char v[64];
    if (e->kind == PK_CHOICE)
        params_format(p, i, v, sizeof v);
    else
        format_exact(params_get(p, i), v, sizeof v);
    char line[160];
    int n = snprintf(line, sizeof line, "%s = %s", name, v);
    fprintf(f, "%s%*s ; %s [%s]\n", line, n < 32 ? 32 - n : 0, "", e->help, e->unit);
}

/* format_exact into a 40-byte buffer, returned for use in printf. */
static const char *exact(double x, char *buf)
{
    format_exact(x, buf, 40);
    return buf;
}

int preset_write(FILE *f, const preset *ps)
{
    char b[40];
    const capsule_params *p = &ps->p;
    fputs("# capsule preset (INI). Comments start with # or ; and units follow the ';'.\n"
          "# Model parameters are dimensionless (MODEL.md 1); lambda = M/m.\n",
          f);
    fputs("\n[preset]\n", f);
    if (ps->name[0])
        fprintf(f, "name = %s\n", ps->name);
    if (ps->description[0])
        write_description(f, ps->description);
    if (ps->figures[0])
        fprintf(f, "figures = %s\n", ps->figures);
    fputs("\n[model]\n", f);
    static const char *const model[] = {"rho",    "nu_p", "nu_m",         "h",       "omega",
                                        "lambda", "mu_p", "mu_m",         "M",       "m",
                                        "l",      "g",    "normal_force", "friction"};
    for (size_t i = 0; i < sizeof model / sizeof model[0]; i++)
        write_param(f, p, model[i]);
    fputs("\n[initial]\n", f);
    static const char *const initial[] = {"theta0", "dtheta0", "X0", "dX0"};
    for (size_t i = 0; i < sizeof initial / sizeof initial[0]; i++)
        write_param(f, p, initial[i]);
    if (ps->method[0] || ps->tol > 0 || ps->dt > 0) {
        fputs("\n[solver]\n", f);
        if (ps->method[0])
            fprintf(f, "method = %s\n", ps->method);
        if (ps->tol > 0)
            fprintf(f, "tol = %s\n", exact(ps->tol, b));
        if (ps->dt > 0)
            fprintf(f, "dt = %s ; fixed step in tau\n", exact(ps->dt, b));
    }
    if (ps->transient >= 0 || ps->periods > 0 || ps->tau_end > 0) {
        fputs("\n[run]\n", f);
        if (ps->transient >= 0)
            fprintf(f, "transient = %d ; periods discarded\n", ps->transient);
        if (ps->periods > 0)
            fprintf(f, "periods = %d ; periods recorded\n", ps->periods);
        if (ps->tau_end > 0)
            fprintf(f, "tau_end = %s ; replay ends here (tau)\n", exact(ps->tau_end, b));
        if (ps->has_final_state) {
            fputs("final_state =", f);
            for (int k = 0; k < 4; k++)
                fprintf(f, " %s", exact(ps->final_state[k], b));
            fputs(" ; theta theta' X X' the recording reached at tau_end\n", f);
        }
    }
    if (ps->has_sweep) {
        static const char *const dir[] = {"up", "up", "down", "both"};
        char b2[40];
        fprintf(
            f,
            "\n[sweep]\nparam = %s\nfrom = %s\nto = %s\nsteps = %d\nic = %s\n"
            "direction = %s\n",
            ps->sweep_param, exact(ps->sweep_from, b), exact(ps->sweep_to, b2), ps->sweep_steps,
            ps->sweep_ic == SWEEP_FOLLOW ? "follow" : "fresh",
            dir[ps->sweep_direction >= 0 && ps->sweep_direction <= 3 ? ps->sweep_direction : 0]);
    }
    if (ps->timeline.n) {
        fputs("\n[timeline]\n# change = TAU NAME VALUE: at tau, set NAME to VALUE\n", f);
        for (size_t k = 0; k < ps->timeline.n; k++) {
            const timeline_entry *t = &ps->timeline.entries[k];
            capsule_params s = *p;
            char v[40];
            if (params_info((size_t)t->param)->kind == PK_CHOICE) {
                params_set(&s, t->param, t->value);
                params_format(&s, t->param, v, sizeof v);
            } else {
                exact(t->value, v);
            }
            fprintf(f, "change = %s %s %s\n", exact(t->tau, b), params_info((size_t)t->param)->name,
                    v);
        }
    }
    return ferror(f) ? -1 : 0;
}

static int mkdir_p(const char *dir)
{
    char b[4096];
    copy_str(b, sizeof b, dir);
    for (char *s = b + 1; *s; s++) {
        if (*s != '/')
            continue;
        *s = '\0';
        if (mkdir(b, 0755) != 0 && errno != EEXIST)
            return -1;
        *s = '/';
    }
    if (mkdir(b, 0755) != 0 && errno != EEXIST)
        return -1;
    return 0;
}

int preset_save_path(const char *name_or_path, char *path, size_t len)
{
    if (is_path(name_or_path)) {
        copy_str(path, len, name_or_path);
        return 0;
    }
    if (!*name_or_path)
        return PRESET_EINVAL;
    char user[4096];
    preset_user_dir(user, sizeof user);
    snprintf(path, len, "%s/%s.ini", user, name_or_path);
    return 0;
}

int preset_save(const preset *ps, const char *name_or_path, int force, char *err, size_t errlen)
{
    char path[4200];
    if (preset_save_path(name_or_path, path, sizeof path) != 0) {
        snprintf(err, errlen, "'%s' is not a preset name or file", name_or_path);
        return PRESET_EINVAL;
    }
    if (!is_path(name_or_path)) {
        /* a user preset named like a shipped one would never be found (shipped come first) */
        char found[4200], user[4096];
        preset_user_dir(user, sizeof user);
        size_t ul = strlen(user);
        if (preset_find(name_or_path, found, sizeof found) == 0 &&
            !(strncmp(found, user, ul) == 0 && found[ul] == '/')) {
            snprintf(err, errlen,
                     "'%s' is a shipped preset (%s); save under another name or to a path",
                     name_or_path, found);
            return PRESET_EEXIST;
        }
        if (mkdir_p(user) != 0) {
            snprintf(err, errlen, "%s: cannot create the directory: %s", user, strerror(errno));
            return PRESET_EIO;
        }
    }
    if (!force && access(path, F_OK) == 0) {
        snprintf(err, errlen, "%s exists; not overwriting it (use --force to replace it)", path);
        return PRESET_EEXIST;
    }
    atomic_file af;
    if (atomic_open(&af, path) != 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        return PRESET_EIO;
    }
    if (preset_write(af.f, ps) != 0 || fflush(af.f) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
        atomic_abort(&af);
        return PRESET_EIO;
    }
    if (!force) {
        /* no-clobber: link(2) fails if the target appeared meanwhile */
        int bad = ferror(af.f);
        if (fclose(af.f) != 0)
            bad = 1;
        af.f = NULL;
        if (bad) {
            snprintf(err, errlen, "%s: write failed", path);
            remove(af.tmp);
            return PRESET_EIO;
        }
        if (link(af.tmp, path) != 0) {
            int e = errno;
            remove(af.tmp);
            if (e == EEXIST) {
                snprintf(err, errlen, "%s exists; not overwriting it (use --force to replace it)",
                         path);
                return PRESET_EEXIST;
            }
            /* file systems without hard links: fall back to rename after a last check */
            if (access(path, F_OK) == 0) {
                snprintf(err, errlen, "%s exists; not overwriting it", path);
                return PRESET_EEXIST;
            }
            if (atomic_open(&af, path) != 0 || preset_write(af.f, ps) != 0 ||
                atomic_commit(&af) != 0) {
                snprintf(err, errlen, "%s: cannot write: %s", path, strerror(e));
                return PRESET_EIO;
            }
            return 0;
        }
        remove(af.tmp);
        return 0;
    }
    if (atomic_commit(&af) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
        return PRESET_EIO;
    }
    return 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void preset_list(void (*fn)(void *user, const char *name, const char *description,
                            const char *path),
                 void *user)
{
    char dirs[4][4096];
    int nd = preset_search_dirs(dirs, 4);
    char **seen = NULL;
    size_t nseen = 0;
    for (int d = 0; d < nd; d++) {
        /* the same directory reached twice (CAPSULE_PRESET_DIR = source tree) */
        char real[PATH_MAX];
        if (!realpath(dirs[d], real))
            continue;
        int dup = 0;
        for (int e = 0; e < d; e++) {
            char r2[PATH_MAX];
            if (realpath(dirs[e], r2) && strcmp(r2, real) == 0)
                dup = 1;
        }
        if (dup)
            continue;
        DIR *dir = opendir(dirs[d]);
        if (!dir)
            continue;
        char **names = NULL;
        size_t nn = 0;
        struct dirent *de;
        while ((de = readdir(dir))) {
            size_t n = strlen(de->d_name);
            if (n <= 4 || strcmp(de->d_name + n - 4, ".ini") != 0 || de->d_name[0] == '.')
                continue;
            char **nn2 = realloc(names, (nn + 1) * sizeof *names);
            if (!nn2)
                break;
            names = nn2;
            names[nn] = strndup(de->d_name, n - 4);
            if (names[nn])
                nn++;
        }
        closedir(dir);
        qsort(names, nn, sizeof *names, cmp_str);
        for (size_t i = 0; i < nn; i++) {
            int shadow = 0;
            for (size_t k = 0; k < nseen; k++)
                if (strcmp(seen[k], names[i]) == 0)
                    shadow = 1;
            if (!shadow) {
                char path[4200], err[600];
                if (snprintf(path, sizeof path, "%s/%s.ini", dirs[d], names[i]) >=
                    (int)sizeof path) {
                    free(names[i]);
                    continue;
                }
                preset ps;
                preset_init(&ps);
                if (load_file(path, &ps, err, sizeof err) == 0)
                    fn(user, names[i], ps.description, path);
                else
                    fn(user, names[i], err, path);
                preset_free(&ps);
                char **s2 = realloc(seen, (nseen + 1) * sizeof *seen);
                if (s2) {
                    seen = s2;
                    seen[nseen++] = names[i];
                    names[i] = NULL;
                }
            }
            free(names[i]);
        }
        free(names);
    }
    for (size_t k = 0; k < nseen; k++)
        free(seen[k]);
    free(seen);
}

int preset_capture(preset *out, const preset *base, const capsule_params *p, const run_config *rc,
                   const char *name)
{
    preset_init(out);
    if (base) {
        *out = *base;
        timeline_init(&out->timeline);
        out->has_final_state = 0; /* belongs to base's own recording */
        if (timeline_copy(&out->timeline, &base->timeline) != 0) {
            preset_free(out);
            return PRESET_ENOMEM;
        }
    }
    out->path[0] = '\0';
    if (name && *name) {
        const char *b = strrchr(name, '/');
        b = b ? b + 1 : name;
        size_t n = strlen(b);
        if (n > 4 && strcmp(b + n - 4, ".ini") == 0)
            n -= 4;
        snprintf(out->name, sizeof out->name, "%.*s", (int)(n < 127 ? n : 127), b);
    }
    out->p = *p;
    if (rc) {
        const stepper_type *m = rc->opt.method ? rc->opt.method : &stepper_dopri5;
        copy_str(out->method, sizeof out->method, m->name);
        out->tol = m->adaptive && rc->opt.tol > 0 ? rc->opt.tol : 0;
        out->dt = !m->adaptive && rc->opt.dt > 0 ? rc->opt.dt : 0;
        out->transient = rc->transient;
        out->periods = rc->periods;
    }
    return 0;
}
