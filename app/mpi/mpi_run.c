/*
 * The MPI backend (mpi_backend.h). Every rank parses its own command line, so before any work
 * the ranks meet: each sends every other its hello (mpi_wire.h: the engine, the number of items
 * and the hash of its whole configuration), or, a rank that stopped before its engine, its exit
 * code and first message (mpi_finish), and every rank reads the same verdict from the same
 * bytes: they all go on, or they all stop, rank 0 naming the rank that differs or failed.
 *
 * The items are handed out from counters on rank 0 that every rank, rank 0 included, advances
 * with MPI_Fetch_and_op: whoever is free takes the next chunk of items (a chunk that shrinks to
 * one as the work runs out), so items that cost twice as much as others balance out. The same
 * window holds the points done (for rank 0's progress line), a stop flag and the ranks that
 * have finished. The runner's ticks (every 10 ms inside a run) read the stop flag, so a stop
 * from anywhere (a signal to mpirun reaches every rank; one to a single rank reaches the
 * others through the flag) ends every run in progress within a step; rank 0, once out of
 * work, keeps ticking until every rank has finished, showing progress and passing on a stop.
 *
 * Then each rank sends rank 0 what its items finished as bytes (runner_job.pack; no pointer
 * travels), which rank 0 checks item by item (mpi_results_take) and stores; rank 0 decides the
 * status (a fault, out of memory, stopped, or done) and sends it, with the signal that stopped
 * the work, to every rank, so that every rank's command ends the same way. Rank 0 alone writes.
 */
#include "cli.h"
#include "mpi_backend.h"
#include "mpi_wire.h"
#include "status.h"

#include <fcntl.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

enum { NEXT, DONE, STOP, FINISHED, NCOUNTERS };
enum { TAG_SIZE = 11, TAG_DATA = 12 };
#define CHUNK (1u << 30) /* bytes per message of a rank's results */

static int entered; /* this rank ran an engine */
static int job_rc;  /* the exit code a failed meeting gives the job, 0 none */
static FILE *aside; /* this rank's standard error, kept (mpi_quiet) */

typedef struct rank {
    runner_job *job;
    MPI_Win win;
    long *counters; /* rank 0's NCOUNTERS, the others' none */
    int me, np;
    atomic_int stop;
    size_t total; /* points */
} rank;

/* Counter `what` on rank 0: add v with op (MPI_NO_OP: read it), returning what it held. */
static long counter(rank *k, int what, long v, MPI_Op op)
{
    long got = 0;
    MPI_Fetch_and_op(&v, &got, MPI_LONG, 0, what, op, k->win);
    MPI_Win_flush(0, k->win);
    return got;
}

/* The runner's tick: rank 0's progress line; a stop asked here (a signal) set for all, one
 * set elsewhere seen. On the other ranks the callback is asked only whether to stop. */
static int tick(runner_ctx *x)
{
    rank *k = x->backend;
    runner_job *j = k->job;
    size_t done = k->me == 0 ? (size_t)counter(k, DONE, 0, MPI_NO_OP) : 0;
    if (j->progress && j->progress(j->progress_user, RUNNER_NONE, done, k->total)) {
        counter(k, STOP, 1, MPI_REPLACE);
        return 1;
    }
    return counter(k, STOP, 0, MPI_NO_OP) != 0;
}

static void point(runner_ctx *x, size_t index)
{
    (void)index;
    counter(x->backend, DONE, 1, MPI_SUM);
}

/* This rank's share of the items: *mine (malloc'ed) lists those it ran. CAP_OK or CAP_ENOMEM
 * (the list could not grow: the work stops everywhere). */
