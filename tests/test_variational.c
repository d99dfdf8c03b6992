/*
 * The driver's variational flow (sim_options.variational, core/sim_tangent.c). A variational
 * run keeps the state of a plain run bit for bit (every method, stick-slip included), and its
 * Phi over one forcing period equals central finite differences of the plain driver's map
 * (tol 1e-14, steps d and d/2, Richardson-extrapolated) to 1e-6 or better: across reversals
 * (Table 2 PS2, nu = 1.3), across sticking (mu = 0.1), with anisotropic damping (nu_p != nu_m,
 * where the tangents are cut at theta' = 0) and with the rigid normal force. At a stuck start
 * X' is annihilated: Phi's X' row is zero and its X' column is (0, -cos theta, 0), which the
 * finite differences of a kick in X' (a slip that ends at once) confirm. friction = sign is
 * refused. With stiff damping (nu = 1e5) Phi stays the map's derivative: the fast tangent is not
 * amplified by steps the state's control lets grow past the method's stability interval.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "model.h"
#include "params.h"
#include "sim.h"
#include "status.h"
#include "stepper.h"

static void set(capsule_params *p, const char *name, double v)
{
    assert_int_equal(params_set(p, params_find(name), v), CAP_OK);
}

/* Table 2 PS2 (the defaults but nu) at nu, mu. */
static void ps2(capsule_params *p, double nu, double mu)
{
    params_default(p);
    set(p, "nu", nu);
    set(p, "mu", mu);
}

static const int idx[3] = {0, 1, 3}; /* the reduced state inside (theta, theta', X, X') */

/* The plain driver's map from (t0, y) to t1, reduced state out; tight tolerances. */
static void plain_map(const capsule_params *p, double t0, const double y[4], double t1,
                      double out[3])
{
    sim_options o;
    sim_options_default(&o);
    o.tol = 1e-14;
    o.event_tol = 1e-14;
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    sim_set_state(s, t0, y);
    assert_int_equal(sim_advance_to(s, t1, NULL), CAP_OK);
    double ye[4];
    sim_state(s, ye);
    for (int r = 0; r < 3; r++)
        out[r] = ye[idx[r]];
    sim_free(s);
}

/*
 * Column j of the map's Jacobian at (t0, y) by central differences at d and d/2. smooth = 1:
 * the error is O(d^2) and the extrapolation (4 D(d/2) - D(d))/3; smooth = 0 (a kick of X' at
 * rest: each side is smooth but the second derivatives differ) O(d): 2 D(d/2) - D(d), which
 * leaves O(d^2), so such a column is differenced at a smaller d.
 */
static void fd_column(const capsule_params *p, double t0, const double y[4], double t1, int j,
                      double d, int smooth, double col[3])
{
    double D[2][3];
    for (int q = 0; q < 2; q++) {
        double yp[4], ym[4], fp[3], fm[3], dq = d / (1 + q);
        memcpy(yp, y, sizeof yp);
        memcpy(ym, y, sizeof ym);
        yp[idx[j]] += dq;
        ym[idx[j]] -= dq;
        plain_map(p, t0, yp, t1, fp);
        plain_map(p, t0, ym, t1, fm);
        for (int r = 0; r < 3; r++)
            D[q][r] = (fp[r] - fm[r]) / (2 * dq);
    }
    for (int r = 0; r < 3; r++)
        col[r] = smooth ? (4 * D[1][r] - D[0][r]) / 3 : 2 * D[1][r] - D[0][r];
}

/* Phi over [t0, t1] from y by a variational run of the given method. */
static void var_phi(const capsule_params *p, const stepper_type *m, double t0, const double y[4],
                    double t1, double Phi[9])
{
    sim_options o;
    sim_options_default(&o);
    o.method = m;
    o.variational = 1;
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    assert_true(sim_is_variational(s));
    sim_set_state(s, t0, y);
    assert_int_equal(sim_advance_to(s, t1, NULL), CAP_OK);
    assert_int_equal(sim_tangent_status(s, NULL), CAP_OK);
    sim_tangent(s, Phi);
    sim_free(s);
}

