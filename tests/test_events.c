/*
 * Events and their consequences: an event time found two independent ways (root on the
 * dense output vs bisection of the step by re-stepping), Poincare samples at exactly nT,
 * lift-off reported with its tau, the paper's Sign(0) = 0 mode creeping where the exact
 * model rests, and a slip phase ending where X' = 0.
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

#define NEV 12
typedef struct evlog {
    double tau[NEV];
    int to[NEV];
    double dX[NEV];
    int n;
} evlog;

static int log_event(void *u, const sim *s, double tau, int from, int to)
{
    (void)from;
    evlog *l = u;
    if (l->n < NEV) {
        double y[4];
        sim_state(s, y);
        l->tau[l->n] = tau;
        l->to[l->n] = to;
        l->dX[l->n] = y[3];
        l->n++;
    }
    return 0;
}

static void run_events(const capsule_params *p, int locate, double tol, evlog *l)
{
    sim_options o;
    sim_options_default(&o);
    o.locate = locate;
    if (tol > 0)
        o.tol = tol;
    sim *s = sim_new(p, &o);
    memset(l, 0, sizeof *l);
    sim_observer obs = {l, NULL, log_event};
    for (int n = 1; n < 50 && l->n < NEV; n++)
        assert_int_equal(sim_advance_to(s, n * params_period(p), &obs), CAP_OK);
    sim_free(s);
}

static void event_time_two_ways(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    /* more friction so that there are stick phases as well as slip reversals */
    p.mu_p = p.mu_m = 0.1;
    evlog a, b, ta, tb;
    /* at the default tolerance the two agree to about 1e-10 ... */
    run_events(&p, SIM_LOCATE_DENSE, 0, &a);
    run_events(&p, SIM_LOCATE_BISECT, 0, &b);
    /* ... and at a tight one to 1e-12, towards the same limit: the location error follows
     * the integration error, not the root finder */
    run_events(&p, SIM_LOCATE_DENSE, 1e-13, &ta);
    run_events(&p, SIM_LOCATE_BISECT, 1e-13, &tb);
    assert_int_equal(a.n, NEV);
    assert_int_equal(b.n, NEV);
    int sticks = 0;
    for (int i = 0; i < NEV; i++) {
        assert_int_equal(a.to[i], b.to[i]);
        assert_true(fabs(a.tau[i] - b.tau[i]) < 2e-10);
        assert_true(fabs(ta.tau[i] - tb.tau[i]) < 2e-12);
        assert_true(fabs(a.tau[i] - ta.tau[i]) < 2e-10);
        assert_true(fabs(b.tau[i] - tb.tau[i]) < 2e-10);
        sticks += a.to[i] == PHASE_STICK;
    }
    assert_true(sticks > 0);
}

static void slip_ends_at_zero_velocity(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    evlog a;
    run_events(&p, SIM_LOCATE_DENSE, 0, &a);
    for (int i = 0; i < a.n; i++)
        assert_true(a.dX[i] == 0.0); /* each switch happens at rest, X' set to exactly 0 */
    /* and at the event X' of the continuous solution is within the bracket of zero:
     * re-run to just before the event and check X' is small there */
    sim *s = sim_new(&p, NULL);
    sim_advance_to(s, a.tau[1] - 1e-9, NULL);
    double y[4];
    sim_state(s, y);
    assert_true(fabs(y[3]) < 1e-7);
    sim_free(s);
}

static void poincare_at_exact_periods(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 3;
    rc.periods = 7;
    rc.opt.method = &stepper_rk4;
    rc.opt.dt = 0.0123; /* does not divide T */
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_true(s.tau_end == 10 * params_period(&p));
    assert_true(s.tau_start == 3 * params_period(&p));
    assert_int_equal(s.npoincare, 7);
    analysis_summary_free(&s);
}

static void liftoff_reported(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.h = 3.5; /* strong forcing: the pendulum's swing lifts the capsule after a while */
    run_config rc;
    analysis_config_default(&rc);
    steady_summary s;
    int st = analysis_run(&p, &rc, NULL, &s, NULL);
    assert_int_equal(st, CAP_LIFTOFF);
    assert_true(s.status_tau > 0 && s.status_tau < 200 * params_period(&p));
    /* at the reported tau N is (close to) zero: the integration stopped on the event */
    sim *sm = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(sm, 1e9, NULL), CAP_LIFTOFF);
    double y[4];
    sim_state(sm, y);
    model_eval e;
    model_eval_phase(&p, sim_tau(sm), y, sim_phase(sm), &e);
    assert_true(fabs(e.N) < 1e-6);
    sim_free(sm);
    analysis_summary_free(&s);
}

/* An overflowing state is reported as divergence, not mistaken for lift-off. */
static void nonfinite_reported(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.rho = 1e308;
    p.theta0 = 10.0;
    sim *s = sim_new(&p, NULL);
    assert_non_null(s);
    assert_int_equal(sim_status(s), CAP_NONFINITE);
    assert_int_equal(sim_advance_to(s, 1.0, NULL), CAP_NONFINITE);
    sim_free(s);
}

/* The paper's Sign(0) = 0 smoothing, with its fixed-step Euler-Cromer, creeps where the exact
 * stick-slip model keeps the capsule exactly at rest. */
static void sign_mode_creeps_exact_rests(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.mu_p = p.mu_m = 0.5;
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 0;
    rc.periods = 20;
    steady_summary ex, sg;
    assert_int_equal(analysis_run(&p, &rc, NULL, &ex, NULL), CAP_OK);
    assert_true(ex.X_end == 0.0);
    p.friction = FRICTION_SIGN;
    rc.opt.method = &stepper_euler_cromer;
    rc.opt.dt = 1e-3;
    assert_int_equal(analysis_run(&p, &rc, NULL, &sg, NULL), CAP_OK);
    assert_true(sg.X_end != 0.0);
    analysis_summary_free(&ex);
    analysis_summary_free(&sg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(event_time_two_ways),       cmocka_unit_test(slip_ends_at_zero_velocity),
        cmocka_unit_test(poincare_at_exact_periods), cmocka_unit_test(liftoff_reported),
        cmocka_unit_test(nonfinite_reported),        cmocka_unit_test(sign_mode_creeps_exact_rests),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