static int work(rank *k, size_t **mine, size_t *nmine)
{
    runner_job *j = k->job;
    runner_ctx x = {.stop = &k->stop, .tick = tick, .point = point, .backend = k};
    x.next = runner_now() + RUNNER_TICK;
    size_t cap = 64, n = 0;
    size_t *list = malloc(cap * sizeof *list);
    int st = list ? CAP_OK : CAP_ENOMEM;
    long seen = 0, items = (long)j->n;
    /* guided self-scheduling: a chunk of (items left, as last seen) / (4 ranks), at least 1 */
    while (st == CAP_OK && !runner_stopped(&x)) {
        long chunk = (items - seen) / (4L * k->np);
        if (chunk < 1)
            chunk = 1;
        long first = counter(k, NEXT, chunk, MPI_SUM);
        if (first < 0 || first >= items)
            break;
        seen = first + chunk;
        for (long u = first; u < seen && u < items && !atomic_load(&k->stop); u++) {
            if (n == cap) {
                size_t *nl = realloc(list, 2 * cap * sizeof *list);
                if (!nl) {
                    st = CAP_ENOMEM;
                    counter(k, STOP, 1, MPI_REPLACE);
                    break;
                }
                list = nl;
                cap *= 2;
            }
            list[n++] = (size_t)u;
            if (j->run(j->user, (size_t)u, &x) == CAP_OK && j->points == 0)
                point(&x, (size_t)u);
        }
    }
    counter(k, FINISHED, 1, MPI_SUM);
    if (k->me == 0) {
        /* out of work: the progress line and a stop go on until every rank has finished */
        struct timespec nap = {0, 5000000};
        while (counter(k, FINISHED, 0, MPI_NO_OP) < k->np) {
            if (!atomic_load(&k->stop) && tick(&x))
                atomic_store(&k->stop, 1);
            nanosleep(&nap, NULL);
        }
        if (j->progress && !counter(k, STOP, 0, MPI_NO_OP))
            j->progress(j->progress_user, RUNNER_NONE, (size_t)counter(k, DONE, 0, MPI_NO_OP),
                        k->total);
    }
    if (counter(k, STOP, 0, MPI_NO_OP))
        atomic_store(&k->stop, 1);
    *mine = list;
    *nmine = n;
    return st;
}

/* Every rank's hello to every rank; the verdict, the same everywhere: -1 go on, else the rank
 * at fault (rank 0 prints why, unless it is itself: it has said so). */
static int meet(const mpi_hello *h)
{
    int me = 0, np = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    unsigned char mine[MPI_HELLO_LEN], *all = malloc((size_t)np * MPI_HELLO_LEN);
    if (!all) {
        fprintf(stderr, "capsule-mpi: out of memory for %d ranks' hellos\n", np);
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAIL);
    }
    mpi_hello_encode(h, mine);
    MPI_Allgather(mine, MPI_HELLO_LEN, MPI_BYTE, all, MPI_HELLO_LEN, MPI_BYTE, MPI_COMM_WORLD);
    char msg[600];
    int rc = 0, bad = mpi_hello_agree(all, (size_t)np * MPI_HELLO_LEN, np, msg, sizeof msg, &rc);
    free(all);
    if (bad >= 0) {
        job_rc = rc;
        if (me == 0 && bad != 0)
            cli_error("%s", msg);
    }
    return bad;
}

/* Rank r > 0: its results to rank 0, in chunks. */
static void send_results(rank *k, const size_t *mine, size_t n, int st)
{
    int sig = cli_interrupted();
    size_t size = mpi_results_encode(k->job, mine, n, st, sig, NULL, 0);
    unsigned char head[64], *buf = size ? malloc(size) : NULL;
    if (buf) {
        mpi_results_encode(k->job, mine, n, st, sig, buf, size);
    } else { /* no memory for them: say so, with nothing */
        size = mpi_results_encode(k->job, NULL, 0, CAP_ENOMEM, sig, head, sizeof head);
    }
    uint64_t sz = size;
    MPI_Send(&sz, 1, MPI_UINT64_T, 0, TAG_SIZE, MPI_COMM_WORLD);
    const unsigned char *p = buf ? buf : head;
    for (size_t at = 0; at < size; at += CHUNK)
        MPI_Send(p + at, (int)(size - at < CHUNK ? size - at : CHUNK), MPI_BYTE, 0, TAG_DATA,
                 MPI_COMM_WORLD);
    free(buf);
}

