/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator on expanded coefficients (eval_poly.h): a scaled Horner in double for the double
 * stage, a compensated one for its polish, a double-double Horner with a running error bound for the
 * floating-point certified tier, and Horner in MPC with an a priori bound for the multiprecision stages. */
#include "fiv/eval_poly.h"

#include <limits.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dd.h"
#include "fiv/bounds.h"
#include "fiv/sources.h"
#include "poly_ld.h"
#include "poly_sparse.h"
#include "start_points.h"
#include "xd.h"

typedef struct fiv_eval_poly {
    fiv_coef_source_t src;
    long shift;          /* zero roots deflated: p(s) = s^shift q(s) */
    long n;              /* degree of q */
    fiv_cpoly_t cur;     /* q at the prepared precision */
    int have_cur;
    fiv_poly_ld_t cur_ld; /* cur in long double when prepared at 64 bits and that is MPFR's (poly_ld.h) */
    int have_ld;
    /* q_k = (mre_k + i mim_k) 2^ex_k, max(|mre|, |mim|) in [0.5, 1); the double-double tier adds the
     * low parts lre, lim (q_k to within dd_relerr of the exact coefficient) */
    double *mre, *mim, *lre, *lim;
    double *mabs;        /* |mre_k + i mim_k| */
    long *ex;
    double *log2abs;
    double dd_relerr;    /* |exact q_k - double-double q_k| <= dd_relerr |exact q_k| */
    mpfr_t *absc;        /* upper bounds on |exact q_k|, 64-bit */
    mpfr_t lead_lo;      /* lower bound on |exact q_n| */
    fiv_model_source_t *ms; /* the model source this evaluator owns (fiv_eval_expanded_init), or NULL */
    /* the double stage's fast path: q in the variable t = z / 2^M with M chosen so that the
     * coefficients' exponents spread least, b_k = q_k 2^(M k - gtop) (|b_k| <= 1, below 2^-1000 taken
     * as 0: they only steer), evaluated by plain Horner where |t|^n stays in range */
    int M;
    double *gre, *gim, *gabs;
    long gtop;
    int gabs_full;       /* no nonzero coefficient taken as 0 there (their exponents spread under 1000) */
    /* few nonzero terms (x^n - 1, x^n - x - 1): the floating-point forms by those terms alone
     * (poly_sparse.h), where that costs under 1/SPARSE_GAIN of Horner's n + 1 steps */
    int use_sparse;
    long sparse_cost; /* fiv_sparse_cost of its terms: the steps of one sparse evaluation */
    fiv_sparse_t sparse;
} fiv_eval_poly_t;

/* How much cheaper than Horner (in products) the terms must be: a product there carries an
 * extended-magnitude bound, several times a Horner step's work. */
#define SPARSE_GAIN 8

/* ---- double stage ---- */

/* 2^e for -1022 <= e <= 1023, from its bits. */
static double pow2_normal(long e)
{
    union { uint64_t u; double d; } v;
    v.u = (uint64_t)(e + 1023) << 52;
    return v.d;
}

/* z = u 2^rho with |u| near 1; top: the exponent of the largest scaled term, so that the scaled
 * coefficients b_k = q_k 2^(k rho - top) stay within double's range. */
typedef struct {
    int rho;
    long top;
    double ur, ui, au;
} scaled_point;

static int scale_point(const fiv_eval_poly_t *ep, double complex z, scaled_point *s)
{
    double zr = creal(z), zi = cimag(z), az = hypot(zr, zi);
    if (!(az > 0) || !isfinite(az)) return -1;
    s->rho = (int)lround(log2(az));
    s->top = LONG_MIN;
    for (long k = 0; k <= ep->n; k++)
        if (ep->mabs[k] != 0) {
            long e = ep->ex[k] + k * (long)s->rho;
            if (e > s->top) s->top = e;
        }
    s->ur = ldexp(zr, -s->rho), s->ui = ldexp(zi, -s->rho), s->au = hypot(s->ur, s->ui);
    return 0;
}

/* Horner's running exponent: at a point of modulus far from 1 the terms |b_k| |u|^k of a high degree
 * leave double's range (|u| up to 2^0.5, so 2^1000 at degree 2000), so the accumulated values are
 * scaled by 2^-RESCALE_BITS whenever they pass 2^RESCALE_BITS (exactly: a power of 2), the coefficients
 * still to come by the exponent E so gathered; the value is then v 2^E. */
#define RESCALE_BITS 400

/* b_k 2^-E (real, imaginary part, modulus); terms below 2^-1100 of the largest are dropped. */
static void scaled_coef(const fiv_eval_poly_t *ep, long k, const scaled_point *s, long E, double *br, double *bi,
                        double *ba)
{
    long e = ep->ex[k] + k * (long)s->rho - s->top - E; /* <= 0 */
    *br = *bi = *ba = 0;
    if (ep->mabs[k] != 0 && e >= -1022) { /* the same products as ldexp, without its cost */
        double scale = pow2_normal(e);
        *br = ep->mre[k] * scale, *bi = ep->mim[k] * scale, *ba = ep->mabs[k] * scale;
    } else if (ep->mabs[k] != 0 && e > -1100) {
        *br = ldexp(ep->mre[k], (int)e), *bi = ldexp(ep->mim[k], (int)e), *ba = ldexp(ep->mabs[k], (int)e);
    }
}

/* 2^rho v / d, or -1 when it is not finite. v and d are first scaled by the power of 2 that brings d
 * near 1, so that |d|^2 cannot overflow where |d| is beyond 2^511 (a point far out at high degree). */
static int unscaled_ratio(double vr, double vi, double dr, double di, int rho, double complex *ratio)
{
    int e;
    fiv_frexp(fabs(dr) > fabs(di) ? dr : di, &e);
    if (e > 500 || e < -500) vr = fiv_ldexp(vr, -e), vi = fiv_ldexp(vi, -e), dr = fiv_ldexp(dr, -e), di = fiv_ldexp(di, -e);
    double den = dr * dr + di * di;
    if (!(den > 0) || !isfinite(den) || !isfinite(vr) || !isfinite(vi)) return -1;
    double qr = (vr * dr + vi * di) / den, qi = (vi * dr - vr * di) / den;
    *ratio = ldexp(qr, rho) + I * ldexp(qi, rho);
    return isfinite(creal(*ratio)) && isfinite(cimag(*ratio)) ? 0 : -1;
}

