/* The processes of fiv sweep: MPI ranks when built with FIV_MPI (started by mpirun), else one process.
 * Samples are dealt in blocks; rank 0 gathers every other rank's records in sample order. */
#ifndef FIV_CLI_SWEEP_RANKS_H
#define FIV_CLI_SWEEP_RANKS_H

#include <stddef.h>

typedef struct {
    int rank, size;
} sweep_ranks_t;

/* MPI_Init (FIV_MPI), or rank 0 of 1. */
void sweep_ranks_init(sweep_ranks_t *r, int *argc, char ***argv);
void sweep_ranks_finalize(const sweep_ranks_t *r);
/* Samples [*lo, *hi) of rank `rank` of `size`: contiguous blocks in sample order, sizes within one. */
void sweep_ranks_block(long samples, int rank, int size, long *lo, long *hi);
void sweep_ranks_barrier(const sweep_ranks_t *r);
/* The largest v over all ranks (every rank gets it): one rank's failure stops them all together. */
int sweep_ranks_max(const sweep_ranks_t *r, int v);
/* A record from this rank to rank 0; and rank 0's receipt of the next one from rank `from` (*buf
 * malloc'd, NUL-terminated). Return 0, or -1 (no memory, a failed transfer). */
int sweep_ranks_send(const sweep_ranks_t *r, const char *buf, size_t len);
int sweep_ranks_recv(const sweep_ranks_t *r, int from, char **buf, size_t *len);

#endif
