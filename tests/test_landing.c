/* Landing on the attractor by Newton's method (core/landing.c, analysis.c run_config.land)
 * against what is known without it: the orbit Newton's method finds on its own from a long
 * run (floquet_solve), a start heading for the other of two coexisting attractors, an unstable
 * orbit next to the run, and the accuracy rule of issue 24 on random points of each engine
 * (sweep, map, basins): the attractor and period of a brute-force run of 1000 periods, and its
 * average progression to 1e-9 relative (1e-12 absolute near zero). The sample is small here
 * (CAPSULE_ACCURACY_POINTS points per engine, default 4); scripts/bench.sh runs 300. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "attractor.h"
#include "basins.h"
#include "cli.h"
#include "floquet.h"
#include "landing.h"
#include "map.h"
#include "status.h"
#include "sweep.h"

/* The run settings a command gives its runs (cli_run_finish for the task). */
static run_config task_run(int task)
{
    cli_run r;
    cli_run_init(&r);
    r.task = task;
    assert_int_equal(cli_run_finish(&r), 0);
    run_config rc = r.rc;
    cli_run_free(&r);
    rc.samples = 0;
    return rc;
}

static capsule_params ps2(double nu)
{
    capsule_params p;
    params_default(&p);
    assert_int_equal(params_set(&p, params_find("nu"), nu), CAP_OK);
    return p;
}

/* At Table 2 PS2, nu = 1.3, a sweep's run lands: on the orbit floquet_solve finds from a long
 * run, with its multipliers, in a few Newton evaluations and far fewer periods. */
static void lands_on_the_orbit(void **state)
{
    (void)state;
    capsule_params p = ps2(1.3);
    run_config rc = task_run(CLI_TASK_SWEEP);
    steady_summary s, w;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_true(s.landed);
    assert_int_equal(s.period, 1);
    assert_true(s.residual <= rc.conv_tol);
    assert_true(s.land.evaluations <= ANALYSIS_LAND_ITER);
    run_config waiting = rc;
    waiting.land = 0;
    assert_int_equal(analysis_run(&p, &waiting, NULL, &w, NULL), CAP_OK);
    assert_false(w.landed);
    assert_true(s.transient_used + s.land.evaluations < w.transient_used / 2);
    floquet_config fc;
    floquet_config_default(&fc);
    fc.opt.tol = 1e-12;
    fc.transient = 300;
    floquet_result f;
    assert_int_equal(floquet_solve(&p, &fc, NULL, &f), CAP_OK);
    for (int k = 0; k < 4; k++)
        if (k != 2)
            assert_true(fabs(s.land.y[k] - f.orbit[k]) < 1e-9);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(s.land.mod[k] - f.mod[k]) < 1e-5); /* taken near the orbit */
    /* the attractor's multipliers (basins prints them) are taken at the orbit itself */
    attractor_config ac;
    attractor_config_default(&ac);
    ac.opt = rc.opt;
    attractor_orbit o;
    assert_int_equal(attractor_identify(&p, &ac, &s, &o), CAP_OK);
    assert_int_equal(o.cls, ATTR_PERIODIC);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(o.mod[k] - f.mod[k]) < 1e-8);
    assert_true(fabs(s.avg_progression - f.progression) < 1e-10 * fabs(f.progression));
    analysis_summary_free(&s);
    analysis_summary_free(&w);
}

/* The first n Poincare points of a plain run of p from (theta0, dtheta0), at tol. */
static void history(const capsule_params *p0, double th, double dth, double tol, int n,
                    double (*h)[4])
{
    capsule_params p = *p0;
    params_set(&p, params_find("theta0"), th);
    params_set(&p, params_find("dtheta0"), dth);
    sim_options o;
    sim_options_default(&o);
    o.tol = tol;
    sim *s = sim_new(&p, &o);
    assert_non_null(s);
    for (int k = 0; k < n; k++) {
        assert_int_equal(sim_advance_to(s, (k + 1) * params_period(&p), NULL), CAP_OK);
        sim_state(s, h[k]);
    }
    sim_free(s);
}

