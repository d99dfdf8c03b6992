/*
 * The capsule command: find the subcommand in the command table (app/cmd/commands.c) and run it.
 * With no subcommand on a terminal it starts the explorer (the "tui" entry); otherwise it
 * prints the list of subcommands. --version is `capsule version`. The hidden commands (the
 * man page and the shell completion, which read the command table) are looked up here.
 * Whatever the command, standard output is flushed and closed at the end and a write error
 * there (a full disk, a closed pipe) is reported and makes the exit status 1.
 */
#include "cli.h"
#include "commands.h"

#include <locale.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static const cmd_entry *const hidden[] = {&cmd_manpage_entry, &cmd_complete_entry};

static int dispatch(int argc, char **argv)
{
    setlocale(LC_CTYPE, "");
    if (argc < 2) {
        const cmd_entry *tui = commands_find("tui");
        if (tui && isatty(0) && isatty(1))
            return tui->exec(1, (char *[]){"tui", NULL});
        commands_usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        commands_usage(stdout);
        return EXIT_OK;
    }
    if (strcmp(argv[1], "--version") == 0)
        argv[1] = "version";
    const cmd_entry *c = commands_find(argv[1]);
    for (size_t i = 0; !c && i < sizeof hidden / sizeof hidden[0]; i++)
        if (strcmp(argv[1], hidden[i]->name) == 0)
            c = hidden[i];
    if (!c) {
        cli_error("unknown command '%s' (try capsule --help)", argv[1]);
        return EXIT_USAGE;
    }
    return c->exec(argc - 1, argv + 1);
}

int main(int argc, char **argv)
{
    cli_die_with_parent();
    return cli_close_stdout(dispatch(argc, argv));
}
