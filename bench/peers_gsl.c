/* SPDX-License-Identifier: GPL-3.0-or-later */
/* GSL's companion-matrix roots through the library's bridge (fiv/gsl_roots.h: zero roots deflated,
 * s = 2^M t, coefficients divided by a power of two and rounded to double), as `fiv roots --method gsl`
 * does. GSL gives no error estimate: it claims nothing. Real coefficients only. */
#include <complex.h> /* before mpc.h */
#include <gsl/gsl_version.h>
#include <stdlib.h>

#include "bench.h"
#include "fiv/gsl_roots.h"

const char *bench_gsl_version(void) { return GSL_VERSION; }

int bench_solve_gsl(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    (void)s;
    if (p->is_complex) {
        snprintf(msg, 256, "GSL solves real polynomials only");
        return 2;
    }
    fiv_cpoly_t c; /* the rationals at 64 bits, rounded again to double after the exact scaling */
    fiv_cpoly_init(&c, p->degree, 64);
    for (long k = 0; k <= p->degree; k++) mpc_set_q(c.c[k], p->re[k], MPC_RNDNN);
    c.is_real = 1;
    fiv_gsl_roots_t g;
    fiv_err_t err;
    int rc = fiv_gsl_roots(&g, &c, &err);
    fiv_cpoly_clear(&c);
    if (rc) {
        snprintf(msg, 256, "%.250s", err.msg);
        return rc == FIV_EINPUT ? 2 : 4;
    }
    bench_roots_init(out, g.n, 53);
    for (long i = 0; i < g.n; i++) { /* the exact zeros come last, 0 with radius 0 */
        mpfr_set(out->re[i], mpc_realref(g.z[i]), MPFR_RNDN);
        mpfr_set(out->im[i], mpc_imagref(g.z[i]), MPFR_RNDN);
        if (i >= g.n - g.zero_roots) mpfr_set_zero(out->rad[i], 1);
    }
    fiv_gsl_roots_clear(&g);
    return 0;
}
