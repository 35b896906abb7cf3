/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Aberth's correction sum in double (src/engine/aberth_sum.c), the double stage's O(n^2) part:
 *  - the vector form equals the plain lane-by-lane form (aberth_sum.h's definition) bit for bit, for
 *    every i, at sizes around the lane count (n = 1 .. 17, 63 .. 65, 1001) and with i in every position
 *    of its block, the last partial block included;
 *  - it is within (n / 8 + 8) 2^-52 sum_j |1 / (z_i - z_j)| of the sum in long double, on random points
 *    at several scales and on clusters 1e-9 wide among them;
 *  - two points at one value make both sums not finite (the double stage's convention: no step
 *    there), and leave the other points' sums finite; one point alone has the sum 0. */
#include <math.h>
#include <stdlib.h>

#include "aberth_sum.h"
#include "testutil.h"

/* sum_{j != i} 1 / (z_i - z_j) in long double, and sum_j |1 / (z_i - z_j)| */
static long double complex reference(const fiv_aberth_pts_t *p, long i, long double *abs_sum)
{
    long double sr = 0, si = 0, sa = 0;
    for (long j = 0; j < p->n; j++) {
        if (j == i) continue;
        long double dr = (long double)p->re[i] - p->re[j], di = (long double)p->im[i] - p->im[j];
        long double q = dr * dr + di * di;
        sr += dr / q, si -= di / q, sa += 1 / sqrtl(q);
    }
    *abs_sum = sa;
    return sr + I * si;
}

static int same_bits(double complex a, double complex b)
{
    return (creal(a) == creal(b) || (isnan(creal(a)) && isnan(creal(b)))) &&
           (cimag(a) == cimag(b) || (isnan(cimag(a)) && isnan(cimag(b)))) &&
           signbit(creal(a)) == signbit(creal(b)) && signbit(cimag(a)) == signbit(cimag(b));
}

/* every i of p: vector form = lane form, and within the bound of the long double sum */
static void check_points(fiv_test_t *t, const fiv_aberth_pts_t *p, const char *what)
{
    long bad_bits = 0, bad_err = 0;
    double worst = 0;
    for (long i = 0; i < p->n; i++) {
        double complex v = fiv_aberth_sum_d(p, i), l = fiv_aberth_sum_lanes(p, i);
        bad_bits += !same_bits(v, l);
        long double sa;
        long double complex r = reference(p, i, &sa);
        if (!isfinite(creall(r)) || !isfinite(cimagl(r))) { /* two points at one value */
            bad_err += isfinite(creal(v)) && isfinite(cimag(v));
            continue;
        }
        double err = (double)cabsl(v - r), bound = ((double)p->n / 8 + 8) * 0x1p-52 * (double)sa;
        if (!(err <= bound)) bad_err++;
        if (sa > 0 && err / (double)sa > worst) worst = err / (double)sa;
    }
    FIV_CHECK(t, bad_bits == 0, "%s (n %ld): vector and lane forms differ at %ld points", what, p->n, bad_bits);
    FIV_CHECK(t, bad_err == 0, "%s (n %ld): %ld sums beyond the error bound (worst error / sum |terms| %g)", what,
              p->n, bad_err, worst);
}

static void random_points(fiv_test_t *t, fiv_aberth_pts_t *p, double scale, long cluster)
{
    for (long j = 0; j < p->n; j++)
        fiv_aberth_pts_set(p, j, scale * CMPLX(fiv_test_uniform(t, -1, 1), fiv_test_uniform(t, -1, 1)));
    /* the first `cluster` points within 1e-9 (relative) of one centre */
    double complex c = scale * CMPLX(0.3, -0.2);
    for (long j = 0; j < cluster && j < p->n; j++)
        fiv_aberth_pts_set(p, j, c * (1 + 1e-9 * CMPLX(fiv_test_uniform(t, -1, 1), fiv_test_uniform(t, -1, 1))));
}

static void sizes(fiv_test_t *t)
{
    const long ns[] = {1, 2, 3, 5, 7, 8, 9, 15, 16, 17, 63, 64, 65, 1001};
    const double scales[] = {1, 1e-140, 1e140}; /* |z_i - z_j|^2 in double's normal range */
    for (size_t a = 0; a < sizeof ns / sizeof ns[0]; a++)
        for (size_t b = 0; b < sizeof scales / sizeof scales[0]; b++)
            for (long cluster = 0; cluster <= 5; cluster += 5) {
                fiv_aberth_pts_t p;
                if (fiv_aberth_pts_init(&p, ns[a])) {
                    FIV_CHECK(t, 0, "out of memory");
                    return;
                }
                random_points(t, &p, scales[b], cluster);
                char what[64];
                snprintf(what, sizeof what, "random at scale %g, cluster of %ld", scales[b], cluster);
                check_points(t, &p, what);
                fiv_aberth_pts_clear(&p);
            }
}

/* two points at one value: their sums are not finite, the others' are */
static void coincident(fiv_test_t *t)
{
    const long ns[] = {2, 9, 20};
    for (size_t a = 0; a < sizeof ns / sizeof ns[0]; a++) {
        long n = ns[a];
        fiv_aberth_pts_t p;
        if (fiv_aberth_pts_init(&p, n)) {
            FIV_CHECK(t, 0, "out of memory");
            return;
        }
        random_points(t, &p, 1, 0);
        long i = (n - 1) / 2, k = n - 1; /* i and k at one value; in different blocks for n = 9 and 20 */
        fiv_aberth_pts_set(&p, k, fiv_aberth_pts_get(&p, i));
        long finite_others = 0;
        for (long j = 0; j < n; j++) {
            double complex s = fiv_aberth_sum_d(&p, j);
            int fin = isfinite(creal(s)) && isfinite(cimag(s));
            if (j == i || j == k) FIV_CHECK(t, !fin, "n %ld: point %ld meets another, its sum is not finite", n, j);
            else finite_others += fin;
        }
        FIV_CHECK(t, finite_others == n - 2, "n %ld: the other points' sums are finite (%ld of %ld)", n, finite_others,
                  n - 2);
        check_points(t, &p, "two points at one value");
        fiv_aberth_pts_clear(&p);
    }
    fiv_aberth_pts_t one;
    if (fiv_aberth_pts_init(&one, 1)) return;
    fiv_aberth_pts_set(&one, 0, CMPLX(2, 3));
    double complex s = fiv_aberth_sum_d(&one, 0);
    FIV_CHECK(t, creal(s) == 0 && cimag(s) == 0, "one point: the sum is 0 (got %g%+gi)", creal(s), cimag(s));
    fiv_aberth_pts_clear(&one);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_aberth_sum");
    sizes(&t);
    coincident(&t);
    return fiv_test_end(&t);
}
