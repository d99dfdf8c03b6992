/*
 * What the explorer's status line says of the motion, without a terminal (app/tui/tui_motion.h,
 * issue 23.1): the record's convergence test decides when the run has settled exactly as the
 * transient of capsule run does (the same detector on the same Poincare points: the same period
 * and the same cycle as analysis_run), a run that is settling says "settling" with its
 * residual and never "no period", the period, multiplier and attractor come from the stability
 * job's one answer (capsule stability's |mu_1|), a chaotic run says "no period" only once the
 * test has given up, and friction = sign gives capsule run's least period and says why it has
 * no multiplier.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "analysis.h"
#include "params.h"
#include "sim.h"
#include "status.h"
#include "tui_motion.h"
#include "tui_record.h"
#include "tui_stab.h"

static void set(capsule_params *p, const char *name, double v)
{
    assert_int_equal(params_set(p, params_find(name), v), CAP_OK);
}

/* One period at a time as the explorer runs it; after each, the motion with no stability job
 * answered yet. Returns the period at which the record first said it had settled (0: never in
 * `periods`); every text on the way is checked against the verdict. */
static int settle(const capsule_params *p, int periods, tui_record *r, sim **sp, tui_stats *st)
{
    sim_options o;
    sim_options_default(&o);
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    double y[4];
    sim_state(s, y);
    r->conv_tol = 10 * o.tol;
    tui_record_reset(r, p, 0.0, y, sim_phase(s));
    sim_observer obs = {r, tui_record_on_step, NULL};
    double T = params_period(p), last_res = HUGE_VAL;
    int at = 0;
    tui_stability none;
    memset(&none, 0, sizeof none);
    none.multiplier = none.lyapunov = NAN;
    for (int n = 1; n <= periods; n++) {
        assert_int_equal(sim_advance_to(s, n * T, &obs), CAP_OK);
        tui_record_stats(r, st);
        tui_motion m;
        tui_motion_of(st, &none, p->friction, 0, &m);
        char full[128], compact[64];
        tui_motion_text(&m, 0, 1, full, sizeof full);
        tui_motion_text(&m, 1, 0, compact, sizeof compact);
        if (strlen(compact) > TUI_MOTION_COMPACT)
            print_message("too long: [%s]\n", compact);
        assert_true(strlen(compact) <= TUI_MOTION_COMPACT);
        if (st->settling) {
            assert_int_equal(m.state, TMO_SETTLING);
            assert_non_null(strstr(full, "settling"));
            assert_null(strstr(full, "no period"));
            assert_null(strstr(compact, "no period"));
            if (isfinite(st->residual))
                last_res = st->residual;
        } else if (!at) {
            at = n;
            print_message("settled at %d: %s (last residual while settling %.2g)\n", n, full,
                          last_res);
        }
    }
    *sp = s;
    return at;
}

/* capsule run's transient on the same Poincare points (its detector at the record's tol), and
 * the least period of the `periods` recorded after it */
static int cli_run_period(const capsule_params *p, double tol, int periods, int *used, int *cycle)
{
    run_config rc;
    analysis_config_default(&rc);
    rc.converge = 1;
    rc.conv_tol = tol;
    rc.samples = 0;
    rc.periods = periods;
    steady_summary sum;
    assert_int_equal(analysis_run(p, &rc, NULL, &sum, NULL), CAP_OK);
    *used = sum.transient_used;
    *cycle = sum.cycle;
    int per = sum.period;
    analysis_summary_free(&sum);
    return per;
}

static void cli_transient(const capsule_params *p, double tol, int *used, int *cycle)
{
    cli_run_period(p, tol, 1, used, cycle);
}

static void settling_then_settled(void **state)
{
    (void)state;
    /* Table 2 PS2 at nu = 0.1 from pi/3: the mirror image P1-, settling for about 108 periods */
    capsule_params p;
    params_default(&p);
    set(&p, "nu", 0.1);
    static tui_record r;
    sim *s;
    tui_stats st;
    int at = settle(&p, 160, &r, &s, &st);
    /* capsule run's transient on the same Poincare points: the same period and cycle */
    int used, cycle;
    cli_transient(&p, r.conv_tol, &used, &cycle);
    print_message("analysis_run: transient %d, cycle %d; the record: %d, cycle %d\n", used, cycle,
                  at, st.period);
    assert_int_equal(at, used);
    assert_int_equal(st.period, cycle);
    assert_true(st.converged && st.eta == 0);
    /* the job's answer: one source for the period, the multiplier and the name */
    sim_options o;
    sim_options_default(&o);
    tui_stability b;
    tui_stab_compute(&p, &o, tui_record_pc(&r, 0), st.period, NULL, NULL, &b);
    tui_motion m;
    tui_motion_of(&st, &b, p.friction, 0, &m);
    char full[128];
    tui_motion_text(&m, 0, 1, full, sizeof full);
    print_message("%s\n", full);
    assert_int_equal(m.state, TMO_PERIODIC);
    assert_int_equal(m.period, 1); /* the least period, not the detector's cycle of 4 */
    assert_string_equal(m.attractor, "P1-");
    assert_true(fabs(m.multiplier - 0.803594) < 5e-6); /* capsule basins: max |mu| 0.803594 */
    assert_non_null(strstr(full, "P1- ← · period-1 · |μ₁| 0.8036 stable"));
    sim_free(s);
}