static void same_bits(void **state)
{
    (void)state;
    const stepper_type *methods[] = {&stepper_dop853, &stepper_dopri5, &stepper_rk4,
                                     &stepper_euler_cromer};
    double mus[2] = {0.01, 0.1};
    for (int k = 0; k < 4; k++)
        for (int q = 0; q < 2; q++)
            for (int aniso = 0; aniso < 2; aniso++) {
                capsule_params p;
                ps2(&p, 1.3, mus[q]);
                if (aniso)
                    set(&p, "nu_m", 0.7);
                double T = params_period(&p), ya[4], yb[4];
                sim_options o;
                sim_options_default(&o);
                o.method = methods[k];
                sim *a = sim_new(&p, &o);
                o.variational = 1;
                sim *b = sim_new(&p, &o);
                assert_int_equal(sim_advance_to(a, 20 * T, NULL), CAP_OK);
                assert_int_equal(sim_advance_to(b, 20 * T, NULL), CAP_OK);
                sim_state(a, ya);
                sim_state(b, yb);
                assert_memory_equal(ya, yb, sizeof ya);
                assert_int_equal(sim_count(a).events, sim_count(b).events);
                assert_int_equal(sim_count(a).steps, sim_count(b).steps);
                assert_true(mus[q] < 0.05 || sim_count(a).events > 10);
                sim_free(a);
                sim_free(b);
            }
}

/* Phi over one period from the state after 30 periods against the finite differences. */
static double check_period(const capsule_params *p, const stepper_type *m)
{
    double T = params_period(p), y[4], Phi[9];
    sim *s = sim_new(p, NULL);
    assert_int_equal(sim_advance_to(s, 30 * T, NULL), CAP_OK);
    sim_state(s, y);
    int stuck = sim_phase(s) == PHASE_STICK;
    sim_free(s);
    var_phi(p, m, 0.0, y, T, Phi);
    double err = 0;
    for (int j = 0; j < 3; j++) {
        double col[3];
        int smooth = !(stuck && j == 2);
        fd_column(p, 0.0, y, T, j, smooth ? 1e-4 : 1e-5, smooth, col);
        for (int r = 0; r < 3; r++)
            err = fmax(err, fabs(col[r] - Phi[3 * r + j]) / fmax(1.0, fabs(col[r])));
    }
    return err;
}

static void phi_against_differences(void **state)
{
    (void)state;
    struct {
        const char *name;
        double nu, mu, nu_m;
        int rigid;
    } cases[] = {
        {"reversals (PS2 nu 1.3)", 1.3, 0.01, -1, 0},
        {"stick-slip (mu 0.1)", 1.3, 0.1, -1, 0},
        {"nu+ 1.3 nu- 0.7", 1.3, 0.01, 0.7, 0},
        {"stick-slip, nu- 0.9, rigid", 1.3, 0.1, 0.9, 1},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        capsule_params p;
        ps2(&p, cases[k].nu, cases[k].mu);
        if (cases[k].nu_m > 0)
            set(&p, "nu_m", cases[k].nu_m);
        if (cases[k].rigid)
            p.normal_force = NORMAL_RIGID;
        double e = check_period(&p, &stepper_dop853);
        print_message("%-28s dop853: |Phi - FD| %.2g\n", cases[k].name, e);
        assert_true(e <= 1e-6);
    }
    /* another adaptive method carries the same flow */
    capsule_params p;
    ps2(&p, 1.3, 0.1);
    double e = check_period(&p, &stepper_dopri5);
    print_message("%-28s dopri5: |Phi - FD| %.2g\n", "stick-slip (mu 0.1)", e);
    assert_true(e <= 1e-6);
}

static void stuck_start(void **state)
{
    (void)state;
    /* PS2 at nu = 2.8, mu = 0.1: stuck at tau = nT, slipping later in the period */
    capsule_params p;
    ps2(&p, 2.8, 0.1);
    double T = params_period(&p), y[4], Phi[9];
    sim *s = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(s, 50 * T, NULL), CAP_OK);
    sim_state(s, y);
    assert_int_equal(sim_phase(s), PHASE_STICK);
    sim_free(s);
    /* at the start: X' row zero, X' column (0, -cos theta, 0) */
    sim_options o;
    sim_options_default(&o);
    o.variational = 1;
    s = sim_new(&p, &o);
    sim_set_state(s, 0.0, y);
    sim_tangent(s, Phi);
    assert_true(Phi[6] == 0.0 && Phi[7] == 0.0 && Phi[8] == 0.0);
    assert_true(Phi[0] == 1.0 && Phi[4] == 1.0 && Phi[2] == 0.0);
    assert_true(fabs(Phi[5] + cos(y[0])) <= 1e-15);
    /* sim_tangent_set projects too */
    double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    sim_tangent_set(s, I);
    double P2[9];
    sim_tangent(s, P2);
    assert_memory_equal(Phi, P2, sizeof P2);
    sim_free(s);
    /* over a period (a slip on the way) against finite differences; a kick in X' has one-sided
     * second derivatives: the O(d) extrapolation for that column */
    var_phi(&p, &stepper_dop853, 0.0, y, T, Phi);
    double err = 0;
    for (int j = 0; j < 3; j++) {
        double col[3];
        fd_column(&p, 0.0, y, T, j, j < 2 ? 1e-4 : 1e-5, j < 2, col);
        for (int r = 0; r < 3; r++)
            err = fmax(err, fabs(col[r] - Phi[3 * r + j]) / fmax(1.0, fabs(col[r])));
    }
    print_message("stuck at the section: |Phi - FD| %.2g\n", err);
    assert_true(err <= 1e-6);
    assert_true(fabs(Phi[6]) + fabs(Phi[7]) + fabs(Phi[8]) == 0.0); /* stuck again at T */
}

