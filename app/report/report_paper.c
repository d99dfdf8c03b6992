/*
 * What the paper's numerics can and cannot explain (report.md's section on them): the
 * elasticity sweep of Fig. 3 made again with the paper's method (Euler-Cromer with a smoothed
 * Sign(), MATLAB's sign(0) = 0, core's friction=sign), with coarse steps, with RK4, with the
 * other normal force, the mass ratio of the paper's masses, and with Eq. 18 as it is printed
 * (core's model variant equations=eq18, so that `capsule run` reproduces every value of its
 * row; with its one wrong term corrected Eq. 18 is the derived model, tests/test_model.c).
 * Each variant's curve is read for the four extrema the paper names and for the progression at
 * rho = 0.5, 0.7 and beyond rho = 1.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

#define NRHO 146 /* rho 0.05, 0.06, ..., 1.5, as Fig. 3 */

/* One way of making Fig. 3's curve. */
typedef struct variant {
    const char *label;
    const char *method; /* core's method, NULL: the default */
    double dt;          /* fixed step, 0: T/1000 */
    const char *set[2]; /* up to two more --set, or NULL */
    int follow;         /* follow the attractor upwards instead of a fresh start */
    int numerics;       /* only the numerics differ from the first row's (the same model) */
} variant;

/* The rows the text reads by name. */
enum { ROW_PROGRAM = 0, ROW_PAPER = 2, ROW_COARSE = 3, ROW_EQ18 = 6, FIRST_PARAM_ROW = 9 };

static const variant variants[] = {
    {"exact events, dop853 tol 1e-11 (the program)", NULL, 0, {NULL}, 0, 0},
    {"following the attractor upwards", NULL, 0, {NULL}, 1, 1},
    {"the paper's method: Euler-Cromer, Sign(), dt = T/1000",
     "euler-cromer",
     0,
     {"friction=sign"},
     0,
     1},
    {"Euler-Cromer, Sign(), dt = 0.05", "euler-cromer", 0.05, {"friction=sign"}, 0, 1},
    {"RK4 (the paper's Sect. 4.3), Sign(), dt = T/1000", "rk4", 0, {"friction=sign"}, 0, 1},
    {"exact events, Euler-Cromer dt = T/1000", "euler-cromer", 0, {NULL}, 0, 1},
    {"Eq. 18 as printed (A42), Euler-Cromer, Sign(), T/1000",
     "euler-cromer",
     0,
     {"friction=sign", "equations=eq18"},
     0,
     0},
    {"rigid-body normal force (docs/MODEL.md 2.3)", NULL, 0, {"normal_force=rigid"}, 0, 0},
    {"lambda = M/m = 0.5/0.138 = 3.623", NULL, 0, {"M=0.5"}, 0, 0},
    {"h = 0.7 (printed: 1)", NULL, 0, {"h=0.7"}, 0, 0},
    {"h = 1.2", NULL, 0, {"h=1.2"}, 0, 0},
    {"nu = 0.6 (printed: 0.8)", NULL, 0, {"nu=0.6"}, 0, 0},
    {"nu = 1.0", NULL, 0, {"nu=1"}, 0, 0},
    {"omega = 1.5 (printed: 1.7)", NULL, 0, {"omega=1.5"}, 0, 0},
    {"omega = 1.9", NULL, 0, {"omega=1.9"}, 0, 0},
    {"mu = 0.005 (printed: 0.01)", NULL, 0, {"mu=0.005"}, 0, 0},
    {"mu = 0.02", NULL, 0, {"mu=0.02"}, 0, 0},
};
enum { NVAR = sizeof variants / sizeof variants[0] };

/* What a curve shows: the four extrema below rho = 1 (global minimum, the largest local
 * maximum after it, the deepest local minimum after that, the global maximum), each refined by
 * a parabola through its three grid values, the progression at 0.5 and 0.7 and the largest
 * |progression| from 1.05 on. */
typedef struct reading {
    int ok;
    double x[4], v[4]; /* rho and progression of min, local max, local min, max */
    int have_inner;
    double at05, at07, stiff;
} reading;

static double refine(const double *rho, const double *v, int i, double *vi)
{
    *vi = v[i];
    if (i <= 0 || i >= NRHO - 1)
        return rho[i];
    double den = v[i + 1] - 2 * v[i] + v[i - 1], h = rho[i + 1] - rho[i];
    if (!(fabs(den) > 0))
        return rho[i];
    double t = 0.5 * (v[i - 1] - v[i + 1]) / den;
    if (fabs(t) > 1)
        return rho[i];
    *vi = v[i] - 0.25 * (v[i - 1] - v[i + 1]) * t;
    return rho[i] + t * h;
}

