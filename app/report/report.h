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
#include "fig.h"

/* A figure of the report: what `capsule figure SPEC -o FILE` makes. */
typedef struct report_figure {
    const char *file;
    const char *paper; /* the paper's figure, or "(no paper figure)" */
    fig_spec spec;     /* the kind and its options, by value */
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

/* What the figures and sections share: the user's --preset (the figures') and --set (applied
 * on top of the paper's sets), the summary rows collected, and progress on stderr. */
typedef struct report_ctx {
    const char *preset; /* the user's --preset for the figures, or NULL: the paper's sets */
    char **sets;
    int nsets;
    int threads;
    int tty; /* say on stderr what is being computed */
    report_row rows[REPORT_ROWS];
    int nrows;
} report_ctx;

/* Make figure k of report_figures into out (the user's preset and --set applied, as its
 * command in report.md says); an exit code, errors printed. */
int report_figure_make(const report_ctx *c, size_t k, const char *out);
/* The arguments of capsule figure that make figure k alone, without -o (fig_spec_command);
 * malloc'd, NULL when out of memory. */
char *report_figure_command(const report_ctx *c, size_t k);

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

#endif
