/* sweep_ranks.h: the only file that speaks MPI. */
#include "sweep_ranks.h"

#include <stdlib.h>
#ifdef FIV_MPI
#include <mpi.h>
#endif

void sweep_ranks_block(long samples, int rank, int size, long *lo, long *hi)
{
    long q = samples / size, extra = samples % size; /* the first `extra` ranks take one more */
    *lo = rank * q + (rank < extra ? rank : extra);
    *hi = *lo + q + (rank < extra);
}

#ifdef FIV_MPI
enum { TAG_LEN = 1, TAG_DATA = 2 };
static const size_t chunk_max = 1u << 30; /* MPI counts are int */

void sweep_ranks_init(sweep_ranks_t *r, int *argc, char ***argv)
{
    int provided;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided); /* OpenMP threads never call MPI */
    MPI_Comm_rank(MPI_COMM_WORLD, &r->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r->size);
}

void sweep_ranks_finalize(const sweep_ranks_t *r)
{
    (void)r;
    MPI_Finalize();
}

void sweep_ranks_barrier(const sweep_ranks_t *r)
{
    (void)r;
    MPI_Barrier(MPI_COMM_WORLD);
}

int sweep_ranks_max(const sweep_ranks_t *r, int v)
{
    (void)r;
    int out = v;
    MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

int sweep_ranks_send(const sweep_ranks_t *r, const char *buf, size_t len)
{
    (void)r;
    unsigned long long n = len;
    if (MPI_Send(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, TAG_LEN, MPI_COMM_WORLD) != MPI_SUCCESS) return -1;
    for (size_t off = 0; off < len; off += chunk_max) {
        size_t c = len - off < chunk_max ? len - off : chunk_max;
        if (MPI_Send(buf + off, (int)c, MPI_CHAR, 0, TAG_DATA, MPI_COMM_WORLD) != MPI_SUCCESS) return -1;
    }
    return 0;
}

int sweep_ranks_recv(const sweep_ranks_t *r, int from, char **buf, size_t *len)
{
    (void)r;
    unsigned long long n;
    *buf = NULL;
    if (MPI_Recv(&n, 1, MPI_UNSIGNED_LONG_LONG, from, TAG_LEN, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS)
        return -1;
    char *b = malloc((size_t)n + 1);
    if (!b) return -1;
    for (size_t off = 0; off < n; off += chunk_max) {
        size_t c = n - off < chunk_max ? n - off : chunk_max;
        if (MPI_Recv(b + off, (int)c, MPI_CHAR, from, TAG_DATA, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) {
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
}
void sweep_ranks_finalize(const sweep_ranks_t *r) { (void)r; }
void sweep_ranks_barrier(const sweep_ranks_t *r) { (void)r; }
int sweep_ranks_max(const sweep_ranks_t *r, int v)
{
    (void)r;
    return v;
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
