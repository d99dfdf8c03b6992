/*
 * What the sections of capsule report share (report.h): the run of a shipped preset with the
 * user's --set on top, the summary rows, numbers as report.md prints them, the quoting of a
 * command. In a file of their own so that the command (cmd_report.c) and its sections
 * (report_*.c) depend on it and not on each other.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int report_run_of(const report_ctx *c, const char *preset, int task, cli_run *r)
{
    char err[600];
    cli_run_init(r);
    r->task = task;
    if (cli_run_preset(r, preset, err, sizeof err) != 0) {
        cli_error("report: preset %s: %s", preset, err);
        return -1;
    }
    for (int k = 0; k < c->nsets; k++)
        if (cli_run_add_set(r, c->sets[k], err, sizeof err) != 0) {
            cli_error("report: --set %s", err);
            return -1;
        }
    if (cli_run_finish(r) != 0)
        return -1;
    r->sw.threads = c->threads;
    return 0;
}

void report_row_add(report_ctx *c, const char *claim, const char *paper, const char *ours,
                    const char *why, const char *figure, const char *cmd)
{
    if (c->nrows >= REPORT_ROWS)
        return;
    report_row *w = &c->rows[c->nrows++];
    snprintf(w->claim, sizeof w->claim, "%s", claim);
    snprintf(w->paper, sizeof w->paper, "%s", paper);
    snprintf(w->ours, sizeof w->ours, "%s", ours);
    snprintf(w->why, sizeof w->why, "%s", why);
    snprintf(w->figure, sizeof w->figure, "%s", figure);
    snprintf(w->cmd, sizeof w->cmd, "%s", cmd);
}

const char *report_num(char *buf, size_t len, double v)
{
    if (!isfinite(v))
        snprintf(buf, len, "(none)");
    else if (fabs(v) < 1e-4 && v != 0)
        snprintf(buf, len, "%s%.1e", v < 0 ? "−" : "", fabs(v));
    else
        snprintf(buf, len, "%s%.4g", v < 0 ? "−" : "", fabs(v));
    return buf;
}

const char *report_q(char *buf, size_t len, const report_out *o)
{
    snprintf(buf, len, "`capsule %s`", o ? o->cmd : "(none)");
    return buf;
}

void report_failed(FILE *f, const report_out *o)
{
    if (!o) {
        fputs("**A command could not be run (too many, or too long).**\n\n", f);
        return;
    }
    const char *t = o->text ? o->text : "";
    const char *e = strchr(t, '\n');
    fprintf(f, "**`capsule %s` failed (exit %d): %.*s**\n\n", o->cmd, o->status,
            (int)(e ? e - t : (long)strlen(t)), t);
}
