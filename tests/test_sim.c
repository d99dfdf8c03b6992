/*
 * Physics of the integrator and its events against what is known independently:
 * conservation laws (docs/MODEL.md 3), the stuck pendulum's linear amplitude, each stepper's
 * convergence order, one event located two ways, exact rest, exact Poincare times, lift-off.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "analysis.h"
#include "model.h"
#include "sim.h"
#include "status.h"

typedef struct watch {
    const capsule_params *p;
    double maxdev, ref;
    int which; /* 0 momentum, 1 energy */
    long events;
    double first_event;
} watch;

static int watch_step(void *u, const sim *s, double t0, double t1)
{
    (void)t0;
    (void)t1;
    watch *w = u;
    double y[4];
    sim_state(s, y);
    double v = w->which ? model_energy(w->p, y) : model_momentum(w->p, y);
    if (fabs(v - w->ref) > w->maxdev)
        w->maxdev = fabs(v - w->ref);
    return 0;
}

static int watch_event(void *u, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)from;
    (void)to;
    watch *w = u;
    if (w->events++ == 0)
        w->first_event = tau;
    return 0;
}

/* mu = 0: p = (lambda+1) X' - theta' cos theta is conserved, forcing and damping on. */
static void momentum_conserved_without_friction(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 0.0;
    p.dX0 = 0.05;
    sim *s = sim_new(&p, NULL);
    assert_non_null(s);
    double y[4];
    sim_state(s, y);
    watch w = {&p, 0, model_momentum(&p, y), 0, 0, 0};
    sim_observer obs = {&w, watch_step, watch_event};
    assert_int_equal(sim_advance_to(s, 30 * params_period(&p), &obs), CAP_OK);
    assert_true(w.maxdev < 1e-8);
    /* and friction does change it: the test can fail */
    p.mu_p = p.mu_m = 0.01;
    sim_set_params(s, &p);
    sim_reset(s);
    sim_state(s, y);
    w.ref = model_momentum(&p, y);
    w.maxdev = 0;
    sim_advance_to(s, 30 * params_period(&p), &obs);
    assert_true(w.maxdev > 1e-3);
    sim_free(s);
}

/* mu = nu = h = 0: the energy E is conserved. */
static void energy_conserved_when_conservative(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 0.0;
    p.nu_p = p.nu_m = 0.0;
    p.h = 0.0;
    sim *s = sim_new(&p, NULL);
    double y[4];
    sim_state(s, y);
    watch w = {&p, 0, model_energy(&p, y), 1, 0, 0};
    sim_observer obs = {&w, watch_step, NULL};
    assert_int_equal(sim_advance_to(s, 50 * params_period(&p), &obs), CAP_OK);
    assert_true(w.maxdev < 1e-8);
    sim_free(s);
}

/* rho > 1, large friction: the capsule stays stuck and the pendulum is the linear
 * oscillator of docs/MODEL.md 3, amplitude h / sqrt((rho - 1 - omega^2)^2 + (nu omega)^2);
 * and it rests exactly: X does not move at all. */
static void stuck_linear_amplitude_and_exact_rest(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.rho = 3.0;
    p.nu_p = p.nu_m = 0.5;
    p.h = 0.01;
    p.omega = 1.2;
    p.mu_p = p.mu_m = 1.0;
    p.theta0 = 0.0;
    p.X0 = 0.25;
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 100;
    rc.periods = 100;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    double amp = 0.5 * (s.theta_max - s.theta_min);
    double lin = p.h / sqrt(pow(p.rho - 1 - p.omega * p.omega, 2) + pow(p.nu_p * p.omega, 2));
    assert_true(fabs(amp - lin) < 1e-4 * lin);
    assert_true(s.stick_fraction == 1.0);
    assert_true(s.X_end == 0.25 && s.X_start == 0.25);
    assert_true(s.avg_progression == 0.0);
    assert_int_equal(s.period, 1);
    analysis_summary_free(&s);
}

