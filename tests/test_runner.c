/*
 * The runner (core/runner.c): every item run once and the results the same on 1, 2, 3 and 8
 * threads; the progress callback serialised, once per point, and its stop; a stop that reaches
 * inside a long point: a sweep (fresh and following), a map in its Lyapunov run and basins
 * return within 50 ms of the request, where the point would run for seconds; the configuration
 * hash changes with every parameter, run option and engine setting and not with the thread
 * count; an engine's pack and unpack carry an item's results exactly and refuse bytes cut short,
 * lengthened or out of range (a backend that moves them, as the MPI one does, gives the same
 * results as the threads).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <time.h>

#include "basins.h"
#include "map.h"
#include "runner.h"
#include "status.h"
#include "sweep.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A toy job: item i iterates the logistic map 2000 + i times from 0.1 + i / 10^4, counting
 * its runs; the progress callback checks it is serialised. */
typedef struct toy {
    size_t n;
    double *value;
    atomic_int *runs;
    size_t calls, last_done, stop_at;
    int out_of_order;
} toy;

static int toy_run(void *user, size_t i, runner_ctx *x)
{
    toy *t = user;
    double v = 0.1 + (double)i * 1e-4;
    for (size_t k = 0; k < 2000 + i; k++) {
        v = 3.9 * v * (1 - v);
        if (runner_stopped(x))
            return CAP_CANCELLED;
    }
    t->value[i] = v;
    atomic_fetch_add(&t->runs[i], 1);
    return CAP_OK;
}

static int toy_progress(void *user, size_t index, size_t done, size_t total)
{
    toy *t = user;
    if (index == RUNNER_NONE)
        return 0;
    /* serialised: each call sees the count the one before it left, plus one */
    size_t seen = t->last_done;
    for (volatile int spin = 0; spin < 200; spin++)
        ;
    if (done != seen + 1 || total != t->n || index >= t->n)
        t->out_of_order = 1;
    t->last_done = done;
    t->calls++;
    return t->stop_at && done >= t->stop_at;
}

static int toy_job(toy *t, int threads, size_t stop_at)
{
    memset(t->value, 0, t->n * sizeof *t->value);
    for (size_t i = 0; i < t->n; i++)
        atomic_init(&t->runs[i], 0);
    t->calls = t->last_done = 0;
    t->out_of_order = 0;
    t->stop_at = stop_at;
    runner_job j = {.n = t->n,
                    .threads = threads,
                    .run = toy_run,
                    .user = t,
                    .progress = toy_progress,
                    .progress_user = t};
    return runner_run(NULL, &j);
}

static void items_once_whatever_the_threads(void **state)
{
    (void)state;
    toy t = {.n = 3000};
    t.value = calloc(t.n, sizeof *t.value);
    t.runs = calloc(t.n, sizeof *t.runs);
    double *first = calloc(t.n, sizeof *first);
    assert_non_null(t.value);
    assert_non_null(t.runs);
    assert_non_null(first);
    const int threads[] = {1, 2, 3, 8};
    for (int k = 0; k < 4; k++) {
        assert_int_equal(toy_job(&t, threads[k], 0), CAP_OK);
        for (size_t i = 0; i < t.n; i++)
            assert_int_equal(atomic_load(&t.runs[i]), 1);
        assert_int_equal(t.calls, t.n);
        assert_false(t.out_of_order);
        if (k == 0)
            memcpy(first, t.value, t.n * sizeof *first);
        assert_memory_equal(first, t.value, t.n * sizeof *first);
    }
    /* a stop from the callback: CAP_CANCELLED, no item twice, the rest not run */
    assert_int_equal(toy_job(&t, 3, 100), CAP_CANCELLED);
    size_t ran = 0;
    for (size_t i = 0; i < t.n; i++) {
        assert_true(atomic_load(&t.runs[i]) <= 1);
        ran += (size_t)atomic_load(&t.runs[i]);
    }
    assert_true(ran >= 100 && ran < 200);
    free(first);
    free(t.value);
    free(t.runs);
}

/* The stop request: set by another thread at a time it records; the progress callback (the
 * runner's ticks and points) passes it on. */
typedef struct asker {
    double delay, at;
    atomic_int asked;
    size_t ticks, points;
} asker;

static int asker_thread(void *arg)
{
    asker *a = arg;
    struct timespec d = {0, (long)(a->delay * 1e9)};
    thrd_sleep(&d, NULL);
    a->at = now();
    atomic_store(&a->asked, 1);
    return 0;
}

static int ask_progress(void *user, size_t index, size_t done, size_t total)
{
    (void)done;
    (void)total;
    asker *a = user;
    if (index == RUNNER_NONE)
        a->ticks++;
    else
        a->points++;
    return atomic_load(&a->asked);
}

