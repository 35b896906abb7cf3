/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv_pole_gaps (src/eval/pole_gaps.c), the scale of the modal form's start points: on poles given in
 * random order, each gap is the distance to the nearer of its two neighbours in frequency relative to the
 * pole's modulus (checked against the neighbours found by brute force); a lone pole has no gap (INFINITY);
 * two poles at one value have the gap 0. */
#include <math.h>
#include <stdlib.h>

#include "fiv/error.h"
#include "pole_gaps.h"
#include "testutil.h"

/* the gap of pole j by brute force: the nearest pole below and above it in frequency (ties by index) */
static double brute_gap(const double complex *p, long n, long j)
{
    long below = -1, above = -1;
    for (long k = 0; k < n; k++) {
        if (k == j) continue;
        double f = cimag(p[k]), g = cimag(p[j]);
        if (f <= g && (below < 0 || f > cimag(p[below]))) below = k;
        if (f >= g && (above < 0 || f < cimag(p[above]))) above = k;
    }
    double gap = INFINITY;
    if (below >= 0) gap = fmin(gap, cabs(p[j] - p[below]) / cabs(p[j]));
    if (above >= 0) gap = fmin(gap, cabs(p[j] - p[above]) / cabs(p[j]));
    return gap;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_pole_gaps");
    enum { N = 300 };
    double complex p[N];
    double gap[N];
    for (long j = 0; j < N; j++) { /* lightly damped poles at distinct log-uniform frequencies */
        double w = fiv_test_loguniform(&t, 100, 1e5), zeta = fiv_test_uniform(&t, 0, 0.02);
        p[j] = w * CMPLX(-zeta, sqrt(1 - zeta * zeta));
    }
    FIV_CHECK(&t, fiv_pole_gaps(p, N, gap) == FIV_OK, "computes");
    long bad = 0;
    for (long j = 0; j < N; j++) bad += !(fabs(gap[j] - brute_gap(p, N, j)) <= 1e-12 * brute_gap(p, N, j));
    FIV_CHECK(&t, bad == 0, "%ld of %d gaps differ from the nearest neighbours' in frequency", bad, N);

    FIV_CHECK(&t, fiv_pole_gaps(p, 1, gap) == FIV_OK && isinf(gap[0]), "a lone pole: no gap (got %g)", gap[0]);
    double complex two[2] = {CMPLX(-1, 100), CMPLX(-1, 100)};
    FIV_CHECK(&t, fiv_pole_gaps(two, 2, gap) == FIV_OK && gap[0] == 0 && gap[1] == 0, "two poles at one value: gap 0");
    return fiv_test_end(&t);
}
