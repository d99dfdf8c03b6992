/*
 * The steppers in n dimensions (stepper.h): integrating the capsule state together with
 * tangent vectors (n = 13) leaves the state's bits exactly as in the 4-dimensional run, for
 * every method and for the dense output; the tangent vectors equal the derivative of each
 * method's own discrete flow map (central differences of the n = 4 map), Euler-Cromer's
 * layout-aware linearisation included; dimensions a method cannot take are refused.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "jacobian.h"
#include "model.h"
#include "params.h"
#include "status.h"
#include "stepper.h"

typedef struct ctx {
    const capsule_params *p;
    int phase, m;
} ctx;

static int flow(void *vc, double t, const double *y, double *dydt)
{
    const ctx *c = vc;
    return jacobian_flow_rhs(c->p, t, y, c->phase, JACOBIAN_DAMP_SIGN, c->m, dydt);
}

/* nsteps fixed steps of m from (t0, y) with n = 4 + 3 mt components; y is overwritten. */
static void run(const stepper_type *m, const capsule_params *p, int phase, int mt, double t0,
                double h, int nsteps, double *y, stepper_work *w)
{
    ctx c = {p, phase, mt};
    double f[STEPPER_MAX_DIM], y1[STEPPER_MAX_DIM], err[STEPPER_MAX_DIM];
    assert_int_equal(stepper_work_init(w, 4 + 3 * mt), CAP_OK);
    for (int i = 0; i < nsteps; i++) {
        double t = t0 + i * h;
        assert_int_equal(flow(&c, t, y, f), CAP_OK);
        assert_int_equal(m->step(w, flow, &c, t, y, f, h, y1, err), CAP_OK);
        memcpy(y, y1, (size_t)w->n * sizeof *y);
    }
    /* leave the work ready for dense output on the last step */
    assert_int_equal(flow(&c, t0 + nsteps * h, y, w->f1), CAP_OK);
    w->f1_valid = 1;
    if (m->dense_prep)
        assert_int_equal(m->dense_prep(w, flow, &c), CAP_OK);
}

static void dense_at(const stepper_type *m, const stepper_work *w, double u, double *y)
{
    if (m->dense)
        m->dense(w, u, y);
    else
        stepper_hermite(w, u, y);
}

static void test_params(capsule_params *p)
{
    params_default(p);
    p->nu_m = 0.55; /* anisotropic damping: the tangent rows see whichever applies */
    p->mu_p = 0.05;
    p->mu_m = 0.02;
}

static void state_bits_do_not_depend_on_n(void **state)
{
    (void)state;
    capsule_params p;
    test_params(&p);
    for (size_t k = 0; k < stepper_count(); k++) {
        const stepper_type *m = stepper_at(k);
        for (int phase = -1; phase <= 1; phase++) {
            double y4[STEPPER_MAX_DIM] = {0.9, 0.4, 0.1, phase ? 0.05 * phase : 0.0};
            double y13[STEPPER_MAX_DIM] = {0};
            memcpy(y13, y4, 4 * sizeof y4[0]);
            for (int j = 0; j < 3; j++)
                y13[4 + 3 * j + j] = 1.0;
            stepper_work w4, w13;
            run(m, &p, phase, 0, 0.2, 0.01, 150, y4, &w4);
            run(m, &p, phase, 3, 0.2, 0.01, 150, y13, &w13);
            assert_memory_equal(y4, y13, 4 * sizeof y4[0]);
            for (int q = 1; q < 8; q++) {
                double d4[STEPPER_MAX_DIM], d13[STEPPER_MAX_DIM];
                dense_at(m, &w4, q / 8.0, d4);
                dense_at(m, &w13, q / 8.0, d13);
                assert_memory_equal(d4, d13, 4 * sizeof d4[0]);
            }
        }
    }
}