static void read_curve(const double *rho, const double *v, reading *r)
{
    memset(r, 0, sizeof *r);
    int n1 = 0, imin = -1, imax = -1;
    while (n1 < NRHO && rho[n1] < 0.995)
        n1++;
    for (int i = 0; i < n1; i++) {
        if (!isfinite(v[i]))
            return;
        if (imin < 0 || v[i] < v[imin])
            imin = i;
        if (imax < 0 || v[i] > v[imax])
            imax = i;
    }
    if (imin < 0 || imax < 0)
        return;
    r->ok = 1;
    /* the inner pair: the local maximum between the two of the largest prominence (its height
     * over the higher of the lowest points on either side, up to a higher value or the range's
     * end), so that the wiggles of Sign()'s creep near the top do not count; then the lowest
     * point between it and the global maximum */
    int lo = imin < imax ? imin : imax, hi = imin < imax ? imax : imin, b = -1, c = -1;
    double best = 0;
    for (int i = lo + 1; i < hi; i++) {
        if (!(v[i] >= v[i - 1] && v[i] >= v[i + 1]))
            continue;
        double left = v[i], right = v[i];
        for (int j = i - 1; j >= lo && v[j] <= v[i]; j--)
            left = fmin(left, v[j]);
        for (int j = i + 1; j <= hi && v[j] <= v[i]; j++)
            right = fmin(right, v[j]);
        double prom = v[i] - fmax(left, right);
        if (prom > best) {
            best = prom;
            b = i;
        }
    }
    for (int i = b + 1; b > 0 && i < hi; i++)
        if (c < 0 || v[i] < v[c])
            c = i;
    r->x[0] = refine(rho, v, imin, &r->v[0]);
    r->x[3] = refine(rho, v, imax, &r->v[3]);
    r->have_inner = b > 0 && c > 0;
    if (r->have_inner) {
        r->x[1] = refine(rho, v, b, &r->v[1]);
        r->x[2] = refine(rho, v, c, &r->v[2]);
    }
    int i05 = 0, i07 = 0;
    for (int i = 0; i < NRHO; i++) {
        if (fabs(rho[i] - 0.5) < fabs(rho[i05] - 0.5))
            i05 = i;
        if (fabs(rho[i] - 0.7) < fabs(rho[i07] - 0.7))
            i07 = i;
        if (rho[i] >= 1.045)
            r->stiff = fmax(r->stiff, fabs(v[i]));
    }
    r->at05 = v[i05];
    r->at07 = v[i07];
}

/* Variant k's curve over rho into v (NAN where a run stopped); 0 or -1. */
static int curve(const report_ctx *c, int k, const double *rho, double *v)
{
    const variant *w = &variants[k];
    cli_run r;
    if (report_run_of(c, "table2-ps1", &r) != 0)
        return -1;
    int st = CAP_OK;
    for (int j = 0; j < 2 && w->set[j] && st == CAP_OK; j++) {
        char name[64], err[256];
        const char *eq = strchr(w->set[j], '=');
        snprintf(name, sizeof name, "%.*s", (int)(eq - w->set[j]), w->set[j]);
        st = params_set_text(&r.p, name, eq + 1, err, sizeof err);
    }
    if (w->method)
        r.rc.opt.method = stepper_find(w->method);
    r.rc.opt.dt = w->dt;
    if (st == CAP_OK) {
        r.sw.param = params_find("rho");
        r.sw.from = rho[0];
        r.sw.to = rho[NRHO - 1];
        r.sw.steps = NRHO;
        r.sw.ic = w->follow ? SWEEP_FOLLOW : SWEEP_FRESH;
        r.sw.direction = SWEEP_UP;
        r.sw.threads = c->threads;
        r.sw.attractors = 0;
        r.sw.run = r.rc;
        r.sw.run.samples = 0;
        sweep_result res;
        st = sweep_run(&r.p, &r.sw, &res, NULL, NULL);
        for (size_t i = 0; i < res.n && i < NRHO; i++)
            v[i] = res.pts[i].status == CAP_OK ? res.pts[i].avg_progression : NAN;
        sweep_result_free(&res);
    }
    cli_run_free(&r);
    return st == CAP_OK ? 0 : -1;
}

/* The command that makes one value of the Eq. 18 row (rho = R), into f: capsule run with the
 * variant, the paper's method and the curve's run, the user's --set after the paper's set. */
static void eq18_command(const report_ctx *c, FILE *f)
{
    cli_run r;
    double T = report_run_of(c, "table2-ps1", &r) == 0 ? params_period(&r.p) : NAN;
    fputs("capsule run --preset table2-ps1", f);
    for (int k = 0; k < c->nsets; k++)
        fprintf(f, " --set %s", c->sets[k]);
    fprintf(f,
            " --set rho=R --set friction=sign --set equations=eq18 --method euler-cromer "
            "--dt %.17g --transient %d --periods %d",
            T / 1000, r.rc.transient, r.rc.periods);
    cli_run_free(&r);
}