/* Start the asker: a stop `delay` s from now. */
static thrd_t ask_after(asker *a, double delay)
{
    memset(a, 0, sizeof *a);
    a->delay = delay;
    atomic_init(&a->asked, 0);
    thrd_t t;
    assert_int_equal(thrd_create(&t, asker_thread, a), thrd_success);
    return t;
}

/* The engine `what` has returned: within 50 ms of the stop request. */
static void answered(asker *a, thrd_t t, const char *what)
{
    double late = now() - a->at;
    thrd_join(t, NULL);
    print_message("%s: returned %.1f ms after the stop, %zu ticks\n", what, 1e3 * late, a->ticks);
    assert_true(late >= 0 && late < 0.050);
}

/* A point that runs 10^6 forcing periods (seconds at least): the stop 300 ms in. */
static void long_sweep(sweep_config *c, int ic, int dir, int threads)
{
    memset(c, 0, sizeof *c);
    c->param = params_find("nu");
    c->from = 0.5;
    c->to = 1.0;
    c->steps = 3;
    c->ic = ic;
    c->direction = dir;
    c->threads = threads;
    analysis_config_default(&c->run);
    c->run.transient = 1000000;
    c->run.periods = 10;
    c->run.samples = 0;
}

static void stop_inside_a_sweep_point(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    const int ic[2] = {SWEEP_FRESH, SWEEP_FOLLOW}, dir[2] = {SWEEP_UP, SWEEP_BOTH};
    for (int k = 0; k < 2; k++) {
        sweep_config c;
        long_sweep(&c, ic[k], dir[k], 2);
        sweep_result r;
        asker a;
        thrd_t t = ask_after(&a, 0.3);
        assert_int_equal(sweep_run(&p, &c, &r, ask_progress, &a), CAP_CANCELLED);
        answered(&a, t, k ? "sweep, following" : "sweep, fresh");
        assert_int_equal(a.points, 0); /* stopped inside the first points */
        assert_true(a.ticks >= 10);    /* the ticks of the long points, every 10 ms */
        for (size_t i = 0; i < r.n; i++)
            assert_int_equal(r.pts[i].done, 0);
        sweep_result_free(&r);
    }
}

static void stop_inside_a_lyapunov_run(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    /* the transient converges in a few periods; the stability columns then integrate 10^5
     * periods of the variational flow (Benettin's method: seconds) */
    map_config c = {.x = {params_find("rho"), 0.9, 0.95, 2},
                    .y = {params_find("nu"), 0.8, 0.8, 1},
                    .threads = 2,
                    .stability = 1};
    analysis_config_default(&c.run);
    c.run.converge = 1;
    c.run.from_cycle = 1;
    c.run.transient = 100;
    c.run.periods = 100000;
    c.run.samples = 0;
    map_result m;
    asker a;
    thrd_t t = ask_after(&a, 0.3);
    assert_int_equal(map_run(&p, &c, &m, ask_progress, &a), CAP_CANCELLED);
    answered(&a, t, "map --stability");
    for (int k = 0; k < 2; k++) {
        assert_int_equal(m.pts[k].s.status, CAP_CANCELLED);
        assert_true(isnan(m.pts[k].s.avg_progression) && isnan(m.pts[k].lyapunov_max));
    }
    map_result_free(&m);
}

static void stop_inside_basins(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){params_find("theta0"), -1, 1, 2};
    c.y = (map_axis){params_find("dtheta0"), 0, 0, 1};
    c.threads = 2;
    c.run.transient = 1000000;
    c.run.periods = 10;
    basins_result b;
    asker a;
    thrd_t t = ask_after(&a, 0.3);
    assert_int_equal(basins_run(&p, &c, &b, ask_progress, &a), CAP_CANCELLED);
    answered(&a, t, "basins");
    assert_int_equal(b.cells[0].status, CAP_CANCELLED);
    assert_int_equal(b.cells[1].status, CAP_CANCELLED);
    assert_int_equal(b.cat.runs, 0);
    basins_result_free(&b);
}

/* A backend that records the job and runs it on the threads. */
static runner_job seen;
static int record_run(const runner_backend *b, runner_job *job)
{
    (void)b;
    seen = *job;
    return runner_threads.run(&runner_threads, job);
}
static const runner_backend recorder = {"record", record_run, NULL};

static uint64_t sweep_hash(const capsule_params *p, sweep_config c)
{
    c.backend = &recorder;
    c.run.transient = 2;
    c.run.periods = 2;
    c.steps = c.steps > 3 ? 3 : c.steps;
    sweep_result r;
    assert_int_equal(sweep_run(p, &c, &r, NULL, NULL), CAP_OK);
    sweep_result_free(&r);
    assert_string_equal(seen.kind, "sweep");
    return seen.config;
}

