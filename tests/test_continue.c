/*
 * Continuation of periodic orbits (core/continue.c), each against an independent method:
 *
 * - dP/dp by central differences (continue_orbit.c) against a Richardson extrapolation of
 *   wider differences of the plain driver at tol 1e-13;
 * - the stable branch points equal the steady states of sweeps that follow the attractor
 *   (core/sweep.c) at the same parameter to 1e-8: Table 2 PS2 over nu (slipping) and Table 2
 *   PS1 over rho in [0.70, 0.80] (stuck intervals come and go);
 * - every unstable point is a fixed point of the plain driver's map, integrated once, to 1e-9:
 *   the middle branch between the two folds of Table 1 PS1 with rho 1.5, h 0.2, nu 0.1 over
 *   omega, and the period-1 orbit of Table 2 PS1 with rho 0.6 below its period doubling in nu;
 * - the two folds of that omega branch lie where the sweeps up and down jump;
 * - the period doubling of rho 0.6 lies where a sweep's period turns from 1 to 2, and the
 *   period-2 branch is followed from it; the sweep needs 4000 transient periods, since the
 *   multiplier is near -1 on both sides (0.9944 at nu = 0.26: with 1500 periods the
 *   alternation has not died out and the detector reports period 2 there);
 * - the omega branch followed from either end has the same special points (to 1e-8) and the
 *   same orbits at the same parameters;
 * - the symmetry-breaking pitchfork of Table 1 PS1 over omega: the symmetric branch loses
 *   stability there and the asymmetric one moves forward, its mirror image backward at the
 *   same speed;
 * - issue 22.6: Table 2 PS2's optimum (nu = 1.39007116554) and stick points (12.665, 16.264)
 *   are the same to 1e-9 whether the range ends at 5.1, 50, 100 or 1e6, and the optimum is
 *   within 2e-9 of an independent estimate (floquet_solve's orbits, the root of a fourth-order
 *   difference of the progression, Richardson-extrapolated from h = 0.01 and 0.005); a range
 *   to 1e20 starts (it failed with Delta <= 0 from a difference step of 1e15 in nu);
 * - a branch ends at lift-off where the orbit ends: Table 1 PS1 over h, floquet_solve finds the
 *   orbit 1e-6 below the end and lifts off 1e-6 above it (the end was 3.4e-4 early: within a
 *   difference step of lift-off dP/dp failed, and so did every correction).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "continue.h"
#include "continue_impl.h"
#include "floquet.h"
#include "params.h"
#include "sim.h"
#include "status.h"
#include "sweep.h"

static void set(capsule_params *p, const char *name, double v)
{
    assert_int_equal(params_set(p, params_find(name), v), CAP_OK);
}

/* Table 2 PS2 (the defaults but for what a case changes). */
static capsule_params base(void)
{
    capsule_params p;
    params_default(&p);
    return p;
}

/* The steady state at param = from, then the continuation to `to` (at most max_points a
 * branch, 0: the default), both at tolerance tol (0: their defaults). */
static void follow_tol(const capsule_params *b, const char *param, double from, double to,
                       int mirror, int max_points, double tol, cont_result *res)
{
    capsule_params p = *b;
    set(&p, param, from);
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    rc.transient = 300;
    if (tol > 0)
        rc.opt.tol = tol;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find(param);
    c.from = from;
    c.to = to;
    c.period = s.period ? s.period : 1;
    c.mirror = mirror;
    if (max_points)
        c.max_points = max_points;
    if (tol > 0)
        c.opt.tol = tol;
    assert_int_equal(cont_run(b, &c, s.final_state, res), CAP_OK);
    analysis_summary_free(&s);
    assert_true(res->nbr >= 1);
}

static void follow_n(const capsule_params *b, const char *param, double from, double to, int mirror,
                     int max_points, cont_result *res)
{
    follow_tol(b, param, from, to, mirror, max_points, 0, res);
}

static void follow(const capsule_params *b, const char *param, double from, double to, int mirror,
                   cont_result *res)
{
    follow_n(b, param, from, to, mirror, 0, res);
}

