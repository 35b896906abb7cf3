/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start points from the Newton polygon of the coefficients' magnitudes (start_points.h). */
#include "start_points.h"

#include "fiv/constants.h"
#include "fiv/error.h"

#include <math.h>
#include <stdlib.h>

/* Upper convex hull of the points (k, log2c[k]) with finite log2c, by a monotone chain. */
static long upper_hull(long *hull, const double *log2c, long n)
{
    long h = 0;
    for (long k = 0; k <= n; k++) {
        if (!isfinite(log2c[k])) continue;
        while (h >= 2) {
            long a = hull[h - 2], b = hull[h - 1];
            /* drop b when it lies on or below the segment a-k */
            double cross = (double)(b - a) * (log2c[k] - log2c[a]) - (log2c[b] - log2c[a]) * (double)(k - a);
            if (cross >= 0) h--;
            else break;
        }
        hull[h++] = k;
    }
    return h;
}

int fiv_start_points(double *log2r, double *angle, const double *log2c, long n)
{
    long *hull = malloc(sizeof(long) * (size_t)(n + 1));
    if (!hull) return FIV_ENOMEM;
    long h = upper_hull(hull, log2c, n);
    long idx = 0;
    for (long e = 0; e + 1 < h; e++) {
        long i = hull[e], j = hull[e + 1], m = j - i;
        double lr = (log2c[i] - log2c[j]) / (double)m;
        /* an offset per edge (and a small fixed twist) keeps the circles' points from lining up
         * with each other or with the real axis, where real coefficients would trap them */
        double offset = FIV_TWO_PI * (double)e / (double)h + 0.4;
        for (long q = 0; q < m; q++) {
            log2r[idx] = lr;
            angle[idx] = FIV_TWO_PI * (double)q / (double)m + offset;
            idx++;
        }
    }
    free(hull);
    return FIV_OK;
}
