/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Inclusion discs (roots_state.h): Weierstrass radii from MPFR approximations or from the
 * floating-point tier's double-double ones, and the connected components of the discs. */
#include <math.h>
#include <stdlib.h>

#include "dd.h"
#include "roots_state.h"
#include "xd.h"

typedef fiv_point_d_t point_d;

int fiv_discs_init(fiv_discs_t *d, long n)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    d->n = 0;
    d->radius = malloc(sizeof(mpfr_t) * k);
    d->comp = malloc(sizeof(long) * k);
    d->comp_size = malloc(sizeof(long) * k);
    d->radius_d = malloc(sizeof(double) * k);
    d->pts = malloc(sizeof(point_d) * k);
    if (!d->radius || !d->comp || !d->comp_size || !d->radius_d || !d->pts) {
        fiv_discs_clear(d);
        return FIV_ENOMEM;
    }
    d->n = n;
    for (long i = 0; i < n; i++) {
        mpfr_init2(d->radius[i], 64);
        mpfr_set_inf(d->radius[i], 1);
        d->radius_d[i] = INFINITY;
        d->comp[i] = i;
        d->comp_size[i] = 1;
    }
    return FIV_OK;
}

void fiv_discs_clear(fiv_discs_t *d)
{
    for (long i = 0; i < d->n; i++) mpfr_clear(d->radius[i]);
    free(d->radius);
    free(d->comp);
    free(d->comp_size);
    free(d->radius_d);
    free(d->pts);
    d->radius = NULL, d->comp = d->comp_size = NULL, d->radius_d = NULL, d->pts = NULL;
    d->n = 0;
}


static point_d make_point_d(double re, double im, int exact_zero)
{
    point_d p = {re, im, 1};
    double r = fabs(re), i = fabs(im);
    p.ok = (r == 0 || (r > 0x1p-1000 && r < 0x1p1000)) && (i == 0 || (i > 0x1p-1000 && i < 0x1p1000)) &&
           (r > 0 || i > 0 || exact_zero);
    return p;
}

static point_d to_point_d(const mpc_t a)
{
    return make_point_d(mpfr_get_d(mpc_realref(a), MPFR_RNDN), mpfr_get_d(mpc_imagref(a), MPFR_RNDN),
                        mpfr_zero_p(mpc_realref(a)) && mpfr_zero_p(mpc_imagref(a)));
}

/* The high parts of a double-double point: each within 2^-53 of its own size, as a rounding would be. */
static point_d dd_point_d(const fiv_ddc_t *a)
{
    return make_point_d(a->re.hi, a->im.hi, a->re.hi == 0 && a->im.hi == 0);
}

/* Lower bound on |a - b| from the double copies, or -1 when it would not be tight to 2^-32 (points
 * closer than about 2^-21 of their size) or the copies are out of range. Each part of each copy is
 * within 2^-53 of its own size, each double difference within 2^-53 of its result, the modulus within
 * 3 ulps: the error terms below are those with a factor 4 to spare, which also covers the rounding of
 * this expression. */
static double dist_lower_d(const point_d *a, const point_d *b)
{
    if (!a->ok || !b->ok) return -1;
    double dr = a->re - b->re, di = a->im - b->im, q = dr * dr + di * di;
    /* sqrt of the sum of squares is within 3 ulps where the squares are in range, as hypot is */
    double h = q < 0x1p1000 && q > 0x1p-1000 ? sqrt(q) : hypot(dr, di);
    double slack = 0x1p-51 * (fabs(a->re) + fabs(b->re) + fabs(a->im) + fabs(b->im) + fabs(dr) + fabs(di));
    double lower = h * (1 - 0x1p-48) - slack;
    if (!(slack <= 0x1p-32 * h) || !(h < 0x1p1000) || !(lower > 0x1p-1000)) return -1; /* keeps it tight */
    return lower;
}

/* Lower bound on |a - b| for double-double points, as an extended magnitude: from the high parts when
 * that is tight, else from the double-double differences (each part within 2^-100 of itself, and an
 * absolute 2^-1070 for a difference that underflows). */