/* The fast path's variable t = z / 2^M, when Horner on the b_k stays within double's range there:
 * |t|^n between 2^-900 and 2^900 (with room for the n + 1 terms and the derivative's factor n). */
static int fast_point(const fiv_eval_poly_t *ep, double complex z, double *tr, double *ti, double *at)
{
    *tr = fiv_ldexp(creal(z), -ep->M), *ti = fiv_ldexp(cimag(z), -ep->M);
    double a2 = *tr * *tr + *ti * *ti;
    /* n |log2 |t|| within the room, from |t|^2 (in range wherever |t|^n may be: |t| in 2^+-0.9 at n 1000);
     * the frexp exponent of |tr| + |ti| alone would send every point of modulus 1 to the slow path */
    if (!(a2 > 0x1p-1000) || !(a2 < 0x1p1000) || fabs(log2(a2)) * 0.5 * (double)ep->n > 900 - 2 * log2((double)ep->n + 2))
        return 0;
    *at = sqrt(a2);
    return 1;
}

/* The fast path at L points side by side (L a constant where it is inlined): Horner for q(t) and
 * q'(t) and the magnitude sum, one chain per point. A Horner step waits on the one before, so a
 * single chain leaves the multipliers idle; L independent chains fill them, each lane's arithmetic
 * exactly that of a single chain. */
static inline void fast_horner(const fiv_eval_poly_t *ep, int L, const double *ur, const double *ui,
                               const double *au, double complex *ratio, int *at_noise, int *rc)
{
    double vr[4] = {0}, vi[4] = {0}, dr[4] = {0}, di[4] = {0}, mag[4] = {0};
    for (long k = ep->n; k >= 0; k--) {
        double br = ep->gre[k], bi = ep->gim[k], ba = ep->gabs[k];
        for (int l = 0; l < L; l++) {
            double tr = dr[l] * ur[l] - di[l] * ui[l] + vr[l], ti = dr[l] * ui[l] + di[l] * ur[l] + vi[l];
            dr[l] = tr, di[l] = ti;
            tr = vr[l] * ur[l] - vi[l] * ui[l] + br, ti = vr[l] * ui[l] + vi[l] * ur[l] + bi;
            vr[l] = tr, vi[l] = ti;
            mag[l] = mag[l] * au[l] + ba;
        }
    }
    for (int l = 0; l < L; l++) {
        double lim = 4.0 * (double)(ep->n + 2) * 0x1p-53 * mag[l];
        at_noise[l] = vr[l] * vr[l] + vi[l] * vi[l] <= lim * lim;
        rc[l] = unscaled_ratio(vr[l], vi[l], dr[l], di[l], ep->M, &ratio[l]);
    }
}

static int newton_d(void *ctx, double complex z, double complex *ratio, int *at_noise)
{
    const fiv_eval_poly_t *ep = ctx;
    if (ep->use_sparse) return fiv_sparse_newton(&ep->sparse, z, ratio, at_noise);
    double ur, ui, au;
    if (fast_point(ep, z, &ur, &ui, &au)) {
        int rc;
        fast_horner(ep, 1, &ur, &ui, &au, ratio, at_noise, &rc);
        return rc;
    }
    scaled_point s;
    if (scale_point(ep, z, &s)) return -1;
    ur = s.ur, ui = s.ui;
    /* Horner for q(u) / 2^top and its derivative, and the magnitude sum for the noise level */
    double vr = 0, vi = 0, dr = 0, di = 0, mag = 0;
    long E = 0;
    for (long k = ep->n; k >= 0; k--) {
        double tr = dr * ur - di * ui + vr, ti = dr * ui + di * ur + vi;
        dr = tr, di = ti;
        double br, bi, ba;
        scaled_coef(ep, k, &s, E, &br, &bi, &ba);
        tr = vr * ur - vi * ui + br, ti = vr * ui + vi * ur + bi;
        vr = tr, vi = ti;
        mag = mag * s.au + ba;
        if (mag > 0x1p400) { /* mag bounds |v| and, to a factor n, |d| (RESCALE_BITS) */
            const double sc = 0x1p-400;
            vr *= sc, vi *= sc, dr *= sc, di *= sc, mag *= sc, E += RESCALE_BITS;
        }
    }
    *at_noise = hypot(vr, vi) <= 4.0 * (double)(ep->n + 2) * 0x1p-53 * mag;
    return unscaled_ratio(vr, vi, dr, di, s.rho, ratio);
}

/* newton_d at count points by the terms, one by one. */
static void count_sparse_d(const fiv_eval_poly_t *ep, const double complex *z, long count, double complex *ratio,
                           int *at_noise, int *rc)
{
    for (long i = 0; i < count; i++) rc[i] = fiv_sparse_newton(&ep->sparse, z[i], &ratio[i], &at_noise[i]);
}

/* newton_d at count points: the fast ones four at a time, the rest (and a last group of fewer than
 * four) one by one. Each point's result is what newton_d gives it. */
static void newton_d_many(void *ctx, const double complex *z, long count, double complex *ratio, int *at_noise,
                          int *rc)
{
    const fiv_eval_poly_t *ep = ctx;
    long lane[4];
    double ur[4], ui[4], au[4];
    int m = 0;
    if (ep->use_sparse) count_sparse_d(ep, z, count, ratio, at_noise, rc), count = 0;
    for (long i = 0; i < count; i++) {
        if (!fast_point(ep, z[i], &ur[m], &ui[m], &au[m])) {
            rc[i] = newton_d(ctx, z[i], &ratio[i], &at_noise[i]);
            continue;
        }
        lane[m++] = i;
        if (m < 4) continue;
        double complex r4[4];
        int n4[4], c4[4];
        fast_horner(ep, 4, ur, ui, au, r4, n4, c4);
        for (int l = 0; l < 4; l++) ratio[lane[l]] = r4[l], at_noise[lane[l]] = n4[l], rc[lane[l]] = c4[l];
        m = 0;
    }
    for (int l = 0; l < m; l++) fast_horner(ep, 1, &ur[l], &ui[l], &au[l], &ratio[lane[l]], &at_noise[lane[l]], &rc[lane[l]]);
}