/* Stiff damping (nu = 1e4, 1e5): a pendulum held at rest by its damping, the capsule stuck.
 * Its multipliers are 1 - O(rho T/nu) (the slow creep of theta), exp(-nu T) = 0 (theta') and
 * 0 (X', stuck). The step-size control sees the state, which sits on its slow manifold, so the
 * steps grow to the edge of the method's stability interval; the tangents' fast column must
 * not be amplified there (sim_tangent_max_step): before, one period at nu = 1e5 gave Phi a
 * theta' column of 52 and the stability command |mu_1| = 52. */
static void stiff_damping(void **state)
{
    (void)state;
    const double nus[2] = {1e4, 1e5};
    const stepper_type *methods[2] = {&stepper_dop853, &stepper_dopri5};
    for (int k = 0; k < 2; k++)
        for (int m = 0; m < 2; m++) {
            capsule_params p;
            ps2(&p, nus[k], 0.01);
            double T = params_period(&p), Phi[9];
            /* the rest angle where rho theta = sin theta + h cos(omega tau) averages out, near
             * the state capsule stability finds (0.78668, 1e-6 nu / 1e6, 0) */
            double y[4] = {0.7866830714, 1.0 / nus[k], 0, 0};
            var_phi(&p, methods[m], 0.0, y, T, Phi);
            double err = 0, amax = 0;
            for (int j = 0; j < 3; j++) {
                double col[3];
                fd_column(&p, 0.0, y, T, j, j < 2 ? 1e-6 : 1e-7, j < 2, col);
                for (int r = 0; r < 3; r++) {
                    err = fmax(err, fabs(col[r] - Phi[3 * r + j]) / fmax(1.0, fabs(col[r])));
                    amax = fmax(amax, fabs(Phi[3 * r + j]));
                }
            }
            print_message("nu %g %s: |Phi - FD| %.2g, max |Phi| %.4f, Phi_00 %.9f\n", nus[k],
                          methods[m]->name, err, amax, Phi[0]);
            assert_true(err <= 1e-5);
            assert_true(amax < 1.5);
            /* the slow multiplier creeps just below 1; a kick of theta' leaves theta moved by
             * about 1/nu and theta' back at rest, so the (theta, theta') block's determinant,
             * the product of the two multipliers, is 0 to rounding; stuck: the X' row is 0 */
            double det = Phi[0] * Phi[4] - Phi[1] * Phi[3];
            print_message("  Phi_01 %.3g Phi_11 %.3g det %.3g\n", Phi[1], Phi[4], det);
            assert_true(Phi[0] < 1 && Phi[0] > 1 - 10 * p.rho * T / nus[k]);
            assert_true(fabs(Phi[1]) < 2 / nus[k] && fabs(Phi[4]) < 1e-6 && fabs(det) < 1e-9);
            assert_true(Phi[6] == 0 && Phi[7] == 0 && Phi[8] == 0);
        }
}

static void refused_and_toggled(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3, 0.01);
    sim_options o;
    sim_options_default(&o);
    o.variational = 1;
    capsule_params q = p;
    q.friction = FRICTION_SIGN;
    assert_null(sim_new(&q, &o));
    sim *s = sim_new(&p, &o);
    assert_int_equal(sim_set_params(s, &q), CAP_EINVAL);
    sim_free(s);
    /* a plain run: Phi reads as I; switched on later it starts from I there */
    o.variational = 0;
    s = sim_new(&p, &o);
    double P[9], T = params_period(&p);
    assert_false(sim_is_variational(s));
    sim_tangent(s, P);
    assert_true(P[0] == 1 && P[4] == 1 && P[8] == 1 && P[1] == 0);
    assert_int_equal(sim_advance_to(s, 5 * T, NULL), CAP_OK);
    o.variational = 1;
    assert_int_equal(sim_set_options(s, &o), CAP_OK);
    sim_tangent(s, P);
    assert_true(P[0] == 1 && P[4] == 1 && P[8] == 1 && P[1] == 0);
    assert_int_equal(sim_advance_to(s, 6 * T, NULL), CAP_OK);
    sim_tangent(s, P);
    assert_true(fabs(P[0] - 1) > 1e-3);
    sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_bits),           cmocka_unit_test(phi_against_differences),
        cmocka_unit_test(stuck_start),         cmocka_unit_test(stiff_damping),
        cmocka_unit_test(refused_and_toggled),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