static landing_config config_for(int K, double tol)
{
    landing_config c = {.K = K,
                        .residual = 1e-3,
                        .near = ANALYSIS_LAND_NEAR,
                        .fine_tol = 1e-2 * tol,
                        .noise = ANALYSIS_LAND_NOISE * tol,
                        .max_iter = ANALYSIS_LAND_ITER};
    sim_options_default(&c.opt);
    c.opt.tol = tol;
    return c;
}

/* At nu = 1.3 P1+ and P1- coexist. A run heading for P1- whose newest point is put next to
 * P1+: Newton's method finds P1+ (stable), but the run's points do not follow it, so the
 * landing is declined; the same history untouched lands on P1-. */
static void declines_the_other_attractor(void **state)
{
    (void)state;
    capsule_params p = ps2(1.3);
    enum { N = 40 };
    double h[N][4], plus[N][4];
    history(&p, -M_PI, -3.0, 1e-10, N, h);      /* to P1- (a corner of the basins) */
    history(&p, M_PI / 3, 0.0, 1e-10, N, plus); /* the default start: P1+ */
    landing_config c = config_for(1, 1e-10);
    landing_result own, other;
    assert_int_equal(landing_try(&p, &c, (const double(*)[4])h, N, &own), LANDING_OK);
    assert_true(own.drift < 0);
    for (int k = 0; k < 4; k++)
        h[N - 1][k] = plus[N - 1][k] + (k == 2 ? 0.0 : 1e-4);
    int v = landing_try(&p, &c, (const double(*)[4])h, N, &other);
    assert_true(v == LANDING_AWAY || v == LANDING_FARAWAY);
    assert_true(other.drift > 0); /* Newton's method did find P1+ */
    assert_true(other.stable);
}

/* The self-symmetric P1 between them is a saddle (|mu1| = 1.33): a run started next to it
 * stays near for a while; Newton's method from there finds the saddle, which is declined,
 * and the run itself ends on P1+ or P1- as a brute-force run does. */
static void declines_an_unstable_orbit(void **state)
{
    (void)state;
    capsule_params p = ps2(1.3);
    floquet_config fc;
    floquet_config_default(&fc);
    const double guess[4] = {-0.5, 1.0, 0.0, 0.0};
    floquet_result f;
    assert_int_equal(floquet_solve(&p, &fc, guess, &f), CAP_OK);
    assert_false(f.stable);
    assert_true(f.mod[0] > 1.2);
    double th = f.orbit[0] + 1e-7, dth = f.orbit[1];
    params_set(&p, params_find("dX0"), f.orbit[3]);
    enum { N = 14 };
    double h[N][4];
    history(&p, th, dth, 1e-10, N, h);
    landing_config c = config_for(1, 1e-10);
    landing_result r;
    int v = landing_try(&p, &c, (const double(*)[4])h, N, &r);
    assert_int_equal(v, LANDING_UNSTABLE);
    params_set(&p, params_find("theta0"), th);
    params_set(&p, params_find("dtheta0"), dth);
    run_config rc = task_run(CLI_TASK_SWEEP), brute = rc;
    brute.converge = 0;
    brute.land = 0;
    brute.from_cycle = 0;
    brute.transient = 1000;
    steady_summary s, b;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_int_equal(analysis_run(&p, &brute, NULL, &b, NULL), CAP_OK);
    assert_int_equal(s.period, 1);
    assert_true(s.avg_progression * b.avg_progression > 0);
    assert_true(fabs(s.avg_progression - b.avg_progression) < 1e-8 * fabs(b.avg_progression));
    analysis_summary_free(&s);
    analysis_summary_free(&b);
}

/* A follow sweep (each value from the last one's final state) lands on every point after
 * two periods of its own (the warm start: the secant through the last two orbits), on the
 * attractor and to the average a follow sweep of brute-force runs (1000 periods at tol 1e-13
 * each) reaches; and the result is the same bit for bit on 1 and 2 threads. */
