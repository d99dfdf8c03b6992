/* The capsule subcommands: each lives in app/cmd/cmd_<name>.c and is one cmd_entry (opt.h): its
 * name, summary, option tables and function. The function takes the arguments after
 * `capsule` (argv[0] is the subcommand's name) and returns the exit code. The table of them
 * (app/cmd/commands.c) is what `capsule --help`, the man page and the shell completion read. */
#ifndef CAPSULE_COMMANDS_H
#define CAPSULE_COMMANDS_H

#include "cont_cli.h"
#include "opt.h"

#include <stdio.h>

extern const cmd_entry cmd_run_entry;
extern const cmd_entry cmd_sweep_entry;
extern const cmd_entry cmd_presets_entry;
extern const cmd_entry cmd_replay_entry;
extern const cmd_entry cmd_info_entry;
extern const cmd_entry cmd_stability_entry;
extern const cmd_entry cmd_lyapunov_entry;
extern const cmd_entry cmd_continue_entry;
extern const cmd_entry cmd_figure_entry;
extern const cmd_entry cmd_report_entry;
extern const cmd_entry cmd_map_entry;
extern const cmd_entry cmd_basins_entry;
extern const cmd_entry cmd_optimize_entry;
extern const cmd_entry cmd_bench_entry;
extern const cmd_entry cmd_tui_entry;
extern const cmd_entry cmd_version_entry;
/* Hidden (not listed; main() finds them): the man page and the completion. */
extern const cmd_entry cmd_manpage_entry;
extern const cmd_entry cmd_complete_entry;

/* The listed commands, in the order `capsule --help` shows them. */
size_t commands_count(void);
/* Listed command i (< commands_count()). */
const cmd_entry *commands_at(size_t i);
/* A listed command by name; NULL if there is none. */
const cmd_entry *commands_find(const char *name);
/* The text of `capsule --help`: the usage line and every listed command with its summary. */
void commands_usage(FILE *f);
/* The full --help text of c, from its option tables (opt_help): malloc'ed, NUL-ended; NULL
 * when out of memory. */
char *commands_help_text(const cmd_entry *c);
/* What `capsule NAME ARG --help` prints (figure KIND --help: that kind's options), captured
 * from its stdout: as above, NULL too when it could not be captured. */
char *commands_help_text_of(const cmd_entry *c, const char *arg);
/* The version: `git describe` of the source tree at build time, else its VERSION file. */
const char *version_string(void);
/* The date of that version (YYYY-MM-DD), or "" if unknown. */
const char *version_date(void);

int cmd_run(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_presets(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_info(int argc, char **argv);
int cmd_stability(int argc, char **argv);
int cmd_lyapunov(int argc, char **argv);
int cmd_continue(int argc, char **argv);
/* capsule continue's prologue alone (the options, preset, --set and every check; no run), for
 * its fuzzer: OPT_GO with the final parameters, range and continuation options, else the exit
 * code. */
int cmd_continue_check(int argc, char **argv, capsule_params *p, sweep_config *sw,
                       cont_cli_opts *o);
int cmd_figure(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_tui(int argc, char **argv);
int cmd_map(int argc, char **argv);
int cmd_basins(int argc, char **argv);
int cmd_optimize(int argc, char **argv);
int cmd_version(int argc, char **argv);

#endif
