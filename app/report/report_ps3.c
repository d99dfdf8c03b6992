/*
 * Table 2 PS3 and Fig. 14: the paper's stick-slip example moves "about 4.2 cm in one cycle with
 * the average velocity about 1.2 cm/s", with rho = 1.2, lambda = 10, nu = 0.6 and h, omega not
 * legible. Every number is read from a command: the runs from rest and in the steady state
 * (the exact model and the paper's own RK4 with Sign()), a search of (h, omega) for a motion
 * that travels with symmetric friction (capsule basins from the paper's start and with a
 * census of starts), the first cycle against h at the preset's omega (capsule sweep), the drift
 * against mu-/mu+ and the h that gives the paper's 4.2 cm per cycle with mu- = 3 mu+ (found by
 * bisection here, then quoted as the run at it), and the paper's stick criterion Eq. 36 against
 * the model's phases (capsule run --eq36).
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

/* The steady drift of p (100 + 100 periods, l per period), NAN when the run failed. */
static double steady(const capsule_params *p, const run_config *rc0)
{
    run_config rc = *rc0;
    rc.transient = 100;
    rc.periods = 100;
    rc.samples = 0;
    steady_summary s;
    analysis_run(p, &rc, NULL, &s, NULL);
    double v = s.status == CAP_OK ? s.avg_progression : NAN;
    analysis_summary_free(&s);
    return v;
}

/* The h in [lo, hi] at which p's steady drift is target l per period (bisection; the drift
 * grows with h there); NAN when it is not bracketed. */
