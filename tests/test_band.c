/* A stuck step whose band functions are positive at both ends can hide a brief slip inside it
 * (the holding force leaves the friction band and comes back within one long step). At
 * Table 2 PS2, rho = 0.72105, nu = 1.34947 (a point of the 20 x 20 map) every period has a
 * slip of 0.06 T inside a stuck interval; at tol 5e-12 the steps fell so that the end test
 * missed it, and the average progression was off by 9e-4 relative. Independent check: the
 * same periods at tol 1e-13 and 1e-11 (other step sequences) have the same events. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "analysis.h"
#include "sim.h"
#include "status.h"

typedef struct count {
    double from, to;
    int n;
} count;

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)from;
    (void)to;
    count *c = user;
    c->n += tau > c->from && tau < c->to;
    return 0;
}

static int events_in_at(double rho, double nu, double tol, double *avg)
{
    capsule_params p;
    params_default(&p);
    assert_int_equal(params_set(&p, params_find("rho"), rho), CAP_OK);
    assert_int_equal(params_set(&p, params_find("nu"), nu), CAP_OK);
    sim_options o;
    sim_options_default(&o);
    o.tol = tol;
    sim *s = sim_new(&p, &o);
    assert_non_null(s);
    double T = params_period(&p), y0[4], y1[4];
    count c = {50 * T, 70 * T, 0};
    sim_observer ob = {&c, NULL, on_event};
    assert_int_equal(sim_advance_to(s, 50 * T, &ob), CAP_OK);
    sim_state(s, y0);
    assert_int_equal(sim_advance_to(s, 70 * T, &ob), CAP_OK);
    sim_state(s, y1);
    *avg = (y1[2] - y0[2]) / 20;
    sim_free(s);
    return c.n;
}

static int events_in(double tol, double *avg)
{
    return events_in_at(0.72105263157894739, 1.3494736842105262, tol, avg);
}

static void brief_slip_inside_a_stuck_step(void **state)
{
    (void)state;
    double a13, a11, a5;
    int n13 = events_in(1e-13, &a13), n11 = events_in(1e-11, &a11), n5 = events_in(5e-12, &a5);
    print_message("events in 20 periods: %d (tol 1e-13), %d (1e-11), %d (5e-12)\n", n13, n11, n5);
    assert_int_equal(n13, 6 * 20);
    assert_int_equal(n11, n13);
    assert_int_equal(n5, n13);
    assert_true(fabs(a5 / a13 - 1) < 1e-8);
    assert_true(fabs(a11 / a13 - 1) < 1e-8);
}

/* Table 2 PS1 at rho = 0.7447: a slip of 0.036 (1% of T) inside a stuck interval of 0.44. Three
 * looks inside each stuck step (every quarter) fell beside it at tol 5e-12 and lost it every
 * period; the cubic model of the band margin over the step finds its dip wherever it falls.
 * The same 20 periods at every tolerance from 1e-9 to 1e-14 (other step sequences, other
 * places of the dip within a step) have the same six events a period. */
static void short_slip_between_the_looks(void **state)
{
    (void)state;
    const double tols[] = {1e-9, 1e-10, 1e-11, 5e-12, 1e-12, 1e-13, 1e-14};
    double ref, a;
    int n = events_in_at(0.7447, 0.8, 1e-14, &ref);
    assert_int_equal(n, 6 * 20);
    for (size_t k = 0; k < sizeof tols / sizeof tols[0]; k++) {
        int m = events_in_at(0.7447, 0.8, tols[k], &a);
        if (m != n)
            fail_msg("tol %g: %d events in 20 periods, %d at tol 1e-14", tols[k], m, n);
        assert_true(fabs(a / ref - 1) < 1e-5 * (1e4 * tols[k] > 1 ? 1e4 * tols[k] : 1));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(brief_slip_inside_a_stuck_step),
        cmocka_unit_test(short_slip_between_the_looks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
