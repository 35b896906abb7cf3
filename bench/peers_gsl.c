/* GSL's companion-matrix roots (gsl_poly_complex_solve: balanced Hessenberg QR), on the
 * polynomial's coefficients rounded to double after the preprocessing of scale.c (zero roots
 * deflated, s = 2^M t, coefficients divided by a power of two), as `fiv roots --method gsl` does.
 * GSL gives no error estimate: it claims nothing. Real coefficients only. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_version.h>
#include <limits.h>
#include <stdlib.h>

#include "bench.h"

const char *bench_gsl_version(void) { return GSL_VERSION; }

int bench_solve_gsl(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    (void)s;
    if (p->is_complex) {
        snprintf(msg, 256, "GSL solves real polynomials only");
        return 2;
    }
    long n = p->degree, low = bench_zero_roots(p), m = n - low;
    long M = bench_balance_exponent(p, low);
    mpfr_t t;
    mpfr_init2(t, 64);
    long top = LONG_MIN;
    for (long j = 0; j <= m; j++) {
        if (mpq_sgn(p->re[j + low]) == 0) continue;
        mpfr_set_q(t, p->re[j + low], MPFR_RNDN);
        long e = mpfr_get_exp(t) + M * j;
        top = e > top ? e : top;
    }
    double *a = malloc(sizeof(double) * (size_t)(m + 1)), *z = malloc(sizeof(double) * (size_t)(2 * m + 2));
    for (long j = 0; j <= m; j++) {
        mpfr_set_q(t, p->re[j + low], MPFR_RNDN);
        mpfr_mul_2si(t, t, M * j - top, MPFR_RNDN);
        a[j] = mpfr_get_d(t, MPFR_RNDN); /* underflows to 0 where the spread exceeds double's range */
    }
    int status = GSL_SUCCESS;
    if (m >= 1) {
        if (a[m] == 0) {
            snprintf(msg, 256, "leading coefficient underflows double after scaling");
            free(a), free(z), mpfr_clear(t);
            return 4;
        }
        gsl_error_handler_t *old = gsl_set_error_handler_off();
        gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc((size_t)(m + 1));
        status = gsl_poly_complex_solve(a, (size_t)(m + 1), w, z);
        gsl_poly_complex_workspace_free(w);
        gsl_set_error_handler(old);
    }
    if (status != GSL_SUCCESS) {
        snprintf(msg, 256, "gsl_poly_complex_solve: %s", gsl_strerror(status));
        free(a), free(z), mpfr_clear(t);
        return 4;
    }
    bench_roots_init(out, n, 53);
    for (long i = 0; i < m; i++) { /* s = 2^M t */
        mpfr_set_d(out->re[i], z[2 * i], MPFR_RNDN);
        mpfr_set_d(out->im[i], z[2 * i + 1], MPFR_RNDN);
        mpfr_mul_2si(out->re[i], out->re[i], M, MPFR_RNDN);
        mpfr_mul_2si(out->im[i], out->im[i], M, MPFR_RNDN);
    }
    for (long i = m; i < n; i++) mpfr_set_zero(out->rad[i], 1); /* exact zeros: 0 with radius 0 */
    free(a), free(z), mpfr_clear(t);
    return 0;
}
