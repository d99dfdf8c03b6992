/*
 * Energy per period (core/energy.c, docs/MODEL.md 3.0) against what is known another way: the
 * three integrals against composite Simpson over many samples of the same run's dense output
 * (an independent rule on the trajectory's own samples and forces); over a transient, their
 * balance against the change of the mechanical energy E of docs/MODEL.md 3 (evaluated from
 * the states alone); over a converged cycle, the balance to 1e-9 relative; the linear stuck
 * pendulum's dissipation pi nu omega a^2 per period; the physical bound on friction work; and
 * the account of a periodic orbit's pass (energy_orbit, and the attractor's) against the run
 * that found it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "analysis.h"
#include "attractor.h"
#include "energy.h"
#include "model.h"
#include "status.h"

enum { CASE_PS2, CASE_ANISO, CASE_STICK, CASE_PS3, NCASES };

/* Table 2 PS2 at nu = 1.3 (slips throughout); the same with nu_+ != nu_- (the damping changes
 * side inside steps); Table 1 PS1 with mu = 0.1 and the rigid N (stuck 42% of the time, goes
 * forward); Table 2 PS3's legible values with its preset's h, omega (stick-slip, a
 * self-symmetric orbit that does not travel). */
static void params_case(capsule_params *p, int c)
{
    params_default(p);
    p->nu_p = p->nu_m = 1.3;
    if (c == CASE_ANISO) {
        p->nu_p = 1.6;
        p->nu_m = 0.9;
    } else if (c == CASE_STICK) {
        params_default(p);
        p->mu_p = p->mu_m = 0.1;
        p->normal_force = NORMAL_RIGID;
    } else if (c == CASE_PS3) {
        p->rho = 1.2;
        p->nu_p = p->nu_m = 0.6;
        p->m = 0.05;
        p->lambda = p->M / p->m;
        p->h = 0.5;
        p->omega = 0.314;
    }
}

static void config(run_config *rc, int periods, int samples)
{
    analysis_config_default(rc);
    rc->converge = 1;
    rc->opt.tol = 5e-12;
    rc->conv_tol = 5e-11;
    rc->periods = periods;
    rc->samples = samples;
}

/* Composite Simpson over the samples t->s[0..n-1] (n odd, uniform) of the three integrands. */
static void simpson(const capsule_params *p, const trajectory *t, double W[3])
{
    W[0] = W[1] = W[2] = 0;
    size_t n = t->n;
    assert_true(n % 2 == 1 && n > 2);
    double h = (t->s[n - 1].tau - t->s[0].tau) / (double)(n - 1);
    for (size_t i = 0; i < n; i++) {
        const traj_sample *q = &t->s[i];
        double c = (i == 0 || i == n - 1) ? 1 : (i % 2 ? 4 : 2), w = q->y[1];
        W[0] += c * p->h * cos(p->omega * q->tau) * w;
        W[1] += c * model_nu(p, w) * w * w;
        W[2] += c * q->F * q->y[3];
    }
    for (int k = 0; k < 3; k++)
        W[k] *= h / 3;
}

/* The Gauss-Legendre account of the window against Simpson on 40000 samples per period. */
static void integrals_against_simpson(void **state)
{
    (void)state;
    for (int c = 0; c < NCASES; c++) {
        capsule_params p;
        params_case(&p, c);
        run_config rc;
        config(&rc, 2, 40000);
        trajectory t;
        traj_init(&t);
        steady_summary s;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, &t), CAP_OK);
        const energy_period *e = &s.energy;
        assert_true(e->valid);
        assert_true(e->periods == 2);
        double W[3];
        simpson(&p, &t, W);
        double got[3] = {e->W_in, e->W_damp, e->W_fric};
        for (int k = 0; k < 3; k++) {
            double ref = W[k] / 2, d = fabs(got[k] - ref) / fabs(ref);
            printf("case %d integral %d: GL %.15g Simpson %.15g rel %.2e\n", c, k, got[k], ref, d);
            /* Simpson's error: h^4 on the smooth parts, h^2 at the kinks of F X' (events) */
            assert_true(d < (k == 2 ? 1e-7 : 1e-9));
        }
        traj_free(&t);
        analysis_summary_free(&s);
    }
}

/* Over a converged cycle W_in = W_damp + W_fric to 1e-9 relative. */
static void balance_over_cycle(void **state)
{
    (void)state;
    for (int c = 0; c < NCASES; c++) {
        capsule_params p;
        params_case(&p, c);
        run_config rc;
        config(&rc, 10, 0);
        steady_summary s;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
        assert_true(s.cycle > 0);
        const energy_period *e = &s.energy;
        printf("case %d: W_in %.12g W_damp %.12g W_fric %.12g balance %.2e rel %.2e\n", c, e->W_in,
               e->W_damp, e->W_fric, e->balance, e->balance_rel);
        assert_true(e->valid && e->W_in > 0 && e->W_damp > 0 && e->W_fric >= 0);
        assert_true(fabs(e->balance_rel) < 1e-9);
        if (c >= CASE_STICK) /* stuck part of the time: friction works only while slipping */
            assert_true(s.stick_fraction > 0.05 && e->W_fric > 0);
        analysis_summary_free(&s);
    }
}

