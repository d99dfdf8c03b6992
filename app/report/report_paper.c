/*
 * What the paper's numerics change (report.md): the progression beyond the pitchfork (Figs. 6
 * and 7), where the exact model stands still and a fixed step with the paper's Sign() creeps,
 * measured against the step for each method; and Fig. 3's four extrema made again every way the
 * paper's numbers could differ from ours: its method (Euler-Cromer with a smoothed Sign(),
 * MATLAB's sign(0) = 0, core's friction=sign), Eq. 18 as printed (core's model variant
 * equations=eq18), the other normal force, the mass ratio of the paper's masses and the printed
 * parameters changed. Every row is a command: a continuation (its extrema located) for the
 * exact model, a sweep (its extrema at grid values) for the fixed-step methods.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NRHO 95 /* rho 0.05, 0.06, ..., 0.99: Fig. 3's grid, where the four extrema lie */

/* The period T of Table 2 PS1 (with the user's --set) for a step of T/n. */
static double period_ps1(const report_ctx *c)
{
    cli_run r;
    double T = report_run_of(c, "table2-ps1", CLI_TASK_RUN, &r) == 0 ? params_period(&r.p) : NAN;
    cli_run_free(&r);
    return T;
}

/* One row of the drift against the step. */
typedef struct creep_row {
    const char *label, *method;
    int per; /* steps per period; 0: adaptive */
    int sign;
} creep_row;

static const creep_row creep_rows[] = {
    {"Euler-Cromer, Sign() (the paper's)", "euler-cromer", 1000, 1},
    {"Euler-Cromer, Sign()", "euler-cromer", 10000, 1},
    {"RK4, Sign()", "rk4", 1000, 1},
    {"RK4, Sign()", "rk4", 10000, 1},
    {"DOP853, Sign()", NULL, 0, 1},
    {"DOP853, exact events (ours)", NULL, 0, 0},
};
enum { NCREEP = sizeof creep_rows / sizeof creep_rows[0] };

/* The creep table at rho = 1.5; the largest |drift| of a fixed step into *worst. */
static int creep_table(report_ctx *c, FILE *f, double *worst)
{
    double T = period_ps1(c);
    fputs("| method | step | drift at ρ = 1.5 (cm per period) | stuck share | command |\n"
          "|---|---|---|---|---|\n",
          f);
    *worst = 0;
    int bad = 0;
    for (int k = 0; k < NCREEP; k++) {
        const creep_row *w = &creep_rows[k];
        char extra[200] = "--set rho=1.5", step[48] = "adaptive, tol 5e-12";
        size_t n = strlen(extra);
        if (w->sign)
            n += (size_t)snprintf(extra + n, sizeof extra - n, " --set friction=sign");
        if (w->method)
            snprintf(extra + n, sizeof extra - n, " --method %s --dt %.17g", w->method, T / w->per);
        if (w->per)
            snprintf(step, sizeof step, "T/%d", w->per);
        const report_out *o = report_exec(c, "run", "table2-ps1", "%s", extra);
        double v, st;
        char q[REPORT_CMD + 16], b[32];
        if (report_scan(o, 0, 1, "average %*g l/period = %lf cm/period", &v) ||
            report_scan(o, 0, 1, "stuck %lf of the time", &st)) {
            fprintf(f, "| %s | %s | (failed) | | %s |\n", w->label, step, report_q(q, sizeof q, o));
            bad = 1;
            continue;
        }
        if (w->per)
            *worst = fmax(*worst, fabs(v));
        fprintf(f, "| %s | %s | %s | %.4f | %s |\n", w->label, step, report_num(b, sizeof b, v), st,
                report_q(q, sizeof q, o));
    }
    fputc('\n', f);
    return bad;
}

