/*
 * The one option parser. It turns a command's option tables into getopt_long's struct option
 * array (every long option gets its own code, 256 + its position in the tables), lets
 * getopt_long do the spelling (--name value, --name=value, -o value, unique prefixes) in
 * RETURN_IN_ORDER mode so that options and positional arguments may come in any order and a
 * two-value option can take the argument after its own, and stores or calls by type. getopt's
 * own messages are off (opterr = 0): every error is ours, one line naming the option.
 */
#include "opt.h"
#include "parse.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define CODE0 256

/* Where this thread's errors go instead of stderr (opt_error_sink). */
static _Thread_local void (*sink_fn)(void *user, const char *msg);
static _Thread_local void *sink_user;

void opt_error_sink(void (*fn)(void *user, const char *msg), void *user)
{
    sink_fn = fn;
    sink_user = user;
}

void opt_verror(const char *fmt, va_list ap)
{
    va_list again;
    va_copy(again, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    char *msg = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (!msg) {
        va_end(again);
        fputs("capsule: (out of memory for the error message)\n", stderr);
        return;
    }
    vsnprintf(msg, (size_t)n + 1, fmt, again);
    va_end(again);
    parse_shorten(msg);
    if (sink_fn)
        sink_fn(sink_user, msg);
    else
        fprintf(stderr, "capsule: %s\n", msg);
    free(msg);
}

static void error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static void error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    opt_verror(fmt, ap);
    va_end(ap);
}

static size_t count_specs(const cmd_entry *c)
{
    size_t n = 0;
    for (const opt_group *g = c->groups; g && g->specs; g++)
        for (const opt_spec *s = g->specs; s->name; s++)
            n++;
    return n;
}

/* The spec with code k, and its group. */
static const opt_spec *spec_at(const cmd_entry *c, size_t k, const opt_group **grp)
{
    for (const opt_group *g = c->groups; g && g->specs; g++)
        for (const opt_spec *s = g->specs; s->name; s++, k--)
            if (k == 0) {
                *grp = g;
                return s;
            }
    return NULL;
}

static int takes_value(const opt_spec *s)
{
    return s->type == OPT_CALL ? s->nvalues > 0 : s->type != OPT_FLAG;
}

int opt_int(const char *opt, const char *v, long lo, long hi, int *out)
{
    char err[300];
    if (parse_int_in(opt, v, lo, hi, out, err, sizeof err) != PARSE_OK) {
        error("%s", err);
        return -1;
    }
    return 0;
}

int opt_double(const char *opt, const char *v, double lo, int lo_open, double hi, double *out)
{
    char err[300];
    if (parse_double_in(opt, v, lo, lo_open, hi, out, err, sizeof err) != PARSE_OK) {
        error("%s", err);
        return -1;
    }
    return 0;
}

/* Store one value of spec s into target; 0 or -1 with the error printed. */
static int store(const opt_spec *s, const char *opt, void *target, const char *const *vals)
{
    char *dst = (char *)target + s->offset;
    const char *v = vals[0];
    switch (s->type) {
    case OPT_FLAG:
        *(int *)dst = 1;
        return 0;
    case OPT_STRING:
        *(const char **)dst = v;
        return 0;
    case OPT_INT:
        return opt_int(opt, v, (long)s->lo, (long)s->hi, (int *)dst);
    case OPT_DOUBLE:
        return opt_double(opt, v, s->lo, s->lo_open, s->hi, (double *)dst);
    case OPT_CHOICE: {
        int k = parse_choice(s->choices, v);
        if (k < 0) {
            char list[256];
            parse_choice_list(s->choices, list, sizeof list);
            error("%s: '%s' is not %s", opt, v, list);
            return -1;
        }
        *(int *)dst = s->choice_values ? s->choice_values[k] : k;
        return 0;
    }
    case OPT_CALL: {
        char err[1024];
        err[0] = '\0';
        if (s->fn(dst, opt, vals, err, sizeof err) != 0) {
            if (err[0]) /* else the handler has printed it */
                error("%s", err);
            return -1;
        }
        return 0;
    }
    }
    return -1;
}

/* How many long options start with the text of arg (up to '='), for "ambiguous". */
static int prefix_matches(const cmd_entry *c, const char *arg)
{
    size_t n = strcspn(arg, "=");
    int hits = 0;
    for (const opt_group *g = c->groups; g && g->specs; g++)
        for (const opt_spec *s = g->specs; s->name; s++)
            if (strncmp(s->name, arg, n) == 0)
                hits += strlen(s->name) == n ? 100 : 1;
    return hits;
}