static void follow_sweep_warm_starts(void **state)
{
    (void)state;
    capsule_params p = ps2(0.8);
    sweep_config c;
    memset(&c, 0, sizeof c);
    c.param = params_find("nu");
    c.from = 0.5;
    c.to = 1.5;
    c.steps = 11;
    c.ic = SWEEP_FOLLOW;
    c.direction = SWEEP_BOTH;
    c.threads = 1;
    c.attractors = 1;
    c.run = task_run(CLI_TASK_SWEEP);
    sweep_config b = c, two = c;
    two.threads = 2;
    b.run.converge = b.run.land = b.run.from_cycle = 0;
    b.run.coarse_tol = b.run.cycle_tol = 0;
    b.run.transient = 1000;
    b.run.opt.tol = 1e-13;
    sweep_result r, r2, rb;
    assert_int_equal(sweep_run(&p, &c, &r, NULL, NULL), CAP_OK);
    assert_int_equal(sweep_run(&p, &two, &r2, NULL, NULL), CAP_OK);
    assert_int_equal(sweep_run(&p, &b, &rb, NULL, NULL), CAP_OK);
    int warm = 0;
    for (size_t i = 0; i < r.n; i++) {
        const sweep_point *a = &r.pts[i], *q = &rb.pts[i];
        assert_int_equal(a->s.status, CAP_OK);
        assert_memory_equal(&a->s.avg_progression, &r2.pts[i].s.avg_progression, sizeof(double));
        assert_int_equal(a->s.transient_used, r2.pts[i].s.transient_used);
        assert_string_equal(a->attractor.id, q->attractor.id);
        assert_int_equal(a->s.period, q->s.period);
        assert_true(fabs(a->s.avg_progression - q->s.avg_progression) <=
                    1e-9 * fabs(q->s.avg_progression));
        warm += a->s.transient_used <= 2 * a->s.period;
    }
    assert_true(warm >= (int)r.n - 2); /* the first of each pass starts cold */
    sweep_result_free(&r);
    sweep_result_free(&r2);
    sweep_result_free(&rb);
}

/* ---- the accuracy rule ---- */

/* What one engine's point came to. */
typedef struct outcome {
    char id[ATTRACTOR_ID_LEN]; /* the attractor's kind */
    int period, periodic;
    double avg, mu1;
    double pt[3];  /* basins: the orbit's canonical point */
    int fell_back; /* accelerated: its run did not land, or landed after a declined try */
} outcome;

/* An engine: its base parameters, the point at u in [0, 1)^2, and one point run with rc. */
typedef struct engine {
    const char *name;
    int task;
    double nu;   /* the base parameters: Table 2 PS2 at this nu */
    int axis[2]; /* the point's two values (axis[1] < 0: one) */
    double lo[2], hi[2];
    void (*run)(const struct engine *e, const capsule_params *base, const run_config *rc,
                const double *v, outcome *o);
} engine;

/* The run the engine made, again, for its landing counts (the same numbers: runs are
 * deterministic). */
static int fell_back(const engine *e, const capsule_params *base, const run_config *rc,
                     const double *v)
{
    if (!rc->land)
        return 0;
    capsule_params p = *base;
    for (int k = 0; k < 2; k++)
        if (e->axis[k] >= 0)
            params_set(&p, e->axis[k], v[k]);
    steady_summary s;
    analysis_run(&p, rc, NULL, &s, NULL);
    int f = s.status == CAP_OK && (!s.landed || s.land_declined > 0);
    analysis_summary_free(&s);
    return f;
}

/* A sweep's or map's point as an outcome. */
static void point_outcome(const attractor_brief *b, int period, double avg, outcome *o)
{
    snprintf(o->id, sizeof o->id, "%s", b->id);
    o->period = period;
    o->periodic = b->cls == ATTR_PERIODIC;
    o->avg = avg;
    o->mu1 = b->max_multiplier;
}

static void sweep_one(const engine *e, const capsule_params *base, const run_config *rc,
                      const double *v, outcome *o)
{
    sweep_config c;
    memset(&c, 0, sizeof c);
    c.param = e->axis[0];
    c.from = c.to = v[0];
    c.steps = 1;
    c.ic = SWEEP_FRESH;
    c.direction = SWEEP_UP;
    c.threads = 1;
    c.attractors = 1;
    c.run = *rc;
    sweep_result r;
    assert_int_equal(sweep_run(base, &c, &r, NULL, NULL), CAP_OK);
    point_outcome(&r.pts[0].attractor, r.pts[0].s.period, r.pts[0].s.avg_progression, o);
    sweep_result_free(&r);
    o->fell_back = fell_back(e, base, rc, v);
}