int report_stiff(report_ctx *c, FILE *f)
{
    const report_out *cont =
        report_exec(c, "continue", "table2-ps1", "--param rho --from 0.05 --to 1.5");
    report_special sp[48];
    int n = report_specials(cont, "rho", sp, 48), ip = report_special_find(sp, n, "pitchfork", 0);
    double v[2], v40;
    const report_out *o15 = report_exec(c, "run", "table2-ps1", "--set rho=1.5");
    const report_out *o5 = report_exec(c, "run", "table2-ps1", "--set rho=5");
    const report_out *o40 =
        report_exec(c, "run", "table2-ps1", "--set rho=1.5 --transient 0 --periods 40");
    char q[4][REPORT_CMD + 16], b[4][32];
    fputs("### Progression for ρ > 1 (Figs. 6 and 7)\n\n"
          "The paper: the travel \"increases and then decreases\" with the stiffness; its "
          "Fig. 6 shows the capsule travel at ρ = 0.9, 1.5 and 5.0.\n\n",
          f);
    if (ip < 0 || report_scan(o15, 0, 1, "average %*g l/period = %lf cm/period", &v[0]) ||
        report_scan(o5, 0, 1, "average %*g l/period = %lf cm/period", &v[1]) ||
        report_scan(o40, 0, 1, "average %*g l/period = %lf cm/period", &v40)) {
        report_failed(f, ip < 0 ? cont : o15);
        return -1;
    }
    fprintf(f,
            "Ours: beyond the pitchfork at ρ = %.8f (%s) the one attractor is self-symmetric "
            "(P1s) and stands still: %s cm per period at ρ = 1.5 and %s cm at 5.0, rounding "
            "(%s, %s). Over the first 40 periods, what Fig. 6 draws, the transient moves it %s "
            "cm per period (%s).\n\n",
            sp[ip].value, report_q(q[0], sizeof q[0], cont), report_num(b[0], sizeof b[0], v[0]),
            report_num(b[1], sizeof b[1], v[1]), report_q(q[1], sizeof q[1], o15),
            report_q(q[2], sizeof q[2], o5), report_num(b[2], sizeof b[2], v40),
            report_q(q[3], sizeof q[3], o40));
    fputs("Why: a motion that is its own mirror image cannot travel. The paper's creep is an "
          "error of the fixed step, not of Sign(): the exact orbit never sticks here, and a "
          "step that does not locate the reversals of the slip, where the friction jumps, "
          "errs there; the creep vanishes as the step shrinks, and an adaptive step with the "
          "same Sign() leaves only rounding:\n\n",
          f);
    double worst;
    int bad = creep_table(c, f, &worst);
    fputs("Figure: fig06-displacement-rho.png.\n\n", f);
    char ours[240];
    snprintf(ours, sizeof ours, "no drift past the pitchfork at %.4f (%s cm per period at 1.5)",
             sp[ip].value, b[0]);
    char why[240], bw[32];
    snprintf(why, sizeof why,
             "a self-symmetric motion cannot travel; a fixed step with Sign() creeps (%s cm "
             "per period at T/1000), less with a smaller step",
             report_num(bw, sizeof bw, worst));
    report_row_add(c, "the capsule travels for ρ = 1.5, 5 (Fig. 6)", "progression, decreasing",
                   ours, why, "fig06-displacement-rho.png", q[1]);
    return bad ? -1 : 0;
}

/* The four extrema below rho = 1 of a curve (x, v), n points: global minimum, the largest
 * local maximum after it (by prominence, so that wiggles do not count), the deepest local
 * minimum after that, the global maximum; have_inner 0 when there is no such pair. */
typedef struct reading {
    int ok, have_inner;
    double x[4];
} reading;

static void read_curve(const double *x, const double *v, int n, reading *r)
{
    memset(r, 0, sizeof *r);
    int n1 = 0, imin = -1, imax = -1;
    while (n1 < n && x[n1] < 0.995)
        n1++;
    for (int i = 0; i < n1; i++) {
        if (!isfinite(v[i]))
            return;
        if (imin < 0 || v[i] < v[imin])
            imin = i;
        if (imax < 0 || v[i] > v[imax])
            imax = i;
    }
    if (imin < 0)
        return;
    r->ok = 1;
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
        if (v[i] - fmax(left, right) > best) {
            best = v[i] - fmax(left, right);
            b = i;
        }
    }
    for (int i = b + 1; b > 0 && i < hi; i++)
        if (c < 0 || v[i] < v[c])
            c = i;
    r->x[0] = x[imin];
    r->x[3] = x[imax];
    r->have_inner = b > 0 && c > 0;
    if (r->have_inner) {
        r->x[1] = x[b];
        r->x[2] = x[c];
    }
}

/* A row of the extrema: how it is made. */
typedef struct variant {
    const char *label;
    const char *cmd; /* "continue" (located) or "sweep" (grid values) */
    const char *extra;
} variant;

