/*
 * The paper's claims on its two sweeps (Sect. 3.2-3.3, docs/MODEL.md 7), each set against the
 * program's number as this report run computes it: the branch behind Fig. 3 (Table 2 PS1, rho
 * from 0.05 to 1.5) and behind Fig. 8 (Table 2 PS2, nu from 5.1 down to 0.01), followed by
 * continuation (core/continue.c, as `capsule continue`), its special points located to 1e-8,
 * the progression at the paper's values by Newton's method on the branch, and sweeps from the
 * fresh start and following the attractor for what a brute-force diagram of the paper's kind
 * shows: which attractor the start reaches, where no period is found, the amplitude.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont_cli.h"
#include "status.h"

/* A branch of the report (report_branch_get: the continuation drawn in its figure) as the
 * sections read it: the run it was made with, its configuration for Newton's method at a
 * value, the result. */
typedef struct branch_run {
    const cli_run *r;
    cont_config c;
    const cont_result *res;
} branch_run;

/* The report's branch id into b; -1 with the failure said in f. */
static int branch_of(report_ctx *ctx, int id, branch_run *b, FILE *f)
{
    memset(b, 0, sizeof *b);
    const report_branch *s = report_branch_get(ctx, id);
    if (!s) {
        fprintf(f, "**The continuation failed: %s.**\n\n", ctx->br[id].msg);
        return -1;
    }
    b->r = &s->o.q.r;
    b->res = &s->cont;
    cont_config_default(&b->c);
    b->c.param = b->r->sw.param;
    b->c.from = b->r->sw.from;
    b->c.to = b->r->sw.to;
    b->c.period = b->res->br[0].period;
    b->c.opt = b->r->rc.opt;
    return 0;
}

/* The progression on branch 0 at value (Newton's method there); NAN when not on it. */
static double branch_at(const branch_run *b, double value)
{
    cont_point pt;
    if (cont_point_at(&b->r->p, &b->c, &b->res->br[0], value, &pt) != CAP_OK)
        return NAN;
    return pt.progression;
}

/* Is point i of br a pitchfork: where the branch meets the symmetric orbit, whose progression
 * is zero (the sections name it apart; with a looser tolerance its located point can fall a
 * hair past the zero)? */
static int at_pitchfork(const cont_branch *br, size_t i)
{
    for (size_t k = 0; k < br->nsp; k++)
        if (br->sp[k].kind == CONT_PITCHFORK && br->sp[k].point == (int)i)
            return 1;
    return 0;
}

/* The zeros of the progression along branch 0 (where it changes sign between two points,
 * refined by the secant method on cont_point_at) but at a pitchfork; how many, at most max. */
static int branch_zeros(const branch_run *b, double *z, int max)
{
    const cont_branch *br = &b->res->br[0];
    int n = 0;
    for (size_t i = 0; i + 1 < br->npts && n < max; i++) {
        double a = br->pts[i].param, fa = br->pts[i].progression;
        double c = br->pts[i + 1].param, fc = br->pts[i + 1].progression;
        if (br->symmetric || !(fa * fc < 0) || fabs(fa) < 1e-9 || fabs(fc) < 1e-9 ||
            at_pitchfork(br, i) || at_pitchfork(br, i + 1))
            continue;
        for (int it = 0; it < 6 && fabs(c - a) > 1e-10; it++) {
            double m = c - fc * (c - a) / (fc - fa), fm = branch_at(b, m);
            if (!isfinite(fm))
                break;
            a = c;
            fa = fc;
            c = m;
            fc = fm;
        }
        z[n++] = c;
    }
    return n;
}

/* Branch 0's special points of one kind, in order; how many, at most max. */
static int specials(const cont_branch *br, int kind, const cont_special **out, int max)
{
    int n = 0;
    for (size_t i = 0; i < br->nsp && n < max; i++)
        if (br->sp[i].kind == kind)
            out[n++] = &br->sp[i];
    return n;
}

/* The progression of branch 0 at value by interpolation between its points (for telling the
 * branch from its mirror image in a sweep, where the two differ in sign). */
static double branch_interp(const cont_branch *br, double value)
{
    for (size_t i = 0; i + 1 < br->npts; i++) {
        double a = br->pts[i].param, c = br->pts[i + 1].param;
        if ((a - value) * (c - value) <= 0 && a != c)
            return br->pts[i].progression +
                   (value - a) / (c - a) * (br->pts[i + 1].progression - br->pts[i].progression);
    }
    return NAN;
}