/* The table of the curves' readings (p for the centimetres). */
static void numerics_table(const reading *rd, const capsule_params *p, FILE *f)
{
    fputs("## What the integrator, Sign() and the misprinted Eq. 18 explain\n\n"
          "The paper integrated its Eq. 18 in MATLAB with Euler-Cromer and a smoothed Sign() "
          "(Sect. 3; RK4 for Fig. 14), without stick events. Fig. 3's curve (Table 2 PS1, a "
          "fresh start at rho = 0.05, 0.06, ..., 1.5, periods 101-200) made again every way "
          "the paper's numbers could differ from ours, and read for the four extrema the "
          "paper names (the global minimum below rho = 1, the largest local maximum after it, "
          "the deepest local minimum after that, the global maximum), each refined by a "
          "parabola through its grid values:\n\n"
          "| how | minimum | local maximum | local minimum | maximum | at rho = 0.5 | at "
          "rho = 0.7 | largest drift, rho >= 1.05 |\n|---|---|---|---|---|---|---|---|\n"
          "| the paper (Sect. 3.2) | 0.25 | 0.65 | 0.75 | 0.9 | no net progress | no net "
          "progress | progresses (Figs. 6, 7) |\n",
          f);
    for (int k = 0; k < NVAR; k++) {
        const reading *r = &rd[k];
        if (!r->ok) {
            fprintf(f, "| %s | (failed) | | | | | | |\n", variants[k].label);
            continue;
        }
        char b[8][48];
        fprintf(f, "| %s | %.3f (%s) |", variants[k].label, r->x[0],
                report_cm(b[0], sizeof b[0], p, r->v[0]));
        if (r->have_inner)
            fprintf(f, " %.3f (%s) | %.3f (%s) |", r->x[1], report_cm(b[1], 48, p, r->v[1]),
                    r->x[2], report_cm(b[2], 48, p, r->v[2]));
        else
            fputs(" none | none |", f);
        fprintf(f, " %.3f (%s) | %s | %s | %s |\n", r->x[3], report_cm(b[3], 48, p, r->v[3]),
                report_cm(b[4], 48, p, r->at05), report_cm(b[5], 48, p, r->at07),
                report_cm(b[6], 48, p, r->stiff));
    }
    fputs("\n(Progression in cm per period; each extremum to about 0.003 in rho on this grid, "
          "the continuation below locates the program's to 1e-8.)\n\n",
          f);
}

/* The largest shift of an extremum from the program's among the rows that change only the
 * numerics, and the row with it. */
static double numerics_shift(const reading *rd, int *worst)
{
    double shift = 0;
    *worst = 0;
    for (int k = 1; k < NVAR; k++) {
        if (!rd[k].ok || !rd[0].ok || !variants[k].numerics)
            continue;
        for (int e = 0; e < 4; e++)
            if ((e == 0 || e == 3 || (rd[k].have_inner && rd[0].have_inner)) &&
                fabs(rd[k].x[e] - rd[0].x[e]) > shift) {
                shift = fabs(rd[k].x[e] - rd[0].x[e]);
                *worst = k;
            }
    }
    return shift;
}

/* What else is ruled out (the normal force, the mass ratio, the start, the printed parameters:
 * the row nearest the paper's four extrema), and what stays open. */
static void numerics_ruled_out(const reading *rd, FILE *f)
{
    /* the row nearest the paper's four extrema */
    static const double paper_x[4] = {0.25, 0.65, 0.75, 0.9};
    int nearest = 0;
    double dmin = HUGE_VAL, pmove = 0;
    for (int k = 0; k < NVAR; k++) {
        if (!rd[k].ok || !rd[k].have_inner)
            continue;
        double d = 0;
        for (int e = 0; e < 4; e++)
            d = fmax(d, fabs(rd[k].x[e] - paper_x[e]));
        if (d < dmin) {
            dmin = d;
            nearest = k;
        }
        if (k >= FIRST_PARAM_ROW && rd[0].have_inner)
            for (int e = 1; e < 3; e++)
                pmove = fmax(pmove, fabs(rd[k].x[e] - rd[0].x[e]));
    }
    fprintf(f,
            "- Also ruled out: the normal force (a rigid-body N moves the extrema, but not "
            "towards the paper's), the mass ratio (3.6 as printed against 0.5/0.138: the "
            "extrema stay), the sweep direction and the start (following the attractor gives "
            "the same branch, and the fresh start never leaves it below the pitchfork: section "
            "\"The elasticity sweep\"), and the printed parameters themselves: changing h, nu, "
            "omega or mu by 20-50%% (the last rows) moves the inner pair by %.3f at most, and "
            "all four extrema with it. Of all the rows the nearest to the paper's four values "
            "is \"%s\", still %.3f away in the worst of them.\n"
            "- Still open: the paper's curve has the same shape as ours (a minimum, a local "
            "maximum and minimum, the maximum, with zero progression between them), its "
            "extrema shifted to larger rho, most of all the inner pair (0.44/0.55 against "
            "0.65/0.75). No numerical choice we can name reproduces that, nor a change of one "
            "printed parameter, so it lies in what the paper's code computed that its text "
            "does not say.\n\n",
            pmove, variants[nearest].label, dmin);
}

