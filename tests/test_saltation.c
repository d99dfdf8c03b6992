/*
 * Saltation matrices (core/saltation.c). The algebra: S leaves vectors tangent to the surface
 * alone and maps f- to f+ up to the dg/dtau term; the X' row vanishes for slip to stick; the
 * fields agree at a stick-to-slip edge, so S = I there. The brute-force check: with the
 * event driver (sim_new/sim_set_state/sim_advance_to) integrate a short arc across one event
 * of each kind (slip to stick, stick to slip, reversal) from perturbed starts; the central
 * difference of that flow map must equal Phi_after S Phi_before, the Phis from the
 * variational flow of each phase (jacobian_flow_rhs with the 13-dimensional DOP853 at a
 * fixed small step), and must differ from Phi_after Phi_before (without S). Six parameter
 * sets: PS3 (stick-slip) and PS2 at nu = 1.3 (reversals), each with the paper's and the rigid
 * normal force and with anisotropic friction and damping; with nu_p != nu_m the arcs also
 * cross theta' = 0, where the Jacobian jumps but S = I (the Phis cut their steps there). The
 * driver runs at tol 1e-14: differencing its map at d = 1e-5 divides its error by d, and
 * where theta' = 0 is crossed inside a step that error is not smooth in the start.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jacobian.h"
#include "linalg.h"
#include "model.h"
#include "params.h"
#include "saltation.h"
#include "sim.h"
#include "status.h"
#include "stepper.h"

static double urand(double a, double b)
{
    return a + (b - a) * rand() / (double)RAND_MAX;
}

static void algebra(void **state)
{
    (void)state;
    srand(41);
    for (int t = 0; t < 500; t++) {
        double fm[3], fp[3], grad[3], gt = t % 2 ? urand(-1, 1) : 0.0, S[3][3];
        for (int i = 0; i < 3; i++) {
            fm[i] = urand(-2, 2);
            fp[i] = urand(-2, 2);
            grad[i] = urand(-1, 1);
        }
        double den = grad[0] * fm[0] + grad[1] * fm[1] + grad[2] * fm[2] + gt;
        if (fabs(den) < 1e-2)
            continue;
        assert_int_equal(saltation_matrix(fm, fp, grad, gt, S), CAP_OK);
        /* w tangent to the surface (grad . w = 0) is left alone */
        double a[3] = {urand(-1, 1), urand(-1, 1), urand(-1, 1)}, w[3], gw = 0, gg = 0;
        for (int i = 0; i < 3; i++) {
            gw += grad[i] * a[i];
            gg += grad[i] * grad[i];
        }
        for (int i = 0; i < 3; i++)
            w[i] = a[i] - gw / gg * grad[i];
        double Sw[3], Sf[3];
        linalg_mul_vec(3, &S[0][0], w, Sw);
        linalg_mul_vec(3, &S[0][0], fm, Sf);
        for (int i = 0; i < 3; i++) {
            assert_true(fabs(Sw[i] - w[i]) <= 1e-13);
            /* S f- = f+ - (f+ - f-) dg/dtau / (grad . f- + dg/dtau) */
            double want = fp[i] - (fp[i] - fm[i]) * gt / den;
            assert_true(fabs(Sf[i] - want) <= 1e-12 * (1 + fabs(want)));
        }
    }
    /* tangential crossing: no saltation matrix */
    double fm[3] = {1, 0, 0}, fp[3] = {0, 1, 0}, grad[3] = {0, 0, 1}, S[3][3];
    assert_int_equal(saltation_matrix(fm, fp, grad, 0.0, S), CAP_GRAZING);
    assert_true(S[0][0] == 1 && S[1][1] == 1 && S[2][2] == 1 && S[0][2] == 0);
}

static void ps3(capsule_params *p)
{
    params_default(p);
    assert_int_equal(params_set(p, params_find("rho"), 1.2), CAP_OK);
    assert_int_equal(params_set(p, params_find("nu"), 0.6), CAP_OK);
    assert_int_equal(params_set(p, params_find("h"), 0.5), CAP_OK);
    assert_int_equal(params_set(p, params_find("omega"), 0.314), CAP_OK);
    assert_int_equal(params_set(p, params_find("m"), 0.05), CAP_OK);
    assert_int_equal(params_set(p, params_find("lambda"), 10), CAP_OK);
}

