/* Pieces of the Aberth engine shared by its source files: internal, so under src/, not include/. */
#ifndef FIV_ROOTS_INTERNAL_H
#define FIV_ROOTS_INTERNAL_H

#include "fiv/ball.h"
#include "fiv/roots.h"

/* Start points from the Newton polygon (upper convex hull of (k, log2|c_k|)): for each hull edge
 * from i to j, j - i points on the circle of radius 2^((l_i - l_j)/(j - i)). Each point is given as
 * log2 of its modulus and its angle, so radii beyond double's range are fine. */
void fiv_start_points(double *log2r, double *angle, const double *log2c, long n);

/* Inclusion discs and their connected components. */
typedef struct {
    long n;
    mpfr_t *radius;   /* 64-bit, rounded up; +Inf when p' vanished or no bound */
    double *radius_d; /* the same rounded up to double (+Inf beyond double's range), for fast tests */
    long *comp;       /* component id (the smallest root index in it) */
    long *comp_size;
} fiv_discs_t;

void fiv_discs_init(fiv_discs_t *d, long n);
void fiv_discs_clear(fiv_discs_t *d);
/* r_i = n ub_i / (lead_lo prod_{j != i} |z_i - z_j|), then components of overlapping discs. */
void fiv_discs_compute(fiv_discs_t *d, mpc_t *z, mpfr_t *ub, const mpfr_t lead_lo);
/* Does D(c, r) meet any disc other than those of component `comp`? */
int fiv_discs_meets_other(const fiv_discs_t *d, mpc_t *z, const mpc_t c, const mpfr_t r, long comp);

#endif
