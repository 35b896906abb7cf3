/* SPDX-License-Identifier: GPL-3.0-or-later */
/* GSL's companion-matrix roots behind fiv's exact preprocessing (gsl_roots.h). */
#include "fiv/gsl_roots.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>

static int solve_scaled(double *z, const double *a, long m, fiv_err_t *err)
{
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc((size_t)(m + 1));
    int status = w ? gsl_poly_complex_solve(a, (size_t)(m + 1), w, z) : GSL_ENOMEM;
    gsl_poly_complex_workspace_free(w);
    gsl_set_error_handler(old);
    if (status == GSL_ENOMEM) return fiv_err_set(err, FIV_ENOMEM, "GSL: out of memory (degree %ld)", m);
    if (status == GSL_EFAILED)
        return fiv_err_set(err, FIV_ENUM, "GSL's QR iteration did not converge on the scaled polynomial "
                                          "(degree %ld): no roots from GSL", m);
    if (status != GSL_SUCCESS)
        return fiv_err_set(err, FIV_ENUM, "GSL's gsl_poly_complex_solve failed: %s", gsl_strerror(status));
    for (long i = 0; i < 2 * m; i++)
        if (!isfinite(z[i]))
            return fiv_err_set(err, FIV_ENUM, "GSL returned roots that are not finite numbers (degree %ld)", m);
    return FIV_OK;
}

int fiv_gsl_roots(fiv_gsl_roots_t *out, const fiv_cpoly_t *p, fiv_err_t *err)
{
    if (!p->is_real) return fiv_err_set(err, FIV_EINPUT, "GSL solves real polynomials only");
    long n = p->degree, low = 0;
    while (low < n && mpfr_zero_p(mpc_realref(p->c[low]))) low++;
    long m = n - low;
    long *e = malloc(sizeof(long) * (size_t)(m + 1));
    double *a = malloc(sizeof(double) * (size_t)(m + 1)), *z = malloc(sizeof(double) * (size_t)(2 * m + 2));
    mpc_t *roots = malloc(sizeof(mpc_t) * (size_t)(n > 0 ? n : 1));
    int rc = e && a && z && roots ? FIV_OK : fiv_err_set(err, FIV_ENOMEM, "GSL: out of memory (degree %ld)", n);
    long M = 0, top = LONG_MIN, underflowed = 0;
    if (!rc) {
        for (long k = 0; k <= m; k++) {
            mpfr_srcptr c = mpc_realref(p->c[k + low]);
            e[k] = mpfr_zero_p(c) ? LONG_MIN : (long)mpfr_get_exp(c);
        }
        M = fiv_balance_exponent(e, m);
        for (long k = 0; k <= m; k++)
            if (e[k] != LONG_MIN && e[k] + M * k > top) top = e[k] + M * k;
        mpfr_t t;
        mpfr_init(t);
        for (long k = 0; k <= m; k++) { /* c_k 2^(M k - top): exact, then rounded to double */
            mpfr_set_prec(t, mpfr_get_prec(mpc_realref(p->c[k + low])));
            mpfr_mul_2si(t, mpc_realref(p->c[k + low]), M * k - top, MPFR_RNDN);
            a[k] = mpfr_get_d(t, MPFR_RNDN);
            underflowed += a[k] == 0 && e[k] != LONG_MIN;
        }
        mpfr_clear(t);
        if (m >= 1 && a[m] == 0)
            rc = fiv_err_set(err, FIV_ENUM, "GSL: the coefficients' exponents span %ld bits, beyond double's range "
                                            "even with s = 2^%ld t: the leading coefficient underflows", fiv_exponent_spread(e, m, M), M);
    }
    if (!rc && m >= 1) rc = solve_scaled(z, a, m, err);
    if (!rc) {
        out->n = n;
        out->zero_roots = low;
        out->scale_log2 = M;
        out->underflowed = underflowed;
        out->z = roots;
        for (long i = 0; i < n; i++) {
            mpc_init2(roots[i], 53);
            if (i < m) { /* s = 2^M t, exact */
                mpc_set_d_d(roots[i], z[2 * i], z[2 * i + 1], MPC_RNDNN);
                mpc_mul_2si(roots[i], roots[i], M, MPC_RNDNN);
            } else {
                mpc_set_ui(roots[i], 0, MPC_RNDNN);
            }
        }
    } else {
        free(roots);
    }
    free(e), free(a), free(z);
    return rc;
}

void fiv_gsl_roots_clear(fiv_gsl_roots_t *g)
{
    for (long i = 0; i < g->n; i++) mpc_clear(g->z[i]);
    free(g->z);
    g->z = NULL;
    g->n = 0;
}
