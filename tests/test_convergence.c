/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multiprecision stage converges quadratically on simple roots: from the floating-point tier's
 * 106 bits to d digits, each root takes about log2(d log2(10) / 106) Aberth corrections, not
 * (d log2(10) - 106) / 64 (what a correction rounded to 64 bits allows: each step then gains 64
 * bits at most). Counted as the corrections a solve to d digits applies beyond a solve to 16 digits
 * (the same double and double-double stages), per root, on polynomials with well-conditioned roots:
 * s^50 - 1 and s^12 + s - 3. Every root must also end ok, to the digits asked. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/solve.h" /* fiv_roots_of_model */
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"

static int solve(fiv_roots_t *res, const fiv_cpoly_t *p, long digits)
{
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, p, "convergence test");
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    fiv_err_t err;
    int rc = fiv_roots_of_source(res, &src, &o, &err);
    if (rc) fprintf(stderr, "solve: %s\n", err.msg);
    fiv_fixed_source_clear(&fs);
    return rc;
}

/* Corrections per root beyond the 16-digit solve, at `digits`; checks every row ok. */
static void check(fiv_test_t *t, const char *what, const fiv_cpoly_t *p, long digits, double max_per_root)
{
    fiv_roots_t base, res;
    if (solve(&base, p, 16) || solve(&res, p, digits)) {
        FIV_CHECK(t, 0, "%s: solve failed", what);
        return;
    }
    long ok = 0;
    for (long i = 0; i < res.n; i++) ok += res.r[i].status == FIV_ROOT_OK && res.r[i].digits >= (double)digits;
    double per_root = (double)(res.iterations - base.iterations) / (double)res.n;
    FIV_CHECK(t, ok == res.n, "%s at %ld digits: %ld of %ld ok", what, digits, ok, res.n);
    FIV_CHECK(t, per_root <= max_per_root,
              "%s at %ld digits: %.2f multiprecision corrections per root (at most %.1f: quadratic convergence)",
              what, digits, per_root, max_per_root);
    fiv_roots_clear(&base);
    fiv_roots_clear(&res);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_convergence");
    fiv_cpoly_t p;
    /* s^50 - 1 */
    fiv_cpoly_init(&p, 50, 64);
    for (long k = 0; k <= 50; k++) mpc_set_si(p.c[k], k == 0 ? -1 : k == 50 ? 1 : 0, MPC_RNDNN);
    p.is_real = 1;
    /* per root, a conjugate pair's corrections counted once for two roots: about 1 at 100 digits and
     * 2.4 at 1000 here; with corrections rounded to 64 bits, 2 and 24 */
    check(&t, "s^50 - 1", &p, 100, 1.5);
    check(&t, "s^50 - 1", &p, 1000, 4.0);
    fiv_cpoly_clear(&p);
    /* s^12 + s - 3: simple roots, none of them exact in binary */
    fiv_cpoly_init(&p, 12, 64);
    for (long k = 0; k <= 12; k++) mpc_set_si(p.c[k], k == 0 ? -3 : k == 1 || k == 12 ? 1 : 0, MPC_RNDNN);
    p.is_real = 1;
    check(&t, "s^12 + s - 3", &p, 100, 2.0);
    check(&t, "s^12 + s - 3", &p, 1000, 4.0);
    fiv_cpoly_clear(&p);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