/* Rank 0: every other rank's results, checked and stored; the job's status. */
static int take_results(rank *k, const size_t *mine, size_t n, int st)
{
    runner_job *j = k->job;
    unsigned char *seen = calloc(j->n ? j->n : 1, 1);
    if (!seen) {
        cli_error("out of memory for the ranks' results");
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAIL);
    }
    for (size_t i = 0; i < n; i++)
        seen[mine[i]] = 1;
    int bad = 0, sig = 0;
    char msg[300];
    for (int r = 1; r < k->np; r++) {
        uint64_t sz = 0;
        MPI_Recv(&sz, 1, MPI_UINT64_T, r, TAG_SIZE, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        unsigned char *buf = malloc(sz ? (size_t)sz : 1);
        if (!buf || sz > SIZE_MAX / 2) {
            cli_error("out of memory for rank %d's results (%llu bytes)", r,
                      (unsigned long long)sz);
            MPI_Abort(MPI_COMM_WORLD, EXIT_FAIL);
        }
        for (size_t at = 0; at < sz; at += CHUNK)
            MPI_Recv(buf + at, (int)(sz - at < CHUNK ? sz - at : CHUNK), MPI_BYTE, r, TAG_DATA,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        int rst = CAP_OK, rsig = 0;
        if (!bad && mpi_results_take(j, buf, (size_t)sz, seen, &rst, &rsig, msg, sizeof msg)) {
            cli_error("rank %d's results are not valid: %s (is every rank the same program?)", r,
                      msg);
            bad = 1;
        }
        free(buf);
        if (rst == CAP_ENOMEM)
            st = CAP_ENOMEM;
        if (!sig)
            sig = rsig;
    }
    size_t missing = 0;
    for (size_t i = 0; i < j->n; i++)
        missing += !seen[i];
    free(seen);
    if (sig && !cli_interrupted())
        cli_interrupt(sig);
    if (bad)
        return CAP_EREMOTE;
    if (st == CAP_ENOMEM || atomic_load(&k->stop))
        return st == CAP_ENOMEM ? st : CAP_CANCELLED;
    if (missing) {
        cli_error("%zu of the %s's %zu items were run nowhere", missing, j->kind, j->n);
        return CAP_EREMOTE;
    }
    return CAP_OK;
}

static int backend_run(const runner_backend *b, runner_job *job)
{
    (void)b;
    entered = 1;
    mpi_hello h = {.state = MPI_WIRE_ENTER, .items = job->n, .config = job->config};
    snprintf(h.kind, sizeof h.kind, "%s", job->kind ? job->kind : "");
    if (meet(&h) >= 0)
        return CAP_EREMOTE;
    rank k = {.job = job, .total = job->points ? job->points : job->n};
    atomic_init(&k.stop, 0);
    MPI_Comm_rank(MPI_COMM_WORLD, &k.me);
    MPI_Comm_size(MPI_COMM_WORLD, &k.np);
    if (MPI_Win_allocate(k.me == 0 ? (MPI_Aint)(NCOUNTERS * sizeof(long)) : 0, sizeof(long),
                         MPI_INFO_NULL, MPI_COMM_WORLD, &k.counters, &k.win) != MPI_SUCCESS)
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAIL);
    if (k.me == 0)
        memset(k.counters, 0, NCOUNTERS * sizeof(long));
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Win_lock_all(0, k.win);
    size_t *mine = NULL, n = 0;
    int st = work(&k, &mine, &n);
    MPI_Win_unlock_all(k.win);
    MPI_Win_free(&k.win);
    if (st == CAP_OK && atomic_load(&k.stop))
        st = CAP_CANCELLED;
    int verdict[2] = {st, 0};
    if (k.me == 0) {
        verdict[0] = take_results(&k, mine, n, st);
        verdict[1] = cli_interrupted();
    } else {
        send_results(&k, mine, n, st);
    }
    free(mine);
    MPI_Bcast(verdict, 2, MPI_INT, 0, MPI_COMM_WORLD);
    if (verdict[1] && !cli_interrupted())
        cli_interrupt(verdict[1]);
    job->elsewhere = k.me != 0;
    return verdict[0];
}

