/* The convergence detector (core/converge.c) on sequences whose limit is known: geometric
 * approach to a fixed point, to a 2-cycle, along a spiral, and a chaotic map that must never
 * pass; then convergence-aware runs (core/analysis.c) against long fixed runs. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "analysis.h"
#include "converge.h"
#include "status.h"

/* The true residual of point n (scaled as the detector scales it) at the moment it says
 * converged must be below tol, and it must say so within a few windows of the first n where
 * the true residual is below tol. */
static void fixed_point_geometric(void **state)
{
    (void)state;
    const double q = 0.87, tol = 1e-10, star[3] = {0.5, -0.2, 0.08};
    converge c;
    converge_init(&c, tol, 32);
    int first_true = -1, said = -1;
    for (int n = 0; n < 400 && said < 0; n++) {
        double a = 0.3 * pow(q, n);
        double y[4] = {star[0] + a, star[1] - 0.5 * a, 123.0 * n, star[2] + 0.1 * a};
        double truth = a / (1 + fabs(y[0]));
        if (first_true < 0 && truth <= tol)
            first_true = n;
        if (converge_push(&c, y)) {
            said = n;
            assert_true(truth <= tol);
            assert_int_equal(c.cycle, 1);
            assert_true(fabs(c.q - q) < 1e-6);
        }
    }
    assert_true(said >= 0);
    assert_true(said - first_true <= 12);
}

static void two_cycle(void **state)
{
    (void)state;
    converge c;
    converge_init(&c, 1e-9, 32);
    int said = 0;
    for (int n = 0; n < 600 && !said; n++) {
        double a = pow(0.8, n), sg = n % 2 ? 1 : -1;
        double y[4] = {0.4 * sg + a, 0.1 * sg, 0, -0.3 * sg + a};
        said = converge_push(&c, y);
    }
    assert_int_equal(said, 2);
    assert_true(c.residual <= 1e-9);
}

static void spiral(void **state)
{
    (void)state;
    converge c;
    converge_init(&c, 1e-10, 32);
    int said = 0, n = 0;
    double truth = 1;
    for (; n < 1000 && !said; n++) {
        double a = 0.2 * pow(0.95, n), ph = 2.1 * n;
        double y[4] = {1 + a * cos(ph), a * sin(ph), 0, 0};
        truth = hypot(a * cos(ph) / (1 + fabs(y[0])), a * sin(ph) / (1 + fabs(y[1])));
        said = converge_push(&c, y);
    }
    assert_true(said > 0);
    assert_true(truth <= 1e-10);
}

static void chaos_never_converges(void **state)
{
    (void)state;
    converge c;
    converge_init(&c, 1e-8, 32);
    double x = 0.3;
    for (int n = 0; n < 20000; n++) {
        x = 3.9 * x * (1 - x);
        double y[4] = {x, 0, 0, 0};
        assert_int_equal(converge_push(&c, y), 0);
    }
    assert_true(converge_eta(&c) > 0);
}

static void ps2(capsule_params *p, double nu)
{
    params_default(p);
    assert_int_equal(params_set(p, params_find("nu"), nu), CAP_OK);
}

/* A converging run against the same run after a transient long enough (1000 periods) that
 * its residual is at rounding level: the recorded window starts within the residual of the
 * long run's state and the average agrees. At nu = 5.1 (slow contraction) the transient is
 * extended beyond 100 periods, at nu = 1.3 it is shorter. */
static void transient_ends_when_converged(void **state)
{
    (void)state;
    double nus[2] = {1.3, 5.1};
    for (int k = 0; k < 2; k++) {
        capsule_params p;
        ps2(&p, nus[k]);
        run_config rc;
        analysis_config_default(&rc);
        rc.periods = 20;
        steady_summary ref, s;
        rc.transient = 1000;
        assert_int_equal(analysis_run(&p, &rc, NULL, &ref, NULL), CAP_OK);
        rc.transient = 100;
        rc.converge = 1;
        rc.conv_tol = 1e-10;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
        assert_int_equal(s.cycle, 1);
        assert_true(s.residual <= 1e-10);
        if (k == 0)
            assert_true(s.transient_used < 100);
        else
            assert_true(s.transient_used > 100);
        /* the state at the end of the transient vs the converged cycle (ref) */
        for (int i = 0; i < 4; i++)
            if (i != 2)
                assert_true(fabs(s.poincare[19][i] - ref.poincare[19][i]) <
                            1e-8 * (1 + fabs(ref.poincare[19][i])));
        assert_true(fabs(s.avg_progression / ref.avg_progression - 1) < 1e-8);
        analysis_summary_free(&ref);
        analysis_summary_free(&s);
    }
}