/* The Newton ratio with q(u) by compensated Horner (Graillat and Menissier-Morain's complex form):
 * each step's rounding errors, exact by the transformations above, are summed by a second Horner, so
 * q comes out as if evaluated in twice the precision, on the same double coefficients. q' in plain
 * double (it only scales the step). One step: v <- v u + b with its rounding error into the second
 * Horner w; d <- d u + v. */
typedef struct {
    double vr, vi, wr, wi, dr, di;
} comp_t;

static inline void comp_step(comp_t *c, double ur, double ui, double br, double bi)
{
    double tr = c->dr * ur - c->di * ui + c->vr, ti = c->dr * ui + c->di * ur + c->vi;
    c->dr = tr, c->di = ti;
    double p1, e1, p2, e2, p3, e3, p4, e4, re, er, im, ei, nr, enr, ni, eni;
    fiv_two_prod(c->vr, ur, &p1, &e1);
    fiv_two_prod(c->vi, ui, &p2, &e2);
    fiv_two_prod(c->vr, ui, &p3, &e3);
    fiv_two_prod(c->vi, ur, &p4, &e4);
    fiv_two_sum(p1, -p2, &re, &er);
    fiv_two_sum(p3, p4, &im, &ei);
    fiv_two_sum(re, br, &nr, &enr);
    fiv_two_sum(im, bi, &ni, &eni);
    double cr = e1 - e2 + er + enr, ci = e3 + e4 + ei + eni; /* this step's error, exactly */
    tr = c->wr * ur - c->wi * ui + cr, ti = c->wr * ui + c->wi * ur + ci;
    c->wr = tr, c->wi = ti;
    c->vr = nr, c->vi = ni;
}

/* On the fast path's coefficients, at L points side by side (as fast_horner). */
static inline void comp_horner_fast(const fiv_eval_poly_t *ep, int L, const double *ur, const double *ui,
                                    double complex *ratio, int *rc)
{
    comp_t c[4] = {{0}};
    for (long k = ep->n; k >= 0; k--)
        for (int l = 0; l < L; l++) comp_step(&c[l], ur[l], ui[l], ep->gre[k], ep->gim[k]);
    for (int l = 0; l < L; l++)
        rc[l] = unscaled_ratio(c[l].vr + c[l].wr, c[l].vi + c[l].wi, c[l].dr, c[l].di, ep->M, &ratio[l]);
}

static int newton_dd(void *ctx, double complex z, double complex *ratio)
{
    const fiv_eval_poly_t *ep = ctx;
    int noise;
    if (ep->use_sparse) return fiv_sparse_newton(&ep->sparse, z, ratio, &noise); /* in double-double already */
    double ur, ui, au;
    int rc;
    if (fast_point(ep, z, &ur, &ui, &au)) {
        comp_horner_fast(ep, 1, &ur, &ui, ratio, &rc);
        return rc;
    }
    scaled_point s;
    if (scale_point(ep, z, &s)) return -1;
    comp_t c = {0};
    long E = 0;
    for (long k = ep->n; k >= 0; k--) {
        double br, bi, ba;
        scaled_coef(ep, k, &s, E, &br, &bi, &ba);
        comp_step(&c, s.ur, s.ui, br, bi);
        if (fabs(c.vr) + fabs(c.vi) + fabs(c.dr) + fabs(c.di) > 0x1p400) { /* RESCALE_BITS; steering only */
            const double sc = 0x1p-400;
            c.vr *= sc, c.vi *= sc, c.wr *= sc, c.wi *= sc, c.dr *= sc, c.di *= sc, E += RESCALE_BITS;
        }
    }
    return unscaled_ratio(c.vr + c.wr, c.vi + c.wi, c.dr, c.di, s.rho, ratio);
}

/* newton_dd at count points, the fast ones four at a time; each point's result is newton_dd's. */
static void newton_dd_many(void *ctx, const double complex *z, long count, double complex *ratio, int *rc)
{
    const fiv_eval_poly_t *ep = ctx;
    long lane[4];
    double ur[4], ui[4], au;
    int m = 0;
    for (long i = 0; i < count && ep->use_sparse; i++) rc[i] = newton_dd(ctx, z[i], &ratio[i]);
    if (ep->use_sparse) count = 0;
    for (long i = 0; i < count; i++) {
        if (!fast_point(ep, z[i], &ur[m], &ui[m], &au)) {
            rc[i] = newton_dd(ctx, z[i], &ratio[i]);
            continue;
        }
        lane[m++] = i;
        if (m < 4) continue;
        double complex r4[4];
        int c4[4];
        comp_horner_fast(ep, 4, ur, ui, r4, c4);
        for (int l = 0; l < 4; l++) ratio[lane[l]] = r4[l], rc[lane[l]] = c4[l];
        m = 0;
    }
    for (int l = 0; l < m; l++) comp_horner_fast(ep, 1, &ur[l], &ui[l], &ratio[lane[l]], &rc[lane[l]]);
}

/* Start points from the Newton polygon of the coefficients' magnitudes. */
static int start_points(void *ctx, double *log2r, double *angle)
{
    const fiv_eval_poly_t *ep = ctx;
    return fiv_start_points(log2r, angle, ep->log2abs, ep->n);
}

/* ---- the floating-point certified tier ---- */

