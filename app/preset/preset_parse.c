/*
 * Reading presets (preset_parse). libinih does the parsing: ini_parse_stream calls our line
 * reader once a line, so the reader counts the lines and keeps the line's text for messages,
 * and inih hands every key with its section to the handler. The handler looks the key up in
 * one table (section, key, type, where the value goes) and reads the value with the parsers
 * the command line uses (params_parse for parameters, parse_double_in / parse_int_in /
 * parse_choice for the rest), so every error names the file, the line and the text:
 * "FILE:LINE: what was wrong: 'text'". The first error stops the parse.
 *
 * What inih cannot report well the reader checks before inih sees the line: section headers
 * (unknown or repeated), indented lines (inih continues the previous value with them: only a
 * description may continue), NUL bytes and over-long lines.
 *
 * Parameters: primary ones are stored as given, so a saved preset (every primary with the
 * fewest digits that read back to the same double) loads back bit for bit. Derived keys (nu,
 * mu, k, c, A, Omega) are applied after the file, so the dimensional ones use the file's M,
 * m, l, g whatever the order. Of lambda, M and m any two determine the third; all three must
 * agree to 1e-12. Two keys that set the same stored value (rho and k, nu and nu_p, ...: the
 * table's params_writes) are an error, like a key given twice.
 */
#include "preset.h"
#include "parse.h"
#include "status.h"
#include "stepper.h"

#include <ini.h>

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What a key's value is and where it goes. */
enum key_type {
    K_TEXT,        /* a string into a char array of the preset */
    K_PARAM,       /* any parameter of the table: [model] the model's, [initial] the state's */
    K_METHOD,      /* a stepper name */
    K_DOUBLE,      /* a finite number in [lo, hi] */
    K_INT,         /* a whole number in [lo, hi] */
    K_CHOICE,      /* one of choices, stored as values[index] */
    K_STATE,       /* four numbers theta theta' X X' */
    K_SWEEP_PARAM, /* the name of a numeric parameter */
    K_CHANGE       /* a timeline change TAU NAME VALUE */
};

enum { KEY_REPEAT = 1, KEY_NEEDED = 2 }; /* may repeat; a section that has keys needs it */

typedef struct key_def {
    const char *section;
    const char *name; /* NULL: every parameter (K_PARAM) */
    int type;
    size_t offset, size; /* where in the preset, and its size */
    double lo, hi;       /* K_DOUBLE, K_INT */
    const char *choices; /* K_CHOICE */
    const int *values;
    int flags;
    const char *usage; /* in the list of known keys, instead of the name */
} key_def;

#define KEY(sec, nm, ty) .section = sec, .name = nm, .type = ty
#define AT(f)            .offset = offsetof(preset, f), .size = sizeof(((preset *)0)->f)
static const int ic_values[] = {SWEEP_FRESH, SWEEP_FOLLOW};
static const int dir_values[] = {SWEEP_UP, SWEEP_DOWN, SWEEP_BOTH};
static const int no_yes[] = {0, 1};

