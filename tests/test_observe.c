/*
 * The step observer (core/observe.c) against what is found another way: samples against runs
 * that stop at each sample time, Poincare points against the states at tau = nT of a run that
 * stops there, the theta range against a fine brute-force scan of the dense output, the stuck
 * time against the phase switches reported by the events, X at the window's start against a
 * run that stops there. And it never changes the run it watches.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "observe.h"
#include "sim.h"
#include "status.h"

/* Table 2 PS3's legible parameters with its preset's h and omega: stick-slip. */
static void ps3(capsule_params *p)
{
    params_default(p);
    p->rho = 1.2;
    p->nu_p = p->nu_m = 0.6;
    p->m = 0.05;
    p->lambda = p->M / p->m;
    p->h = 0.5;
    p->omega = 0.314;
}

typedef struct points {
    double tau[64], y[64][4], stuck[64];
    int n;
} points;

static int got_point(void *user, double tau, const double y[4], double stuck)
{
    points *pt = user;
    if (pt->n < 64) {
        pt->tau[pt->n] = tau;
        memcpy(pt->y[pt->n], y, sizeof pt->y[0]);
        pt->stuck[pt->n] = stuck;
    }
    pt->n++;
    return 0;
}

/* Samples of a run by quanta against runs that stop at each sample time. */
static void samples_match_stopping_runs(void **state)
{
    (void)state;
    capsule_params p;
    ps3(&p);
    double T = params_period(&p), dts = T / 7.0;
    trajectory t;
    traj_init(&t);
    observe o;
    observe_init(&o);
    observe_samples(&o, &t, 0.5, dts, 0);
    sim_observer obs = observe_sim(&o);
    sim *s = sim_new(&p, NULL);
    while (sim_tau(s) < 3 * T)
        assert_int_equal(sim_advance_quantum(s, &obs), 0);
    assert_int_equal(o.err, 0);
    assert_true(t.n >= 19 && t.n <= 22);
    sim *stop = sim_new(&p, NULL);
    for (size_t k = 0; k < t.n; k++) {
        double want = 0.5 + (double)k * dts, y[4];
        assert_true(fabs(t.s[k].tau - want) <= 1e-12 * dts); /* on the grid, not accumulated */
        assert_int_equal(sim_advance_to(stop, want, NULL), 0);
        sim_state(stop, y);
        for (int i = 0; i < 4; i++)
            assert_true(fabs(t.s[k].y[i] - y[i]) < 1e-8);
        assert_int_equal(t.s[k].phase, sim_phase(stop));
    }
    /* the phase switches are recorded too, from the first sample time on */
    assert_true(t.nev > 0);
    for (size_t k = 0; k < t.nev; k++)
        assert_true(t.ev_tau[k] >= 0.5);
    sim_free(stop);
    sim_free(s);
    traj_free(&t);
}

/* Poincare points and the time stuck per period: the points are the states a run that stops
 * at nT reaches; the stuck times add up to what the phase switches say. */
typedef struct switches {
    double last, stuck;
    int phase;
} switches;

static int on_switch(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    switches *w = user;
    if (from == PHASE_STICK)
        w->stuck += tau - w->last;
    w->last = tau;
    w->phase = to;
    return 0;
}

static void points_and_stuck_time(void **state)
{
    (void)state;
    capsule_params p;
    ps3(&p);
    double T = params_period(&p);
    const int periods = 6;
    points pt = {0};
    observe o;
    observe_init(&o);
    o.user = &pt;
    o.on_point = got_point;
    observe_points(&o, T, 1);
    sim_observer obs = observe_sim(&o);
    switches w = {0, 0, 0};
    sim *s = sim_new(&p, NULL), *byperiod = sim_new(&p, NULL);
    w.phase = sim_phase(s);
    sim_observer ev = {&w, NULL, on_switch};
    double total = 0;
    for (int n = 1; n <= periods; n++) {
        while (sim_tau(s) < n * T)
            assert_int_equal(sim_advance_quantum(s, &obs), 0);
        assert_int_equal(sim_advance_to(byperiod, n * T, &ev), 0);
        double y[4];
        sim_state(byperiod, y);
        assert_int_equal(pt.n, n);
        assert_true(fabs(pt.tau[n - 1] - n * T) < 1e-12);
        for (int i = 0; i < 4; i++)
            assert_true(fabs(pt.y[n - 1][i] - y[i]) < 1e-8);
        total += pt.stuck[n - 1];
    }
    if (w.phase == PHASE_STICK)
        w.stuck += periods * T - w.last;
    assert_true(w.stuck > 0.2 * periods * T); /* it does stick */
    assert_true(fabs(total - w.stuck) < 1e-8);
    sim_free(byperiod);
    sim_free(s);
}

