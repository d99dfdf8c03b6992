/*
 * capsule tui: the command's entry point. Its options are a table (opt.h) on top of the run
 * options (cli.h); it checks that there is a terminal, hands a tui_config to the session
 * (tui_run.c) and turns what it reports into words and an exit status. --help lists the keys
 * from the key table (tui_keys.c), as the ? overlay does.
 */
#include "cli.h"
#include "commands.h"
#include "tui_keys.h"
#include "tui_run.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct tui_args {
    cli_run r;
    double bench, fps;
    int speed; /* index into the speed table, -1: the default */
    int ascii, mono;
} tui_args;

/* --speed: "8", "8x" or "max"; the index into the speed table, or -1. */
static int parse_speed(const char *v)
{
    int speed = -1;
    for (int s = 0; s < TUI_NSPEEDS; s++) {
        char lab[16];
        tui_speed_label(s, lab, sizeof lab);
        if (strcmp(v, lab) == 0 ||
            (lab[strlen(lab) - 1] == 'x' && strncmp(v, lab, strlen(lab) - 1) == 0 &&
             strlen(v) == strlen(lab) - 1))
            speed = s;
    }
    return speed;
}

static int opt_speed(void *target, const char *opt, const char *const *values, char *err,
                     size_t errlen)
{
    tui_args *a = target;
    a->speed = parse_speed(values[0]);
    if (a->speed < 0) {
        snprintf(err, errlen, "%s: '%s' is not one of 1/8 1/4 1/2 1 2 4 ... 1024 max", opt,
                 values[0]);
        return -1;
    }
    return 0;
}

static const opt_spec tui_specs[] = {
    {.name = "speed",
     .type = OPT_CALL,
     .arg = "N|max",
     .fn = opt_speed,
     .nvalues = 1,
     .help = "initial speed: multiple of real time (1, 2, 4, ... 1024) or max"},
    {.name = "fps",
     .type = OPT_DOUBLE,
     .arg = "N",
     .offset = offsetof(tui_args, fps),
     .lo = 1,
     .hi = 240,
     .help = "frame rate (default 60)"},
    {.name = "ascii",
     .type = OPT_FLAG,
     .offset = offsetof(tui_args, ascii),
     .help = "ASCII borders and plots even in a UTF-8 locale"},
    {.name = "mono", .type = OPT_FLAG, .offset = offsetof(tui_args, mono), .help = "no colours"},
    {.name = "bench",
     .type = OPT_DOUBLE,
     .arg = "SECONDS",
     .offset = offsetof(tui_args, bench),
     .lo = 0,
     .lo_open = 1,
     .hi = HUGE_VAL,
     .help = "run the frame loop headless (a virtual 120x36 screen) and print\n"
             "frames per second and the CPU share at the chosen speed"},
    {0}};

static const opt_group tui_groups[] = {
    {NULL, tui_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(tui_args, r), cli_run_help_extra},
    {0}};

/* After the options in --help: the keys, from the key table. */
static void help_keys(FILE *f)
{
    size_t n;
    const char *const *lines = tui_help_lines(&n);
    fputs("\nInside:\n", f);
    for (size_t i = 1; i < n; i++)
        fprintf(f, "  %s\n", lines[i]);
}

const cmd_entry cmd_tui_entry = {
    .name = "tui",
    .summary = "the live explorer (the default on a terminal)",
    .usage = "tui [run options] [--speed N|max] [--fps N] [--ascii] [--mono]\n"
             "       capsule tui --bench SECONDS [run options]",
    .about = "The live explorer: integrates the capsule while you change its parameters.\n"
             "Press ? inside for the keys (listed below).",
    .groups = tui_groups,
    .help_tail = help_keys,
    .exec = cmd_tui,
};

static const cli_command tui_command = {
    .entry = &cmd_tui_entry,
    .run = offsetof(tui_args, r),
    .task = CLI_TASK_TRAJ,
    .flags = CLI_WORK_RUN, /* what capsule run refuses (nu = 1e6) is refused at the start too */
};

int cmd_tui(int argc, char **argv)
{
    tui_args a = {.fps = 60, .speed = -1};
    int rc = cli_start(&tui_command, argc, argv, &a);
    if (rc != OPT_GO)
        goto out;
    rc = EXIT_FAIL;
    if (a.bench <= 0 && (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))) {
        cli_error("tui: the explorer needs a terminal (stdin and stdout are not both one); "
                  "try `capsule run` for text output");
        goto out;
    }
    const cli_run *r = &a.r;
    tui_config c;
    memset(&c, 0, sizeof c);
    c.p = r->p;
    int cores = cli_cores();
    tui_opts_from_cli(r, cores > 1 ? cores - 1 : 1, &c.opts);
    c.name = r->have_preset ? r->ps.name : r->nsets ? "custom" : "table1-ps1";
    c.ps = r->have_preset ? &r->ps : NULL;
    c.speed = a.speed;
    c.fps = a.fps;
    c.bench = a.bench;
    c.ascii = a.ascii;
    c.mono = a.mono;
    tui_outcome o;
    char err[256];
    if (tui_run(&c, &o, err, sizeof err) != 0) {
        cli_error("tui: %s", err);
        goto out;
    }
    if (a.bench > 0)
        printf("tui bench: %.1f s on a %dx%d screen at speed %s: %.1f fps, CPU %.1f%% of one "
               "core, simulated %.2fx real time (tau %.1f)%s\n",
               o.wall, o.cols, o.rows, o.speed, o.frames / o.wall, 100 * o.cpu / o.wall, o.realtime,
               o.tau, o.stopped ? " -- the run stopped" : "");
    rc = EXIT_OK;
    if (o.signal) {
        fprintf(stderr, "capsule: stopped by signal %d\n", o.signal);
        rc = 128 + o.signal;
    }
out:
    cli_run_free(&a.r);
    return rc;
}