static void hash_covers_the_configuration(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    uint64_t h0 = runner_hash_params(RUNNER_HASH0, &p);
    assert_true(h0 == runner_hash_params(RUNNER_HASH0, &p));
    for (size_t i = 0; i < params_count(); i++) {
        if (!params_is_primary((int)i))
            continue;
        capsule_params q = p;
        const param_info *e = params_info(i);
        double v = params_get(&q, (int)i);
        double w = e->kind == PK_CHOICE ? (v == 0 ? 1 : 0) : v != 0 ? v * (1 + 1e-12) : 0.125;
        params_set_unchecked(&q, (int)i, w);
        assert_true(runner_hash_params(RUNNER_HASH0, &q) != h0);
    }
    run_config rc;
    analysis_config_default(&rc);
    uint64_t r0 = runner_hash_run(RUNNER_HASH0, &rc);
    run_config v[12];
    for (int k = 0; k < 12; k++)
        v[k] = rc;
    v[0].transient++;
    v[1].periods++;
    v[2].samples++;
    v[3].record_transient = 1;
    v[4].converge = 1;
    v[5].conv_tol *= 2;
    v[6].transient_max++;
    v[7].from_cycle = 1;
    v[8].coarse_tol = 1e-8;
    v[9].opt.tol *= 2;
    v[10].opt.locate = !rc.opt.locate;
    v[11].opt.method = stepper_find("rk4");
    for (int k = 0; k < 12; k++)
        assert_true(runner_hash_run(RUNNER_HASH0, &v[k]) != r0);
    /* an engine hashes its own settings and the parameters, not its thread count */
    sweep_config c;
    long_sweep(&c, SWEEP_FRESH, SWEEP_UP, 1);
    uint64_t s0 = sweep_hash(&p, c);
    sweep_config d = c;
    d.threads = 3;
    assert_true(sweep_hash(&p, d) == s0);
    assert_int_equal(seen.threads, 3);
    sweep_config e[6];
    for (int k = 0; k < 6; k++)
        e[k] = c;
    e[0].steps = 2;
    e[1].from = 0.6;
    e[2].param = params_find("rho");
    e[3].ic = SWEEP_FOLLOW;
    e[4].stability = 1;
    e[5].attractors = 1;
    for (int k = 0; k < 6; k++)
        assert_true(sweep_hash(&p, e[k]) != s0);
    capsule_params q = p;
    params_set(&q, params_find("h"), p.h * 1.001);
    assert_true(sweep_hash(&q, c) != s0);
}

/* A backend that moves every item's results through its bytes, as a distributed one does:
 * run on the threads, then each item packed, refused cut short, lengthened or with a field out
 * of range (a sweep's and a map's first point), and unpacked over itself. */
static int refused, corrupt;
static void corrupt_point(runner_job *job, size_t i, unsigned char *buf, size_t n)
{
    if (strcmp(job->kind, "sweep") == 0 && n >= sizeof(sweep_point)) {
        sweep_point pt, bad;
        memcpy(&pt, buf, sizeof pt);
        for (int k = 0; k < 4; k++) {
            bad = pt;
            if (k == 0)
                bad.npoincare = 1 << 20; /* more thetas than the bytes and the periods */
            else if (k == 1)
                bad.value += 1e-3; /* not the layout's point */
            else if (k == 2)
                memset(bad.attractor.id, 'x', sizeof bad.attractor.id); /* no NUL */
            else
                bad.s.period = ANALYSIS_MAX_PERIOD + 1;
            memcpy(buf, &bad, sizeof bad);
            corrupt += job->unpack(job->user, i, buf, n) == CAP_EINVAL;
        }
        memcpy(buf, &pt, sizeof pt);
    } else if (strcmp(job->kind, "map") == 0 && n == sizeof(map_point)) {
        map_point pt, bad;
        memcpy(&pt, buf, sizeof pt);
        for (int k = 0; k < 3; k++) {
            bad = pt;
            if (k == 0)
                bad.y = -bad.y - 1;
            else if (k == 1)
                bad.s.status = 1000;
            else
                bad.attractor.period = -1;
            memcpy(buf, &bad, sizeof bad);
            corrupt += job->unpack(job->user, i, buf, n) == CAP_EINVAL;
        }
        memcpy(buf, &pt, sizeof pt);
    }
}

