/*
 * Two-parameter continuation (core/curve.c), each against something independent of it:
 *
 * - points on the curves of Table 2 PS1 in (rho, nu) agree to 1e-7 with the one-parameter
 *   locator (core/continue_locate.c) run in rho at that point's nu: the pitchfork, the stick
 *   onset, the optimum; a zero with the secant method on floquet_solve's orbits;
 * - the curves separate the cells of a coarse map (core/map.c, every cell a run from the
 *   initial state) the way their kinds say: across a zero curve the average progression
 *   changes sign, across the pitchfork curve it goes from zero to nonzero, across a stick
 *   onset curve the stick fraction from zero to positive;
 * - a fold curve that ends in a cusp: Table 1 PS1 with rho 1.5, nu 0.1 and mu 0.5 (stuck: the
 *   forced pendulum alone) over omega and h, whose two folds at h = 0.2 (the one-parameter
 *   folds, to 1e-7) are the ends of one curve through a cusp within 1% in omega and 5% in h of
 *   the harmonic balance's, omega^2 - sqrt(3) nu omega = rho - 1 (docs/MODEL.md 4);
 * - a curve is the same whichever end it is followed from: the fold curve from either fold, the
 *   pitchfork curve from nu = 0.8 and from nu = 1.4 (ends to 1e-8, every point within 1e-6 of
 *   the other curve);
 * - where two stick-onset curves of Table 2 PS1 cross, the one-parameter run in rho at that
 *   nu has both stick onsets at that rho (to 1e-7): two stick points, or one change of the
 *   sequence that gives birth to two stuck phases at once; 0.01 in nu away they are apart.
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
#include "curve.h"
#include "floquet.h"
#include "map.h"
#include "params.h"
#include "status.h"

static void set(capsule_params *p, const char *name, double v)
{
    assert_int_equal(params_set(p, params_find(name), v), CAP_OK);
}

/* The curves of the branch in P from `from` to `to` at Q = q0, in the box [c, d]. */
static void curves(const capsule_params *b, const char *P, double from, double to, const char *Q,
                   double c, double d, double q0, int locate, curve_result *res)
{
    capsule_params p = *b;
    set(&p, P, from);
    set(&p, Q, q0);
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    rc.transient = 300;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    curve_config cc;
    curve_config_default(&cc);
    cc.cont.param = params_find(P);
    cc.cont.from = from;
    cc.cont.to = to;
    cc.cont.period = s.period ? s.period : 1;
    cc.param2 = params_find(Q);
    cc.from2 = c;
    cc.to2 = d;
    cc.start2 = q0;
    cc.locate = locate;
    assert_int_equal(curve_run(b, &cc, s.final_state, res), CAP_OK);
    analysis_summary_free(&s);
}

static curve_result ps1; /* Table 2 PS1 over rho in [0.3, 1.2] and nu in [0.3, 1.5] */

static int setup(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    curves(&p, "rho", 0.3, 1.2, "nu", 0.3, 1.5, 0.8, -1, &ps1);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    curve_result_free(&ps1);
    return 0;
}

/* The first curve of a kind that starts near p0 (p0 NAN: any). */
static const curve_curve *find(const curve_result *r, int kind, double p0)
{
    for (size_t k = 0; k < r->ncv; k++)
        if (r->cv[k].kind == kind && (isnan(p0) || fabs(r->cv[k].p0 - p0) < 1e-3))
            return &r->cv[k];
    return NULL;
}

/* The branch in rho from a to b at nu, from the state y (no branches switched to). */
static void branch_in_rho(double nu, double a, double b, const double y[4], cont_result *r)
{
    capsule_params p;
    params_default(&p);
    set(&p, "nu", nu);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find("rho");
    c.from = a;
    c.to = b;
    c.switching = 0;
    assert_int_equal(cont_run(&p, &c, y, r), CAP_OK);
}