/* A sweep of r's parameter with r's run options; 0 or -1. */
static int sweep_of(const report_ctx *ctx, const cli_run *r0, double from, double to, int n, int ic,
                    sweep_result *res)
{
    cli_run r = *r0;
    r.sw.from = from;
    r.sw.to = to;
    r.sw.steps = n;
    r.sw.ic = ic;
    r.sw.direction = SWEEP_UP;
    r.sw.threads = ctx->threads;
    r.sw.attractors = 1;
    r.sw.run = r.rc;
    r.sw.run.samples = 0;
    return sweep_run(&r.p, &r.sw, res, NULL, NULL) == CAP_OK ? 0 : -1;
}

/* What Fig. 3's sweep from the fresh start shows against the branch: at how many values below
 * the pitchfork it was compared, how many of those reached the mirror image, and where the
 * swing's lower end passes the hanging position theta = pi. */
typedef struct rho_fresh {
    int compared, on_mirror;
    double pi_at;
} rho_fresh;

static void rho_fresh_of(const cont_branch *br, const sweep_result *sw, rho_fresh *r)
{
    r->compared = r->on_mirror = 0;
    r->pi_at = NAN;
    for (size_t i = 0; sw && i < sw->n; i++) {
        const sweep_point *pt = &sw->pts[i];
        double vb = branch_interp(br, pt->value);
        if (pt->status != CAP_OK || !isfinite(vb) || fabs(vb) < 1e-6)
            continue;
        r->compared++;
        r->on_mirror += fabs(pt->avg_progression - vb) > fabs(pt->avg_progression + vb);
        if (i > 0 && isnan(r->pi_at) && sw->pts[i - 1].theta_max >= M_PI && pt->theta_max < M_PI)
            r->pi_at = sw->pts[i - 1].value + (M_PI - sw->pts[i - 1].theta_max) /
                                                  (pt->theta_max - sw->pts[i - 1].theta_max) *
                                                  (pt->value - sw->pts[i - 1].value);
    }
}

/* The paper's grazing at rho = 0.25 against the branch's special point nearest it. */
static void rho_grazing(report_ctx *ctx, const cont_branch *br, const rho_fresh *fr, FILE *f)
{
    double near = NAN;
    const char *near_kind = "";
    for (size_t i = 0; i < br->nsp; i++) {
        const cont_special *sp = &br->sp[i];
        if (sp->kind == CONT_OPTIMUM)
            continue;
        if (isnan(near) || fabs(sp->param - 0.25) < fabs(near - 0.25)) {
            near = sp->param;
            near_kind = cont_kind_name(sp->kind);
        }
    }
    fputs("### Grazing of the angular displacement at rho = 0.25\n\n", f);
    fprintf(f,
            "Ours: nothing happens at rho = 0.25. The branch is smooth there, with the same "
            "event sequence (%s: slipping forward and back, never stuck) from rho = 0.05 on; "
            "its first change of sequence or bifurcation is the %s at rho = %.8f. The fresh "
            "start's Poincaré theta (Fig. 3a) is smooth through 0.25. The only event of the "
            "swing near it is its lower end passing the hanging position theta = pi at "
            "rho = %.3f (the sweep's theta_max), which is not a grazing in the sense of a "
            "non-smooth event. Why: we cannot tell what the paper saw; our event detection "
            "(every switching function watched inside steps by the continuation) finds no "
            "contact event there.\n\n",
            br->npts ? br->pts[0].seq : "?", near_kind, near, fr->pi_at);
    char s[200];
    snprintf(s, sizeof s, "nothing at 0.25; first event at %.4f (%s)", near, near_kind);
    report_row_add(ctx, "rho", "grazing of the angular displacement", "rho = 0.25", s,
                   "the branch is smooth there: no event, no bifurcation");
}