static void map_one(const engine *e, const capsule_params *base, const run_config *rc,
                    const double *v, outcome *o)
{
    map_config c;
    memset(&c, 0, sizeof c);
    c.x = (map_axis){e->axis[0], v[0], v[0], 1};
    c.y = (map_axis){e->axis[1], v[1], v[1], 1};
    c.threads = 1;
    c.attractors = 1;
    c.run = *rc;
    map_result r;
    assert_int_equal(map_run(base, &c, &r, NULL, NULL), CAP_OK);
    point_outcome(&r.pts[0].attractor, r.pts[0].s.period, r.pts[0].s.avg_progression, o);
    map_result_free(&r);
    o->fell_back = fell_back(e, base, rc, v);
}

/* A basins grid of one cell: its orbit (the catalogue's one entry), kind and canonical point. */
static void basins_one(const engine *e, const capsule_params *base, const run_config *rc,
                       const double *v, outcome *o)
{
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){e->axis[0], v[0], v[0], 1};
    c.y = (map_axis){e->axis[1], v[1], v[1], 1};
    c.run = *rc;
    c.attr.opt = rc->opt;
    basins_result r;
    assert_int_equal(basins_run(base, &c, &r, NULL, NULL), CAP_OK);
    const basins_cell *cell = &r.cells[0];
    memset(o, 0, sizeof *o);
    o->period = cell->period;
    o->periodic = cell->cls == ATTR_PERIODIC;
    o->avg = cell->avg_progression;
    if (cell->entry >= 0) {
        const attractor_orbit *a = &r.cat.e[cell->entry].orbit;
        attractor_kind(a, o->id, sizeof o->id);
        o->mu1 = a->mod[0];
        memcpy(o->pt, a->pts[0], sizeof o->pt);
    } else {
        snprintf(o->id, sizeof o->id, "%s", cell->cls == ATTR_STOPPED ? "stopped" : "none");
        o->mu1 = NAN;
    }
    basins_result_free(&r);
    o->fell_back = fell_back(e, base, rc, v);
}

typedef struct tally {
    int points, agree, fell_back, lengthened, noperiod, near_zero;
} tally;

/* A fixed sequence in [0, 1) (a 64-bit LCG): the same points on every machine. */
static double uniform(uint64_t *x)
{
    *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*x >> 11) / 9007199254740992.0;
}

/* The brute force: 1000 fixed periods (more where the orbit's contraction per period,
 * |mu1|^(1/period), would leave it 1e-9 short after 1000: ln(1e-12) over its log), then the
 * whole cycles of 100 periods recorded, at tol (events located to tol too). */
static run_config brute_run(const run_config *rc, const outcome *a, double tol, tally *t)
{
    double mu1 = a->periodic && a->period > 0 ? pow(a->mu1, 1.0 / a->period) : NAN;
    run_config b = *rc;
    b.converge = b.land = b.from_cycle = 0;
    b.coarse_tol = b.cycle_tol = 0;
    b.transient = 1000;
    b.periods = a->period > 0 ? a->period * (100 / a->period) : 100; /* whole cycles */
    b.opt.tol = b.opt.event_tol = tol;
    if (mu1 > 0 && mu1 < 1 && pow(mu1, 1000) > 1e-9) {
        b.transient = (int)fmin(20000, ceil(log(1e-12) / log(mu1)));
        if (t)
            t->lengthened++;
    }
    return b;
}

/*
 * n points of engine e against the brute force at tol 1e-14: the same attractor (basins: the
 * same orbit) and period, and for a periodic one the average within 1e-9 relative or 1e-12
 * absolute. Near zero (|avg| < 1e-3, where the absolute bound rules) the brute force's own
 * error is of that order too (thousands of periods at a tolerance near the rounding of the
 * doubles): there the bound is widened by its change from tol 1e-13, and the average is held
 * to the nearer of the two brute forces (at the pitchfork of PS1, a self-symmetric orbit whose
 * average is 0 exactly: 7e-12 at tol 1e-14, 1.4e-12 at 1e-13).
 */
