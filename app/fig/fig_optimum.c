/*
 * The paper's "optimal viscoelastic parameters" answered by the design search (issue 25): the
 * fastest forward motion over (rho, nu) in the paper's sweep ranges (Figs. 3 and 8: rho in
 * [0.05, 1.5], nu in [0.01, 5.1]) at Table 2's other values, with the rod above the horizontal
 * (a motion a capsule could make) and without that bound; the cheapest motion (least cost of
 * transport) with the bound; each set against the paper's rho = 0.9, nu = 1.3 by its speed, cost
 * and energy per period; and a fine map around the optimum that no point of must beat. The
 * report prints it (fig_optimum_markdown); the numbers are core/design.c's.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_design.h"
#include "status.h"

void fig_optimum_config(const cli_run *r, int threads, design_config *c)
{
    design_config_default(c);
    c->nparams = 2;
    c->ax[0] = (design_axis){params_find("rho"), 0.05, 1.5};
    c->ax[1] = (design_axis){params_find("nu"), 0.01, 5.1};
    c->grid = 21;
    c->theta_lo = -M_PI / 2;
    c->theta_hi = M_PI / 2;
    c->pareto = 1;
    c->threads = threads > 0 ? threads : 1;
    c->run = r->rc;
    c->run.samples = 0;
    c->run.converge = 1;
    c->run.from_cycle = 1;
    c->attr.opt = r->rc.opt;
}

/* The fine map: n x n points over +-drho, +-dnu around the optimum, each run from the
 * initial state and from the optimum's orbit; the fastest design among them. */
static int fine_check(const capsule_params *base, const fig_optimum *o, fig_optimum *out)
{
    const design_point *b = &o->res.best;
    int n = out->check_n;
    out->check_designs = out->check_beaten = 0;
    out->check_best = -HUGE_VAL;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double x[2] = {b->x[0] + out->check_drho * (2.0 * i / (n - 1) - 1),
                           b->x[1] + out->check_dnu * (2.0 * j / (n - 1) - 1)};
            for (int warm = 0; warm < 2; warm++) {
                design_point q;
                int st = design_eval(base, &o->c, x, warm ? b->y : NULL, 0, &q);
                if (st == CAP_CANCELLED)
                    return st;
                if (st != CAP_OK || q.ok != DESIGN_OK)
                    continue;
                out->check_designs++;
                out->check_best = fmax(out->check_best, q.speed);
                out->check_beaten += q.speed > b->speed * (1 + 1e-9);
            }
        }
    return CAP_OK;
}

int fig_optimum_run(const cli_run *r, int threads, int check_n, fig_optimum *o)
{
    memset(o, 0, sizeof *o);
    o->base = r->p;
    fig_optimum_config(r, threads, &o->c);
    int st = cli_design_run(r, &o->c, &o->res);
    if (st != CAP_OK)
        return st;
    double paper[2] = {0.9, 1.3};
    st = design_eval(&r->p, &o->c, paper, NULL, 0, &o->paper);
    if (st == CAP_OK)
        o->paper.share = design_share(&r->p, &o->c, &o->paper);
    o->check_n = check_n;
    o->check_drho = 0.05;
    o->check_dnu = 0.1;
    if (st == CAP_OK && o->res.have_best && check_n >= 2)
        st = fine_check(&r->p, o, o);
    return st == CAP_OK && isnan(o->paper.share) ? CAP_CANCELLED : st;
}

void fig_optimum_free(fig_optimum *o)
{
    design_result_free(&o->res);
}

/* a against b: "2.77% more" or "3.09% less" (more, less as given) */
static const char *change(char *buf, size_t len, double a, double b, const char *more,
                          const char *less)
{
    double d = 100 * (a / b - 1);
    snprintf(buf, len, "%.2f%% %s", fabs(d), d >= 0 ? more : less);
    return buf;
}

/* One row of the table: a design's parameters, speed, cost, power, |mu1|, share, swing. */
static void row(FILE *f, const char *what, const design_point *d)
{
    const energy_period *e = &d->orbit.energy;
    char id[ATTRACTOR_ID_LEN];
    fprintf(
        f, "| %s | %.6g | %.6g | %.5g | %.5g | %.4g | %.4g | %s | %.3f | %.0f%% | [%.3g, %.3g] |\n",
        what, d->x[0], d->x[1], 100 * d->speed, e->cost, e->power_W, e->W_in,
        attractor_kind(&d->orbit, id, sizeof id), d->orbit.mod[0], 100 * d->share, d->theta_min,
        d->theta_max);
}

