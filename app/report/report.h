/*
 * capsule report's parts (app/cmd/cmd_report.c is the command): the figures it makes
 * (report_figs.c) and what it computes once for a figure and the section that cites it
 * (report_make.c), the sections of report.md that set each of the paper's claims against the
 * program's own number, computed by the report run itself (report_claims.c: the elasticity and
 * viscosity sweeps, the symmetry; report_ps3.c: Fig. 14's parameter set and anisotropic
 * friction; report_paper.c: what the paper's numerics and its misprinted Eq. 18 change).
 * Sections are markdown written into a FILE; the summary table at the top of report.md is
 * collected from them as they run.
 */
#ifndef CAPSULE_REPORT_H
#define CAPSULE_REPORT_H

#include <stdio.h>

#include "cli.h"
#include "fig.h"

/* The branches the report computes once, each for its continuation figure, the figures that
 * draw its follow sweep, and the section that cites it. */
enum report_branch_id { REPORT_NO_BRANCH = 0, REPORT_RHO, REPORT_NU, REPORT_NBRANCH };

/* A figure of the report: what `capsule figure SPEC -o FILE` makes. */
typedef struct report_figure {
    const char *file;
    const char *paper; /* the paper's figure, or "(no paper figure)" */
    fig_spec spec;     /* the kind and its options, by value */
    const char *params;
    const char *notes; /* how it differs from the paper's figure and why */
    int branch;        /* enum report_branch_id: the branch it draws (the continuation figure
                        * whose branch it is, or a bifurcation diagram that draws its follow
                        * sweep), REPORT_NO_BRANCH: it computes all it draws */
} report_figure;

/* A branch: the prepared options of its continuation figure (o.q.r is the run), the sweep
 * following the attractor up and down (fig_follow_sweep) and the continuation (fig_cont_run);
 * and the sweep from the fresh start of the bifurcation diagram that draws it (fig_sweep of
 * that figure's options fo); all from the paper's set with the user's --set. */
typedef struct report_branch {
    int state, fresh_state; /* 0: not computed yet, 1: computed, -1: failed (msg says why) */
    fig_options o;
    sweep_result follow;
    cont_result cont;
    fig_options fo;
    sweep_result fresh;
    char msg[FIG_MSG];
} report_branch;

/* The figures, in the order of report.md. */
extern const report_figure report_figures[];
extern const size_t report_nfigures;

#define REPORT_ROWS 24

/* One row of the summary table: the claim, the paper's value, ours, and why they differ. */
typedef struct report_row {
    char claim[160], paper[96], ours[200], why[240], section[64];
} report_row;

/* What the figures and sections share: the user's --preset (the figures') and --set (applied
 * on top of the paper's sets), the summary rows collected, and progress on stderr. */
typedef struct report_ctx {
    const char *dir;    /* where the figures go */
    const char *preset; /* the user's --preset for the figures, or NULL: the paper's sets */
    char **sets;
    int nsets;
    int threads;
    int tty; /* say on stderr what is being computed */
    report_row rows[REPORT_ROWS];
    int nrows;
    report_branch br[REPORT_NBRANCH]; /* computed once, when first needed (report_make.c) */
} report_ctx;

/* Make figure k of report_figures into DIR/FILE (the user's preset and --set applied, as its
 * command in report.md says), drawing the report's branch where it has one; an exit code,
 * errors printed. */
int report_figure_make(report_ctx *c, size_t k);
/* The arguments of capsule figure that make figure k alone, without -o (fig_spec_command);
 * malloc'd, NULL when out of memory. */
char *report_figure_command(const report_ctx *c, size_t k);
/* Branch id (its continuation and follow sweep), computed on the first call: NULL when it
 * failed (c->br[id].msg says why). */
const report_branch *report_branch_get(report_ctx *c, int id);
/* The fresh-start sweep of branch id's bifurcation diagram, computed on the first call; NULL
 * when it failed. */
const sweep_result *report_fresh_get(report_ctx *c, int id);
/* Free what was computed once. */
void report_ctx_free(report_ctx *c);

/* The parameters and run options of the shipped preset NAME with the user's --set on top
 * (cli_run_finish); 0, or -1 with the error printed. Free with cli_run_free. */
int report_run_of(const report_ctx *c, const char *preset, cli_run *r);
/* A summary row (ignored beyond REPORT_ROWS); the texts are printf formats' results. */
void report_row_add(report_ctx *c, const char *section, const char *claim, const char *paper,
                    const char *ours, const char *why);
/* "1.069 cm" for an average progression in l per period of p (4 significant digits), with a
 * true minus sign; returns buf. */
const char *report_cm(char *buf, size_t len, const capsule_params *p, double l_per_period);
/* Say what is being computed (on a terminal). */
void report_say(const report_ctx *c, const char *what);

/* The sections, each one markdown "## ..." heading and its text; 0, or -1 when a computation
 * failed (the section then says so in its text). */
int report_symmetry(report_ctx *c, FILE *f);
int report_rho(report_ctx *c, FILE *f);
int report_nu(report_ctx *c, FILE *f);
int report_stiff(report_ctx *c, FILE *f);
int report_ps3(report_ctx *c, FILE *f);
int report_numerics(report_ctx *c, FILE *f);
/* report_energy.c: the optimum over (rho, nu) against the paper's (app/fig/fig_optimum.c). */
int report_optimum(report_ctx *c, FILE *f);

#endif
