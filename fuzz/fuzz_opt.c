/*
 * libFuzzer harness for the option parser (app/cli/opt.c) on the tables every run command uses
 * (cli_run_specs, cli_sweep_specs) plus one of each other kind (a short string option, a
 * two-value call): the input is NUL-separated arguments. Whatever parses is finished as the
 * commands finish it (cli_run_finish: the preset, every --set, the derived-value and work
 * checks; cli_sweep_check for a sweep), and parameters that pass must validate. Run with
 * -close_fd_mask=3: the parser's messages go nowhere, libFuzzer's reports still show.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fuzz_input.h"
#include "status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct fuzz_args {
    cli_run r;
    const char *out;
    int flag;
    double pair[2];
} fuzz_args;

static int on_pair(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    fuzz_args *a = target;
    for (int k = 0; k < 2; k++)
        if (opt_double(opt, v[k], -1e9, 0, 1e9, &a->pair[k]))
            return -1;
    (void)err;
    (void)len;
    return 0;
}

static const opt_spec own_specs[] = {
    {.name = "output",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(fuzz_args, out),
     .help = "a file"},
    {.name = "flag", .type = OPT_FLAG, .offset = offsetof(fuzz_args, flag), .help = "a flag"},
    {.name = "pair",
     .type = OPT_CALL,
     .fn = on_pair,
     .nvalues = 2,
     .arg = "A B",
     .help = "two numbers"},
    {0}};

static const opt_group groups[] = {{NULL, own_specs, 0, NULL},
                                   {"Run options", cli_run_specs, offsetof(fuzz_args, r), NULL},
                                   {"Sweep options", cli_sweep_specs, offsetof(fuzz_args, r), NULL},
                                   {0}};

static int fuzz_exec(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return 0;
}

static const cmd_entry entry = {
    .name = "fuzz", .summary = "", .usage = "fuzz", .groups = groups, .exec = fuzz_exec};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf, *argv[FUZZ_MAXARGS + 2];
    int argc = fuzz_argv(data, size, "fuzz", &buf, argv);
    if (!argc)
        return 0;
    fuzz_args a;
    memset(&a, 0, sizeof a);
    cli_run_init(&a.r);
    if (opt_parse(&entry, argc, argv, &a, &a.r.given) == OPT_GO && cli_run_finish(&a.r) == 0) {
        char err[400];
        if (params_validate(&a.r.p, err, sizeof err) != CAP_OK) {
            fprintf(stderr, "finished parameters do not validate: %s\n", err);
            abort();
        }
        if (a.r.have_sweep_param && a.r.sw.steps > 0 && !isnan(a.r.sw.from) && !isnan(a.r.sw.to))
            cli_sweep_check(&a.r);
    }
    cli_run_free(&a.r);
    free(buf);
    return 0;
}
