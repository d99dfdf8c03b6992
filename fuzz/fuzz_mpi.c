/*
 * libFuzzer harness for what an MPI rank receives (app/mpi/mpi_wire.c), without MPI. The first
 * byte picks the message: 0-4 a rank's results for a small job of each engine (a fresh sweep, a
 * following sweep both ways, a map with its stability and attractor columns, basins by state,
 * a census), taken by mpi_results_take through a backend that runs no item, after which the
 * engine finishes over whatever was stored (the basins catalogue from the orbits as received);
 * 5 the ranks' hellos (mpi_hello_decode, which must read back what it decodes, and
 * mpi_hello_agree). The sanitizers see every read; a refusal must leave nothing half-trusted.
 *
 * The seeds in fuzz/corpus/mpi are real messages: built with -DFUZZ_MPI_SEEDS, this file is a
 * program that runs the five jobs on the threads and writes what a rank would send for each,
 * and two hellos (cc -DFUZZ_MPI_SEEDS -Iapp/mpi -Icore fuzz/fuzz_mpi.c app/mpi/mpi_wire.c
 * build/libcore.a -lm -lpthread, run in fuzz/corpus/mpi).
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "basins.h"
#include "map.h"
#include "mpi_wire.h"
#include "status.h"
#include "sweep.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const uint8_t *input;
static size_t input_len;

/* The backend: the input is another rank's results for this job. */
static int take(const runner_backend *b, runner_job *job)
{
    (void)b;
    unsigned char *seen = calloc(job->n, 1);
    if (!seen)
        return CAP_ENOMEM;
    int st = CAP_OK, sig = 0;
    char msg[300];
    int bad = mpi_results_take(job, input, input_len, seen, &st, &sig, msg, sizeof msg);
    if (!bad && (st < CAP_OK || st > CAP_EREMOTE || sig < 0 || sig > 64))
        abort();
    free(seen);
    return bad ? CAP_EREMOTE : CAP_CANCELLED;
}

#ifdef FUZZ_MPI_SEEDS
/* The seed writer's backend: the items run on the threads, all of them packed as a rank
 * would send them. */
static int capture(const runner_backend *b, runner_job *job)
{
    (void)b;
    int st = runner_threads.run(&runner_threads, job);
    size_t *items = malloc(job->n * sizeof *items);
    for (size_t i = 0; i < job->n; i++)
        items[i] = i;
    size_t n = mpi_results_encode(job, items, job->n, st, 0, NULL, 0);
    unsigned char *buf = malloc(n);
    mpi_results_encode(job, items, job->n, st, 0, buf, n);
    char name[32];
    snprintf(name, sizeof name, "seed-%c", *(const char *)b->user);
    FILE *f = fopen(name, "wb");
    fputc(*(const char *)b->user - '0', f);
    fwrite(buf, 1, n, f);
    fclose(f);
    free(buf);
    free(items);
    return st;
}
#endif

/* A short run: 10 + 4 periods, no trajectory. */
static void short_run(run_config *rc)
{
    analysis_config_default(rc);
    rc->transient = 10;
    rc->periods = 4;
    rc->samples = 0;
}

/* Job k (0-4) on backend b. */
static void run_job(int k, const runner_backend *b)
{
    capsule_params p;
    params_default(&p);
    if (k <= 1) {
        sweep_config c = {.param = params_find("nu"),
                          .from = 0.5,
                          .to = 1.5,
                          .steps = 3,
                          .ic = k ? SWEEP_FOLLOW : SWEEP_FRESH,
                          .direction = k ? SWEEP_BOTH : SWEEP_UP,
                          .threads = 1,
                          .attractors = 1,
                          .backend = b};
        short_run(&c.run);
        sweep_result r;
        sweep_run(&p, &c, &r, NULL, NULL);
        sweep_result_free(&r);
    } else if (k == 2) {
        map_config c = {.x = {params_find("rho"), 0.8, 1.0, 2},
                        .y = {params_find("nu"), 0.5, 1.0, 2},
                        .threads = 1,
                        .stability = 1,
                        .attractors = 1,
                        .backend = b};
        short_run(&c.run);
        map_result m;
        map_run(&p, &c, &m, NULL, NULL);
        map_result_free(&m);
    } else {
        basins_config c;
        basins_config_default(&c);
        int census = k == 4;
        c.x = census ? (map_axis){params_find("rho"), 0.8, 1.0, 2}
                     : (map_axis){params_find("theta0"), -1, 1, 2};
        c.y = census ? (map_axis){params_find("nu"), 1.0, 1.0, 1}
                     : (map_axis){params_find("dtheta0"), -1, 1, 2};
        c.starts = census ? 2 : 0;
        short_run(&c.run);
        c.attr.chaos_periods = 4;
        c.backend = b;
        basins_result r;
        basins_run(&p, &c, &r, NULL, NULL);
        basins_result_free(&r);
    }
}

static void hellos(const uint8_t *data, size_t size)
{
    mpi_hello h;
    if (mpi_hello_decode(data, size < MPI_HELLO_LEN ? size : MPI_HELLO_LEN, &h) == 0) {
        unsigned char again[MPI_HELLO_LEN];
        mpi_hello_encode(&h, again);
        if (memcmp(again, data, MPI_HELLO_LEN) != 0)
            abort(); /* a decoded hello is the one its bytes say */
    }
    int np = (int)(size / MPI_HELLO_LEN), rc = 0;
    if (np < 1 || np > 8)
        return;
    char msg[600];
    int r = mpi_hello_agree(data, (size_t)np * MPI_HELLO_LEN, np, msg, sizeof msg, &rc);
    if (r < -1 || r >= np || rc < 0 || rc > 255 || !memchr(msg, 0, sizeof msg))
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    int k = data[0] % 6;
    if (k == 5) {
        hellos(data + 1, size - 1);
        return 0;
    }
    input = data + 1;
    input_len = size - 1;
    static const runner_backend taker = {"fuzz", take, NULL};
    run_job(k, &taker);
    return 0;
}

#ifdef FUZZ_MPI_SEEDS
int main(void)
{
    static const char ids[] = "01234";
    for (int k = 0; k < 5; k++) {
        runner_backend b = {"seeds", capture, (void *)&ids[k]};
        run_job(k, &b);
    }
    unsigned char buf[2 * MPI_HELLO_LEN];
    mpi_hello a = {.state = MPI_WIRE_ENTER, .items = 6, .config = 0x9e3779b97f4a7c15ull};
    strcpy(a.kind, "sweep");
    mpi_hello s = {.state = MPI_WIRE_STOPPED, .rc = 2};
    strcpy(s.msg, "sweep: unknown option '--bogus' (try capsule sweep --help)");
    mpi_hello_encode(&a, buf);
    mpi_hello_encode(&s, buf + MPI_HELLO_LEN);
    FILE *f = fopen("seed-hellos", "wb");
    fputc(5, f);
    fwrite(buf, 1, sizeof buf, f);
    fclose(f);
    return 0;
}
#endif