/* The special point of kind of the branch in rho from a to b at nu, from the state y. */
static double locator(double nu, double a, double b, const double y[4], int kind)
{
    cont_result r;
    branch_in_rho(nu, a, b, y, &r);
    double v = NAN;
    for (size_t i = 0; i < r.br[0].nsp && isnan(v); i++)
        if (r.br[0].sp[i].kind == kind)
            v = r.br[0].sp[i].param;
    cont_result_free(&r);
    return v;
}

/* The zero of the progression in rho at nu near rho0 by the secant method on floquet_solve. */
static double zero_by_secant(double nu, double rho0, const double y0[4])
{
    capsule_params p;
    params_default(&p);
    set(&p, "nu", nu);
    floquet_config fc;
    floquet_config_default(&fc);
    fc.ftol = 1e-12;
    double x[2] = {rho0 - 1e-4, rho0 + 1e-4}, g[2], y[4];
    memcpy(y, y0, sizeof y);
    for (int k = 0; k < 2; k++) {
        floquet_result fr;
        set(&p, "rho", x[k]);
        assert_int_equal(floquet_solve(&p, &fc, y, &fr), CAP_OK);
        g[k] = fr.progression;
    }
    for (int it = 0; it < 30 && fabs(x[1] - x[0]) > 1e-13; it++) {
        double xn = x[1] - g[1] * (x[1] - x[0]) / (g[1] - g[0]);
        floquet_result fr;
        set(&p, "rho", xn);
        assert_int_equal(floquet_solve(&p, &fc, y, &fr), CAP_OK);
        x[0] = x[1];
        g[0] = g[1];
        x[1] = xn;
        g[1] = fr.progression;
    }
    return x[1];
}