static void slip_to_stick_and_edges(void **state)
{
    (void)state;
    capsule_params p;
    ps3(&p);
    srand(43);
    int edges = 0;
    for (int t = 0; t < 200; t++) {
        double y[4] = {urand(-1, 1), urand(-0.5, 0.5), 0, 0}, tau = urand(0, 20), S[3][3];
        /* slip to stick: the X' row is zero and S maps the slip field onto the stuck one */
        for (int from = -1; from <= 1; from += 2) {
            double fm[3], fp[3], J[3][3], Sf[3];
            if (saltation_switch(&p, tau, y, from, PHASE_STICK, S) != CAP_OK)
                continue;
            assert_true(S[2][0] == 0.0 && S[2][1] == 0.0 && S[2][2] == 0.0);
            jacobian_field(&p, tau, y, from, JACOBIAN_DAMP_SIGN, fm, J, NULL);
            jacobian_field(&p, tau, y, PHASE_STICK, JACOBIAN_DAMP_SIGN, fp, J, NULL);
            linalg_mul_vec(3, &S[0][0], fm, Sf);
            for (int i = 0; i < 3; i++)
                assert_true(fabs(Sf[i] - fp[i]) <= 1e-12 * (1 + fabs(fp[i])));
        }
        /* stick to slip on the band edge (found by bisection in theta'): S = I */
        for (int kind = JACOBIAN_SW_LO; kind <= JACOBIAN_SW_HI; kind++) {
            double a = -3, b = 3, g, grad[3], ga, ye[4];
            memcpy(ye, y, sizeof ye);
            ye[1] = a;
            jacobian_switch_grad(&p, tau, ye, kind, &ga, grad, NULL);
            ye[1] = b;
            jacobian_switch_grad(&p, tau, ye, kind, &g, grad, NULL);
            if ((ga > 0) == (g > 0))
                continue;
            for (int it = 0; it < 200; it++) {
                ye[1] = 0.5 * (a + b);
                jacobian_switch_grad(&p, tau, ye, kind, &g, grad, NULL);
                if ((g > 0) == (ga > 0))
                    a = ye[1];
                else
                    b = ye[1];
            }
            int to = kind == JACOBIAN_SW_HI ? PHASE_FWD : PHASE_BWD;
            if (saltation_switch(&p, tau, ye, PHASE_STICK, to, S) != CAP_OK)
                continue;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    assert_true(fabs(S[i][j] - (i == j)) <= 1e-9);
            edges++;
        }
    }
    assert_true(edges > 20);
    double y[4] = {0.1, 0.2, 0, 0}, S[3][3];
    assert_int_equal(saltation_switch(&p, 0, y, 1, 1, S), CAP_EINVAL);
    p.friction = FRICTION_SIGN;
    assert_int_equal(saltation_switch(&p, 0, y, 1, 0, S), CAP_EINVAL);
    assert_int_equal(saltation_switch(&p, 0, y, 1, -1, S), CAP_OK);
}

/* Brute force across one event of the driver. */

typedef struct flow_ctx {
    const capsule_params *p;
    int phase, damp;
} flow_ctx;

static int flow(void *vc, double t, const double *y, double *dydt)
{
    const flow_ctx *c = vc;
    return jacobian_flow_rhs(c->p, t, y, c->phase, c->damp, 3, dydt);
}

/* The fundamental matrix (row-major) of the reduced state of one phase's field from (ta, ya)
 * to tb, by the variational flow with DOP853 at a fixed step of at most 0.004. With
 * nu_p != nu_m the field's derivative jumps where theta' = 0 (the field itself is continuous,
 * so S = I there): a step that crosses it is cut at the crossing (by bisection), and each step
 * uses the Jacobian of its own side, or the fixed-step solution would lose its order there. */
