/*
 * Lyapunov exponents by Benettin's method (core/lyapunov.c), against independent results:
 *
 * - on periodic orbits of Table 2 PS2 (slipping at nu = 1.3, a complex pair at nu = 0.01,
 *   sticking at mu = 0.1) every finite exponent equals ln|multiplier| / T from the Floquet
 *   multipliers (Newton + monodromy, core/floquet.c), within 5 batch errors + 2e-5 (the
 *   alignment periods remove the orientation's bias), and their sum equals ln|det M| / T
 *   (Liouville: the sum of ln r_jj over
 *   a period is ln|det Phi|);
 * - the sticking orbit's third exponent is -inf (X' annihilated at every slip-to-stick) and
 *   its other two are finite and as the multipliers say;
 * - a chaotic case in the paper's ranges: rho = 0.542857, nu = 0.113878 (a no-period point of
 *   the 50 x 50 rho x nu map over [0.5, 1.2] x [0.01, 5.1]) has a positive largest exponent,
 *   many batch errors above zero, and two trajectories started 1e-10 apart separate at about
 *   that rate, while on the periodic orbit they close up;
 * - stopped on the way, the exponents are those of the periods measured by then (a run of
 *   just those periods gives them);
 * - friction = sign is refused.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "floquet.h"
#include "linalg.h"
#include "lyapunov.h"
#include "params.h"
#include "sim.h"
#include "status.h"

static void ps2(capsule_params *p, double rho, double nu, double mu)
{
    params_default(p);
    assert_int_equal(params_set(p, params_find("rho"), rho), CAP_OK);
    assert_int_equal(params_set(p, params_find("nu"), nu), CAP_OK);
    assert_int_equal(params_set(p, params_find("mu"), mu), CAP_OK);
}

static void periodic_orbits(void **state)
{
    (void)state;
    struct {
        const char *name;
        double nu, mu;
        int sticks;
    } cases[] = {{"slipping (nu 1.3)", 1.3, 0.01, 0},
                 {"complex pair (nu 0.01)", 0.01, 0.01, 0},
                 {"sticking (mu 0.1)", 1.3, 0.1, 1}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        capsule_params p;
        ps2(&p, 0.9, cases[k].nu, cases[k].mu);
        double T = params_period(&p);
        floquet_config fc;
        floquet_config_default(&fc);
        floquet_result f;
        assert_int_equal(floquet_solve(&p, &fc, NULL, &f), CAP_OK);
        /* from the orbit itself, so that the sum is that of the orbit alone */
        lyapunov_config lc;
        lyapunov_config_default(&lc);
        lc.periods = 2000;
        lc.transient = 0;
        lyapunov_result l;
        assert_int_equal(lyapunov_run(&p, &lc, f.orbit, &l), CAP_OK);
        assert_int_equal(l.periods, 2000);
        assert_true(l.T == T);
        assert_true(l.exponent[0] >= l.exponent[1] && l.exponent[1] >= l.exponent[2]);
        double sum = 0;
        for (int j = 0; j < 3; j++) {
            double want = log(f.mod[j]) / T;
            print_message("%-24s lambda%d %+.6f +- %.1e   ln|mu|/T %+.6f\n", cases[k].name, j + 1,
                          l.exponent[j], l.error[j], want);
            if (cases[k].sticks && j == 2) {
                assert_true(isinf(l.exponent[2]) && l.exponent[2] < 0);
                assert_true(isnan(l.error[2]));
                assert_true(f.mod[2] <= 1e-12);
                continue;
            }
            assert_true(isfinite(l.exponent[j]) && l.error[j] > 0);
            assert_true(fabs(l.exponent[j] - want) <= 5 * l.error[j] + 2e-5);
            sum += l.exponent[j];
        }
        if (cases[k].sticks) {
            assert_true(l.sticks >= 2000);
        } else {
            assert_int_equal(l.sticks, 0);
            double want = log(fabs(linalg_det(3, f.M))) / T;
            print_message("%-24s sum %+.9f   ln|det M|/T %+.9f\n", cases[k].name, sum, want);
            assert_true(fabs(sum - want) <= 1e-6);
        }
    }
}

/* Mean rate at which two runs started d0 apart (in theta, after the transient) separate to
 * 1e-4 in the reduced state, over `trials` starts one after another along the attractor; or,
 * if they never do in `maxp` periods, the rate of the separation they end at (negative). */
