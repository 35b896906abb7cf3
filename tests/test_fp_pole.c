/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floating-point tier next to a pole (roots_fp_pole.c), on tests/data/dense128_digits40.csv (the
 * bench's dense 128-mode table, variant digits40: fivbench --gen-dense 128 digits40): pin modes of rank
 * one but for their 40th digit (a12 = sqrt(a11 a22) to 40 significant digits) leave E1 a double pole at
 * each with a tiny residue, and a root within about 1e-40 of some of them, where the modal form's
 * double-double evaluation cannot invert den_j. That root's disc must not take every other root's isolation with it: the tier still
 * certifies most roots (before, an infinite disc joined all 513 into one component and none was
 * certified in floating point), and every disc it prints holds the root an MPFR-only solve finds to 24
 * digits (no root outside its disc). */
#include <stdio.h>
#include <stdlib.h>

#include "fiv/evaluator.h"
#include "fiv/model.h"
#include "fiv/solve.h"
#include "testutil.h"

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_fp_pole");
    fiv_table_t tb;
    fiv_model_t m;
    int ok = !fiv_test_dense128_model(&tb, &m);
    FIV_CHECK(&t, ok, "the model reads");
    if (!ok) return fiv_test_end(&t);
    fiv_roots_t r, ref;
    int rc = fiv_test_solve_with_reference(&r, &ref, &m, FIV_EVAL_MODAL);
    if (!rc && getenv("FIV_TEST_VERBOSE")) fprintf(stderr, "fp_certified %ld prec_max %ld\n", r.fp_certified, (long)r.prec_max);
    FIV_CHECK(&t, !rc, "solves (16 digits; the reference, MPFR only, 24 digits)");
    if (!rc) {
        long certified = fiv_test_count_ok(&r);
        FIV_CHECK(&t, r.n == 513 && certified == r.n, "degree 513, every root certified to 16 digits (%ld of %ld)",
                  certified, r.n);
        FIV_CHECK(&t, r.fp_certified > r.n / 2, "the floating-point tier certified most roots (%ld of %ld) beside the ones next "
                  "to a pole", r.fp_certified, r.n);
        /* each disc meets the disc of the reference root nearest its centre (the reference's are some
         * 1e-24 of |z|: the test asks the 16-digit disc to hold the root) */
        fiv_test_check_discs_clear(&t, &r, &ref);
    }
    fiv_model_clear(&m);
    fiv_table_clear(&tb);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
