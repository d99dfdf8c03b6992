/* The analytic companions (docs/MODEL.md 4): equilibria solve sin th = rho th and approach the
 * paper's sqrt(6(1-rho)) near rho = 1; harmonic-balance amplitudes satisfy their equation and
 * give three branches inside the fold; the linear amplitude limit; period detection. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "analysis.h"
#include "analytic.h"

static void equilibria(void **state)
{
    (void)state;
    double eq[3], ap[3];
    assert_int_equal(analytic_equilibria(1.5, eq), 1);
    assert_true(eq[0] == 0.0);
    assert_int_equal(analytic_equilibria(0.7, eq), 3);
    assert_true(fabs(sin(eq[2]) - 0.7 * eq[2]) < 1e-13 && eq[2] > 0 && eq[0] == -eq[2]);
    /* U'(theta_e) = 0 and it is a minimum of the double well */
    assert_true(analytic_potential(0.7, eq[2]) < analytic_potential(0.7, 0.0));
    /* the Taylor approximation is good near rho = 1 and poorer further away */
    assert_int_equal(analytic_equilibria_approx(0.98, ap), 3);
    analytic_equilibria(0.98, eq);
    assert_true(fabs(ap[2] - eq[2]) < 0.01 * eq[2]);
    analytic_equilibria_approx(0.3, ap);
    analytic_equilibria(0.3, eq);
    assert_true(fabs(ap[2] - eq[2]) > 0.05 * eq[2]);
}

static double hb_residual(double rho, double nu, double h, double w, double A)
{
    double a = (rho - 1 - w * w) * A + A * A * A / 8;
    return a * a + (nu * w * A) * (nu * w * A) - h * h;
}

static void harmonic_balance(void **state)
{
    (void)state;
    double A[3];
    /* far from resonance: one branch, close to the linear amplitude for small h */
    int n = analytic_hb_amplitudes(3.0, 0.5, 0.001, 1.2, A);
    assert_int_equal(n, 1);
    assert_true(fabs(A[0] - analytic_linear_amplitude(3.0, 0.5, 0.001, 1.2)) < 1e-6 * A[0]);
    /* hardening cubic, light damping, above the linear resonance: three branches */
    n = analytic_hb_amplitudes(2.0, 0.01, 0.2, 1.6, A);
    assert_int_equal(n, 3);
    for (int i = 0; i < n; i++)
        assert_true(fabs(hb_residual(2.0, 0.01, 0.2, 1.6, A[i])) < 1e-12);
    assert_true(A[0] < A[1] && A[1] < A[2]);
}

static void period_detection(void **state)
{
    (void)state;
    double pts[40][4];
    for (int i = 0; i < 40; i++) {
        pts[i][0] = (i % 3 == 0) ? 0.1 : (i % 3 == 1) ? 0.2 : 0.3;
        pts[i][1] = 0.5;
        pts[i][2] = i; /* X drifts: ignored */
        pts[i][3] = 0.0;
    }
    assert_int_equal(analysis_detect_period((const double(*)[4])pts, 40), 3);
    for (int i = 0; i < 40; i++)
        pts[i][0] = sin(1.2345 * i * i);
    assert_int_equal(analysis_detect_period((const double(*)[4])pts, 40), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(equilibria),
        cmocka_unit_test(harmonic_balance),
        cmocka_unit_test(period_detection),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
