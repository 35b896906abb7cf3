/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certified decimal output (decimal.h): the digits chosen, the printed texts read back with directed
 * rounding, and the radius, digits, stability and frequency of the disc as printed. */
#include "fiv/decimal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/bounds.h"

#define LOG10_2 0.30102999566398119521
#define MORE_GUARD_MAX 8

void fiv_decimal_opts_default(fiv_decimal_opts_t *o, long digits)
{
    o->digits = digits < 1 ? 1 : digits;
    o->min_digits = 6;
    o->round_trip = 0;
    o->guard = 1;
    o->radius_digits = 4;
    o->keep_digits = 0;
}

void fiv_decimal_opts_double(fiv_decimal_opts_t *o, long digits)
{
    fiv_decimal_opts_default(o, digits);
    long m = o->digits + 1;
    o->min_digits = m < 6 ? 6 : m > 17 ? 17 : m;
}

/* floor(log10 |x|) for x != 0, at worst one off next to a power of ten: only digit counts depend on
 * it, never a bound. */
static long dec_exp(const mpfr_t x)
{
    long e;
    double m = mpfr_get_d_2exp(&e, x, MPFR_RNDN);
    return (long)floor(log10(fabs(m)) + (double)e * LOG10_2);
}

/* x with p significant digits, "0" when x = 0 or p < 1; malloc'd. */
static char *part_text(const mpfr_t x, long p)
{
    size_t size = (size_t)(p > 0 ? p : 1) + 48;
    char *t = malloc(size);
    if (!t) return NULL;
    if (mpfr_zero_p(x) || p < 1) strcpy(t, "0");
    else mpfr_snprintf(t, size, "%.*Re", (int)(p - 1), x);
    return t;
}

/* [lo, hi] holds the exact value of the decimal text. */
static void read_bounds(mpfr_t lo, mpfr_t hi, const char *text)
{
    mpfr_prec_t p = (mpfr_prec_t)(4 * strlen(text) + 64);
    mpfr_set_prec(lo, p);
    mpfr_set_prec(hi, p);
    mpfr_strtofr(lo, text, NULL, 10, MPFR_RNDD);
    mpfr_strtofr(hi, text, NULL, 10, MPFR_RNDU);
}

/* Upper bound on |x - t| for t in [lo, hi] (64-bit). */
static void dist_to_range(mpfr_t d, const mpfr_t x, const mpfr_t lo, const mpfr_t hi)
{
    mpfr_t t;
    mpfr_init2(t, 64);
    mpfr_sub(d, x, lo, MPFR_RNDA);
    mpfr_abs(d, d, MPFR_RNDN);
    mpfr_sub(t, x, hi, MPFR_RNDA);
    mpfr_abs(t, t, MPFR_RNDN);
    mpfr_max(d, d, t, MPFR_RNDU);
    mpfr_clear(t);
}

/* Lower bound on |t| for t in [lo, hi]. */
static void abs_lower(mpfr_t out, const mpfr_t lo, const mpfr_t hi)
{
    if (mpfr_sgn(lo) <= 0 && mpfr_sgn(hi) >= 0) mpfr_set_zero(out, 1);
    else if (mpfr_sgn(lo) > 0) mpfr_set(out, lo, MPFR_RNDD);
    else mpfr_neg(out, hi, MPFR_RNDD);
}

/* Digits of a disc whose centre has modulus >= a and whose radius is <= r: -log10(r / (a - r)) rounded
 * down (to tenths when `tenths`), 0 when the disc may hold 0, +Inf for r = 0. */
static double digits_of(const mpfr_t a, const mpfr_t r, int tenths)
{
    if (!mpfr_number_p(r)) return 0;
    if (mpfr_zero_p(r)) return INFINITY;
    mpfr_t den, l;
    mpfr_inits2(64, den, l, (mpfr_ptr)0);
    mpfr_sub(den, a, r, MPFR_RNDD);
    double out = 0;
    if (mpfr_sgn(den) > 0) {
        mpfr_div(l, r, den, MPFR_RNDU);
        mpfr_log10(l, l, MPFR_RNDU);
        mpfr_neg(l, l, MPFR_RNDD);
        if (tenths) {
            mpfr_mul_ui(l, l, 10, MPFR_RNDD);
            mpfr_floor(l, l);
            mpfr_div_ui(l, l, 10, MPFR_RNDD);
        }
        out = mpfr_get_d(l, MPFR_RNDD);
        if (out < 0) out = 0;
    }
    mpfr_clears(den, l, (mpfr_ptr)0);
    return out;
}