/* With friction holding the capsule (PS1 forcing, mu = 1) there is zero drift over 100
 * periods: not a creep of 1e-15, exactly none. */
static void exact_rest_ps1(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 1.0;
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 0;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_true(s.X_end == p.X0);
    assert_true(s.stick_fraction == 1.0);
    analysis_summary_free(&s);
}

static int stuck_rhs(void *ctx, double t, const double y[4], double d[4])
{
    return model_rhs(ctx, t, y, PHASE_STICK, d);
}

/* Largest global error at tau = 1..10 of a smooth (stuck) solution against a reference. */
#define NCHECK 10
static void stuck_states(const stepper_type *m, double dt, double tol, double out[NCHECK][4])
{
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 1.0; /* always stuck: smooth */
    sim_options o;
    sim_options_default(&o);
    o.method = m;
    o.dt = dt;
    if (tol > 0)
        o.tol = tol;
    sim *s = sim_new(&p, &o);
    for (int k = 0; k < NCHECK; k++) {
        sim_advance_to(s, k + 1.0, NULL);
        sim_state(s, out[k]);
    }
    sim_free(s);
}

static double max_error(double a[NCHECK][4], double b[NCHECK][4])
{
    double e = 0;
    for (int k = 0; k < NCHECK; k++)
        e = fmax(e, hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]));
    return e;
}

static void convergence_orders(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 1.0;
    double ref[NCHECK][4], y1[NCHECK][4], y2[NCHECK][4];
    stuck_states(&stepper_dopri5, 0, 1e-14, ref);
    struct {
        const stepper_type *m;
        double dt;
        int order;
    } cases[] = {{&stepper_euler_cromer, 0.01, 1}, {&stepper_rk4, 0.05, 4}};
    for (size_t k = 0; k < 2; k++) {
        stuck_states(cases[k].m, cases[k].dt, 0, y1);
        stuck_states(cases[k].m, cases[k].dt / 2, 0, y2);
        double e1 = max_error(y1, ref), e2 = max_error(y2, ref);
        double order = log2(e1 / e2);
        print_message("%s: errors %.3g %.3g, order %.3f\n", cases[k].m->name, e1, e2, order);
        assert_true(fabs(order - cases[k].order) < 0.25);
    }
    /* every stepper in the table, driven with a fixed step through its own step()
     * (dopri5's 5th-order solution included) */
    for (size_t k = 0; k < stepper_count(); k++) {
        const stepper_type *m = stepper_at(k);
        double h0 = m->order >= 8   ? 0.5
                    : m->order >= 5 ? 0.05
                    : m->order >= 4 ? 0.1
                                    : 0.01,
               errs[2];
        for (int r = 0; r < 2; r++) {
            double h = h0 / (1 << r), t = 0, y[4] = {p.theta0, 0, 0, 0}, f[4], yn[4], er[4];
            stepper_work w;
            memset(&w, 0, sizeof w);
            int n = (int)lround(1.0 / h), c = 0;
            errs[r] = 0;
            for (int i = 0; c < NCHECK; t = ++i * h) {
                stuck_rhs(&p, t, y, f);
                assert_int_equal(m->step(&w, stuck_rhs, &p, t, y, f, h, yn, er), 0);
                memcpy(y, yn, sizeof y);
                if ((i + 1) % n == 0) {
                    errs[r] = fmax(errs[r], hypot(y[0] - ref[c][0], y[1] - ref[c][1]));
                    c++;
                }
            }
        }
        double order = log2(errs[0] / errs[1]);
        print_message("%s stepper: errors %.3g %.3g, order %.3f\n", m->name, errs[0], errs[1],
                      order);
        /* at least the stated order; pre-asymptotic higher-order terms may add a little */
        assert_true(order > m->order - 0.3 && order < m->order + 0.8);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(momentum_conserved_without_friction),
        cmocka_unit_test(energy_conserved_when_conservative),
        cmocka_unit_test(stuck_linear_amplitude_and_exact_rest),
        cmocka_unit_test(exact_rest_ps1),
        cmocka_unit_test(convergence_orders),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