static const cont_special *find_special(const cont_result *r, int kind, int which)
{
    for (size_t k = 0; k < r->nbr; k++)
        for (size_t i = 0; i < r->br[k].nsp; i++)
            if (r->br[k].mirror_of < 0 && r->br[k].sp[i].kind == kind && which-- == 0)
                return &r->br[k].sp[i];
    return NULL;
}

/* The reduced state after one plain pass of K periods from y, at tol 1e-13. */
static void map_once(const capsule_params *p, int K, const double y[4], double out[4], double tol)
{
    sim_options o;
    sim_options_default(&o);
    o.tol = tol;
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    double y0[4] = {y[0], y[1], 0.0, y[3]};
    sim_set_state(s, 0.0, y0);
    assert_int_equal(sim_advance_to(s, K * params_period(p), NULL), CAP_OK);
    sim_state(s, out);
    sim_free(s);
}

static void gp_central_differences(void **state)
{
    (void)state;
    capsule_params p = base();
    set(&p, "nu", 1.3);
    floquet_config fc;
    floquet_config_default(&fc);
    floquet_result fr;
    assert_int_equal(floquet_solve(&p, &fc, NULL, &fr), CAP_OK);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find("nu");
    c.from = 0.01;
    c.to = 5.1;
    cont_result res = {0};
    cwork w;
    memset(&w, 0, sizeof w);
    w.c = &c;
    w.res = &res;
    w.p = p;
    w.cur = 1.3;
    w.scale = 5.09;
    sim_options o = c.opt;
    o.variational = 1;
    w.var = sim_new(&p, &o);
    o.variational = 0;
    w.plain = sim_new(&p, &o);
    double u[4] = {fr.orbit[0], fr.orbit[1], fr.orbit[3], 1.3}, Gp[3];
    assert_int_equal(cont_gp(&w, 1, u, Gp), CAP_OK);
    /* Richardson: D(h) = (P(p + h) - P(p - h)) / 2h, (4 D(h) - D(2h)) / 3, h = 2e-3 */
    double h = 2e-3, a[4], b[4], a2[4], b2[4];
    capsule_params q = p;
    set(&q, "nu", 1.3 + h);
    map_once(&q, 1, fr.orbit, a, 1e-13);
    set(&q, "nu", 1.3 - h);
    map_once(&q, 1, fr.orbit, b, 1e-13);
    set(&q, "nu", 1.3 + 2 * h);
    map_once(&q, 1, fr.orbit, a2, 1e-13);
    set(&q, "nu", 1.3 - 2 * h);
    map_once(&q, 1, fr.orbit, b2, 1e-13);
    static const int idx[3] = {0, 1, 3};
    double err = 0.0;
    for (int i = 0; i < 3; i++) {
        int j = idx[i];
        double d1 = (a[j] - b[j]) / (2 * h), d2 = (a2[j] - b2[j]) / (4 * h);
        double ref = (4 * d1 - d2) / 3;
        err = fmax(err, fabs(Gp[i] - ref));
    }
    print_message("dP/dnu at the orbit of nu = 1.3: central differences within %.2g of "
                  "Richardson\n",
                  err);
    assert_true(err < 1e-7);
    sim_free(w.var);
    sim_free(w.plain);
}

/* A follow sweep from `from` to `to` in n values, its final states. */
static void follow_sweep(const capsule_params *p, const char *param, double from, double to, int n,
                         int transient, int periods, int dir, sweep_result *res)
{
    sweep_config sc;
    memset(&sc, 0, sizeof sc);
    sc.param = params_find(param);
    sc.from = from;
    sc.to = to;
    sc.steps = n;
    sc.ic = SWEEP_FOLLOW;
    sc.direction = dir;
    sc.threads = 2;
    analysis_config_default(&sc.run);
    sc.run.samples = 0;
    sc.run.transient = transient;
    sc.run.periods = periods;
    assert_int_equal(sweep_run(p, &sc, res, NULL, NULL), CAP_OK);
}

