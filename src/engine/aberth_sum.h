/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Aberth's correction sum in double, A_i = sum_{j != i} 1 / (z_i - z_j), over points held as split real
 * and imaginary arrays (so that the sum's loop runs in whole vector registers; aberth_sum.c).
 *
 * Its value is the same to the last bit on every processor: each of AB_LANES lanes adds the terms of
 * the j congruent to it modulo AB_LANES in increasing j, and the lanes are added pairwise in one fixed
 * order, whatever the vector width the machine runs it at. Each term is formed as
 * q = 1 / (dr^2 + di^2), (dr q, -di q) with d = z_i - z_j, each operation rounded once (accurate while
 * |d|^2 is within double's normal range, as for the approximations double holds). Two points at
 * the same value (j != i) make the sum not finite (0 times infinity), as a non-finite point does; the
 * callers take a sum that is not finite as a step that cannot be made. */
#ifndef FIV_ABERTH_SUM_H
#define FIV_ABERTH_SUM_H

#include <complex.h>

#define AB_LANES 8

typedef struct {
    double *re, *im;
    long n;
} fiv_aberth_pts_t;

/* n points (their values unset); -1 when out of memory (nothing to clear then). */
int fiv_aberth_pts_init(fiv_aberth_pts_t *p, long n);
void fiv_aberth_pts_clear(fiv_aberth_pts_t *p);
/* All n points from z[0..n). */
void fiv_aberth_pts_set_all(fiv_aberth_pts_t *p, const double complex *z);

static inline void fiv_aberth_pts_set(fiv_aberth_pts_t *p, long i, double complex z)
{
    p->re[i] = creal(z), p->im[i] = cimag(z);
}

static inline double complex fiv_aberth_pts_get(const fiv_aberth_pts_t *p, long i)
{
    return CMPLX(p->re[i], p->im[i]);
}

/* A_i over the n points (0 <= i < n). */
double complex fiv_aberth_sum_d(const fiv_aberth_pts_t *p, long i);

/* The same sum, lane by lane in plain C: the definition the vector form must match bit for bit (the
 * tests compare them; it is also the form on compilers without vector types). */
double complex fiv_aberth_sum_lanes(const fiv_aberth_pts_t *p, long i);

#endif