static void chaotic_and_sign(void **state)
{
    (void)state;
    /* issue 11's chaotic case: settling until the fixed 100 periods, then no period */
    capsule_params p;
    params_default(&p);
    set(&p, "rho", 0.542857);
    set(&p, "nu", 0.113878);
    static tui_record r;
    sim *s;
    tui_stats st;
    int at = settle(&p, 130, &r, &s, &st), used, cycle;
    cli_transient(&p, r.conv_tol, &used, &cycle);
    print_message("analysis_run gives up at %d, the record at %d\n", used, at);
    assert_true(at >= 100 && at == used && cycle == 0);
    assert_false(st.converged);
    tui_stability none;
    memset(&none, 0, sizeof none);
    none.multiplier = none.lyapunov = NAN;
    tui_motion m;
    tui_motion_of(&st, &none, p.friction, 0, &m);
    char full[128];
    tui_motion_text(&m, 0, 1, full, sizeof full);
    assert_int_equal(m.state, TMO_NOPERIOD);
    assert_non_null(strstr(full, "no period ≤ 32"));
    /* the job's exponent */
    none.known = 1;
    none.lyapunov = 0.03;
    none.chaotic = 1;
    tui_motion_of(&st, &none, p.friction, 0, &m);
    tui_motion_text(&m, 0, 0, full, sizeof full);
    assert_string_equal(full, "no period <= 32 · lambda1 +0.0300 chaotic");
    sim_free(s);
    /* friction = sign: the least period, as capsule run names it (not the cycle the map
     * converged to: at nu = 0.8 a 7-cycle or 9-cycle of a period-1 orbit), and why there is
     * no multiplier */
    static const double nus[] = {1.3, 0.8};
    for (int i = 0; i < 2; i++) {
        params_default(&p);
        set(&p, "nu", nus[i]);
        p.friction = FRICTION_SIGN;
        at = settle(&p, 200, &r, &s, &st);
        assert_true(at > 0);
        int least = cli_run_period(&p, r.conv_tol, 100, &used, &cycle);
        none.known = 1;
        tui_motion_of(&st, &none, p.friction, 0, &m);
        tui_motion_text(&m, 0, 1, full, sizeof full);
        print_message(
            "sign, nu = %g: %s (the record's cycle %d; capsule run: %d-cycle, period %d)\n", nus[i],
            full, st.period, cycle, least);
        assert_int_equal(m.state, TMO_NOLIN);
        assert_int_equal(least, 1);
        assert_int_equal(m.period, least);
        assert_non_null(strstr(full, "period-1 · no |μ₁|: friction = sign"));
        sim_free(s);
    }
}

/* The status line's power and cost of transport (issue 25: the explorer's status): once the run
 * has settled, the record's account of its last whole period is capsule run's energy per period
 * of the steady state (Table 1 PS1 at nu = 1.3: 0.414 W, COT 3.78), and there is none before a
 * whole period since the start. */
static void energy_of_the_last_period(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    set(&p, "nu", 1.3);
    static tui_record r;
    sim *s;
    tui_stats st;
    int at = settle(&p, 1, &r, &s, &st);
    (void)at;
    assert_false(st.energy.valid); /* one period closed: it may be part of one after a change */
    sim_free(s);
    settle(&p, 150, &r, &s, &st);
    assert_true(st.energy.valid && st.energy.periods == 1);
    run_config rc;
    analysis_config_default(&rc);
    rc.converge = 1;
    rc.conv_tol = r.conv_tol;
    rc.samples = 0;
    rc.periods = 1;
    steady_summary sum;
    assert_int_equal(analysis_run(&p, &rc, NULL, &sum, NULL), CAP_OK);
    assert_true(sum.energy.valid);
    print_message("record: %.10g W, COT %.10g; capsule run: %.10g W, COT %.10g\n",
                  st.energy.power_W, st.energy.cost, sum.energy.power_W, sum.energy.cost);
    assert_true(fabs(st.energy.W_in - sum.energy.W_in) < 1e-7 * sum.energy.W_in);
    assert_true(fabs(st.energy.W_fric - sum.energy.W_fric) < 1e-7 * sum.energy.W_in);
    assert_true(fabs(st.energy.cost - sum.energy.cost) < 1e-6 * sum.energy.cost);
    analysis_summary_free(&sum);
    sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(energy_of_the_last_period),
        cmocka_unit_test(settling_then_settled),
        cmocka_unit_test(chaotic_and_sign),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
