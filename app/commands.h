/* The capsule subcommands: each lives in app/cmd_<name>.c (or app/<name>.c) and takes the
 * arguments after the subcommand name (argv[0] is the subcommand). Returns the exit code. */
#ifndef CAPSULE_COMMANDS_H
#define CAPSULE_COMMANDS_H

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