/* p(z) at a double-double point: Horner in double-double on q(u) = sum b_k u^k, z = u 2^rho,
 * b_k = q_k 2^(k rho - top), with the running error bound e_k = e_{k+1} |u| + eps_mul |v_{k+1}| |u|
 * + eps_add' |v_k| (v the computed values; |fl(x y) - x y| <= eps_mul |x||y|, |fl(x + y) - (x + y)| <=
 * eps_add |x + y| <= eps_add' |fl(x + y)|), so |v_0 - q(u)| <= e_0 for the double-double b_k; then the
 * coefficients' own error dd_relerr sum |b_k||u|^k, and terms too small to scale (below 2^-900 of the
 * largest) bounded by their magnitudes (below 2^-1000, by their magnitudes where Horner ends). Each
 * bound is summed in double rounding to nearest and enlarged at the end by 1 + 5 (n + 2) 2^-53, which
 * covers its roundings (four per step), plus 2^-1000 per step that does arithmetic, for underflow. p' in plain double (it only steers). One point of it: z = u 2^rho.
 * The values carry a running exponent E both ways (rescale_dd down, rescale_up_dd up), so that neither
 * the growth of |u|^k (|u| up to 2^0.5) nor its decay leaves the range where those allowances are small. */
typedef struct {
    scaled_point sp;
    fiv_ddc_t u;
    double au, log2_au; /* |u| rounded up, and log2 of that (for the far-dropped terms' bound) */
} dd_lane_t;

static int dd_lane(const fiv_eval_poly_t *ep, const fiv_ddc_t *z, dd_lane_t *ln)
{
    if (scale_point(ep, CMPLX(z->re.hi, z->im.hi), &ln->sp)) return -1;
    ln->u = fiv_ddc_ldexp(*z, -ln->sp.rho);
    ln->au = fiv_ddc_modulus_up(ln->u); /* raised to the n-th power below: a tight bound */
    ln->log2_au = log2(ln->au);
    return 0;
}

/* The running exponent (RESCALE_BITS) in the Horner below, once the magnitude sum S (>= |v|) passes
 * 2^400: v, the bounds and q' scaled by 2^-400, exactly but where a part underflows, which 2^-1000
 * added to each bound covers (an underflow errs by less than 2^-1074 a part); E += 400. */
static void rescale_dd(fiv_ddc_t *v, double *e, double *S, double *drop, double *av_prev, double *dr, double *di,
                       long *E)
{
    *v = fiv_ddc_ldexp(*v, -RESCALE_BITS);
    const double sc = 0x1p-400;
    *e = *e * sc + 0x1p-1000, *S = *S * sc + 0x1p-1000, *drop = *drop * sc;
    *av_prev = *av_prev * sc + 0x1p-1000, *dr *= sc, *di *= sc, *E += RESCALE_BITS;
}

/* The other way: once S falls below 2^-400 (at |u| < 1 the terms b_k u^k of a high degree decay, to
 * 2^-2000 at degree 4000, where the underflow allowance of 2^-1000 a step would swamp the value), v,
 * the bounds and q' scaled by 2^400, exactly (every part is then far below 2^624: none overflows; a bound
 * that would, being infinite, declines the point); E -= 400. */
static void rescale_up_dd(fiv_ddc_t *v, double *e, double *S, double *drop, double *av_prev, double *dr, double *di,
                          long *E)
{
    *v = fiv_ddc_ldexp(*v, RESCALE_BITS);
    const double sc = 0x1p400;
    *e *= sc, *S *= sc, *drop *= sc, *av_prev *= sc, *dr *= sc, *di *= sc, *E -= RESCALE_BITS;
}

/* The Horner above at L points side by side (L a constant where it is inlined; as in fast_horner, a
 * chain of double-double steps is latency-bound, and independent chains overlap), each lane's
 * arithmetic exactly that of one point. */
