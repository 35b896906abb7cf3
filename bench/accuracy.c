/* SPDX-License-Identifier: GPL-3.0-or-later */
/* accuracy.h. Relative error |z - r| / |r| (absolute for a reference root at 0), computed in MPFR
 * at the roots' own precision; the matching itself uses long double, whose exponent range covers
 * every root in the set (issue 3's roots near 1e480 and 1e-567 included). */
#include "accuracy.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    long double d;
    long i, j;
} pair_t;

static int cmp_pair(const void *a, const void *b)
{
    const pair_t *x = a, *y = b;
    return (x->d > y->d) - (x->d < y->d);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* log10 of the relative error of z against reference root r (with radius rr): also whether the
 * solver's disc (radius zr) contains it, allowing the reference's radius. */
static double rel_err(const mpfr_t zre, const mpfr_t zim, const mpfr_t zr, const mpfr_t rre, const mpfr_t rim,
                      const mpfr_t rr, int *outside, double *lref)
{
    mpfr_prec_t prec = mpfr_get_prec(zre);
    if (mpfr_get_prec(rre) > prec) prec = mpfr_get_prec(rre);
    prec += 64;
    mpfr_t dr, di, d, ar, t;
    mpfr_inits2(prec, dr, di, d, ar, t, (mpfr_ptr)0);
    mpfr_sub(dr, zre, rre, MPFR_RNDN);
    mpfr_sub(di, zim, rim, MPFR_RNDN);
    mpfr_hypot(d, dr, di, MPFR_RNDN);
    mpfr_hypot(ar, rre, rim, MPFR_RNDN);
    /* inside the solver's disc? |z - r| <= zr + rr */
    mpfr_add(t, zr, rr, MPFR_RNDU);
    *outside = mpfr_number_p(zr) && mpfr_cmp(d, t) > 0;
    double out;
    if (mpfr_zero_p(ar)) { /* the reference root is 0 (exact): absolute error */
        mpfr_log10(t, d, MPFR_RNDN);
        out = mpfr_zero_p(d) ? -INFINITY : mpfr_get_d(t, MPFR_RNDN);
        *lref = -INFINITY;
    } else {
        mpfr_div(t, d, ar, MPFR_RNDN);
        if (mpfr_zero_p(t)) out = -INFINITY;
        else {
            mpfr_log10(t, t, MPFR_RNDN);
            out = mpfr_get_d(t, MPFR_RNDN);
        }
        if (mpfr_zero_p(rr) || !mpfr_number_p(rr)) *lref = mpfr_zero_p(rr) ? -INFINITY : INFINITY;
        else {
            mpfr_div(t, rr, ar, MPFR_RNDU);
            mpfr_log10(t, t, MPFR_RNDU);
            *lref = mpfr_get_d(t, MPFR_RNDU);
        }
    }
    mpfr_clears(dr, di, d, ar, t, (mpfr_ptr)0);
    return out;
}

void bench_accuracy(bench_acc_t *a, const bench_roots_t *got, const bench_roots_t *ref, long digits)
{
    memset(a, 0, sizeof *a);
    long n = ref->n, m = got->n;
    a->n_ref = n;
    a->n_got = m;
    a->lfloor = -INFINITY;
    a->lmax = a->lmed = INFINITY;
    long double *gr = malloc(sizeof(long double) * (size_t)(2 * m + 1)),
                *rr = malloc(sizeof(long double) * (size_t)(2 * n + 1)), *ra = malloc(sizeof(long double) * (size_t)(n + 1));
    for (long j = 0; j < m; j++) gr[2 * j] = mpfr_get_ld(got->re[j], MPFR_RNDN), gr[2 * j + 1] = mpfr_get_ld(got->im[j], MPFR_RNDN);
    for (long i = 0; i < n; i++) {
        rr[2 * i] = mpfr_get_ld(ref->re[i], MPFR_RNDN), rr[2 * i + 1] = mpfr_get_ld(ref->im[i], MPFR_RNDN);
        ra[i] = hypotl(rr[2 * i], rr[2 * i + 1]);
    }
    size_t np = (size_t)n * (size_t)m;
    pair_t *pairs = malloc(sizeof(pair_t) * (np ? np : 1));
    size_t k = 0;
    mpfr_t xr, xi, xd, xa;
    mpfr_inits2(64, xr, xi, xd, xa, (mpfr_ptr)0);
    for (long i = 0; i < n; i++)
        for (long j = 0; j < m; j++) {
            long double d = hypotl(gr[2 * j] - rr[2 * i], gr[2 * j + 1] - rr[2 * i + 1]);
            if (ra[i] > 0) d /= ra[i];
            if (isnan(d)) d = INFINITY;
            if (d < 1e-14L) { /* a near tie in long double (close roots): the distance at the roots' own precision */
                mpfr_prec_t pr = mpfr_get_prec(got->re[j]) > mpfr_get_prec(ref->re[i]) ? mpfr_get_prec(got->re[j])
                                                                                         : mpfr_get_prec(ref->re[i]);
                mpfr_set_prec(xr, pr + 16), mpfr_set_prec(xi, pr + 16);
                mpfr_sub(xr, got->re[j], ref->re[i], MPFR_RNDN);
                mpfr_sub(xi, got->im[j], ref->im[i], MPFR_RNDN);
                mpfr_hypot(xd, xr, xi, MPFR_RNDN);
                mpfr_hypot(xa, ref->re[i], ref->im[i], MPFR_RNDN);
                if (!mpfr_zero_p(xa)) mpfr_div(xd, xd, xa, MPFR_RNDN);
                d = mpfr_get_ld(xd, MPFR_RNDN);
            }
            pairs[k].d = d, pairs[k].i = i, pairs[k].j = j, k++;
        }
    mpfr_clears(xr, xi, xd, xa, (mpfr_ptr)0);
    qsort(pairs, np, sizeof(pair_t), cmp_pair);
    long *match = malloc(sizeof(long) * (size_t)(n + 1));
    char *used = calloc((size_t)(m + 1), 1);
    for (long i = 0; i < n; i++) match[i] = -1;
    for (size_t q = 0; q < np; q++) {
        if (match[pairs[q].i] >= 0 || used[pairs[q].j]) continue;
        match[pairs[q].i] = pairs[q].j;
        used[pairs[q].j] = 1;
    }
    double *le = malloc(sizeof(double) * (size_t)(n + 1));
    double tol_l = -(double)digits;
    a->max_err_ku = 0;
    for (long i = 0; i < n; i++) {
        long j = match[i];
        double lref = -INFINITY;
        if (j < 0) {
            le[i] = INFINITY;
            a->n_wrong++;
            continue;
        }
        int outside = 0;
        double l = rel_err(got->re[j], got->im[j], got->rad[j], ref->re[i], ref->im[i], ref->rad[i], &outside, &lref);
        if (lref > a->lfloor) a->lfloor = lref;
        int unresolved = l <= lref; /* not resolved beyond the reference's own radius */
        if (l < lref) l = lref;
        le[i] = l;
        if (l > log10(BENCH_WRONG_TOL)) {
            if (unresolved) a->n_unresolved++;
            else a->n_wrong++;
        }
        if (got->claimed[j]) {
            a->claimed++;
            if (l > tol_l + 1e-9 && l > lref + 1e-9) a->false_claims++;
        }
        if (mpfr_number_p(got->rad[j])) a->with_radius++;
        a->outside += outside;
        if (getenv("FIVBENCH_DEBUG") && (outside || l > -10))
            mpfr_fprintf(stderr, "  ref %ld (%.20Re, %.20Re) r %.3Re <- got %ld (%.20Re, %.20Re) rad %.3Re log10err %.2f%s\n", i,
                         ref->re[i], ref->im[i], ref->rad[i], j, got->re[j], got->im[j], got->rad[j], l, outside ? " OUTSIDE" : "");
        double c = ref->cond[i];
        if (isfinite(c) && c > a->max_cond) a->max_cond = c;
        if (isfinite(c) && c > 0 && isfinite(l)) {
            double r = pow(10.0, l) / (c * 0x1p-53);
            if (r > a->max_err_ku) a->max_err_ku = r;
        }
    }
    qsort(le, (size_t)n, sizeof(double), cmp_d);
    if (n > 0) {
        a->lmax = le[n - 1];
        a->lmed = le[n / 2];
        if (n % 2 == 0 && isfinite(le[n / 2 - 1]) && isfinite(le[n / 2])) a->lmed = 0.5 * (le[n / 2 - 1] + le[n / 2]);
    }
    free(le), free(match), free(used), free(pairs), free(gr), free(rr), free(ra);
}
