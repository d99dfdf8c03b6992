/*
 * The MPI backend of the runner (core/runner.h) for build/capsule-mpi (app/mpi/mpi_run.c): the
 * items of a sweep, map or basins run spread over the ranks of MPI_COMM_WORLD with dynamic load
 * balancing, their results gathered on rank 0, which alone writes; byte-identical to the
 * threaded program, since every item is run by the same code from the same inputs. Only the
 * MPI program links this (make mpi).
 */
#ifndef CAPSULE_MPI_BACKEND_H
#define CAPSULE_MPI_BACKEND_H

#include "runner.h"

/* The backend. Collective: every rank runs the same job, or calls mpi_finish without one. */
extern const runner_backend mpi_backend;

/* Rank r other than 0: standard output to /dev/null and standard error kept aside, so that its
 * first message can reach rank 0 if it stops before the engine (CAPSULE_MPI_VERBOSE=1 keeps
 * both as they are). */
void mpi_quiet(void);
/* Rank 0: standard output and error straight into mpirun's when they are not regular files (a
 * device such as /dev/full, a pipe, a terminal), so that a failed write is seen as in the
 * threaded program (mpirun relays a rank's output without telling it of a write that failed)
 * and the progress line finds the terminal. A regular file keeps the relay (a second
 * description of it would not share its offset), and so does a parent that is not mpirun on
 * this host. Linux (/proc); elsewhere nothing changes. */
void mpi_direct_output(void);
/*
 * After the command, on every rank, with its exit code rc: a rank that ran no engine says so
 * to the ranks waiting in one (with rc and its first message), then every rank learns the
 * others' codes. Returns the job's exit code, the same on every rank: a code that stopped the
 * engine from starting, else rank 0's, else the first non-zero one (rank 0 names that rank).
 */
int mpi_finish(int rc);

#endif
