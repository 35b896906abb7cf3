#include "fiv/roots_internal.h"

#include <math.h>
#include <stdlib.h>

void fiv_discs_init(fiv_discs_t *d, long n)
{
    d->n = n;
    d->radius = malloc(sizeof(mpfr_t) * (size_t)(n > 0 ? n : 1));
    d->comp = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    d->comp_size = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) mpfr_init2(d->radius[i], 64), mpfr_set_inf(d->radius[i], 1);
}

void fiv_discs_clear(fiv_discs_t *d)
{
    for (long i = 0; i < d->n; i++) mpfr_clear(d->radius[i]);
    free(d->radius);
    free(d->comp);
    free(d->comp_size);
}

/* Lower bound on |a - b| in double, or -1 when the difference is outside double's comfortable range:
 * each part of a - b is rounded toward zero to 53 bits, and hypot's rounding (within one ulp) is
 * taken off. */
static double dist_lower_d(const mpc_t a, const mpc_t b, mpfr_t t)
{
    mpfr_sub(t, mpc_realref(a), mpc_realref(b), MPFR_RNDZ);
    double dr = mpfr_get_d(t, MPFR_RNDZ);
    mpfr_sub(t, mpc_imagref(a), mpc_imagref(b), MPFR_RNDZ);
    double di = mpfr_get_d(t, MPFR_RNDZ);
    double h = hypot(dr, di);
    if (!(h > 0x1p-1000 && h < 0x1p1000)) return -1;
    return h * (1 - 0x1p-51);
}

static long find(long *parent, long i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

void fiv_discs_compute(fiv_discs_t *d, mpc_t *z, mpfr_t *ub, const mpfr_t lead_lo)
{
    long n = d->n;
    mpfr_t prod, dist, sum, t;
    mpfr_inits2(64, prod, dist, sum, (mpfr_ptr)0);
    mpfr_init2(t, 53);
    for (long i = 0; i < n; i++) {
        /* prod is a lower bound of |c_n| prod |z_i - z_j|, so the radius is an upper bound. The
         * distances are multiplied in double with a separate exponent (each product rounded to
         * nearest: n of them cost at most (n + 2) 2^-52 relative, taken off at the end). */
        double m = 1;
        long e = 0, slow = 0;
        mpfr_set(prod, lead_lo, MPFR_RNDD);
        for (long j = 0; j < n; j++) {
            if (j == i) continue;
            double dj = dist_lower_d(z[i], z[j], t);
            if (dj < 0) {
                fiv_dist_lower(dist, z[i], z[j]);
                mpfr_mul(prod, prod, dist, MPFR_RNDD);
                slow++;
                continue;
            }
            int ex;
            m = frexp(m * dj, &ex);
            e += ex;
        }
        mpfr_mul_d(prod, prod, m * (1 - (double)(n + 2) * 0x1p-52), MPFR_RNDD);
        mpfr_mul_2si(prod, prod, e, MPFR_RNDD);
        if (mpfr_zero_p(prod) || !mpfr_number_p(ub[i])) mpfr_set_inf(d->radius[i], 1);
        else {
            mpfr_mul_ui(d->radius[i], ub[i], (unsigned long)n, MPFR_RNDU);
            mpfr_div(d->radius[i], d->radius[i], prod, MPFR_RNDU);
        }
        (void)slow;
    }
    double *rad = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) rad[i] = mpfr_get_d(d->radius[i], MPFR_RNDU);
    long *parent = d->comp;
    for (long i = 0; i < n; i++) parent[i] = i;
    for (long i = 0; i < n; i++)
        for (long j = i + 1; j < n; j++) {
            if (find(parent, i) == find(parent, j)) continue;
            /* discs are proven apart only when the distance exceeds the sum of radii */
            double dj = dist_lower_d(z[i], z[j], t), rs = (rad[i] + rad[j]) * (1 + 0x1p-51);
            int overlap;
            if (dj >= 0 && isfinite(rs) && rs > 0x1p-1000) overlap = dj <= rs;
            else {
                mpfr_add(sum, d->radius[i], d->radius[j], MPFR_RNDU);
                fiv_dist_lower(dist, z[i], z[j]);
                overlap = mpfr_cmp(dist, sum) <= 0;
            }
            if (overlap) {
                long a = find(parent, i), b = find(parent, j);
                if (a < b) parent[b] = a;
                else parent[a] = b;
            }
        }
    free(rad);
    for (long i = 0; i < n; i++) d->comp_size[i] = 0;
    for (long i = 0; i < n; i++) d->comp[i] = find(parent, i);
    for (long i = 0; i < n; i++) d->comp_size[d->comp[i]]++;
    for (long i = 0; i < n; i++) d->comp_size[i] = d->comp_size[d->comp[i]];
    mpfr_clears(prod, dist, sum, (mpfr_ptr)0);
    mpfr_clear(t);
}

int fiv_discs_meets_other(const fiv_discs_t *d, mpc_t *z, const mpc_t c, const mpfr_t r, long comp)
{
    mpfr_t dist, sum;
    mpfr_inits2(64, dist, sum, (mpfr_ptr)0);
    int meets = 0;
    for (long j = 0; j < d->n && !meets; j++) {
        if (d->comp[j] == comp) continue;
        mpfr_add(sum, r, d->radius[j], MPFR_RNDU);
        fiv_dist_lower(dist, c, z[j]);
        meets = mpfr_cmp(dist, sum) <= 0;
    }
    mpfr_clears(dist, sum, (mpfr_ptr)0);
    return meets;
}
