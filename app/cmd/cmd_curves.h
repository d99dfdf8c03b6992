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

/* The checks of the two-parameter options and the work limit, once the run options are final
 * (the command's prepare): 0, or -1 with the error printed. */
int cmd_curves_prepare(const cmd_curves_args *a);
/* Run and print (the command's body); the exit code. */
int cmd_curves_body(const cmd_curves_args *a);

#endif
