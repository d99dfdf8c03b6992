/*
 * The steppers against exact solutions and against each other: DOP853's global order with a
 * fixed step, the order of its continuous extension, the end points of the dense output,
 * DOP853 and DOPRI5 agreeing on the average progression at a tight tolerance, and the hot-path
 * right-hand side (model_rhs) giving the same bits as the full force evaluation. The last
 * test keeps values computed before the hot-path optimisations (sincos sharing, cached event
 * values) and checks that runs recomputed now agree to 1e-12.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "model.h"
#include "params.h"
#include "sim.h"
#include "status.h"
#include "stepper.h"

/* y = (cos t, -sin t, sin t, e^-t): y0' = y1, y1' = -y0, y2' = cos t, y3' = -y3. */
static int lin_rhs(void *ctx, double t, const double y[4], double f[4])
{
    (void)ctx;
    f[0] = y[1];
    f[1] = -y[0];
    f[2] = cos(t);
    f[3] = -y[3];
    return 0;
}

static void lin_exact(double t, double y[4])
{
    y[0] = cos(t);
    y[1] = -sin(t);
    y[2] = sin(t);
    y[3] = exp(-t);
}

static double dist(const double a[4], const double b[4])
{
    double e = 0;
    for (int i = 0; i < 4; i++)
        e = fmax(e, fabs(a[i] - b[i]));
    return e;
}

/* Global error at t = 4 with n fixed steps of DOP853's 8th-order solution. */
static double dop853_global(int n)
{
    double h = 4.0 / n, y[4], f[4], yn[4], err[4], ex[4];
    stepper_work w;
    memset(&w, 0, sizeof w);
    lin_exact(0, y);
    for (int i = 0; i < n; i++) {
        lin_rhs(NULL, i * h, y, f);
        assert_int_equal(stepper_dop853.step(&w, lin_rhs, NULL, i * h, y, f, h, yn, err), 0);
        memcpy(y, yn, sizeof y);
    }
    lin_exact(4.0, ex);
    return dist(y, ex);
}

static void dop853_fixed_step_order_8(void **state)
{
    (void)state;
    double e1 = dop853_global(8), e2 = dop853_global(16);
    double order = log2(e1 / e2);
    print_message("dop853 global errors %.3g %.3g, order %.3f\n", e1, e2, order);
    assert_true(order > 7.6 && order < 8.8);
    assert_true(stepper_find("dop853") == &stepper_dop853);
}

/* Largest error of the dense output inside one step of length h from the exact state. */
static double dense_error(double h, double *end_err)
{
    double y[4], f[4], y1[4], err[4], yd[4], ex[4];
    stepper_work w;
    memset(&w, 0, sizeof w);
    double t0 = 0.3;
    lin_exact(t0, y);
    lin_rhs(NULL, t0, y, f);
    assert_int_equal(stepper_dop853.step(&w, lin_rhs, NULL, t0, y, f, h, y1, err), 0);
    lin_rhs(NULL, t0 + h, y1, w.f1);
    w.f1_valid = 1;
    assert_int_equal(stepper_dop853.dense_prep(&w, lin_rhs, NULL), 0);
    double e = 0;
    for (int k = 1; k < 16; k++) {
        double u = k / 16.0;
        stepper_dop853.dense(&w, u, yd);
        lin_exact(t0 + u * h, ex);
        e = fmax(e, dist(yd, ex));
    }
    stepper_dop853.dense(&w, 0.0, yd);
    *end_err = dist(yd, y);
    stepper_dop853.dense(&w, 1.0, yd);
    *end_err = fmax(*end_err, dist(yd, y1));
    return e;
}

static void dop853_dense_output_order(void **state)
{
    (void)state;
    double end1, end2;
    double e1 = dense_error(0.8, &end1), e2 = dense_error(0.4, &end2);
    double order = log2(e1 / e2);
    print_message("dop853 dense errors %.3g %.3g, local order %.3f\n", e1, e2, order);
    /* a 7th-order interpolant: local error O(h^8) */
    assert_true(order > 7.3 && order < 9.0);
    assert_true(end1 < 1e-15 && end2 < 1e-15);
}

static void table2_ps2(capsule_params *p, double nu)
{
    params_default(p);
    assert_int_equal(params_set(p, params_find("nu"), nu), CAP_OK);
}

static double avg_progression(const capsule_params *p, const stepper_type *m, double tol)
{
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    rc.opt.method = m;
    rc.opt.tol = tol;
    steady_summary s;
    assert_int_equal(analysis_run(p, &rc, NULL, &s, NULL), CAP_OK);
    double v = s.avg_progression;
    analysis_summary_free(&s);
    return v;
}