/* Every key of a preset file; a section's keys are listed together, sections in file order. */
static const key_def keys[] = {
    {KEY("preset", "name", K_TEXT), AT(name)},
    {KEY("preset", "description", K_TEXT), AT(description)},
    {KEY("preset", "figures", K_TEXT), AT(figures)},
    {KEY("model", NULL, K_PARAM)},
    {KEY("initial", NULL, K_PARAM)},
    {KEY("solver", "method", K_METHOD), AT(method)},
    {KEY("solver", "tol", K_DOUBLE), AT(tol), .lo = 1e-15, .hi = 1e-2},
    {KEY("solver", "dt", K_DOUBLE), AT(dt), .lo = 1e-9, .hi = 10},
    {KEY("run", "transient", K_INT), AT(transient), .lo = 0, .hi = 1e8},
    {KEY("run", "periods", K_INT), AT(periods), .lo = 1, .hi = 1e8},
    {KEY("run", "converge", K_CHOICE), AT(converge), .choices = "no|yes", .values = no_yes},
    {KEY("run", "tau_end", K_DOUBLE), AT(tau_end), .lo = 0, .hi = 1e12},
    {KEY("run", "final_state", K_STATE), AT(final_state)},
    {KEY("sweep", "param", K_SWEEP_PARAM), AT(sweep_param), .flags = KEY_NEEDED},
    {KEY("sweep", "from", K_DOUBLE), AT(sweep_from), .lo = -HUGE_VAL, .hi = HUGE_VAL,
     .flags = KEY_NEEDED},
    {KEY("sweep", "to", K_DOUBLE), AT(sweep_to), .lo = -HUGE_VAL, .hi = HUGE_VAL,
     .flags = KEY_NEEDED},
    {KEY("sweep", "steps", K_INT), AT(sweep_steps), .lo = 1, .hi = 1e6, .flags = KEY_NEEDED},
    {KEY("sweep", "ic", K_CHOICE), AT(sweep_ic), .choices = "fresh|follow", .values = ic_values},
    {KEY("sweep", "direction", K_CHOICE), AT(sweep_direction), .choices = "up|down|both",
     .values = dir_values},
    {KEY("timeline", "change", K_CHANGE), .flags = KEY_REPEAT, .usage = "change = TAU NAME VALUE"},
};
#define NKEYS     (sizeof keys / sizeof keys[0])
#define MAXSEC    16
#define MAXPARAMS 64 /* params_writes is a 64-bit mask */

typedef struct parse_ctx {
    const char *file;
    const char *buf;
    size_t len, pos;
    int line;                   /* number of the line last handed to inih (1-based) */
    char raw[1024];             /* that line, trimmed, for messages */
    int indented;               /* it starts with white space (inih takes it as a continuation) */
    int cont_ok;                /* the last key was a text: an indented line may continue it */
    const struct key_def *cont; /* that key */
    int join;                   /* its last line ended in a lone backslash: no space */
    int section_line[MAXSEC];   /* line of each section's header (0: none yet) */
    preset *ps;
    char *err;
    size_t errlen;
    int failed, err_line;
    int key_line[NKEYS];       /* line of each key of the table given (not K_PARAM) */
    int param_line[MAXPARAMS]; /* line of each parameter key given */
    double param_value[MAXPARAMS];
    int field_by[MAXPARAMS]; /* which parameter key set each stored value (index + 1) */
    int derived[MAXPARAMS];  /* the derived keys in file order */
    int nderived;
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

/* Section i of the table, in the order of first appearance (a section's keys are listed
 * together), or NULL. */
static const char *section_at(int i)
{
    for (size_t k = 0; k < NKEYS; k++)
        if ((k == 0 || strcmp(keys[k - 1].section, keys[k].section) != 0) && i-- == 0)
            return keys[k].section;
    return NULL;
}

static int section_index(const char *name)
{
    for (int i = 0; section_at(i); i++)
        if (strcmp(section_at(i), name) == 0)
            return i;
    return -1;
}

/* "[preset], [model], ...", and a section's keys "name, description, figures". */
static void known_sections(char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; section_at(i) && used < len; i++)
        used += (size_t)snprintf(buf + used, len - used, "%s[%s]", i ? ", " : "", section_at(i));
}

static void known_keys(const char *section, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < NKEYS && used < len; k++)
        if (keys[k].name && strcmp(keys[k].section, section) == 0)
            used += (size_t)snprintf(buf + used, len - used, "%s%s", used ? ", " : "",
                                     keys[k].usage ? keys[k].usage : keys[k].name);
}