static void points_agree_with_locator(void **state)
{
    (void)state;
    static const struct {
        int kind, cont_kind;
        double p0, lo, hi; /* the one-parameter run from p - lo to p + hi */
    } cases[] = {
        {CURVE_PITCHFORK, CONT_PITCHFORK, 1.0057, 0.02, 0.01},
        {CURVE_STICK, CONT_STICK, 0.4381, 0.01, 0.01},
        {CURVE_OPTIMUM, CONT_OPTIMUM, 0.5475, 0.02, 0.02},
        {CURVE_ZERO, -1, 0.4003, 0, 0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const curve_curve *cv = find(&ps1, cases[k].kind, cases[k].p0);
        assert_non_null(cv);
        double worst = 0.0;
        int n = 0;
        for (size_t i = 3; i + 3 < cv->npts; i += cv->npts / 5) {
            const curve_point *pt = &cv->pts[i];
            double v = cases[k].cont_kind < 0
                           ? zero_by_secant(pt->q, pt->p, pt->state)
                           : locator(pt->q, pt->p - cases[k].lo, pt->p + cases[k].hi, pt->state,
                                     cases[k].cont_kind);
            assert_false(isnan(v));
            worst = fmax(worst, fabs(v - pt->p));
            n++;
        }
        print_message("%-12s %d points: within %.2g in rho of the one-parameter locator\n",
                      curve_kind_name(cases[k].kind), n, worst);
        assert_true(n >= 4);
        assert_true(worst < 1e-7);
    }
}

/* The rho where curve cv crosses nu (linear between its points), or NAN. */
static double crossing(const curve_curve *cv, double nu)
{
    for (size_t i = 0; i + 1 < cv->npts; i++) {
        const curve_point *a = &cv->pts[i], *b = &cv->pts[i + 1];
        if ((a->q - nu) * (b->q - nu) <= 0 && a->q != b->q)
            return a->p + (nu - a->q) / (b->q - a->q) * (b->p - a->p);
    }
    return NAN;
}

/* How many cell pairs (x_i, x_i+1) of the map a curve of kind crosses alone, and of them how
 * many the test holds for. */
static void separates(const map_result *m, int kind,
                      int (*holds)(const map_point *, const map_point *), int *pairs, int *good)
{
    *pairs = *good = 0;
    for (int j = 0; j < m->ny; j++)
        for (int i = 0; i + 1 < m->nx; i++) {
            const map_point *a = &m->pts[j * m->nx + i], *b = &m->pts[j * m->nx + i + 1];
            int mine = 0, others = 0;
            for (size_t k = 0; k < ps1.ncv; k++) {
                double x = crossing(&ps1.cv[k], a->y);
                if (!(x > a->x && x < b->x))
                    continue;
                if (ps1.cv[k].kind == kind)
                    mine++;
                else
                    others++;
            }
            if (mine != 1 || others != 0 || a->s.status != CAP_OK || b->s.status != CAP_OK)
                continue;
            (*pairs)++;
            *good += holds(a, b);
        }
}

static int sign_changes(const map_point *a, const map_point *b)
{
    return a->s.avg_progression * b->s.avg_progression < 0;
}

static int drift_appears(const map_point *a, const map_point *b)
{
    return (fabs(a->s.avg_progression) < 1e-6) != (fabs(b->s.avg_progression) < 1e-6);
}

static int stick_appears(const map_point *a, const map_point *b)
{
    return (a->s.stick_fraction > 0) != (b->s.stick_fraction > 0);
}

static void curves_separate_the_map(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    map_config c;
    memset(&c, 0, sizeof c);
    c.x = (map_axis){params_find("rho"), 0.3, 1.2, 31};
    c.y = (map_axis){params_find("nu"), 0.35, 1.45, 6};
    c.threads = 2;
    analysis_config_default(&c.run);
    c.run.samples = 0;
    c.run.converge = 1;
    c.run.conv_tol = 1e-10;
    map_result m;
    assert_int_equal(map_run(&p, &c, &m, NULL, NULL), CAP_OK);
    static const struct {
        int kind;
        int (*holds)(const map_point *, const map_point *);
        const char *what;
    } checks[] = {
        {CURVE_ZERO, sign_changes, "the progression changes sign"},
        {CURVE_PITCHFORK, drift_appears, "the drift goes from zero to nonzero"},
        {CURVE_STICK, stick_appears, "the stick fraction goes from zero to positive"},
    };
    for (size_t k = 0; k < sizeof checks / sizeof checks[0]; k++) {
        int pairs, good;
        separates(&m, checks[k].kind, checks[k].holds, &pairs, &good);
        print_message("%-12s crosses %d pairs of cells alone: %s across %d\n",
                      curve_kind_name(checks[k].kind), pairs, checks[k].what, good);
        assert_true(pairs >= 5);
        assert_int_equal(good, pairs);
    }
    map_result_free(&m);
}

static capsule_params cusp_case(void)
{
    capsule_params p;
    params_default(&p);
    set(&p, "rho", 1.5);
    set(&p, "nu", 0.1);
    set(&p, "mu", 0.5);
    set(&p, "h", 0.2);
    return p;
}

/* The folds of the branch in omega at h = 0.2, ascending. */
static void folds(const capsule_params *p, double f[2])
{
    capsule_params q = *p;
    set(&q, "omega", 0.75);
    floquet_config fc;
    floquet_config_default(&fc);
    fc.transient = 300;
    floquet_result fr;
    assert_int_equal(floquet_solve(&q, &fc, NULL, &fr), CAP_OK);
    cont_config c;
    cont_config_default(&c);
    c.param = params_find("omega");
    c.from = 0.75;
    c.to = 1.05;
    cont_result r;
    assert_int_equal(cont_run(p, &c, fr.orbit, &r), CAP_OK);
    int n = 0;
    for (size_t i = 0; i < r.br[0].nsp && n < 2; i++)
        if (r.br[0].sp[i].kind == CONT_FOLD)
            f[n++] = r.br[0].sp[i].param;
    assert_int_equal(n, 2);
    if (f[0] > f[1]) {
        double t = f[0];
        f[0] = f[1];
        f[1] = t;
    }
    cont_result_free(&r);
}

static void fold_curve_ends_in_a_cusp(void **state)
{
    (void)state;
    capsule_params p = cusp_case();
    double f[2];
    folds(&p, f);
    curve_result a, b;
    /* from below the branch meets the right fold first, from above the left one */
    curves(&p, "omega", 0.75, 1.05, "h", 0.2, 0.001, 0.2, CURVE_FOLD, &a);
    curves(&p, "omega", 1.05, 0.75, "h", 0.2, 0.001, 0.2, CURVE_FOLD, &b);
    assert_true(fabs(a.cv[0].p0 - b.cv[0].p0) > 0.01);
    assert_int_equal(a.ncv, 1);
    assert_int_equal(b.ncv, 1);
    const curve_curve *ca = &a.cv[0], *cb = &b.cv[0];
    /* from either fold: the same two ends, at h = 0.2, on the one-parameter folds */
    double ea[2] = {ca->pts[0].p, ca->pts[ca->npts - 1].p};
    double eb[2] = {cb->pts[0].p, cb->pts[cb->npts - 1].p};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(ca->end[k], CURVE_END_RANGE);
        assert_int_equal(cb->end[k], CURVE_END_RANGE);
    }
    assert_true(fabs(ca->pts[0].q - 0.2) < 1e-12 && fabs(ca->pts[ca->npts - 1].q - 0.2) < 1e-12);
    double lo = fmin(ea[0], ea[1]), hi = fmax(ea[0], ea[1]);
    print_message("fold curve from omega = %.10f to %.10f at h = 0.2; the branch's folds %.10f, "
                  "%.10f\n",
                  lo, hi, f[0], f[1]);
    assert_true(fabs(lo - f[0]) < 1e-7 && fabs(hi - f[1]) < 1e-7);
    assert_true(fabs(fmin(eb[0], eb[1]) - lo) < 1e-8 && fabs(fmax(eb[0], eb[1]) - hi) < 1e-8);
    /* one cusp, the same from either end, where harmonic balance puts it */
    const curve_special *sa = NULL, *sb = NULL;
    for (size_t i = 0; i < ca->nsp; i++)
        if (ca->sp[i].kind == CD2_CUSP)
            sa = &ca->sp[i];
    for (size_t i = 0; i < cb->nsp; i++)
        if (cb->sp[i].kind == CD2_CUSP)
            sb = &cb->sp[i];
    assert_non_null(sa);
    assert_non_null(sb);
    double nu = 0.1, rho = 1.5, c = 0.125, s3 = sqrt(3.0);
    double w = 0.5 * (s3 * nu + sqrt(3 * nu * nu + 4 * (rho - 1))), k = -s3 * nu * w;
    double A2 = -2 * k / (3 * c), h = sqrt(A2 * ((k + c * A2) * (k + c * A2) + nu * nu * w * w));
    print_message("cusp at omega = %.8f, h = %.8f (from the other end %.8f, %.8f); harmonic "
                  "balance %.8f, %.8f\n",
                  sa->p, sa->q, sb->p, sb->q, w, h);
    assert_true(fabs(sa->p - sb->p) < 1e-6 && fabs(sa->q - sb->q) < 1e-6);
    assert_true(fabs(sa->p / w - 1) < 0.01 && fabs(sa->q / h - 1) < 0.05);
    curve_result_free(&a);
    curve_result_free(&b);
}

