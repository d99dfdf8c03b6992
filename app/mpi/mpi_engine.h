/*
 * The MPI engines of build/capsule-mpi (app/mpi/mpi_run.c): sweep, map and basins runs spread over
 * the ranks of MPI_COMM_WORLD with dynamic load balancing, the results gathered on rank 0, which
 * alone writes; byte-identical to the threaded program, since every point is computed by the
 * same code from the same inputs. Only the MPI program links this (make mpi).
 */
#ifndef CAPSULE_MPI_ENGINE_H
#define CAPSULE_MPI_ENGINE_H

#include "basins.h"
#include "map.h"
#include "sweep.h"

/* cli_engine's sweep and map (cli.h) over all ranks. Collective: every rank calls them with
 * the same arguments. The progress callback is not called. */
int mpi_sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
                  sweep_progress cb, void *user);
int mpi_map_run(const capsule_params *base, const map_config *c, map_result *out, map_progress cb,
                void *user);
int mpi_basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
                   map_progress cb, void *user);
/* After a command: if this rank entered no engine, tell (rank 0) or hear (the others) that
 * none will run, so that ranks that did enter one, waiting for rank 0, return. */
void mpi_engine_settle(void);

#endif
