/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sweep_ranks.h: the only file that speaks MPI. */
#include "sweep_ranks.h"

#include <stdlib.h>
#ifdef FIV_MPI
#include <limits.h>
#include <mpi.h>
#include <time.h>
#endif

void sweep_ranks_block(long n, int rank, int size, long *lo, long *hi)
{
    long q = n / size, extra = n % size; /* the first `extra` ranks take one more */
    *lo = rank * q + (rank < extra ? rank : extra);
    *hi = *lo + q + (rank < extra);
}

#ifdef FIV_MPI
enum { TAG_LEN = 1, TAG_DATA = 2 };
static const size_t chunk_max = 1u << 30; /* MPI counts are int */

/* Completes rq, polling it with sleeps that grow from 50 us to 5 ms: a waiting rank costs next to no
 * processor time, and hears that the wait is over within a few milliseconds. */
static int wait_idle(MPI_Request *rq)
{
    long ns = 50000;
    for (;;) {
        int done = 0;
        if (MPI_Test(rq, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) return -1;
        if (done) return 0;
        struct timespec ts = {0, ns};
        nanosleep(&ts, NULL);
        if (ns < 5000000) ns *= 2;
    }
}

void sweep_ranks_init(sweep_ranks_t *r, int *argc, char ***argv)
{
    int provided;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided); /* OpenMP threads never call MPI */
    MPI_Comm_rank(MPI_COMM_WORLD, &r->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r->size);
    MPI_Comm node;
    r->local_size = 1;
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) == MPI_SUCCESS) {
        MPI_Comm_size(node, &r->local_size);
        MPI_Comm_free(&node);
    }
}

void sweep_ranks_finalize(const sweep_ranks_t *r)
{
    (void)r;
    MPI_Finalize();
}

int sweep_ranks_max(const sweep_ranks_t *r, int v)
{
    (void)r;
    int out = v;
    MPI_Request rq;
    if (MPI_Iallreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &rq) != MPI_SUCCESS || wait_idle(&rq))
        MPI_Abort(MPI_COMM_WORLD, 2); /* the ranks can no longer agree on anything */
    return out;
}

int sweep_ranks_allgather(const sweep_ranks_t *r, void *buf, size_t size, long n)
{
    int *count = (double)size * (double)n > INT_MAX ? NULL : malloc(sizeof(int) * (size_t)r->size * 2);
    if (sweep_ranks_max(r, !count)) { /* every rank joins the exchange, or none */
        free(count);
        return -1;
    }
    int *displ = count + r->size;
    for (int k = 0; k < r->size; k++) {
        long lo, hi;
        sweep_ranks_block(n, k, r->size, &lo, &hi);
        count[k] = (int)((size_t)(hi - lo) * size);
        displ[k] = (int)((size_t)lo * size);
    }
    MPI_Request rq;
    int rc = MPI_Iallgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, buf, count, displ, MPI_BYTE, MPI_COMM_WORLD, &rq)
                     != MPI_SUCCESS || wait_idle(&rq) ? -1 : 0;
    free(count);
    return rc;
}

int sweep_ranks_send(const sweep_ranks_t *r, const char *buf, size_t len)
{
    (void)r;
    unsigned long long n = len;
    MPI_Request rq;
    if (MPI_Isend(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, TAG_LEN, MPI_COMM_WORLD, &rq) != MPI_SUCCESS || wait_idle(&rq))
        return -1;
    for (size_t off = 0; off < len; off += chunk_max) {
        size_t c = len - off < chunk_max ? len - off : chunk_max;
        if (MPI_Isend(buf + off, (int)c, MPI_CHAR, 0, TAG_DATA, MPI_COMM_WORLD, &rq) != MPI_SUCCESS || wait_idle(&rq))
            return -1;
    }
    return 0;
}

int sweep_ranks_recv(const sweep_ranks_t *r, int from, char **buf, size_t *len)
{
    (void)r;
    unsigned long long n;
    MPI_Request rq;
    *buf = NULL;
    if (MPI_Irecv(&n, 1, MPI_UNSIGNED_LONG_LONG, from, TAG_LEN, MPI_COMM_WORLD, &rq) != MPI_SUCCESS || wait_idle(&rq))
        return -1;
    char *b = malloc((size_t)n + 1);
    if (!b) return -1;
    for (size_t off = 0; off < n; off += chunk_max) {
        size_t c = n - off < chunk_max ? n - off : chunk_max;
        if (MPI_Irecv(b + off, (int)c, MPI_CHAR, from, TAG_DATA, MPI_COMM_WORLD, &rq) != MPI_SUCCESS || wait_idle(&rq)) {
            free(b);
            return -1;
        }
    }
    b[n] = 0;
    *buf = b;
    *len = (size_t)n;
    return 0;
}
#else
void sweep_ranks_init(sweep_ranks_t *r, int *argc, char ***argv)
{
    (void)argc, (void)argv;
    r->rank = 0;
    r->size = 1;
    r->local_size = 1;
}
void sweep_ranks_finalize(const sweep_ranks_t *r) { (void)r; }
int sweep_ranks_max(const sweep_ranks_t *r, int v)
{
    (void)r;
    return v;
}
int sweep_ranks_allgather(const sweep_ranks_t *r, void *buf, size_t size, long n)
{
    (void)r, (void)buf, (void)size, (void)n;
    return 0; /* one process: its block is all of them */
}
int sweep_ranks_send(const sweep_ranks_t *r, const char *buf, size_t len)
{
    (void)r, (void)buf, (void)len;
    return -1; /* one process: nobody to send to */
}
int sweep_ranks_recv(const sweep_ranks_t *r, int from, char **buf, size_t *len)
{
    (void)r, (void)from, (void)len;
    *buf = NULL;
    return -1;
}
#endif