static void phase_flow(const capsule_params *p, int phase, double ta, const double ya[4], double tb,
                       double Phi[9])
{
    flow_ctx c = {p, phase, JACOBIAN_DAMP_SIGN};
    double y[13] = {0}, f[13], y1[13], err[13];
    stepper_work w;
    assert_int_equal(stepper_work_init(&w, 13), CAP_OK);
    memcpy(y, ya, 4 * sizeof y[0]);
    for (int j = 0; j < 3; j++)
        y[4 + 3 * j + j] = 1.0;
    double h0 = (tb - ta) / ceil((tb - ta) / 0.004), t = ta;
    while (t < tb) {
        double h = fmin(h0, tb - t);
        if (tb - t - h < 1e-12)
            h = tb - t;
        c.damp = jacobian_damping_side(p, t, y, phase);
        assert_int_equal(flow(&c, t, y, f), CAP_OK);
        assert_int_equal(stepper_dop853.step(&w, flow, &c, t, y, f, h, y1, err), CAP_OK);
        int side = c.damp == JACOBIAN_DAMP_P ? 1 : -1;
        if (p->nu_p != p->nu_m && side * y1[1] < 0) {
            double a = 0, b = h;
            for (int it = 0; it < 60; it++) {
                double m = 0.5 * (a + b);
                assert_int_equal(stepper_dop853.step(&w, flow, &c, t, y, f, m, y1, err), CAP_OK);
                if (side * y1[1] >= 0)
                    a = m;
                else
                    b = m;
            }
            h = b;
            assert_int_equal(stepper_dop853.step(&w, flow, &c, t, y, f, h, y1, err), CAP_OK);
        }
        memcpy(y, y1, sizeof y);
        t = h == tb - t ? tb : t + h;
    }
    for (int r = 0; r < 3; r++)
        for (int j = 0; j < 3; j++)
            Phi[r * 3 + j] = y[4 + 3 * j + r];
}

typedef struct ev_log {
    int n;
    double tau[64];
    int from[64], to[64];
    double y[64][4];
} ev_log;

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    ev_log *l = user;
    if (l->n < 64) {
        l->tau[l->n] = tau;
        l->from[l->n] = from;
        l->to[l->n] = to;
        sim_state(s, l->y[l->n]);
    }
    l->n++;
    return 0;
}

static void options(sim_options *o)
{
    sim_options_default(o);
    o->tol = 1e-14; /* the driver's map is differenced: its noise must stay far below d */
    o->event_tol = 1e-14;
}

/* The reduced state at tb from (ta, y) by the driver; the events on the way go to l. */
static void driver_map(sim *s, double ta, const double y[4], double tb, ev_log *l, double out[3])
{
    sim_observer obs = {l, NULL, on_event};
    double ye[4];
    l->n = 0;
    sim_set_state(s, ta, y);
    assert_int_equal(sim_advance_to(s, tb, &obs), CAP_OK);
    sim_state(s, ye);
    out[0] = ye[0];
    out[1] = ye[1];
    out[2] = ye[3];
}

/* Check the event k of the run from the preset's start: returns the kind (0 slip to stick,
 * 1 stick to slip, 2 reversal) or -1 if the arc around it was not usable. */
