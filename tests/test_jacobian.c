/*
 * The analytic Jacobian (core/jacobian.c) against central finite differences of model.c's
 * right-hand side, Richardson-extrapolated, at random states and times in every phase, for
 * both normal-force variants, exact and sign friction, symmetric and anisotropic friction and
 * damping and random parameters; the switching-function gradients against differences of
 * model_stick_margins; the variational right-hand side against model_rhs and J v.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jacobian.h"
#include "model.h"
#include "params.h"
#include "status.h"

static double urand(double a, double b)
{
    return a + (b - a) * rand() / (double)RAND_MAX;
}

/* Random parameters in and around the paper's ranges; variant bits: 1 rigid normal force,
 * 2 sign friction, 4 anisotropic friction and damping. */
static void random_params(capsule_params *p, int variant)
{
    params_default(p);
    p->rho = urand(0.2, 1.5);
    p->nu_p = p->nu_m = urand(0.01, 5.1);
    p->h = urand(0.3, 2.0);
    p->omega = urand(0.3, 3.0);
    p->lambda = urand(2.0, 10.0);
    p->mu_p = p->mu_m = urand(0.005, 0.4);
    if (variant & 4) {
        p->nu_m = urand(0.01, 5.1);
        p->mu_m = urand(0.005, 0.4);
    }
    p->normal_force = variant & 1 ? NORMAL_RIGID : NORMAL_PAPER;
    p->friction = variant & 2 ? FRICTION_SIGN : FRICTION_EXACT;
}

/* The reduced field (theta', theta'', X'') of model_rhs at (tau, y) in a phase. */
static int field(const capsule_params *p, double tau, const double y[4], int phase, double f[3])
{
    double d[4];
    int st = model_rhs(p, tau, y, phase, d);
    f[0] = d[0];
    f[1] = d[1];
    f[2] = d[3];
    return st;
}

typedef int (*vfun)(const capsule_params *p, double tau, const double y[4], int phase, double *out);
static int field_v(const capsule_params *p, double tau, const double y[4], int phase, double *o)
{
    return field(p, tau, y, phase, o);
}
static int margins_v(const capsule_params *p, double tau, const double y[4], int phase, double *o)
{
    (void)phase;
    model_stick_margins(p, tau, y, &o[0], &o[1]);
    o[2] = y[3];
    return CAP_OK;
}

/* Central difference of fn's 3 outputs along state index k (or tau, k = -1), extrapolated:
 * (4 D(d/2) - D(d)) / 3, error O(d^4). */
static void diff(vfun fn, const capsule_params *p, double tau, const double y[4], int phase, int k,
                 double d, double out[3])
{
    double D[2][3];
    for (int r = 0; r < 2; r++) {
        double e = d / (1 << r), yp[4], ym[4], fp[3], fm[3], tp = tau, tm = tau;
        memcpy(yp, y, sizeof yp);
        memcpy(ym, y, sizeof ym);
        if (k < 0) {
            tp += e;
            tm -= e;
        } else {
            yp[k] += e;
            ym[k] -= e;
        }
        assert_int_equal(fn(p, tp, yp, phase, fp), CAP_OK);
        assert_int_equal(fn(p, tm, ym, phase, fm), CAP_OK);
        for (int i = 0; i < 3; i++)
            D[r][i] = (fp[i] - fm[i]) / (2 * e);
    }
    for (int i = 0; i < 3; i++)
        out[i] = (4 * D[1][i] - D[0][i]) / 3;
}

/* A random state away from theta' = 0 (where nu_p != nu_m makes the field only C^0) with
 * Delta > 0 in all three phases. */
static void random_state(const capsule_params *p, double y[4], double *tau)
{
    for (;;) {
        y[0] = urand(-1.6, 1.6);
        y[1] = urand(-2.5, 2.5);
        y[2] = urand(-1, 1);
        y[3] = urand(-0.5, 0.5);
        *tau = urand(0, 40);
        if (fabs(y[1]) < 0.01)
            continue;
        double f[4];
        if (model_rhs(p, *tau, y, 1, f) == CAP_OK && model_rhs(p, *tau, y, -1, f) == CAP_OK)
            return;
    }
}

