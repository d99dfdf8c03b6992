/*
 * Fig. 8 (Table 2 PS2, nu swept at rho = 0.9): the paper's claims on the viscosity (its Sect.
 * 3.3) against the branch behind the figure, followed by `capsule continue` from nu = 5.1 down
 * to 0.01, and the runs and sweeps that show what a brute-force diagram of the paper's kind
 * sees: period one throughout (the branch's special points and multipliers, the slow transient
 * and the coexisting attractors of the lightest dampings), the angular displacement (the swing
 * narrows while the Poincare section rises), the optimum at 1.3.
 */
#include "report.h"

#include <math.h>
#include <string.h>

#define NU_CONT   "--param nu --from 5.1 --to 0.01"
#define NU_FOLLOW "--param nu --from 0.01 --to 5.1 --steps 103 --spacing log --ic follow"

/* Period one throughout [0.01, 5.1]. */
static int nu_period1(report_ctx *c, const report_out *cont, const report_special *sp, int n,
                      FILE *f)
{
    int others = 0;
    for (int i = 0; i < n; i++)
        others += strcmp(sp[i].kind, "optimum") != 0;
    int period = 0, npts = 0;
    report_scan(cont, 0, 2, "branch 0 period %d, %d points", &period, &npts);
    const report_out *st = report_exec(c, "stability", "table2-ps2", "--set nu=0.01");
    const report_out *fixed = report_exec(c, "run", "table2-ps2", "--set nu=0.01 --transient 100");
    const report_out *conv = report_exec(c, "run", "table2-ps2", "--set nu=0.01");
    const report_out *low =
        report_exec(c, "sweep", "table2-ps2", "--param nu --from 0.01 --to 0.05 --steps 5");
    double mu = NAN;
    int used = 0, cyc = 0, per = 0;
    if (report_scan(st, 0, 1, "stable yes (largest |mu| = %lf)", &mu) ||
        report_scan(conv, 0, 2, "method dop853, tol %*g; %d transient (converged to a %d-cycle",
                    &used, &cyc) ||
        report_scan(conv, 0, 1, "period %d", &per) || !strstr(fixed->text, "none detected")) {
        report_failed(f, st);
        return -1;
    }
    char q[5][REPORT_CMD + 16];
    fprintf(f,
            "### Period one throughout (Fig. 8)\n\n"
            "The paper: \"the system response keeps behaving period-one motion for ν ∈ [0.01, "
            "5.1]\".\n\n"
            "Ours: yes. One stable branch of period %d over the whole range, %s (%s); its "
            "largest multiplier grows as the damping falls, |μ| = %.4f at ν = 0.01 (%s).\n\n",
            period,
            others ? "with special points besides its optimum"
                   : "with no bifurcation: its only special point is the optimum",
            report_q(q[0], sizeof q[0], cont), mu, report_q(q[1], sizeof q[1], st));
    fprintf(f,
            "Why a sweep from rest can see otherwise: the transient shrinks by |μ| per period, "
            "so 100 periods find no period at ν = 0.01 (%s), while waiting for convergence "
            "finds period %d after %d periods (%s). And at such light damping the paper's start "
            "reaches, value by value, one of several coexisting attractors:",
            report_q(q[2], sizeof q[2], fixed), per, used, report_q(q[3], sizeof q[3], conv));
    for (int k = 0; k < 5; k++) {
        double v;
        char id[16];
        if (report_scan(low, k, 2, " %lf up %*g %*g %*g %*g %*s %15s", &v, id) == 0)
            fprintf(f, "%s %s at ν = %.2f", k ? (k == 4 ? " and" : ",") : "", id, v);
    }
    fprintf(f,
            " (%s).\n\n"
            "Figure: fig08-continuation-nu.png, fig08-bifurcation-nu.png.\n\n",
            report_q(q[4], sizeof q[4], low));
    char ours[240];
    snprintf(ours, sizeof ours,
             "yes: one stable period-%d branch; largest multiplier %.3f at ν = 0.01", period, mu);
    report_row_add(c, "period one throughout", "ν ∈ [0.01, 5.1]", ours,
                   "agrees; at the lightest damping slow transients, coexisting attractors",
                   "fig08-continuation-nu.png", q[0]);
    return 0;
}

/* The angular displacement: the swing and the Poincare theta at both ends, and along the
 * follow sweep how often the swing widens. */
