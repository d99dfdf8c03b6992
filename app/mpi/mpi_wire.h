/*
 * What the ranks of build/capsule-mpi send each other, as bytes in a fixed order, and the
 * checks of what a rank receives, which trust nothing in it. Plain C without MPI, so that
 * fuzz/fuzz_mpi.c can feed it anything:
 *
 *   the hello     every rank's, gathered by every rank before any work (mpi_run.c): whether it
 *                 runs the engine or stopped before it (its exit code and first message), the
 *                 engine, its number of items and its configuration hash (runner_job.config);
 *   the results   each rank's, sent to rank 0 after the work: its status and the signal that
 *                 stopped it, then for every item it ran the item's index and the bytes of what
 *                 it finished (runner_job.pack), which rank 0 stores through runner_job.unpack.
 */
#ifndef CAPSULE_MPI_WIRE_H
#define CAPSULE_MPI_WIRE_H

#include <stddef.h>
#include <stdint.h>

#include "runner.h"

#define MPI_WIRE_KIND 16  /* the engine's name, NUL included */
#define MPI_WIRE_MSG  200 /* a stopped rank's first message, NUL included */
#define MPI_HELLO_LEN (4 + 4 + 4 + MPI_WIRE_KIND + 8 + 8 + MPI_WIRE_MSG)

enum mpi_wire_state {
    MPI_WIRE_ENTER = 1,  /* the rank runs the engine */
    MPI_WIRE_STOPPED = 2 /* the rank stopped before it (or ran a command without one) */
};

typedef struct mpi_hello {
    int state;                /* enum mpi_wire_state */
    int rc;                   /* MPI_WIRE_STOPPED: the rank's exit code (0..255) */
    char kind[MPI_WIRE_KIND]; /* MPI_WIRE_ENTER: the engine ("sweep") */
    uint64_t items, config;   /* MPI_WIRE_ENTER: runner_job.n and .config */
    char msg[MPI_WIRE_MSG];   /* MPI_WIRE_STOPPED: its first message, printable ("" none) */
} mpi_hello;

/* h as MPI_HELLO_LEN bytes (texts cut to fit, made printable). */
void mpi_hello_encode(const mpi_hello *h, unsigned char *out);
/* Read a hello from len bytes: 0, or -1 when they are not one (length, marker, a state or code
 * out of range, a text not ended within its field or not printable). */
int mpi_hello_decode(const unsigned char *buf, size_t len, mpi_hello *h);
/*
 * The hellos of np ranks, MPI_HELLO_LEN bytes each in rank order (len bytes in all): -1 when
 * every one runs the engine with rank 0's kind, items and configuration, or none runs one
 * (*rc = 0: each rank's own code stands); else the first rank
 * at fault, with msg (len mlen) saying what differs or why it stopped, and *rc the exit code
 * the job should end with: the stopped rank's own, or 2 (a usage error) for a disagreement,
 * a rank that stopped with 0 or bytes that are not a hello.
 */
int mpi_hello_agree(const unsigned char *all, size_t len, int np, char *msg, size_t mlen, int *rc);

/*
 * Rank's results: status (CAP_OK, CAP_CANCELLED or CAP_ENOMEM), the signal that stopped it (0
 * none), then for each of the n items in items[] that has bytes, its index and job->pack's
 * bytes. Returns the size; with out NULL only counts it. A size above SIZE_MAX / 2 is 0.
 */
size_t mpi_results_encode(const runner_job *job, const size_t *items, size_t n, int status, int sig,
                          unsigned char *out, size_t cap);
/*
 * Take a rank's results (len bytes) into job: the header checked, every index below job->n
 * and not seen before (seen[], job->n flags, is updated), every length within the bytes, and
 * job->unpack's own checks of each item's bytes. 0 with *status and *sig the rank's; -1 with
 * msg saying what was wrong (items before the fault may have been stored: the job fails).
 */
int mpi_results_take(runner_job *job, const unsigned char *buf, size_t len, unsigned char *seen,
                     int *status, int *sig, char *msg, size_t mlen);

#endif