static void stable_equals_sweep(const capsule_params *p, const char *param, double from, double to,
                                int n)
{
    cont_result r;
    follow(p, param, from, to, 0, &r);
    sweep_result sw;
    follow_sweep(p, param, from, to, n, 400, 20, SWEEP_UP, &sw);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find(param);
    c.from = from;
    c.to = to;
    double worst = 0.0;
    for (size_t i = 0; i < sw.n; i++) {
        const sweep_point *sp = &sw.pts[i];
        assert_int_equal(sp->s.status, CAP_OK);
        cont_point pt;
        assert_int_equal(cont_point_at(p, &c, &r.br[0], sp->value, &pt), CAP_OK);
        assert_true(pt.stable);
        double d = fmax(
            fabs(pt.state[0] - sp->final_state[0]),
            fmax(fabs(pt.state[1] - sp->final_state[1]), fabs(pt.state[3] - sp->final_state[3])));
        worst = fmax(worst, d);
    }
    print_message("%s %g..%g: %zu stable branch points within %.2g of the follow sweep\n", param,
                  from, to, sw.n, worst);
    assert_true(worst < 1e-8);
    sweep_result_free(&sw);
    cont_result_free(&r);
}

static void stable_points_equal_follow_sweep(void **state)
{
    (void)state;
    capsule_params p = base();
    set(&p, "rho", 0.9);
    stable_equals_sweep(&p, "nu", 2.0, 0.6, 8);
    /* stuck intervals appear and vanish between 0.73 and 0.78 */
    stable_equals_sweep(&p, "rho", 0.70, 0.80, 11);
}

/* Every unstable point of every branch is a fixed point of the plain map. */
static void unstable_fixed(const capsule_params *b, const cont_result *r, const char *param,
                           int *count)
{
    double worst = 0.0;
    for (size_t k = 0; k < r->nbr; k++)
        for (size_t i = 0; i < r->br[k].npts; i++) {
            const cont_point *pt = &r->br[k].pts[i];
            if (pt->stable)
                continue;
            capsule_params q = *b;
            set(&q, param, pt->param);
            double y1[4];
            map_once(&q, r->br[k].period, pt->state, y1, 1e-11);
            double d = fmax(fabs(y1[0] - pt->state[0]),
                            fmax(fabs(y1[1] - pt->state[1]), fabs(y1[3] - pt->state[3])));
            worst = fmax(worst, d);
            (*count)++;
        }
    print_message("%d unstable points: fixed points of the map to %.2g\n", *count, worst);
    assert_true(worst < 1e-9);
}

static capsule_params fold_case(void)
{
    capsule_params p = base();
    set(&p, "rho", 1.5);
    set(&p, "h", 0.2);
    set(&p, "nu", 0.1);
    return p;
}

static capsule_params pd_case(void)
{
    capsule_params p = base();
    set(&p, "rho", 0.6);
    return p;
}

static void unstable_points_are_fixed_points(void **state)
{
    (void)state;
    capsule_params p = fold_case();
    cont_result r;
    follow(&p, "omega", 0.9, 1.05, 0, &r);
    int n = 0;
    unstable_fixed(&p, &r, "omega", &n);
    assert_true(n > 10);
    cont_result_free(&r);
    p = pd_case();
    follow(&p, "nu", 0.8, 0.1, 0, &r);
    n = 0;
    unstable_fixed(&p, &r, "nu", &n);
    assert_true(n > 5);
    cont_result_free(&r);
}

static void folds_where_sweeps_jump(void **state)
{
    (void)state;
    capsule_params p = fold_case();
    cont_result r;
    follow(&p, "omega", 0.9, 1.05, 0, &r);
    const cont_special *f1 = find_special(&r, CONT_FOLD, 0), *f2 = find_special(&r, CONT_FOLD, 1);
    assert_non_null(f1);
    assert_non_null(f2);
    double hi = fmax(f1->param, f2->param), lo = fmin(f1->param, f2->param);
    sweep_result sw;
    follow_sweep(&p, "omega", 0.9, 1.05, 61, 200, 20, SWEEP_BOTH, &sw);
    /* where theta_max jumps by more than 0.3 rad between neighbours of one direction */
    double up_a = NAN, up_b = NAN, dn_a = NAN, dn_b = NAN;
    for (size_t i = 0; i + 1 < sw.n; i++) {
        const sweep_point *a = &sw.pts[i], *b = &sw.pts[i + 1];
        if (a->dir != b->dir || fabs(a->s.theta_max - b->s.theta_max) < 0.3)
            continue;
        if (a->dir > 0) {
            up_a = a->value;
            up_b = b->value;
        } else {
            dn_a = b->value;
            dn_b = a->value;
        }
    }
    print_message("folds at omega = %.10f and %.10f; the sweep up jumps in (%g, %g], down in "
                  "[%g, %g)\n",
                  lo, hi, up_a, up_b, dn_a, dn_b);
    assert_true(hi > up_a && hi <= up_b);
    assert_true(lo >= dn_a && lo < dn_b);
    sweep_result_free(&sw);
    cont_result_free(&r);
}

