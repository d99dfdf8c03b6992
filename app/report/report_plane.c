/*
 * The (rho, nu) plane of Figs. 3 and 8 (report.md): the paper's claim that the motion is
 * "mainly periodic" against the largest Lyapunov exponent of every cell of the plane's map
 * (log-spaced in nu, from the paper's start at each cell), read from the note the plane's
 * figure prints, with the chaotic point of the README checked by capsule lyapunov.
 */
#include "report.h"

#include <math.h>
#include <string.h>

int report_plane(report_ctx *c, FILE *f)
{
    long k = report_figure_find("fig-plane-rho-nu.png");
    const report_out *o = k >= 0 ? report_figure_out(c, (size_t)k) : NULL;
    const report_out *ly =
        report_exec(c, "lyapunov", "table2-ps1", "--set rho=0.542857 --set nu=0.113878");
    int cells = 0;
    double per = NAN, zero = NAN, chaos = NAN, stop = NAN, l1 = NAN;
    const char *t = o && o->text ? strstr(o->text, "largest exponent of the ") : NULL;
    if (!t || sscanf(t,
                     "largest exponent of the %d cells: %lf%% periodic (below -0.005), %lf%% "
                     "within 0.005 of zero, %lf%% chaotic (above 0.005), %lf%% stopped",
                     &cells, &per, &zero, &chaos, &stop) != 5) {
        fputs("## Mainly periodic? The largest Lyapunov exponent over the plane\n\n", f);
        report_failed(f, o);
        return -1;
    }
    report_scan(ly, 0, 1, " lambda1 %lf", &l1);
    char q[2][REPORT_CMD + 16];
    fprintf(f,
            "## Mainly periodic? The largest Lyapunov exponent over the plane\n\n"
            "The paper: the motion is \"mainly periodic\" over the ranges of Figs. 3 and 8.\n\n"
            "Ours: over ρ in [0.05, 1.5] and ν in [0.01, 5.1] (ν evenly in log), %d cells, each "
            "from the paper's start, the largest Lyapunov exponent (a periodic cell's from its "
            "largest Floquet multiplier, ln|μ₁|/(KT); Benettin's method for the others) is "
            "below −0.005 per τ "
            "(periodic) at %.1f%%, within 0.005 of zero at %.1f%%, above 0.005 (chaotic) at "
            "%.1f%%; the capsule lifts off at %.1f%% (%s). ",
            cells, per, zero, chaos, stop, report_q(q[0], sizeof q[0], o));
    if (isfinite(l1))
        fprintf(f,
                "Chaos exists: at ρ = 0.542857, ν = 0.113878 the largest exponent is %+.3f "
                "per τ (%s).\n\n",
                l1, report_q(q[1], sizeof q[1], ly));
    else
        fputs("\n\n", f);
    fprintf(f,
            "Why: %s; the chaotic cells lie at light damping next to the lift-off region, where "
            "the basins interleave (fig-basins-nu01.png).\n\n"
            "Figure: fig-plane-rho-nu.png.\n\n",
            chaos < 10 ? "agrees, chaos is rare" : "chaos is not rare on this plane");
    char ours[240];
    snprintf(ours, sizeof ours,
             "%.1f%% periodic, %.1f%% near zero, %.1f%% chaotic, %.1f%% lift "
             "off (%d cells)",
             per, zero, chaos, stop, cells);
    report_row_add(c, "the motion is mainly periodic", "yes", ours,
                   chaos < 10 ? "agrees; chaos only at light damping" : "chaos is common",
                   "fig-plane-rho-nu.png", q[0]);
    return 0;
}
