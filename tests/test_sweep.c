/* Sweeps: evenly spaced values with exact ends, results bit-identical whatever the thread
 * count (fresh and follow), follow mode starting each value from the previous final state. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "status.h"
#include "sweep.h"

static void config(sweep_config *c, int ic, int dir, int threads)
{
    memset(c, 0, sizeof *c);
    c->param = params_find("nu");
    c->from = 0.2;
    c->to = 2.0;
    c->steps = 7;
    c->ic = ic;
    c->direction = dir;
    c->threads = threads;
    analysis_config_default(&c->run);
    c->run.transient = 20;
    c->run.periods = 10;
}

static void same_points(const sweep_result *a, const sweep_result *b)
{
    assert_int_equal(a->n, b->n);
    for (size_t i = 0; i < a->n; i++) {
        const sweep_point *p = &a->pts[i], *q = &b->pts[i];
        assert_true(p->value == q->value && p->dir == q->dir);
        assert_memory_equal(&p->s.avg_progression, &q->s.avg_progression, sizeof(double));
        assert_memory_equal(p->final_state, q->final_state, sizeof p->final_state);
        assert_int_equal(p->npoincare, q->npoincare);
        assert_memory_equal(p->theta_poincare, q->theta_poincare,
                            (size_t)p->npoincare * sizeof(double));
    }
}

static void values_evenly_spaced_ends_exact(void **state)
{
    (void)state;
    assert_true(sweep_value(0.01, 5.1, 100, 0) == 0.01);
    assert_true(sweep_value(0.01, 5.1, 100, 99) == 5.1);
    assert_true(fabs(sweep_value(0.0, 1.0, 11, 3) - 0.3) < 1e-15);
    assert_true(sweep_value(2.0, 3.0, 1, 0) == 2.0);
}

static void thread_count_does_not_change_results(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    int ics[2] = {SWEEP_FRESH, SWEEP_FOLLOW};
    for (int k = 0; k < 2; k++) {
        sweep_config c1, c2;
        sweep_result r1, r2;
        config(&c1, ics[k], SWEEP_BOTH, 1);
        config(&c2, ics[k], SWEEP_BOTH, 2);
        assert_int_equal(sweep_run(&p, &c1, &r1, NULL, NULL), CAP_OK);
        assert_int_equal(sweep_run(&p, &c2, &r2, NULL, NULL), CAP_OK);
        assert_int_equal(r1.n, 14);
        same_points(&r1, &r2);
        sweep_result_free(&r1);
        sweep_result_free(&r2);
    }
}

static void fresh_points_equal_single_runs(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    sweep_config c;
    sweep_result r;
    config(&c, SWEEP_FRESH, SWEEP_UP, 2);
    assert_int_equal(sweep_run(&p, &c, &r, NULL, NULL), CAP_OK);
    capsule_params q = p;
    params_set(&q, c.param, r.pts[3].value);
    steady_summary s;
    analysis_run(&q, &c.run, NULL, &s, NULL);
    assert_memory_equal(&s.avg_progression, &r.pts[3].s.avg_progression, sizeof(double));
    analysis_summary_free(&s);
    sweep_result_free(&r);
}

static void follow_starts_from_previous_state(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    sweep_config c;
    sweep_result r;
    config(&c, SWEEP_FOLLOW, SWEEP_UP, 1);
    assert_int_equal(sweep_run(&p, &c, &r, NULL, NULL), CAP_OK);
    /* point 2 must equal a run at its value started from point 1's final state */
    capsule_params q = p;
    params_set(&q, c.param, r.pts[2].value);
    steady_summary s;
    analysis_run(&q, &c.run, r.pts[1].final_state, &s, NULL);
    assert_memory_equal(s.final_state, r.pts[2].final_state, sizeof s.final_state);
    /* and not a fresh run (the test can fail) */
    steady_summary f;
    analysis_run(&q, &c.run, NULL, &f, NULL);
    assert_true(memcmp(f.final_state, r.pts[2].final_state, sizeof f.final_state) != 0);
    analysis_summary_free(&s);
    analysis_summary_free(&f);
    sweep_result_free(&r);
}

static int cancel_after_two(void *user, size_t index, size_t done, size_t total)
{
    (void)user;
    (void)index;
    (void)total;
    return done >= 2;
}

static void cancel_stops(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    sweep_config c;
    sweep_result r;
    config(&c, SWEEP_FRESH, SWEEP_UP, 1);
    assert_int_equal(sweep_run(&p, &c, &r, cancel_after_two, NULL), CAP_CANCELLED);
    int done = 0;
    for (size_t i = 0; i < r.n; i++)
        done += r.pts[i].done;
    assert_int_equal(done, 2);
    sweep_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(values_evenly_spaced_ends_exact),
        cmocka_unit_test(thread_count_does_not_change_results),
        cmocka_unit_test(fresh_points_equal_single_runs),
        cmocka_unit_test(follow_starts_from_previous_state),
        cmocka_unit_test(cancel_stops),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
