/*
 * capsule report: the figures that reproduce the paper's Figs. 2-14 from its parameter sets
 * (the shipped presets), with the branches behind Figs. 3 and 8 followed by continuation, the
 * basins that show the symmetry and the anisotropic friction Fig. 14 needs beside them, written
 * into one directory with report.md. report.md sets each of the paper's claims against the
 * program's number, read from the output of the command quoted beside it (app/report), says
 * why they differ with the evidence, and lists each figure (app/report/report_figs.c) with the
 * exact command that makes it alone and how it differs from the paper's figure. The sections
 * and figures run at once (report_pool_run), and report.md does not depend on their order. Every
 * figure is made from its options given by value (app/fig's fig_spec, as capsule figure's parse
 * would set them), and the command in the index is written from the same values, so it is the one
 * that was run. report.md is written first, marked incomplete, and rewritten complete at the end: a
 * report killed midway says so.
 */
#include "cli.h"
#include "commands.h"
#include "fileio.h"
#include "report.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "status.h"

typedef struct report_args {
    const char *dir, *preset;
    char *set[64]; /* the user's --set, one NAME=VALUE each, for the figures and the sections */
    int nset;
} report_args;

/* --preset: checked now, so that a bad preset is one error, not one per figure. */
static int on_preset(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    report_args *a = target;
    preset ps;
    char msg[600];
    preset_init(&ps);
    int e = preset_load(v[0], &ps, msg, sizeof msg);
    preset_free(&ps);
    if (e != 0) {
        snprintf(err, len, "%s %s: %s", opt, v[0], msg);
        return -1;
    }
    a->preset = v[0];
    return 0;
}

/* --set NAME=VALUE: checked now, collected to pass on. */
static int on_set(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    report_args *a = target;
    capsule_params q;
    params_default(&q);
    char msg[256], name[64];
    const char *eq = strchr(v[0], '=');
    size_t nl = eq ? (size_t)(eq - v[0]) : 0;
    if (!eq || nl == 0 || nl >= sizeof name) {
        snprintf(err, len, "%s: '%s' is not of the form name=value", opt, v[0]);
        return -1;
    }
    memcpy(name, v[0], nl);
    name[nl] = '\0';
    if (params_set_text(&q, name, eq + 1, msg, sizeof msg) != 0) {
        snprintf(err, len, "%s: %s", opt, msg);
        return -1;
    }
    if (a->nset >= (int)(sizeof a->set / sizeof a->set[0])) {
        snprintf(err, len, "%s: too many assignments", opt);
        return -1;
    }
    if (!(a->set[a->nset] = strdup(v[0]))) {
        snprintf(err, len, "%s: out of memory", opt);
        return -1;
    }
    a->nset++;
    return 0;
}

static const opt_spec report_specs[] = {
    {.name = "output",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "DIR",
     .offset = offsetof(report_args, dir),
     .help = "the directory (default: report)"},
    {.name = "preset",
     .type = OPT_CALL,
     .fn = on_preset,
     .nvalues = 1,
     .arg = "NAME|FILE",
     .help = "make every figure from this preset instead of the paper's\nparameter sets (the "
             "values a figure varies stay as listed)"},
    {.name = "set",
     .type = OPT_CALL,
     .fn = on_set,
     .nvalues = 1,
     .arg = "NAME=VALUE",
     .help = "applied on top, to every figure (repeatable)"},
    {0}};

static const opt_group report_groups[] = {{NULL, report_specs, 0, NULL}, {0}};

const cmd_entry cmd_report_entry = {
    .name = "report",
    .summary = "the paper's figures and an index, in one directory",
    .usage = "report [-o DIR] [--preset NAME|FILE] [--set NAME=VALUE ...]",
    .about = "Write the figures that reproduce the paper's Figs. 2-14 into DIR\n"
             "(default: report), with report.md: each claim of the paper against our number,\n"
             "why they differ, the figure and the command that prints the number; then each\n"
             "figure with the command that makes it alone and how it differs from the paper's.",
    .groups = report_groups,
    .exec = cmd_report,
};

/* The sections of report.md in their order. */
static const report_section sections[] = {report_model, report_symmetry, report_rho,
                                          report_stiff, report_nu,       report_plane,
                                          report_ps3,   report_numerics, report_optimum};
