/*
 * The report's section on the paper's "optimal viscoelastic parameters" (report.h): capsule
 * optimize over (rho, nu) at Table 2's other values, the rod kept above the horizontal, read
 * from its output (the fastest design, the cheapest of its Pareto front, the fastest without
 * the bound), against capsule run at the paper's point.
 */
#include "report.h"

#include <math.h>

#define OPT_ARGS                                                                                   \
    "--param rho:0.05:1.5 --param nu:0.01:5.1 --theta-range "                                      \
    "-1.5707963267948966:1.5707963267948966 --grid 21 --pareto speed,cost"

int report_optimum(report_ctx *c, FILE *f)
{
    const report_out *o = report_exec(c, "optimize", "table2-ps2", OPT_ARGS);
    const report_out *op = report_exec(c, "run", "table2-ps2", "--set nu=1.3");
    double r[3] = {NAN, NAN, NAN}, n[3] = {NAN, NAN, NAN}, v[3] = {NAN, NAN, NAN};
    double cost = NAN, cheap_cost = NAN, pv = NAN, pc = NAN;
    fputs("## Optimal viscoelastic parameters\n\n"
          "The paper: ρ = 0.9 and ν = 1.3 are optimal, each from a sweep with the other "
          "fixed.\n\n",
          f);
    const char *pw = "power %*g W average input, speed %*g m/s: cost of transport %lf";
    int bad = report_scan(o, 0, 2, "optimum rho %lf nu %lf", &r[0], &n[0]) ||
              report_scan(o, 0, 1, "motion %lf cm/s", &v[0]) || report_scan(o, 0, 1, pw, &cost) ||
              report_scan(o, 0, 2, "unbounded rho %lf nu %lf", &r[2], &n[2]) ||
              report_scan(o, 1, 1, "motion %lf cm/s", &v[2]) ||
              report_scan(op, 0, 1, "average %*g l/period = %*g cm/period, mean velocity %lf cm/s",
                          &pv) ||
              report_scan(op, 0, 1, pw, &pc);
    for (int k = 0; !bad; k++) {
        double a, b, s, co;
        if (report_scan(o, k, 4, " rho %lf nu %lf %lf %lf", &a, &b, &s, &co) != 0)
            break;
        r[1] = a, n[1] = b, v[1] = s, cheap_cost = co;
    }
    if (bad || !isfinite(r[1])) {
        report_failed(f, bad && op && op->status == 0 ? o : op);
        return -1;
    }
    char q[2][REPORT_CMD + 16];
    fprintf(f,
            "Ours: over both at once (the ranges of Figs. 3 and 8) the fastest stable forward "
            "motion with the rod above the horizontal is at ρ = %.4f, ν = %.4f, %.4g cm/s at a "
            "cost of transport of %.4g; the cheapest on the front of speed against cost is at "
            "ρ = %.4f, ν = %.2g, %.4g cm/s at %.4g; without the bound on the swing, ρ = %.4f, "
            "ν = %.4f, %.4g cm/s with the rod swinging past hanging (%s). At the paper's point "
            "%.4g cm/s at %.4g (%s).\n\n"
            "Why: the paper's point lies on the flat top of the speed, a few per cent below the "
            "optimum; the least damping is the cheapest, since the damping takes nearly all "
            "of the input.\n\n"
            "Figure: pareto-rho-nu.png.\n\n",
            r[0], n[0], v[0], cost, r[1], n[1], v[1], cheap_cost, r[2], n[2], v[2],
            report_q(q[0], sizeof q[0], o), pv, pc, report_q(q[1], sizeof q[1], op));
    char ours[200];
    snprintf(ours, sizeof ours, "ρ = %.4f, ν = %.4f: %.4g cm/s (%.4g at the paper's point)", r[0],
             n[0], v[0], pv);
    report_row_add(c, "optimal elasticity and viscosity", "ρ = 0.9, ν = 1.3", ours,
                   "both searched at once, the rod kept above the horizontal; a flat top",
                   "pareto-rho-nu.png", q[0]);
    return 0;
}