/* A section header seen by the reader: known, and not given before. */
static int enter_section(parse_ctx *c, const char *name)
{
    int i = section_index(name);
    if (i < 0 || i >= MAXSEC) {
        char list[256];
        known_sections(list, sizeof list);
        fail(c, c->line, "unknown section (known: %s): '%s'", list, c->raw);
        return -1;
    }
    if (c->section_line[i]) {
        fail(c, c->line, "section [%s] repeated (first at line %d): '%s'", name, c->section_line[i],
             c->raw);
        return -1;
    }
    c->section_line[i] = c->line;
    c->cont_ok = 0;
    return 0;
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
    /* the line without its newline (and a UTF-8 BOM on line 1), trimmed, for messages */
    const char *b = s;
    size_t rn = n;
    while (rn > 0 && (b[rn - 1] == '\n' || b[rn - 1] == '\r'))
        rn--;
    if (c->line == 1 && rn >= 3 && memcmp(b, "\xEF\xBB\xBF", 3) == 0) {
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
             "line longer than %d characters (split a text over indented "
             "continuation lines): '%.40s...'",
             num - 2, c->raw);
        return NULL;
    }
    int blank = tn == 0 || t[0] == '#' || t[0] == ';';
    if (!blank && c->indented && !c->cont_ok) {
        fail(c, c->line,
             "indented line (only a text key such as description may continue on indented "
             "lines): '%s'",
             c->raw);
        return NULL;
    }
    if (!blank && !c->indented && t[0] == '[') {
        const char *close = memchr(t, ']', tn);
        char name[64];
        snprintf(name, sizeof name, "%.*s", close ? (int)(close - t - 1) : 0, t + 1);
        if (close && enter_section(c, name))
            return NULL;
    }
    memcpy(str, s, n);
    str[n] = '\0';
    return str;
}

/* The text of line n of buf, trimmed (for inih's own syntax errors, and lambda's line). */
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

static const key_def *find_key(const char *section, const char *name)
{
    for (size_t k = 0; k < NKEYS; k++)
        if (strcmp(keys[k].section, section) == 0 &&
            (!keys[k].name || strcmp(keys[k].name, name) == 0))
            return &keys[k];
    return NULL;
}

/* A parameter key of [model] or [initial]. */
static int param_key(parse_ctx *c, const char *section, const char *name, const char *value)
{
    int i = params_find(name);
    const param_info *e = i >= 0 ? params_info((size_t)i) : NULL;
    int want_initial = strcmp(section, "initial") == 0;
    if (!e || (e->kind == PK_INITIAL) != want_initial) {
        if (e && e->kind == PK_INITIAL)
            fail(c, c->line, "'%s' is an initial-state key: it belongs in [initial]: '%s'", name,
                 c->raw);
        else if (e)
            fail(c, c->line, "'%s' is a model parameter: it belongs in [model]: '%s'", name,
                 c->raw);
        else
            fail(c, c->line, "unknown key '%s' in [%s] (see capsule run --help): '%s'", name,
                 section, c->raw);
        return -1;
    }
    if (i >= MAXPARAMS) {
        fail(c, c->line, "too many parameters: '%s'", c->raw);
        return -1;
    }
    if (c->param_line[i]) {
        fail(c, c->line, "duplicate key '%s' in [%s] (first at line %d): '%s'", name, section,
             c->param_line[i], c->raw);
        return -1;
    }
    c->param_line[i] = c->line;
    char msg[300];
    if (params_parse(i, value, &c->param_value[i], msg, sizeof msg) != CAP_OK) {
        fail(c, c->line, "%s: '%s'", msg, c->raw);
        return -1;
    }
    /* a primary key sets its own value (lambda, M and m are reconciled after the file); a
     * derived one what its setter writes */
    unsigned long long mask = params_is_primary(i) ? 1ull << i : params_writes(i);
    for (int f = 0; f < MAXPARAMS; f++) {
        if (!(mask & (1ull << f)))
            continue;
        if (c->field_by[f]) {
            int j = c->field_by[f] - 1;
            fail(c, c->line, "'%s' sets the same parameter as '%s' (line %d): give one: '%s'", name,
                 params_info((size_t)j)->name, c->param_line[j], c->raw);
            return -1;
        }
        c->field_by[f] = i + 1;
    }
    if (!params_is_primary(i))
        c->derived[c->nderived++] = i;
    return 0;
}