static inline void dd_horner(const fiv_eval_poly_t *ep, int L, const dd_lane_t *ln, fiv_eval_dd_t *out, int *rc)
{
    const double eps_add = FIV_DDC_ADD_EPS * (1 + 0x1p-90);
    fiv_ddc_t v[4];
    double e[4] = {0}, S[4] = {0}, drop[4] = {0}, dr[4] = {0}, di[4] = {0}, av_prev[4] = {0};
    long E[4] = {0};
    /* terms below 2^-1000 of the scale, too small for drop's double: each bounded where it ends, as
     * 2^far_log2 (the largest such exponent in the scale of E = 0) times far_count */
    double far_log2[4] = {-INFINITY, -INFINITY, -INFINITY, -INFINITY};
    long far_count[4] = {0};
    for (int l = 0; l < L; l++) v[l] = fiv_ddc_d(0, 0);
    for (long k = ep->n; k >= 0; k--) {
        for (int l = 0; l < L; l++) {
            double ur = ln[l].u.re.hi, ui = ln[l].u.im.hi, au = ln[l].au;
            double tr = dr[l] * ur - di[l] * ui + v[l].re.hi, ti = dr[l] * ui + di[l] * ur + v[l].im.hi; /* q' in double */
            dr[l] = tr, di[l] = ti;
            long sh = ep->ex[k] + k * (long)ln[l].sp.rho - ln[l].sp.top - E[l]; /* <= -E if c_k != 0 */
            /* after a rise of E's (rescale_up_dd): the coefficient in range; a zero coefficient's ex is
             * no exponent, and scaling down by it would flush v for nothing */
            while (ep->mabs[k] != 0 && sh > RESCALE_BITS) {
                rescale_dd(&v[l], &e[l], &S[l], &drop[l], &av_prev[l], &dr[l], &di[l], &E[l]);
                sh -= RESCALE_BITS;
            }
            fiv_ddc_t b = fiv_ddc_d(0, 0);
            double ab = 0, dropped = 0;
            if (ep->mabs[k] != 0 && sh >= -900) {
                double sc = fiv_pow2((int)sh); /* exact scaling: sh >= -900 keeps the parts normal */
                b = fiv_ddc_make((fiv_dd_t){ep->mre[k] * sc, ep->lre[k] * sc}, (fiv_dd_t){ep->mim[k] * sc, ep->lim[k] * sc});
                ab = ep->mabs[k] * sc * (1 + 0x1p-50); /* |b| <= |b_hi| (1 + 2^-52), mabs within an ulp of |b_hi| */
            } else if (ep->mabs[k] != 0 && sh > -1000) { /* |b_k| < 2^(sh + 1): left out of the value, into the bound */
                dropped = ldexp(2.0, (int)sh);
            } else if (ep->mabs[k] != 0) { /* its end: |b_k| |u|^k < 2^(sh + 1 + k log2 |u|) (+1: log2's rounding) */
                double kl = (double)k * ln[l].log2_au, lg = (double)(sh + 1 + E[l]) + kl + fabs(kl) * 0x1p-40 + 1;
                if (lg > far_log2[l]) far_log2[l] = lg;
                far_count[l]++;
            }
            v[l] = fiv_ddc_add(fiv_ddc_mul(v[l], ln[l].u), b);
            double av = fiv_ddc_abs_up(v[l]);
            /* the underflow allowance where the step did arithmetic: while every term so far is dropped, v
             * stays exactly 0 and e 0 (at |u| > 1 an allowance a step there would grow with |u|^k, to
             * 2^18 at degree 3000 and |u| = 1.26) */
            double uf = e[l] != 0 || av_prev[l] != 0 || ab != 0 ? 0x1p-1000 : 0;
            e[l] = e[l] * au + FIV_DDC_MUL_EPS * av_prev[l] * au + eps_add * av + uf;
            S[l] = S[l] * au + ab;
            drop[l] = drop[l] * au + dropped;
            av_prev[l] = av;
            if (S[l] > 0x1p400) rescale_dd(&v[l], &e[l], &S[l], &drop[l], &av_prev[l], &dr[l], &di[l], &E[l]);
            else if (S[l] < 0x1p-400 && S[l] > 0 && k > 0) rescale_up_dd(&v[l], &e[l], &S[l], &drop[l], &av_prev[l], &dr[l], &di[l], &E[l]);
        }
    }
    double grow = 1 + 5.0 * (double)(ep->n + 2) * 0x1p-53;
    for (int l = 0; l < L; l++) {
        const scaled_point *sp = &ln[l].sp;
        double far = 0; /* far_count terms, each below 2^far_log2 2^-E; 2^-1074 where that underflows */
        if (far_count[l]) {
            double x = ceil(far_log2[l] - (double)E[l]);
            far = (double)far_count[l] * (x < -1074 ? 0x1p-1074 : x > 1023 ? INFINITY : ldexp(1.0, (int)x));
        }
        double err = (e[l] + ep->dd_relerr * S[l] * (1 + 0x1p-40) + drop[l] + far) * grow * (1 + 0x1p-50);
        double av = fiv_ddc_abs_up(v[l]);
        if (!isfinite(err) || !isfinite(av) || !isfinite(dr[l]) || !isfinite(di[l])) {
            rc[l] = -1;
            continue;
        }
        fiv_eval_dd_t *o = &out[l];
        long top = sp->top + E[l];
        o->p = v[l];
        o->p_exp = top;
        o->err = fiv_xd_mul_up(fiv_xd_d(err), fiv_xd_norm(0.5, top + 1));
        o->ub = fiv_xd_mul_up(fiv_xd_d((av + err) * (1 + 0x1p-50)), fiv_xd_norm(0.5, top + 1));
        o->at_noise = av <= err;
        o->dp = fiv_xd_mul_up(fiv_xd_d(hypot(dr[l], di[l])), fiv_xd_norm(0.5, top - sp->rho + 1));
        rc[l] = unscaled_ratio(v[l].re.hi + v[l].re.lo, v[l].im.hi + v[l].im.lo, dr[l], di[l], sp->rho, &o->ratio);
    }
}

static int eval_dd(void *ctx, const fiv_ddc_t *z, fiv_eval_dd_t *out)
{
    const fiv_eval_poly_t *ep = ctx;
    if (ep->use_sparse) return fiv_sparse_eval_dd(&ep->sparse, z, out);
    dd_lane_t ln;
    if (dd_lane(ep, z, &ln)) return -1;
    int rc;
    dd_horner(ep, 1, &ln, out, &rc);
    return rc;
}

/* eval_dd at count points, four at a time; each point's result is what eval_dd gives it. */
static void eval_dd_many(void *ctx, const fiv_ddc_t *z, long count, fiv_eval_dd_t *out, int *rc)
{
    const fiv_eval_poly_t *ep = ctx;
    dd_lane_t ln[4];
    long lane[4];
    int m = 0;
    for (long i = 0; i < count && ep->use_sparse; i++) rc[i] = fiv_sparse_eval_dd(&ep->sparse, &z[i], &out[i]);
    if (ep->use_sparse) count = 0;
    for (long i = 0; i < count; i++) {
        if (dd_lane(ep, &z[i], &ln[m])) {
            rc[i] = -1;
            continue;
        }
        lane[m++] = i;
        if (m < 4) continue;
        fiv_eval_dd_t o4[4];
        int c4[4];
        dd_horner(ep, 4, ln, o4, c4);
        for (int l = 0; l < 4; l++) out[lane[l]] = o4[l], rc[lane[l]] = c4[l];
        m = 0;
    }
    for (int l = 0; l < m; l++) dd_horner(ep, 1, &ln[l], &out[lane[l]], &rc[lane[l]]);
}

/* ---- multiprecision ---- */

static int prepare(void *ctx, mpfr_prec_t prec, fiv_err_t *err)
{
    fiv_eval_poly_t *ep = ctx;
    if (ep->have_cur && ep->cur.prec == prec) return FIV_OK;
    fiv_cpoly_t full;
    int rc = ep->src.get(ep->src.ctx, &full, prec, err);
    if (rc) return rc;
    if (ep->have_cur) fiv_cpoly_clear(&ep->cur);
    if (ep->have_ld) fiv_poly_ld_clear(&ep->cur_ld);
    ep->have_cur = ep->have_ld = 0;
    if (fiv_cpoly_init(&ep->cur, ep->n, prec)) {
        fiv_cpoly_clear(&full);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", ep->n + 1);
    }
    for (long k = 0; k <= ep->n; k++) mpc_set(ep->cur.c[k], full.c[k + ep->shift], MPC_RNDNN);
    ep->cur.is_real = full.is_real;
    ep->cur.coef_relerr = full.coef_relerr;
    ep->have_cur = 1;
    ep->have_ld = prec == 64 && fiv_poly_ld_init(&ep->cur_ld, &ep->cur);
    fiv_cpoly_clear(&full);
    return FIV_OK;
}