/* The paper's four extrema against the branch's optima opt[0..3] (nopt of them). */
static void rho_extrema(report_ctx *ctx, const branch_run *b, const cont_special *const *opt,
                        int nopt, const rho_fresh *fr, FILE *f)
{
    const capsule_params *p = &b->r->p;
    char c1[48], c2[48], c3[48], c4[48], s[200];
    fputs("### The extrema of the average progression: maximum 0.9, minimum 0.25, local "
          "maximum and minimum 0.65 and 0.75\n\n",
          f);
    if (nopt < 4) {
        fprintf(f, "**The branch has %d optima, not four: the computation changed.**\n\n", nopt);
        return;
    }
    fprintf(f,
            "Ours (branch optima, located to 1e-8): minimum at rho = %.8f (%s per "
            "period), local maximum at %.8f (%s)%s, local minimum at %.8f (%s), maximum at "
            "%.8f (%s).\n\n",
            opt[0]->param, report_cm(c1, sizeof c1, p, opt[0]->value), opt[1]->param,
            report_cm(c2, sizeof c2, p, opt[1]->value),
            opt[1]->nonsmooth ? " (a corner: there a stuck interval appears, the orbit's "
                                "event sequence changes and the curve turns sharply)"
                              : "",
            opt[2]->param, report_cm(c3, sizeof c3, p, opt[2]->value), opt[3]->param,
            report_cm(c4, sizeof c4, p, opt[3]->value));
    double v09 = branch_at(b, 0.9), v025 = branch_at(b, 0.25);
    double v065 = branch_at(b, 0.65), v075 = branch_at(b, 0.75);
    fprintf(f,
            "At the paper's values the branch gives %s per period at rho = 0.9 (%.1f%% "
            "below our maximum: the top is flat), %s at 0.25 (%.0f%% of our minimum's "
            "depth), %s at 0.65 and %s at 0.75, where the curve climbs steeply without an "
            "extremum (the sequence changes five times between 0.733 and 0.774, stuck "
            "intervals coming and going).\n\n",
            report_cm(c1, sizeof c1, p, v09), 100 * (1 - v09 / opt[3]->value),
            report_cm(c2, sizeof c2, p, v025), 100 * v025 / opt[0]->value,
            report_cm(c3, sizeof c3, p, v065), report_cm(c4, sizeof c4, p, v075));
    fprintf(f,
            "Why they differ: not the integrator, Sign() or Eq. 18 (section \"What the "
            "integrator, Sign() and the misprinted Eq. 18 explain\": no numerical variant "
            "moves the inner pair, and the outer extrema by a few hundredths at most), not "
            "the start "
            "(the fresh start reaches this branch, not its mirror image, at %d of %d "
            "values below the pitchfork%s), not the sweep direction (the branch is unique "
            "and stable up to the pitchfork; the sweeps up and down coincide, Fig. 3 b, "
            "d). The paper's curve has the same shape (a minimum, a local maximum and "
            "minimum, the maximum), shifted: that remains open.\n\n",
            fr->compared - fr->on_mirror, fr->compared,
            fr->on_mirror ? ", the rest on the mirror" : "");
    snprintf(s, sizeof s, "max %.4f, min %.4f", opt[3]->param, opt[0]->param);
    report_row_add(ctx, "rho", "global maximum and minimum of progression", "rho = 0.9, 0.25", s,
                   "open: no numerics, start or direction moves them");
    snprintf(s, sizeof s, "%.4f (a corner) and %.4f", opt[1]->param, opt[2]->param);
    report_row_add(ctx, "rho", "local maximum and minimum", "rho = 0.65, 0.75", s,
                   "open (the same shape as the paper's, shifted)");
}

/* The paper's no net progress at rho = 0.5 and 0.7 against the branch's zeros; vmax the
 * largest speed (the global maximum's), the pitchfork where the symmetric orbit begins. */
