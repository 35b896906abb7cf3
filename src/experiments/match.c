/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One-to-one matching of two point sets, closest pairs first (match.h). */
#include "fiv/match.h"

#include "fiv/error.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

typedef struct {
    double d;
    long i, j;
} pair_t;

static int cmp_pair(const void *a, const void *b)
{
    const pair_t *x = a, *y = b;
    if (x->d != y->d) return x->d < y->d ? -1 : 1;
    if (x->i != y->i) return x->i < y->i ? -1 : 1;
    return (x->j > y->j) - (x->j < y->j);
}

int fiv_match_points(long *match, double *rel, const double complex *a, long na, const double complex *b,
                     long nb, double scale)
{
    for (long i = 0; i < na; i++) match[i] = -1, rel[i] = INFINITY;
    if (na == 0 || nb == 0) return FIV_OK;
    pair_t *p = (size_t)na > SIZE_MAX / sizeof(pair_t) / (size_t)nb ? NULL : malloc(sizeof(pair_t) * (size_t)na * (size_t)nb);
    char *used = p ? calloc((size_t)nb, 1) : NULL;
    if (!p || !used) {
        free(p), free(used);
        return FIV_ENOMEM;
    }
    long k = 0;
    for (long i = 0; i < na; i++)
        for (long j = 0; j < nb; j++) {
            double d = cabs(a[i] - b[j]) / fmax(cabs(b[j]), scale);
            p[k++] = (pair_t){isnan(d) ? INFINITY : d, i, j};
        }
    qsort(p, (size_t)k, sizeof *p, cmp_pair);
    for (long q = 0; q < k; q++)
        if (match[p[q].i] < 0 && !used[p[q].j]) {
            match[p[q].i] = p[q].j;
            rel[p[q].i] = p[q].d;
            used[p[q].j] = 1;
        }
    free(p);
    free(used);
    return FIV_OK;
}
