/*
 * The design search (core/design.c, core/design_search.c) against what is found another way:
 * the optimum over one parameter against the continuation's optimum locator (Newton's method on
 * the derivative of the progression along the branch, docs/MODEL.md 5.6; Table 2 PS2:
 * nu = 1.39007); the two-parameter optimum against every point of a coarse map around it; the
 * Pareto front against the definition of dominance, point by point; the mirror of a backward
 * motion against the backward run; and the bounds, each of which must exclude what it names.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "analysis.h"
#include "continue.h"
#include "design.h"
#include "status.h"

static void config(design_config *c, int n)
{
    design_config_default(c);
    c->run.opt.tol = 1e-11;
    c->run.conv_tol = 1e-10;
    c->run.coarse_tol = 1e-8;
    c->attr.opt = c->run.opt;
    c->nparams = n;
    c->threads = 2;
}

/* Over (rho, nu) in the given ranges. */
static void rho_nu(design_config *c, double r0, double r1, double n0, double n1)
{
    config(c, 2);
    c->ax[0] = (design_axis){params_find("rho"), r0, r1};
    c->ax[1] = (design_axis){params_find("nu"), n0, n1};
}

/* The continuation's optimum of the progression along nu in [from, to] (Table 2 PS2). */
static double cont_optimum(double from, double to)
{
    capsule_params p;
    params_default(&p);
    assert_int_equal(params_set(&p, params_find("nu"), from), CAP_OK);
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    rc.transient = 300;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find("nu");
    c.from = from;
    c.to = to;
    c.period = 1;
    cont_result r;
    assert_int_equal(cont_run(&p, &c, s.final_state, &r), CAP_OK);
    analysis_summary_free(&s);
    double nu = NAN;
    for (size_t i = 0; i < r.br[0].nsp; i++)
        if (r.br[0].sp[i].kind == CONT_OPTIMUM)
            nu = r.br[0].sp[i].param;
    cont_result_free(&r);
    return nu;
}

static void one_parameter_is_the_continuation_optimum(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    design_config c;
    config(&c, 1);
    c.ax[0] = (design_axis){params_find("nu"), 1.0, 2.0};
    design_result r;
    assert_int_equal(design_run(&p, &c, &r), CAP_OK);
    double nu = cont_optimum(1.0, 2.0);
    printf("design nu %.9f, continuation nu %.9f (the paper's 1.3; 5.6's 1.39007)\n", r.best.x[0],
           nu);
    assert_true(r.have_best && r.free_same);
    assert_true(fabs(nu - 1.39007) < 1e-5);
    assert_true(fabs(r.best.x[0] - nu) < 2e-5);
    assert_true(r.best.ok == DESIGN_OK && r.best.orbit.stable && r.best.orbit.period == 1);
    assert_true(r.best.share > 0 && r.best.share <= 1);
    assert_true(fabs(r.best.orbit.energy.balance_rel) < 1e-9);
    /* no point of the map is faster */
    for (size_t i = 0; i < r.ngrid; i++)
        assert_true(!(r.grid[i].ok == DESIGN_OK) || r.grid[i].speed <= r.best.speed);
    design_result_free(&r);
}

/* The optimum over (rho, nu) with the rod above the horizontal: no point of a 5 x 5 map
 * around it (a tenth of the ranges either side), run from the initial state as a map is or
 * from the optimum's orbit, is a faster design. */
static void two_parameters_beat_the_map_around(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    design_config c;
    rho_nu(&c, 0.5, 1.3, 0.5, 2.5);
    c.grid = 7;
    c.theta_lo = -M_PI / 2;
    c.theta_hi = M_PI / 2;
    design_result r;
    assert_int_equal(design_run(&p, &c, &r), CAP_OK);
    assert_true(r.have_best && r.best.ok == DESIGN_OK);
    printf("optimum rho %.6f nu %.6f: %.8g m/s, COT %.6g, |mu1| %.4f, share %.2f\n", r.best.x[0],
           r.best.x[1], r.best.speed, r.best.orbit.energy.cost, r.best.orbit.mod[0], r.best.share);
    double v = r.best.speed;
    int better = 0, designs = 0;
    for (int i = -2; i <= 2; i++)
        for (int j = -2; j <= 2; j++) {
            double x[2] = {r.best.x[0] + 0.04 * i, r.best.x[1] + 0.1 * j};
            for (int warm = 0; warm < 2; warm++) {
                design_point q;
                assert_int_equal(design_eval(&p, &c, x, warm ? r.best.y : NULL, 0, &q), CAP_OK);
                designs += q.ok == DESIGN_OK;
                if (q.ok == DESIGN_OK && q.speed > v * (1 + 1e-9)) {
                    printf("beaten at rho %.4f nu %.4f: %.9g\n", x[0], x[1], q.speed);
                    better++;
                }
            }
        }
    assert_true(designs > 25);
    assert_int_equal(better, 0);
    design_result_free(&r);
}

