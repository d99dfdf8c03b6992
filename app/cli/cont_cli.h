/*
 * The continuation as the command line runs it (capsule continue, capsule figure
 * continuation): the steady state of a run at the range's first value, then core/continue.c
 * from there.
 */
#ifndef CAPSULE_CONT_CLI_H
#define CAPSULE_CONT_CLI_H

#include <stddef.h>

#include "cli.h"
#include "continue.h"

/* What the continuation options set beyond the run options. */
typedef struct cont_cli_opts {
    int period;             /* --period K; 0: the run's detected period, else 1 */
    int mirror;             /* --mirror: also the mirror image of every asymmetric branch */
    int no_switch;          /* --no-switch: do not follow the branches born on the way */
    int max_points;         /* --max-points N; 0: the default */
    double step_max;        /* --step-max X; 0: the default */
    cont_progress progress; /* asked after each point (continue.h; NULL: never) */
    void *user;
} cont_cli_opts;

/* What the start was. */
typedef struct cont_cli_start {
    int run_period; /* the period the run detected (0: none) */
    int period;     /* K searched */
} cont_cli_start;

/* The range's ends are apart: "--from A and --to B are the same value" (or numerically the
 * same: under CONT_CLI_SAME of their size apart, where the continuation, which steps in
 * fractions of the range, cannot tell its points apart) in err and -1; else 0. */
#define CONT_CLI_SAME 1e-13
int cont_cli_range_check(const cli_run *r, char *err, size_t len);

/* The CSV columns of an orbit that every continuation's rows share (their own come first and
 * last), and one row's worth of them: state, stable, the multipliers, max |mu|, progression,
 * stick share, sequence. */
#define CONT_CLI_CSV_ORBIT                                                                         \
    "theta,dtheta,X,dX,stable,mu1_re,mu1_im,mu2_re,mu2_im,mu3_re,mu3_im,max_abs_mu,"               \
    "avg_progression_l,avg_progression_cm,stick_fraction,sequence"
void cont_cli_csv_orbit(FILE *f, const double state[4], int stable, const double re[3],
                        const double im[3], const double mod[3], double progression, double cm,
                        double stick, const char *seq);
/* The same members of one JSON object (json.h): state, stable, multipliers, avg_progression,
 * stick_fraction, sequence. */
void cont_cli_json_orbit(json_writer *w, const double state[4], int stable, const double re[3],
                         const double im[3], const double mod[3], double progression, double stick,
                         const char *seq);

/* The continuation's configuration from the run and continuation options, for period K. */
void cont_cli_config(const cli_run *r, const cont_cli_opts *o, int K, cont_config *c);
/* The steady state of r's run options at p (no samples): CAP_OK, or the run's status with "the
 * run at NAME = V stopped at tau = ...: why" in err (s freed then). */
int cont_cli_steady(const cli_run *r, const capsule_params *p, steady_summary *s, char *err,
                    size_t errlen);

/* Whether evals rhs evaluations stay within the work limit (work.h; --no-work-limit lifts it):
 * 0, or -1 with "this needs about ... : ADVICE, or give --no-work-limit" in msg. */
int cont_cli_work_limit(const cli_run *r, double evals, const char *advice, char *msg, size_t len);
/* The same for the continuation (cont_work_estimate), with the message in msg (for figure
 * builders, which do not print). */
int cont_cli_work_text(const cli_run *r, const cont_cli_opts *o, char *msg, size_t len);
/* The work limit for the run at --from (cli_work_check) and the continuation after it: 0, or -1
 * with the message printed. */
int cont_cli_work_check(const cli_run *r, const cont_cli_opts *o);

/*
 * Run r->p's steady state at --param = --from (r's run options; --transient 0 starts from the
 * initial values themselves; r->rc.progress is asked), then the continuation from --from to
 * --to. Returns CAP_OK, or a status with one sentence in err ("the run at nu = 5.1 stopped at tau =
 * ...: ...").
 */
int cont_cli_run(const cli_run *r, const cont_cli_opts *o, cont_result *res, cont_cli_start *start,
                 char *err, size_t errlen);

#endif
