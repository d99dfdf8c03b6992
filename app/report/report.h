/*
 * capsule report's parts (app/cmd/cmd_report.c is the command): the figures it makes
 * (report_figs.c), the commands it quotes and runs to read its numbers (report_exec.c), and the
 * sections of report.md, each of the paper's claims set against the program's number with the
 * command that prints it (report_rho.c: the elasticity sweep of Fig. 3; report_nu.c: the
 * viscosity sweep of Fig. 8; report_plane.c: the (rho, nu) plane, its Lyapunov map and curves;
 * report_ps3.c: Fig. 14's parameter set; report_sym.c: the symmetry; report_paper.c: what the
 * paper's numerics and its misprinted Eq. 18 change). Sections are markdown written into a
 * FILE; the summary table at the top of report.md is collected from them as they run. The
 * sections and figures run at once as tasks (report_pool.c), sharing the commands' cache.
 */
#ifndef CAPSULE_REPORT_H
#define CAPSULE_REPORT_H

#include <stdio.h>
#include <threads.h>

#include "cli.h"
#include "fig.h"

/* A figure of the report: what `capsule figure SPEC -o FILE` makes. */
typedef struct report_figure {
    const char *file;
    const char *paper; /* the paper's figure, or "(no paper figure)" */
    fig_spec spec;     /* the kind and its options, by value */
    const char *notes; /* what it shows, how it differs from the paper's figure */
} report_figure;

/* The figures, in the order of report.md. */
extern const report_figure report_figures[];
extern const size_t report_nfigures;
/* The figure of file name file, or -1. */
long report_figure_find(const char *file);

#define REPORT_ROWS 24
#define REPORT_OUTS 160
#define REPORT_CMD  1024

/* One row of the summary table: the claim, the paper's value, ours, why, the figure, the
 * command that prints ours. */
typedef struct report_row {
    char claim[120], paper[96], ours[240], why[240], figure[64], cmd[REPORT_CMD];
} report_row;

/* A command report.md quotes (`capsule CMD`, CMD without the "capsule"), run once: its exit
 * status (-1: it could not be run), its standard output and error together, its CPU time. */
typedef struct report_out {
    char cmd[REPORT_CMD];
    char *text;
    int status;
    int done;   /* 0 while it runs (in another task) */
    double cpu; /* user + system, s */
} report_out;

/* The commands run, shared by the tasks that run at once (report_pool.c): a command asked for
 * while another task runs it is waited for, never run twice. Entries never move. */
typedef struct report_cache {
    mtx_t lock, spawn; /* the entries; the making of a child's pipe and the child */
    cnd_t ran;
    report_out outs[REPORT_OUTS];
    int nouts;
} report_cache;

/* What the figures and sections share: the user's --preset (the figures') and --set (applied
 * on top of the paper's sets), the summary rows collected (each section's own, then all in
 * order), the commands run, and progress on stderr. */
typedef struct report_ctx {
    const char *dir;    /* where the figures go */
    const char *preset; /* the user's --preset for the figures, or NULL: the paper's sets */
    char **sets;
    int nsets;
    int threads;
    int tty; /* say on stderr what is being computed */
    report_row rows[REPORT_ROWS];
    int nrows;
    report_cache *cache;
} report_ctx;

/* A section of report.md: one markdown "## ..." heading and its text into f; 0, or -1 when a
 * computation failed (the section then says so in its text). */
typedef int (*report_section)(report_ctx *c, FILE *f);

/* Make figure k of report_figures into DIR/FILE (the user's preset and --set applied, as its
 * command in report.md says): capsule figure run as quoted; an exit code. The output of its command
 * is kept (report_exec). */
int report_figure_make(report_ctx *c, size_t k);
/* The arguments of capsule figure that make figure k alone, with "-o FILE" (fig_spec_command);
 * malloc'd, NULL when out of memory. */
