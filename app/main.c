/*
 * The capsule command: a table of subcommands. With no subcommand on a terminal it starts
 * the explorer (the "tui" entry); otherwise it prints the list of subcommands.
 */
#include "cli.h"
#include "commands.h"

#include <locale.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

typedef struct command {
    const char *name;
    int (*fn)(int argc, char **argv);
    const char *summary;
} command;

static const command commands[] = {
    {"run", cmd_run, "integrate one parameter set and print its steady state"},
    {"sweep", cmd_sweep, "steady states over a range of one parameter"},
    {"presets", cmd_presets, "list the shipped presets and your own"},
    {"replay", cmd_replay, "play a preset's recorded timeline of changes off-screen"},
    {"info", cmd_info, "equilibria, harmonic balance and conversions for one parameter set"},
    {"figure", cmd_figure, "one figure (PNG, SVG or PDF) of an analysis"},
    {"report", cmd_report, "the paper's figures and an index, in one directory"},
    {"map", cmd_map, "average progression over a grid of two parameters (CSV, PNG)"},
    {"bench", cmd_bench, "time one steady-state run (integration cost per run)"},
    {"tui", cmd_tui, "the live explorer (the default on a terminal)"},
};

static const command *find(const char *name)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(commands[i].name, name) == 0)
            return &commands[i];
    return NULL;
}

static void usage(FILE *f)
{
    fputs("usage: capsule COMMAND [options]   (capsule COMMAND --help for its options)\n"
          "The vibro-driven capsule robot of Liu, Yu & Cang (2018), with exact stick-slip.\n\n"
          "Commands:\n",
          f);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
}

int main(int argc, char **argv)
{
    setlocale(LC_CTYPE, "");
    if (argc < 2) {
        const command *tui = find("tui");
        if (tui && isatty(0) && isatty(1))
            return tui->fn(argc - 1 + 1, (char *[]){"tui", NULL});
        usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return EXIT_OK;
    }
    const command *c = find(argv[1]);
    if (!c) {
        cli_error("unknown command '%s' (try capsule --help)", argv[1]);
        return EXIT_USAGE;
    }
    return c->fn(argc - 1, argv + 1);
}
