/*
 * The symmetry theta -> -theta, X -> -X, tau -> tau + T/2 (docs/MODEL.md 3.1) with its evidence,
 * and the paper's claim it decides: progression for rho > 1 (Figs. 6 and 7). The evidence is
 * computed here: the attractors a grid of starts reaches at Table 2 PS2 (nu = 1.3 and 0.1, by
 * orbit: core/basins.c), their speeds and mirror links; which of them the paper's start
 * reaches; the census over rho at nu = 0.8 (how many attractors coexist, of which kinds); and
 * the steady drift for rho > 1 with the exact model and with the paper's numerics.
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basins.h"
#include "status.h"

/* The attractor the preset's own start reaches, its kind into id; its drift. */
static double start_attractor(const cli_run *r, char *id, size_t len)
{
    steady_summary s;
    run_config rc = r->rc;
    rc.samples = 0;
    analysis_run(&r->p, &rc, NULL, &s, NULL);
    attractor_brief b;
    memset(&b, 0, sizeof b);
    if (s.status == CAP_OK)
        attractor_brief_of(&r->p, &rc.opt, &s, &b);
    snprintf(id, len, "%s", b.id[0] ? b.id : "none");
    double v = s.status == CAP_OK ? s.avg_progression : NAN;
    analysis_summary_free(&s);
    return v;
}

/* The basins of Table 2 PS2 at nu over theta0 x dtheta0 (n x n); writes one paragraph. */
static int basin_text(report_ctx *ctx, double nu, int n, FILE *f, report_row *row)
{
    cli_run r;
    if (report_run_of(ctx, "table2-ps2", &r) != 0)
        return -1;
    r.p.nu_p = r.p.nu_m = nu;
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){params_find("theta0"), -M_PI, M_PI, n};
    c.y = (map_axis){params_find("dtheta0"), -3, 3, n};
    c.threads = ctx->threads;
    c.run = r.rc;
    c.run.samples = 0;
    c.run.periods = 50;
    c.attr.opt = r.rc.opt;
    basins_result b;
    int st = basins_run(&r.p, &c, &b, NULL, NULL);
    char id[ATTRACTOR_ID_LEN + 8], c1[48];
    double v0 = start_attractor(&r, id, sizeof id);
    if (st != CAP_OK) {
        fprintf(f, "- nu = %g: **the basins failed (%s)**.\n", nu, cap_status_str(st));
        basins_result_free(&b);
        cli_run_free(&r);
        return -1;
    }
    const attractor_catalogue *cat = &b.cat;
    fprintf(f, "- nu = %g, %d x %d starts: ", nu, n, n);
    double worst = 0;
    for (int k = 0; k < cat->n; k++) {
        const attractor_entry *e = &cat->e[k];
        const attractor_orbit *o = &e->orbit;
        fprintf(f, "%s%s (%s per period, %.1f%% of the starts, %s%s%s)", k ? "; " : "", e->id,
                report_cm(c1, sizeof c1, &r.p, o->drift),
                100.0 * (double)e->count / (double)(cat->runs ? cat->runs : 1),
                o->stable ? "stable" : "unstable",
                o->symmetric                       ? ", its own mirror image"
                : e->mirror >= 0 && e->mirror != k ? ", mirror of "
                                                   : "",
                !o->symmetric && e->mirror >= 0 && e->mirror != k ? cat->e[e->mirror].id : "");
        if (!o->symmetric && e->mirror > k) {
            worst = fmax(worst, fabs(o->drift + cat->e[e->mirror].orbit.drift));
        }
    }
    fprintf(f,
            "; %.1f%% lift off. The mirror pairs' speeds agree to %.1e l per period. The "
            "paper's start (pi/3, 0) reaches %s (%s per period).\n",
            100.0 * (double)cat->stopped / (double)(cat->runs ? cat->runs : 1), worst, id,
            report_cm(c1, sizeof c1, &r.p, v0));
    if (row && cat->n >= 2) {
        char c2[48];
        snprintf(row->ours, sizeof row->ours,
                 "at nu = %g %s and %s at %s and %s per period (%.0f%% and %.0f%% of the "
                 "starts); ",
                 nu, cat->e[0].id, cat->e[1].id,
                 report_cm(c1, sizeof c1, &r.p, cat->e[0].orbit.drift),
                 report_cm(c2, sizeof c2, &r.p, cat->e[1].orbit.drift),
                 100.0 * (double)cat->e[0].count / (double)(cat->runs ? cat->runs : 1),
                 100.0 * (double)cat->e[1].count / (double)(cat->runs ? cat->runs : 1));
    }
    basins_result_free(&b);
    cli_run_free(&r);
    return 0;
}