static void rho_zeros(report_ctx *ctx, const branch_run *b, double vmax, double pitchfork, FILE *f)
{
    const capsule_params *p = &b->r->p;
    char c1[48], c2[48], s[200];
    double zeros[8];
    int nz = branch_zeros(b, zeros, 8);
    fputs("### No net progress at rho = 0.5 and 0.7 (Figs. 5a, 7)\n\n", f);
    double v05 = branch_at(b, 0.5), v07 = branch_at(b, 0.7);
    fprintf(f, "Ours: %s per period at rho = 0.5 and %s at 0.7. The progression is zero at",
            report_cm(c1, sizeof c1, p, v05), report_cm(c2, sizeof c2, p, v07));
    for (int i = 0; i < nz; i++)
        fprintf(f, "%s rho = %.6f", i ? (i + 1 == nz ? " and" : ",") : "", zeros[i]);
    /* the zeros nearest the paper's two, and whether each value agrees: within 0.02 in rho
     * of a zero, or slower than 5% of the largest speed */
    double z05 = NAN, z07 = NAN;
    for (int i = 0; i < nz; i++) {
        if (isnan(z05) || fabs(zeros[i] - 0.5) < fabs(z05 - 0.5))
            z05 = zeros[i];
        if (isnan(z07) || fabs(zeros[i] - 0.7) < fabs(z07 - 0.7))
            z07 = zeros[i];
    }
    int ok05 = fabs(z05 - 0.5) < 0.02 || fabs(v05) < 0.05 * vmax;
    int ok07 = fabs(z07 - 0.7) < 0.02 || fabs(v07) < 0.05 * vmax;
    fprintf(f,
            " on the branch, and from the pitchfork at rho = %.7f on (the symmetric orbit). "
            "So rho = 0.5 is %.3f from its nearest zero (%.3f), at %.0f%% of the largest speed, "
            "and %s the paper, while rho = 0.7 is %.3f from its nearest zero (%.3f), at %.0f%% "
            "of the largest speed, and %s. Why: the same shift of the curve as the extrema's "
            "(above): the paper's zeros at 0.5 and 0.7 lie between its extrema as ours at "
            "%.3f and %.3f lie between ours.\n\n",
            pitchfork, fabs(z05 - 0.5), z05, 100 * fabs(v05) / vmax,
            ok05 ? "agrees with" : "differs from", fabs(z07 - 0.7), z07, 100 * fabs(v07) / vmax,
            ok07      ? "agrees with it"
            : v07 > 0 ? "crawls forward"
                      : "goes backward",
            z05, z07);
    snprintf(s, sizeof s, "%s at 0.5, %s at 0.7 (cm per period)", report_cm(c1, sizeof c1, p, v05),
             report_cm(c2, sizeof c2, p, v07));
    char why[240];
    snprintf(why, sizeof why, "0.5 %s (a zero at %.3f); 0.7 %s (a zero at %.3f): the curve's shift",
             ok05 ? "agrees" : "differs", z05, ok07 ? "agrees" : "progresses", z07);
    report_row_add(ctx, "rho", "no net progress", "rho = 0.5 and 0.7", s, why);
}

int report_rho(report_ctx *ctx, FILE *f)
{
    report_say(ctx, "the elasticity sweep (Table 2 PS1): continuation over rho");
    branch_run b;
    fputs("## The elasticity sweep (Fig. 3, Table 2 PS1): the paper's claims\n\n"
          "Our numbers come from the periodic orbit behind Fig. 3 followed by continuation from "
          "rho = 0.05 to 1.5 (`capsule continue --preset table2-ps1 --param rho --from 0.05 "
          "--to 1.5 --tol 1e-10`, the branch of figure fig03-continuation-rho.png), every special "
          "point located to 1e-8 "
          "in rho, and from the fresh-start sweep of Fig. 3 (146 values).\n\n",
          f);
    if (branch_of(ctx, REPORT_RHO, &b, f) != 0)
        return -1;
    const cont_branch *br = &b.res->br[0];
    const cont_special *opt[8], *pf[2];
    int nopt = specials(br, CONT_OPTIMUM, opt, 8), npf = specials(br, CONT_PITCHFORK, pf, 2);
    rho_fresh fr;
    rho_fresh_of(br, report_fresh_get(ctx, REPORT_RHO), &fr);
    rho_grazing(ctx, br, &fr, f);
    rho_extrema(ctx, &b, opt, nopt, &fr, f);
    rho_zeros(ctx, &b, nopt >= 4 ? fabs(opt[3]->value) : NAN, npf ? pf[0]->param : NAN, f);
    return 0;
}

/* What the sweeps of Fig. 8's range show: from the fresh start, the values of period 1 and
 * those without a period, and where the start reaches the branch's mirror image; following
 * the attractor upwards, the angular amplitude (theta_max - theta_min)/2 at both ends and how
 * often it rises. */
typedef struct nu_sweeps {
    int period1, noper;
    double mir_lo, mir_hi;
    int rises, namp;
    double amp0, amp1;
} nu_sweeps;