const char *fiv_root_status_name(fiv_root_status_t s)
{
    return s == FIV_ROOT_OK ? "ok" : s == FIV_ROOT_CLUSTER ? "cluster" : "uncertified";
}

/* The fewest significant digits whose decimal reads back to x at x's precision (to nearest; a binary
 * search below the count that always does): a given 0.8660254 is echoed as 8.660254e-01, not with the
 * 17 digits that any double would need (8.6602539999999995e-01). */
static long round_trip_digits(const mpfr_t x)
{
    if (mpfr_zero_p(x)) return 0;
    long lo = 1, hi = (long)mpfr_get_str_ndigits(10, mpfr_get_prec(x));
    mpfr_t y;
    mpfr_init2(y, mpfr_get_prec(x));
    while (lo < hi) { /* hi reads back */
        long mid = lo + (hi - lo) / 2;
        char *t = part_text(x, mid);
        int back = t && mpfr_set_str(y, t, 10, MPFR_RNDN) == 0 && mpfr_equal_p(x, y);
        free(t);
        if (back) hi = mid;
        else lo = mid + 1;
    }
    mpfr_clear(y);
    return hi;
}

/* Significant digits of each part: both parts to the absolute position of the larger part's last
 * digit (decimal.h). */
static void choose_digits(long *p_re, long *p_im, const mpc_t z, const mpfr_t r, const fiv_decimal_opts_t *o,
                          int guard)
{
    mpfr_srcptr re = mpc_realref(z), im = mpc_imagref(z);
    if (o->round_trip) {
        *p_re = round_trip_digits(re);
        *p_im = round_trip_digits(im);
        return;
    }
    int re_larger = mpfr_cmpabs(re, im) >= 0;
    mpfr_srcptr big = re_larger ? re : im, small = re_larger ? im : re;
    long pb = 0, ps = 0;
    if (!mpfr_zero_p(big)) {
        long eb = dec_exp(big), hi = o->digits + guard, lo = o->min_digits;
        if (mpfr_zero_p(r)) pb = hi;
        else if (!mpfr_number_p(r)) pb = lo;
        else pb = eb - (dec_exp(r) - guard) + 1;
        if (pb > hi) pb = hi;
        if (pb < lo) pb = lo;
        long last = eb - pb + 1; /* decade of the last printed digit */
        ps = mpfr_zero_p(small) ? 0 : dec_exp(small) - last + 1;
    }
    *p_re = re_larger ? pb : ps;
    *p_im = re_larger ? ps : pb;
}

typedef struct {
    mpfr_t re_lo, re_hi, im_lo, im_hi, d_re, d_im, dist, r_up, t, u;
} work_t;

static void work_init(work_t *w)
{
    mpfr_inits2(64, w->re_lo, w->re_hi, w->im_lo, w->im_hi, w->d_re, w->d_im, w->dist, w->r_up, w->t, w->u,
                (mpfr_ptr)0);
}

static void work_clear(work_t *w)
{
    mpfr_clears(w->re_lo, w->re_hi, w->im_lo, w->im_hi, w->d_re, w->d_im, w->dist, w->r_up, w->t, w->u,
                (mpfr_ptr)0);
}

/* freq = im / 2 pi for the root anywhere in the printed disc: its interval [f_lo, f_hi] from the printed
 * im's readings and radius r_up, the centre printed at p digits, and the radius of that text. */
