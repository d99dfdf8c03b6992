/*
 * What the sections of capsule report share (report.h): the run of a shipped preset with the
 * user's --set on top, the summary rows, a progression in centimetres, progress on stderr. In
 * a file of their own so that the command (cmd_report.c) and its sections (report_*.c) depend
 * on it and not on each other.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int report_run_of(const report_ctx *c, const char *preset, cli_run *r)
{
    char err[600];
    cli_run_init(r);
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

void report_row_add(report_ctx *c, const char *section, const char *claim, const char *paper,
                    const char *ours, const char *why)
{
    if (c->nrows >= REPORT_ROWS)
        return;
    report_row *w = &c->rows[c->nrows++];
    snprintf(w->section, sizeof w->section, "%s", section);
    snprintf(w->claim, sizeof w->claim, "%s", claim);
    snprintf(w->paper, sizeof w->paper, "%s", paper);
    snprintf(w->ours, sizeof w->ours, "%s", ours);
    snprintf(w->why, sizeof w->why, "%s", why);
}

const char *report_cm(char *buf, size_t len, const capsule_params *p, double l_per_period)
{
    double v = analysis_cm_per_period(p, l_per_period);
    if (!isfinite(v))
        snprintf(buf, len, "(none)");
    else if (fabs(v) < 5e-5 && v != 0)
        snprintf(buf, len, "%s%.1e cm", v < 0 ? "−" : "", fabs(v));
    else
        snprintf(buf, len, "%s%.4g cm", v < 0 ? "−" : "", fabs(v));
    return buf;
}

void report_say(const report_ctx *c, const char *what)
{
    if (c->tty)
        fprintf(stderr, "report: %s\n", what);
}
