/*
 * Table 2 PS3 and Fig. 14: the paper's stick-slip example moves "about 4.2 cm in one cycle with
 * the average velocity about 1.2 cm/s", with rho = 1.2, lambda = 10, nu = 0.6 and h, omega not
 * legible. This section searches (h, omega) for a motion that crawls so with symmetric friction
 * (the steady drift and the attractors of a census over the grid, core/map.c and
 * core/basins.c), says what is transient (the first cycle from rest over the same grid), and
 * shows what anisotropic friction mu- != mu+ does instead: the drift against mu-/mu+ at the
 * preset's (h, omega), and the h that gives the paper's 4.2 cm per cycle at its 1.2 cm/s.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analytic.h"
#include "basins.h"
#include "map.h"
#include "status.h"

/* A map of PS3 over h x omega (n x n on [0.1, 3]^2) with the run lengths given. */
static int ps3_map(const report_ctx *ctx, const cli_run *r, int n, int transient, int periods,
                   map_result *m)
{
    map_config c;
    memset(&c, 0, sizeof c);
    c.x = (map_axis){params_find("h"), 0.1, 3.0, n};
    c.y = (map_axis){params_find("omega"), 0.1, 3.0, n};
    c.threads = ctx->threads;
    c.attractors = transient > 0;
    c.run = r->rc;
    c.run.transient = transient;
    c.run.periods = periods;
    c.run.samples = 0;
    return map_run(&r->p, &c, m, NULL, NULL);
}

/* The steady state of p (100 + 100 periods): drift, stuck share and orbit sequence. */
static int steady(const capsule_params *p, const run_config *rc0, double *drift, double *stick,
                  char *seq, size_t len)
{
    run_config rc = *rc0;
    rc.transient = 100;
    rc.periods = 100;
    rc.samples = 0;
    steady_summary s;
    analysis_run(p, &rc, NULL, &s, NULL);
    int st = s.status;
    *drift = st == CAP_OK ? s.avg_progression : NAN;
    *stick = st == CAP_OK ? s.stick_fraction : NAN;
    if (seq && len) {
        seq[0] = '\0';
        attractor_config ac;
        attractor_config_default(&ac);
        ac.opt = rc.opt;
        attractor_orbit o;
        if (st == CAP_OK && attractor_identify(p, &ac, &s, &o) == CAP_OK &&
            o.cls == ATTR_PERIODIC) {
            char kind[ATTRACTOR_ID_LEN];
            snprintf(seq, len, "%s: %s", attractor_kind(&o, kind, sizeof kind), o.sequence);
        }
    }
    analysis_summary_free(&s);
    return st;
}

/* The average over the first `periods` cycles from the start (l per cycle). */
static double from_rest(const capsule_params *p, const run_config *rc0, int periods)
{
    run_config rc = *rc0;
    rc.transient = 0;
    rc.periods = periods;
    rc.samples = 0;
    steady_summary s;
    analysis_run(p, &rc, NULL, &s, NULL);
    double v = s.status == CAP_OK ? s.avg_progression : NAN;
    analysis_summary_free(&s);
    return v;
}

/* Eq. 36 against the model's own stick test over `periods` steady cycles (after `transient`):
 * the shares of the stuck time and of the slipping time in which its margin is >= 0 ("no
 * sliding"), from samples on a fine grid; -1 when the run failed. */
static int eq36_agreement(const capsule_params *p, const run_config *rc0, int transient,
                          int periods, double *stuck_ok, double *slip_ok)
{
    run_config rc = *rc0;
    rc.converge = 0;
    rc.transient = transient;
    rc.periods = periods;
    rc.samples = 400;
    steady_summary s;
    trajectory t;
    traj_init(&t);
    int st = analysis_run(p, &rc, NULL, &s, &t);
    size_t nst = 0, nsl = 0, okst = 0, oksl = 0;
    for (size_t i = 0; st == CAP_OK && i < t.n; i++) {
        int ok = analytic_eq36_margin(p, t.s[i].y, t.s[i].thdd) >= 0;
        if (t.s[i].phase == PHASE_STICK) {
            nst++;
            okst += ok;
        } else {
            nsl++;
            oksl += ok;
        }
    }
    *stuck_ok = nst ? (double)okst / (double)nst : NAN;
    *slip_ok = nsl ? (double)oksl / (double)nsl : NAN;
    traj_free(&t);
    analysis_summary_free(&s);
    return st == CAP_OK ? 0 : -1;
}

