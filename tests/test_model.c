/*
 * The model's variant equations = eq18 (core/model.c): the paper's Eq. 18 term by term. With
 * its one wrong term corrected (A42 with +mu nu sin(y1) Sign(y4)) it is the derived slip field
 * of docs/MODEL.md 2.1 in friction = sign mode to rounding, in every phase, with symmetric and
 * anisotropic friction and damping; as printed it differs only in X'', by the misprinted term;
 * the parameter selects it and needs friction = sign and the paper's normal force. A run of
 * core's euler-cromer with equations = eq18 is the paper's Eq. 18 stepped by Euler-Cromer as
 * written here on its own, transcribed from the paper a second time.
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

/* Parameter sets: Table 1 PS1; anisotropic friction and damping; a rougher contact. */
static void params_case(int k, capsule_params *p)
{
    params_default(p);
    p->friction = FRICTION_SIGN;
    if (k == 1) {
        p->mu_m = 0.03;
        p->nu_m = 0.5;
    } else if (k == 2) {
        p->mu_p = p->mu_m = 0.2;
        p->rho = 1.4;
        p->lambda = 2;
    }
}

/* A state spread over theta in [-pi, pi], theta' in [-3, 3], X' of the phase's sign. */
static void state_of(int i, int phase, double y[4])
{
    y[0] = M_PI * sin(1.7 * i + 0.3);
    y[1] = 3 * sin(2.3 * i + 1.1);
    y[2] = 0.1 * i;
    y[3] = 0.4 * phase * (1 + 0.5 * sin(0.9 * i));
}

static void eq18_corrected_is_derived(void **state)
{
    (void)state;
    double worst = 0;
    for (int k = 0; k < 3; k++) {
        capsule_params p;
        params_case(k, &p);
        for (int phase = -1; phase <= 1; phase++)
            for (int i = 0; i < 200; i++) {
                double y[4], a[4], b[4], tau = 0.37 * i;
                state_of(i, phase, y);
                assert_int_equal(model_rhs(&p, tau, y, phase, a), CAP_OK);
                assert_int_equal(model_eq18(&p, tau, y, phase, MODEL_A42_CORRECTED, b), CAP_OK);
                for (int j = 0; j < 4; j++) {
                    double d = fabs(a[j] - b[j]) / (1 + fabs(a[j]));
                    worst = fmax(worst, d);
                    assert_true(d < 1e-13);
                }
            }
    }
    print_message("corrected Eq. 18 against the derived field: %.1e at most\n", worst);
}

/* As printed, A42's -nu sin(y1) Sign(y4) in place of +mu nu sin(y1) Sign(y4): theta'' is the
 * same to the bit, X'' gains -(nu + mu nu) Sign(y4) sin(y1) y2 / Delta, Delta as in
 * docs/MODEL.md 2.1; at X' = 0 (Sign = 0) nothing differs. */
static void eq18_printed_term(void **state)
{
    (void)state;
    for (int k = 0; k < 3; k++) {
        capsule_params p;
        params_case(k, &p);
        for (int phase = -1; phase <= 1; phase++)
            for (int i = 0; i < 100; i++) {
                double y[4], pr[4], co[4], tau = 0.61 * i;
                state_of(i, phase, y);
                assert_int_equal(model_eq18(&p, tau, y, phase, MODEL_A42_PRINTED, pr), CAP_OK);
                assert_int_equal(model_eq18(&p, tau, y, phase, MODEL_A42_CORRECTED, co), CAP_OK);
                assert_true(pr[0] == co[0] && pr[1] == co[1] && pr[2] == co[2]);
                double S = phase, mu = phase > 0 ? p.mu_p : p.mu_m;
                double nu = y[1] >= 0 ? p.nu_p : p.nu_m, s = sin(y[0]), c = cos(y[0]);
                double Delta = p.lambda + 1 - c * (c + mu * S * s);
                double want = -(nu + mu * nu) * S * s * y[1] / Delta;
                assert_true(fabs(pr[3] - co[3] - want) < 1e-13 * (1 + fabs(co[3])));
            }
    }
}

/* equations = eq18 is the printed form, in the model's right-hand side itself. */
static void eq18_selected(void **state)
{
    (void)state;
    capsule_params p;
    params_case(0, &p);
    p.equations = EQUATIONS_EQ18;
    for (int phase = -1; phase <= 1; phase++)
        for (int i = 0; i < 50; i++) {
            double y[4], a[4], b[4];
            state_of(i, phase, y);
            assert_int_equal(model_rhs(&p, 0.2 * i, y, phase, a), CAP_OK);
            assert_int_equal(model_eq18(&p, 0.2 * i, y, phase, MODEL_A42_PRINTED, b), CAP_OK);
            assert_memory_equal(a, b, sizeof a);
        }
}

