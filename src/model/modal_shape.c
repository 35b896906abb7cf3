/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form's shape and its poles (modal_internal.h). */
#include <stdlib.h>

#include "fiv/charpoly.h"
#include "fiv/modal.h"
#include "modal_internal.h"

int *fiv_modal_multiplicities(const fiv_model_t *m, fiv_func_t f)
{
    int *mult = malloc(sizeof(int) * (m->table.n > 0 ? m->table.n : 1));
    if (!mult) return NULL;
    int e1 = f == FIV_FUNC_E1 && m->c.epsN0.d != 0.0;
    for (size_t j = 0; j < m->table.n; j++)
        mult[j] = 1 + (e1 && (!m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j])));
    return mult;
}

/* A mode that adds nothing to f's sums (its products exactly zero: fiv_num_t holds no nonzero value
 * that reads as 0.0): D = S11 + mu S12 + 1/kn reads a11 and a12, E2 = 1 + s eps (S22 + 1/kt) only
 * a22, E1 all three. Its den_j then divides p exactly: its two poles are known roots (the pin's first
 * mode in Table 1, a22 = 0, for E2), which no evaluation at a pole could reach. */
int fiv_modal_mode_inert(const fiv_mode_t *md, fiv_func_t f)
{
    if (f == FIV_FUNC_E2) return md->a22.d == 0;
    if (f == FIV_FUNC_D) return md->a11.d == 0 && md->a12.d == 0;
    return md->a11.d == 0 && md->a12.d == 0 && md->a22.d == 0;
}

int fiv_modal_shape_init(fiv_modal_shape_t *sh, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    long n = (long)m->table.n;
    size_t count = (size_t)(n > 0 ? n : 1);
    sh->n = n;
    sh->f = f;
    sh->mult = fiv_modal_multiplicities(m, f);
    sh->pole = malloc(sizeof(int) * count);
    sh->known = malloc(sizeof(int) * count);
    sh->inert = malloc(sizeof(int) * count);
    if (!sh->mult || !sh->pole || !sh->known || !sh->inert) {
        fiv_modal_shape_clear(sh);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form of %ld modes)", n);
    }
    sh->known_roots = 0;
    for (long j = 0; j < n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        sh->inert[j] = fiv_modal_mode_inert(md, f);
        /* the order of F's pole at den_j: none for an inert mode, one for a rank-one mode in E1 */
        int pole = sh->inert[j] ? 0 : (sh->mult[j] == 2 && !fiv_charpoly_double_pole(md)) ? 1 : sh->mult[j];
        sh->pole[j] = pole;
        sh->known[j] = sh->mult[j] - pole;
        sh->known_roots += 2 * sh->known[j];
    }
    sh->degree = fiv_charpoly_degree(m, f) - sh->known_roots;
    return FIV_OK;
}

void fiv_modal_shape_clear(fiv_modal_shape_t *sh)
{
    free(sh->mult);
    free(sh->pole);
    free(sh->known);
    free(sh->inert);
    sh->mult = sh->pole = sh->known = sh->inert = NULL;
}

void fiv_modal_pole_mp(mpc_t z, mpfr_t radius, const fiv_mode_t *md, int upper)
{
    /* zeta^2 - 1 cancels when zeta is near 1: the working precision grows until it is resolved to 16
     * bits beyond the bits lost (a zeta within 2^-600 of 1 but not 1 has more than 80 digits, more
     * than a model number can) */
    mpfr_prec_t p0 = mpc_get_prec(z) + 32, p = p0;
    mpfr_t w, zeta, d, a;
    mpfr_inits2(p, w, zeta, d, a, (mpfr_ptr)0);
    for (;;) {
        mpfr_set_prec(zeta, p);
        mpfr_set_prec(d, p);
        mpfr_set_str(zeta, md->zeta.text, 0, MPFR_RNDN);
        mpfr_sqr(d, zeta, MPFR_RNDN);
        mpfr_sub_ui(d, d, 1, MPFR_RNDN);                  /* zeta^2 - 1 */
        if (mpfr_zero_p(d) ? p > p0 + 700 : mpfr_get_exp(d) >= -16 || p > p0 + 700) break;
        p += mpfr_zero_p(d) ? 700 : 32 - mpfr_get_exp(d);
    }
    mpfr_set_prec(w, p);
    mpfr_set_prec(a, p);
    mpfr_set_str(w, md->f_hz.text, 0, MPFR_RNDN);
    mpfr_const_pi(a, MPFR_RNDN);
    mpfr_mul(w, w, a, MPFR_RNDN);
    mpfr_mul_2ui(w, w, 1, MPFR_RNDN);                     /* w = 2 pi f */
    if (mpfr_sgn(d) < 0) {                                /* underdamped: -zeta w +- i w sqrt(1 - zeta^2) */
        mpfr_neg(d, d, MPFR_RNDN);
        mpfr_sqrt(d, d, MPFR_RNDN);
        mpfr_mul(d, d, w, MPFR_RNDN);
        mpfr_mul(a, zeta, w, MPFR_RNDN);
        mpfr_neg(a, a, MPFR_RNDN);
        mpc_set_fr_fr(z, a, d, MPC_RNDNN);
        if (!upper) mpc_conj(z, z, MPC_RNDNN);
    } else {                                              /* overdamped: two real roots, product w^2 */
        mpfr_sqrt(d, d, MPFR_RNDN);
        mpfr_add(d, d, zeta, MPFR_RNDN);
        mpfr_mul(d, d, w, MPFR_RNDN);
        mpfr_neg(d, d, MPFR_RNDN);                        /* the larger: -w (zeta + sqrt) */
        if (upper) {                                      /* the one nearer 0: w^2 / that */
            mpfr_sqr(a, w, MPFR_RNDN);
            mpfr_div(d, a, d, MPFR_RNDN);
        }
        mpc_set_fr(z, d, MPC_RNDNN);
    }
    /* a handful of roundings at p bits, each within 2^-p relative, at most 2^16 times that after the
     * square root of a zeta^2 - 1 resolved as above: far inside 2^4 ulps of z */
    mpc_abs(radius, z, MPFR_RNDU);
    mpfr_mul_2si(radius, radius, 4 - (long)mpc_get_prec(z), MPFR_RNDU);
    mpfr_clears(w, zeta, d, a, (mpfr_ptr)0);
}

double complex fiv_modal_pole_d(const fiv_mode_t *md, int upper)
{
    mpc_t z;
    mpfr_t r;
    mpc_init2(z, 64);
    mpfr_init2(r, 64);
    fiv_modal_pole_mp(z, r, md, upper);
    double complex out = mpc_get_dc(z, MPC_RNDNN);
    mpc_clear(z);
    mpfr_clear(r);
    return out;
}

void fiv_uncoupled_poles(double complex *out, const fiv_model_t *m)
{
    for (size_t j = 0; j < m->table.n; j++) {
        out[2 * j] = fiv_modal_pole_d(&m->table.modes[j], 1);
        out[2 * j + 1] = fiv_modal_pole_d(&m->table.modes[j], 0);
    }
}
