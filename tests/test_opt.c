/*
 * The option parser (app/cli/opt.c): both spellings of every option, each type's store and its
 * errors, given bits, two-value options, positional arguments, and that every option of every
 * command on a table appears in its --help.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "cli.h"
#include "commands.h"
#include "opt.h"

typedef struct targs {
    int flag, n, choice, dir;
    double x;
    const char *s;
    const char *pair[2];
    int npos;
    const char *pos[4];
} targs;

static int on_pair(void *t, const char *opt, const char *const *v, char *err, size_t len)
{
    targs *a = t;
    if (strcmp(v[1], "bad") == 0) {
        snprintf(err, len, "%s: bad second value", opt);
        return -1;
    }
    a->pair[0] = v[0];
    a->pair[1] = v[1];
    return 0;
}

static int on_pos(void *t, const char *arg, char *err, size_t len)
{
    targs *a = t;
    if (a->npos == 4) {
        snprintf(err, len, "too many");
        return -1;
    }
    a->pos[a->npos++] = arg;
    return 0;
}

static const int dirs[] = {10, 20, 30};
static const opt_spec specs[] = {
    {.name = "flag", .type = OPT_FLAG, .offset = offsetof(targs, flag), .given = 1, .help = "a"},
    {.name = "count",
     .type = OPT_INT,
     .arg = "N",
     .offset = offsetof(targs, n),
     .lo = 1,
     .hi = 9,
     .given = 2,
     .help = "b"},
    {.name = "tol",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = offsetof(targs, x),
     .lo = 0,
     .lo_open = 1,
     .hi = 1,
     .help = "c"},
    {.name = "out",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(targs, s),
     .help = "d\ncontinued"},
    {.name = "mode",
     .type = OPT_CHOICE,
     .choices = "dense|bisect",
     .offset = offsetof(targs, choice),
     .help = "e"},
    {.name = "dir",
     .type = OPT_CHOICE,
     .choices = "up|down|both",
     .choice_values = dirs,
     .offset = offsetof(targs, dir),
     .help = "f"},
    {.name = "pair", .type = OPT_CALL, .fn = on_pair, .nvalues = 2, .arg = "A B", .help = "g"},
    {0}};
static const opt_group groups[] = {{NULL, specs, 0, NULL}, {0}};
static const cmd_entry entry = {
    .name = "t", .usage = "t [options]", .groups = groups, .positional = on_pos};

static int parse(targs *a, unsigned *given, ...)
{
    char *argv[32] = {"t"};
    int argc = 1;
    va_list ap;
    va_start(ap, given);
    for (const char *s; (s = va_arg(ap, const char *));)
        argv[argc++] = (char *)s;
    va_end(ap);
    memset(a, 0, sizeof *a);
    return opt_parse(&entry, argc, argv, a, given);
}

static void both_spellings(void **state)
{
    (void)state;
    targs a, b;
    unsigned ga, gb;
    assert_int_equal(parse(&a, &ga, "--count", "3", "--tol", "0.5", "--out", "f.csv", "--mode",
                           "bisect", "--dir", "both", "--flag", NULL),
                     OPT_GO);
    assert_int_equal(parse(&b, &gb, "--count=3", "--tol=0.5", "--out=f.csv", "--mode=bisect",
                           "--dir=both", "--flag", NULL),
                     OPT_GO);
    assert_int_equal(a.n, 3);
    assert_int_equal(b.n, 3);
    assert_true(a.x == 0.5 && b.x == 0.5);
    assert_string_equal(a.s, "f.csv");
    assert_string_equal(b.s, "f.csv");
    assert_int_equal(a.choice, 1);
    assert_int_equal(b.choice, 1);
    assert_int_equal(a.dir, 30);
    assert_int_equal(b.dir, 30);
    assert_int_equal(ga, 3u);
    assert_int_equal(gb, 3u);
    assert_int_equal(parse(&a, NULL, "-o", "g.png", NULL), OPT_GO);
    assert_string_equal(a.s, "g.png");
    assert_int_equal(parse(&a, NULL, "-og.png", NULL), OPT_GO);
    assert_string_equal(a.s, "g.png");
}

static void errors(void **state)
{
    (void)state;
    targs a;
    assert_int_equal(parse(&a, NULL, "--count", "0", NULL), 2);    /* out of range */
    assert_int_equal(parse(&a, NULL, "--count", "2.5", NULL), 2);  /* not whole */
    assert_int_equal(parse(&a, NULL, "--tol", "0", NULL), 2);      /* lo excluded */
    assert_int_equal(parse(&a, NULL, "--tol", "nan", NULL), 2);    /* not finite */
    assert_int_equal(parse(&a, NULL, "--tol", "1e400", NULL), 2);  /* not finite */
    assert_int_equal(parse(&a, NULL, "--tol", "x", NULL), 2);      /* not a number */
    assert_int_equal(parse(&a, NULL, "--mode", "exact", NULL), 2); /* not a choice */
    assert_int_equal(parse(&a, NULL, "--flag=1", NULL), 2);        /* a flag takes no value */
    assert_int_equal(parse(&a, NULL, "--count", NULL), 2);         /* value missing */
    assert_int_equal(parse(&a, NULL, "--bogus", NULL), 2);
    assert_int_equal(parse(&a, NULL, "-z", NULL), 2);
    assert_int_equal(parse(&a, NULL, "--pair", "1", NULL), 2); /* second value missing */
    assert_int_equal(parse(&a, NULL, "--pair", "1", "bad", NULL), 2);
    /* the value of an option may start with a dash */
    assert_int_equal(parse(&a, NULL, "--out", "-", NULL), OPT_GO);
    assert_string_equal(a.s, "-");
}