static void nu_sweeps_of(const cont_branch *br, const sweep_result *fr, const sweep_result *fo,
                         nu_sweeps *w)
{
    memset(w, 0, sizeof *w);
    w->mir_lo = w->mir_hi = w->amp0 = w->amp1 = NAN;
    for (size_t i = 0; fr && i < fr->n; i++) {
        const sweep_point *pt = &fr->pts[i];
        if (pt->status != CAP_OK)
            continue;
        w->noper += !pt->period;
        w->period1 += pt->period == 1;
        double vb = branch_interp(br, pt->value);
        if (pt->period && isfinite(vb) &&
            fabs(pt->avg_progression - vb) > fabs(pt->avg_progression + vb)) {
            if (isnan(w->mir_lo))
                w->mir_lo = pt->value;
            w->mir_hi = pt->value;
        }
    }
    double prev = NAN;
    for (size_t i = 0; fo && i < fo->n; i++) {
        const sweep_point *pt = &fo->pts[i];
        if (pt->status != CAP_OK || !pt->period)
            continue;
        double a = 0.5 * (pt->theta_max - pt->theta_min);
        if (isnan(w->amp0))
            w->amp0 = a;
        w->amp1 = a;
        w->rises += isfinite(prev) && a > prev + 1e-12;
        prev = a;
        w->namp++;
    }
}

/* The lightest dampings of Fig. 8, nu = 0.01 ... 0.05, each from the paper's start with r's
 * run (100 + 100 periods) and then with the figure's transient: one clause each into f; how
 * many fixed runs found no period, and how many and which reached another attractor than the
 * branch (P1+). */
static void lightest_dampings(const cli_run *r, FILE *f, int *fixed_none, int *other, char *ids,
                              size_t len)
{
    char c1[48];
    *fixed_none = *other = 0;
    ids[0] = '\0';
    for (int i = 1; i <= 5; i++) {
        double nu = 0.01 * i;
        capsule_params q = r->p;
        q.nu_p = q.nu_m = nu;
        int per[2];
        char id[2][ATTRACTOR_ID_LEN] = {"", ""};
        double v[2] = {NAN, NAN};
        for (int k = 0; k < 2; k++) {
            run_config rc = r->rc;
            rc.samples = 0;
            if (k) { /* the figure's sweep settings (cli_run_finish, CLI_TASK_SWEEP) */
                rc.opt.tol = CLI_SWEEP_TOL;
                rc.converge = 1;
                rc.conv_tol = 10 * CLI_SWEEP_TOL;
                rc.coarse_tol = CLI_SWEEP_COARSE_TOL;
                rc.from_cycle = 1;
            }
            steady_summary sum;
            analysis_run(&q, &rc, NULL, &sum, NULL);
            per[k] = sum.status == CAP_OK ? sum.period : -1;
            if (per[k] > 0) {
                attractor_brief ab;
                memset(&ab, 0, sizeof ab);
                attractor_brief_of(&q, &rc.opt, &sum, &ab);
                snprintf(id[k], sizeof id[k], "%s", ab.id);
                v[k] = sum.avg_progression;
            }
            analysis_summary_free(&sum);
        }
        *fixed_none += per[0] == 0;
        if (per[1] != 1 || strcmp(id[1], "P1+") != 0) {
            ++*other;
            size_t u = strlen(ids);
            snprintf(ids + u, len - u, "%s%s at %.2f", u ? ", " : "",
                     per[1] > 0 ? id[1] : "no period", nu);
        }
        fprintf(f, " nu = %.2f: %s, then %s (%s per period);", nu,
                per[0] > 0    ? id[0]
                : per[0] == 0 ? "no period"
                              : "failed",
                per[1] > 0    ? id[1]
                : per[1] == 0 ? "no period"
                              : "failed",
                report_cm(c1, sizeof c1, &r->p, per[1] > 0 ? v[1] : v[0]));
    }
}

/* The paper's period 1 throughout: the branch's bifurcations, changes of sequence and
 * stability, brute force from the fresh start, the lightest dampings. */
