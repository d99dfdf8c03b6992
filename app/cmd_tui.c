/*
 * capsule tui: the command's entry point. Reads the run options (cli.h) and the explorer's
 * own, checks that there is a terminal, hands a tui_config to the session (tui_run.c) and
 * turns what it reports into words and an exit status. --help lists the keys from the key
 * table (tui_keys.c), as the ? overlay does.
 */
#include "cli.h"
#include "commands.h"
#include "tui_keys.h"
#include "tui_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void help_text(FILE *f)
{
    fputs("usage: capsule tui [run options] [--speed N|max] [--fps N] [--ascii] [--mono]\n"
          "       capsule tui --bench SECONDS [run options]\n"
          "The live explorer: integrates the capsule while you change its parameters.\n"
          "Press ? inside for the keys (listed below).\n"
          "  --speed N|max   initial speed: multiple of real time (1, 2, 4, ... 1024) or max\n"
          "  --fps N         frame rate (default 60)\n"
          "  --ascii         ASCII borders and plots even in a UTF-8 locale\n"
          "  --mono          no colours\n"
          "  --bench SECONDS run the frame loop headless (a virtual 120x36 screen) and print\n"
          "                  frames per second and the CPU share at the chosen speed\n",
          f);
    cli_run_help(f);
    size_t n;
    const char *const *lines = tui_help_lines(&n);
    fputs("\nInside:\n", f);
    for (size_t i = 1; i < n; i++)
        fprintf(f, "  %s\n", lines[i]);
}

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

int cmd_tui(int argc, char **argv)
{
    cli_run r;
    cli_run_init(&r);
    double bench = 0, fps = 60;
    int speed = -1, force_ascii = 0, mono = 0;
    for (int i = 1; i < argc; i++) {
        int k = cli_run_option(argc, argv, &i, &r);
        if (k < 0) {
            cli_run_free(&r);
            return EXIT_USAGE;
        }
        if (k > 0)
            continue;
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help_text(stdout);
            cli_run_free(&r);
            return EXIT_OK;
        } else if (strcmp(a, "--bench") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_double("--bench", v, &bench) || !(bench > 0)) {
                if (v && !(bench > 0))
                    cli_error("--bench: '%s' is not a positive number of seconds", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--fps") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_double("--fps", v, &fps) || !(fps >= 1 && fps <= 240)) {
                if (v)
                    cli_error("--fps: '%s' must be between 1 and 240", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--speed") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v) {
                cli_run_free(&r);
                return EXIT_USAGE;
            }
            speed = parse_speed(v);
            if (speed < 0) {
                cli_error("--speed: '%s' is not one of 1 2 4 ... 1024 max", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--ascii") == 0) {
            force_ascii = 1;
        } else if (strcmp(a, "--mono") == 0) {
            mono = 1;
        } else {
            cli_error("tui: unknown option '%s' (try capsule tui --help)", a);
            cli_run_free(&r);
            return EXIT_USAGE;
        }
    }
    if (cli_run_finish(&r)) {
        cli_run_free(&r);
        return EXIT_USAGE;
    }
    if (bench <= 0 && (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))) {
        cli_error("tui: the explorer needs a terminal (stdin and stdout are not both one); "
                  "try `capsule run` for text output");
        cli_run_free(&r);
        return EXIT_FAIL;
    }
    tui_config c;
    memset(&c, 0, sizeof c);
    c.p = r.p;
    c.opt = r.rc.opt;
    c.name = r.have_preset ? r.ps.name : r.nsets ? "custom" : "table1-ps1";
    c.ps = r.have_preset ? &r.ps : NULL;
    c.transient = r.rc.transient;
    c.periods = r.rc.periods;
    int cores = cli_cores();
    c.threads = cores > 1 ? cores - 1 : 1;
    c.speed = speed;
    c.fps = fps;
    c.bench = bench;
    c.ascii = force_ascii;
    c.mono = mono;
    tui_outcome o;
    char err[256];
    int rc = tui_run(&c, &o, err, sizeof err);
    cli_run_free(&r);
    if (rc != 0) {
        cli_error("tui: %s", err);
        return EXIT_FAIL;
    }
    if (bench > 0)
        printf("tui bench: %.1f s on a %dx%d screen at speed %s: %.1f fps, CPU %.1f%% of one "
               "core, simulated %.2fx real time (tau %.1f)%s\n",
               o.wall, o.cols, o.rows, o.speed, o.frames / o.wall, 100 * o.cpu / o.wall, o.realtime,
               o.tau, o.stopped ? " -- the run stopped" : "");
    if (o.signal) {
        fprintf(stderr, "capsule: stopped by signal %d\n", o.signal);
        return 128 + o.signal;
    }
    return EXIT_OK;
}