static int check_event(const capsule_params *p, const ev_log *all, int k, double *err)
{
    const int idx[3] = {0, 1, 3};
    sim_options o;
    options(&o);
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    double te = all->tau[k], tprev = k ? all->tau[k - 1] : 0.0;
    double tnext = all->tau[k + 1];
    double t0 = te - 0.4 * (te - tprev), t1 = te + 0.4 * (tnext - te), y0[4];
    int A = all->from[k], B = all->to[k];
    assert_int_equal(sim_advance_to(s, t0, NULL), CAP_OK);
    sim_state(s, y0);
    if (sim_phase(s) != A) {
        sim_free(s);
        return -1;
    }
    ev_log l;
    double base[3];
    driver_map(s, t0, y0, t1, &l, base);
    if (l.n != 1 || l.from[0] != A || l.to[0] != B) {
        sim_free(s);
        return -1;
    }
    double tev = l.tau[0], yev[4], S[3][3], Pb[9], Pa[9], M[9], M0[9];
    memcpy(yev, l.y[0], sizeof yev);
    assert_int_equal(saltation_switch(p, tev, yev, A, B, S), CAP_OK);
    phase_flow(p, A, t0, y0, tev, Pb);
    phase_flow(p, B, tev, yev, t1, Pa);
    linalg_mul(3, &S[0][0], Pb, M);
    linalg_mul(3, Pa, M, M);
    linalg_mul(3, Pa, Pb, M0);
    int ncol = A == PHASE_STICK ? 2 : 3; /* a stuck start has X' = 0: no X' perturbation */
    double e = 0, dS = 0, d = 1e-5;
    for (int j = 0; j < ncol; j++) {
        /* central differences at d and d/2, Richardson-extrapolated: error O(d^4) */
        double D[2][3];
        for (int q = 0; q < 2; q++) {
            double yp[4], ym[4], fp[3], fm[3], dq = d / (1 + q);
            memcpy(yp, y0, sizeof yp);
            memcpy(ym, y0, sizeof ym);
            yp[idx[j]] += dq;
            ym[idx[j]] -= dq;
            driver_map(s, t0, yp, t1, &l, fp);
            assert_true(l.n == 1 && l.from[0] == A && l.to[0] == B);
            driver_map(s, t0, ym, t1, &l, fm);
            assert_true(l.n == 1 && l.from[0] == A && l.to[0] == B);
            for (int r = 0; r < 3; r++)
                D[q][r] = (fp[r] - fm[r]) / (2 * dq);
        }
        for (int r = 0; r < 3; r++) {
            double fd = (4 * D[1][r] - D[0][r]) / 3;
            e = fmax(e, fabs(fd - M[r * 3 + j]) / fmax(1.0, fabs(fd)));
            dS = fmax(dS, fabs(fd - M0[r * 3 + j]) / fmax(1.0, fabs(fd)));
        }
    }
    sim_free(s);
    int kind = B == PHASE_STICK ? 0 : A == PHASE_STICK ? 1 : 2;
    static const char *names[] = {"slip->stick", "stick->slip", "reversal"};
    print_message("%-11s %+d->%+d at tau %8.4f: |FD - Pa S Pb| %.2g, without S %.2g\n", names[kind],
                  A, B, tev, e, dS);
    /* at stick to slip the fields agree (S = I): the check is the flows' composition */
    assert_true(kind == 1 || dS > 1e-3);
    *err = e;
    return kind;
}

static void brute_force_across_events(void **state)
{
    (void)state;
    int seen[3] = {0};
    double worst = 0;
    for (int variant = 0; variant < 6; variant++) {
        capsule_params p;
        if (variant < 3) {
            ps3(&p);
        } else {
            params_default(&p); /* Table 2 PS2 at nu = 1.3: reversals */
            assert_int_equal(params_set(&p, params_find("nu"), 1.3), CAP_OK);
        }
        if (variant % 3 == 1)
            p.normal_force = NORMAL_RIGID;
        if (variant % 3 == 2) {
            p.mu_p = 1.3 * p.mu_p;
            p.mu_m = 0.8 * p.mu_m;
            p.nu_m = 0.8 * p.nu_p;
        }
        sim_options o;
        options(&o);
        sim *s = sim_new(&p, &o);
        ev_log all = {0};
        sim_observer obs = {&all, NULL, on_event};
        assert_int_equal(sim_advance_to(s, 3 * params_period(&p), &obs), CAP_OK);
        sim_free(s);
        assert_true(all.n >= 3);
        int done[3] = {0};
        for (int k = 0; k + 1 < all.n && k < 63; k++) {
            int kind = all.to[k] == PHASE_STICK ? 0 : all.from[k] == PHASE_STICK ? 1 : 2;
            if (done[kind] >= 2)
                continue;
            double e;
            int got = check_event(&p, &all, k, &e);
            if (got < 0)
                continue;
            done[got]++;
            seen[got]++;
            worst = fmax(worst, e);
            assert_true(e <= 1e-6);
        }
    }
    print_message("events checked: %d slip->stick, %d stick->slip, %d reversals; worst %.2g\n",
                  seen[0], seen[1], seen[2], worst);
    assert_true(seen[0] >= 2 && seen[1] >= 2 && seen[2] >= 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(algebra),
        cmocka_unit_test(slip_to_stick_and_edges),
        cmocka_unit_test(brute_force_across_events),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