static void period_doubling_where_period_doubles(void **state)
{
    (void)state;
    capsule_params p = pd_case();
    cont_result r;
    follow(&p, "nu", 0.8, 0.1, 0, &r);
    const cont_special *pd = find_special(&r, CONT_PD, 0);
    assert_non_null(pd);
    assert_true(pd->branch > 0);
    assert_int_equal(r.br[pd->branch].period, 2);
    assert_true(r.br[pd->branch].npts > 10);
    /* the period-2 branch starts at the period doubling */
    assert_true(fabs(r.br[pd->branch].pts[0].param - pd->param) < 1e-12);
    sweep_result sw;
    follow_sweep(&p, "nu", 0.27, 0.245, 6, 4000, 64, SWEEP_UP, &sw);
    double last1 = NAN, first2 = NAN;
    for (size_t i = 0; i < sw.n; i++) {
        if (sw.pts[i].s.period == 1)
            last1 = sw.pts[i].value;
        if (sw.pts[i].s.period == 2 && isnan(first2))
            first2 = sw.pts[i].value;
    }
    print_message("period doubling at nu = %.10f; the sweep's period is 1 down to %g and 2 from "
                  "%g\n",
                  pd->param, last1, first2);
    assert_true(pd->param < last1 && pd->param > first2);
    sweep_result_free(&sw);
    cont_result_free(&r);
}

/* The points of branch b at p = v on every stretch that crosses it. */
static int all_at(const capsule_params *p, const cont_config *c, const cont_branch *b, double v,
                  double th[8])
{
    int n = 0;
    for (size_t j = 0; j + 1 < b->npts && n < 8; j++) {
        if (!((b->pts[j].param - v) * (b->pts[j + 1].param - v) <= 0))
            continue;
        cont_branch piece = *b;
        piece.pts = b->pts + j;
        piece.npts = 2;
        cont_point pt;
        assert_int_equal(cont_point_at(p, c, &piece, v, &pt), CAP_OK);
        th[n++] = pt.state[0];
    }
    for (int i = 1; i < n; i++)
        for (int k = i; k > 0 && th[k] < th[k - 1]; k--) {
            double t = th[k];
            th[k] = th[k - 1];
            th[k - 1] = t;
        }
    return n;
}

static void same_either_way(void **state)
{
    (void)state;
    capsule_params p = fold_case();
    cont_result a, b;
    follow(&p, "omega", 0.9, 1.05, 0, &a);
    follow(&p, "omega", 1.05, 0.9, 0, &b);
    assert_int_equal(a.br[0].nsp, b.br[0].nsp);
    size_t n = a.br[0].nsp;
    for (size_t i = 0; i < n; i++) {
        /* b meets them in the opposite order */
        const cont_special *x = &a.br[0].sp[i], *y = &b.br[0].sp[n - 1 - i];
        assert_int_equal(x->kind, y->kind);
        print_message("%-12s omega = %.12f, %.12f the other way\n", cont_kind_name(x->kind),
                      x->param, y->param);
        assert_true(fabs(x->param - y->param) < 1e-8);
    }
    cont_config c;
    cont_config_default(&c);
    c.param = params_find("omega");
    c.from = 0.9;
    c.to = 1.05;
    static const double vals[] = {0.93, 0.96, 0.985, 1.02};
    for (size_t k = 0; k < sizeof vals / sizeof vals[0]; k++) {
        double t1[8], t2[8];
        int n1 = all_at(&p, &c, &a.br[0], vals[k], t1), n2 = all_at(&p, &c, &b.br[0], vals[k], t2);
        assert_int_equal(n1, n2);
        for (int i = 0; i < n1; i++)
            assert_true(fabs(t1[i] - t2[i]) < 1e-9);
    }
    cont_result_free(&a);
    cont_result_free(&b);
}

