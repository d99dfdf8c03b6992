/*
 * build/capsule-mpi: the capsule command for sweeps, maps and basins over MPI ranks (make mpi).
 *
 *     mpirun -np N build/capsule-mpi sweep|map|basins [the same options as capsule]
 *
 * Every rank runs the same command with the same arguments; the engines run on the MPI backend
 * of the runner (app/mpi/mpi_run.c), which spreads the items over the ranks and gathers their
 * results on rank 0. Rank 0 alone prints and writes files, so the output is that of `capsule
 * sweep|map|basins` to the byte; the other ranks' stdout goes to /dev/null and their stderr is
 * kept aside, its first line reaching rank 0 if the rank stops before the engine
 * (CAPSULE_MPI_VERBOSE=1 keeps both). Every rank exits with the job's code (mpi_finish).
 * CAPSULE_MPI_TIMING=1 has rank 0 say on stderr how long the command took from MPI_Init on
 * (what mpirun's own start-up adds is outside it), for make bench.
 */
#include "cli.h"
#include "commands.h"
#include "mpi_backend.h"

#include <locale.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const distributed[] = {"sweep", "map", "basins"};

int main(int argc, char **argv)
{
    setlocale(LC_CTYPE, "");
    MPI_Init(&argc, &argv);
    double t0 = MPI_Wtime();
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0)
        mpi_quiet();
    else
        mpi_direct_output();
    cli_engines.backend = &mpi_backend;
    cli_engines.writer = rank == 0;
    const cmd_entry *c = NULL;
    for (size_t i = 0; argc >= 2 && i < sizeof distributed / sizeof distributed[0]; i++)
        if (strcmp(argv[1], distributed[i]) == 0)
            c = commands_find(argv[1]);
    int rc;
    if (c) {
        rc = c->exec(argc - 1, argv + 1);
    } else {
        cli_error("capsule-mpi runs %s, %s and %s over MPI ranks (mpirun -np N capsule-mpi "
                  "sweep ...); for anything else use capsule",
                  distributed[0], distributed[1], distributed[2]);
        rc = EXIT_USAGE;
    }
    rc = mpi_finish(cli_close_stdout(rc));
    const char *tv = getenv("CAPSULE_MPI_TIMING");
    if (rank == 0 && tv && *tv && strcmp(tv, "0") != 0) {
        int np = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &np);
        fprintf(stderr, "capsule-mpi: %d ranks, %.3f s from MPI_Init to the end of the command\n",
                np, MPI_Wtime() - t0);
    }
    MPI_Finalize();
    return rc;
}
