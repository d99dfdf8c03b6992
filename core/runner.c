/*
 * The runner (runner.h) and its threaded backend. The backend starts job->threads - 1 threads
 * (C11) beside the caller; each takes the next item from an atomic counter and runs it with
 * its own context, so an item is run once whichever thread takes it, and a thread that fails
 * to start only means fewer workers. Progress goes through one mutex: a finished point always
 * reports (the callback is serialised), a tick only when the mutex is free, so a tick never
 * waits on another thread. A stop (the callback's, or a tick's) is one atomic flag that every
 * item reads through runner_stopped after each step of its runs and every worker before
 * taking the next item.
 *
 * The configuration hash is FNV-1a (64 bits) over the values in a fixed byte order, so two
 * processes of one program agree on it whenever their configurations agree.
 */
#include "runner.h"
#include "status.h"

#include <stdlib.h>
#include <string.h>
#include <threads.h>
#include <time.h>

double runner_now(void)
{
    struct timespec t;
    if (timespec_get(&t, TIME_UTC) != TIME_UTC)
        return 0.0;
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int runner_stopped(runner_ctx *x)
{
    if (atomic_load_explicit(x->stop, memory_order_relaxed))
        return 1;
    if (!x->tick || (++x->calls & 15u) != 0)
        return 0;
    double t = runner_now();
    /* a wall clock set back by more than a tick starts the count again */
    if (t < x->next && t > x->next - 2 * RUNNER_TICK)
        return 0;
    x->next = t + RUNNER_TICK;
    if (x->tick(x)) {
        atomic_store(x->stop, 1);
        return 1;
    }
    return 0;
}

int runner_tau_hook(void *x, double tau)
{
    (void)tau;
    return runner_stopped(x);
}

int runner_cancel_hook(void *x)
{
    return runner_stopped(x);
}

int runner_steady(const capsule_params *p, const run_config *rc, const double *y0, runner_ctx *x,
                  steady_summary *s)
{
    run_config own = *rc;
    own.progress = runner_tau_hook;
    own.progress_user = x;
    analysis_run(p, &own, y0, s, NULL);
    return s->status == CAP_CANCELLED ? CAP_CANCELLED : CAP_OK;
}

void runner_point(runner_ctx *x, size_t index)
{
    if (x->point)
        x->point(x, index);
}

int runner_run(const runner_backend *b, runner_job *job)
{
    if (!b)
        b = &runner_threads;
    job->elsewhere = 0;
    return b->run(b, job);
}

typedef struct pool {
    runner_job *job;
    atomic_size_t next;
    atomic_int stop;
    mtx_t lock;
    size_t done, total; /* points, under lock */
} pool;

static int pool_tick(runner_ctx *x)
{
    pool *p = x->backend;
    runner_job *j = p->job;
    if (!j->progress || mtx_trylock(&p->lock) != thrd_success)
        return 0;
    int stop = j->progress(j->progress_user, RUNNER_NONE, p->done, p->total);
    mtx_unlock(&p->lock);
    return stop;
}

static void pool_point(runner_ctx *x, size_t index)
{
    pool *p = x->backend;
    runner_job *j = p->job;
    mtx_lock(&p->lock);
    p->done++;
    if (j->progress && j->progress(j->progress_user, index, p->done, p->total))
        atomic_store(&p->stop, 1);
    mtx_unlock(&p->lock);
}

static int pool_worker(void *arg)
{
    pool *p = arg;
    runner_job *j = p->job;
    runner_ctx x = {.stop = &p->stop, .tick = pool_tick, .point = pool_point, .backend = p};
    x.next = runner_now() + RUNNER_TICK;
    while (!atomic_load(&p->stop)) {
        size_t i = atomic_fetch_add(&p->next, 1);
        if (i >= j->n)
            break;
        if (j->run(j->user, i, &x) == CAP_OK && j->points == 0)
            pool_point(&x, i);
    }
    return 0;
}

static int threads_run(const runner_backend *b, runner_job *job)
{
    (void)b;
    pool p = {.job = job, .total = job->points ? job->points : job->n};
    atomic_init(&p.next, 0);
    atomic_init(&p.stop, 0);
    if (mtx_init(&p.lock, mtx_plain) != thrd_success)
        return CAP_ENOMEM;
    size_t n = job->threads > 1 ? (size_t)job->threads : 1;
    if (n > job->n)
        n = job->n ? job->n : 1;
    thrd_t *th = n > 1 ? calloc(n, sizeof *th) : NULL;
    size_t started = 0;
    for (size_t t = 1; th && t < n; t++, started++)
        if (thrd_create(&th[t], pool_worker, &p) != thrd_success)
            break;
    pool_worker(&p);
    for (size_t t = 1; t <= started; t++)
        thrd_join(th[t], NULL);
    free(th);
    mtx_destroy(&p.lock);
    return atomic_load(&p.stop) ? CAP_CANCELLED : CAP_OK;
}

const runner_backend runner_threads = {"threads", threads_run, NULL};

uint64_t runner_hash(uint64_t h, const void *bytes, size_t n)
{
    const unsigned char *b = bytes;
    for (size_t i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

uint64_t runner_hash_int(uint64_t h, long long v)
{
    unsigned char b[8];
    uint64_t u = (uint64_t)v;
    for (int k = 0; k < 8; k++)
        b[k] = (unsigned char)(u >> (8 * k));
    return runner_hash(h, b, sizeof b);
}

uint64_t runner_hash_double(uint64_t h, double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return runner_hash_int(h, (long long)u);
}

uint64_t runner_hash_text(uint64_t h, const char *s)
{
    size_t n = s ? strlen(s) : 0;
    h = runner_hash_int(h, s ? (long long)n : -1);
    return runner_hash(h, s ? s : "", n);
}

uint64_t runner_hash_params(uint64_t h, const capsule_params *p)
{
    for (size_t i = 0; i < params_count(); i++)
        if (params_is_primary((int)i)) {
            h = runner_hash_text(h, params_info(i)->name);
            h = runner_hash_double(h, params_get(p, (int)i));
        }
    return h;
}

uint64_t runner_hash_run(uint64_t h, const run_config *rc)
{
    const long long ints[] = {rc->transient,        rc->periods,    rc->samples,
                              rc->record_transient, rc->converge,   rc->transient_max,
                              rc->from_cycle,       rc->opt.locate, rc->opt.variational};
    const double dbls[] = {rc->conv_tol, rc->coarse_tol,   rc->opt.tol,
                           rc->opt.dt,   rc->opt.max_step, rc->opt.event_tol};
    for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++)
        h = runner_hash_int(h, ints[k]);
    for (size_t k = 0; k < sizeof dbls / sizeof dbls[0]; k++)
        h = runner_hash_double(h, dbls[k]);
    return runner_hash_text(h, rc->opt.method ? rc->opt.method->name : NULL);
}