/* The window: theta range against a fine scan, X at tau_w against a run stopped there, the
 * stuck time against the switches inside the window. */
static void window_against_brute_force(void **state)
{
    (void)state;
    capsule_params p;
    ps3(&p);
    double T = params_period(&p), tau_w = 2.3 * T, tau_end = 4 * T;
    observe o;
    observe_init(&o);
    observe_window(&o, tau_w);
    /* the scan: samples every T/20000 from tau_w, through the same observer */
    trajectory t;
    traj_init(&t);
    observe_samples(&o, &t, tau_w, T / 20000, 0);
    sim_observer obs = observe_sim(&o);
    sim *s = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(s, tau_end, &obs), 0);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t k = 0; k < t.n; k++) {
        lo = fmin(lo, t.s[k].y[0]);
        hi = fmax(hi, t.s[k].y[0]);
    }
    /* the observer's extremum is at least the scan's and within its resolution */
    assert_true(o.theta_min <= lo + 1e-15 && o.theta_min > lo - 1e-7);
    assert_true(o.theta_max >= hi - 1e-15 && o.theta_max < hi + 1e-7);
    assert_true(hi - lo > 0.1);
    /* X at tau_w */
    sim *stop = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(stop, tau_w, NULL), 0);
    double y[4];
    sim_state(stop, y);
    assert_true(o.have_start && fabs(o.X_start - y[2]) < 1e-9);
    /* stuck time in the window from the switches */
    switches w = {tau_w, 0, sim_phase(stop)};
    sim_observer ev = {&w, NULL, on_switch};
    assert_int_equal(sim_advance_to(stop, tau_end, &ev), 0);
    if (w.phase == PHASE_STICK)
        w.stuck += tau_end - w.last;
    assert_true(w.stuck > 0);
    assert_true(fabs(o.stuck - w.stuck) < 1e-8);
    sim_free(stop);
    sim_free(s);
    traj_free(&t);
}

/* Watching a run does not change it. */
static void watching_changes_nothing(void **state)
{
    (void)state;
    capsule_params p;
    ps3(&p);
    double T = params_period(&p);
    trajectory t;
    traj_init(&t);
    points pt = {0};
    observe o;
    observe_init(&o);
    observe_samples(&o, &t, 0, T / 333, 0);
    o.user = &pt;
    o.on_point = got_point;
    observe_points(&o, T, 1);
    observe_window(&o, 1.5 * T);
    sim_observer obs = observe_sim(&o);
    sim *a = sim_new(&p, NULL), *b = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(a, 5 * T, &obs), 0);
    assert_int_equal(sim_advance_to(b, 5 * T, NULL), 0);
    double ya[4], yb[4];
    sim_state(a, ya);
    sim_state(b, yb);
    assert_memory_equal(ya, yb, sizeof ya);
    assert_int_equal(sim_count(a).steps, sim_count(b).steps);
    sim_free(a);
    sim_free(b);
    traj_free(&t);
}

/* A callback's non-zero return stops the run and is kept. */
static int refuse(void *user, double tau, const double y[4], int phase)
{
    (void)user;
    (void)y;
    (void)phase;
    return tau > 1.0 ? 77 : 0;
}

static void callback_stops_the_run(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    observe o;
    observe_init(&o);
    o.on_sample = refuse;
    observe_samples(&o, NULL, 0, 0.1, 0);
    sim_observer obs = observe_sim(&o);
    sim *s = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(s, 10.0, &obs), CAP_CANCELLED);
    assert_int_equal(o.err, 77);
    assert_true(sim_tau(s) < 2.0);
    sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(samples_match_stopping_runs), cmocka_unit_test(points_and_stuck_time),
        cmocka_unit_test(window_against_brute_force),  cmocka_unit_test(watching_changes_nothing),
        cmocka_unit_test(callback_stops_the_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