static double h_for(const capsule_params *p0, const run_config *rc, double target, double lo,
                    double hi)
{
    capsule_params p = *p0;
    double flo, fhi;
    p.h = lo;
    flo = steady(&p, rc);
    p.h = hi;
    fhi = steady(&p, rc);
    if (!((flo - target) * (fhi - target) < 0))
        return NAN;
    for (int it = 0; it < 40 && hi - lo > 1e-6; it++) {
        double mid = 0.5 * (lo + hi);
        p.h = mid;
        double fm = steady(&p, rc);
        if (!isfinite(fm))
            return NAN;
        if ((fm - target) * (flo - target) > 0) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/* "cm per period" and the stuck share of `capsule run --preset table2-ps3 EXTRA`; 0 or -1. */
static const report_out *ps3_run(report_ctx *ctx, const char *extra, double *cm, double *stuck)
{
    const report_out *o = report_exec(ctx, "run", "table2-ps3", "%s", extra);
    *cm = *stuck = NAN;
    if (report_scan(o, 0, 1, "average %*g l/period = %lf cm/period", cm) != 0)
        return NULL;
    report_scan(o, 0, 1, "stuck %lf of the time", stuck);
    return o;
}

#define PS3_STEADY "--transient 100 --periods 100"

/* A basins catalogue (capsule basins' table): its ids, joined, and the shares of the last
 * line; 0, or -1 when the command failed. */
typedef struct catalogue {
    char ids[160];
    int n;
    double noper, stopped, forward;
} catalogue;

static int read_catalogue(const report_out *o, catalogue *k)
{
    memset(k, 0, sizeof *k);
    char id[16];
    int per;
    double share;
    for (int i = 0; report_scan(o, i, 3, "%15s %d %*s %*g %*g %*g %lf%%", id, &per, &share) == 0;
         i++)
        snprintf(k->ids + strlen(k->ids), sizeof k->ids - strlen(k->ids), "%s%s %.2f%%",
                 k->n++ ? ", " : "", id, share);
    return k->n > 0 && report_scan(o, 0, 3,
                                   "no period %lf%% (chaotic %*g%%), stopped %lf%%; forward "
                                   "%lf%% of the starts",
                                   &k->noper, &k->stopped, &k->forward) == 0
               ? 0
               : -1;
}

#define PS3_GRID   "--x h:0.1:3:15 --y omega:0.1:3:15 --transient 100 --periods 10"
#define PS3_CENSUS "--x h:0.1:3:5 --y omega:0.1:3:5 --starts 4 --transient 100 --periods 10"

/* The search for a travelling motion with symmetric friction, and the first cycle against h. */
static int ps3_search(report_ctx *ctx, FILE *f, double *first_cm)
{
    const report_out *og = report_exec(ctx, "basins", "table2-ps3",
                                       PS3_GRID " --lyapunov-periods 0 --csv ps3-search.csv");
    const report_out *oc = report_exec(ctx, "basins", "table2-ps3",
                                       PS3_CENSUS " --lyapunov-periods 0 --csv ps3-census.csv");
    const report_out *os = report_exec(ctx, "sweep", "table2-ps3",
                                       "--param h --from 0.1 --to 3 --steps 30 --transient 0 "
                                       "--periods 1");
    catalogue kg, kc;
    double hbest = NAN, best = -HUGE_VAL, h, v;
    for (int i = 0; report_scan(os, i, 2, " %lf up %lf", &h, &v) == 0; i++)
        if (v > best) {
            best = v;
            hbest = h;
        }
    if (read_catalogue(og, &kg) || read_catalogue(oc, &kc) || !isfinite(hbest)) {
        report_failed(f, read_catalogue(og, &kg) ? og : read_catalogue(oc, &kc) ? oc : os);
        return -1;
    }
    const report_out *o1 = report_exec(ctx, "run", "table2-ps3", "--set h=%g --periods 1", hbest);
    double cm = NAN;
    if (report_scan(o1, 0, 1, "average %*g l/period = %lf cm/period", &cm)) {
        report_failed(f, o1);
        return -1;
    }
    *first_cm = cm;
    char q[4][REPORT_CMD + 16], b[32];
    fprintf(f,
            "No travelling motion found over h and ω in [0.1, 3]: from the paper's start the "
            "runs reach %s, no period %.2f%%, lift-off %.2f%%, forward %.2f%% (%s); with 16 "
            "starts (θ0, θ′0) per cell, %s, forward %.2f%% (%s). At the preset's ω even the "
            "first cycle falls short of the paper's distance for every h in [0.1, 3] (%s): at "
            "most %s cm, at h = %g, the end of the range (%s).\n\n",
            kg.ids, kg.noper, kg.stopped, kg.forward, report_q(q[0], sizeof q[0], og), kc.ids,
            kc.forward, report_q(q[1], sizeof q[1], oc), report_q(q[2], sizeof q[2], os),
            report_num(b, sizeof b, cm), hbest, report_q(q[3], sizeof q[3], o1));
    return 0;
}

/* The anisotropic friction: the steady drift against mu-/mu+, and the h that gives the paper's
 * 4.2 cm per cycle with mu- = 3 mu+ (bisection here, then quoted as the run at it). */
static int ps3_aniso(report_ctx *ctx, const cli_run *r, FILE *f, double *hs)
{
    const capsule_params *p = &r->p;
    static const double ratio[] = {0.5, 1, 2, 3, 4};
    fputs("Anisotropic friction breaks the symmetry and the steady motion travels:\n\n"
          "| μ−/μ+ | steady drift (cm per cycle) | stuck share | command |\n|---|---|---|---|\n",
          f);
    int bad = 0;
    for (size_t i = 0; i < sizeof ratio / sizeof ratio[0]; i++) {
        char extra[160], q[REPORT_CMD + 16], b[32];
        snprintf(extra, sizeof extra, "--set mu_m=%g " PS3_STEADY, ratio[i] * p->mu_p);
        double cm, st;
        const report_out *o = ps3_run(ctx, extra, &cm, &st);
        if (!o) {
            bad = 1;
            continue;
        }
        fprintf(f, "| %g | %s | %.4f | %s |\n", ratio[i], report_num(b, sizeof b, cm), st,
                report_q(q, sizeof q, o));
    }
    capsule_params qp = *p;
    qp.mu_m = 3 * qp.mu_p;
    *hs = h_for(&qp, &r->rc, 4.2 / (100 * qp.l), 0.5, 1.0);
    if (!isfinite(*hs)) {
        fputs("\n(no h in [0.5, 1] gives 4.2 cm per cycle with μ− = 3 μ+)\n\n", f);
        return bad;
    }
    char extra[160], q[REPORT_CMD + 16], b[32];
    snprintf(extra, sizeof extra, "--set mu_m=%g --set h=%.4f " PS3_STEADY, qp.mu_m, *hs);
    const report_out *o = report_exec(ctx, "run", "table2-ps3", "%s", extra);
    double cm = NAN, vel = NAN, st = NAN;
    if (report_scan(o, 0, 2, "average %*g l/period = %lf cm/period, mean velocity %lf cm/s", &cm,
                    &vel) ||
        report_scan(o, 0, 1, "stuck %lf of the time", &st)) {
        report_failed(f, o);
        return -1;
    }
    fprintf(f,
            "\nThe capsule goes the way its friction is weaker, and from μ− = 2 μ+ on never "
            "slides backward. With μ− = %g and h = %.4f the steady state gives the paper's "
            "numbers: %s cm per cycle at %.3f cm/s, stuck %.4f of the time (%s): a fit of two "
            "free values to one number, what Fig. 14 needs, not what the paper used.\n\n",
            qp.mu_m, *hs, report_num(b, sizeof b, cm), vel, st, report_q(q, sizeof q, o));
    return bad;
}

/* Eq. 36 against the model's phases over 10 steady cycles, at the preset and at (mu-, h). */
static int ps3_eq36(report_ctx *ctx, FILE *f, double mu_m, double hs)
{
    const report_out *o[2] = {
        report_exec(ctx, "run", "table2-ps3", "--transient 100 --periods 10 --samples 400 --eq36"),
        report_exec(ctx, "run", "table2-ps3",
                    "--set mu_m=%g --set h=%.4f --transient 100 --periods 10 --samples 400 --eq36",
                    mu_m, hs)};
    double st[2], sl[2];
    for (int k = 0; k < 2; k++)
        if (report_scan(o[k], 0, 2,
                        "eq36 margin >= 0 (no slide predicted) in %lf of the stuck samples and "
                        "%lf of the sliding ones",
                        &st[k], &sl[k])) {
            report_failed(f, o[k]);
            return -1;
        }
    char q[2][REPORT_CMD + 16];
    fprintf(f,
            "The paper's stick criterion, Eq. 36, drawn under Fig. 14's panels: over 10 steady "
            "cycles it predicts no slide in %.4f of the stuck time and %.4f of the sliding time "
            "(%s), with μ− = 3 μ+ in %.4f and %.4f (%s). It is not the model's stick test: its "
            "horizontal force has a ρ θ cos θ term Eq. 15 has not, its normal force lacks Eq. "
            "4's damping term.\n\n",
            st[0], sl[0], report_q(q[0], sizeof q[0], o[0]), st[1], sl[1],
            report_q(q[1], sizeof q[1], o[1]));
    return 0;
}

int report_ps3(report_ctx *ctx, FILE *f)
{
    cli_run r;
    if (report_run_of(ctx, "table2-ps3", CLI_TASK_RUN, &r) != 0)
        return -1;
    double c1, c10, cs, st, Ts = NAN, k1, k10, st10;
    char q[6][REPORT_CMD + 16], b[5][32];
    const report_out *oi = report_exec(ctx, "info", "table2-ps3", NULL);
    const report_out *o1 = ps3_run(ctx, "--periods 1", &c1, &st);
    const report_out *o10 = ps3_run(ctx, "", &c10, &st10);
    const report_out *os = ps3_run(ctx, PS3_STEADY, &cs, &st);
    const report_out *r1 = ps3_run(ctx, "--set friction=sign --method rk4 --periods 1", &k1, &st10);
    const report_out *r10 = ps3_run(ctx, "--set friction=sign --method rk4", &k10, &st10);
    fputs("## Table 2 PS3 (Fig. 14): about 4.2 cm per cycle at 1.2 cm/s\n\n", f);
    if (!o1 || !o10 || !os || !r1 || !r10 ||
        report_scan(oi, 0, 1, "period T = %*g (tau) = %lf s", &Ts)) {
        report_failed(f, !o1 ? o1 : !o10 ? o10 : !os ? os : !r1 ? r1 : !r10 ? r10 : oi);
        cli_run_free(&r);
        return -1;
    }
    fprintf(f,
            "The paper's h and ω are illegible; the preset takes ω = %.3g, a cycle of %.4g s "
            "(%s), from the paper's 4.2 cm at 1.2 cm/s, and h = %.3g. "
            "From rest the capsule moves %s cm in the first cycle (%s) and %s cm per cycle over "
            "the first ten (%s); in the steady state %s cm per cycle, stuck %.4f of the time "
            "(%s). The paper's method, RK4 with Sign() at T/1000, gives %s cm and %s cm per "
            "cycle (%s, %s). Only the first cycle moves the capsule (Fig. 14a); then it "
            "shuttles in place (Fig. 14b).\n\n",
            r.p.omega, Ts, report_q(q[0], sizeof q[0], oi), r.p.h, report_num(b[0], 32, c1),
            report_q(q[1], sizeof q[1], o1), report_num(b[1], 32, c10),
            report_q(q[2], sizeof q[2], o10), report_num(b[2], 32, cs), st,
            report_q(q[3], sizeof q[3], os), report_num(b[3], 32, k1), report_num(b[4], 32, k10),
            report_q(q[4], sizeof q[4], r1), report_q(q[5], sizeof q[5], r10));
    double first = NAN, hs = NAN;
    int bad = ps3_search(ctx, f, &first);
    bad |= ps3_aniso(ctx, &r, f, &hs);
    if (isfinite(hs))
        bad |= ps3_eq36(ctx, f, 3 * r.p.mu_p, hs);
    fputs("Figure: fig14-stickslip.png, fig14-anisotropic.png, "
          "fig14-stickslip-anisotropic.png.\n\n",
          f);
    char s[200], why[240], bf[32];
    snprintf(s, sizeof s, "steady drift 0 wherever (h, ω) was searched; the first cycle %s cm",
             report_num(bf, sizeof bf, c1));
    snprintf(why, sizeof why,
             "the symmetry forbids a steady drift; μ− = 3 μ+ with h = %.4f gives the paper's "
             "numbers",
             hs);
    report_row_add(ctx, "PS3 moves 4.2 cm per cycle at 1.2 cm/s (Fig. 14)", "4.2 cm, 1.2 cm/s", s,
                   why, "fig14-stickslip.png", q[1]);
    cli_run_free(&r);
    return bad;
}