static int freq_text(fiv_decimal_disc_t *d, work_t *w, long p, int rdig)
{
    mpfr_prec_t wp = mpfr_get_prec(w->im_lo) + 16;
    mpfr_t tp_lo, tp_hi, f_lo, f_hi, c;
    mpfr_inits2(wp, tp_lo, tp_hi, f_lo, f_hi, c, (mpfr_ptr)0);
    mpfr_const_pi(tp_lo, MPFR_RNDD);
    mpfr_const_pi(tp_hi, MPFR_RNDU);
    mpfr_mul_2ui(tp_lo, tp_lo, 1, MPFR_RNDD);
    mpfr_mul_2ui(tp_hi, tp_hi, 1, MPFR_RNDU);
    mpfr_sub(f_lo, w->im_lo, w->r_up, MPFR_RNDD);
    mpfr_div(f_lo, f_lo, mpfr_sgn(f_lo) >= 0 ? tp_hi : tp_lo, MPFR_RNDD);
    mpfr_add(f_hi, w->im_hi, w->r_up, MPFR_RNDU);
    mpfr_div(f_hi, f_hi, mpfr_sgn(f_hi) >= 0 ? tp_lo : tp_hi, MPFR_RNDU);
    mpfr_div(c, w->im_lo, tp_lo, MPFR_RNDN);
    d->freq = part_text(c, p);
    int rc = d->freq ? FIV_OK : FIV_ENOMEM;
    if (!rc) {
        read_bounds(w->t, w->u, d->freq);
        mpfr_sub(f_hi, f_hi, w->t, MPFR_RNDU); /* the root's freq lies within these of the text */
        mpfr_sub(f_lo, w->u, f_lo, MPFR_RNDU);
        mpfr_max(f_hi, f_hi, f_lo, MPFR_RNDU);
        mpfr_snprintf(d->freq_radius, sizeof d->freq_radius, "%.*RUe", rdig - 1, f_hi);
    }
    mpfr_clears(tp_lo, tp_hi, f_lo, f_hi, c, (mpfr_ptr)0);
    return rc;
}

/* One printing of D(z, r) with `guard` digits below the radius' decade and rdig radius digits. */
static int format(fiv_decimal_disc_t *d, const mpc_t z, const mpfr_t r, const fiv_decimal_opts_t *o, int guard,
                  int rdig)
{
    free(d->re), free(d->im), free(d->freq);
    d->re = d->im = d->freq = NULL;
    long p_re, p_im;
    choose_digits(&p_re, &p_im, z, r, o, guard);
    d->re = part_text(mpc_realref(z), p_re);
    d->im = part_text(mpc_imagref(z), p_im);
    if (!d->re || !d->im) return FIV_ENOMEM;
    work_t w;
    work_init(&w);
    read_bounds(w.re_lo, w.re_hi, d->re);
    read_bounds(w.im_lo, w.im_hi, d->im);
    dist_to_range(w.d_re, mpc_realref(z), w.re_lo, w.re_hi);
    dist_to_range(w.d_im, mpc_imagref(z), w.im_lo, w.im_hi);
    mpfr_hypot(w.dist, w.d_re, w.d_im, MPFR_RNDU);
    if (mpfr_number_p(r)) mpfr_add(w.t, r, w.dist, MPFR_RNDU);
    else mpfr_set_inf(w.t, 1);
    mpfr_snprintf(d->radius, sizeof d->radius, "%.*RUe", rdig - 1, w.t);
    mpfr_strtofr(w.r_up, d->radius, NULL, 10, MPFR_RNDU); /* the printed radius, or just above it */
    mpfr_add(d->reach, w.r_up, w.dist, MPFR_RNDU);
    abs_lower(w.t, w.re_lo, w.re_hi);
    abs_lower(w.u, w.im_lo, w.im_hi);
    d->off_real_axis = mpfr_cmp(w.u, w.r_up) > 0;
    mpfr_hypot(w.t, w.t, w.u, MPFR_RNDD);
    d->digits = digits_of(w.t, w.r_up, 1);
    if (d->digits > FIV_DECIMAL_DIGITS_MAX) d->digits = FIV_DECIMAL_DIGITS_MAX;
    d->stability = fiv_stability_range(w.re_lo, w.re_hi, w.r_up);
    int rc = freq_text(d, &w, p_im, rdig);
    work_clear(&w);
    return rc;
}

int fiv_decimal_disc(fiv_decimal_disc_t *d, const mpc_t z, const mpfr_t r, const fiv_decimal_opts_t *o)
{
    d->re = d->im = d->freq = NULL;
    d->radius[0] = d->freq_radius[0] = 0;
    mpfr_init2(d->reach, 64);
    mpfr_t rr;
    mpfr_init2(rr, 64);
    if (mpfr_nan_p(r)) mpfr_set_inf(rr, 1);
    else mpfr_set(rr, r, MPFR_RNDU);
    double have = o->keep_digits ? fiv_disc_digits(z, rr) : 0;
    int rc = FIV_OK;
    for (int more = 0; more <= MORE_GUARD_MAX; more++) {
        rc = format(d, z, rr, o, o->guard + more, o->radius_digits + 2 * more);
        /* a disc below the digits to keep cannot be brought to them by printing */
        if (rc || !o->keep_digits || d->digits >= (double)o->keep_digits || have < (double)o->keep_digits) break;
    }
    mpfr_clear(rr);
    return rc;
}

