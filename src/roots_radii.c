#include "roots_internal.h"

#include <math.h>
#include <stdlib.h>

void fiv_discs_init(fiv_discs_t *d, long n)
{
    d->n = n;
    d->radius = malloc(sizeof(mpfr_t) * (size_t)(n > 0 ? n : 1));
    d->comp = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    d->comp_size = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    d->radius_d = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) mpfr_init2(d->radius[i], 64), mpfr_set_inf(d->radius[i], 1), d->radius_d[i] = INFINITY;
}

void fiv_discs_clear(fiv_discs_t *d)
{
    for (long i = 0; i < d->n; i++) mpfr_clear(d->radius[i]);
    free(d->radius);
    free(d->comp);
    free(d->comp_size);
    free(d->radius_d);
}

/* A point rounded to double for the fast distance bounds: parts to nearest, and whether they are
 * comfortably in double's normal range (else the exact MPFR path is taken). */
typedef struct {
    double re, im;
    int ok;
} point_d;

static point_d to_point_d(const mpc_t a)
{
    point_d p = {mpfr_get_d(mpc_realref(a), MPFR_RNDN), mpfr_get_d(mpc_imagref(a), MPFR_RNDN), 1};
    double r = fabs(p.re), i = fabs(p.im);
    p.ok = (r == 0 || (r > 0x1p-1000 && r < 0x1p1000)) && (i == 0 || (i > 0x1p-1000 && i < 0x1p1000)) &&
           (r > 0 || i > 0 || (mpfr_zero_p(mpc_realref(a)) && mpfr_zero_p(mpc_imagref(a))));
    return p;
}

/* Lower bound on |a - b| from the double copies, or -1 when it would not be tight to 2^-32 (points
 * closer than about 2^-21 of their size) or
 * the copies are out of range. Each part of each copy is within 2^-53 of its own size, each double
 * difference within 2^-53 of its result, hypot within 2 ulps: the error terms below are those with a
 * factor 4 to spare, which also covers the rounding of this expression. */
static double dist_lower_d(const point_d *a, const point_d *b)
{
    if (!a->ok || !b->ok) return -1;
    double dr = a->re - b->re, di = a->im - b->im, h = hypot(dr, di);
    double slack = 0x1p-51 * (fabs(a->re) + fabs(b->re) + fabs(a->im) + fabs(b->im) + fabs(dr) + fabs(di));
    double lower = h * (1 - 0x1p-48) - slack;
    if (!(slack <= 0x1p-32 * h) || !(h < 0x1p1000) || !(lower > 0x1p-1000)) return -1; /* keeps it tight */
    return lower;
}

/* Do D(a, ra) and D(b, rb) meet (not proven apart)? ra_d, rb_d: the radii rounded up to double. Discs are
 * apart only when a lower bound of the distance exceeds an upper bound of the sum of radii: in double
 * when everything is comfortably in range, else in MPFR (dist, sum: scratch); ad, bd: double copies. */
static int discs_meet(const mpc_t a, const point_d *ad, const mpfr_t ra, double ra_d, const mpc_t b, const point_d *bd,
                      const mpfr_t rb, double rb_d, mpfr_t dist, mpfr_t sum)
{
    double dj = dist_lower_d(ad, bd), rs = (ra_d + rb_d) * (1 + 0x1p-51);
    if (dj >= 0 && isfinite(rs) && rs > 0x1p-1000) return dj <= rs;
    mpfr_add(sum, ra, rb, MPFR_RNDU);
    fiv_dist_lower(dist, a, b);
    return mpfr_cmp(dist, sum) <= 0;
}

static long find(long *parent, long i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

void fiv_discs_compute(fiv_discs_t *d, mpc_t *z, mpfr_t *ub, const mpfr_t lead_lo)
{
    long n = d->n;
    mpfr_t prod, dist, sum;
    mpfr_inits2(64, prod, dist, sum, (mpfr_ptr)0);
    point_d *zd = malloc(sizeof(point_d) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) zd[i] = to_point_d(z[i]);
    for (long i = 0; i < n; i++) {
        /* prod is a lower bound of |c_n| prod |z_i - z_j|, so the radius is an upper bound. The
         * distances are multiplied in double with a separate exponent (each product rounded to
         * nearest: n of them cost at most (n + 2) 2^-52 relative, taken off at the end). */
        double m = 1;
        long e = 0, slow = 0;
        mpfr_set(prod, lead_lo, MPFR_RNDD);
        for (long j = 0; j < n; j++) {
            if (j == i) continue;
            double dj = dist_lower_d(&zd[i], &zd[j]);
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
    double *rad = d->radius_d;
    for (long i = 0; i < n; i++) rad[i] = mpfr_get_d(d->radius[i], MPFR_RNDU);
    long *parent = d->comp;
    for (long i = 0; i < n; i++) parent[i] = i;
    for (long i = 0; i < n; i++)
        for (long j = i + 1; j < n; j++) {
            if (find(parent, i) == find(parent, j)) continue;
            if (discs_meet(z[i], &zd[i], d->radius[i], rad[i], z[j], &zd[j], d->radius[j], rad[j], dist, sum)) {
                long a = find(parent, i), b = find(parent, j);
                if (a < b) parent[b] = a;
                else parent[a] = b;
            }
        }
    for (long i = 0; i < n; i++) d->comp_size[i] = 0;
    for (long i = 0; i < n; i++) d->comp[i] = find(parent, i);
    for (long i = 0; i < n; i++) d->comp_size[d->comp[i]]++;
    for (long i = 0; i < n; i++) d->comp_size[i] = d->comp_size[d->comp[i]];
    mpfr_clears(prod, dist, sum, (mpfr_ptr)0);
    free(zd);
}

int fiv_discs_meets_other(const fiv_discs_t *d, mpc_t *z, const mpc_t c, const mpfr_t r, long comp)
{
    mpfr_t dist, sum;
    mpfr_inits2(64, dist, sum, (mpfr_ptr)0);
    double r_d = mpfr_get_d(r, MPFR_RNDU);
    point_d cd = to_point_d(c);
    int meets = 0;
    for (long j = 0; j < d->n && !meets; j++) {
        if (d->comp[j] == comp) continue;
        point_d zj = to_point_d(z[j]);
        meets = discs_meet(c, &cd, r, r_d, z[j], &zj, d->radius[j], d->radius_d[j], dist, sum);
    }
    mpfr_clears(dist, sum, (mpfr_ptr)0);
    return meets;
}