static void abs_eval_mp(const fiv_eval_poly_t *ep, const mpc_t z, mpfr_t out)
{
    fiv_abs_horner_upper(out, ep->absc, ep->n, z);
}

/* sum |q_k| r^k, an estimate for condition numbers: by Horner in double on the fast path's |b_k| at
 * t = r / 2^M (values scaled by 2^-400 past 2^400, RESCALE_BITS), where those hold every nonzero
 * coefficient and t is in double's range; else by Horner on extended magnitudes (several times the
 * work a step, and a root's condition number is asked once per root: n^2 steps in all). */
static fiv_xd_t abs_eval(void *ctx, fiv_xd_t r)
{
    const fiv_eval_poly_t *ep = ctx;
    if (ep->use_sparse) return fiv_sparse_abs_eval(&ep->sparse, r);
    long te = r.e - ep->M;
    if (ep->gabs_full && r.m > 0 && isfinite(r.m) && te > -900 && te < 900) {
        double t = fiv_ldexp(r.m, (int)te), v = 0, sc = 1;
        long E = 0;
        for (long k = ep->n; k >= 0; k--) {
            v = v * t + ep->gabs[k] * sc;
            if (v > 0x1p400) v *= 0x1p-400, sc *= 0x1p-400, E += RESCALE_BITS;
        }
        return fiv_xd_norm(v, E + ep->gtop);
    }
    fiv_xd_t acc = fiv_xd_d(0);
    for (long k = ep->n; k >= 0; k--)
        acc = fiv_xd_add_up(fiv_xd_mul_up(acc, r), fiv_xd_norm(ep->mabs[k], ep->ex[k]));
    return acc;
}

/* v <- v z + c, by four real products: MPC's correctly rounded product (exact fused forms) costs
 * several times more, and the error bound below allows for the plain one. */
static void mul_add(mpc_t v, const mpc_t z, mpc_srcptr c, int c_real, mpfr_t t1, mpfr_t t2, mpfr_t t3)
{
    mpfr_mul(t1, mpc_realref(v), mpc_realref(z), MPFR_RNDN);
    mpfr_mul(t2, mpc_imagref(v), mpc_imagref(z), MPFR_RNDN);
    mpfr_mul(t3, mpc_realref(v), mpc_imagref(z), MPFR_RNDN);
    mpfr_mul(mpc_imagref(v), mpc_imagref(v), mpc_realref(z), MPFR_RNDN);
    mpfr_add(mpc_imagref(v), mpc_imagref(v), t3, MPFR_RNDN);
    mpfr_sub(mpc_realref(v), t1, t2, MPFR_RNDN);
    if (c) {
        mpfr_add(mpc_realref(v), mpc_realref(v), mpc_realref(c), MPFR_RNDN);
        if (!c_real) mpfr_add(mpc_imagref(v), mpc_imagref(v), mpc_imagref(c), MPFR_RNDN);
    }
}

/* Horner for p, and p' unless dp is NULL (p's steps are the same either way), with eval_mp's bound. */
static int horner_mp(const fiv_eval_poly_t *ep, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    const fiv_cpoly_t *q = &ep->cur;
    mpfr_prec_t wp = mpc_get_prec(p);
    /* at 64 bits the same steps in long double where they are MPFR's (z taken to 64 bits first: the
     * bound below has room for that rounding, n u sum |c_k| |z|^k at most) */
    int done = ep->have_ld && wp == 64 && (!dp || mpc_get_prec(dp) == 64) &&
               fiv_poly_ld_horner(&ep->cur_ld, z, p, dp);
    if (!done) {
        mpfr_t t1, t2, t3;
        mpfr_inits2(wp, t1, t2, t3, (mpfr_ptr)0);
        mpc_set(p, q->c[q->degree], MPC_RNDNN);
        if (dp) mpc_set_ui(dp, 0, MPC_RNDNN);
        for (long k = q->degree - 1; k >= 0; k--) {
            if (dp) mul_add(dp, z, p, 0, t1, t2, t3);
            mul_add(p, z, q->c[k], q->is_real, t1, t2, t3);
        }
        mpfr_clears(t1, t2, t3, (mpfr_ptr)0);
    }
    /* Each Horner step, v z (four rounded products, two rounded sums) then + c_k, errs by at most
     * about 5u |v||z| + u |c_k| in modulus (u = 2^-prec), so the total stays below 6 n u sum|c_k||z|^k;
     * (8n + 8) u covers it with room, plus the coefficients' own error against the exact ones. */
    mpfr_t g;
    mpfr_init2(g, 64);
    abs_eval_mp(ep, z, err);
    mpfr_set_ui(g, (unsigned long)(8 * q->degree + 8), MPFR_RNDU);
    mpfr_mul_2si(g, g, -(long)(wp < q->prec ? wp : q->prec), MPFR_RNDU);
    mpfr_add_d(g, g, q->coef_relerr * (1 + 1e-10), MPFR_RNDU);
    mpfr_mul(err, err, g, MPFR_RNDU);
    mpfr_clear(g);
    return FIV_OK;
}

static int eval_mp(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err) { return horner_mp(ctx, z, p, dp, err); }

static int eval_mp_value(void *ctx, const mpc_t z, mpc_t p, mpfr_t err) { return horner_mp(ctx, z, p, NULL, err); }

/* The Taylor coefficient t_k(z) = p^(k)(z) / k! = sum_{j >= k} C(j, k) c_j z^(j-k) by one Horner pass
 * (the binomials exact, in GMP integers). Taylor coefficients only steer a cluster's centre (a root
 * of t_{m-1}), so no error bound is kept. */
