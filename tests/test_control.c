/*
 * Step-size control (core/control.c): the norm against a hand computation, the controller's
 * bounds and decisions, and a controlled DOP853 integration of two harmonic oscillators whose
 * global error, against the exact solution, follows the tolerance.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "control.h"
#include "stepper.h"

static void norm_by_hand(void **state)
{
    (void)state;
    control c;
    control_init(&c, 1e-3, 5, 1.0);
    double y0[4] = {1, -2, 0, 0.5}, y1[4] = {3, 1, 0, -0.5};
    double e[4] = {1e-3, 3e-3, 1e-3, 0}, e3[4] = {4e-3, 0, 0, 1.5e-3};
    /* scales tol (1 + max |y|): 4e-3, 3e-3, 1e-3, 1.5e-3 */
    double r[4] = {0.25, 1.0, 1.0, 0.0}, r3[4] = {1.0, 0, 0, 1.0};
    double s = 0, s3 = 0;
    for (int i = 0; i < 4; i++) {
        s += r[i] * r[i];
        s3 += r3[i] * r3[i];
    }
    assert_true(fabs(control_norm(&c, 4, y0, y1, e, NULL) - sqrt(s / 4)) < 1e-15);
    assert_true(fabs(control_norm(&c, 4, y0, y1, e, e3) - s / sqrt(4 * (s + 0.01 * s3))) < 1e-15);
    double z[4] = {0, 0, 0, 0};
    assert_true(control_norm(&c, 4, y0, y1, z, z) == 0.0);
}

static void decisions(void **state)
{
    (void)state;
    control c;
    control_init(&c, 1e-9, 8, 2.0);
    double h;
    /* no error: grow by the largest factor, 5 */
    assert_int_equal(control_adjust(&c, 0.0, 0.1, 0, 0, &h), CONTROL_ACCEPT);
    assert_true(fabs(h - 0.5) < 1e-15);
    /* en = 1 is accepted, with the safety factor 0.9 */
    assert_int_equal(control_adjust(&c, 1.0, 0.1, 0, 0, &h), CONTROL_ACCEPT);
    assert_true(fabs(h - 0.09) < 1e-15);
    /* en = 2^8: the factor 0.9/2 */
    assert_int_equal(control_adjust(&c, 256.0, 0.1, 0, 0, &h), CONTROL_REJECT);
    assert_true(fabs(h - 0.045) < 1e-15);
    /* a huge error shrinks by at most 5 */
    assert_int_equal(control_adjust(&c, 1e30, 0.1, 0, 0, &h), CONTROL_REJECT);
    assert_true(fabs(h - 0.02) < 1e-15);
    /* a step clipped to an end time keeps the step it was clipped from when that is larger */
    assert_int_equal(control_adjust(&c, 1.0, 0.01, 0.3, 1, &h), CONTROL_ACCEPT);
    assert_true(h == 0.3);
    assert_int_equal(control_adjust(&c, 1.0, 0.01, 0.3, 0, &h), CONTROL_ACCEPT);
    assert_true(fabs(h - 0.009) < 1e-15);
    /* below hmin = 1e-14 T the control gives up */
    assert_int_equal(control_adjust(&c, 1e30, 5e-14, 0, 0, &h), CONTROL_TOO_SMALL);
    assert_true(h < c.hmin);
    /* failed steps are retried at a quarter while above hfail = 1e-9 T */
    assert_int_equal(control_retry(&c, 0.4, &h), 1);
    assert_true(h == 0.1);
    assert_int_equal(control_retry(&c, 1e-9, &h), 0);
}

/* y = (x1, x1', x2, x2'), x_i'' = -w_i^2 x_i */
static int oscillators(void *ctx, double t, const double y[4], double dy[4])
{
    (void)ctx;
    (void)t;
    dy[0] = y[1];
    dy[1] = -y[0];
    dy[2] = y[3];
    dy[3] = -9.0 * y[2];
    return 0;
}

/* Integrate to t = 10 under control; the largest error against the exact solution. */
static double controlled_run(double tol, long *steps)
{
    control c;
    control_init(&c, tol, stepper_dop853.order, 1.0);
    stepper_work w;
    memset(&w, 0, sizeof w);
    double t = 0, h = 1e-3, y[4] = {1, 0, 0, 3}, f[4], y1[4], err[4];
    oscillators(NULL, t, y, f);
    *steps = 0;
    while (t < 10.0) {
        double dt = fmin(h, 10.0 - t);
        int clipped = dt < h;
        assert_int_equal(stepper_dop853.step(&w, oscillators, NULL, t, y, f, dt, y1, err), 0);
        double en = control_norm(&c, 4, y, y1, err, stepper_dop853.err_low(&w));
        int v = control_adjust(&c, en, dt, h, clipped, &h);
        assert_int_not_equal(v, CONTROL_TOO_SMALL);
        if (v == CONTROL_REJECT)
            continue;
        t = clipped ? 10.0 : t + dt;
        memcpy(y, y1, sizeof y);
        oscillators(NULL, t, y, f);
        ++*steps;
    }
    double ex[4] = {cos(10.0), -sin(10.0), sin(30.0), 3 * cos(30.0)}, e = 0;
    for (int i = 0; i < 4; i++)
        e = fmax(e, fabs(y[i] - ex[i]));
    return e;
}

static void error_follows_tolerance(void **state)
{
    (void)state;
    long n6, n9, n12;
    double e6 = controlled_run(1e-6, &n6), e9 = controlled_run(1e-9, &n9),
           e12 = controlled_run(1e-12, &n12);
    /* the global error is of the order of the tolerance (some periods' worth of it) */
    assert_true(e6 < 1e-4 && e9 < 1e-7 && e12 < 1e-10);
    assert_true(e9 < e6 && e12 < e9);
    /* an 8th-order method: 1000 times tighter costs about 1000^(1/8) = 2.4 times the steps */
    double r1 = (double)n9 / n6, r2 = (double)n12 / n9;
    assert_true(r1 > 1.6 && r1 < 3.6);
    assert_true(r2 > 1.6 && r2 < 3.6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(norm_by_hand),
        cmocka_unit_test(decisions),
        cmocka_unit_test(error_follows_tolerance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
