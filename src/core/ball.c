/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/ball.h"

#include <string.h>

void fiv_cball_init(fiv_cball_t *x, mpfr_prec_t prec)
{
    mpc_init2(x->c, prec);
    mpc_set_ui(x->c, 0, MPC_RNDNN);
    mpfr_init2(x->r, 64);
    mpfr_set_zero(x->r, 1);
}

void fiv_cball_clear(fiv_cball_t *x)
{
    mpc_clear(x->c);
    mpfr_clear(x->r);
}

/* Upper bound on |c| at 64 bits: |re| + |im| (at most sqrt 2 too large, and far cheaper than hypot). */
static void abs_up(mpfr_t out, const mpc_t c)
{
    mpfr_t t;
    mpfr_init2(t, 64);
    mpfr_abs(t, mpc_imagref(c), MPFR_RNDU);
    mpfr_set(out, mpc_realref(c), MPFR_RNDU);
    mpfr_abs(out, out, MPFR_RNDU);
    mpfr_add(out, out, t, MPFR_RNDU);
    mpfr_clear(t);
}

/* Lower bound on |c|: max(|re|, |im|). */
static void abs_down(mpfr_t out, const mpc_t c)
{
    if (mpfr_cmpabs(mpc_realref(c), mpc_imagref(c)) >= 0) mpfr_set(out, mpc_realref(c), MPFR_RNDZ);
    else mpfr_set(out, mpc_imagref(c), MPFR_RNDZ);
    mpfr_abs(out, out, MPFR_RNDZ);
}

/* Adds the rounding error of a result c just rounded to nearest at its precision (each part within
 * half an ulp: |error| <= 2^-p (|re| + |im|); 2^(1-p) (|re| + |im|) is used). */
static void add_rounding(mpfr_t r, const mpc_t c, int inexact)
{
    if (!inexact) return;
    mpfr_t a;
    mpfr_init2(a, 64);
    abs_up(a, c);
    mpfr_mul_2si(a, a, 1 - (long)mpc_get_prec(c), MPFR_RNDU);
    mpfr_add(r, r, a, MPFR_RNDU);
    mpfr_clear(a);
}

void fiv_cball_set(fiv_cball_t *x, const fiv_cball_t *y)
{
    int inex = mpc_set(x->c, y->c, MPC_RNDNN);
    mpfr_set(x->r, y->r, MPFR_RNDU);
    add_rounding(x->r, x->c, inex);
}

void fiv_cball_set_ui(fiv_cball_t *x, unsigned long v)
{
    mpc_set_ui(x->c, v, MPC_RNDNN);
    mpfr_set_zero(x->r, 1);
    add_rounding(x->r, x->c, mpfr_get_ui(mpc_realref(x->c), MPFR_RNDN) != v);
}

void fiv_cball_set_mpc(fiv_cball_t *x, const mpc_t v)
{
    int inex = mpc_set(x->c, v, MPC_RNDNN);
    mpfr_set_zero(x->r, 1);
    add_rounding(x->r, x->c, inex);
}

void fiv_cball_set_str(fiv_cball_t *x, const char *text)
{
    int inex = mpfr_set_str(mpc_realref(x->c), text, 0, MPFR_RNDN);
    mpfr_set_zero(mpc_imagref(x->c), 1);
    mpfr_set_zero(x->r, 1);
    add_rounding(x->r, x->c, inex);
}

void fiv_cball_set_pi(fiv_cball_t *x)
{
    mpfr_const_pi(mpc_realref(x->c), MPFR_RNDN);
    mpfr_set_zero(mpc_imagref(x->c), 1);
    mpfr_set_zero(x->r, 1);
    add_rounding(x->r, x->c, 1);
}

static void add_or_sub(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y, int sub)
{
    mpfr_t r;
    mpfr_init2(r, 64);
    mpfr_add(r, x->r, y->r, MPFR_RNDU);
    int inex = sub ? mpc_sub(z->c, x->c, y->c, MPC_RNDNN) : mpc_add(z->c, x->c, y->c, MPC_RNDNN);
    mpfr_set(z->r, r, MPFR_RNDU);
    add_rounding(z->r, z->c, inex);
    mpfr_clear(r);
}

void fiv_cball_add(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y) { add_or_sub(z, x, y, 0); }
void fiv_cball_sub(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y) { add_or_sub(z, x, y, 1); }

void fiv_cball_mul(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y)
{
    /* |xy - x'y'| <= |x| ry + |y| rx + rx ry for x' in x, y' in y */
    mpfr_t ax, ay, r, t;
    mpfr_inits2(64, ax, ay, r, t, (mpfr_ptr)0);
    abs_up(ax, x->c);
    abs_up(ay, y->c);
    mpfr_mul(r, ax, y->r, MPFR_RNDU);
    mpfr_mul(t, ay, x->r, MPFR_RNDU);
    mpfr_add(r, r, t, MPFR_RNDU);
    mpfr_mul(t, x->r, y->r, MPFR_RNDU);
    mpfr_add(r, r, t, MPFR_RNDU);
    int inex = mpc_mul(z->c, x->c, y->c, MPC_RNDNN);
    mpfr_set(z->r, r, MPFR_RNDU);
    add_rounding(z->r, z->c, inex);
    mpfr_clears(ax, ay, r, t, (mpfr_ptr)0);
}

void fiv_cball_mul_si(fiv_cball_t *z, const fiv_cball_t *x, long k)
{
    mpfr_t r;
    mpfr_init2(r, 64);
    mpfr_mul_ui(r, x->r, (unsigned long)(k < 0 ? -k : k), MPFR_RNDU);
    int inex = mpc_mul_si(z->c, x->c, k, MPC_RNDNN);
    mpfr_set(z->r, r, MPFR_RNDU);
    add_rounding(z->r, z->c, inex);
    mpfr_clear(r);
}

void fiv_cball_inv(fiv_cball_t *z, const fiv_cball_t *x)
{
    /* |1/x - 1/x'| <= rx / (|x| (|x| - rx)) */
    mpfr_t lo, r, t;
    mpfr_inits2(64, lo, r, t, (mpfr_ptr)0);
    abs_down(lo, x->c);
    mpfr_sub(t, lo, x->r, MPFR_RNDD);
    if (mpfr_sgn(t) <= 0) {
        mpc_set_ui(z->c, 0, MPC_RNDNN);
        mpfr_set_inf(z->r, 1);
    } else {
        mpfr_mul(t, t, lo, MPFR_RNDD);
        mpfr_div(r, x->r, t, MPFR_RNDU);
        int inex = mpc_ui_div(z->c, 1, x->c, MPC_RNDNN);
        mpfr_set(z->r, r, MPFR_RNDU);
        add_rounding(z->r, z->c, inex);
    }
    mpfr_clears(lo, r, t, (mpfr_ptr)0);
}

int fiv_cball_is_finite(const fiv_cball_t *x) { return mpfr_number_p(x->r) != 0; }
