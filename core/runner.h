/*
 * The runner: a parallel for over n items, the one loop under every engine that runs many
 * independent runs (sweep.c, map.c, basins.c). An engine is a layout (its results laid out,
 * nothing run), an item function that fills the results of item i and nothing else, and a
 * finish over the results in index order; so the result does not depend on the thread count
 * nor on where the items ran.
 *
 * A backend decides where the items run: runner_threads runs them on the threads of this
 * process; a distributed backend (build/capsule-mpi's, app/mpi) runs them on other processes
 * and moves each item's finished results to one of them as bytes through the job's pack and
 * unpack, which never carry a pointer and check every field they read.
 *
 * Progress and cancel are one callback, called serialised after every finished point and,
 * while items run, every RUNNER_TICK seconds: a non-zero return stops the job. An item hands
 * runner_tau_hook (a run_config's progress) or runner_cancel_hook (the attractor, Floquet and
 * Lyapunov configs' cancel) down into its runs, which ask it after every step, so a stop
 * reaches inside a long run within milliseconds.
 */
#ifndef CAPSULE_RUNNER_H
#define CAPSULE_RUNNER_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "analysis.h"
#include "params.h"

/* The index of a progress call that is not about one point: a tick while items run, or a
 * backend that only counts the points done elsewhere. */
#define RUNNER_NONE ((size_t)-1)
/* Seconds between the ticks of the progress callback while items run. */
#define RUNNER_TICK 0.01

/* After point `index` is finished (or RUNNER_NONE: a tick), `done` of `total` points being
 * done; called serialised. Return non-zero to stop the job. */
typedef int (*runner_progress)(void *user, size_t index, size_t done, size_t total);

/* What an item function is handed (filled by the backend): the stop flag and the backend's
 * hooks. Items use it only through the functions below. */
typedef struct runner_ctx {
    atomic_int *stop; /* set: every item stops */
    /* every RUNNER_TICK while an item runs: the progress tick; non-zero stops the job */
    int (*tick)(struct runner_ctx *x);
    /* point `index` of the job is finished */
    void (*point)(struct runner_ctx *x, size_t index);
    void *backend;
    unsigned calls; /* steps since the clock was last read */
    double next;    /* when the next tick is due (runner_now) */
} runner_ctx;

typedef struct runner_job {
    size_t n;      /* items 0..n-1 */
    size_t points; /* progress points: 0, one per item (reported when it completes); else the
                    * items report each of theirs with runner_point */
    int threads;   /* the threaded backend's threads (>= 1) */
    /* Run item i into the engine's results: CAP_OK when it completed, CAP_CANCELLED when the
     * context stopped it part way (what it finished stays, marked so by the engine). */
    int (*run)(void *user, size_t i, runner_ctx *x);
    /* For a backend whose processes do not share memory: write what item i finished as
     * bytes into buf (cap bytes) and return the size, or with buf NULL the size it needs (0:
     * nothing finished); store such bytes as item i's results, checking every field (CAP_OK,
     * else CAP_EINVAL and nothing stored). */
    size_t (*pack)(void *user, size_t i, unsigned char *buf, size_t cap);
    int (*unpack)(void *user, size_t i, const unsigned char *buf, size_t len);
    void *user;
    const char *kind; /* the engine ("sweep", "map", "basins"), for messages */
    /* a hash of everything the results depend on (runner_hash_*): the processes of a
     * distributed backend must agree on it */
    uint64_t config;
    runner_progress progress; /* may be NULL */
    void *progress_user;
    /* set by the backend: 1 when the results were gathered in another process, so that this
     * one holds only its own items' (the engine does not finish them) */
    int elsewhere;
} runner_job;

/* Where the items run: run(b, job) returns CAP_OK, CAP_CANCELLED (the progress callback or a
 * stop asked; the items done are in place), CAP_ENOMEM, or CAP_EREMOTE. */
typedef struct runner_backend {
    const char *name;
    int (*run)(const struct runner_backend *b, runner_job *job);
    void *user;
} runner_backend;

/* The threads of this process (C11 threads), job->threads of them, the caller one. */
extern const runner_backend runner_threads;

/* Run job on b (NULL: runner_threads); as runner_backend.run. */
int runner_run(const runner_backend *b, runner_job *job);

/* Inside an item: 1 when it should stop. Cheap (an atomic load; the clock every 16 calls), so
 * a run may ask after every step. */
int runner_stopped(runner_ctx *x);
/* runner_stopped as a run_config progress hook and as a cancel hook (user = the context). */
int runner_tau_hook(void *x, double tau);
int runner_cancel_hook(void *x);
/* Inside an item: analysis_run of p from y0 (NULL: p's initial state) with rc's progress hook
 * replaced by x's, into s (analysis_summary_free it). CAP_CANCELLED when x stopped the run,
 * else CAP_OK (the run's own status is s->status). */
int runner_steady(const capsule_params *p, const run_config *rc, const double *y0, runner_ctx *x,
                  steady_summary *s);
/* Inside an item of a job with points: point `index` is finished. */
void runner_point(runner_ctx *x, size_t index);
/* Seconds on a clock that only goes forward between calls in one run (C11 timespec_get). */
double runner_now(void);

/* The configuration hash: 64-bit FNV-1a over the bytes, values and texts fed to it in turn,
 * starting from RUNNER_HASH0. A double is hashed by its bits, a text with its length. */
#define RUNNER_HASH0 0xcbf29ce484222325ull
uint64_t runner_hash(uint64_t h, const void *bytes, size_t n);
uint64_t runner_hash_int(uint64_t h, long long v);
uint64_t runner_hash_double(uint64_t h, double v);
uint64_t runner_hash_text(uint64_t h, const char *s);
/* Every parameter of the table (params.h) and every field of a run configuration that the
 * results depend on (its progress hook excluded). */
uint64_t runner_hash_params(uint64_t h, const capsule_params *p);
uint64_t runner_hash_run(uint64_t h, const run_config *rc);

#endif