int report_numerics(report_ctx *c, FILE *f)
{
    report_say(c, "the paper's numerics and Eq. 18");
    double rho[NRHO], v[NVAR][NRHO];
    reading rd[NVAR];
    capsule_params p;
    params_default(&p);
    for (int i = 0; i < NRHO; i++)
        rho[i] = sweep_value(0.05, 1.5, NRHO, i);
    int failed = 0;
    for (int k = 0; k < NVAR; k++) {
        if (curve(c, k, rho, v[k]) != 0) {
            failed = 1;
            rd[k].ok = 0;
            continue;
        }
        read_curve(rho, v[k], &rd[k]);
    }
    numerics_table(rd, &p, f);
    int worst;
    double shift = numerics_shift(rd, &worst);
    double big = 0, ref = 0;
    for (int i = 0; i < NRHO; i++) {
        if (isfinite(v[ROW_EQ18][i]))
            big = fmax(big, fabs(v[ROW_EQ18][i]));
        if (isfinite(v[ROW_PROGRAM][i]))
            ref = fmax(ref, fabs(v[ROW_PROGRAM][i]));
    }
    char b1[48], b2[48], b3[48];
    fprintf(f,
            "- Integrator, step and Sign(): the rows that change only the numerics put the four "
            "extrema within %.3f in rho of the program's (the most: %s); none "
            "moves the inner pair from about 0.44 and 0.55 towards the paper's 0.65 and 0.75. "
            "What Sign() does change is rho > 1: "
            "without stick events the capsule creeps (up to %s per period with the paper's "
            "method, %s with dt = 0.05) where the exact model's symmetric motion stands still "
            "(%s): that creep, not a real drift, is what the paper's Figs. 6 and 7 can show "
            "for rho = 1.5 and 5.\n",
            shift, variants[worst].label, report_cm(b1, sizeof b1, &p, rd[ROW_PAPER].stiff),
            report_cm(b2, sizeof b2, &p, rd[ROW_COARSE].stiff),
            report_cm(b3, sizeof b3, &p, rd[ROW_PROGRAM].stiff));
    fputs("- Eq. 18 with its one wrong term corrected (A42 with +mu nu sin(y1) Sign(y4)) is the "
          "program's slip field (docs/MODEL.md 2.1) written another way, equal to rounding "
          "(tests/test_model.c): the paper's method above is Eq. 18 as derived.\n",
          f);
    fprintf(f,
            "- Eq. 18 as printed (A42 with -nu sin(y1) Sign(y4)) adds -(1 + mu) nu Sign(X') "
            "sin(theta) theta' / Delta to X'', of the size of X'' itself: the progression "
            "reaches %s per period (%.0f times the program's largest, %s) and the curve has "
            "none of the paper's features: no local maximum and minimum, its maximum at the "
            "start of the range (row above). Whatever the paper's code integrated, it was not "
            "this: the misprint is in the typesetting and explains nothing. Each value of its "
            "row is the cm per period of `",
            report_cm(b1, sizeof b1, &p, big), ref > 0 ? big / ref : NAN,
            report_cm(b2, sizeof b2, &p, ref));
    eq18_command(c, f);
    fputs("` at that rho (the program's model variant equations=eq18).\n", f);
    numerics_ruled_out(rd, f);
    if (rd[ROW_PROGRAM].ok && rd[ROW_PAPER].ok) {
        char ours[200], why[240];
        snprintf(ours, sizeof ours,
                 "extrema within %.3f of the exact model's; creep up to %s "
                 "per period for rho > 1",
                 shift, report_cm(b1, sizeof b1, &p, rd[ROW_PAPER].stiff));
        snprintf(why, sizeof why,
                 "Sign() creeps where the model rests; Eq. 18 as printed gives %.0f times the "
                 "speed and another curve: a misprint only",
                 ref > 0 ? big / ref : NAN);
        report_row_add(c, "numerics", "the paper's numerics (Euler-Cromer, Sign()) and Eq. 18",
                       "(the method of its figures)", ours, why);
    }
    return failed ? -1 : 0;
}