/* The front: no member is dominated by any design, every other design by some member. */
static void pareto_front_by_definition(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    design_config c;
    rho_nu(&c, 0.5, 1.3, 0.01, 3);
    c.grid = 6;
    c.starts = 1;
    c.max_evals = 1;
    design_result r;
    assert_int_equal(design_run(&p, &c, &r), CAP_OK);
    size_t *idx = malloc(r.ngrid * sizeof *idx), n = design_pareto(r.grid, r.ngrid, idx);
    assert_true(n >= 2);
    for (size_t k = 0; k + 1 < n; k++)
        assert_true(r.grid[idx[k]].speed >= r.grid[idx[k + 1]].speed);
    for (size_t i = 0; i < r.ngrid; i++) {
        const design_point *a = &r.grid[i];
        if (a->ok != DESIGN_OK)
            continue;
        int on = 0, dominated = 0;
        for (size_t k = 0; k < n; k++)
            on |= idx[k] == i;
        for (size_t j = 0; j < r.ngrid; j++) {
            const design_point *b = &r.grid[j];
            double ca = a->orbit.energy.cost, cb = b->orbit.energy.cost;
            if (j != i && b->ok == DESIGN_OK && b->speed >= a->speed && cb <= ca &&
                (b->speed > a->speed || cb < ca))
                dominated = 1;
        }
        assert_int_equal(on, !dominated);
    }
    free(idx);
    design_result_free(&r);
}

/* At rho = 0.2, nu = 2 the paper's start goes backward (P1-): the design is its mirror image,
 * as fast forward as the run is backward, with the mirrored swing. */
static void backward_motion_gives_its_mirror(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    design_config c;
    rho_nu(&c, 0.05, 1.5, 0.01, 5.1);
    double x[2] = {0.2, 2.0};
    design_point q;
    assert_int_equal(design_eval(&p, &c, x, NULL, 0, &q), CAP_OK);
    capsule_params b = p;
    b.rho = 0.2;
    b.nu_p = b.nu_m = 2.0;
    steady_summary s;
    assert_int_equal(analysis_run(&b, &c.run, NULL, &s, NULL), CAP_OK);
    printf("run %.10g l/period, theta [%.6f, %.6f]; design %.10g, [%.6f, %.6f]\n",
           s.avg_progression, s.theta_min, s.theta_max, q.orbit.energy.progression, q.theta_min,
           q.theta_max);
    assert_true(s.avg_progression < -1e-3);
    assert_true(q.mirrored && q.ok == DESIGN_OK && q.speed > 0);
    assert_true(fabs(q.orbit.energy.progression + s.avg_progression) < 1e-7);
    assert_true(fabs(q.theta_min + s.theta_max) < 1e-5 && fabs(q.theta_max + s.theta_min) < 1e-5);
    assert_true(fabs(q.orbit.energy.W_in - s.energy.W_in) < 1e-7 * s.energy.W_in);
    analysis_summary_free(&s);
}

/* Each bound excludes what it names, and an impossible one leaves no optimum. */
static void bounds_exclude(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    design_config c;
    config(&c, 1);
    c.ax[0] = (design_axis){params_find("nu"), 0.5, 3.0};
    c.grid = 6;
    c.max_power = 0.4;
    design_result r;
    assert_int_equal(design_run(&p, &c, &r), CAP_OK);
    assert_true(r.have_best && !r.free_same && r.best.orbit.energy.power_W <= 0.4);
    assert_true(r.free_best.orbit.energy.power_W > 0.4); /* the bound is active */
    for (size_t i = 0; i < r.ngrid; i++)
        if (r.grid[i].verdict == DESIGN_OK && r.grid[i].orbit.energy.power_W > 0.4)
            assert_int_equal(r.grid[i].ok, DESIGN_POWER);
    design_result_free(&r);
    c.max_power = HUGE_VAL;
    c.theta_lo = 0.0;
    c.theta_hi = 0.3; /* every motion swings further */
    assert_int_equal(design_run(&p, &c, &r), CAP_OK);
    assert_false(r.have_best);
    assert_true(r.have_free);
    design_result_free(&r);
    c.nparams = 0;
    assert_int_equal(design_run(&p, &c, &r), CAP_EINVAL);
    c.nparams = 2;
    c.ax[1] = (design_axis){params_find("nu_p"), 0.5, 1}; /* nu sets nu_p */
    assert_int_equal(design_run(&p, &c, &r), CAP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_parameter_is_the_continuation_optimum),
        cmocka_unit_test(two_parameters_beat_the_map_around),
        cmocka_unit_test(pareto_front_by_definition),
        cmocka_unit_test(backward_motion_gives_its_mirror),
        cmocka_unit_test(bounds_exclude),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