enum { NSECTIONS = sizeof sections / sizeof sections[0] };
/* The order they are started in, the longest first (CPU seconds, measured: the
 * numerics 8, PS3 6, the plane 4.5, the symmetry and the optimum 2.5, the rest below 1.5). */
static const int section_start[NSECTIONS] = {7, 6, 5, 1, 8, 3, 2, 4, 0};

/*
 * report.md: with ok NULL, the index of a report being made, marked incomplete, written before
 * the first figure so that a report stopped midway never shows an old complete index beside
 * new figures; then with ok[k] for each figure and the sections' text, the finished report.
 * 0 or -1 (error printed).
 */
static int write_index(const char *probe, const char *sets, const int *ok, const report_ctx *ctx,
                       const char *body)
{
    const char *user_preset = ctx->preset;
    size_t n = report_nfigures;
    fileio_file af;
    if (fileio_open(&af, probe) != 0) {
        cli_error("report: cannot write %s: %s", probe, fileio_strerror(errno));
        return -1;
    }
    FILE *f = af.f;
    fputs("# capsule report: the claims of Liu, Yu & Cang (2018) against our numbers\n\n"
          "Each claim of the paper is set against our number, why they differ, the figure "
          "and the command that prints the number (run from the source tree, or wherever the "
          "presets are installed). The figures follow, each with the command that makes it. "
          "Figures are 8.5 or 17.5 cm wide at 300 dpi; `-o FILE.pdf` or `.svg` gives vectors."
          "\n\n",
          f);
    if (user_preset || sets[0])
        fprintf(f,
                "This report was made with %s%s%s: the figures use it in place of the paper's "
                "sets; the claims below are computed from the paper's sets%s%s.\n\n",
                user_preset ? "the preset " : "", user_preset ? user_preset : "",
                sets[0] ? sets : "", sets[0] ? " with" : "", sets[0] ? sets : "");
    if (!ok)
        fputs("**Incomplete: `capsule report` is making these figures, or was stopped before it "
              "finished. A figure below may be missing or left from an earlier run; run "
              "`capsule report` again to finish.**\n\n",
              f);
    if (ok && ctx->nrows) {
        fputs("## Summary: the paper's claims and ours\n\n"
              "| claim | the paper | ours | why | figure | command |\n"
              "|---|---|---|---|---|---|\n",
              f);
        for (int i = 0; i < ctx->nrows; i++) {
            const report_row *w = &ctx->rows[i];
            fprintf(f, "| %s | %s | %s | %s | %s | %s |\n", w->claim, w->paper, w->ours, w->why,
                    w->figure, w->cmd);
        }
        fputc('\n', f);
    }
    if (body)
        fputs(body, f);
    fputs("## The figures\n\n", f);
    for (size_t k = 0; k < n; k++) {
        const report_figure *e = &report_figures[k];
        fprintf(f, "### %s: %s\n\n", e->paper, e->file);
        if (!ok)
            fputs("_(not made yet)_\n\n", f);
        else if (ok[k])
            fprintf(f, "![%s](%s)\n\n", e->file, e->file);
        else
            fputs("**This figure failed; run its command to see why.**\n\n", f);
        char *cmd = report_figure_command(ctx, k);
        if (!cmd) {
            fileio_abort(&af);
            cli_error("report: out of memory");
            return -1;
        }
        fprintf(f, "- Command: `capsule %s`\n", cmd);
        free(cmd);
        fprintf(f, "- %s\n\n", e->notes);
    }
    if (fileio_commit(&af) != 0) {
        cli_error("report: cannot write %s: %s", probe, fileio_strerror(errno));
        return -1;
    }
    return 0;
}

static double seconds_since(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* The sections and the figures, at once on the report's threads (report_pool_run); the
 * sections' texts joined in their order into one (malloc'd, NULL when out of memory), ok[k] for
 * figure k; *failed counts the sections whose computation failed (each says so in its text). */