int fiv_decimal_disc_d(fiv_decimal_disc_t *d, double complex z, double r, const fiv_decimal_opts_t *o)
{
    mpc_t c;
    mpfr_t rr;
    mpc_init2(c, 53);
    mpfr_init2(rr, 53);
    mpc_set_dc(c, z, MPC_RNDNN);
    mpfr_set_d(rr, isnan(r) ? INFINITY : r, MPFR_RNDU);
    int rc = fiv_decimal_disc(d, c, rr, o);
    mpc_clear(c);
    mpfr_clear(rr);
    return rc;
}

int fiv_decimal_row_d(fiv_decimal_disc_t *d, fiv_root_status_t *printed, double complex z, double r,
                      fiv_root_status_t status, long digits)
{
    fiv_decimal_opts_t o;
    fiv_decimal_opts_default(&o, digits);
    o.keep_digits = status == FIV_ROOT_OK ? (o.digits < 15 ? o.digits : 15) : 0;
    int rc = fiv_decimal_disc_d(d, z, r, &o);
    *printed = o.keep_digits && d->digits < (double)o.keep_digits ? FIV_ROOT_UNCERTIFIED : status;
    return rc;
}

void fiv_decimal_disc_clear(fiv_decimal_disc_t *d)
{
    free(d->re), free(d->im), free(d->freq);
    d->re = d->im = d->freq = NULL;
    mpfr_clear(d->reach);
}

/* The claim a row makes about its disc's count of roots: ok and cluster rows, and isolated rows. */
static int claims_count(const fiv_root_t *w)
{
    return mpfr_number_p(w->radius) && (w->status != FIV_ROOT_UNCERTIFIED || w->cluster_size == 1);
}

int fiv_decimal_roots(fiv_decimal_disc_t *out, char *claim_kept, const fiv_roots_t *r, const fiv_decimal_opts_t *o)
{
    fiv_roots_screen_t scr;
    int rc = fiv_roots_screen_init(&scr, r);
    long i = 0;
    for (; i < r->n && !rc; i++) {
        const fiv_root_t *w = &r->r[i];
        fiv_decimal_opts_t oi = *o;
        oi.keep_digits = w->status == FIV_ROOT_OK ? o->digits : 0;
        int kept = 1;
        /* roots closer than the digits asked (Mignotte's pair 1e-40 apart) need more digits to stay
         * apart as printed: as many as the disc certifies, in doubling steps */
        double have = fiv_disc_digits(w->z, w->radius);
        long limit = isfinite(have) && have - (double)o->digits > MORE_GUARD_MAX ? (long)(have - (double)o->digits) + 2
                                                                              : MORE_GUARD_MAX;
        for (long more = 0;; more = more ? 2 * more : 1) {
            if (more > limit) more = limit;
            oi.guard = o->guard + (int)more;
            oi.radius_digits = o->radius_digits + 2 * (int)(more < MORE_GUARD_MAX ? more : MORE_GUARD_MAX);
            if (more) fiv_decimal_disc_clear(&out[i]);
            if ((rc = fiv_decimal_disc(&out[i], w->z, w->radius, &oi))) break;
            kept = (!oi.keep_digits || out[i].digits >= (double)oi.keep_digits) &&
                   (!claims_count(w) || !fiv_roots_disc_meets_other(r, &scr, i, w->z, out[i].reach));
            if (kept || more >= limit) break;
        }
        if (claim_kept) claim_kept[i] = (char)kept;
    }
    fiv_roots_screen_clear(&scr);
    if (rc) /* out[0..i) are initialised: the caller clears n; make the rest clearable */
        for (; i < r->n; i++) {
            out[i].re = out[i].im = out[i].freq = NULL;
            mpfr_init2(out[i].reach, 64);
        }
    return rc;
}

void fiv_decimal_value(mpfr_t x, const char *text)
{
    mpfr_set_prec(x, (mpfr_prec_t)(4 * strlen(text) + 64));
    mpfr_strtofr(x, text, NULL, 10, MPFR_RNDN);
}