static void check_engine(const engine *e, int n, uint64_t seed, tally *t)
{
    capsule_params base = ps2(e->nu);
    run_config rc = task_run(e->task);
    for (int i = 0; i < n; i++) {
        double v[2];
        for (int k = 0; k < 2; k++)
            v[k] = e->lo[k] + (e->hi[k] - e->lo[k]) * uniform(&seed);
        outcome a, b, b13;
        memset(&a, 0, sizeof a);
        b = b13 = a;
        e->run(e, &base, &rc, v, &a);
        run_config brute = brute_run(&rc, &a, 1e-14, t);
        e->run(e, &base, &brute, v, &b);
        double slack = 0;
        if (a.periodic && fabs(b.avg) < 1e-3) {
            run_config b2 = brute_run(&rc, &a, 1e-13, NULL);
            e->run(e, &base, &b2, v, &b13);
            slack = fabs(b13.avg - b.avg);
            t->near_zero++;
        }
        int same = !strcmp(a.id, b.id) && a.period == b.period && a.periodic == b.periodic;
        for (int k = 0; same && e->run == basins_one && a.periodic && k < 3; k++)
            same = fabs(a.pt[k] - b.pt[k]) < 1e-6;
        double d = fabs(a.avg - b.avg);
        if (slack > 0)
            d = fmin(d, fabs(a.avg - b13.avg));
        int ok = same && (!a.periodic || d <= fmax(1e-9 * fabs(b.avg), 1e-12) + slack);
        t->points++;
        t->agree += ok;
        t->noperiod += !a.periodic;
        t->fell_back += a.fell_back;
        if (!ok)
            printf("accuracy rule, %s at (%.17g, %.17g): %s period %d avg %.17g; brute force %s "
                   "period %d avg %.17g (tol 1e-13: %.17g)\n",
                   e->name, v[0], v[1], a.id, a.period, a.avg, b.id, b.period, b.avg, b13.avg);
    }
}

static void accuracy_rule(void **state)
{
    (void)state;
    const char *env = getenv("CAPSULE_ACCURACY_POINTS");
    int n = env ? atoi(env) : 4;
    if (n < 1)
        n = 1;
    int nu = params_find("nu"), rho = params_find("rho");
    int th = params_find("theta0"), dth = params_find("dtheta0");
    const engine engines[3] = {
        {"sweep (Table 2 PS2, nu in [0.01, 5.1])",
         CLI_TASK_SWEEP,
         0.8,
         {nu, -1},
         {0.01, 0},
         {5.1, 0},
         sweep_one},
        {"map (Table 2 PS1, rho in [0.5, 1.2] x nu in [0.01, 5.1])",
         CLI_TASK_SWEEP,
         0.8,
         {rho, nu},
         {0.5, 0.01},
         {1.2, 5.1},
         map_one},
        {"basins (Table 2 PS2 nu = 1.3, theta0 in [-pi, pi] x dtheta0 in [-3, 3])",
         CLI_TASK_BASINS,
         1.3,
         {th, dth},
         {-M_PI, -3},
         {M_PI, 3},
         basins_one},
    };
    int bad = 0;
    for (int k = 0; k < 3; k++) {
        tally t = {0};
        check_engine(&engines[k], n, 24 + (uint64_t)k, &t);
        printf("accuracy rule, %s: %d points, %d agree with the brute force (%d without a "
               "period: attractor and period only; %d near zero); %d fell back (declined, or "
               "waited); %d brute-force runs longer than 1000 periods\n",
               engines[k].name, t.points, t.agree, t.noperiod, t.near_zero, t.fell_back,
               t.lengthened);
        bad += t.points - t.agree;
    }
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lands_on_the_orbit),
        cmocka_unit_test(declines_the_other_attractor),
        cmocka_unit_test(declines_an_unstable_orbit),
        cmocka_unit_test(follow_sweep_warm_starts),
        cmocka_unit_test(accuracy_rule),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