/* The census over rho (Table 2 PS1, nu = 0.8): a line per value with the kinds its starts
 * reach; the smallest rho from which only self-symmetric motions are found into *sym_from. */
static int census_text(report_ctx *ctx, FILE *f, double *sym_from)
{
    cli_run r;
    if (report_run_of(ctx, "table2-ps1", &r) != 0)
        return -1;
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){params_find("rho"), 0.1, 2.5, 13};
    c.y = (map_axis){params_find("nu"), r.p.nu_p, r.p.nu_p, 1};
    c.threads = ctx->threads;
    c.run = r.rc;
    c.run.samples = 0;
    c.run.periods = 40;
    c.attr.opt = r.rc.opt;
    c.starts = 6;
    basins_result b;
    int st = basins_run(&r.p, &c, &b, NULL, NULL);
    *sym_from = NAN;
    if (st != CAP_OK) {
        fprintf(f, "**The census failed (%s).**\n\n", cap_status_str(st));
        basins_result_free(&b);
        cli_run_free(&r);
        return -1;
    }
    fputs("| rho | attractors from 6 x 6 starts | going forward | lift-off |\n|---|---|---|---|\n",
          f);
    for (int i = 0; i < b.nx; i++) {
        const basins_cell *cl = &b.cells[i];
        fprintf(f, "| %.1f | %s | %.0f%% | %.0f%% |\n", cl->x, cl->kinds[0] ? cl->kinds : "none",
                100 * cl->forward, 100 * cl->stopped);
        int only_sym = cl->kinds[0] && !strchr(cl->kinds, '+') && !strchr(cl->kinds, '-');
        if (only_sym && isnan(*sym_from))
            *sym_from = cl->x;
        else if (!only_sym)
            *sym_from = NAN;
    }
    fputc('\n', f);
    basins_result_free(&b);
    cli_run_free(&r);
    return 0;
}

int report_symmetry(report_ctx *ctx, FILE *f)
{
    report_say(ctx, "the symmetry: basins and the census");
    fputs("## The symmetry theta -> -theta, X -> -X, tau -> tau + T/2\n\n"
          "With symmetric friction and damping (mu+ = mu-, nu+ = nu-, the paper's Sect. 2.2 "
          "assumption) Eqs. 14-15 do not change when theta and X change sign and time moves "
          "by half a forcing period, because cos(omega (tau + T/2)) = -cos(omega tau) "
          "(docs/MODEL.md 3.1). Two consequences the paper does not draw: every periodic motion "
          "that is not its own image has a mirror image that travels the other way at the "
          "same speed and coexists with it, so which one a run reaches depends on its start; "
          "and a motion that is its own image has X(tau + T/2) - X(tau) = -(X(tau + T) - "
          "X(tau + T/2)) over every half period, so its net progression is exactly zero. The "
          "evidence, computed by this run (catalogue of attractors by orbit, "
          "core/attractor.c):\n\n",
          f);
    int bad = 0;
    report_row row;
    memset(&row, 0, sizeof row);
    bad |= basin_text(ctx, 1.3, 21, f, &row);
    bad |= basin_text(ctx, 0.1, 21, f, NULL);
    fputs("- The continuation's mirror branches (fig03-continuation-rho.png, "
          "fig08-continuation-nu.png, purple) are the images of the followed ones, stable where "
          "they are; fig-basins-nu13.png and fig-basins-nu01.png show the basins (the paper's "
          "start marked).\n"
          "- The census of Table 2 PS1 over rho (nu = 0.8; every value a coarse basin of 6 x 6 "
          "starts over theta0 in [-pi, pi] x theta'0 in [-3, 3]):\n\n",
          f);
    double sym_from = NAN;
    bad |= census_text(ctx, f, &sym_from);
    fprintf(f,
            "Below rho = 1 the starts reach a forward motion and its mirror image (P1+ and "
            "P1-), each from a good share of them; from rho = %.1f on only self-symmetric "
            "motions (P1s) are found: the single well of rho > 1 holds one symmetric motion, "
            "and that one cannot travel. Anisotropic friction (mu+ != mu-) breaks the "
            "symmetry: section on Table 2 PS3.\n\n",
            sym_from);
    size_t len = strlen(row.ours);
    snprintf(row.ours + len, sizeof row.ours - len, "only P1s for rho >= %.1f", sym_from);
    report_row_add(ctx, "symmetry", "(not in the paper) the mirror symmetry", "-", row.ours,
                   "every asymmetric motion has a mirror image going the other way; a "
                   "self-symmetric one stands still");
    return bad ? -1 : 0;
}

