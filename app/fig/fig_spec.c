/*
 * A figure asked for by value (fig.h, fig_spec): the options of capsule figure KIND that it
 * gives, set into a fig_options as the command's parse sets them (the run options through
 * cli_run_preset and cli_run_add_set, the sweep and the grid as values, the given bits the
 * parse would set) in the figure's own prologue (fig_start, where the parse would be), and
 * written back as the command line that makes the same figure alone:
 * the options in one fixed order, each number in the fewest digits that read back as the same
 * double, a word in single quotes where a POSIX shell would split or expand it. capsule report
 * makes its figures this way, so what its index shows is what it ran, and a preset path with a
 * space in it is one word, never split.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The preset of s, or the caller's in its place (a spec without one keeps none). */
static const char *preset_of(const fig_spec *s, const char *preset)
{
    return s->preset && preset ? preset : s->preset;
}

/* The spec's options into o, in the prologue where the parse would set them (apply). */
static int apply_spec(fig_options *o)
{
    const fig_spec *s = o->spec;
    const fig_kind *k = o->kind;
    cli_run *r = &o->q.r;
    char err[600];
    const char *ps = preset_of(s, o->spec_preset);
    if (ps && cli_run_preset(r, ps, err, sizeof err) != 0) {
        cli_error("figure %s: --preset %s: %s", k->name, ps, err);
        return -1;
    }
    for (int i = 0; i < FIG_SPEC_SETS && s->set[i]; i++)
        if (cli_run_add_set(r, s->set[i], err, sizeof err) != 0) {
            cli_error("figure %s: --set: %s", k->name, err);
            return -1;
        }
    for (int i = 0; i < o->spec_nsets; i++)
        if (cli_run_add_set(r, o->spec_sets[i], err, sizeof err) != 0) {
            cli_error("figure %s: --set: %s", k->name, err);
            return -1;
        }
    if (s->param) {
        int p = params_find(s->param);
        if (p < 0 || params_info((size_t)p)->kind == PK_CHOICE) {
            cli_error("figure %s: --param: '%s' is not a numeric parameter", k->name, s->param);
            return -1;
        }
        r->sw.param = p;
        r->have_sweep_param = 1;
    }
    if (s->steps > 0) {
        r->sw.from = s->from;
        r->sw.to = s->to;
        r->sw.steps = s->steps;
    }
    if (s->direction) {
        r->sw.direction = s->direction;
        r->given |= CLI_GIVEN_DIR;
    }
    if (s->ic_follow) {
        r->sw.ic = SWEEP_FOLLOW;
        r->given |= CLI_GIVEN_IC;
    }
    memcpy(o->q.values, s->values, sizeof o->q.values);
    o->q.nvalues = s->nvalues;
    const fig_spec_axis *ax[2] = {&s->x, &s->y};
    map_axis *qa[2] = {&o->q.x, &o->q.y};
    for (int a = 0; a < 2; a++) {
        if (!ax[a]->param)
            continue;
        int p = params_find(ax[a]->param);
        if (p < 0) {
            cli_error("figure %s: --%c: unknown parameter '%s'", k->name, "xy"[a], ax[a] -> param);
            return -1;
        }
        *qa[a] = (map_axis){p, ax[a]->from, ax[a]->to, ax[a]->n};
        r->given |= a ? CLI_GIVEN_Y : CLI_GIVEN_X;
    }
    if (s->run) {
        r->rc.transient = s->transient;
        r->rc.periods = s->periods;
        r->given |= CLI_GIVEN_TRANSIENT | CLI_GIVEN_PERIODS;
    }
    o->q.follow = s->follow;
    o->q.cont_mirror = s->mirror;
    o->q.xscale = s->xscale;
    return 0;
}

int fig_spec_options(const fig_spec *s, const char *preset, char *const *sets, int nsets,
                     const char *out, fig_options *o)
{
    memset(o, 0, sizeof *o);
    cli_run_init(&o->q.r);
    const fig_kind *k = fig_kind_find(s->kind);
    if (!k) {
        cli_error("figure: unknown kind '%s'", s->kind);
        return -1;
    }
    cli_run_free(&o->q.r);
    o->apply = apply_spec;
    o->spec = s;
    o->spec_preset = preset;
    o->spec_sets = sets;
    o->spec_nsets = nsets;
    o->out = out;
    char name[64];
    snprintf(name, sizeof name, "figure %s", k->name);
    opt_group groups[FIG_GROUPS];
    fig_kind_groups(k, groups);
    cmd_entry e = {.name = name, .usage = name, .about = "", .groups = groups};
    char *argv[] = {name, NULL};
    return fig_start(k, &e, 1, argv, o) == OPT_GO ? 0 : -1;
}

/* v in the fewest significant digits that read back as v: 0.05, 3.14159265, 146. */
static const char *num(double v, char *b, size_t len)
{
    for (int d = 1; d <= 17; d++) {
        snprintf(b, len, "%.*g", d, v);
        if (strtod(b, NULL) == v)
            break;
    }
    return b;
}

/* " --opt WORD", the word in single quotes when a shell would split or expand it. */
static void put_word(FILE *f, const char *opt, const char *w)
{
    int plain = *w != '\0';
    for (const char *c = w; *c; c++)
        plain &=
            !!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./:=,+-", *c);
    fprintf(f, " %s ", opt);
    if (plain) {
        fputs(w, f);
        return;
    }
    fputc('\'', f);
    for (const char *c = w; *c; c++)
        if (*c == '\'')
            fputs("'\\''", f);
        else
            fputc(*c, f);
    fputc('\'', f);
}

char *fig_spec_command(const fig_spec *s, const char *preset, char *const *sets, int nsets)
{
    char *buf = NULL, a[32], b[32];
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return NULL;
    fputs(s->kind, f);
    const char *ps = preset_of(s, preset);
    if (ps)
        put_word(f, "--preset", ps);
    for (int i = 0; i < FIG_SPEC_SETS && s->set[i]; i++)
        put_word(f, "--set", s->set[i]);
    if (s->param)
        put_word(f, "--param", s->param);
    if (s->steps > 0)
        fprintf(f, " --from %s --to %s --steps %d", num(s->from, a, sizeof a),
                num(s->to, b, sizeof b), s->steps);
    if (s->direction)
        fprintf(f, " --direction %s",
                s->direction == SWEEP_BOTH   ? "both"
                : s->direction == SWEEP_DOWN ? "down"
                                             : "up");
    if (s->ic_follow)
        fputs(" --ic follow", f);
    for (int i = 0; i < s->nvalues; i++)
        fprintf(f, "%s%s", i ? "," : " --values ", num(s->values[i], a, sizeof a));
    const fig_spec_axis *ax[2] = {&s->x, &s->y};
    for (int i = 0; i < 2; i++)
        if (ax[i]->param)
            fprintf(f, " --%c %s:%s:%s:%d", "xy"[i], ax[i] -> param, num(ax[i]->from, a, sizeof a),
                    num(ax[i]->to, b, sizeof b), ax[i] -> n);
    if (s->run)
        fprintf(f, " --transient %d --periods %d", s->transient, s->periods);
    if (s->follow)
        fputs(" --follow", f);
    if (s->mirror)
        fputs(" --mirror", f);
    if (s->xscale)
        fprintf(f, " --xscale %s", s->xscale == FIG_XSCALE_LOG ? "log" : "linear");
    for (int i = 0; i < nsets; i++)
        put_word(f, "--set", sets[i]);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}