/* The search with symmetric friction: the steady map, the census, the first cycle. */
static int search(report_ctx *ctx, const cli_run *r, FILE *f, double *first_best)
{
    map_result m, m1;
    int st = ps3_map(ctx, r, 30, 100, 50, &m);
    int st1 = ps3_map(ctx, r, 30, 0, 1, &m1);
    if (st != CAP_OK || st1 != CAP_OK) {
        fprintf(f, "**The search failed (%s).**\n\n", cap_status_str(st ? st : st1));
        map_result_free(&m);
        map_result_free(&m1);
        return -1;
    }
    size_t n = (size_t)m.nx * (size_t)m.ny, nsym = 0, nasym = 0, nstop = 0, nnop = 0;
    double worst = 0;
    for (size_t k = 0; k < n; k++) {
        const map_point *pt = &m.pts[k];
        if (pt->s.status != CAP_OK) {
            nstop++;
            continue;
        }
        if (!pt->s.period) {
            nnop++;
            continue;
        }
        worst = fmax(worst, fabs(pt->s.avg_progression));
        if (pt->attractor.symmetric)
            nsym++;
        else
            nasym++;
    }
    /* the first cycle: the longest, and the slowest one that reaches 4.2 cm */
    double best = -HUGE_VAL, bh = NAN, bw = NAN, sh = NAN, sw = NAN, sd = NAN, svel = HUGE_VAL;
    for (size_t k = 0; k < n; k++) {
        const map_point *pt = &m1.pts[k];
        if (pt->s.status != CAP_OK)
            continue;
        capsule_params p = r->p;
        p.h = pt->x;
        p.omega = pt->y;
        double cm = analysis_cm_per_period(&p, pt->s.avg_progression);
        double vel = analysis_velocity_cm_s(&p, pt->s.avg_progression);
        if (cm > best) {
            best = cm;
            bh = pt->x;
            bw = pt->y;
        }
        if (cm >= 4.2 && vel < svel) {
            svel = vel;
            sh = pt->x;
            sw = pt->y;
            sd = cm;
        }
    }
    *first_best = best;
    double v10 = NAN;
    if (isfinite(sh)) {
        capsule_params p = r->p;
        p.h = sh;
        p.omega = sw;
        v10 = analysis_cm_per_period(&p, from_rest(&p, &r->rc, 10));
    }
    /* the census: other attractors from other starts */
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){params_find("h"), 0.1, 3.0, 10};
    c.y = (map_axis){params_find("omega"), 0.1, 3.0, 10};
    c.threads = ctx->threads;
    c.run = r->rc;
    c.run.transient = 100;
    c.run.periods = 40;
    c.run.samples = 0;
    c.attr.opt = r->rc.opt;
    c.starts = 4;
    basins_result b;
    int cst = basins_run(&r->p, &c, &b, NULL, NULL);
    char kinds[256] = "";
    for (int k = 0; cst == CAP_OK && k < b.cat.n; k++)
        snprintf(kinds + strlen(kinds), sizeof kinds - strlen(kinds), "%s%s", k ? ", " : "",
                 b.cat.e[k].id);
    fprintf(f,
            "- Symmetric friction (mu+ = mu- = 0.01): h and omega each over "
            "[0.1, 3] in 30 values, every point from the paper's start, 100 + 50 periods. "
            "Periodic at %zu points, %zu of them self-symmetric and %zu not; %zu without a "
            "period, %zu lift off. The largest steady drift of any of them is %.1e l per "
            "period: none crawls. A census of 10 x 10 of those points with 4 x 4 starts each "
            "(theta0 in [-pi, pi], theta'0 in [-3, 3]) finds the kinds %s%s: no asymmetric "
            "motion, so no mirror pair that could travel, was found for rho = 1.2 in that "
            "range.\n",
            nsym + nasym, nsym, nasym, nnop, nstop, worst, cst == CAP_OK ? kinds : "(failed)",
            cst == CAP_OK ? "" : "");
    fprintf(f,
            "- What moves the capsule is the transient from rest: over the same grid the first "
            "cycle alone covers up to %.2f cm (h = %.2g, omega = %.2g). It reaches the paper's "
            "4.2 cm%s",
            best, bh, bw, isfinite(sh) ? "" : " nowhere.\n");
    if (isfinite(sh))
        fprintf(f,
                " at the lowest speed at h = %.2g, omega = %.2g (%.2f cm in a cycle of %.2f s, "
                "%.2f cm/s), and there the first 10 cycles average %.2f cm per cycle, the "
                "steady state 0: the paper's 4.2 cm and 1.2 cm/s cannot both hold even for the "
                "first cycle (1.2 cm/s at 4.2 cm per cycle needs a 3.5 s cycle, omega = "
                "0.314).\n",
                sh, sw, sd, 2 * M_PI / (sw * params_omega_n(&r->p)), svel, v10);
    basins_result_free(&b);
    map_result_free(&m);
    map_result_free(&m1);
    return 0;
}