static double divergence_rate(const capsule_params *p, double d0, int trials, int maxp)
{
    double T = params_period(p), rate = 0;
    sim *a = sim_new(p, NULL), *b = sim_new(p, NULL);
    assert_int_equal(sim_advance_to(a, 100 * T, NULL), CAP_OK);
    for (int t = 0; t < trials; t++) {
        double ya[4], yb[4], t0 = sim_tau(a), d = d0;
        sim_state(a, ya);
        memcpy(yb, ya, sizeof yb);
        yb[0] += d0;
        sim_set_state(b, t0, yb);
        int n;
        for (n = 1; n <= maxp && d < 1e-4; n++) {
            assert_int_equal(sim_advance_to(a, t0 + n * T, NULL), CAP_OK);
            assert_int_equal(sim_advance_to(b, t0 + n * T, NULL), CAP_OK);
            sim_state(a, ya);
            sim_state(b, yb);
            d = sqrt(pow(ya[0] - yb[0], 2) + pow(ya[1] - yb[1], 2) + pow(ya[3] - yb[3], 2));
        }
        rate += log(d / d0) / ((n - 1) * T);
    }
    sim_free(a);
    sim_free(b);
    return rate / trials;
}

static void chaos(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 0.542857142857143, 0.113877551020408, 0.01);
    lyapunov_config lc;
    lyapunov_config_default(&lc);
    lc.periods = 4000;
    lyapunov_result l;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_OK);
    double rate = divergence_rate(&p, 1e-10, 8, 400);
    print_message("rho 0.542857, nu 0.113878: lambda %+.5f +- %.1e, %+.5f, %+.5f per unit tau "
                  "(%+.4f per period); two runs 1e-10 apart separate at %+.5f\n",
                  l.exponent[0], l.error[0], l.exponent[1], l.exponent[2], l.exponent[0] * l.T,
                  rate);
    assert_true(l.exponent[0] > 0.01 && l.exponent[0] > 10 * l.error[0]);
    assert_true(l.exponent[1] < 0 && l.exponent[2] < l.exponent[1]);
    assert_true(rate > 0.5 * l.exponent[0] && rate < 2 * l.exponent[0]);
    /* not an orbit of period 1..32 that the detector missed: Newton finds none to follow
     * (K = 1 may find an unstable orbit inside the attractor; it must then be unstable) */
    floquet_config fc;
    floquet_config_default(&fc);
    floquet_result f;
    if (floquet_solve(&p, &fc, NULL, &f) == CAP_OK)
        assert_false(f.stable);
    /* the periodic orbit at nu = 1.3: nearby runs close up (at lambda1 = -0.089; 20 periods
     * from 1e-6 stay above the integration's noise) */
    ps2(&p, 0.9, 1.3, 0.01);
    rate = divergence_rate(&p, 1e-6, 2, 20);
    print_message("nu 1.3 (period 1): separation rate %+.5f\n", rate);
    assert_true(rate < -0.05);
}

/* Cancel after a number of steps (the hook is asked after every step); counting down from 0,
 * it counts the steps of a run that is not cancelled. */
static int after_steps(void *user)
{
    return --*(long *)user == 0;
}

/* Stopped on the way (Ctrl-C), the exponents are those of the periods measured by then: the
 * same as a run that measures only those periods (to rounding: the batches group the sums
 * differently), with the errors of the batches complete by then. */
static void cancelled(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 0.542857142857143, 0.113877551020408, 0.01);
    lyapunov_config lc;
    lyapunov_config_default(&lc);
    lc.transient = 10;
    lc.periods = 400;
    long steps = 0;
    lc.cancel = after_steps;
    lc.cancel_user = &steps;
    lyapunov_result l, full;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_OK);
    steps = -steps / 2; /* half way through */
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_CANCELLED);
    print_message("cancelled after %d of 400 measured periods: lambda1 %+.6f +- %.2g\n", l.periods,
                  l.exponent[0], l.error[0]);
    assert_true(l.periods >= 40 && l.periods < 400);
    lc.cancel = NULL;
    lc.periods = l.periods;
    lc.batches = 1;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &full), CAP_OK);
    for (int j = 0; j < 3; j++) {
        print_message("  lambda%d %.17g, measured alone %.17g\n", j + 1, l.exponent[j],
                      full.exponent[j]);
        assert_true(l.exponent[j] == full.exponent[j] ||
                    fabs(l.exponent[j] - full.exponent[j]) <= 1e-12 * fabs(full.exponent[j]));
    }
    /* 10 batches of 40 periods: those complete give the error */
    assert_true(isfinite(l.error[0]) && l.error[0] > 0);
    /* cancelled before any measured period: no exponents */
    steps = 10;
    lc.cancel = after_steps;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_CANCELLED);
    assert_int_equal(l.periods, 0);
    assert_true(isnan(l.exponent[0]));
}

static void refused(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 0.9, 1.3, 0.01);
    p.friction = FRICTION_SIGN;
    lyapunov_config lc;
    lyapunov_config_default(&lc);
    lyapunov_result l;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_EINVAL);
    p.friction = FRICTION_EXACT;
    lc.periods = 0;
    assert_int_equal(lyapunov_run(&p, &lc, NULL, &l), CAP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(periodic_orbits),
        cmocka_unit_test(chaos),
        cmocka_unit_test(cancelled),
        cmocka_unit_test(refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