static int loop_run(const runner_backend *b, runner_job *job)
{
    (void)b;
    int st = runner_threads.run(&runner_threads, job);
    for (size_t i = 0; i < job->n; i++) {
        size_t n = job->pack(job->user, i, NULL, 0);
        unsigned char *buf = calloc(n + 1, 1);
        assert_non_null(buf);
        assert_int_equal(job->pack(job->user, i, buf, n), n);
        if (n) {
            refused += job->unpack(job->user, i, buf, n - 1) == CAP_EINVAL;
            refused += job->unpack(job->user, i, buf, n + 1) == CAP_EINVAL;
        }
        if (i == 0)
            corrupt_point(job, i, buf, n);
        assert_int_equal(job->unpack(job->user, i, buf, n), CAP_OK);
        free(buf);
    }
    return st;
}
static const runner_backend loopback = {"loopback", loop_run, NULL};

static void bytes_carry_the_results(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    /* sweeps: fresh (an item a point) and following both ways (an item a pass of 4) */
    for (int ic = SWEEP_FRESH; ic <= SWEEP_FOLLOW; ic++) {
        sweep_config c;
        long_sweep(&c, ic, SWEEP_BOTH, 2);
        c.steps = 4;
        c.run.transient = 20;
        c.run.periods = 8;
        c.attractors = 1;
        sweep_result a, b;
        assert_int_equal(sweep_run(&p, &c, &a, NULL, NULL), CAP_OK);
        c.backend = &loopback;
        refused = corrupt = 0;
        assert_int_equal(sweep_run(&p, &c, &b, NULL, NULL), CAP_OK);
        assert_int_equal(refused, 2 * (ic == SWEEP_FRESH ? 8 : 2));
        assert_int_equal(corrupt, 4);
        for (size_t i = 0; i < a.n; i++) {
            sweep_point x = a.pts[i], y = b.pts[i];
            assert_int_equal(x.npoincare, 8);
            assert_memory_equal(x.theta_poincare, y.theta_poincare, 8 * sizeof(double));
            x.theta_poincare = y.theta_poincare = NULL;
            assert_memory_equal(&x, &y, sizeof x);
        }
        sweep_result_free(&a);
        sweep_result_free(&b);
    }
    /* a map with stability and attractors, and basins by state and a census */
    map_config m = {.x = {params_find("rho"), 0.8, 1.1, 3},
                    .y = {params_find("nu"), 0.5, 1.5, 2},
                    .threads = 2,
                    .stability = 1,
                    .attractors = 1};
    analysis_config_default(&m.run);
    m.run.transient = 30;
    m.run.periods = 10;
    m.run.samples = 0;
    map_result ma, mb;
    assert_int_equal(map_run(&p, &m, &ma, NULL, NULL), CAP_OK);
    m.backend = &loopback;
    refused = corrupt = 0;
    assert_int_equal(map_run(&p, &m, &mb, NULL, NULL), CAP_OK);
    assert_int_equal(refused, 12);
    assert_int_equal(corrupt, 3);
    assert_memory_equal(ma.pts, mb.pts, 6 * sizeof *ma.pts);
    map_result_free(&ma);
    map_result_free(&mb);
    for (int census = 0; census < 2; census++) {
        basins_config c;
        basins_config_default(&c);
        c.x = census ? (map_axis){params_find("rho"), 0.8, 1.1, 2}
                     : (map_axis){params_find("theta0"), -2, 2, 3};
        c.y = census ? (map_axis){params_find("nu"), 1.0, 1.3, 1}
                     : (map_axis){params_find("dtheta0"), -1, 1, 2};
        c.starts = census ? 2 : 0;
        c.threads = 2;
        c.run.transient = 40;
        c.run.periods = 10;
        c.attr.chaos_periods = 20;
        basins_result ba, bb;
        assert_int_equal(basins_run(&p, &c, &ba, NULL, NULL), CAP_OK);
        c.backend = &loopback;
        refused = 0;
        assert_int_equal(basins_run(&p, &c, &bb, NULL, NULL), CAP_OK);
        assert_int_equal(refused, 2 * 6 + 2 * 2 * census);
        size_t cells = (size_t)ba.nx * ba.ny;
        assert_memory_equal(ba.cells, bb.cells, cells * sizeof *ba.cells);
        assert_int_equal(ba.cat.n, bb.cat.n);
        assert_memory_equal(ba.cat.e, bb.cat.e, (size_t)ba.cat.n * sizeof *ba.cat.e);
        basins_result_free(&ba);
        basins_result_free(&bb);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(items_once_whatever_the_threads),
        cmocka_unit_test(stop_inside_a_sweep_point),
        cmocka_unit_test(stop_inside_a_lyapunov_run),
        cmocka_unit_test(stop_inside_basins),
        cmocka_unit_test(hash_covers_the_configuration),
        cmocka_unit_test(bytes_carry_the_results),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
