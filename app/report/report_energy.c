/*
 * The report's section on the paper's "optimal viscoelastic parameters" (report.h): the call
 * of app/fig's design search over (rho, nu) at Table 2's other values (fig_optimum.c, which
 * also words the section), and its line in the summary table.
 */
#include "fig.h"
#include "report.h"

#include "status.h"

int report_optimum(report_ctx *c, FILE *f)
{
    cli_run r;
    if (report_run_of(c, "table2-ps2", &r) != 0) {
        cli_run_free(&r);
        return -1;
    }
    report_say(c, "the optimum over (rho, nu): a 21 x 21 map, Nelder-Mead, a fine map around it");
    fig_optimum o;
    int st = fig_optimum_run(&r, c->threads, 11, &o);
    if (st != CAP_OK) {
        fprintf(f,
                "## Optimal viscoelastic parameters: speed, energy and cost\n\n**The search "
                "failed (%s).**\n\n",
                cap_status_str(st));
        fig_optimum_free(&o);
        cli_run_free(&r);
        return -1;
    }
    fig_optimum_markdown(f, &o);
    const design_point *b = &o.res.best, *p = &o.paper;
    if (o.res.have_best && p->verdict == DESIGN_OK) {
        char ours[200];
        snprintf(ours, sizeof ours,
                 "rho = %.4g, nu = %.4g: %+.1f%% speed, %+.1f%% cost of transport", b->x[0],
                 b->x[1], 100 * (b->speed / p->speed - 1),
                 100 * (b->orbit.energy.cost / p->orbit.energy.cost - 1));
        report_row_add(c, "optimum", "optimal elasticity and viscosity for forward progression",
                       "rho = 0.9, nu = 1.3", ours,
                       "both searched at once (the paper swept one with the other fixed), the rod "
                       "kept above the horizontal");
    }
    fig_optimum_free(&o);
    cli_run_free(&r);
    return 0;
}
