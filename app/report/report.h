/*
 * capsule report's parts (app/cmd/cmd_report.c is the command): the figures it makes
 * (report_figs.c), the sections of report.md that set each of the paper's claims against the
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

/* A figure of the report: made by `capsule figure ARGS -o FILE`. */
typedef struct report_figure {
    const char *file;
    const char *paper; /* the paper's figure, or "(no paper figure)" */
    const char *args;  /* arguments of capsule figure, space-separated */
    const char *params;
    const char *notes; /* how it differs from the paper's figure and why */
} report_figure;

/* The figures, in the order of report.md. */
extern const report_figure report_figures[];
extern const size_t report_nfigures;

#define REPORT_ROWS 24

/* One row of the summary table: the claim, the paper's value, ours, and why they differ. */
typedef struct report_row {
    char claim[160], paper[96], ours[200], why[240], section[64];
} report_row;

/* What the sections share: the user's --set (applied on top of the paper's sets), the summary
 * rows collected, and progress on stderr. */
typedef struct report_ctx {
    char **sets;
    int nsets;
    int threads;
    int tty; /* say on stderr what is being computed */
    report_row rows[REPORT_ROWS];
    int nrows;
} report_ctx;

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

/* The form of A42 in the paper's Eq. 18. */
enum report_a42 {
    REPORT_A42_PRINTED = 0, /* as printed: -nu sin(y1) Sign(y4) */
    REPORT_A42_DERIVED =
        1 /* derived from Eqs. 14-15 (docs/MODEL.md 2.1): +mu nu sin(y1) Sign(y4) */
};

/*
 * The paper's own numerics, independent of core/model.c: Eq. 18's state-space form with
 * Sign(y4) (Sign(0) = 0, no stick phase) stepped by Euler-Cromer (velocities first, with the
 * accelerations at the start of the step, then positions with the new velocities) at steps of
 * T/steps_per_period. The average progression (l per period) over periods transient + 1 ..
 * transient + periods from p's initial state; NAN when Delta <= 0 or the state is not finite.
 * Uses p's rho, nu (nu_p), h, omega, lambda, mu (mu_p), normal force of Eq. 4 (the paper's).
 */
double report_paper_run(const capsule_params *p, int a42, int steps_per_period, int transient,
                        int periods);

#endif