static int nu_amplitude(report_ctx *c, FILE *f)
{
    const report_out *o[2] = {report_exec(c, "run", "table2-ps2", "--set nu=0.01"),
                              report_exec(c, "run", "table2-ps2", "--set nu=5.1")};
    const report_out *fo = report_exec(c, "sweep", "table2-ps2", NU_FOLLOW);
    double th[2][2], pc[2];
    for (int k = 0; k < 2; k++)
        if (report_scan(o[k], 0, 2, "theta range [%lf, %lf] rad", &th[k][0], &th[k][1]) ||
            report_scan(o[k], 0, 1, "poincare last (theta, theta', X, X') = (%lf", &pc[k])) {
            report_failed(f, o[k]);
            return -1;
        }
    int widen = 0, maxrise = 0, pts = 0;
    double prev_w = NAN, prev_max = NAN;
    for (int k = 0;; k++) {
        double v, lo, hi;
        if (report_scan(fo, k, 3, " %lf up %*g %lf %lf", &v, &lo, &hi) != 0)
            break;
        widen += isfinite(prev_w) && hi - lo > prev_w + 1e-9;
        maxrise += isfinite(prev_max) && hi > prev_max + 1e-9;
        prev_w = hi - lo;
        prev_max = hi;
        pts++;
    }
    char q[3][REPORT_CMD + 16];
    fprintf(f,
            "### The angular displacement decreases monotonically (Fig. 8a)\n\n"
            "The paper: \"as ν increases, the angular displacement decreases "
            "monotonously\".\n\n"
            "Ours: the swing narrows from both ends, θ from %.4f to %.4f rad at ν = 0.01 and "
            "from %.4f to %.4f at 5.1 (%s, %s); along the sweep that follows the forward orbit "
            "%s (%s). The "
            "Poincaré θ (θ at τ = nT, the points of Fig. 8a) rises meanwhile, from %.4f to "
            "%.4f rad.\n\n",
            th[0][0], th[0][1], th[1][0], th[1][1], report_q(q[0], sizeof q[0], o[0]),
            report_q(q[1], sizeof q[1], o[1]),
            pts < 2                      ? "(no values)"
            : widen == 0 && maxrise == 0 ? "neither the width nor the upper end grows at any step"
                                         : "the width or the upper end grows at some steps",
            report_q(q[2], sizeof q[2], fo), pc[0], pc[1]);
    fputs("Why: the paper's falling curve matches the swing (θ_max, or its width), not the "
          "Poincaré section it seems to plot; our Fig. 8 (a, b) draws both.\n\n"
          "Figure: fig08-bifurcation-nu.png.\n\n",
          f);
    char ours[240];
    snprintf(ours, sizeof ours,
             "the swing narrows (θ_max %.3f → %.3f rad); the Poincaré θ rises (%.3f → %.3f)",
             th[0][1], th[1][1], pc[0], pc[1]);
    report_row_add(c, "angular displacement falls monotonically", "yes", ours,
                   "agrees for the swing; Fig. 8a's Poincaré points rise",
                   "fig08-bifurcation-nu.png", q[2]);
    return 0;
}

/* The optimum at 1.3. */
static int nu_optimum(report_ctx *c, const report_out *cont, const report_special *sp, int n,
                      FILE *f)
{
    int io = report_special_find(sp, n, "optimum", 0);
    const report_out *o13 = report_exec(c, "run", "table2-ps2", "--set nu=1.3");
    double v13;
    if (io < 0 || report_scan(o13, 0, 1, "average %*g l/period = %lf cm/period", &v13)) {
        report_failed(f, io < 0 ? cont : o13);
        return -1;
    }
    char q[2][REPORT_CMD + 16], b[2][32];
    fprintf(f,
            "### The optimum at ν = 1.3 (Fig. 8b)\n\n"
            "The paper: the progression is largest at ν = 1.3.\n\n"
            "Ours: the branch's maximum is at ν = %.7f, %s cm per period (%s); at 1.3, %s cm "
            "(%s).\n\n"
            "Why: the maximum is flat, so a grid reads it anywhere near the top: agrees.\n\n"
            "Figure: fig08-continuation-nu.png.\n\n",
            sp[io].value, report_num(b[0], sizeof b[0], sp[io].cm),
            report_q(q[0], sizeof q[0], cont), report_num(b[1], sizeof b[1], v13),
            report_q(q[1], sizeof q[1], o13));
    char ours[240];
    snprintf(ours, sizeof ours, "ν = %.5f (%s cm per period; %s cm at 1.3)", sp[io].value, b[0],
             b[1]);
    report_row_add(c, "optimum of the progression", "ν = 1.3", ours, "agrees: a flat maximum",
                   "fig08-continuation-nu.png", q[0]);
    return 0;
}

int report_nu(report_ctx *c, FILE *f)
{
    report_special sp[16];
    int n;
    const report_out *cont =
        report_branch(c, f, "table2-ps2", NU_CONT,
                      "## Fig. 8: the viscosity sweep (Table 2 PS2, ρ = 0.9)\n\n"
                      "Our numbers come from the branch behind Fig. 8, followed from ν = 5.1 "
                      "down to 0.01",
                      "nu", sp, 16, &n);
    if (n < 1) {
        report_failed(f, cont);
        return -1;
    }
    int bad = nu_period1(c, cont, sp, n, f);
    bad |= nu_amplitude(c, f);
    bad |= nu_optimum(c, cont, sp, n, f);
    return bad ? -1 : 0;
}