/* The distance in (P, Q) from x to the polyline of cv. */
static double distance(const curve_curve *cv, double p, double q)
{
    double best = HUGE_VAL;
    for (size_t i = 0; i + 1 < cv->npts; i++) {
        double ax = cv->pts[i].p, ay = cv->pts[i].q, bx = cv->pts[i + 1].p, by = cv->pts[i + 1].q;
        double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
        double t = l2 > 0 ? ((p - ax) * dx + (q - ay) * dy) / l2 : 0;
        t = fmax(0, fmin(1, t));
        best = fmin(best, hypot(p - ax - t * dx, q - ay - t * dy));
    }
    return best;
}

static void same_whichever_end(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    curve_result r;
    curves(&p, "rho", 0.95, 1.1, "nu", 0.3, 1.5, 1.4, CURVE_PITCHFORK, &r);
    assert_int_equal(r.ncv, 1);
    const curve_curve *a = find(&ps1, CURVE_PITCHFORK, NAN), *b = &r.cv[0];
    assert_non_null(a);
    for (int k = 0; k < 2; k++) {
        assert_int_equal(a->end[k], CURVE_END_RANGE);
        assert_int_equal(b->end[k], CURVE_END_RANGE);
        const curve_point *x = &a->pts[k ? a->npts - 1 : 0], *y = &b->pts[k ? b->npts - 1 : 0];
        print_message("pitchfork curve's end at nu = %g: rho = %.12f from nu = 0.8, %.12f from "
                      "nu = 1.4\n",
                      x->q, x->p, y->p);
        assert_true(fabs(x->q - y->q) < 1e-12 && fabs(x->p - y->p) < 1e-8);
    }
    double worst = 0.0;
    for (size_t i = 0; i < a->npts; i++)
        worst = fmax(worst, distance(b, a->pts[i].p, a->pts[i].q));
    for (size_t i = 0; i < b->npts; i++)
        worst = fmax(worst, distance(a, b->pts[i].p, b->pts[i].q));
    print_message("every point within %.2g of the other curve\n", worst);
    assert_true(worst < 1e-6);
    curve_result_free(&r);
}