/*
 * A piece of a text key (its line or a continuation line) appended to dst: \\, \; and \# are
 * the characters themselves, a lone backslash at the end joins the next line without a space
 * (c->join), any other backslash is itself; every run of white space becomes one space.
 */
static int text_piece(parse_ctx *c, char *dst, size_t n, const char *value)
{
    size_t have = strlen(dst);
    int space = have > 0 && !c->join;
    c->join = 0;
    for (const char *q = value; *q; q++) {
        char ch = *q;
        if (ch == '\\' && (q[1] == '\\' || q[1] == ';' || q[1] == '#')) {
            ch = *++q;
        } else if (ch == '\\' && q[1] == '\0') {
            c->join = 1; /* and white space before it is dropped */
            break;
        } else if (isspace((unsigned char)ch)) {
            space = have > 0;
            continue;
        }
        if (have + space + 1 >= n) {
            fail(c, c->line, "text longer than %zu characters: '%s'", n - 1, c->raw);
            return -1;
        }
        if (space)
            dst[have++] = ' ';
        space = 0;
        dst[have++] = ch;
        dst[have] = '\0';
    }
    return 0;
}

static int text_value(parse_ctx *c, char *dst, size_t n, const char *value)
{
    dst[0] = '\0';
    c->join = 0;
    return text_piece(c, dst, n, value);
}

/* "theta theta' X X'": the state a recorded run reached at tau_end. */
static int state_value(parse_ctx *c, const char *name, const char *value, double out[4])
{
    const char *q = value;
    for (int k = 0; k < 4; k++) {
        char *end = NULL;
        double x = strtod(q, &end);
        if (end == q || !isfinite(x) || (k < 3 && *end != ' ' && *end != '\t'))
            goto bad;
        out[k] = x;
        q = end;
    }
    while (*q == ' ' || *q == '\t')
        q++;
    if (*q == '\0')
        return 0;
bad:
    fail(c, c->line, "%s: '%s' is not four numbers (theta theta' X X'): '%s'", name, value, c->raw);
    return -1;
}

