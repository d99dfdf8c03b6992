/*
 * The report's figures (report.h). Each is made by its own command, `capsule figure SPEC -o
 * FILE` as report.md quotes it (fig_spec_command), run as a child of this binary
 * (report_exec.c), so the figure in the directory is the one its command makes and what the
 * command prints (a builder's note: the shares of a basin, the counts of a map) is read from
 * its output like any other command's.
 */
#include "report.h"

#include <stdlib.h>
#include <string.h>

long report_figure_find(const char *file)
{
    for (size_t k = 0; k < report_nfigures; k++)
        if (strcmp(report_figures[k].file, file) == 0)
            return (long)k;
    return -1;
}

char *report_figure_command(const report_ctx *c, size_t k)
{
    char *args = fig_spec_command(&report_figures[k].spec, c->preset, c->sets, c->nsets);
    if (!args)
        return NULL;
    size_t n = strlen(args) + strlen(report_figures[k].file) + 16;
    char *line = malloc(n);
    if (line)
        snprintf(line, n, "figure %s -o %s", args, report_figures[k].file);
    free(args);
    return line;
}

const report_out *report_figure_out(report_ctx *c, size_t k)
{
    char *line = report_figure_command(c, k);
    if (!line)
        return NULL;
    const report_out *o = report_run_line(c, line, c->dir);
    free(line);
    return o;
}

int report_figure_make(report_ctx *c, size_t k)
{
    const report_out *o = report_figure_out(c, k);
    return o ? o->status : EXIT_FAIL;
}