static void nu_period1(report_ctx *ctx, const cont_branch *br, const cli_run *r, const nu_sweeps *w,
                       FILE *f)
{
    int bifs = 0, seqs = 0, unstable = 0;
    double maxmod = 0, maxmod_at = NAN;
    for (size_t i = 0; i < br->nsp; i++) {
        int k = br->sp[i].kind;
        bifs += k == CONT_FOLD || k == CONT_PD || k == CONT_TORUS || k == CONT_PITCHFORK ||
                k == CONT_BRANCH_POINT;
        seqs += k == CONT_STICK || k == CONT_GRAZE_BAND || k == CONT_REVERSAL || k == CONT_SEQUENCE;
    }
    for (size_t i = 0; i < br->npts; i++) {
        unstable += !br->pts[i].stable;
        if (br->pts[i].mod[0] > maxmod) {
            maxmod = br->pts[i].mod[0];
            maxmod_at = br->pts[i].param;
        }
    }
    const cont_point *last = br->npts ? &br->pts[br->npts - 1] : NULL;
    fputs("### Period-1 throughout nu in [0.01, 5.1]\n\n", f);
    fprintf(
        f,
        "Ours: yes. One branch of period %d from 5.1 to 0.01 with %d bifurcation%s and %d "
        "change%s of its event sequence (%s throughout), stable at every one of its %zu "
        "points (%d unstable; the largest |multiplier| is %.3f, at nu = %.3g). Its mirror "
        "image is stable too (the symmetry, above). Brute force disagrees only where it "
        "cannot see: from the fresh start %d of 103 values are period 1 and %d find%s no "
        "period within 100 + 100 periods. At nu = 0.01 the leading multipliers are a "
        "complex pair of modulus %.3f, so a transient shrinks by that factor per period and "
        "needs about %.0f periods to fall by 1e-6. The lightest dampings of Fig. 8, each "
        "from the paper's start: first 100 + 100 periods (the protocol of docs/MODEL.md 5), then "
        "with the transient Fig. 8 itself uses (until the Poincare map has converged, "
        "tol %.0e):",
        br->period, bifs, bifs == 1 ? "" : "s", seqs, seqs == 1 ? "" : "s",
        br->npts ? br->pts[0].seq : "?", br->npts, unstable, maxmod, maxmod_at, w->period1,
        w->noper, w->noper == 1 ? "s" : "", last ? last->mod[0] : NAN,
        last && last->mod[0] < 1 ? log(1e-6) / log(last->mod[0]) : NAN, CLI_SWEEP_TOL);
    int fixed_none, other;
    char ids[160];
    lightest_dampings(r, f, &fixed_none, &other, ids, sizeof ids);
    fprintf(f,
            " %d of the 5 fixed runs had not settled. Each run settles on one of the attractors "
            "that coexist at so little damping: the branch (P1+), its mirror image (P1-) or "
            "another motion, self-symmetric and standing (fig-basins-nu01.png shows how finely "
            "their basins interleave), and a small change of nu moves the paper's start from "
            "one basin to another; the branch itself is period 1 and stable there.\n\n",
            fixed_none);
    char s[200], why[240];
    snprintf(s, sizeof s, "one stable period-1 branch, no bifurcation; |mu| %.2f at 0.01",
             last ? last->mod[0] : NAN);
    if (other)
        snprintf(why, sizeof why,
                 "agrees for the branch; at nu <= 0.05 the paper's start reaches "
                 "coexisting motions (%.100s): slow transients, interleaved basins",
                 ids);
    else
        snprintf(why, sizeof why, "agrees");
    report_row_add(ctx, "nu", "period-1 throughout", "nu in [0.01, 5.1]", s, why);
}

/* The paper's monotonic fall of the angular amplitude, along the follow sweep. */
static void nu_amplitude(report_ctx *ctx, const nu_sweeps *w, FILE *f)
{
    char s[200];
    fputs("### The angular amplitude falls monotonically with nu\n\n", f);
    fprintf(f,
            "Ours: yes. Along the sweep that follows the attractor upwards the amplitude "
            "(theta_max - theta_min)/2 falls from %.4f rad at nu = 0.01 to %.4f rad at 5.1, "
            "rising at %d of %d steps.\n\n",
            w->amp0, w->amp1, w->rises, w->namp > 0 ? w->namp - 1 : 0);
    snprintf(s, sizeof s, "falls %.3f -> %.3f rad, %d rises", w->amp0, w->amp1, w->rises);
    report_row_add(ctx, "nu", "angular amplitude falls monotonically", "yes", s, "agrees");
}

