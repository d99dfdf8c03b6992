/*
 * Timelines (core/timeline.c): kept sorted, copied, the parameters after a prefix; playback
 * applies each change at its tau exactly, piece by piece gives the same bits as in one go,
 * and the result equals a run that makes the same changes by hand at the same grid points.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "sim.h"
#include "status.h"
#include "timeline.h"

static void storage(void **state)
{
    (void)state;
    timeline t, c;
    timeline_init(&t);
    timeline_init(&c);
    int rho = params_find("rho"), h = params_find("h");
    assert_int_equal(timeline_add(&t, 5, rho, 0.5), CAP_OK);
    assert_int_equal(timeline_add(&t, 1, h, 1.1), CAP_OK);
    assert_int_equal(timeline_add(&t, 5, h, 1.3), CAP_OK);
    assert_int_equal(timeline_add(&t, -1, h, 1.3), CAP_EINVAL);
    assert_int_equal(timeline_add(&t, NAN, h, 1.3), CAP_EINVAL);
    assert_int_equal(timeline_add(&t, 2, 999, 1.3), CAP_EINVAL);
    assert_int_equal(t.n, 3);
    assert_true(t.entries[0].tau == 1 && t.entries[1].param == rho && t.entries[2].param == h);
    assert_int_equal(timeline_copy(&c, &t), CAP_OK);
    assert_int_equal(c.n, 3);
    assert_memory_equal(c.entries, t.entries, 3 * sizeof *t.entries);
    assert_true(c.entries != t.entries);
    assert_true(timeline_last_tau(&t, 4.9) == 1 && timeline_last_tau(&t, 5) == 5);
    assert_true(timeline_last_tau(&t, 0.5) == 0);
    capsule_params p0, p;
    params_default(&p0);
    timeline_final_params(&t, &p0, 3, &p);
    assert_true(p.h == 1.1 && p.rho == p0.rho);
    timeline_final_params(&t, &p0, HUGE_VAL, &p);
    assert_true(p.h == 1.3 && p.rho == 0.5);
    timeline_free(&t);
    timeline_free(&c);
    assert_int_equal(t.n, 0);
    assert_null(t.entries);
}

/* Changes at grid points of the live run, as the explorer records them. */
static void record(timeline *t, capsule_params *p, double *tau_end, double ylive[4])
{
    static const struct {
        double tau;
        const char *name;
        double v;
    } ch[] = {{2.0, "rho", 0.8}, {5.5, "Omega", 8.0}, {5.5, "mu", 0.05}, {9.0, "normal_force", 1}};
    params_default(p);
    sim *live = sim_new(p, NULL);
    for (size_t i = 0; i < sizeof ch / sizeof ch[0]; i++) {
        while (sim_tau(live) < ch[i].tau)
            assert_int_equal(sim_advance_quantum(live, NULL), 0);
        int k = params_find(ch[i].name);
        assert_int_equal(timeline_change(live, k, ch[i].v), CAP_OK);
        assert_int_equal(timeline_add(t, sim_tau(live), k, ch[i].v), CAP_OK);
    }
    while (sim_tau(live) < 14.0)
        assert_int_equal(sim_advance_quantum(live, NULL), 0);
    *tau_end = sim_tau(live);
    sim_state(live, ylive);
    sim_free(live);
}

static void playback(void **state)
{
    (void)state;
    timeline t;
    timeline_init(&t);
    capsule_params p;
    double tau_end, ylive[4], y[4];
    record(&t, &p, &tau_end, ylive);
    /* in one go */
    sim *s = sim_new(&p, NULL);
    size_t next = 0;
    assert_int_equal(timeline_play(&t, &next, s, tau_end, NULL), CAP_OK);
    assert_int_equal(next, t.n);
    assert_true(sim_tau(s) == tau_end);
    sim_state(s, y);
    assert_memory_equal(y, ylive, sizeof y);
    capsule_params fin;
    timeline_final_params(&t, &p, tau_end, &fin);
    assert_memory_equal(sim_params(s), &fin, sizeof fin);
    sim_free(s);
    /* piece by piece, as the explorer's frames do: each change lands at its tau */
    s = sim_new(&p, NULL);
    next = 0;
    while (sim_tau(s) < tau_end) {
        size_t before = next;
        assert_int_equal(timeline_play_step(&t, &next, s, NULL), CAP_OK);
        if (next != before)
            assert_true(sim_tau(s) == t.entries[next - 1].tau);
    }
    sim_state(s, y);
    assert_memory_equal(y, ylive, sizeof y);
    sim_free(s);
    /* a timeline started late applies the changes it has passed at once */
    s = sim_new(&p, NULL);
    assert_int_equal(sim_advance_to(s, 6.0, NULL), CAP_OK);
    next = 0;
    assert_int_equal(timeline_play(&t, &next, s, 6.5, NULL), CAP_OK);
    assert_int_equal(next, 3);
    assert_true(sim_params(s)->mu_p == 0.05 && sim_params(s)->rho == 0.8);
    assert_int_equal(timeline_change(s, params_find("rho"), -1), CAP_EINVAL);
    sim_free(s);
    timeline_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(storage),
        cmocka_unit_test(playback),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