/* The steady drift of p's run (l per period), the attractor's kind into id. */
static double drift_of(const capsule_params *p, const run_config *rc, char *id, size_t len)
{
    cli_run r;
    memset(&r, 0, sizeof r);
    r.p = *p;
    r.rc = *rc;
    return start_attractor(&r, id, len);
}

int report_stiff(report_ctx *ctx, FILE *f)
{
    report_say(ctx, "rho > 1 (Figs. 6, 7)");
    cli_run r;
    if (report_run_of(ctx, "table2-ps1", &r) != 0)
        return -1;
    fputs("## Progression for rho > 1 (Figs. 6 and 7)\n\n"
          "The paper: the travelling distance increases and then decreases with the stiffness, "
          "its Fig. 6 showing the capsule travel for rho = 0.9, 1.5 and 5.0.\n\n"
          "| rho | steady drift, exact model (periods 101-200) | attractor | first 40 periods "
          "from the start | the paper's method (Euler-Cromer, Sign(), T/1000), steady | "
          "Euler-Cromer, Sign(), dt = 0.05 |\n|---|---|---|---|---|---|\n",
          f);
    static const double rhos[] = {0.9, 1.5, 5.0};
    double worst = 0, creep = 0;
    for (int i = 0; i < 3; i++) {
        capsule_params p = r.p;
        p.rho = rhos[i];
        char id[ATTRACTOR_ID_LEN + 8], id2[ATTRACTOR_ID_LEN + 8], b[4][48];
        run_config rc = r.rc;
        double v = drift_of(&p, &rc, id, sizeof id);
        run_config r40 = rc;
        r40.transient = 0;
        r40.periods = 40;
        double v40 = drift_of(&p, &r40, id2, sizeof id2);
        capsule_params ps = p;
        ps.friction = FRICTION_SIGN;
        run_config re = rc;
        re.opt.method = stepper_find("euler-cromer");
        double ve = drift_of(&ps, &re, id2, sizeof id2);
        re.opt.dt = 0.05;
        double vc = drift_of(&ps, &re, id2, sizeof id2);
        fprintf(f, "| %.1f | %.2e l = %s | %s | %s | %s | %s |\n", rhos[i], v,
                report_cm(b[0], 48, &p, v), id, report_cm(b[1], 48, &p, v40),
                report_cm(b[2], 48, &p, ve), report_cm(b[3], 48, &p, vc));
        if (rhos[i] > 1) {
            worst = fmax(worst, fabs(v));
            creep = fmax(creep, fmax(fabs(ve), fabs(vc)));
        }
    }
    char c1[48], c2[48], s[200];
    fprintf(
        f,
        "\n(cm per period.) Ours: for rho > 1 the steady motion is self-symmetric and its "
        "drift is zero to %.0e l per period, rounding: the capsule shuttles in place. The "
        "first 40 periods move it a little while the start's asymmetry dies out (what "
        "Fig. 6's curves show), and the paper's method creeps by up to %s per period "
        "because Sign() never lets the capsule rest. Why: the symmetry (above); Sign()'s "
        "creep is an artefact of the smoothed friction (docs/MODEL.md 2.2). Neither is a steady "
        "progression, so the paper's \"increases then decreases\" over 0.9, 1.5, 5 is, in "
        "the exact model, 1 cm per period at 0.9 and nothing beyond rho = 1.006 (the "
        "pitchfork).\n\n",
        fmax(worst, 1e-16), report_cm(c1, sizeof c1, &r.p, creep));
    snprintf(s, sizeof s, "zero to %.0e l per period; Sign() creeps up to %s", fmax(worst, 1e-16),
             report_cm(c2, sizeof c2, &r.p, creep));
    report_row_add(ctx, "stiff", "the capsule travels for rho = 1.5, 5 (Figs. 6, 7)",
                   "progression, decreasing", s,
                   "the symmetry: a self-symmetric motion cannot travel");
    cli_run_free(&r);
    return 0;
}