static void taylor_one(const fiv_cpoly_t *q, const mpc_t z, long k, mpc_t out, mpc_t term, mpz_t bin, mpfr_t *t)
{
    long n = q->degree;
    mpc_set_ui(out, 0, MPC_RNDNN);
    mpz_bin_uiui(bin, (unsigned long)n, (unsigned long)k);
    for (long j = n; j >= k; j--) {
        mpfr_mul_z(mpc_realref(term), mpc_realref(q->c[j]), bin, MPFR_RNDN);
        mpfr_mul_z(mpc_imagref(term), mpc_imagref(q->c[j]), bin, MPFR_RNDN);
        mul_add(out, z, term, 0, t[0], t[1], t[2]);
        if (j > k) { /* C(j - 1, k) = C(j, k) (j - k) / j, exactly */
            mpz_mul_ui(bin, bin, (unsigned long)(j - k));
            mpz_divexact_ui(bin, bin, (unsigned long)j);
        }
    }
}

static int taylor_mp(void *ctx, const mpc_t z, long k, mpc_t tk, mpc_t tk1)
{
    const fiv_eval_poly_t *ep = ctx;
    const fiv_cpoly_t *q = &ep->cur;
    mpc_set_ui(tk, 0, MPC_RNDNN);
    mpc_set_ui(tk1, 0, MPC_RNDNN);
    if (k > q->degree) return FIV_OK;
    mpfr_prec_t wp = mpc_get_prec(tk);
    mpc_t term;
    mpz_t bin;
    mpfr_t t[3];
    mpc_init2(term, wp);
    mpz_init(bin);
    for (int i = 0; i < 3; i++) mpfr_init2(t[i], wp);
    taylor_one(q, z, k, tk, term, bin, t);
    if (k + 1 <= q->degree) taylor_one(q, z, k + 1, tk1, term, bin, t);
    mpc_clear(term);
    mpz_clear(bin);
    for (int i = 0; i < 3; i++) mpfr_clear(t[i]);
    return FIV_OK;
}

static void lead_lower(void *ctx, mpfr_t out)
{
    const fiv_eval_poly_t *ep = ctx;
    mpfr_set(out, ep->lead_lo, MPFR_RNDD);
}

static int lead_d(void *ctx, double complex *m, long *e)
{
    const fiv_eval_poly_t *ep = ctx;
    *m = CMPLX(ep->mre[ep->n], ep->mim[ep->n]);
    *e = ep->ex[ep->n];
    return 0;
}

/* ---- set-up ---- */

static void poly_free(void *ctx)
{
    fiv_eval_poly_t *ep = ctx;
    if (!ep) return;
    if (ep->have_cur) fiv_cpoly_clear(&ep->cur);
    if (ep->have_ld) fiv_poly_ld_clear(&ep->cur_ld);
    if (ep->absc) {
        for (long k = 0; k <= ep->n; k++) mpfr_clear(ep->absc[k]);
        mpfr_clear(ep->lead_lo);
    }
    free(ep->absc);
    free(ep->mre);
    free(ep->mim);
    free(ep->lre);
    free(ep->lim);
    free(ep->mabs);
    free(ep->ex);
    free(ep->log2abs);
    free(ep->gre);
    free(ep->gim);
    free(ep->gabs);
    if (ep->use_sparse) fiv_sparse_clear(&ep->sparse);
    free(ep->ms);
    free(ep);
}

/* The fast path's M (the smallest spread of the scaled coefficients' exponents, as GSL's bridge
 * balances them) and its coefficients. */
static int global_scaling(fiv_eval_poly_t *ep)
{
    long *e = malloc(sizeof(long) * (size_t)(ep->n + 1));
    if (!e) return FIV_ENOMEM;
    for (long k = 0; k <= ep->n; k++) e[k] = ep->mabs[k] != 0 ? ep->ex[k] : LONG_MIN;
    long M = fiv_balance_exponent(e, ep->n);
    free(e);
    ep->M = (int)M;
    size_t len = (size_t)(ep->n + 1);
    ep->gre = malloc(sizeof(double) * len);
    ep->gim = malloc(sizeof(double) * len);
    ep->gabs = malloc(sizeof(double) * len);
    if (!ep->gre || !ep->gim || !ep->gabs) return FIV_ENOMEM;
    long top = LONG_MIN;
    for (long k = 0; k <= ep->n; k++)
        if (ep->mabs[k] != 0 && ep->ex[k] + k * M > top) top = ep->ex[k] + k * M;
    ep->gtop = top;
    ep->gabs_full = 1;
    for (long k = 0; k <= ep->n; k++) {
        long e = ep->ex[k] + k * M - top;
        if (ep->mabs[k] != 0 && e < -1000) ep->gabs_full = 0;
        double sc = ep->mabs[k] != 0 && e >= -1000 ? fiv_pow2((int)e) : 0;
        ep->gre[k] = ep->mre[k] * sc, ep->gim[k] = ep->mim[k] * sc, ep->gabs[k] = ep->mabs[k] * sc;
    }
    return FIV_OK;
}

/* The terms' form where it pays (SPARSE_GAIN), from the double-double arrays. */
static int choose_sparse(fiv_eval_poly_t *ep)
{
    long *k = malloc(sizeof(long) * (size_t)(ep->n + 1)), m = 0;
    if (!k) return FIV_ENOMEM;
    for (long j = 0; j <= ep->n; j++)
        if (ep->mabs[j] != 0) k[m++] = j;
    int rc = FIV_OK;
    long cost = fiv_sparse_cost(k, m);
    if (cost * SPARSE_GAIN < ep->n + 1) {
        rc = fiv_sparse_init(&ep->sparse, k, m, ep->mre, ep->lre, ep->mim, ep->lim, ep->ex, ep->dd_relerr);
        ep->use_sparse = rc == FIV_OK;
        ep->sparse_cost = cost;
    }
    free(k);
    return rc;
}

/* Fills the double and double-double arrays and the 64-bit magnitude bounds from coefficients at some
 * precision (128 bits: the double-double parts are then within 2^-104 of them). */
