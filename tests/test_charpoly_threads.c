/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The expansion's two passes side by side (charpoly.c: expand_both): on tests/data/dense128_digits40.csv
 * (128 modes, enough work for the thread rule to give the magnitude and the first value pass a thread
 * each) the characteristic polynomial p_E1 is the same, bit for bit, with one OpenMP thread and with
 * two, at the 53 bits the condition numbers ask for and at 200 bits, and so is what it reports of
 * itself (degree, working precision, the bound on its relative error). A race between the passes or a
 * scratch shared by them would change the coefficients (a first value pass run 60 bits short when
 * in threads, planted once, fails two of the checks). */
#include <mpfr.h>
#include <stdio.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "fiv/charpoly.h"
#include "fiv/model.h"
#include "testutil.h"

/* p_E1 at prec bits with `threads` OpenMP threads (restored after). */
static int expand_with(fiv_mpoly_t *p, fiv_charpoly_info_t *info, const fiv_model_t *m, mpfr_prec_t prec, int threads)
{
    fiv_err_t err;
#ifdef _OPENMP
    int before = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    int rc = fiv_charpoly_mp(p, m, FIV_FUNC_E1, prec, info, &err);
#ifdef _OPENMP
    omp_set_num_threads(before);
#endif
    return rc;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_charpoly_threads");
#ifndef _OPENMP
    fprintf(stderr, "test_charpoly_threads: skipped: built without OpenMP\n");
    return 77;
#else
    fiv_table_t tb;
    fiv_model_t m;
    int ok = !fiv_test_dense128_model(&tb, &m);
    FIV_CHECK(&t, ok, "the model reads");
    if (!ok) return fiv_test_end(&t);
    const mpfr_prec_t precs[] = {53, 200};
    for (int q = 0; q < 2; q++) {
        fiv_mpoly_t one, two;
        fiv_charpoly_info_t i1, i2;
        int rc1 = expand_with(&one, &i1, &m, precs[q], 1), rc2 = expand_with(&two, &i2, &m, precs[q], 2);
        FIV_CHECK(&t, !rc1 && !rc2, "%ld bits: both expansions succeed", (long)precs[q]);
        if (rc1 || rc2) continue;
        long differ = 0;
        for (long k = 0; k <= one.degree && k <= two.degree; k++)
            differ += !mpfr_equal_p(one.c[k], two.c[k]) && !(mpfr_zero_p(one.c[k]) && mpfr_zero_p(two.c[k]));
        FIV_CHECK(&t, one.degree == 513 && two.degree == one.degree && differ == 0,
                  "%ld bits: degree %ld and %ld, %ld coefficients differ between one thread and two", (long)precs[q],
                  one.degree, two.degree, differ);
        FIV_CHECK(&t, i1.work_prec == i2.work_prec && i1.max_relerr == i2.max_relerr && i1.zeroed == i2.zeroed,
                  "%ld bits: the same working precision (%ld, %ld) and error bound", (long)precs[q], (long)i1.work_prec,
                  (long)i2.work_prec);
        fiv_mpoly_clear(&one);
        fiv_mpoly_clear(&two);
    }
    fiv_model_clear(&m);
    fiv_table_clear(&tb);
    mpfr_free_cache();
    return fiv_test_end(&t);
#endif
}
