/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Horner at 64 bits in long double (poly_ld.h). MPFR spends a hundred or more instructions on each
 * 64-bit operation (its checks, flags, exponent range); the first multiprecision evaluations (the
 * conditioning that picks the first precision, the secular restarts' values) are at 64 bits, and on
 * MPSolve's mid-size polynomials they were a fifth to a third of a solve. */
#include "poly_ld.h"

#include <float.h>
#include <limits.h>
#include <stdlib.h>

/* The exponents (base 2) a coefficient, a part of z, and n + 1 times |z|'s may have (|z|^n then within
 * 2^+-FIV_LD_EXP): every Horner value and product then stays within a few times 2^+-(2 FIV_LD_EXP + 64
 * + log2(n + 1)) or is 0, far inside long double's 2^+-16382, so that none overflows or loses bits
 * below the normal range, and each is MPFR's exactly. */
#define FIV_LD_EXP 2000

/* long double is a 64-bit significand rounded to nearest, ties to even, here and now: not where an
 * emulator computes it in double, another precision control is set, or a host program has set a
 * directed rounding (each thread has its own x87 control word, so the check runs in the thread that
 * evaluates). The tie 1 + 2^-64 stays 1 (nearest even, or down/toward zero); 1 + 1.5 2^-64 goes up
 * (nearest; down/toward zero would not). */
static int ld_is_mpfr64(void)
{
#if LDBL_MANT_DIG == 64
    volatile long double one = 1, ulp = 0x1p-63L, half = 0x1p-64L, above = 0x1.8p-64L;
    long double up = one + ulp, tie = one + half, near = one + above;
    return up - one == ulp && tie == one && near == up;
#else
    return 0;
#endif
}

static int exp_ok(mpfr_srcptr x, long limit)
{
    return mpfr_zero_p(x) || (mpfr_regular_p(x) && mpfr_get_exp(x) >= -limit && mpfr_get_exp(x) <= limit);
}

int fiv_poly_ld_init(fiv_poly_ld_t *q, const fiv_cpoly_t *c)
{
    q->n = -1;
    q->re = q->im = NULL;
    if (c->prec != 64 || !ld_is_mpfr64()) return 0;
    for (long k = 0; k <= c->degree; k++)
        if (!exp_ok(mpc_realref(c->c[k]), FIV_LD_EXP) || !exp_ok(mpc_imagref(c->c[k]), FIV_LD_EXP)) return 0;
    size_t m = (size_t)c->degree + 1;
    q->re = malloc(sizeof(long double) * m);
    q->im = malloc(sizeof(long double) * m);
    if (!q->re || !q->im) {
        fiv_poly_ld_clear(q);
        return 0;
    }
    for (long k = 0; k <= c->degree; k++) {
        q->re[k] = mpfr_get_ld(mpc_realref(c->c[k]), MPFR_RNDN); /* exact: 64 bits */
        q->im[k] = mpfr_get_ld(mpc_imagref(c->c[k]), MPFR_RNDN);
    }
    q->n = c->degree;
    q->is_real = c->is_real;
    return 1;
}

void fiv_poly_ld_clear(fiv_poly_ld_t *q)
{
    free(q->re);
    free(q->im);
    q->re = q->im = NULL;
    q->n = -1;
}

/* v <- v z + c in eval_poly.c's mul_add's order: four products, then the two sums, then c; each
 * operation rounded once to the 64-bit significand. */
static inline void ld_mul_add(long double *vr, long double *vi, long double zr, long double zi, long double cr,
                              long double ci, int c_real)
{
    long double t1 = *vr * zr;
    long double t2 = *vi * zi;
    long double t3 = *vr * zi;
    long double u = *vi * zr;
    *vi = u + t3;
    *vr = t1 - t2;
    *vr = *vr + cr;
    if (!c_real) *vi = *vi + ci;
}

int fiv_poly_ld_horner(const fiv_poly_ld_t *q, const mpc_t z, mpc_t p, mpc_t dp)
{
    mpfr_srcptr a = mpc_realref(z), b = mpc_imagref(z);
    if (q->n < 0 || !exp_ok(a, FIV_LD_EXP) || !exp_ok(b, FIV_LD_EXP) || !ld_is_mpfr64()) return 0;
    long ea = mpfr_zero_p(a) ? LONG_MIN : mpfr_get_exp(a), eb = mpfr_zero_p(b) ? LONG_MIN : mpfr_get_exp(b);
    long e = ea > eb ? ea : eb;
    if (e != LONG_MIN && ((e > 0 ? e : -e) + 1) * (q->n + 1) > FIV_LD_EXP) return 0;
    long double zr = mpfr_get_ld(a, MPFR_RNDN), zi = mpfr_get_ld(b, MPFR_RNDN);
    long double pr = q->re[q->n], pi = q->im[q->n], dr = 0, di = 0;
    for (long k = q->n - 1; k >= 0; k--) {
        if (dp) ld_mul_add(&dr, &di, zr, zi, pr, pi, 0);
        ld_mul_add(&pr, &pi, zr, zi, q->re[k], q->im[k], q->is_real);
    }
    mpfr_set_ld(mpc_realref(p), pr, MPFR_RNDN);
    mpfr_set_ld(mpc_imagref(p), pi, MPFR_RNDN);
    if (dp) {
        mpfr_set_ld(mpc_realref(dp), dr, MPFR_RNDN);
        mpfr_set_ld(mpc_imagref(dp), di, MPFR_RNDN);
    }
    return 1;
}