static void pitchfork_and_mirror(void **state)
{
    (void)state;
    capsule_params p = base();
    cont_result r;
    follow(&p, "omega", 0.3, 3.0, 1, &r);
    const cont_special *pf = find_special(&r, CONT_PITCHFORK, 0);
    assert_non_null(pf);
    assert_true(pf->param > 1.0 && pf->param < 1.05);
    assert_true(r.br[0].symmetric);
    int child = pf->branch;
    assert_true(child > 0);
    const cont_branch *asym = &r.br[child];
    assert_false(asym->symmetric);
    /* its mirror image */
    const cont_branch *m = NULL;
    for (size_t k = 0; k < r.nbr; k++)
        if (r.br[k].mirror_of == child)
            m = &r.br[k];
    assert_non_null(m);
    assert_int_equal(m->npts, asym->npts);
    double worst = 0.0;
    for (size_t i = 0; i < asym->npts; i++) {
        if (i > 0)
            assert_true(asym->pts[i].progression > 0);
        /* near the pitchfork a multiplier is near 1: the orbit is ill-conditioned there */
        if (asym->pts[i].param > pf->param + 0.01)
            worst = fmax(worst, fabs(asym->pts[i].progression + m->pts[i].progression));
    }
    print_message("pitchfork at omega = %.10f; the mirror branch's progression within %.2g l "
                  "of minus the forward one's (0.01 from the pitchfork on)\n",
                  pf->param, worst);
    assert_true(worst < 1e-9);
    /* the symmetric branch is stable below the pitchfork and unstable above it */
    for (size_t i = 0; i < r.br[0].npts; i++) {
        const cont_point *pt = &r.br[0].pts[i];
        if (fabs(pt->param - pf->param) > 1e-3)
            assert_int_equal(pt->stable, pt->param < pf->param);
    }
    cont_result_free(&r);
}

/* At tol 1e-10 (the continuation figure's), from the steady state at param = from: the
 * branches whose symmetry is tested against their located pitchfork, an asymmetric orbit a
 * ptol away, are found symmetric all the same, so --mirror adds the mirror images of the
 * asymmetric branches only; nbr branches in all, nsym of them symmetric. */
static void symmetric_at_1e10(const char *param, double from, double to, size_t nbr, int nsym)
{
    capsule_params p = base();
    cont_result r;
    follow_tol(&p, param, from, to, 1, 0, 1e-10, &r);
    const cont_special *pf = find_special(&r, CONT_PITCHFORK, 0);
    assert_non_null(pf);
    int syms = 0;
    for (size_t k = 0; k < r.nbr; k++) {
        syms += r.br[k].symmetric;
        if (r.br[k].mirror_of >= 0)
            assert_false(r.br[r.br[k].mirror_of].symmetric);
    }
    print_message("%s: %zu branches, %d symmetric, the pitchfork at %.9f\n", param, r.nbr, syms,
                  pf->param);
    assert_int_equal(syms, nsym);
    assert_int_equal(r.nbr, nbr);
    cont_result_free(&r);
}

/* Table 2 PS1 over rho: the symmetric orbit born at the pitchfork, both ways (its first point
 * the tip); Table 1 PS1 over omega: the symmetric branch through its pitchfork (the point
 * located on it). Both failed before: 6 and 4 branches. */
static void pitchfork_children_symmetric(void **state)
{
    (void)state;
    symmetric_at_1e10("rho", 0.05, 1.5, 4, 2);
    symmetric_at_1e10("omega", 0.3, 3.0, 3, 1);
}

/* The progression of the period-1 orbit of Table 2 PS2 at nu (floquet_solve at tol 1e-12). */
static double ps2_progression(double nu, double y[4])
{
    capsule_params p = base();
    set(&p, "nu", nu);
    floquet_config fc;
    floquet_config_default(&fc);
    fc.opt.tol = 1e-12;
    fc.ftol = 1e-13;
    floquet_result fr;
    assert_int_equal(floquet_solve(&p, &fc, y[0] != 0 ? y : NULL, &fr), CAP_OK);
    memcpy(y, fr.orbit, sizeof fr.orbit);
    return fr.progression;
}

