/*
 * Periodic orbits and Floquet multipliers (core/floquet.c), each against an independent method:
 *
 * - the orbit found by Newton's method is a fixed point of the plain driver's map (tol 1e-13);
 * - the monodromy matrix equals central finite differences of the plain driver's K-period map
 *   at the orbit (tol 1e-14, d and d/2 Richardson-extrapolated) to 1e-6 or better, for Table 2
 *   PS2 (the defaults) at nu = 1.3 (slipping: reversals only), at nu = 1.3 with mu = 0.1
 *   (sticking twice a period), at nu = 2.8 with mu = 0.1 (stuck at the section itself), at
 *   nu = 0.01 (a complex pair of multipliers), with nu_p = 1.3, nu_m = 0.7 (the Jacobian jumps
 *   at theta' = 0), and the period-2 orbit at rho = 0.6, nu = 0.11388 (a complex pair);
 * - Liouville's formula on the slipping orbits: det M = exp(integral of tr A over the period)
 *   times the product of det S over the switches, the integral by Gauss-Legendre quadrature on
 *   the driver's steps and the det S from saltation_switch, none of it from the tangents;
 * - a sticking orbit has a multiplier 0 (det S = 0 at slip-to-stick), a slipping one none;
 * - Newton converges from the initial state itself to the orbit the long transient reaches,
 *   finds the least period of a fixed point of the K-period map (K = 3 on a period-1 orbit),
 *   and says CAP_NOCONV (orbit not claimed) where it cannot: K = 1 at the period-2 parameters.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "floquet.h"
#include "jacobian.h"
#include "linalg.h"
#include "model.h"
#include "params.h"
#include "saltation.h"
#include "sim.h"
#include "status.h"

static void set(capsule_params *p, const char *name, double v)
{
    assert_int_equal(params_set(p, params_find(name), v), CAP_OK);
}

typedef struct orbit_case {
    const char *name;
    double rho, nu, mu, nu_m;
    int K;
    int sticks; /* 1: a slip-to-stick in every period */
} orbit_case;

static const orbit_case cases[] = {
    {"slipping (nu 1.3)", 0.9, 1.3, 0.01, -1, 1, 0},
    {"sticking (mu 0.1)", 0.9, 1.3, 0.1, -1, 1, 1},
    {"stuck at section (nu 2.8, mu 0.1)", 0.9, 2.8, 0.1, -1, 1, 1},
    {"complex pair (nu 0.01)", 0.9, 0.01, 0.01, -1, 1, 0},
    {"nu+ 1.3, nu- 0.7", 0.9, 1.3, 0.01, 0.7, 1, 0},
    {"period 2 (rho 0.6, nu 0.11388)", 0.6, 0.113877551020408, 0.01, -1, 2, 0},
};
#define NCASES (sizeof cases / sizeof cases[0])

static void params_of(const orbit_case *c, capsule_params *p)
{
    params_default(p);
    set(p, "rho", c->rho);
    set(p, "nu", c->nu);
    set(p, "mu", c->mu);
    if (c->nu_m > 0)
        set(p, "nu_m", c->nu_m);
}

static const int idx[3] = {0, 1, 3};

/* The plain driver's map over K periods from the section tau = 0. */
static void plain_map(const capsule_params *p, int K, const double y[4], double tol, double out[3],
                      int *phase0)
{
    sim_options o;
    sim_options_default(&o);
    o.tol = tol;
    o.event_tol = 1e-14;
    sim *s = sim_new(p, &o);
    sim_set_state(s, 0.0, y);
    if (phase0)
        *phase0 = sim_phase(s);
    assert_int_equal(sim_advance_to(s, K * params_period(p), NULL), CAP_OK);
    double ye[4];
    sim_state(s, ye);
    for (int r = 0; r < 3; r++)
        out[r] = ye[idx[r]];
    sim_free(s);
}

static void solve(const orbit_case *c, capsule_params *p, floquet_result *r)
{
    floquet_config fc;
    floquet_config_default(&fc);
    fc.period = c->K;
    params_of(c, p);
    assert_int_equal(floquet_solve(p, &fc, NULL, r), CAP_OK);
    assert_true(r->residual <= fc.ftol);
    assert_int_equal(r->tangent_status, CAP_OK);
    assert_int_equal(r->period, c->K);
}