/* The h in [lo, hi] at which p's steady drift is target l per period (bisection; the drift
 * grows with h there); NAN when it is not bracketed. */
static double h_for(const capsule_params *p0, const run_config *rc, double target, double lo,
                    double hi)
{
    capsule_params p = *p0;
    double st, flo, fhi;
    p.h = lo;
    steady(&p, rc, &flo, &st, NULL, 0);
    p.h = hi;
    steady(&p, rc, &fhi, &st, NULL, 0);
    if (!((flo - target) * (fhi - target) < 0))
        return NAN;
    for (int it = 0; it < 40 && hi - lo > 1e-6; it++) {
        double mid = 0.5 * (lo + hi), fm;
        p.h = mid;
        steady(&p, rc, &fm, &st, NULL, 0);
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

/* The anisotropic friction: the steady drift against mu-/mu+, and the h that gives the paper's
 * 4.2 cm per cycle with mu- = 3 mu+ (bisection here, then quoted as the run at it). */
static int ps3_aniso(report_ctx *ctx, const cli_run *r, FILE *f, double *hs)
{
    const capsule_params *p = &r->p;
    static const double ratio[] = {0.25, 0.5, 1, 1.5, 2, 3, 4};
    fputs("Anisotropic friction breaks the symmetry (docs/MODEL.md 3.1), and the steady motion "
          "then travels (fig14-anisotropic.png):\n\n"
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
    qp.h = *hs;
    double drift, stick;
    char seq[200], extra[160], q[REPORT_CMD + 16], b[32];
    steady(&qp, &r->rc, &drift, &stick, seq, sizeof seq);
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
            "\nThe capsule goes the way its friction is weaker, and once μ− is about twice μ+ it "
            "never slides backward: each cycle is a forward slip and a stuck rest, the "
            "always-forward stick-slip motion of the paper's Sect. 4.2. With μ− = %g, three "
            "times μ+, "
            "h = %.4f gives the paper's numbers in the steady state: %s cm per cycle at %.3f "
            "cm/s, stuck %.4f of the time (%s; %s). That is a fit of two free values (h and "
            "μ−/μ+) to one number, not evidence that the paper's friction was anisotropic; it "
            "shows what Fig. 14 needs.\n\n",
            qp.mu_m, *hs, report_num(b, sizeof b, cm), vel, st, seq[0] ? seq : "no period",
            report_q(q, sizeof q, o));
    return bad;
}

int report_ps3(report_ctx *ctx, FILE *f)
{
    report_say(ctx, "Table 2 PS3: the search over (h, omega), anisotropic friction");
    cli_run r;
    if (report_run_of(ctx, "table2-ps3", CLI_TASK_RUN, &r) != 0)
        return -1;
    const capsule_params *p = &r.p;
    double drift, stick, c1, c10, cs, st, Ts = NAN;
    char seq[200], s[200], q[4][REPORT_CMD + 16], b[3][32];
    steady(p, &r.rc, &drift, &stick, seq, sizeof seq);
    const report_out *oi = report_exec(ctx, "info", "table2-ps3", NULL);
    const report_out *o1 = ps3_run(ctx, "--periods 1", &c1, &st);
    const report_out *o10 = ps3_run(ctx, "", &c10, &st);
    const report_out *os = ps3_run(ctx, PS3_STEADY, &cs, &st);
    fputs("## Table 2 PS3 (Fig. 14): about 4.2 cm per cycle at 1.2 cm/s\n\n", f);
    if (!o1 || !o10 || !os || report_scan(oi, 0, 1, "period T = %*g (tau) = %lf s", &Ts)) {
        report_failed(f, !o1 ? o1 : !o10 ? o10 : !os ? os : oi);
        cli_run_free(&r);
        return -1;
    }
    fprintf(f,
            "The paper's h and ω are illegible; the preset assumes ω = %.3g (a cycle of %.4g "
            "s, %s, from the paper's own 4.2 cm at 1.2 cm/s) and h = %.3g (a clear stick-slip "
            "motion). From rest the capsule moves %s cm in the first cycle (%s), %s cm per "
            "cycle over the first ten (%s), and %s cm per cycle in the steady state, stuck "
            "%.4f of the time (%s; the motion %s): only the first cycle moves it (Fig. 14a), "
            "then it shuttles in place (Fig. 14b).\n\n",
            p->omega, Ts, report_q(q[0], sizeof q[0], oi), p->h, report_num(b[0], 32, c1),
            report_q(q[1], sizeof q[1], o1), report_num(b[1], 32, c10),
            report_q(q[2], sizeof q[2], o10), report_num(b[2], 32, cs), st,
            report_q(q[3], sizeof q[3], os), seq[0] ? seq : "has no period");
    double first_best = NAN, hs = NAN;
    fputs("The search (computed in the report run; no single command prints these numbers):\n", f);
    int bad = search(ctx, &r, f, &first_best);
    fputc('\n', f);
    bad |= ps3_aniso(ctx, &r, f, &hs);
    capsule_params qp = *p;
    qp.mu_m = 3 * qp.mu_p;
    qp.h = hs;
    double okst = NAN, oksl = NAN, okst3 = NAN, oksl3 = NAN;
    eq36_agreement(p, &r.rc, 100, 10, &okst, &oksl);
    if (isfinite(hs))
        eq36_agreement(&qp, &r.rc, 100, 10, &okst3, &oksl3);
    fprintf(f,
            "The paper's stick criterion, Eq. 36, drawn under Fig. 14's panels (computed in the "
            "report run; no single command prints these numbers): over 10 steady cycles its "
            "margin is >= 0 (\"no sliding\") in %.0f%% of the time the capsule is stuck and in "
            "%.0f%% of the time it slides (with μ− = 3 μ+ and h = %.4f: %.0f%% and %.0f%%). Eq. "
            "36 is not the model's stick condition: its horizontal force has a ρ θ cos θ term "
            "that Eq. 15 does not (the spring torque acts inside the system), and its normal "
            "force lacks the damping term of Eq. 4 (docs/MODEL.md 2.2, 4). The program's stick "
            "test is the band of Eqs. 14-15, which holds by construction while stuck.\n\n"
            "Figure: fig14-stickslip.png, fig14-anisotropic.png, "
            "fig14-stickslip-anisotropic.png.\n\n",
            100 * okst, 100 * oksl, hs, 100 * okst3, 100 * oksl3);
    snprintf(s, sizeof s,
             "steady drift 0 at every (h, ω) searched; the first cycle from rest reaches %.2f cm",
             first_best);
    char why[240];
    snprintf(why, sizeof why,
             "the symmetry forbids a steady drift; μ− = 3 μ+ with h = %.4f gives the paper's "
             "numbers",
             hs);
    report_row_add(ctx, "PS3 moves 4.2 cm per cycle at 1.2 cm/s (Fig. 14)", "4.2 cm, 1.2 cm/s", s,
                   why, "fig14-stickslip.png", q[1]);
    cli_run_free(&r);
    return bad;
}
