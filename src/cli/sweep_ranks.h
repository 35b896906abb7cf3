/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The processes of fiv sweep: MPI ranks when built with FIV_MPI (started by mpirun), else one process.
 * Samples are dealt in blocks; rank 0 gathers every other rank's records in sample order.
 *
 * A rank that waits for the others (for a slower rank's block, for rank 0 writing the files) sleeps
 * between polls of its request instead of spinning in MPI's busy wait: on a machine with as many cores
 * as ranks, or one shared with other work, a spinning rank takes the core a working rank needs. */
#ifndef FIV_CLI_SWEEP_RANKS_H
#define FIV_CLI_SWEEP_RANKS_H

#include <stddef.h>

typedef struct {
    int rank, size;
    int local_size; /* ranks on this machine (MPI_COMM_TYPE_SHARED), this one included */
} sweep_ranks_t;

/* MPI_Init (FIV_MPI), or rank 0 of 1. */
void sweep_ranks_init(sweep_ranks_t *r, int *argc, char ***argv);
void sweep_ranks_finalize(const sweep_ranks_t *r);
/* Items [*lo, *hi) of rank `rank` of `size` out of n: contiguous blocks in order, sizes within one. */
void sweep_ranks_block(long n, int rank, int size, long *lo, long *hi);
/* The largest v over all ranks (every rank gets it): one rank's failure stops them all together. */
int sweep_ranks_max(const sweep_ranks_t *r, int v);
/* buf holds n items of `size` bytes; each rank has filled its block of them (sweep_ranks_block); after
 * the call every rank has every block. 0, or -1 on every rank (no memory on one, more than 2 GB in all). */
int sweep_ranks_allgather(const sweep_ranks_t *r, void *buf, size_t size, long n);
/* A buffer from this rank to rank 0; and rank 0's receipt of the next one from rank `from` (*buf
 * malloc'd, NUL-terminated). Return 0, or -1 (no memory, a failed transfer). */
int sweep_ranks_send(const sweep_ranks_t *r, const char *buf, size_t len);
int sweep_ranks_recv(const sweep_ranks_t *r, int from, char **buf, size_t *len);

#endif
