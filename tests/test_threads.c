/* One large polynomial in threads (roots_double.c's Jacobi sweeps, roots_fp.c's evaluations and
 * radii from degree 256): the certified roots are the same to the last bit whatever the number of
 * threads, for the modal form and for the expanded coefficients. */
#include <stdlib.h>

#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/sources.h"
#include "testutil.h"

static int same_roots(const fiv_roots_t *a, const fiv_roots_t *b)
{
    if (a->n != b->n) return 0;
    for (long i = 0; i < a->n; i++)
        if (mpc_cmp(a->r[i].z, b->r[i].z) != 0 || !mpfr_equal_p(a->r[i].radius, b->r[i].radius) ||
            a->r[i].status != b->r[i].status || a->r[i].cluster_size != b->r[i].cluster_size)
            return 0;
    return 1;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_threads");
    fiv_model_t m;
    fiv_test_random_model(&t, &m, 130, 0, 0, 0); /* p_E1 of degree 521 */
    const fiv_eval_kind_t kinds[] = {FIV_EVAL_MODAL};
    for (int q = 0; q < 1; q++) {
        fiv_roots_t r1, r2;
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        fiv_err_t err;
        o.threads = 1;
        int rc1 = fiv_roots_of_model(&r1, &m, FIV_FUNC_E1, kinds[q], &o, NULL, &err);
        o.threads = 2;
        int rc2 = fiv_roots_of_model(&r2, &m, FIV_FUNC_E1, kinds[q], &o, NULL, &err);
        FIV_CHECK(&t, rc1 == 0 && rc2 == 0, "%s: solves", fiv_eval_kind_name(kinds[q]));
        if (rc1 || rc2) continue;
        FIV_CHECK(&t, r1.n == 521, "%s: degree %ld", fiv_eval_kind_name(kinds[q]), r1.n);
        FIV_CHECK(&t, same_roots(&r1, &r2), "%s: 1 and 2 threads give the same roots, radii and statuses",
                  fiv_eval_kind_name(kinds[q]));
        fiv_roots_clear(&r1);
        fiv_roots_clear(&r2);
    }
    fiv_model_clear(&m);
    /* expanded coefficients: s^520 + s + 1 (well conditioned, degree past the threads' threshold) */
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, 520, 64);
    for (long k = 0; k <= 520; k++) mpc_set_ui(p.c[k], k == 0 || k == 1 || k == 520, MPC_RNDNN);
    p.is_real = 1;
    p.coef_relerr = 0;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, &p, "s^520 + s + 1");
    fiv_roots_t r1, r2;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    fiv_err_t err;
    o.threads = 1;
    int rc1 = fiv_roots_of_source(&r1, &src, &o, &err);
    o.threads = 2;
    int rc2 = fiv_roots_of_source(&r2, &src, &o, &err);
    FIV_CHECK(&t, rc1 == 0 && rc2 == 0, "s^520 + s + 1: solves");
    if (!rc1 && !rc2) {
        FIV_CHECK(&t, same_roots(&r1, &r2), "s^520 + s + 1: 1 and 2 threads give the same roots");
        fiv_roots_clear(&r1);
        fiv_roots_clear(&r2);
    }
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