/* The root of g' by Newton from the five-point differences of step h. */
static double ps2_optimum(double p, double h)
{
    double y[4] = {0};
    for (int it = 0; it < 5; it++) {
        double g[5];
        for (int k = 0; k < 5; k++)
            g[k] = ps2_progression(p + (k - 2) * h, y);
        double d = (g[0] - 8 * g[1] + 8 * g[3] - g[4]) / (12 * h);
        double dd = (g[1] - 2 * g[2] + g[3]) / (h * h);
        p -= d / dd;
    }
    return p;
}

static void specials_whatever_the_range(void **state)
{
    (void)state;
    capsule_params p = base();
    double a = ps2_optimum(1.39, 0.01), b = ps2_optimum(1.39, 0.005), ref = (16 * b - a) / 15;
    static const double ends[] = {5.1, 50, 100, 1e6};
    double opt[4], st1[4], st2[4];
    for (int k = 0; k < 4; k++) {
        cont_result r;
        follow_n(&p, "nu", 0.5, ends[k], 0, k == 3 ? 400 : 0, &r);
        const cont_special *o = find_special(&r, CONT_OPTIMUM, 0);
        assert_non_null(o);
        opt[k] = o->param;
        assert_true(o->width < 1e-9);
        const cont_special *s1 = find_special(&r, CONT_STICK, 0);
        const cont_special *s2 = find_special(&r, CONT_STICK, 1);
        st1[k] = s1 ? s1->param : NAN;
        st2[k] = s2 ? s2->param : NAN;
        print_message("nu 0.5 to %g: optimum %.11f (width %.2g), stick %.10f, %.10f\n", ends[k],
                      opt[k], o->width, st1[k], st2[k]);
        cont_result_free(&r);
    }
    print_message("the optimum by floquet_solve and differences: %.11f\n", ref);
    for (int k = 0; k < 4; k++) {
        assert_true(fabs(opt[k] - ref) < 2e-9);
        assert_true(fabs(opt[k] - opt[0]) < 1e-9);
        if (k > 0) {
            assert_true(fabs(st1[k] - 12.665092714) < 1e-9);
            assert_true(fabs(st2[k] - 16.2641387) < 1e-9);
        }
    }
    /* a range to 1e20 starts and follows the branch (40 points) */
    cont_result r;
    follow_n(&p, "nu", 0.5, 1e20, 0, 40, &r);
    assert_int_equal(r.br[0].stop, CONT_STOP_POINTS);
    cont_result_free(&r);
}

static void liftoff_where_the_orbit_ends(void **state)
{
    (void)state;
    capsule_params p = base();
    cont_result r;
    follow(&p, "h", 1, 6, 0, &r);
    const cont_special *lo = find_special(&r, CONT_LIFTOFF, 0);
    assert_non_null(lo);
    const cont_branch *b = NULL;
    for (size_t k = 0; k < r.nbr; k++)
        if (r.br[k].stop == CONT_STOP_LIFTOFF)
            b = &r.br[k];
    assert_non_null(b);
    double y[4];
    memcpy(y, b->pts[b->npts - 1].state, sizeof y);
    int st[2];
    for (int k = 0; k < 2; k++) {
        capsule_params q = p;
        set(&q, "h", lo->param + (k ? 1e-6 : -1e-6));
        floquet_config fc;
        floquet_config_default(&fc);
        floquet_result fr;
        st[k] = floquet_solve(&q, &fc, y, &fr);
    }
    print_message("lift-off at h = %.10f: floquet_solve %s 1e-6 below, %s 1e-6 above\n", lo->param,
                  cap_status_name(st[0]), cap_status_name(st[1]));
    assert_int_equal(st[0], CAP_OK);
    assert_int_equal(st[1], CAP_LIFTOFF);
    cont_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gp_central_differences),
        cmocka_unit_test(stable_points_equal_follow_sweep),
        cmocka_unit_test(unstable_points_are_fixed_points),
        cmocka_unit_test(folds_where_sweeps_jump),
        cmocka_unit_test(period_doubling_where_period_doubles),
        cmocka_unit_test(same_either_way),
        cmocka_unit_test(pitchfork_and_mirror),
        cmocka_unit_test(pitchfork_children_symmetric),
        cmocka_unit_test(specials_whatever_the_range),
        cmocka_unit_test(liftoff_where_the_orbit_ends),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