static fiv_xd_t dist_lower_dd(const fiv_ddc_t *a, const fiv_ddc_t *b, const point_d *ad, const point_d *bd)
{
    double dj = dist_lower_d(ad, bd);
    if (dj >= 0) return fiv_xd_d(dj);
    fiv_ddc_t diff = fiv_ddc_make(fiv_dd_sub(a->re, b->re), fiv_dd_sub(a->im, b->im));
    double lo = fiv_ddc_abs_down(diff) * (1 - 0x1p-98) - 0x1p-1070;
    return fiv_xd_d(lo > 0 ? lo : 0);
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

/* Components of the discs by union-find, with meet(i, j) deciding each pair. */
#define COMPONENTS(d, meet)                                                                              \
    do {                                                                                                \
        long *parent_ = (d)->comp, n_ = (d)->n;                                                          \
        for (long i = 0; i < n_; i++) parent_[i] = i;                                                    \
        for (long i = 0; i < n_; i++)                                                                    \
            for (long j = i + 1; j < n_; j++) {                                                          \
                if (find(parent_, i) == find(parent_, j)) continue;                                      \
                if (meet) {                                                                              \
                    long a_ = find(parent_, i), b_ = find(parent_, j);                                   \
                    if (a_ < b_) parent_[b_] = a_;                                                       \
                    else parent_[a_] = b_;                                                               \
                }                                                                                        \
            }                                                                                            \
        for (long i = 0; i < n_; i++) (d)->comp_size[i] = 0;                                             \
        for (long i = 0; i < n_; i++) (d)->comp[i] = find(parent_, i);                                   \
        for (long i = 0; i < n_; i++) (d)->comp_size[(d)->comp[i]]++;                                    \
        for (long i = 0; i < n_; i++) (d)->comp_size[i] = (d)->comp_size[(d)->comp[i]];                  \
    } while (0)

int fiv_discs_compute(fiv_discs_t *d, mpc_t *z, mpfr_t *ub, const mpfr_t lead_lo)
{
    long n = d->n;
    point_d *zd = d->pts;
    mpfr_t prod, dist, sum;
    mpfr_inits2(64, prod, dist, sum, (mpfr_ptr)0);
    for (long i = 0; i < n; i++) zd[i] = to_point_d(z[i]);
    for (long i = 0; i < n; i++) {
        /* prod is a lower bound of |c_n| prod |z_i - z_j|, so the radius is an upper bound. The
         * distances are multiplied in double with a separate exponent (each product rounded to
         * nearest: n of them cost at most (n + 2) 2^-52 relative, taken off at the end). */
        double m = 1;
        long e = 0;
        mpfr_set(prod, lead_lo, MPFR_RNDD);
        for (long j = 0; j < n; j++) {
            if (j == i) continue;
            double dj = dist_lower_d(&zd[i], &zd[j]);
            if (dj < 0) {
                fiv_dist_lower(dist, z[i], z[j]);
                mpfr_mul(prod, prod, dist, MPFR_RNDD);
                continue;
            }
            int ex;
            m = fiv_frexp(m * dj, &ex);
            e += ex;
        }
        mpfr_mul_d(prod, prod, m * (1 - (double)(n + 2) * 0x1p-52), MPFR_RNDD);
        mpfr_mul_2si(prod, prod, e, MPFR_RNDD);
        if (mpfr_zero_p(prod) || !mpfr_number_p(ub[i])) mpfr_set_inf(d->radius[i], 1);
        else {
            mpfr_mul_ui(d->radius[i], ub[i], (unsigned long)n, MPFR_RNDU);
            mpfr_div(d->radius[i], d->radius[i], prod, MPFR_RNDU);
        }
    }
    double *rad = d->radius_d;
    for (long i = 0; i < n; i++) rad[i] = mpfr_get_d(d->radius[i], MPFR_RNDU);
    COMPONENTS(d, discs_meet(z[i], &zd[i], d->radius[i], rad[i], z[j], &zd[j], d->radius[j], rad[j], dist, sum));
    mpfr_clears(prod, dist, sum, (mpfr_ptr)0);
    return FIV_OK;
}

/* The floating-point tier's discs: do D(a, ra) and D(b, rb) meet? In double when everything is in
 * range, else with extended magnitudes. */
static int discs_meet_dd(const fiv_ddc_t *a, const point_d *ad, fiv_xd_t ra, double ra_d, const fiv_ddc_t *b,
                         const point_d *bd, fiv_xd_t rb, double rb_d)
{
    double dj = dist_lower_d(ad, bd), rs = (ra_d + rb_d) * (1 + 0x1p-51);
    if (dj >= 0 && isfinite(rs) && rs > 0x1p-1000) return dj <= rs;
    return fiv_xd_cmp(dist_lower_dd(a, b, ad, bd), fiv_xd_add_up(ra, rb)) <= 0;
}

int fiv_discs_compute_dd(fiv_discs_t *d, fiv_xd_t *rad, const fiv_ddc_t *z, const fiv_xd_t *ub, fiv_xd_t lead_lo,
                         int threads)
{
    long n = d->n;
    point_d *zd = d->pts;
    for (long i = 0; i < n; i++) zd[i] = dd_point_d(&z[i]);
    if (threads <= 0) threads = fiv_default_threads();
    /* each radius is its own product: threads change nothing in it */
#pragma omp parallel for schedule(static) num_threads(threads) if (fiv_threads_pay(threads, fiv_work_disc(n, n)))
    for (long i = 0; i < n; i++) {
        /* as above: the product of the distances' lower bounds in double with its own exponent,
         * (n + 2) 2^-52 taken off for its roundings */
        double m = 1;
        long e = 0;
        fiv_xd_t slow = fiv_xd_d(1);
        for (long j = 0; j < n; j++) {
            if (j == i) continue;
            double dj = dist_lower_d(&zd[i], &zd[j]);
            if (dj < 0) {
                slow = fiv_xd_mul_down(slow, dist_lower_dd(&z[i], &z[j], &zd[i], &zd[j]));
                continue;
            }
            int ex;
            m = fiv_frexp(m * dj, &ex);
            e += ex;
        }
        fiv_xd_t prod = fiv_xd_mul_down(fiv_xd_norm(m * (1 - (double)(n + 2) * 0x1p-52), e), slow);
        prod = fiv_xd_mul_down(prod, lead_lo);
        rad[i] = fiv_xd_div_up(fiv_xd_mul_up(ub[i], fiv_xd_d((double)n)), prod);
        d->radius_d[i] = fiv_xd_get_d_up(rad[i]);
        fiv_xd_get_mpfr(d->radius[i], rad[i]);
    }
    COMPONENTS(d, discs_meet_dd(&z[i], &zd[i], rad[i], d->radius_d[i], &z[j], &zd[j], rad[j], d->radius_d[j]));
    return FIV_OK;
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
        meets = discs_meet(c, &cd, r, r_d, z[j], &d->pts[j], d->radius[j], d->radius_d[j], dist, sum);
    }
    mpfr_clears(dist, sum, (mpfr_ptr)0);
    return meets;
}