static int fill_magnitudes(fiv_eval_poly_t *ep, const fiv_cpoly_t *full)
{
    size_t len = (size_t)(ep->n + 1);
    double **arr[] = {&ep->mre, &ep->mim, &ep->lre, &ep->lim, &ep->mabs, &ep->log2abs};
    for (size_t q = 0; q < sizeof arr / sizeof *arr; q++)
        if (!(*arr[q] = malloc(sizeof(double) * len))) return FIV_ENOMEM;
    if (!(ep->ex = malloc(sizeof(long) * len))) return FIV_ENOMEM;
    if (!(ep->absc = malloc(sizeof(mpfr_t) * len))) return FIV_ENOMEM;
    ep->dd_relerr = full->coef_relerr * (1 + 0x1p-40) + 0x1p-104;
    mpfr_t a;
    mpfr_init2(a, mpc_get_prec(full->c[0]) + 64);
    for (long k = 0; k <= ep->n; k++) {
        mpc_srcptr c = full->c[k + ep->shift];
        mpfr_init2(ep->absc[k], 64);
        mpc_abs(ep->absc[k], c, MPFR_RNDU);
        mpfr_mul_d(ep->absc[k], ep->absc[k], 1 + full->coef_relerr * (1 + 1e-10), MPFR_RNDU);
        ep->mre[k] = ep->mim[k] = ep->lre[k] = ep->lim[k] = ep->mabs[k] = 0;
        ep->ex[k] = 0;
        ep->log2abs[k] = -INFINITY;
        if (mpc_cmp_si_si(c, 0, 0) == 0) continue;
        /* common exponent of the two parts: that of the larger */
        long er = LONG_MIN, ei = LONG_MIN;
        if (!mpfr_zero_p(mpc_realref(c))) er = mpfr_get_exp(mpc_realref(c));
        if (!mpfr_zero_p(mpc_imagref(c))) ei = mpfr_get_exp(mpc_imagref(c));
        long e = er > ei ? er : ei;
        double *hi[2] = {&ep->mre[k], &ep->mim[k]}, *lo[2] = {&ep->lre[k], &ep->lim[k]};
        mpfr_srcptr part[2] = {mpc_realref(c), mpc_imagref(c)};
        for (int q = 0; q < 2; q++) {
            mpfr_mul_2si(a, part[q], -e, MPFR_RNDN); /* exact */
            *hi[q] = mpfr_get_d(a, MPFR_RNDN);
            mpfr_sub_d(a, a, *hi[q], MPFR_RNDN);     /* exact */
            *lo[q] = mpfr_get_d(a, MPFR_RNDN);
        }
        ep->ex[k] = e;
        ep->mabs[k] = hypot(ep->mre[k], ep->mim[k]);
        ep->log2abs[k] = (double)e + log2(ep->mabs[k]);
    }
    if (global_scaling(ep) || choose_sparse(ep)) return FIV_ENOMEM;
    mpfr_init2(ep->lead_lo, 64);
    mpc_abs(ep->lead_lo, full->c[ep->n + ep->shift], MPFR_RNDD);
    mpfr_mul_d(ep->lead_lo, ep->lead_lo, 1 - 2 * full->coef_relerr - 0x1p-60, MPFR_RNDD);
    mpfr_clear(a);
    return FIV_OK;
}

int fiv_eval_poly_init(fiv_eval_t *ev, const fiv_coef_source_t *src, fiv_err_t *err)
{
    memset(ev, 0, sizeof *ev);
    fiv_cpoly_t full;
    int rc = src->get(src->ctx, &full, 128, err);
    if (rc) return rc;
    long top = full.degree, low = 0;
    while (top >= 0 && mpc_cmp_si_si(full.c[top], 0, 0) == 0) top--;
    if (top < 0) {
        fiv_cpoly_clear(&full);
        return fiv_err_set(err, FIV_EINPUT, "the zero polynomial has no isolated roots");
    }
    while (low < top && mpc_cmp_si_si(full.c[low], 0, 0) == 0) low++;
    fiv_eval_poly_t *ep = calloc(1, sizeof *ep);
    if (!ep) {
        fiv_cpoly_clear(&full);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (degree %ld)", top);
    }
    ep->src = *src;
    ep->shift = low;
    ep->n = top - low;
    rc = fill_magnitudes(ep, &full);
    fiv_cpoly_clear(&full);
    if (rc) {
        poly_free(ep);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (degree %ld)", top);
    }
    ev->ctx = ep;
    ev->degree = ep->n;
    ev->zero_roots = low;
    ev->is_real = src->is_real;
    ev->prepare = prepare;
    ev->start_points = start_points;
    ev->newton_d = newton_d;
    ev->newton_d_many = newton_d_many;
    ev->newton_dd = newton_dd;
    ev->newton_dd_many = newton_dd_many;
    ev->eval_dd = eval_dd;
    ev->eval_dd_many = eval_dd_many;
    ev->eval_mp = eval_mp;
    ev->eval_mp_value = eval_mp_value;
    ev->mp_threadsafe = 1; /* eval_mp reads only the prepared coefficients */
    ev->eval_terms = ep->use_sparse ? ep->sparse_cost : 0; /* the MPFR form is Horner's still */
    ev->taylor_mp = taylor_mp;
    ev->lead_lower = lead_lower;
    ev->lead_d = lead_d;
    ev->abs_eval = abs_eval;
    ev->free = poly_free;
    ev->what = src->what;
    return FIV_OK;
}

int fiv_eval_expanded_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    memset(ev, 0, sizeof *ev);
    fiv_model_source_t *ms = malloc(sizeof *ms);
    fiv_coef_source_t src;
    if (!ms) return fiv_err_set(err, FIV_ENOMEM, "out of memory (model source)");
    int rc = fiv_model_source_init(ms, &src, m, f, err);
    if (!rc) rc = fiv_eval_poly_init(ev, &src, err);
    if (rc) {
        free(ms);
        return rc;
    }
    ((fiv_eval_poly_t *)ev->ctx)->ms = ms;
    return FIV_OK;
}

const fiv_cpoly_t *fiv_eval_poly_coeffs(const fiv_eval_t *ev)
{
    const fiv_eval_poly_t *ep = ev->ctx;
    return &ep->cur;
}
