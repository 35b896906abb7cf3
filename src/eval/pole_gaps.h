/* SPDX-License-Identifier: GPL-3.0-or-later */
/* How far apart a set of poles lies: each one's distance to its nearest neighbour in frequency
 * (pole_gaps.c), the scale on which start points next to the poles must be placed. */
#ifndef FIV_POLE_GAPS_H
#define FIV_POLE_GAPS_H

#include <complex.h>

/* gap[j] = min |pole[j] - pole[k]| / |pole[j]| over pole[j]'s neighbours k in the order of the
 * imaginary parts (INFINITY for a single pole). FIV_OK, or FIV_ENOMEM. */
int fiv_pole_gaps(const double complex *pole, long n, double *gap);

#endif
