/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stability from discs, and roots proven on the imaginary axis (stability.h). */
#include "fiv/stability.h"

#include "fiv/disc.h"
#include "fiv/roots_screen.h"

const char *fiv_stability_name(fiv_stability_t s)
{
    static const char *const names[] = {"stable", "marginal", "unstable"};
    return names[s];
}

fiv_stability_t fiv_stability_range(const mpfr_t growth_lo, const mpfr_t growth_hi, const mpfr_t radius)
{
    if (!mpfr_number_p(radius) || mpfr_nan_p(growth_lo) || mpfr_nan_p(growth_hi)) return FIV_MARGINAL;
    if (mpfr_cmp(growth_lo, radius) > 0) return FIV_UNSTABLE;
    mpfr_t neg; /* -radius, exact */
    mpfr_init2(neg, mpfr_get_prec(radius));
    mpfr_neg(neg, radius, MPFR_RNDN);
    fiv_stability_t s = mpfr_cmp(growth_hi, neg) < 0 ? FIV_STABLE : FIV_MARGINAL;
    mpfr_clear(neg);
    return s;
}

fiv_stability_t fiv_stability_mp(const mpfr_t growth, const mpfr_t radius)
{
    return fiv_stability_range(growth, growth, radius);
}

fiv_stability_t fiv_stability_d(double growth, double radius)
{
    mpfr_t g, r; /* exact copies: the one formula above decides */
    mpfr_inits2(53, g, r, (mpfr_ptr)0);
    mpfr_set_d(g, growth, MPFR_RNDN);
    mpfr_set_d(r, radius, MPFR_RNDN);
    fiv_stability_t s = fiv_stability_mp(g, r);
    mpfr_clears(g, r, (mpfr_ptr)0);
    return s;
}

int fiv_stability_same(fiv_stability_t a, fiv_stability_t b)
{
    if (a == FIV_MARGINAL || b == FIV_MARGINAL) return -1;
    return a == b;
}

void fiv_stability_count_d(const double *growth, const double *radius, long n, long *unstable, long *marginal,
                           long *stable)
{
    long c[3] = {0, 0, 0};
    for (long i = 0; i < n; i++) c[fiv_stability_d(growth[i], radius[i])]++;
    if (stable) *stable = c[FIV_STABLE];
    if (marginal) *marginal = c[FIV_MARGINAL];
    if (unstable) *unstable = c[FIV_UNSTABLE];
}

int fiv_qpoly_axis_symmetric(const fiv_qpoly_t *q)
{
    if (q->is_complex || q->degree < 1) return 0;
    int odd_zero = 1, even_zero = 1;
    for (long k = 0; k <= q->degree; k++) {
        if (mpq_sgn(q->re[k]) == 0) continue;
        if (k % 2) odd_zero = 0;
        else even_zero = 0;
    }
    return odd_zero || even_zero;
}

int fiv_model_axis_symmetric(const fiv_model_t *m, fiv_func_t f)
{
    for (size_t j = 0; j < m->table.n; j++)
        if (m->table.modes[j].zeta.d != 0) return 0; /* den_j = s^2 + w_j^2 only when zeta_j = 0 */
    return f == FIV_FUNC_D || m->c.epsN0.d == 0;
}

long fiv_roots_prove_on_axis(fiv_roots_t *r, char *on_axis, long goal_digits)
{
    long proven = 0;
    fiv_roots_screen_t scr; /* the discs as they stand: a proven row only grows, never moves away */
    if (fiv_roots_screen_init(&scr, r)) {
        if (on_axis)
            for (long i = 0; i < r->n; i++) on_axis[i] = 0;
        return 0; /* out of memory: nothing proven, nothing claimed */
    }
    mpc_t c;
    mpfr_t R, a;
    mpfr_inits2(64, R, a, (mpfr_ptr)0);
    for (long i = 0; i < r->n; i++) {
        fiv_root_t *w = &r->r[i];
        if (on_axis) on_axis[i] = 0;
        if (w->cluster_size != 1 || !mpfr_number_p(w->radius)) continue;
        mpfr_abs(a, mpc_realref(w->z), MPFR_RNDU);
        if (mpfr_cmp(a, w->radius) > 0) continue; /* the disc misses the axis */
        mpfr_add(R, w->radius, a, MPFR_RNDU);
        mpc_init2(c, mpfr_get_prec(mpc_imagref(w->z)));
        mpfr_set_zero(mpc_realref(c), 1);
        mpfr_set(mpc_imagref(c), mpc_imagref(w->z), MPFR_RNDN); /* exact: same precision */
        double digits = fiv_disc_digits(c, R);
        int keeps = w->status != FIV_ROOT_OK || digits >= (double)goal_digits;
        if (keeps && !fiv_roots_disc_meets_other(r, &scr, i, c, R)) {
            mpc_set_prec(w->z, mpfr_get_prec(mpc_imagref(c)));
            mpc_set(w->z, c, MPC_RNDNN); /* exact */
            mpfr_set(w->radius, R, MPFR_RNDU);
            w->digits = digits;
            if (on_axis) on_axis[i] = 1;
            proven++;
        }
        mpc_clear(c);
    }
    mpfr_clears(R, a, (mpfr_ptr)0);
    fiv_roots_screen_clear(&scr);
    return proven;
}
