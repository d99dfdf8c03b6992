/*
 * Sweeps, maps and basins over MPI ranks (mpi_engine.h). Every rank parses the same command line,
 * so every rank holds the same configuration and lays out the same points. The work is handed out
 * one unit at a time (a point; in follow mode a whole pass, since each point starts from the one
 * before) from a counter on rank 0 that every rank, rank 0 included, advances with an atomic
 * MPI_Fetch_and_op: whoever is free takes the next units (a chunk that shrinks to one as the
 * work runs out), so points that cost twice as much as others balance out, and no rank sits
 * idle as a coordinator. At the end rank 0 gathers each
 * rank's points (their structs as bytes, the Poincare thetas of sweeps as doubles) into its
 * own result, which the command then writes exactly as the threaded program does.
 *
 * A new fixed-size field of sweep_point or map_point (a column) needs nothing here: the
 * structs travel as bytes. Only variable-length arrays (the Poincare thetas) travel apart.
 *
 * Before any work, rank 0 broadcasts "go"; a rank 0 that stops before its engine (an output
 * path it cannot write) broadcasts "no" from mpi_engine_settle, so no rank waits forever.
 */
#include "mpi_engine.h"
#include "status.h"

#include <mpi.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int entered;

static int rank_of(void)
{
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

/* The go/no-go broadcast that starts every engine. */
static int start(void)
{
    int go = 1;
    entered = 1;
    MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return go;
}

void mpi_engine_settle(void)
{
    if (entered)
        return;
    int go = 0;
    MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
}

typedef void (*unit_fn)(void *user, size_t unit);

/*
 * Units 0..n-1 over all ranks, each once; *mine (malloc'ed) lists the units run here. Each
 * fetch takes a chunk of c units, c = (units left, as last seen) / (4 ranks), at least 1:
 * guided self-scheduling, so that over a network, where rank 0 answers a fetch only when it
 * is itself between points, there are a few fetches per rank and not one per point, and the
 * chunks shrink to single points towards the end, where the balance is made.
 */
static int distribute(size_t n, unit_fn run, void *user, size_t **mine, size_t *nmine)
{
    long *counter = NULL;
    MPI_Win win;
    int me = rank_of(), np = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    if (MPI_Win_allocate(me == 0 ? (MPI_Aint)sizeof(long) : 0, sizeof(long), MPI_INFO_NULL,
                         MPI_COMM_WORLD, &counter, &win) != MPI_SUCCESS)
        return CAP_ENOMEM;
    if (me == 0)
        *counter = 0;
    MPI_Barrier(MPI_COMM_WORLD);
    size_t cap = 64, k = 0;
    size_t *list = malloc(cap * sizeof *list);
    int st = list ? CAP_OK : CAP_ENOMEM;
    long seen = 0;
    MPI_Win_lock_all(0, win);
    for (;;) {
        long left = (long)n - seen, chunk = left / (4L * np), next = 0;
        if (chunk < 1)
            chunk = 1;
        MPI_Fetch_and_op(&chunk, &next, MPI_LONG, 0, 0, MPI_SUM, win);
        MPI_Win_flush(0, win);
        if (next < 0 || (size_t)next >= n)
            break;
        seen = next + chunk;
        for (long u = next; u < seen && (size_t)u < n; u++) {
            if (st == CAP_OK && k == cap) {
                size_t *nl = realloc(list, 2 * cap * sizeof *list);
                if (nl) {
                    list = nl;
                    cap *= 2;
                } else {
                    st = CAP_ENOMEM;
                }
            }
            /* a unit taken is always run, so none is lost; only unlisted without memory */
            run(user, (size_t)u);
            if (st == CAP_OK)
                list[k++] = (size_t)u;
        }
    }
    MPI_Win_unlock_all(win);
    MPI_Win_free(&win);
    *mine = list;
    *nmine = k;
    return st;
}

/* Gather the points listed in idx (nidx of them, each `size` bytes at base + i size) from
 * every rank into rank 0's array. The rank's counts and displacements are ints, as MPI's. */
static int gather_points(void *base, size_t size, const size_t *idx, size_t nidx, int **counts_out,
                         int **displs_out, uint64_t **all_idx_out)
{
    int me = rank_of(), np = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    int mine = (int)nidx, *counts = NULL, *displs = NULL, *bcounts = NULL, *bdispls = NULL;
    uint64_t *sidx = malloc((nidx ? nidx : 1) * sizeof *sidx), *all = NULL;
    unsigned char *sbuf = malloc((nidx ? nidx : 1) * size), *rbuf = NULL;
    int ok = sidx && sbuf;
    for (size_t i = 0; ok && i < nidx; i++) {
        sidx[i] = idx[i];
        memcpy(sbuf + i * size, (unsigned char *)base + idx[i] * size, size);
    }
    if (me == 0) {
        counts = calloc((size_t)np, sizeof *counts);
        displs = calloc((size_t)np, sizeof *displs);
        bcounts = calloc((size_t)np, sizeof *bcounts);
        bdispls = calloc((size_t)np, sizeof *bdispls);
        ok = ok && counts && displs && bcounts && bdispls;
    }
    MPI_Gather(&mine, 1, MPI_INT, counts, 1, MPI_INT, 0, MPI_COMM_WORLD);
    size_t total = 0;
    if (me == 0 && ok) {
        for (int r = 0; r < np; r++) {
            displs[r] = (int)total;
            bcounts[r] = (int)((size_t)counts[r] * size);
            bdispls[r] = (int)(total * size);
            total += (size_t)counts[r];
        }
        all = malloc((total ? total : 1) * sizeof *all);
        rbuf = malloc((total ? total : 1) * size);
        ok = all && rbuf;
    }
    int bsize = (int)((size_t)mine * size);
    MPI_Gatherv(sidx, mine, MPI_UINT64_T, all, counts, displs, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    MPI_Gatherv(sbuf, bsize, MPI_BYTE, rbuf, bcounts, bdispls, MPI_BYTE, 0, MPI_COMM_WORLD);
    if (me == 0 && ok)
        for (size_t i = 0; i < total; i++)
            memcpy((unsigned char *)base + all[i] * size, rbuf + i * size, size);
    free(sidx);
    free(sbuf);
    free(rbuf);
    free(bcounts);
    free(bdispls);
    *counts_out = counts;
    *displs_out = displs;
    *all_idx_out = all;
    return ok ? CAP_OK : CAP_ENOMEM;
}

/* ---- maps ---- */

typedef struct map_job {
    const capsule_params *base;
    const map_config *c;
    map_result *r;
} map_job;

static void map_unit(void *user, size_t k)
{
    map_job *j = user;
    map_point_run(j->base, j->c, &j->r->pts[k]);
}

int mpi_map_run(const capsule_params *base, const map_config *c, map_result *out, map_progress cb,
                void *user)
{
    (void)cb;
    (void)user;
    memset(out, 0, sizeof *out);
    if (!start())
        return CAP_CANCELLED;
    int st = map_layout(c, out);
    if (st != CAP_OK)
        return st;
    map_job j = {base, c, out};
    size_t *mine = NULL, nmine = 0, total = (size_t)out->nx * (size_t)out->ny;
    int st1 = distribute(total, map_unit, &j, &mine, &nmine);
    int *counts = NULL, *displs = NULL;
    uint64_t *all = NULL;
    int st2 = gather_points(out->pts, sizeof *out->pts, mine, nmine, &counts, &displs, &all);
    free(mine);
    free(counts);
    free(displs);
    free(all);
    return st1 != CAP_OK ? st1 : st2;
}

/* ---- basins: each run's slot (its attractor, plain data) travels; rank 0 finishes ---- */

typedef struct basins_job {
    const capsule_params *base;
    const basins_config *c;
    basins_result *r;
    basins_slot *slots;
} basins_job;

static void basins_unit(void *user, size_t k)
{
    basins_job *j = user;
    basins_slot_run(j->base, j->c, j->r, k, &j->slots[k], NULL, NULL);
}

int mpi_basins_run(const capsule_params *base, const basins_config *c, basins_result *out,
                   map_progress cb, void *user)
{
    (void)cb;
    (void)user;
    memset(out, 0, sizeof *out);
    if (!start())
        return CAP_CANCELLED;
    basins_slot *slots;
    size_t total;
    int st = basins_layout(c, out, &slots, &total);
    if (st != CAP_OK)
        return st;
    basins_job j = {base, c, out, slots};
    size_t *mine = NULL, nmine = 0;
    int st1 = distribute(total, basins_unit, &j, &mine, &nmine);
    int *counts = NULL, *displs = NULL;
    uint64_t *all = NULL;
    int st2 = gather_points(slots, sizeof *slots, mine, nmine, &counts, &displs, &all);
    free(mine);
    free(counts);
    free(displs);
    free(all);
    st = st1 != CAP_OK ? st1 : st2;
    /* the catalogue and the cells from every slot, where they are: on rank 0 */
    if (st == CAP_OK && rank_of() == 0)
        st = basins_finish(c, out, slots);
    free(slots);
    return st;
}

/* ---- sweeps ---- */

typedef struct sweep_job {
    const capsule_params *base;
    const sweep_config *c;
    sweep_result *r;
    size_t first[2], count[2]; /* follow mode: the passes */
    int follow;
} sweep_job;

static void sweep_unit(void *user, size_t u)
{
    sweep_job *j = user;
    if (j->follow)
        sweep_chain_run(j->base, j->c, j->r->pts + j->first[u], j->count[u]);
    else
        sweep_point_run(j->base, j->c, &j->r->pts[u], NULL);
}

int mpi_sweep_run(const capsule_params *base, const sweep_config *c, sweep_result *out,
                  sweep_progress cb, void *user)
{
    (void)cb;
    (void)user;
    memset(out, 0, sizeof *out);
    if (!start())
        return CAP_CANCELLED;
    int st = sweep_layout(c, out);
    if (st != CAP_OK)
        return st;
    sweep_job j = {.base = base, .c = c, .r = out, .follow = c->ic == SWEEP_FOLLOW};
    size_t units = out->n;
    if (j.follow) {
        sweep_passes(c, j.first, j.count);
        if (!j.count[0]) { /* down only: its pass is unit 0 */
            j.first[0] = j.first[1];
            j.count[0] = j.count[1];
            j.count[1] = 0;
        }
        units = (j.count[0] > 0) + (j.count[1] > 0);
    }
    size_t *mine = NULL, nmine = 0;
    int st1 = distribute(units, sweep_unit, &j, &mine, &nmine);
    /* the points this rank ran */
    size_t *pts = mine;
    if (j.follow && st1 == CAP_OK) {
        size_t np = 0;
        for (size_t k = 0; k < nmine; k++)
            np += j.count[mine[k]];
        pts = malloc((np ? np : 1) * sizeof *pts);
        if (pts) {
            size_t q = 0;
            for (size_t k = 0; k < nmine; k++)
                for (size_t i = 0; i < j.count[mine[k]]; i++)
                    pts[q++] = j.first[mine[k]] + i;
            nmine = np;
        } else {
            st1 = CAP_ENOMEM;
            nmine = 0;
        }
        free(mine);
    }
    /* the Poincare thetas travel apart from the structs; their pointers are remade below */
    int me = rank_of(), np = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    size_t nth = 0;
    for (size_t k = 0; k < nmine; k++)
        nth += (size_t)out->pts[pts[k]].npoincare;
    double *th = malloc((nth ? nth : 1) * sizeof *th);
    if (th) {
        size_t q = 0;
        for (size_t k = 0; k < nmine; k++) {
            const sweep_point *pt = &out->pts[pts[k]];
            memcpy(th + q, pt->theta_poincare, (size_t)pt->npoincare * sizeof *th);
            q += (size_t)pt->npoincare;
        }
    } else {
        st1 = CAP_ENOMEM;
    }
    int *counts = NULL, *displs = NULL;
    uint64_t *all = NULL;
    int st2 = gather_points(out->pts, sizeof *out->pts, pts, nmine, &counts, &displs, &all);
    /* the thetas: counts per rank in doubles, in the order of `all` */
    int mth = (int)nth, *tc = NULL, *td = NULL;
    if (me == 0) {
        tc = calloc((size_t)np, sizeof *tc);
        td = calloc((size_t)np, sizeof *td);
    }
    MPI_Gather(&mth, 1, MPI_INT, tc, 1, MPI_INT, 0, MPI_COMM_WORLD);
    double *rth = NULL;
    size_t tot = 0;
    if (me == 0 && tc && td) {
        for (int r = 0; r < np; r++) {
            td[r] = (int)tot;
            tot += (size_t)tc[r];
        }
        rth = malloc((tot ? tot : 1) * sizeof *rth);
    }
    MPI_Gatherv(th, mth, MPI_DOUBLE, rth, tc, td, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (me == 0) {
        int ok = rth && all && st2 == CAP_OK;
        size_t q = 0, got = 0;
        for (int r = 0; ok && r < np; r++)
            got += (size_t)counts[r];
        for (size_t k = 0; k < got; k++) {
            sweep_point *pt = &out->pts[all[k]];
            /* rank 0's own points kept their arrays: skip its thetas in the stream */
            double *a = malloc((size_t)(pt->npoincare > 0 ? pt->npoincare : 1) * sizeof *a);
            if (a && ok)
                memcpy(a, rth + q, (size_t)pt->npoincare * sizeof *a);
            q += (size_t)pt->npoincare;
            if (k < (size_t)counts[0]) { /* rank 0's own: its pointer is still valid */
                free(a);
                continue;
            }
            pt->theta_poincare = a;
            if (!a)
                pt->npoincare = 0;
        }
        if (!ok)
            st2 = CAP_ENOMEM;
    } else {
        /* the structs were sent; this rank's arrays are its own to free */
        for (size_t i = 0; i < out->n; i++) {
            free(out->pts[i].theta_poincare);
            out->pts[i].theta_poincare = NULL;
        }
    }
    free(th);
    free(rth);
    free(tc);
    free(td);
    free(counts);
    free(displs);
    free(all);
    if (pts != mine)
        free(pts);
    else
        free(mine);
    return st1 != CAP_OK ? st1 : st2;
}
