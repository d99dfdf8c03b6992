/*
 * The report's work at once (report.h): each section and each figure is a task, run by the
 * runner (core/runner.c) on twice as many threads as the report has cores (a task mostly
 * waits for its child, whose engines use every core themselves), taken in index order: the
 * sections first (the longest first, so that the last to finish is short), then the figures
 * not made yet. A section writes into its own text and collects its own summary rows; the
 * commands are shared through the cache (report_exec.c), so a figure a section reads is made
 * once, by whichever task asks first. The texts and rows are put together in the sections'
 * order afterwards: report.md is the same byte for byte whatever ran where and when.
 */
#include "report.h"

#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "status.h"

typedef struct pool {
    const report_section *sections;
    int nsec;
    const int *start;
    report_ctx *own; /* one context per section (its rows), then the figures' */
    char **texts;
    int *failed; /* per section */
    int *fig_ok;
} pool;

static int pool_item(void *user, size_t i, runner_ctx *x)
{
    (void)x;
    pool *p = user;
    if (i >= (size_t)p->nsec) {
        size_t k = i - (size_t)p->nsec;
        p->fig_ok[k] = report_figure_make(&p->own[p->nsec], k) == EXIT_OK;
        return CAP_OK;
    }
    if (p->start)
        i = (size_t)p->start[i];
    report_ctx *c = &p->own[i];
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        p->failed[i] = 1;
        return CAP_OK;
    }
    p->failed[i] = p->sections[i](c, f) != 0;
    if (fclose(f) != 0) {
        free(buf);
        buf = NULL;
    }
    p->texts[i] = buf;
    return CAP_OK;
}

int report_pool_run(report_ctx *c, const report_section *sections, int nsec, const int *start,
                    char **texts, int *fig_ok)
{
    pool p = {.sections = sections, .nsec = nsec, .start = start, .texts = texts, .fig_ok = fig_ok};
    for (int k = 0; k < nsec; k++)
        texts[k] = NULL;
    p.own = calloc((size_t)nsec + 1, sizeof *p.own);
    p.failed = calloc((size_t)nsec + 1, sizeof *p.failed);
    if (!p.own || !p.failed) {
        free(p.own);
        free(p.failed);
        return nsec;
    }
    /* one context per section, and one for the figures: only their rows differ */
    for (int k = 0; k <= nsec; k++) {
        p.own[k] = *c;
        p.own[k].nrows = 0;
    }
    runner_job job = {.n = (size_t)nsec + report_nfigures,
                      .threads = 2 * (c->threads > 0 ? c->threads : 1),
                      .run = pool_item,
                      .user = &p,
                      .kind = "report"};
    int st = runner_run(NULL, &job);
    int failed = 0;
    for (int k = 0; k < nsec; k++) {
        failed += p.failed[k] || !texts[k] || st != CAP_OK;
        for (int i = 0; i < p.own[k].nrows && c->nrows < REPORT_ROWS; i++)
            c->rows[c->nrows++] = p.own[k].rows[i];
    }
    free(p.own);
    free(p.failed);
    return failed;
}