static char *make_all(report_ctx *ctx, int *ok, int *failed)
{
    char *texts[NSECTIONS];
    *failed = report_pool_run(ctx, sections, NSECTIONS, section_start, texts, ok);
    size_t len = 1;
    for (int k = 0; k < NSECTIONS; k++)
        len += texts[k] ? strlen(texts[k]) : 0;
    char *buf = malloc(len);
    if (buf) {
        buf[0] = '\0';
        for (int k = 0; k < NSECTIONS; k++)
            if (texts[k])
                strcat(buf, texts[k]);
    }
    for (int k = 0; k < NSECTIONS; k++)
        free(texts[k]);
    return buf;
}

/* "DIR/FILE", malloc'd (NULL when out of memory). */
static char *path_in(const char *dir, const char *file)
{
    size_t n = strlen(dir) + strlen(file) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, file);
    return p;
}

/* " --set NAME=VALUE" for each of the user's --set, as report.md quotes them; malloc'd. */
static char *sets_text(const report_args *a)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return NULL;
    for (int k = 0; k < a->nset; k++)
        fprintf(f, " --set %s", a->set[k]);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* The --set together on the default parameters (Table 1 PS1, which some figures use): one
 * error for choices that need each other (equations=eq18 without friction=sign) rather than
 * one per figure and section. */
static int sets_valid(const report_args *a)
{
    capsule_params q;
    params_default(&q);
    char name[64], msg[300];
    for (int k = 0; k < a->nset; k++) {
        const char *eq = strchr(a->set[k], '=');
        snprintf(name, sizeof name, "%.*s", (int)(eq - a->set[k]), a->set[k]);
        params_set_text(&q, name, eq + 1, msg, sizeof msg);
    }
    if (params_validate(&q, msg, sizeof msg) == CAP_OK)
        return 1;
    cli_error("report: --set: %s", msg);
    return 0;
}

int cmd_report(int argc, char **argv)
{
    report_args a = {.dir = "report"};
    int rc = opt_parse(&cmd_report_entry, argc, argv, &a, NULL);
    if (rc == OPT_GO && !sets_valid(&a))
        rc = EXIT_USAGE;
    if (rc != OPT_GO) {
        for (int k = 0; k < a.nset; k++)
            free(a.set[k]);
        return rc;
    }
    const char *dir = a.dir;
    report_ctx ctx = {.dir = dir,
                      .preset = a.preset,
                      .sets = a.set,
                      .nsets = a.nset,
                      .threads = cli_cores(),
                      .tty = isatty(2)};
    int status = EXIT_OK;
    char *probe = path_in(dir, "report.md"), *sets = sets_text(&a);
    size_t n = report_nfigures;
    int *ok = calloc(n, sizeof *ok), failed = 0, sfailed = 0;
    if (!probe || !sets || !ok || report_ctx_init(&ctx) != 0) {
        cli_error("report: out of memory");
        status = EXIT_FAIL;
    } else if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        cli_error("report: cannot create %s: %s", dir, fileio_strerror(errno));
        status = EXIT_USAGE;
    } else if (fileio_check_writable(probe) != 0) {
        cli_error("report: cannot write into %s: %s", dir, fileio_strerror(errno));
        status = EXIT_USAGE;
    }
    char *body = NULL;
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (status == EXIT_OK && write_index(probe, sets, NULL, &ctx, NULL) != 0)
        status = EXIT_FAIL;
    if (status == EXIT_OK) {
        body = make_all(&ctx, ok, &sfailed);
        if (!body) {
            cli_error("report: out of memory");
            status = EXIT_FAIL;
        }
        for (size_t k = 0; k < n; k++)
            failed += !ok[k];
    }
    if (status == EXIT_OK && write_index(probe, sets, ok, &ctx, body) != 0)
        status = EXIT_FAIL;
    if (status == EXIT_OK && ctx.tty)
        fprintf(stderr, "report: %zu figures and %d sections in %s, %.0f s\n", n - (size_t)failed,
                NSECTIONS, dir, seconds_since(&t0));
    if (status == EXIT_OK && (failed || sfailed)) {
        if (failed)
            cli_error("report: %d of %zu figures failed", failed, n);
        if (sfailed)
            cli_error("report: %d of %d sections could not compute everything", sfailed, NSECTIONS);
        status = EXIT_FAIL;
    }
    report_ctx_free(&ctx);
    free(body);
    free(ok);
    free(probe);
    free(sets);
    for (int k = 0; k < a.nset; k++)
        free(a.set[k]);
    return status;
}