static int change_value(parse_ctx *c, const char *value)
{
    char tau_s[64], pname[64], vtext[128], extra[8];
    if (sscanf(value, "%63s %63s %127s %7s", tau_s, pname, vtext, extra) != 3) {
        fail(c, c->line, "a change is 'change = TAU NAME VALUE': '%s'", c->raw);
        return -1;
    }
    double tau, v;
    if (parse_number(tau_s, &tau) != PARSE_OK || tau < 0) {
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
    char msg[300];
    if (params_parse(i, vtext, &v, msg, sizeof msg) != CAP_OK) {
        fail(c, c->line, "%s: '%s'", msg, c->raw);
        return -1;
    }
    timeline *t = &c->ps->timeline;
    if (t->n > 0 && tau < t->entries[t->n - 1].tau) {
        fail(c, c->line, "timeline not sorted by tau: %s comes after %.17g: '%s'", tau_s,
             t->entries[t->n - 1].tau, c->raw);
        return -1;
    }
    if (timeline_add(t, tau, i, v) != CAP_OK) {
        fail(c, c->line, "out of memory: '%s'", c->raw);
        return -1;
    }
    return 0;
}

/* The value of key k (not a parameter) into the preset. */
static int key_value(parse_ctx *c, const key_def *k, const char *value)
{
    char *at = (char *)c->ps + k->offset, msg[300];
    switch (k->type) {
    case K_TEXT:
        return text_value(c, at, k->size, value);
    case K_METHOD:
        if (!stepper_find(value)) {
            char list[128] = "";
            for (size_t m = 0; m < stepper_count(); m++) {
                strcat(list, m ? ", " : "");
                strcat(list, stepper_at(m)->name);
            }
            fail(c, c->line, "%s: unknown method '%s' (known: %s): '%s'", k->name, value, list,
                 c->raw);
            return -1;
        }
        return text_value(c, at, k->size, value);
    case K_DOUBLE:
        if (parse_double_in(k->name, value, k->lo, 0, k->hi, (double *)(void *)at, msg,
                            sizeof msg) == PARSE_OK)
            return 0;
        break;
    case K_INT:
        if (parse_int_in(k->name, value, (long)k->lo, (long)k->hi, (int *)(void *)at, msg,
                         sizeof msg) == PARSE_OK)
            return 0;
        break;
    case K_CHOICE: {
        int i = parse_choice(k->choices, value);
        if (i >= 0) {
            *(int *)(void *)at = k->values[i];
            return 0;
        }
        char list[128];
        parse_choice_list(k->choices, list, sizeof list);
        snprintf(msg, sizeof msg, "%s: '%s' is not %s", k->name, value, list);
        break;
    }
    case K_STATE:
        if (state_value(c, k->name, value, (double *)(void *)at))
            return -1;
        c->ps->has_final_state = 1;
        return 0;
    case K_SWEEP_PARAM: {
        int i = params_find(value);
        if (i >= 0 && params_info((size_t)i)->kind != PK_CHOICE)
            return text_value(c, at, k->size, value);
        snprintf(msg, sizeof msg, "%s: '%s' is not a numeric parameter", k->name, value);
        break;
    }
    case K_CHANGE:
        return change_value(c, value);
    }
    fail(c, c->line, "%s: '%s'", msg, c->raw);
    return -1;
}

/* An indented line continuing a text key (the reader lets no other through). */
static int continuation(parse_ctx *c, const char *value)
{
    char v[256];
    snprintf(v, sizeof v, "%s", value);
    for (char *q = v; *q; q++) /* inih leaves inline comments on continuations */
        if (*q == ';' && q > v && isspace((unsigned char)q[-1])) {
            *q = '\0';
            break;
        }
    for (size_t k = strlen(v); k > 0 && isspace((unsigned char)v[k - 1]); k--)
        v[k - 1] = '\0';
    const key_def *k = c->cont;
    return text_piece(c, (char *)c->ps + k->offset, k->size, v) == 0;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *c = user;
    if (c->failed)
        return 0;
    if (c->indented)
        return continuation(c, value);
    if (!*section) {
        fail(c, c->line, "key outside any section (start with [preset] or [model]): '%s'", c->raw);
        return 0;
    }
    const key_def *k = find_key(section, name);
    c->cont = k && k->type == K_TEXT ? k : NULL;
    c->cont_ok = c->cont != NULL;
    if (!k) {
        char list[256];
        known_keys(section, list, sizeof list);
        fail(c, c->line, "unknown key '%s' in [%s] (known: %s): '%s'", name, section, list, c->raw);
        return 0;
    }
    if (k->type == K_PARAM)
        return param_key(c, section, name, value) == 0;
    int *seen = &c->key_line[k - keys];
    if (*seen && !(k->flags & KEY_REPEAT)) {
        fail(c, c->line, "duplicate key '%s' in [%s] (first at line %d): '%s'", name, section,
             *seen, c->raw);
        return 0;
    }
    *seen = c->line;
    return key_value(c, k, value) == 0;
}

/* lambda, M and m as given: any two determine the third, all three must agree. */
static int masses(parse_ctx *c, capsule_params *p)
{
    int il = params_find("lambda"), iM = params_find("M"), im = params_find("m");
    int hl = c->param_line[il] > 0, hM = c->param_line[iM] > 0, hm = c->param_line[im] > 0;
    if (hl)
        p->lambda = c->param_value[il];
    if (hM)
        p->M = c->param_value[iM];
    if (hm)
        p->m = c->param_value[im];
    if (hl && hM && hm) {
        double r = p->M / p->m;
        if (!(fabs(p->lambda - r) <= 1e-12 * fabs(r))) {
            char t[256];
            line_text(c->buf, c->len, c->param_line[il], t, sizeof t);
            fail(c, c->param_line[il], "lambda = %.17g disagrees with M/m = %.17g: '%s'", p->lambda,
                 r, t);
            return -1;
        }
    } else if (hl && hM) {
        p->m = p->M / p->lambda;
    } else if (hl) {
        p->M = p->lambda * p->m;
    } else {
        p->lambda = p->M / p->m;
    }
    return 0;
}

/* "[sweep] needs param, from, to and steps" when a section with keys lacks a needed one. */
static int needed_keys(parse_ctx *c)
{
    for (size_t k = 0; k < NKEYS; k++) {
        if (!(keys[k].flags & KEY_NEEDED) || c->key_line[k])
            continue;
        int given = 0;
        for (size_t j = 0; j < NKEYS; j++)
            given |= c->key_line[j] && strcmp(keys[j].section, keys[k].section) == 0;
        if (!given)
            continue;
        char list[256] = "";
        size_t n = 0, count = 0, done = 0;
        for (size_t j = 0; j < NKEYS; j++)
            count += (keys[j].flags & KEY_NEEDED) && !strcmp(keys[j].section, keys[k].section);
        for (size_t j = 0; j < NKEYS && n < sizeof list; j++)
            if ((keys[j].flags & KEY_NEEDED) && !strcmp(keys[j].section, keys[k].section))
                n += (size_t)snprintf(list + n, sizeof list - n, "%s%s",
                                      done++ == 0     ? ""
                                      : done == count ? " and "
                                                      : ", ",
                                      keys[j].name);
        fail(c, c->section_line[section_index(keys[k].section)], "[%s] needs %s: '[%s]'",
             keys[k].section, list, keys[k].section);
        return -1;
    }
    return 0;
}

/* After the file: the parameters, the sweep's completeness and range. */
static int finish(parse_ctx *c)
{
    preset *ps = c->ps;
    capsule_params *p = &ps->p;
    int model = section_index("model"), sweep = section_index("sweep");
    if (!c->section_line[model]) {
        fail(c, c->line, "no [model] section (every preset needs one, with its parameters): '%s'",
             c->raw);
        return -1;
    }
    int il = params_find("lambda"), iM = params_find("M"), im = params_find("m");
    /* the primaries as given (checked together below), then the derived keys in file order,
     * each refused by its line if with the others it makes a derived value unusable */
    for (int i = 0; i < (int)params_count() && i < MAXPARAMS; i++)
        if (c->param_line[i] && params_is_primary(i) && i != il && i != iM && i != im)
            params_set_unchecked(p, i, c->param_value[i]);
    if (masses(c, p))
        return -1;
    char msg[300];
    if (params_validate(p, msg, sizeof msg) != CAP_OK) {
        fail(c, c->section_line[model], "%s: '[model]'", msg);
        return -1;
    }
    for (int k = 0; k < c->nderived; k++) {
        int i = c->derived[k];
        char v[40], t[256];
        snprintf(v, sizeof v, "%.17g", c->param_value[i]);
        if (params_set_text(p, params_info((size_t)i)->name, v, msg, sizeof msg) != CAP_OK) {
            line_text(c->buf, c->len, c->param_line[i], t, sizeof t);
            fail(c, c->param_line[i], "%s: '%s'", msg, t);
            return -1;
        }
    }
    for (size_t k = 0; k < NKEYS; k++)
        ps->has_sweep |= c->key_line[k] && strcmp(keys[k].section, "sweep") == 0;
    if (needed_keys(c))
        return -1;
    if (ps->has_sweep) {
        capsule_params s = *p;
        int k = params_find(ps->sweep_param);
        if (params_set(&s, k, ps->sweep_from) != CAP_OK ||
            params_set(&s, k, ps->sweep_to) != CAP_OK) {
            fail(c, c->section_line[sweep],
                 "[sweep] range %.17g..%.17g is outside what '%s' allows: '[sweep]'",
                 ps->sweep_from, ps->sweep_to, ps->sweep_param);
            return -1;
        }
        if (!ps->sweep_direction)
            ps->sweep_direction = SWEEP_UP;
    }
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
    if (r > 0 && (!c->failed || r < c->err_line)) { /* inih's own: a line it cannot read */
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