/* From the cycle: one integrated cycle gives the same summary as the full window. */
static void summary_from_cycle(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3);
    run_config rc;
    analysis_config_default(&rc);
    rc.converge = 1;
    rc.conv_tol = 1e-10;
    steady_summary full, cyc;
    assert_int_equal(analysis_run(&p, &rc, NULL, &full, NULL), CAP_OK);
    rc.from_cycle = 1;
    assert_int_equal(analysis_run(&p, &rc, NULL, &cyc, NULL), CAP_OK);
    assert_true(cyc.from_cycle && !full.from_cycle);
    assert_int_equal(cyc.npoincare, 100);
    assert_int_equal(cyc.period, full.period);
    assert_true(cyc.evals < full.evals / 2);
    assert_true(fabs(cyc.avg_progression / full.avg_progression - 1) < 1e-8);
    assert_true(fabs(cyc.theta_max - full.theta_max) < 1e-9);
    assert_true(fabs(cyc.theta_min - full.theta_min) < 1e-9);
    for (int n = 0; n < 100; n++)
        assert_true(fabs(cyc.poincare[n][2] - full.poincare[n][2]) < 1e-7);
    analysis_summary_free(&full);
    analysis_summary_free(&cyc);
}

/* Without converge the run is the fixed count (transient_used = transient). */
static void fixed_count_kept(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3);
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 7;
    rc.periods = 3;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_int_equal(s.transient_used, 7);
    assert_true(fabs(s.tau_start - 7 * params_period(&p)) < 1e-12);
    analysis_summary_free(&s);
}

/* A coarse first stage (the way to the attractor at tol 1e-8) gives the same converged
 * summary as a transient all at the fine tolerance, for fewer evaluations. */
static void coarse_transient_same_answer(void **state)
{
    (void)state;
    double nus[3] = {0.5, 1.3, 4.0};
    long fine_evals = 0, coarse_evals = 0;
    for (int k = 0; k < 3; k++) {
        capsule_params p;
        ps2(&p, nus[k]);
        run_config rc;
        analysis_config_default(&rc);
        rc.opt.tol = 1e-10;
        rc.converge = 1;
        rc.conv_tol = 1e-9;
        rc.from_cycle = 1;
        steady_summary a, b;
        assert_int_equal(analysis_run(&p, &rc, NULL, &a, NULL), CAP_OK);
        rc.coarse_tol = 1e-8;
        assert_int_equal(analysis_run(&p, &rc, NULL, &b, NULL), CAP_OK);
        assert_true(a.cycle > 0 && b.cycle > 0);
        assert_true(b.residual <= 1e-9);
        assert_true(fabs(b.avg_progression / a.avg_progression - 1) < 1e-7);
        assert_int_equal(a.period, b.period);
        fine_evals += a.evals;
        coarse_evals += b.evals;
        analysis_summary_free(&a);
        analysis_summary_free(&b);
    }
    print_message("evaluations: %ld all at 1e-10, %ld with the coarse stage\n", fine_evals,
                  coarse_evals);
    assert_true(coarse_evals < fine_evals);
}

/* The accuracy rule of issue 14: a run at the default settings of capsule run (tol 5e-12,
 * the transient ending once converged to 10 x tol) gives avg_progression within 1e-9 relative
 * of tol 1e-13 after a 1000-period transient, for Table 2 PS1 (rho = 0.9) and PS2 at nu = 0.8
 * (the same point) and nu = 1.3. */
static void accuracy_rule_at_default_settings(void **state)
{
    (void)state;
    double nus[2] = {0.8, 1.3};
    for (int k = 0; k < 2; k++) {
        capsule_params p;
        ps2(&p, nus[k]);
        run_config rc;
        analysis_config_default(&rc);
        steady_summary ref, s;
        rc.opt.tol = 1e-13;
        rc.transient = 1000;
        assert_int_equal(analysis_run(&p, &rc, NULL, &ref, NULL), CAP_OK);
        analysis_config_default(&rc);
        rc.opt.tol = 5e-12; /* CLI_RUN_TOL */
        rc.converge = 1;
        rc.conv_tol = 5e-11;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
        double rel = fabs(s.avg_progression / ref.avg_progression - 1);
        print_message("nu %g: default %.15g, reference %.15g, rel %.2g, %d transient periods\n",
                      nus[k], s.avg_progression, ref.avg_progression, rel, s.transient_used);
        assert_true(rel <= 1e-9);
        analysis_summary_free(&ref);
        analysis_summary_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fixed_point_geometric),
        cmocka_unit_test(two_cycle),
        cmocka_unit_test(spiral),
        cmocka_unit_test(chaos_never_converges),
        cmocka_unit_test(transient_ends_when_converged),
        cmocka_unit_test(summary_from_cycle),
        cmocka_unit_test(fixed_count_kept),
        cmocka_unit_test(accuracy_rule_at_default_settings),
        cmocka_unit_test(coarse_transient_same_answer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
