/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Each pole's relative distance to its nearest neighbour in frequency (pole_gaps.h), in O(n log n):
 * the poles sorted by imaginary part, each compared with the ones beside it. It only places start
 * points, so the neighbour in frequency stands in for the nearest in the plane. */
#include "pole_gaps.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/error.h"

typedef struct {
    double freq;
    long j;
} by_freq_t;

static int by_freq_cmp(const void *a, const void *b)
{
    double x = ((const by_freq_t *)a)->freq, y = ((const by_freq_t *)b)->freq;
    return (x > y) - (x < y);
}

int fiv_pole_gaps(const double complex *pole, long n, double *gap)
{
    by_freq_t *s = malloc(sizeof(by_freq_t) * (size_t)(n > 0 ? n : 1));
    if (!s) return FIV_ENOMEM;
    for (long j = 0; j < n; j++) {
        s[j] = (by_freq_t){cimag(pole[j]), j};
        gap[j] = INFINITY;
    }
    qsort(s, (size_t)n, sizeof(by_freq_t), by_freq_cmp);
    for (long k = 0; k + 1 < n; k++) {
        long a = s[k].j, b = s[k + 1].j;
        double d = cabs(pole[a] - pole[b]);
        gap[a] = fmin(gap[a], d / cabs(pole[a]));
        gap[b] = fmin(gap[b], d / cabs(pole[b]));
    }
    free(s);
    return FIV_OK;
}