static void dop853_agrees_with_dopri5(void **state)
{
    (void)state;
    capsule_params p;
    for (int k = 0; k < 2; k++) {
        if (k == 0)
            params_default(&p); /* Table 1 PS1 */
        else
            table2_ps2(&p, 1.3);
        double a = avg_progression(&p, &stepper_dop853, 1e-13);
        double b = avg_progression(&p, &stepper_dopri5, 1e-13);
        print_message("avg_progression dop853 %.15g dopri5 %.15g, rel %.2g\n", a, b,
                      fabs(a - b) / fabs(b));
        assert_true(fabs(a - b) <= 1e-9 * fabs(b));
    }
}

/* The default method and tolerance give avg_progression to 8 significant digits: within
 * 5e-9 relative of the tol-1e-13 value both dop853 and dopri5 agree on. */
static void default_accuracy_8_digits(void **state)
{
    (void)state;
    capsule_params p;
    sim_options o;
    sim_options_default(&o);
    for (int k = 0; k < 2; k++) {
        if (k == 0)
            params_default(&p);
        else
            table2_ps2(&p, 1.3);
        double def = avg_progression(&p, o.method, o.tol);
        double ref = avg_progression(&p, &stepper_dop853, 1e-13);
        print_message("default %s tol %g: %.12g, reference %.12g, rel %.2g\n", o.method->name,
                      o.tol, def, ref, fabs(def - ref) / fabs(ref));
        assert_true(fabs(def - ref) <= 5e-9 * fabs(ref));
    }
}

/* model_rhs (the hot path) and model_eval_phase (forces) must give the same accelerations. */
static void rhs_matches_force_evaluation(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    srand(7);
    for (int mode = 0; mode < 4; mode++) {
        p.normal_force = mode & 1 ? NORMAL_RIGID : NORMAL_PAPER;
        p.friction = mode & 2 ? FRICTION_SIGN : FRICTION_EXACT;
        p.nu_m = mode == 3 ? 0.5 : p.nu_p;
        for (int i = 0; i < 200; i++) {
            double y[4], f[4], tau = 20.0 * rand() / RAND_MAX;
            for (int k = 0; k < 4; k++)
                y[k] = 2.0 * rand() / RAND_MAX - 1.0;
            for (int ph = -1; ph <= 1; ph++) {
                model_eval e;
                int s1 = model_eval_phase(&p, tau, y, ph, &e);
                int s2 = model_rhs(&p, tau, y, ph, f);
                assert_int_equal(s1, s2);
                if (s1 != CAP_OK)
                    continue;
                assert_true(f[1] == e.thdd && f[3] == e.Xdd && f[0] == y[1]);
                /* and the forces still follow docs/MODEL.md 2 from the accelerations */
                assert_true(e.N == model_normal(&p, y, e.thdd));
                if (ph == PHASE_STICK && p.friction == FRICTION_EXACT)
                    assert_true(e.thdd == model_P(&p, tau, y) && f[2] == 0.0);
            }
        }
    }
}

/*
 * Before the hot-path changes (commit "core: DOP853 stepper ..."), Table 2 PS2 at nu = 1.3,
 * 100 + 100 periods, gave these; recomputed now they must agree to 1e-12 relative.
 */
static void unchanged_by_optimisation(void **state)
{
    (void)state;
    capsule_params p;
    table2_ps2(&p, 1.3);
    /* the references were computed with lambda = M/m = 0.5/0.138, the default then */
    assert_int_equal(params_set(&p, params_find("M"), 0.5), CAP_OK);
    struct {
        const stepper_type *m;
        double tol, before;
    } ref[] = {{&stepper_dop853, 1e-13, 0.037578246708182432},
               {&stepper_dopri5, 1e-11, 0.03757824693302439},
               {&stepper_dop853, 1e-10, 0.037578246750723694}};
    for (size_t k = 0; k < sizeof ref / sizeof ref[0]; k++) {
        double v = avg_progression(&p, ref[k].m, ref[k].tol);
        print_message("%s tol %g: %.17g (before %.17g)\n", ref[k].m->name, ref[k].tol, v,
                      ref[k].before);
        /* the values since issue 14 (anchored trig, core/trig.h; DOP853's state at an event
         * from its dense output): a later change that only optimises keeps them to 1e-12 */
        assert_true(fabs(v - ref[k].before) <= 1e-12 * fabs(ref[k].before));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(dop853_fixed_step_order_8),    cmocka_unit_test(dop853_dense_output_order),
        cmocka_unit_test(dop853_agrees_with_dopri5),    cmocka_unit_test(default_accuracy_8_digits),
        cmocka_unit_test(rhs_matches_force_evaluation), cmocka_unit_test(unchanged_by_optimisation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