int opt_parse(const cmd_entry *c, int argc, char **argv, void *args, unsigned *given)
{
    size_t n = count_specs(c);
    struct option *lo = calloc(n + 2, sizeof *lo);
    char *shorts = malloc(3 * n + 8);
    if (!lo || !shorts) {
        free(lo);
        free(shorts);
        error("%s: out of memory", c->name);
        return 2;
    }
    size_t ns = 0;
    shorts[ns++] = '-'; /* return non-options in order, as code 1 */
    shorts[ns++] = ':'; /* a missing value is ':' */
    shorts[ns++] = 'h';
    for (size_t k = 0; k < n; k++) {
        const opt_group *g;
        const opt_spec *s = spec_at(c, k, &g);
        lo[k].name = s->name;
        lo[k].has_arg = takes_value(s) ? required_argument : no_argument;
        lo[k].val = CODE0 + (int)k;
        if (s->shortname) {
            shorts[ns++] = s->shortname;
            if (takes_value(s))
                shorts[ns++] = ':';
        }
    }
    lo[n].name = "help";
    lo[n].val = 'h';
    shorts[ns] = '\0';
    if (given)
        *given = 0;

    int rc = OPT_GO, ch, idx;
    opterr = 0;
    optind = 0; /* glibc: start afresh (a test may parse many times in one process) */
    while (rc == OPT_GO && (ch = getopt_long(argc, argv, shorts, lo, &idx)) != -1) {
        if (ch == 'h') {
            opt_help(stdout, c);
            rc = 0;
        } else if (ch == 1) {
            char err[1024] = "";
            if (!c->positional) {
                error("%s: unexpected argument '%s' (try capsule %s --help)", c->name, optarg,
                      c->name);
                rc = 2;
            } else if (c->positional(args, optarg, err, sizeof err) != 0) {
                error("%s", err);
                rc = 2;
            }
        } else if (ch == ':') {
            const char *a = argv[optind - 1];
            error("%.*s needs a value", (int)strcspn(a, "="), a);
            rc = 2;
        } else if (ch == '?') {
            const char *a = argv[optind - 1];
            if (optopt >= CODE0) {
                error("--%s takes no value", lo[optopt - CODE0].name);
            } else if (optopt) {
                error("%s: unknown option '-%c' (try capsule %s --help)", c->name, optopt, c->name);
            } else if (strncmp(a, "--", 2) == 0 && prefix_matches(c, a + 2) > 1 &&
                       prefix_matches(c, a + 2) < 100) {
                error("%s: option '%.*s' is ambiguous (try capsule %s --help)", c->name,
                      (int)strcspn(a, "="), a, c->name);
            } else {
                error("%s: unknown option '%.*s' (try capsule %s --help)", c->name,
                      (int)strcspn(a, "="), a, c->name);
            }
            rc = 2;
        } else {
            /* a short option comes back as its letter: find its spec */
            size_t k = (size_t)(ch - CODE0);
            if (ch < CODE0)
                for (k = 0; k < n; k++) {
                    const opt_group *g;
                    if (spec_at(c, k, &g)->shortname == ch)
                        break;
                }
            const opt_group *g;
            const opt_spec *s = spec_at(c, k, &g);
            char name[64];
            snprintf(name, sizeof name, "--%s", s->name);
            const char *vals[3] = {optarg, NULL, NULL};
            if (s->type == OPT_CALL && s->nvalues == 2) {
                if (optind >= argc) {
                    error("%s needs %s", name, s->arg ? s->arg : "two values");
                    rc = 2;
                    break;
                }
                vals[1] = argv[optind++];
            }
            if (store(s, name, (char *)args + g->base, vals) != 0)
                rc = 2;
            else if (given)
                *given |= s->given;
        }
    }
    /* after "--": the rest are positional */
    for (int i = optind; rc == OPT_GO && i < argc; i++) {
        char err[1024] = "";
        if (!c->positional) {
            error("%s: unexpected argument '%s' (try capsule %s --help)", c->name, argv[i],
                  c->name);
            rc = 2;
        } else if (c->positional(args, argv[i], err, sizeof err) != 0) {
            error("%s", err);
            rc = 2;
        }
    }
    free(lo);
    free(shorts);
    return rc;
}

void opt_spec_text(const opt_spec *s, char *buf, size_t len)
{
    int n = 0;
    if (s->shortname)
        n = snprintf(buf, len, "-%c, ", s->shortname);
    if (n < 0 || (size_t)n >= len)
        return;
    const char *arg = s->arg;
    char choices[128];
    if (!arg && s->type == OPT_CHOICE) {
        snprintf(choices, sizeof choices, "%s", s->choices);
        arg = choices;
    }
    snprintf(buf + n, len - (size_t)n, "--%s%s%s", s->name, arg ? " " : "", arg ? arg : "");
}

/* The help text of one option: aligned at column 23, continuation lines indented alike. */
static void help_line(FILE *f, const opt_spec *s)
{
    char t[160];
    opt_spec_text(s, t, sizeof t);
    fprintf(f, "  %s", t);
    int w = (int)strlen(t) + 2;
    fprintf(f, "%*s", w < 21 ? 21 - w + 2 : 2, "");
    for (const char *h = s->help ? s->help : ""; *h;) {
        const char *nl = strchr(h, '\n');
        int k = nl ? (int)(nl - h) : (int)strlen(h);
        fprintf(f, "%.*s\n", k, h);
        if (!nl)
            return;
        h = nl + 1;
        fprintf(f, "%23s", "");
    }
    fputc('\n', f);
}

void opt_help(FILE *f, const cmd_entry *c)
{
    fprintf(f, "usage: capsule %s\n", c->usage ? c->usage : c->name);
    if (c->about)
        fprintf(f, "%s\n", c->about);
    opt_help_groups(f, c);
    if (c->help_tail)
        c->help_tail(f);
}

void opt_help_groups(FILE *f, const cmd_entry *c)
{
    for (const opt_group *g = c->groups; g && g->specs; g++) {
        if (g->title)
            fprintf(f, "%s:\n", g->title);
        for (const opt_spec *s = g->specs; s->name; s++)
            help_line(f, s);
        if (g->help_extra)
            g->help_extra(f);
    }
}