/* Over the first periods from rest the balance is the change of E, which is not small. */
static void transient_closes_on_E(void **state)
{
    (void)state;
    for (int c = 0; c < NCASES; c++) {
        capsule_params p;
        params_case(&p, c);
        run_config rc;
        analysis_config_default(&rc);
        rc.transient = 0;
        rc.periods = 3;
        rc.samples = 0;
        rc.opt.tol = 5e-12;
        steady_summary s;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
        const energy_period *e = &s.energy;
        double y0[4] = {p.theta0, p.dtheta0, p.X0, p.dX0};
        double dE = (model_energy(&p, s.final_state) - model_energy(&p, y0)) / 3;
        printf("case %d: dE %.12g balance %.12g closure %.2e\n", c, dE, e->balance,
               (e->balance - dE) / e->W_in);
        assert_true(fabs(dE) > 1e-3 * fabs(e->W_in));
        assert_true(fabs(e->balance - dE) < 1e-9 * fabs(e->W_in));
        assert_true(fabs(e->closure_rel) < 1e-9);
        analysis_summary_free(&s);
    }
}

/* Stuck throughout with rho > 1 and a tiny drive, the pendulum is linear (docs/MODEL.md 3):
 * theta = a cos(omega tau - phi), a = h / sqrt((rho - 1 - omega^2)^2 + (nu omega)^2), so the
 * damping takes pi nu omega a^2 per period, all of the input; friction does no work. */
static void linear_stuck_pendulum(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.rho = 3;
    p.nu_p = p.nu_m = 0.4;
    p.h = 1e-4;
    p.mu_p = p.mu_m = 0.5;
    p.theta0 = 0;
    run_config rc;
    config(&rc, 4, 0);
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    const energy_period *e = &s.energy;
    double w = p.omega, q = p.rho - 1 - w * w;
    double a2 = p.h * p.h / (q * q + p.nu_p * p.nu_p * w * w);
    double ref = M_PI * p.nu_p * w * a2;
    printf("linear: W_damp %.12g analytic %.12g W_in %.12g\n", e->W_damp, ref, e->W_in);
    assert_true(s.stick_fraction == 1.0);
    assert_true(e->W_fric == 0.0 && !e->travels && isinf(e->cost));
    assert_true(fabs(e->W_damp - ref) < 1e-6 * ref); /* sin(theta) - theta: theta^2 ~ 1e-8 */
    assert_true(fabs(e->W_in - ref) < 1e-6 * ref);
    analysis_summary_free(&s);
}

/* W_fric = int mu N |X'| >= mu min N int |X'| >= mu min N |Delta X|, with min N over the
 * slipping samples of an independent record; and the joules, watts and cost follow from it. */
static void physical_sanity(void **state)
{
    (void)state;
    for (int c = 0; c < NCASES; c++) {
        capsule_params p;
        params_case(&p, c);
        run_config rc;
        config(&rc, 1, 4000);
        trajectory t;
        traj_init(&t);
        steady_summary s;
        assert_int_equal(analysis_run(&p, &rc, NULL, &s, &t), CAP_OK);
        double Nmin = HUGE_VAL;
        for (size_t i = 0; i < t.n; i++)
            if (t.s[i].phase != PHASE_STICK && t.s[i].N < Nmin)
                Nmin = t.s[i].N;
        const energy_period *e = &s.energy;
        double mu = fmin(p.mu_p, p.mu_m), dX = fabs(s.avg_progression);
        printf("case %d: W_fric %.6g >= mu Nmin |dX| = %.6g (path %.6g)\n", c, e->W_fric,
               mu * Nmin * dX, e->path);
        assert_true(e->W_fric >= mu * Nmin * dX);
        assert_true(e->path >= dX * (1 - 1e-9));
        assert_true(e->N_min > 0 && fabs(e->N_min - Nmin) < 1e-3 * Nmin);
        /* the units: m g l joules, T / omega_n seconds, (M + m) g the weight */
        double J = p.m * p.g * p.l, Ts = params_period(&p) / params_omega_n(&p);
        assert_true(fabs(e->power_W - e->W_in * J / Ts) <= 1e-14 * e->power_W);
        double cot = e->W_in * J / ((p.M + p.m) * p.g * dX * p.l);
        if (c == CASE_PS3)
            assert_true(!e->travels && isinf(e->cost));
        else
            assert_true(e->travels && fabs(e->cost - cot) < 1e-12 * cot);
        assert_true(fabs(e->speed_per_watt - e->speed_m_s / e->power_W) < 1e-15);
        assert_true(fabs(e->progression - s.avg_progression) < 1e-12);
        traj_free(&t);
        analysis_summary_free(&s);
    }
}

