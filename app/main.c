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

static const cmd_entry *const commands[] = {
    &cmd_run_entry,    &cmd_sweep_entry,  &cmd_presets_entry, &cmd_replay_entry, &cmd_info_entry,
    &cmd_figure_entry, &cmd_report_entry, &cmd_map_entry,     &cmd_bench_entry,  &cmd_tui_entry,
};

static const cmd_entry *find(const char *name)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(commands[i]->name, name) == 0)
            return commands[i];
    return NULL;
}

static void usage(FILE *f)
{
    fputs("usage: capsule COMMAND [options]   (capsule COMMAND --help for its options)\n"
          "The vibro-driven capsule robot of Liu, Yu & Cang (2018), with exact stick-slip.\n\n"
          "Commands:\n",
          f);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-10s %s\n", commands[i]->name, commands[i]->summary);
}

int main(int argc, char **argv)
{
    setlocale(LC_CTYPE, "");
    if (argc < 2) {
        const cmd_entry *tui = find("tui");
        if (tui && isatty(0) && isatty(1))
            return tui->exec(argc - 1 + 1, (char *[]){"tui", NULL});
        usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return EXIT_OK;
    }
    const cmd_entry *c = find(argv[1]);
    if (!c) {
        cli_error("unknown command '%s' (try capsule --help)", argv[1]);
        return EXIT_USAGE;
    }
    return c->exec(argc - 1, argv + 1);
}