/* The tangent vectors after nsteps equal the derivative of the method's own map. */
static void tangent_is_derivative_of_the_map(void **state)
{
    (void)state;
    capsule_params p;
    test_params(&p);
    const int idx[3] = {0, 1, 3}; /* reduced coordinates in the state */
    for (size_t k = 0; k < stepper_count(); k++) {
        const stepper_type *m = stepper_at(k);
        for (int phase = -1; phase <= 1; phase++) {
            double y0[4] = {0.9, 0.4, 0.1, phase ? 0.05 * phase : 0.0}, y[STEPPER_MAX_DIM] = {0};
            double h = m->adaptive ? 0.05 : 0.005;
            int nsteps = m->adaptive ? 40 : 400;
            stepper_work w;
            memcpy(y, y0, sizeof y0);
            for (int j = 0; j < 3; j++)
                y[4 + 3 * j + j] = 1.0;
            run(m, &p, phase, 3, 0.2, h, nsteps, y, &w);
            double emax = 0.0;
            for (int j = 0; j < 3; j++) {
                double yp[STEPPER_MAX_DIM], ym[STEPPER_MAX_DIM], d = 1e-6;
                memcpy(yp, y0, sizeof y0);
                memcpy(ym, y0, sizeof y0);
                yp[idx[j]] += d;
                ym[idx[j]] -= d;
                stepper_work w4;
                run(m, &p, phase, 0, 0.2, h, nsteps, yp, &w4);
                run(m, &p, phase, 0, 0.2, h, nsteps, ym, &w4);
                for (int r = 0; r < 3; r++) {
                    double fd = (yp[idx[r]] - ym[idx[r]]) / (2 * d);
                    double an = y[4 + 3 * j + r];
                    emax = fmax(emax, fabs(fd - an) / fmax(1.0, fabs(an)));
                }
            }
            print_message("%-12s phase %+d: tangent vs central differences of the map %.2g\n",
                          m->name, phase, emax);
            assert_true(emax < 1e-7);
        }
    }
}

static int zero_rhs(void *c, double t, const double *y, double *f)
{
    (void)c;
    (void)t;
    for (int i = 0; i < 5; i++)
        f[i] = 0 * y[i];
    return 0;
}

static void bad_dimensions_refused(void **state)
{
    (void)state;
    stepper_work w;
    double y[STEPPER_MAX_DIM + 1] = {0}, f[STEPPER_MAX_DIM + 1] = {0}, y1[STEPPER_MAX_DIM + 1],
                               e[STEPPER_MAX_DIM + 1];
    assert_int_equal(stepper_work_init(&w, STEPPER_MAX_DIM + 1), CAP_EINVAL);
    assert_int_equal(stepper_dim(&w), STEPPER_DIM);
    assert_int_equal(stepper_work_init(&w, 0), CAP_EINVAL);
    memset(&w, 0, sizeof w);
    assert_int_equal(stepper_dim(&w), STEPPER_DIM); /* a zeroed work is the capsule state */
    w.n = STEPPER_MAX_DIM + 1;
    assert_int_equal(stepper_dim(&w), 0);
    for (size_t k = 0; k < stepper_count(); k++)
        assert_int_equal(stepper_at(k)->step(&w, zero_rhs, NULL, 0, y, f, 0.1, y1, e), CAP_EINVAL);
    /* Euler-Cromer needs the state plus whole tangent vectors; the others take any n */
    assert_int_equal(stepper_work_init(&w, 5), CAP_OK);
    assert_int_equal(stepper_euler_cromer.step(&w, zero_rhs, NULL, 0, y, f, 0.1, y1, e),
                     CAP_EINVAL);
    assert_int_equal(stepper_rk4.step(&w, zero_rhs, NULL, 0, y, f, 0.1, y1, e), CAP_OK);
    assert_int_equal(stepper_dop853.step(&w, zero_rhs, NULL, 0, y, f, 0.1, y1, e), CAP_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(state_bits_do_not_depend_on_n),
        cmocka_unit_test(tangent_is_derivative_of_the_map),
        cmocka_unit_test(bad_dimensions_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