static const variant variants[] = {
    {"ours: exact events, DOP853", "continue", ""},
    {"the paper's: Euler-Cromer, Sign(), T/1000", "sweep",
     "--set friction=sign "
     "--method euler-cromer"},
    {"Eq. 18 as printed, Euler-Cromer, Sign(), T/1000", "sweep",
     "--set friction=sign --set equations=eq18 --method euler-cromer"},
    {"rigid-body normal force", "continue", "--set normal_force=rigid"},
    {"M = 0.5 kg, the paper's masses (λ = 3.623)", "continue", "--set M=0.5"},
    {"h = 0.7 (the paper's 1)", "continue", "--set h=0.7"},
    {"ν = 0.6 (the paper's 0.8)", "continue", "--set nu=0.6"},
    {"ω = 1.5 (the paper's 1.7)", "continue", "--set omega=1.5"},
    {"μ = 0.005 (the paper's 0.01)", "continue", "--set mu=0.005"},
};
enum { NVAR = sizeof variants / sizeof variants[0] };

/* Variant w's curve (x, v) from its command's output: the branch's optima, or the sweep's
 * rows; the number of points. */
static int curve_of(const report_out *o, const variant *w, double *x, double *v, int max)
{
    int n = 0;
    if (strcmp(w->cmd, "continue") == 0) {
        report_special sp[48];
        int ns = report_specials(o, "rho", sp, 48);
        for (int i = 0; i < ns && n < max; i++)
            if (strcmp(sp[i].kind, "optimum") == 0) {
                x[n] = sp[i].value;
                v[n++] = sp[i].cm;
            }
        return n;
    }
    for (; n < max; n++)
        if (report_scan(o, n, 2, " %lf up %lf", &x[n], &v[n]) != 0)
            break;
    return n;
}

int report_numerics(report_ctx *c, FILE *f)
{
    double T = period_ps1(c);
    fputs("## The paper's numerics and its Eq. 18\n\n"
          "The paper integrated its Eq. 18 with Euler-Cromer and Sign(), without stick events. "
          "Fig. 3's four extrema made again each way the paper's numbers could differ from "
          "ours: located by continuation, or read from a fixed-step sweep at grid values 0.01 "
          "apart below ρ = 1, where they lie.\n\n"
          "The paper: minimum 0.25, local maximum 0.65, local minimum 0.75, maximum 0.9.\n\n"
          "| how | minimum | local maximum | local minimum | maximum | command |\n"
          "|---|---|---|---|---|---|\n",
          f);
    int bad = 0;
    for (int k = 0; k < NVAR; k++) {
        const variant *w = &variants[k];
        const report_out *o;
        if (strcmp(w->cmd, "continue") == 0)
            o = report_exec(c, "continue", "table2-ps1", "%s%s--param rho --from 0.05 --to 1.5",
                            w->extra, *w->extra ? " " : "");
        else
            o = report_exec(c, "sweep", "table2-ps1",
                            "%s --dt %.17g --param rho --from 0.05 --to 0.99 --steps %d "
                            "--transient 100 --periods 20",
                            w->extra, T / 1000, NRHO);
        double x[NRHO], v[NRHO];
        int n = curve_of(o, w, x, v, NRHO);
        reading r;
        read_curve(x, v, n, &r);
        char q[REPORT_CMD + 16];
        report_q(q, sizeof q, o);
        if (!r.ok) {
            fprintf(f, "| %s | (failed) | | | | %s |\n", w->label, q);
            bad = 1;
            continue;
        }
        const char *fmt = strcmp(w->cmd, "continue") == 0 ? "%.4f" : "%.2f";
        char e[4][32];
        for (int i = 0; i < 4; i++)
            if (i == 0 || i == 3 || r.have_inner)
                snprintf(e[i], sizeof e[i], fmt, r.x[i]);
            else
                snprintf(e[i], sizeof e[i], "none");
        fprintf(f, "| %s | %s | %s | %s | %s | %s |\n", w->label, e[0], e[1], e[2], e[3], q);
    }
    fputs("\nThe paper's method moves the extrema by a hundredth or two in ρ, the inner pair not "
          "towards the paper's (RK4 at that step creeps less: section \"Progression for ρ > 1\"). "
          "Eq. 18 as printed (−ν sin θ Sign(θ′) where the derivation gives +μν sin θ "
          "Sign(θ′)) gives a curve of another shape, so the misprint is in the typesetting, not "
          "in the paper's code. The other normal force, the paper's masses and the printed "
          "parameters changed by a quarter move the extrema, none towards the paper's four.\n\n",
          f);
    return bad ? -1 : 0;
}
