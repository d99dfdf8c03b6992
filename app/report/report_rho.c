/*
 * Fig. 3 (Table 2 PS1, rho swept at nu = 0.8): the paper's claims on the elasticity (its Sect.
 * 3.2) against the branch of periodic orbits behind the figure, followed by `capsule continue`
 * and read from that command's output: the grazing at rho = 0.25, the four extrema of the
 * progression, no net progress at 0.5 and 0.7; and what the paper leaves out, where the swing
 * passes the horizontal and the hanging position (each crossing found by bisection on capsule
 * run's own steady state, then quoted as the capsule run at it).
 */
#include "report.h"

#include <math.h>
#include <string.h>

#include "status.h"

#define RHO_CONT "--param rho --from 0.05 --to 1.5"
#define NSP      48

/* The rho in [lo, hi] at which the swing's end (0: theta_min, 1: theta_max) of Table 2 PS1's
 * steady state (as capsule run computes it) is level, by bisection; NAN when not bracketed. */
static double crossing(const report_ctx *c, int end, double level, double lo, double hi)
{
    cli_run r;
    if (report_run_of(c, "table2-ps1", CLI_TASK_RUN, &r) != 0) {
        cli_run_free(&r);
        return NAN;
    }
    double f[2] = {NAN, NAN}, x[2] = {lo, hi};
    for (int it = 0; it < 40; it++) {
        int k = it < 2 ? it : 2;
        double rho = k < 2 ? x[k] : 0.5 * (x[0] + x[1]);
        capsule_params p = r.p;
        p.rho = rho;
        steady_summary s;
        analysis_run(&p, &r.rc, NULL, &s, NULL);
        double v = s.status == CAP_OK ? (end ? s.theta_max : s.theta_min) - level : NAN;
        analysis_summary_free(&s);
        if (!isfinite(v) || (k == 1 && !(f[0] * v < 0))) {
            cli_run_free(&r);
            return NAN;
        }
        if (k < 2) {
            f[k] = v;
            continue;
        }
        int side = (v * f[0] > 0) ? 0 : 1;
        x[side] = rho;
        f[side] = v;
        if (x[1] - x[0] < 2e-6)
            break;
    }
    cli_run_free(&r);
    return 0.5 * (x[0] + x[1]);
}

/* The swing at rho = v (capsule run): theta_min, theta_max into th; 0 or -1. */
static const report_out *swing_at(report_ctx *c, double rho, double th[2])
{
    const report_out *o = report_exec(c, "run", "table2-ps1", "--set rho=%.4f", rho);
    th[0] = th[1] = NAN;
    if (report_scan(o, 0, 2, "theta range [%lf, %lf] rad", &th[0], &th[1]) != 0)
        return NULL;
    return o;
}

/* The grazing at 0.25 and the swing's geometry. */
static int rho_grazing(report_ctx *c, const report_out *cont, const report_special *sp, int n,
                       FILE *f)
{
    char q1[REPORT_CMD + 16], q2[REPORT_CMD + 16], q3[REPORT_CMD + 16], q4[REPORT_CMD + 16];
    int ist = report_special_find(sp, n, "stick", 0);
    if (ist < 0 || n < 1) {
        report_failed(f, cont);
        return -1;
    }
    fprintf(f,
            "### Grazing at ρ = 0.25 (Fig. 3a)\n\n"
            "The paper: \"a grazing of angular displacement occurs at ρ = 0.25\".\n\n"
            "Ours: nothing happens at 0.25. From ρ = 0.05 to the onset of sticking at ρ = %.8f "
            "each period is a forward slip and a backward one, never stuck (%s).\n\n",
            sp[ist].value, report_q(q1, sizeof q1, cont));
    /* the swing: theta = 0 upright, pi/2 horizontal (leaning back), pi hanging */
    double r_half_max = crossing(c, 1, M_PI / 2, 0.6, 0.9);
    double r_half_min = crossing(c, 0, M_PI / 2, 0.3, 0.5);
    double r_pi = crossing(c, 1, M_PI, 0.1, 0.25);
    double a[2], b[2], d[2], e[2];
    const report_out *oa = swing_at(c, r_half_max, a), *ob = swing_at(c, r_half_min, b);
    const report_out *od = swing_at(c, r_pi, d), *oe = swing_at(c, sp[ist].value, e);
    if (!oa || !ob || !od || !oe) {
        fputs("**The swing's crossings could not be computed.**\n\n", f);
        return -1;
    }
    fprintf(f,
            "Why, and what the paper leaves out: as the spring softens the swing sinks. Its "
            "lower end passes the horizontal at ρ = %.4f (θ from %.4f to %.4f rad, %s); the "
            "whole swing lies below the horizontal from ρ = %.4f down (θ from %.4f, %s); it "
            "passes the hanging position at ρ = %.4f (θ up to %.4f, %s). Sticking begins when "
            "the upper turning point reaches the horizontal: θ from %.4f rad at ρ = %.4f (%s). "
            "A rod swinging past hanging needs room a real capsule may lack; the paper's "
            "\"grazing\" may be that, but the model has no event there.\n\n"
            "Figure: fig03-continuation-rho.png, fig03-bifurcation-rho.png.\n\n",
            r_half_max, a[0], a[1], report_q(q1, sizeof q1, oa), r_half_min, b[0],
            report_q(q2, sizeof q2, ob), r_pi, d[1], report_q(q3, sizeof q3, od), e[0],
            sp[ist].value, report_q(q4, sizeof q4, oe));
    char ours[240];
    snprintf(ours, sizeof ours, "no event at 0.25; the first, sticking, at %.4f", sp[ist].value);
    report_q(q1, sizeof q1, cont);
    report_row_add(c, "grazing of the angular displacement", "ρ = 0.25", ours,
                   "the branch is smooth there; the swing passes hanging at a lower ρ",
                   "fig03-continuation-rho.png", q1);
    return 0;
}