/* The stick points of the branch in rho at nu from a to b (from state y): how many within d
 * of rho and how many stuck phases they give birth to there. */
static int sticks_near(double nu, double a, double b, const double y[4], double rho, double d,
                       int *born)
{
    cont_result r;
    branch_in_rho(nu, a, b, y, &r);
    int n = 0;
    *born = 0;
    for (size_t j = 0; j < r.br[0].nsp; j++) {
        const cont_special *s = &r.br[0].sp[j];
        if (s->kind != CONT_STICK || !(fabs(s->param - rho) < d))
            continue;
        n++;
        int nb = 0, na = 0;
        for (const char *q = s->before; *q; q++)
            nb += *q == 'S';
        for (const char *q = s->after; *q; q++)
            na += *q == 'S';
        *born += abs(na - nb);
    }
    cont_result_free(&r);
    return n;
}

static void meeting_is_where_both_hold(void **state)
{
    (void)state;
    int n = 0;
    for (size_t k = 0; k < ps1.ncv; k++) {
        const curve_curve *cv = &ps1.cv[k];
        for (size_t i = 0; i < cv->nsp; i++) {
            const curve_special *s = &cv->sp[i];
            if (s->kind != CD2_MEETS || cv->kind != CURVE_STICK || s->other != CURVE_STICK)
                continue;
            assert_true(s->point >= 0); /* refined onto both curves */
            const double *y = cv->pts[s->point].state;
            int born, there = sticks_near(s->q, s->p - 0.01, s->p + 0.01, y, s->p, 1e-7, &born);
            int b1, b2,
                off1 = sticks_near(s->q + 0.01, s->p - 0.01, s->p + 0.01, y, s->p, 1e-5, &b1),
                off2 = sticks_near(s->q - 0.01, s->p - 0.01, s->p + 0.01, y, s->p, 1e-5, &b2);
            print_message("stick-onset curves meet at rho = %.10f, nu = %.10f: %d stick points "
                          "within 1e-7 there, %d stuck phases born; within 1e-5 of it at nu "
                          "+- 0.01: %d, %d\n",
                          s->p, s->q, there, born, off1, off2);
            assert_true(there >= 1 && born >= 2);
            assert_true(off1 <= 1 && off2 <= 1);
            n++;
        }
    }
    assert_true(n >= 2); /* on each of the two curves */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(points_agree_with_locator),  cmocka_unit_test(curves_separate_the_map),
        cmocka_unit_test(fold_curve_ends_in_a_cusp),  cmocka_unit_test(same_whichever_end),
        cmocka_unit_test(meeting_is_where_both_hold),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
