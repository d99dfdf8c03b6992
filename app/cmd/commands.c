/*
 * The table of capsule's subcommands, and what is read from it: the list `capsule --help`
 * prints, the look-up by name that main() does, and each command's help text, made from its
 * option tables (opt_help). The man page (app/cmd/manpage.c) and the shell completion
 * (app/cmd/complete.c) iterate the same table and each entry's option groups, so a command or
 * an option added to its table appears in both; they are commands too, but hidden: main()
 * lists them itself, so that this file does not depend on the files that depend on it.
 *
 * The help of `capsule figure KIND`, whose options depend on the kind, is what that command
 * prints, captured from its stdout (commands_help_text_of).
 */
#include "commands.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const cmd_entry *const listed[] = {
    &cmd_run_entry,      &cmd_sweep_entry,     &cmd_presets_entry,  &cmd_replay_entry,
    &cmd_info_entry,     &cmd_stability_entry, &cmd_lyapunov_entry, &cmd_continue_entry,
    &cmd_figure_entry,   &cmd_report_entry,    &cmd_map_entry,      &cmd_basins_entry,
    &cmd_optimize_entry, &cmd_bench_entry,     &cmd_tui_entry,      &cmd_version_entry,
};

#define NLISTED (sizeof listed / sizeof listed[0])

size_t commands_count(void)
{
    return NLISTED;
}

const cmd_entry *commands_at(size_t i)
{
    return i < NLISTED ? listed[i] : NULL;
}

const cmd_entry *commands_find(const char *name)
{
    for (size_t i = 0; i < NLISTED; i++)
        if (strcmp(listed[i]->name, name) == 0)
            return listed[i];
    return NULL;
}

void commands_usage(FILE *f)
{
    fputs("usage: capsule COMMAND [options]   (capsule COMMAND --help for its options)\n"
          "The vibro-driven capsule robot of Liu, Yu & Cang (2018), with exact stick-slip.\n\n"
          "Commands:\n",
          f);
    for (size_t i = 0; i < NLISTED; i++)
        fprintf(f, "  %-10s %s\n", listed[i]->name, listed[i]->summary);
}

/* Run `capsule NAME ARG --help` with stdout going to a temporary file, and read that back. */
static char *captured_help(const cmd_entry *c, const char *arg)
{
    FILE *tmp = tmpfile();
    if (!tmp)
        return NULL;
    fflush(stdout);
    int saved = dup(STDOUT_FILENO);
    if (saved < 0 || dup2(fileno(tmp), STDOUT_FILENO) < 0) {
        if (saved >= 0)
            close(saved);
        fclose(tmp);
        return NULL;
    }
    char *argv[] = {(char *)c->name, (char *)arg, "--help", NULL};
    c->exec(3, argv);
    fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
    long n = ftell(tmp);
    char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (buf) {
        rewind(tmp);
        size_t got = fread(buf, 1, (size_t)n, tmp);
        buf[got] = '\0';
    }
    fclose(tmp);
    return buf;
}

char *commands_help_text(const cmd_entry *c)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return NULL;
    opt_help(f, c);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

char *commands_help_text_of(const cmd_entry *c, const char *arg)
{
    return captured_help(c, arg);
}