static void monodromy_against_differences(void **state)
{
    (void)state;
    for (size_t k = 0; k < NCASES; k++) {
        const orbit_case *c = &cases[k];
        capsule_params p;
        floquet_result r;
        solve(c, &p, &r);
        /* a fixed point of the plain driver */
        double z[3], fix = 0;
        int ph0;
        plain_map(&p, c->K, r.orbit, 1e-13, z, &ph0);
        for (int i = 0; i < 3; i++)
            fix = fmax(fix, fabs(z[i] - r.orbit[idx[i]]));
        assert_true(fix <= 1e-9);
        assert_int_equal(ph0, r.start_phase);
        /* M against central differences; a kick of X' at rest is one-sided in its second
         * derivatives (test_variational.c): O(d) extrapolation at a smaller d there */
        double err = 0;
        for (int j = 0; j < 3; j++) {
            int smooth = !(ph0 == PHASE_STICK && j == 2);
            double d = smooth ? 1e-4 : 1e-5, D[2][3];
            for (int q = 0; q < 2; q++) {
                double yp[4], ym[4], fp[3], fm[3], dq = d / (1 + q);
                memcpy(yp, r.orbit, sizeof yp);
                memcpy(ym, r.orbit, sizeof ym);
                yp[idx[j]] += dq;
                ym[idx[j]] -= dq;
                plain_map(&p, c->K, yp, 1e-14, fp, NULL);
                plain_map(&p, c->K, ym, 1e-14, fm, NULL);
                for (int i = 0; i < 3; i++)
                    D[q][i] = (fp[i] - fm[i]) / (2 * dq);
            }
            for (int i = 0; i < 3; i++) {
                double fd = smooth ? (4 * D[1][i] - D[0][i]) / 3 : 2 * D[1][i] - D[0][i];
                err = fmax(err, fabs(fd - r.M[3 * i + j]) / fmax(1.0, fabs(fd)));
            }
        }
        print_message("%-34s |M - FD| %.2g; multipliers %.6f%+.6fi, %.6f%+.6fi, %.3g%+.3gi\n",
                      c->name, err, r.re[0], r.im[0], r.re[1], r.im[1], r.re[2], r.im[2]);
        assert_true(err <= 1e-6);
        /* sorted by modulus; stable; what the leading one is */
        assert_true(r.mod[0] >= r.mod[1] && r.mod[1] >= r.mod[2]);
        assert_true(r.stable && r.mod[0] < 1);
        if (c->nu < 0.02 || c->K == 2) {
            assert_int_equal(r.kind, FLOQUET_COMPLEX);
            assert_true(r.im[0] > 0 && r.im[1] == -r.im[0] && r.re[1] == r.re[0]);
        } else {
            assert_int_equal(r.kind, FLOQUET_REAL_POS);
        }
        /* a multiplier 0 exactly when the orbit sticks */
        double det = linalg_det(3, r.M);
        if (c->sticks) {
            assert_true(r.mod[2] <= 1e-12 && fabs(det) <= 1e-14);
        } else {
            assert_true(r.mod[2] > 1e-4);
        }
    }
}

/* Liouville's formula across the switches: ln det Phi = the integral of tr A plus the sum of
 * ln |det S| over the saltation matrices. */

typedef struct liouville {
    const capsule_params *p;
    double trace;  /* integral of tr A */
    double logdet; /* sum of ln |det S| */
    int nev;
} liouville;

static double trace_at(const capsule_params *p, double t, const double y[4], int phase)
{
    double f[3], J[3][3];
    assert_int_equal(jacobian_field(p, t, y, phase, JACOBIAN_DAMP_SIGN, f, J, NULL), CAP_OK);
    return J[0][0] + J[1][1] + J[2][2];
}

static int on_step(void *user, const sim *s, double t0, double t1)
{
    /* 5-point Gauss-Legendre on the step, the state from the dense output */
    static const double x[5] = {-0.906179845938664, -0.538469310105683, 0.0, 0.538469310105683,
                                0.906179845938664};
    static const double w[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889,
                                0.478628670499366, 0.236926885056189};
    liouville *l = user;
    double h = 0.5 * (t1 - t0), sum = 0.0;
    for (int k = 0; k < 5; k++) {
        double t = t0 + h * (1.0 + x[k]), y[4];
        sim_dense(s, t, y);
        sum += w[k] * trace_at(l->p, t, y, sim_phase(s));
    }
    l->trace += h * sum;
    return 0;
}

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    liouville *l = user;
    double y[4], S[3][3];
    sim_state(s, y);
    assert_int_equal(saltation_switch(l->p, tau, y, from, to, S), CAP_OK);
    l->logdet += log(fabs(linalg_det(3, &S[0][0])));
    l->nev++;
    return 0;
}

