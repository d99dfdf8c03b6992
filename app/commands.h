/* The capsule subcommands: each lives in app/cmd_<name>.c and is one cmd_entry (opt.h): its
 * name, summary, option tables and function. The function takes the arguments after
 * `capsule` (argv[0] is the subcommand's name) and returns the exit code. */
#ifndef CAPSULE_COMMANDS_H
#define CAPSULE_COMMANDS_H

#include "opt.h"

extern const cmd_entry cmd_run_entry;
extern const cmd_entry cmd_sweep_entry;
extern const cmd_entry cmd_presets_entry;
extern const cmd_entry cmd_replay_entry;
extern const cmd_entry cmd_info_entry;
extern const cmd_entry cmd_figure_entry;
extern const cmd_entry cmd_report_entry;
extern const cmd_entry cmd_map_entry;
extern const cmd_entry cmd_bench_entry;
extern const cmd_entry cmd_tui_entry;

int cmd_run(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_presets(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_info(int argc, char **argv);
int cmd_figure(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_tui(int argc, char **argv);
int cmd_map(int argc, char **argv);

#endif
