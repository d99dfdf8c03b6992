/*
 * The explorer's run options, as the command line gave them and as its settings change them:
 * the run's own (a CLI_TASK_TRAJ command's: the drivers' tolerance, a fixed transient) and,
 * derived from the same options by the command line's rule (cli_task_config), those of one
 * value of a live sweep, one cell of the basins, one start of a continuation: what
 * capsule sweep would use with these options, so the explorer's sweep finds what it finds.
 * The work estimate of the command line, with its sentences, refuses what it would refuse.
 */
#ifndef CAPSULE_TUI_OPTS_H
#define CAPSULE_TUI_OPTS_H

#include <stddef.h>

#include "cli.h"
#include "tui_form.h"

typedef struct tui_opts {
    run_config rc;    /* the run options as given: the explorer's run and its transient */
    unsigned given;   /* CLI_GIVEN_* bits: what the command line (or the settings) set */
    const preset *ps; /* the preset given, or NULL (its tol and converge = no count) */
    int no_work_limit;
    int threads; /* of the background jobs */
} tui_opts;

/* From the parsed command line (cli_run_finish done, task CLI_TASK_TRAJ). */
void tui_opts_from_cli(const cli_run *r, int threads, tui_opts *o);
/* The run options of one swept value: capsule sweep's with the same options (no samples). */
void tui_opts_sweep_rc(const tui_opts *o, run_config *rc);
/* The live sweep of request q: capsule sweep's configuration with these options (its run
 * options from tui_opts_sweep_rc, every value's attractor), on o->threads threads. */
void tui_opts_sweep(const tui_opts *o, const tui_sweep_req *q, sweep_config *c);
/* The command line's view of the run options with parameters p and the sweep range param
 * from..to (for the continuation's and curves' own configurations and work limits in
 * app/cli): cli_run_init'd, free with cli_run_free. */
void tui_opts_cli_run(const tui_opts *o, const capsule_params *p, int param, double from, double to,
                      cli_run *r);
/* Would capsule run with these options refuse parameters p (its work estimate, its step
 * check)? 0, or -1 with its sentence in msg. */
int tui_opts_run_work(const tui_opts *o, const capsule_params *p, char *msg, size_t len);
/* Would capsule sweep refuse sweep c from base? 0, or -1 with its sentence. */
int tui_opts_sweep_work(const tui_opts *o, const capsule_params *base, const sweep_config *c,
                        char *msg, size_t len);

#endif