const runner_backend mpi_backend = {"mpi", backend_run, NULL};

void mpi_quiet(void)
{
    const char *v = getenv("CAPSULE_MPI_VERBOSE");
    if (v && *v && strcmp(v, "0") != 0)
        return;
    if (!freopen("/dev/null", "w", stdout))
        return;
    fflush(stderr);
    aside = tmpfile();
    if (!aside || dup2(fileno(aside), STDERR_FILENO) < 0) {
        if (aside)
            fclose(aside);
        aside = NULL;
        if (!freopen("/dev/null", "w", stderr))
            return;
    }
}

void mpi_direct_output(void)
{
    static const char *const launchers[] = {"mpirun", "mpiexec", "orterun", "prterun"};
    long pp = (long)getppid();
    char path[64], comm[32] = "";
    snprintf(path, sizeof path, "/proc/%ld/comm", pp);
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    if (!fgets(comm, sizeof comm, f))
        comm[0] = '\0';
    fclose(f);
    comm[strcspn(comm, "\n")] = '\0';
    int ours = 0;
    for (size_t i = 0; i < sizeof launchers / sizeof launchers[0]; i++)
        ours |= strcmp(comm, launchers[i]) == 0;
    for (int fd = STDOUT_FILENO; ours && fd <= STDERR_FILENO; fd++) {
        snprintf(path, sizeof path, "/proc/%ld/fd/%d", pp, fd);
        struct stat st;
        if (stat(path, &st) != 0 || S_ISREG(st.st_mode))
            continue;
        int to = open(path, O_WRONLY | O_NOCTTY);
        if (to < 0)
            continue;
        fflush(fd == STDOUT_FILENO ? stdout : stderr);
        if (to != fd) {
            dup2(to, fd);
            close(to);
        }
    }
}

/* The first line this rank wrote on its standard error (kept by mpi_quiet), less "capsule: ". */
static void first_message(char *buf, size_t len)
{
    buf[0] = '\0';
    if (!aside || len < 2)
        return;
    fflush(stderr);
    ssize_t got = pread(fileno(aside), buf, len - 1, 0);
    buf[got > 0 ? got : 0] = '\0';
    buf[strcspn(buf, "\n")] = '\0';
    const char *pre = "capsule: ";
    if (strncmp(buf, pre, strlen(pre)) == 0)
        memmove(buf, buf + strlen(pre), strlen(buf + strlen(pre)) + 1);
}

int mpi_finish(int rc)
{
    int me = 0, np = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    if (!entered) {
        mpi_hello h = {.state = MPI_WIRE_STOPPED, .rc = rc < 0 || rc > 255 ? 255 : rc};
        first_message(h.msg, sizeof h.msg);
        meet(&h);
    }
    int mine[2] = {rc, job_rc}, *all = malloc(2 * (size_t)np * sizeof *all);
    if (!all)
        MPI_Abort(MPI_COMM_WORLD, EXIT_FAIL);
    MPI_Allgather(mine, 2, MPI_INT, all, 2, MPI_INT, MPI_COMM_WORLD);
    int out = 0, from = -1;
    for (int r = 0; r < np && !out; r++)
        out = all[2 * r + 1];
    if (!out)
        out = all[0];
    for (int r = 1; r < np && !out; r++)
        if (all[2 * r]) {
            out = all[2 * r];
            from = r;
        }
    free(all);
    if (from > 0 && me == 0)
        cli_error("rank %d ended with exit code %d", from, out);
    return out;
}