static void field_jacobian_matches_differences(void **state)
{
    (void)state;
    const int idx[3] = {0, 1, 3};
    srand(11);
    double worst = 0.0;
    long checked = 0;
    for (int variant = 0; variant < 8; variant++) {
        for (int trial = 0; trial < 150; trial++) {
            capsule_params p;
            double y[4], tau;
            random_params(&p, variant);
            random_state(&p, y, &tau);
            for (int phase = -1; phase <= 1; phase++) {
                double f[3], J[3][3], ft[3], fm[3];
                assert_int_equal(jacobian_field(&p, tau, y, phase, JACOBIAN_DAMP_SIGN, f, J, ft),
                                 CAP_OK);
                assert_int_equal(field(&p, tau, y, phase, fm), CAP_OK);
                for (int i = 0; i < 3; i++)
                    assert_true(fabs(f[i] - fm[i]) <= 1e-13 * (1 + fabs(fm[i])));
                for (int j = -1; j < 3; j++) {
                    double fd[3];
                    diff(field_v, &p, tau, y, phase, j < 0 ? -1 : idx[j], 1e-3, fd);
                    for (int i = 0; i < 3; i++) {
                        double an = j < 0 ? ft[i] : J[i][j];
                        double rel = fabs(an - fd[i]) / fmax(1.0, fabs(fd[i]));
                        worst = fmax(worst, rel);
                        checked++;
                        if (rel > 1e-8)
                            print_message("variant %d phase %d d%d/d%d: %.12g vs %.12g\n", variant,
                                          phase, i, j, an, fd[i]);
                        assert_true(rel <= 1e-8);
                    }
                }
                /* X' never enters a phase's field and X'' = 0 while stuck: exact zeros */
                for (int i = 0; i < 3; i++)
                    assert_true(J[i][2] == 0.0);
                if (phase == PHASE_STICK && p.friction == FRICTION_EXACT)
                    assert_true(J[2][0] == 0.0 && J[2][1] == 0.0 && ft[2] == 0.0);
                assert_true(J[0][0] == 0.0 && J[0][1] == 1.0 && ft[0] == 0.0);
            }
        }
    }
    print_message("%ld Jacobian entries, worst relative difference %.2g\n", checked, worst);
}

static void delta_reported_like_the_model(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.lambda = 0.05;
    p.mu_p = p.mu_m = 3.0;
    int seen = 0;
    srand(5);
    for (int i = 0; i < 400; i++) {
        double y[4] = {urand(-3, 3), urand(-1, 1), 0, 0.1}, f[3], J[3][3], d[4];
        for (int phase = -1; phase <= 1; phase += 2) {
            int a = jacobian_field(&p, 1.0, y, phase, JACOBIAN_DAMP_SIGN, f, J, NULL);
            int b = model_rhs(&p, 1.0, y, phase, d);
            assert_int_equal(a, b);
            seen += a == CAP_DELTA;
        }
    }
    assert_true(seen > 0);
}

static void switch_gradients_match_differences(void **state)
{
    (void)state;
    const int idx[3] = {0, 1, 3};
    srand(23);
    double worst = 0.0;
    for (int variant = 0; variant < 8; variant++) {
        if (variant & 2)
            continue; /* the band is an exact-friction notion */
        for (int trial = 0; trial < 200; trial++) {
            capsule_params p;
            double y[4], tau;
            random_params(&p, variant);
            random_state(&p, y, &tau);
            y[3] = 0.0; /* stuck */
            double lo, hi;
            model_stick_margins(&p, tau, y, &lo, &hi);
            for (int kind = 0; kind < 3; kind++) {
                double g, grad[3], gt,
                    want = kind == JACOBIAN_SW_LO   ? lo
                           : kind == JACOBIAN_SW_HI ? hi
                                                    : y[3];
                assert_int_equal(jacobian_switch_grad(&p, tau, y, kind, &g, grad, &gt), CAP_OK);
                assert_true(fabs(g - want) <= 1e-13 * (1 + fabs(want)));
                int out = kind == JACOBIAN_SW_LO ? 0 : kind == JACOBIAN_SW_HI ? 1 : 2;
                for (int j = -1; j < 3; j++) {
                    double fd[3];
                    diff(margins_v, &p, tau, y, 0, j < 0 ? -1 : idx[j], 1e-3, fd);
                    double an = j < 0 ? gt : grad[j];
                    double rel = fabs(an - fd[out]) / fmax(1.0, fabs(fd[out]));
                    worst = fmax(worst, rel);
                    assert_true(rel <= 1e-8);
                }
            }
        }
    }
    double g, grad[3];
    capsule_params p;
    params_default(&p);
    double y[4] = {0.1, 0.2, 0, 0};
    assert_int_equal(jacobian_switch_grad(&p, 0, y, 7, &g, grad, NULL), CAP_EINVAL);
    print_message("switching gradients: worst relative difference %.2g\n", worst);
}