void fig_optimum_markdown(FILE *f, const fig_optimum *o)
{
    const design_result *r = &o->res;
    const design_point *p = &o->paper, *b = &r->best, *u = &r->free_best, *c = &r->other;
    char s1[32], s2[32], s3[32];
    fputs("## Optimal viscoelastic parameters: speed, energy and cost\n\n", f);
    fputs("The paper chooses rho = 0.9 and nu = 1.3 as the optimal elasticity and viscosity, each "
          "from a sweep of one with the other fixed. Over both at once (rho in [0.05, 1.5], nu in "
          "[0.01, 5.1], the ranges of Figs. 3 and 8; Table 2's other values), `capsule optimize` "
          "looks for the fastest forward motion that is a stable periodic orbit without lift-off, "
          "with the rod above the horizontal (|theta| <= pi/2: a rod that swings lower would "
          "strike a real capsule's body), and for the cheapest one (least cost of transport, "
          "input energy over weight times distance, docs/MODEL.md 3.0).\n\n",
          f);
    fputs("| design | rho | nu | speed (cm/s) | cost of transport | power (W) | input per period "
          "(m g l) | attractor | abs(mu1) | basin share | theta (rad) |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n",
          f);
    if (p->verdict == DESIGN_OK)
        row(f, "the paper's", p);
    if (r->have_best)
        row(f, "fastest, rod above the horizontal", b);
    if (r->have_other)
        row(f, "cheapest, rod above the horizontal", c);
    if (r->have_free)
        row(f, "fastest, unconstrained", u);
    fputs("\n", f);
    if (p->verdict == DESIGN_OK) {
        const energy_period *e = &p->orbit.energy;
        fprintf(f,
                "At the paper's rho = 0.9, nu = 1.3 one period (T = %.6g s) takes %.10g m g l = "
                "%.6g J from the drive: %.10g to the pivot damping and %.10g to dry friction "
                "(balance %.2g of the input); %.6g W, %.6g cm/s, cost of transport %.6g.\n\n",
                params_period(&o->base) / params_omega_n(&o->base), e->W_in, e->W_in * e->mgl_J,
                e->W_damp, e->W_fric, e->balance_rel, e->power_W, 100 * p->speed, e->cost);
    }
    if (r->have_best && p->verdict == DESIGN_OK)
        fprintf(
            f,
            "**The fastest design with the rod above the horizontal is rho = %.5f, nu = %.5f: "
            "%s than the paper's (%.6g against %.6g cm/s), its cost of transport %s (%.5g "
            "against %.5g), its power %s.** Its orbit is %s with |mu1| = %.4f; %.0f%% of a "
            "%d x %d census of starts reach it (%.0f%% reach the paper's).\n\n",
            b->x[0], b->x[1], change(s1, sizeof s1, b->speed, p->speed, "faster", "slower"),
            100 * b->speed, 100 * p->speed,
            change(s2, sizeof s2, b->orbit.energy.cost, p->orbit.energy.cost, "higher", "lower"),
            b->orbit.energy.cost, p->orbit.energy.cost,
            change(s3, sizeof s3, b->orbit.energy.power_W, p->orbit.energy.power_W, "higher",
                   "lower"),
            b->orbit.period == 1 ? "period 1" : "periodic", b->orbit.mod[0], 100 * b->share,
            o->c.census, o->c.census, 100 * p->share);
    if (r->have_other && p->verdict == DESIGN_OK)
        fprintf(
            f,
            "The cheapest design with the rod above the horizontal, rho = %.5f, nu = %.5f, has "
            "a cost of transport %s than the paper's (%.4g) and is %s: the pivot damping "
            "takes nearly all of the input (%.1f%% at the paper's point), so the least "
            "damping is the cheapest.\n\n",
            c->x[0], c->x[1],
            change(s1, sizeof s1, c->orbit.energy.cost, p->orbit.energy.cost, "higher", "lower"),
            c->orbit.energy.cost, change(s2, sizeof s2, c->speed, p->speed, "faster", "slower"),
            100 * p->orbit.energy.W_damp / p->orbit.energy.W_in);
    if (r->have_free) {
        char sw[300];
        fprintf(f,
                "Without the bound on the swing the fastest motion is at rho = %.5f, nu = %.5f, "
                "%.6g cm/s (|mu1| = %.4f, reached by %.0f%% of the census), but %s; it is not a "
                "motion a capsule could make.\n\n",
                u->x[0], u->x[1], 100 * u->speed, u->orbit.mod[0], 100 * u->share,
                cli_design_swing_text(u, sw, sizeof sw));
    }
    fprintf(f,
            "How: a %d x %d map from the initial state (%zu runs), then Nelder-Mead from its best "
            "local optima (%zu runs), each run started on the best orbit so far.",
            r->n[0], r->n[1], r->evals_grid, r->evals_refine);
    if (o->check_n >= 2 && r->have_best)
        fprintf(f,
                " Check: of a %d x %d map of rho +- %g, nu +- %g around the optimum, run from the "
                "initial state and from the optimum's orbit, %d runs are designs and %s faster "
                "(the fastest of them %.9g m/s, the optimum %.9g m/s).",
                o->check_n, o->check_n, o->check_drho, o->check_dnu, o->check_designs,
                o->check_beaten ? "some are" : "none is", o->check_best, b->speed);
    fputs(" pareto-rho-nu.png shows every design's speed against its cost with the Pareto "
          "front.\n\n",
          f);
}
