/* capsule continue --param2 (cmd_curves.c): the two-parameter continuation's command. */
#ifndef CAPSULE_CMD_CURVES_H
#define CAPSULE_CMD_CURVES_H

#include "curve_cli.h"

/* What cmd_continue parsed. */
typedef struct cmd_curves_args {
    const cli_run *r;         /* run options, --param, --from, --to */
    const cont_cli_opts *o;   /* --period, --max-points, ... */
    const curve_cli_opts *co; /* --param2, --from2, --to2, --curve */
    int json, summary;
    const char *csv;
} cmd_curves_args;

/* Check the two-parameter options, run, print; the exit code. */
int cmd_continue_curves(const cmd_curves_args *a);

#endif