/* One pass along the converged orbit accounts what the run's window did. */
static void orbit_pass_matches_run(void **state)
{
    (void)state;
    capsule_params p;
    params_case(&p, CASE_STICK);
    run_config rc;
    config(&rc, 3, 0);
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    double y[4] = {s.final_state[0], s.final_state[1], 0, s.final_state[3]};
    energy_period e;
    assert_int_equal(energy_orbit(&p, &rc.opt, y, s.period, &e), CAP_OK);
    assert_true(e.valid && e.periods == s.period);
    assert_true(fabs(e.W_in - s.energy.W_in) < 1e-8 * e.W_in);
    assert_true(fabs(e.W_fric - s.energy.W_fric) < 1e-8 * e.W_in);
    assert_true(fabs(e.progression - s.avg_progression) < 1e-9);
    assert_true(fabs(e.balance_rel) < 1e-9);
    /* the attractor's pass along its orbit (attractor.h) accounts the same */
    attractor_config ac;
    attractor_config_default(&ac);
    ac.opt = rc.opt;
    attractor_orbit o;
    assert_int_equal(attractor_identify(&p, &ac, &s, &o), CAP_OK);
    assert_true(o.cls == ATTR_PERIODIC && o.energy.valid);
    assert_true(fabs(o.energy.W_fric - s.energy.W_fric) < 1e-8 * e.W_in);
    assert_true(fabs(o.energy.balance_rel) < 1e-9);
    assert_int_equal(energy_orbit(&p, &rc.opt, y, 0, &e), CAP_EINVAL);
    assert_false(e.valid);
    analysis_summary_free(&s);
}

/* The explorer's account, period by period of a live run, against the steady state's. */
typedef struct live {
    energy_acc acc;
    energy_period last;
    int periods;
} live;

static int live_step(void *user, const sim *s, double t0, double t1)
{
    live *l = user;
    l->periods += energy_period_step(&l->acc, s, t0, t1, &l->last);
    return 0;
}

static void live_run_period_by_period(void **state)
{
    (void)state;
    capsule_params p;
    params_case(&p, CASE_STICK);
    run_config rc;
    config(&rc, 1, 0);
    steady_summary st;
    assert_int_equal(analysis_run(&p, &rc, NULL, &st, NULL), CAP_OK);
    sim *s = sim_new(&p, &rc.opt);
    double y[4] = {st.final_state[0], st.final_state[1], 0, st.final_state[3]};
    sim_set_state(s, 0, y);
    live l = {.periods = 0};
    energy_init(&l.acc);
    sim_observer obs = {&l, live_step, NULL};
    double T = params_period(&p);
    for (int q = 1; q <= 3 * SIM_QUANTA_PER_PERIOD; q++) /* by quanta, as the explorer runs */
        assert_int_equal(sim_advance_quantum(s, &obs), CAP_OK);
    assert_int_equal(l.periods, 3);
    assert_true(l.last.valid && l.last.periods == 1);
    assert_true(fabs(l.last.W_in - st.energy.W_in) < 1e-8 * st.energy.W_in);
    assert_true(fabs(l.last.W_fric - st.energy.W_fric) < 1e-8 * st.energy.W_in);
    assert_true(fabs(sim_tau(s) - 3 * T) < 1e-9);
    sim_free(s);
    analysis_summary_free(&st);
}

/* A run that stops has no account; a start at rest with no drive has no input. */
static void stopped_and_idle_runs(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.h = 3.5; /* lifts off */
    run_config rc;
    config(&rc, 3, 0);
    steady_summary s;
    assert_int_not_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_false(s.energy.valid);
    analysis_summary_free(&s);
    params_default(&p);
    p.h = 0;
    p.theta0 = 0;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_true(s.energy.valid && s.energy.W_in == 0 && !s.energy.travels);
    assert_true(isnan(s.energy.speed_per_watt) && isinf(s.energy.cost));
    analysis_summary_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(integrals_against_simpson), cmocka_unit_test(balance_over_cycle),
        cmocka_unit_test(transient_closes_on_E),     cmocka_unit_test(linear_stuck_pendulum),
        cmocka_unit_test(physical_sanity),           cmocka_unit_test(orbit_pass_matches_run),
        cmocka_unit_test(stopped_and_idle_runs),     cmocka_unit_test(live_run_period_by_period),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