char *report_figure_command(const report_ctx *c, size_t k);
/* Figure k's command run (made once): its output, NULL when it could not be run. */
const report_out *report_figure_out(report_ctx *c, size_t k);
/* The cache of c made empty (0), or -1 when out of resources; report_ctx_free frees it. */
int report_ctx_init(report_ctx *c);
void report_ctx_free(report_ctx *c);
/*
 * report_pool.c: the sections and every figure as tasks, 2 c->threads at once (the runner's), the
 * sections started in the order start[0..nsec-1] (the longest first; NULL: as listed), then the
 * figures; texts[k] the text of section k (malloc'd, NULL when out of memory), fig_ok[k] 1 when
 * figure k was made. The sections' summary rows go into c in the sections' order, so report.md does
 * not depend on which task ran where or when. Returns how many sections failed.
 */
int report_pool_run(report_ctx *c, const report_section *sections, int nsec, const int *start,
                    char **texts, int *fig_ok);

/*
 * Run `capsule CMD [--preset PRESET [the user's --set]] EXTRA` (EXTRA a printf format, may be
 * NULL) once, as a child of this binary; the output kept in c. NULL only when the command line
 * is too long or too many commands were run. report_run_line runs a line as it is (its " -o
 * FILE" written into out_dir when that is not NULL).
 */
const report_out *report_exec(report_ctx *c, const char *cmd, const char *preset, const char *fmt,
                              ...) __attribute__((format(printf, 4, 5)));
const report_out *report_run_line(report_ctx *c, const char *line, const char *out_dir);
/* Read n values by the scanf format fmt from the k-th (from 0) line of o's output that gives
 * them all; 0, or -1 (o failed, or no such line). */
int report_scan(const report_out *o, int k, int n, const char *fmt, ...)
    __attribute__((format(scanf, 4, 5)));
/* A special point as capsule continue prints it ("optimum  rho = 0.18370863  an extremum of the
 * average progression (minimum): ... cm/period"): its kind, value, and the rest of its line, and
 * the progression in cm its line gives (NAN: none). */
typedef struct report_special {
    char kind[32];
    double value, cm;
    char text[400];
} report_special;
/* The special points of o's output in param, in order; how many (at most max). */
int report_specials(const report_out *o, const char *param, report_special *sp, int max);
/* A continuation section's opening: its branch (capsule continue args on preset), the text
 * intro followed by the branch's command in parentheses, and the branch's special points in
 * param (at most max; how many in *n). Returns the branch's output. */
const report_out *report_branch(report_ctx *c, FILE *f, const char *preset, const char *args,
                                const char *intro, const char *param, report_special *sp, int max,
                                int *n);
/* The first of kind in sp[0..n-1] from index from, or -1. */
int report_special_find(const report_special *sp, int n, const char *kind, int from);
/* "`capsule CMD`" of o, into buf; returns buf. */
const char *report_q(char *buf, size_t len, const report_out *o);
/* "**`capsule CMD` failed (exit N): first line of its output.**" into f. */
void report_failed(FILE *f, const report_out *o);

/* The parameters and run options of the shipped preset NAME with the user's --set on top, as
 * capsule run sets them (cli_run_finish with task); 0, or -1 with the error printed. Free with
 * cli_run_free. */
int report_run_of(const report_ctx *c, const char *preset, int task, cli_run *r);
/* A summary row (ignored beyond REPORT_ROWS). */
void report_row_add(report_ctx *c, const char *claim, const char *paper, const char *ours,
                    const char *why, const char *figure, const char *cmd);
/* "1.069" for a progression in cm (4 significant digits, 2 for |v| < 1e-4 as 2.7e-09), with a
 * true minus sign; returns buf. */
const char *report_num(char *buf, size_t len, double v);

/* The sections, each one markdown "## ..." heading and its text; 0, or -1 when a computation
 * failed (the section then says so in its text). */
int report_model(report_ctx *c, FILE *f);
int report_symmetry(report_ctx *c, FILE *f);
int report_rho(report_ctx *c, FILE *f);
int report_stiff(report_ctx *c, FILE *f);
int report_nu(report_ctx *c, FILE *f);
int report_plane(report_ctx *c, FILE *f);
int report_ps3(report_ctx *c, FILE *f);
int report_numerics(report_ctx *c, FILE *f);
/* report_energy.c: the optimum over (rho, nu) against the paper's (app/fig/fig_optimum.c). */
int report_optimum(report_ctx *c, FILE *f);

#endif