static void flow_rhs_is_state_then_tangents(void **state)
{
    (void)state;
    srand(3);
    for (int variant = 0; variant < 8; variant++) {
        capsule_params p;
        double y[13], tau, d[13], d4[4], f[3], J[3][3];
        random_params(&p, variant);
        random_state(&p, y, &tau);
        for (int k = 4; k < 13; k++)
            y[k] = urand(-1, 1);
        for (int phase = -1; phase <= 1; phase++)
            for (int m = 0; m <= 3; m++) {
                memset(d, 0, sizeof d);
                assert_int_equal(jacobian_flow_rhs(&p, tau, y, phase, JACOBIAN_DAMP_SIGN, m, d),
                                 CAP_OK);
                assert_int_equal(model_rhs(&p, tau, y, phase, d4), CAP_OK);
                assert_memory_equal(d, d4, sizeof d4);
                jacobian_field(&p, tau, y, phase, JACOBIAN_DAMP_SIGN, f, J, NULL);
                for (int j = 0; j < m; j++)
                    for (int r = 0; r < 3; r++) {
                        const double *v = y + 4 + 3 * j;
                        double want = J[r][0] * v[0] + J[r][1] * v[1] + J[r][2] * v[2];
                        assert_true(d[4 + 3 * j + r] == want);
                    }
                for (int k = 4 + 3 * m; k < 13; k++)
                    assert_true(d[k] == 0.0);
            }
        assert_int_equal(jacobian_flow_rhs(&p, tau, y, 1, JACOBIAN_DAMP_SIGN, 4, d), CAP_EINVAL);
    }
}

/* A fixed damping side is the smooth extension of that side's field across theta' = 0: the
 * field and Jacobian of the parameters with nu set to that side's value everywhere. */
static void fixed_damping_side(void **state)
{
    (void)state;
    srand(47);
    for (int variant = 0; variant < 8; variant++) {
        capsule_params p, q;
        double y[4], tau;
        random_params(&p, variant | 4);
        random_state(&p, y, &tau);
        for (int side = -1; side <= 1; side += 2) {
            q = p;
            q.nu_p = q.nu_m = side > 0 ? p.nu_p : p.nu_m;
            for (int phase = -1; phase <= 1; phase++) {
                double f[3], J[3][3], ft[3], g[3], K[3][3], gt[3];
                assert_int_equal(jacobian_field(&p, tau, y, phase, side, f, J, ft), CAP_OK);
                assert_int_equal(jacobian_field(&q, tau, y, phase, JACOBIAN_DAMP_SIGN, g, K, gt),
                                 CAP_OK);
                assert_memory_equal(f, g, sizeof f);
                assert_memory_equal(J, K, sizeof J);
                assert_memory_equal(ft, gt, sizeof ft);
            }
        }
    }
    /* the side of the motion: the sign of theta', or of theta'' where theta' = 0 */
    capsule_params p;
    params_default(&p);
    double up[4] = {0.3, 0.2, 0, 0}, dn[4] = {0.3, -0.2, 0, 0}, d[4];
    assert_int_equal(jacobian_damping_side(&p, 0, up, 0), JACOBIAN_DAMP_P);
    assert_int_equal(jacobian_damping_side(&p, 0, dn, 0), JACOBIAN_DAMP_M);
    for (int k = 0; k < 2; k++) {
        double z[4] = {k ? -1.2 : 1.2, 0, 0, 0}, tau = 1.0;
        model_rhs(&p, tau, z, 0, d);
        assert_int_equal(jacobian_damping_side(&p, tau, z, 0),
                         d[1] >= 0 ? JACOBIAN_DAMP_P : JACOBIAN_DAMP_M);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(field_jacobian_matches_differences),
        cmocka_unit_test(delta_reported_like_the_model),
        cmocka_unit_test(switch_gradients_match_differences),
        cmocka_unit_test(flow_rhs_is_state_then_tangents),
        cmocka_unit_test(fixed_damping_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