static void liouville_formula(void **state)
{
    (void)state;
    for (size_t k = 0; k < NCASES; k++) {
        const orbit_case *c = &cases[k];
        if (c->sticks || c->nu_m > 0) /* det S = 0; a trace that jumps inside steps */
            continue;
        capsule_params p;
        floquet_result r;
        solve(c, &p, &r);
        sim_options o;
        sim_options_default(&o);
        o.tol = 1e-13;
        sim *s = sim_new(&p, &o);
        liouville l = {&p, 0, 0, 0};
        sim_observer obs = {&l, on_step, on_event};
        sim_set_state(s, 0.0, r.orbit);
        assert_int_equal(sim_advance_to(s, c->K * params_period(&p), &obs), CAP_OK);
        sim_free(s);
        double lhs = log(fabs(linalg_det(3, r.M))), rhs = l.trace + l.logdet;
        print_message("%-34s ln|det M| %.10f, integral tr A %.10f + sum ln|det S| %.10f (%d)\n",
                      c->name, lhs, l.trace, l.logdet, l.nev);
        assert_true(l.nev >= 2 && fabs(l.logdet) > 1e-3);
        assert_true(fabs(lhs - rhs) <= 1e-8 * fmax(1.0, fabs(rhs)));
    }
}

static void newton(void **state)
{
    (void)state;
    const orbit_case *c = &cases[0];
    capsule_params p;
    floquet_result far, near;
    solve(c, &p, &near);
    floquet_config fc;
    floquet_config_default(&fc);
    fc.transient = 0; /* from (pi/3, 0, 0, 0) itself */
    assert_int_equal(floquet_solve(&p, &fc, NULL, &far), CAP_OK);
    assert_true(far.iterations >= 2);
    for (int i = 0; i < 4; i++)
        if (i != 2)
            assert_true(fabs(far.orbit[i] - near.orbit[i]) <= 1e-8);
    assert_true(fabs(far.mod[0] - near.mod[0]) <= 1e-8);
    /* the orbit's switches: a reversal each way, listed in order within the period */
    assert_int_equal(near.nevents, 2);
    assert_true(near.ev[0].tau > 0 && near.ev[0].tau < near.ev[1].tau &&
                near.ev[1].tau < params_period(&p));
    assert_int_equal(near.ev[0].from, -near.ev[0].to);
    assert_true(near.progression > 0.03 && near.progression < 0.04);
    /* a period-1 orbit is a fixed point of the 3-period map too: its least period is found and
     * the multipliers are the 1-period ones */
    fc.period = 3;
    assert_int_equal(floquet_solve(&p, &fc, NULL, &far), CAP_OK);
    assert_int_equal(far.period, 1);
    assert_int_equal(near.period, 1);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(far.mod[k] - near.mod[k]) <= 1e-8);
    assert_int_equal(far.nevents, 2);
    fc.period = 1;
    /* too few iterations: no orbit is claimed */
    fc.max_iter = 1;
    fc.restarts = 0;
    assert_int_equal(floquet_solve(&p, &fc, NULL, &far), CAP_NOCONV);
    assert_true(far.residual > fc.ftol);
    /* K = 1 where the attractor has period 2 */
    orbit_case c2 = cases[NCASES - 1];
    c2.K = 1;
    params_of(&c2, &p);
    floquet_config_default(&fc);
    int st = floquet_solve(&p, &fc, NULL, &far);
    print_message("K = 1 at the period-2 parameters: %s, residual %.3g after %d restarts\n",
                  cap_status_name(st), far.residual, far.restarts);
    assert_int_equal(st, CAP_NOCONV);
    /* no stability analysis in the paper's Sign mode (no stick events to linearise) */
    p.friction = FRICTION_SIGN;
    assert_int_equal(floquet_solve(&p, &fc, NULL, &far), CAP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(monodromy_against_differences),
        cmocka_unit_test(liouville_formula),
        cmocka_unit_test(newton),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