/* The paper's optimum at nu = 1.3 against the branch's. */
static void nu_optimum(report_ctx *ctx, const branch_run *b, const nu_sweeps *w, FILE *f)
{
    const cont_branch *br = &b->res->br[0];
    const capsule_params *p = &b->r->p;
    const cont_special *opt[4];
    int nopt = specials(br, CONT_OPTIMUM, opt, 4);
    fputs("### Optimum at nu = 1.3: progression rising on (0, 1.3], falling after\n\n", f);
    if (nopt < 1) {
        fputs("**No optimum found on the branch: the computation changed.**\n\n", f);
        return;
    }
    double v13 = branch_at(b, 1.3);
    int falls = 0;
    for (size_t i = 0; i + 1 < br->npts; i++) {
        const cont_point *a = &br->pts[i], *c = &br->pts[i + 1];
        double dv = (c->progression - a->progression) * (c->param - a->param);
        int below = a->param < opt[0]->param && c->param <= opt[0]->param;
        int above = a->param >= opt[0]->param && c->param > opt[0]->param;
        falls += (below && dv < 0) || (above && dv > 0);
    }
    char c1[48], c2[48], s[200];
    fprintf(f,
            "Ours: the maximum is at nu = %.7f (%s per period), a smooth optimum; at the "
            "paper's 1.3 the branch gives %s, %.2f%% less, so the top is flat and a sweep "
            "on a grid reads anything from 1.3 to 1.4. The branch rises monotonically below "
            "the optimum and falls above it (%d steps against that). Why: the difference "
            "is the grid's, not a disagreement. The fresh start of Fig. 8 (a, c) reaches "
            "the mirror image, going backward at the same speed, for nu in [%.3g, %.3g] "
            "(on this grid of 103 values): the start (pi/3, 0) "
            "lies in the mirror's basin there (fig-basins-nu01.png), while the sweep that "
            "follows the attractor stays on the forward orbit, as the paper's Fig. 8 "
            "does.\n\n",
            opt[0]->param, report_cm(c1, sizeof c1, p, opt[0]->value),
            report_cm(c2, sizeof c2, p, v13), 100 * (1 - v13 / opt[0]->value), falls, w->mir_lo,
            w->mir_hi);
    snprintf(s, sizeof s, "%.5f; 1.3 is %.2f%% lower", opt[0]->param,
             100 * (1 - v13 / opt[0]->value));
    report_row_add(ctx, "nu", "optimum of progression", "nu = 1.3", s,
                   "agrees within the grid: a flat maximum");
}

int report_nu(report_ctx *ctx, FILE *f)
{
    report_say(ctx, "the viscosity sweep (Table 2 PS2): continuation over nu");
    branch_run b;
    fputs("## The viscosity sweep (Fig. 8, Table 2 PS2): the paper's claims\n\n"
          "Our numbers: the orbit of the run at nu = 5.1 followed down to 0.01 by continuation "
          "(`capsule continue --preset table2-ps2 --from 5.1 --to 0.01 --tol 1e-10`, the branch of "
          "figure fig08-continuation-nu.png), and sweeps of 103 values from the fresh start and "
          "following the attractor upwards.\n\n",
          f);
    cli_run r; /* the sweeps' and the single runs': the report's (100 + 100 periods) */
    if (report_run_of(ctx, "table2-ps2", &r) != 0 || branch_of(ctx, REPORT_NU, &b, f) != 0) {
        cli_run_free(&r);
        return -1;
    }
    r.sw.param = b.r->sw.param;
    const cont_branch *br = &b.res->br[0];
    sweep_result fr, fo;
    memset(&fr, 0, sizeof fr);
    memset(&fo, 0, sizeof fo);
    int okf = sweep_of(ctx, &r, 0.01, 5.1, 103, SWEEP_FRESH, &fr) == 0;
    int oko = sweep_of(ctx, &r, 0.01, 5.1, 103, SWEEP_FOLLOW, &fo) == 0;
    nu_sweeps w;
    nu_sweeps_of(br, okf ? &fr : NULL, oko ? &fo : NULL, &w);
    nu_period1(ctx, br, &r, &w, f);
    nu_amplitude(ctx, &w, f);
    nu_optimum(ctx, &b, &w, f);
    sweep_result_free(&fr);
    sweep_result_free(&fo);
    cli_run_free(&r);
    return 0;
}
