/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Matching one set of points to another, for the limit checks of root loci (locus.h) and the
 * comparison of two models' roots: each point of one set paired with a distinct point of the other,
 * closest pairs first. */
#ifndef FIV_MATCH_H
#define FIV_MATCH_H

#include <complex.h>

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

/* Greedy one-to-one matching of points a[0..na) to b[0..nb) by increasing distance (closest pairs
 * first), the distance measured relative to max(|b_j|, scale): match[i] = j or -1 (when nb < na),
 * rel[i] the relative distance of the pair. Good enough for limit checks, where the matched pairs are
 * far closer than the points of either set are to each other. FIV_OK, or FIV_ENOMEM (it needs na x nb
 * pairs in memory) with every match[i] = -1. */
int fiv_match_points(long *match, double *rel, const double complex *a, long na, const double complex *b,
                     long nb, double scale);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
