/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A dense table of a shape the engine was not tuned on (tests/data/unseen64_mixed.csv: fivbench --gen-dense
 * 64 digits40+near --band 10 40000 --pins 0.5 --zeta 0.0005 0.05 --seed 21): a wider band than the bench's
 * family, half the modes pins of rank one but for their 40th digit, every eighth mode 1 mHz from the one
 * below it, and a damping per mode over two decades. The double poles of the near-rank-one pins, the
 * near-coincident pairs and the damping spread together must still certify in the floating-point tier:
 * every root ok at 16 digits with the solve never above 106 bits (before the modal form split off the
 * near-rank-one pin at its pole, such tables went to 320 bits), and every disc holding the root an
 * MPFR-only solve of the expanded polynomial finds to 24 digits (no root outside its disc). */
#include <stdio.h>
#include <stdlib.h>

#include "fiv/evaluator.h"
#include "fiv/model.h"
#include "fiv/solve.h"
#include "testutil.h"

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_unseen_dense");
    fiv_table_t tb;
    fiv_model_t m;
    int ok = !fiv_test_dense_model(&tb, &m, FIV_SOURCE_DIR "/tests/data/unseen64_mixed.csv");
    FIV_CHECK(&t, ok, "the model reads");
    if (!ok) return fiv_test_end(&t);
    fiv_roots_t r, ref;
    int rc = fiv_test_solve_with_reference(&r, &ref, &m, FIV_EVAL_EXPANDED);
    FIV_CHECK(&t, !rc, "solves (16 digits; the reference, MPFR only on the expansion, 24 digits)");
    if (!rc) {
        long certified = fiv_test_count_ok(&r);
        FIV_CHECK(&t, r.n == 257 && certified == r.n && r.fp_certified == r.n && (long)r.prec_max <= 106,
                  "degree 257, every root ok at 16 digits (%ld of %ld), by the floating-point tier (%ld; the solve up "
                  "to %ld bits)", certified, r.n, r.fp_certified, (long)r.prec_max);
        fiv_test_check_discs_clear(&t, &r, &ref);
    }
    fiv_model_clear(&m);
    fiv_table_clear(&tb);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