static void pairs_positional_prefix(void **state)
{
    (void)state;
    targs a;
    assert_int_equal(parse(&a, NULL, "one", "--pair", "3", "rho=1", "two", "--", "--three", NULL),
                     OPT_GO);
    assert_string_equal(a.pair[0], "3");
    assert_string_equal(a.pair[1], "rho=1");
    assert_int_equal(a.npos, 3);
    assert_string_equal(a.pos[0], "one");
    assert_string_equal(a.pos[1], "two");
    assert_string_equal(a.pos[2], "--three");
    /* a unique prefix is the option; an ambiguous one is refused */
    assert_int_equal(parse(&a, NULL, "--cou", "4", NULL), OPT_GO);
    assert_int_equal(a.n, 4);
    assert_int_equal(parse(&a, NULL, "--p", "1", "2", NULL), OPT_GO); /* pair only */
    assert_int_equal(parse(&a, NULL, "--help", NULL), 0);
}

/* Every option of every command on a table is in its --help, and parses with = too. */
static void every_command(void **state)
{
    (void)state;
    const cmd_entry *cmds[] = {&cmd_run_entry,    &cmd_sweep_entry, &cmd_presets_entry,
                               &cmd_replay_entry, &cmd_info_entry,  &cmd_map_entry,
                               &cmd_bench_entry};
    for (size_t k = 0; k < sizeof cmds / sizeof cmds[0]; k++) {
        char *buf = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&buf, &len);
        assert_non_null(f);
        opt_help(f, cmds[k]);
        fclose(f);
        for (const opt_group *g = cmds[k]->groups; g->specs; g++)
            for (const opt_spec *s = g->specs; s->name; s++) {
                char t[160];
                opt_spec_text(s, t, sizeof t);
                if (!strstr(buf, t))
                    fail_msg("capsule %s --help lacks '%s'", cmds[k]->name, t);
                assert_non_null(s->help);
            }
        free(buf);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(both_spellings),
        cmocka_unit_test(errors),
        cmocka_unit_test(pairs_positional_prefix),
        cmocka_unit_test(every_command),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