/* The four extrema. */
static int rho_extrema(report_ctx *c, const report_out *cont, const report_special *sp, int n,
                       FILE *f)
{
    int io[4] = {-1, -1, -1, -1};
    for (int i = 0, k = 0; i < n && k < 4; i++)
        if (strcmp(sp[i].kind, "optimum") == 0)
            io[k++] = i;
    if (io[3] < 0) {
        fputs("**The branch has fewer than four extrema: the computation changed.**\n\n", f);
        return -1;
    }
    double v09, v025;
    const report_out *o09 = report_exec(c, "run", "table2-ps1", "--set rho=0.9");
    const report_out *o025 = report_exec(c, "run", "table2-ps1", "--set rho=0.25");
    if (report_scan(o09, 0, 1, "average %*g l/period = %lf cm/period", &v09) ||
        report_scan(o025, 0, 1, "average %*g l/period = %lf cm/period", &v025)) {
        report_failed(f, o09);
        return -1;
    }
    char q[REPORT_CMD + 16], q2[REPORT_CMD + 16], q3[REPORT_CMD + 16], b[4][32], b9[32], b25[32];
    for (int k = 0; k < 4; k++)
        report_num(b[k], sizeof b[k], sp[io[k]].cm);
    fprintf(f,
            "### The extrema of the progression (Fig. 3b)\n\n"
            "The paper: maximum at ρ = 0.9, minimum at 0.25, a local maximum and minimum at "
            "0.65 and 0.75.\n\n"
            "Ours: minimum at ρ = %.8f (%s cm per period), local maximum at %.8f (%s cm, a "
            "corner where sticking begins), local minimum at %.8f (%s cm), maximum at %.8f (%s "
            "cm) (%s). At the paper's 0.9 and 0.25: %s and %s cm (%s, %s).\n\n"
            "Why: the same shape, shifted to smaller ρ; no integrator, step, Sign() or printed "
            "parameter we tried moves it back (section \"The paper's numerics\"): open.\n\n"
            "Figure: fig03-continuation-rho.png.\n\n",
            sp[io[0]].value, b[0], sp[io[1]].value, b[1], sp[io[2]].value, b[2], sp[io[3]].value,
            b[3], report_q(q, sizeof q, cont), report_num(b9, sizeof b9, v09),
            report_num(b25, sizeof b25, v025), report_q(q2, sizeof q2, o09),
            report_q(q3, sizeof q3, o025));
    char ours[240];
    snprintf(ours, sizeof ours, "max %.4f, min %.4f; local max %.4f (a corner), local min %.4f",
             sp[io[3]].value, sp[io[0]].value, sp[io[1]].value, sp[io[2]].value);
    report_row_add(c, "extrema of the progression", "max 0.9, min 0.25; local 0.65, 0.75", ours,
                   "the same shape, shifted; no numerics or parameter explains it: open",
                   "fig03-continuation-rho.png", q);
    return 0;
}