/* eq18 needs friction = sign and normal_force = paper, whatever order they are set in; a run
 * refuses the rest. */
static void eq18_needs_sign(void **state)
{
    (void)state;
    capsule_params p;
    char err[300];
    params_default(&p);
    assert_int_equal(params_set_text(&p, "equations", "eq18", err, sizeof err), CAP_OK);
    assert_int_equal(params_validate(&p, err, sizeof err), CAP_EINVAL);
    assert_non_null(strstr(err, "friction=sign"));
    assert_null(sim_new(&p, NULL));
    assert_int_equal(params_set_text(&p, "friction", "sign", err, sizeof err), CAP_OK);
    assert_int_equal(params_validate(&p, err, sizeof err), CAP_OK);
    sim *s = sim_new(&p, NULL);
    assert_non_null(s);
    sim_free(s);
    assert_int_equal(params_set_text(&p, "normal_force", "rigid", err, sizeof err), CAP_OK);
    assert_int_equal(params_validate(&p, err, sizeof err), CAP_EINVAL);
    assert_non_null(strstr(err, "normal_force=paper"));
    assert_int_equal(params_set_text(&p, "equations", "derived", err, sizeof err), CAP_OK);
    assert_int_equal(params_validate(&p, err, sizeof err), CAP_OK);
    assert_int_equal(params_set_text(&p, "equations", "eq19", err, sizeof err), CAP_EINVAL);
}

/* The paper's Eq. 18 transcribed again from its printed form, Sign(y4) with Sign(0) = 0. */
static void eq18_again(const capsule_params *p, double tau, const double y[4], double d[4])
{
    double s1 = sin(y[0]), c1 = cos(y[0]), S = y[3] > 0 ? 1.0 : y[3] < 0 ? -1.0 : 0.0;
    double mu = p->mu_p, nu = p->nu_p, rho = p->rho, L1 = p->lambda + 1.0;
    double hc = p->h * cos(p->omega * tau), a = c1 + mu * s1 * S;
    double Delta = L1 - c1 * a;
    double A21 = -rho * L1 + mu * rho * s1 * S * c1;
    double A22 = -nu * L1 + (mu * c1 * S - s1) * y[1] * c1 + mu * nu * s1 * S * c1;
    double A41 = -rho * a + mu * rho * s1 * S;
    double A42 = (mu * c1 * S - s1) * y[1] - nu * s1 * S - nu * a;
    double B2 = -mu * L1 * S * c1 + L1 * s1 + L1 * hc;
    double B4 = -mu * L1 * S + a * s1 + a * hc;
    d[0] = y[1];
    d[1] = (A21 * y[0] + A22 * y[1] + B2) / Delta;
    d[2] = y[3];
    d[3] = (A41 * y[0] + A42 * y[1] + B4) / Delta;
}

/* Core's euler-cromer with equations = eq18 and the paper's Euler-Cromer on that transcription
 * (velocities with the accelerations at the start of the step, then positions with the new
 * velocities, dt = T/1000) agree over 20 periods of Table 2 PS1 at rho = 0.5 and 1.5. */
static void eq18_euler_cromer(void **state)
{
    (void)state;
    static const double rhos[] = {0.5, 1.5};
    for (size_t k = 0; k < 2; k++) {
        capsule_params p;
        params_default(&p);
        p.rho = rhos[k];
        p.nu_p = p.nu_m = 0.8;
        p.friction = FRICTION_SIGN;
        p.equations = EQUATIONS_EQ18;
        sim_options o;
        sim_options_default(&o);
        o.method = stepper_find("euler-cromer");
        double T = params_period(&p), dt = T / 1000;
        sim *s = sim_new(&p, &o);
        assert_non_null(s);
        assert_int_equal(sim_advance_to(s, 20 * T, NULL), CAP_OK);
        double a[4], y[4] = {p.theta0, p.dtheta0, p.X0, p.dX0}, d[4];
        sim_state(s, a);
        sim_free(s);
        for (long n = 0; n < 20000; n++) {
            eq18_again(&p, n * dt, y, d);
            y[1] += dt * d[1];
            y[3] += dt * d[3];
            y[0] += dt * y[1];
            y[2] += dt * y[3];
        }
        print_message("rho %g: X(20 T) %.12f (core), %.12f (again)\n", rhos[k], a[2], y[2]);
        for (int j = 0; j < 4; j++)
            assert_true(fabs(a[j] - y[j]) < 1e-8 * (1 + fabs(y[j])));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(eq18_corrected_is_derived),
        cmocka_unit_test(eq18_printed_term),
        cmocka_unit_test(eq18_selected),
        cmocka_unit_test(eq18_needs_sign),
        cmocka_unit_test(eq18_euler_cromer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
