/*
 * The two-parameter continuation as the command line runs it (capsule continue --param2, the
 * curves figure; the report and the explorer call it too): the steady state of a run at P =
 * --from and the start value of Q, then core/curve.c from there.
 */
#ifndef CAPSULE_CURVE_CLI_H
#define CAPSULE_CURVE_CLI_H

#include <stddef.h>

#include "cli.h"
#include "cont_cli.h"
#include "curve.h"

/* What the two-parameter options set beyond the continuation's. */
typedef struct curve_cli_opts {
    int param2;        /* --param2 NAME: Q's index, -1: none */
    double from2, to2; /* --from2, --to2 */
    int curve;         /* --curve KIND: only the curve of the first point of this kind; -1: all */
} curve_cli_opts;

/* The value of Q the branch in P is followed at: r's own value of Q (the preset's or --set's)
 * when it lies between from2 and to2, else from2. */
double curve_cli_start2(const cli_run *r, const curve_cli_opts *co);
/* The configuration of the whole continuation for period K (the explorer's curves use it). */
void curve_cli_config(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co, int K,
                      curve_config *c);

/* The work limit for the whole of it (curve_work_estimate): 0, or -1 with the message in msg
 * (curve_cli_work_text) or printed, the run at the start checked too (curve_cli_work_check). */
int curve_cli_work_text(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co,
                        char *msg, size_t len);
int curve_cli_work_check(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co);

/*
 * Run r->p's steady state at P = --from, Q = curve_cli_start2, then the branch in P and the
 * curves in (P, Q). cancel (may be NULL) is asked after every point. Returns CAP_OK, or a status
 * with one sentence in err.
 */
int curve_cli_run(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co,
                  curve_progress cancel, void *user, curve_result *res, cont_cli_start *start,
                  char *err, size_t errlen);

#endif