/* Where the progression map's zero contour crosses nu = 0.8, as its figure's note says: one
 * sentence into f, nothing when the figure failed. */
static void map_zeros(report_ctx *c, FILE *f)
{
    long k = report_figure_find("map-rho-nu.png");
    const report_out *o = k >= 0 ? report_figure_out(c, (size_t)k) : NULL;
    const char *t =
        o && o->status == 0 ? strstr(o->text, "the zero contour crosses ν = 0.8 at ρ = ") : NULL;
    double z[4];
    int n = t ? sscanf(t + strlen("the zero contour crosses ν = 0.8 at ρ = "), "%lf, %lf, %lf, %lf",
                       &z[0], &z[1], &z[2], &z[3])
              : 0;
    if (n < 1)
        return;
    fputs("From the paper's start the map of the plane crosses zero on ν = 0.8 at ρ =", f);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s %g", i ? (i + 1 == n ? " and" : ",") : "", z[i]);
    char q[REPORT_CMD + 16];
    fprintf(f, " (%s).", report_q(q, sizeof q, o));
}

/* No net progress at 0.5 and 0.7: the runs there and the zeros of the branch (the zero curves
 * of the plane where they meet nu = 0.8). */
static int rho_zeros(report_ctx *c, FILE *f)
{
    double v[2];
    const report_out *o[2] = {report_exec(c, "run", "table2-ps1", "--set rho=0.5"),
                              report_exec(c, "run", "table2-ps1", "--set rho=0.7")};
    for (int k = 0; k < 2; k++)
        if (report_scan(o[k], 0, 1, "average %*g l/period = %lf cm/period", &v[k])) {
            report_failed(f, o[k]);
            return -1;
        }
    char q[2][REPORT_CMD + 16], b[2][32];
    fprintf(f,
            "### No net progress at ρ = 0.5 and 0.7 (Figs. 5a, 7)\n\n"
            "The paper: at ρ = 0.5 and 0.7 the capsule oscillates without net progress.\n\n"
            "Ours: %s cm per period at 0.5, %s cm at 0.7 (%s, %s). ",
            report_num(b[0], sizeof b[0], v[0]), report_num(b[1], sizeof b[1], v[1]),
            report_q(q[0], sizeof q[0], o[0]), report_q(q[1], sizeof q[1], o[1]));
    const report_out *zo = report_exec(c, "continue", "table2-ps1",
                                       RHO_CONT " --param2 nu --from2 0.01 --to2 5.1 --curve zero");
    double z0 = NAN, zr = NAN, zn = NAN;
    char qz[REPORT_CMD + 16];
    if (report_scan(zo, 0, 1, "curve 0 zero (period %*d), %*d points, from rho = %lf", &z0) == 0 &&
        report_scan(zo, 0, 2, " and at rho = %lf, nu = %lf", &zr, &zn) == 0)
        fprintf(f,
                "The progression first changes sign at ρ = %.6f; followed in (ρ, ν) that zero "
                "reaches ρ = %.4f at ν = %.2f (%s). ",
                z0, zr, zn, report_q(qz, sizeof qz, zo));
    map_zeros(c, f);
    fputs("\n\nWhy: the paper's first value lies next to a zero of our curve, its second past "
          "it, on the climb to the maximum: the shift above.\n\nFigure: "
          "fig07-displacement-rho-low.png, map-rho-nu.png.\n\n",
          f);
    char ours[240];
    snprintf(ours, sizeof ours, "%s cm per period at 0.5, %s at 0.7", b[0], b[1]);
    report_row_add(c, "no net progress", "ρ = 0.5 and 0.7", ours,
                   "0.5 is next to a zero of our curve, 0.7 past it: the shift",
                   "fig07-displacement-rho-low.png", q[0]);
    return 0;
}

int report_rho(report_ctx *c, FILE *f)
{
    report_special sp[NSP];
    int n;
    const report_out *cont =
        report_branch(c, f, "table2-ps1", RHO_CONT,
                      "## Fig. 3: the elasticity sweep (Table 2 PS1, ν = 0.8)\n\n"
                      "Our numbers come from the branch of periodic orbits behind Fig. 3, "
                      "followed in ρ by continuation",
                      "rho", sp, NSP, &n);
    if (n < 1) {
        report_failed(f, cont);
        return -1;
    }
    int bad = rho_grazing(c, cont, sp, n, f);
    bad |= rho_extrema(c, cont, sp, n, f);
    bad |= rho_zeros(c, f);
    return bad ? -1 : 0;
}
