/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The libFuzzer entry point of every fuzz target: tests/fuzz/run.sh compiles this file once per target
 * with -DFIV_FUZZ_TARGET='"NAME"' (table, poly, res, num, modes, roots, vary, sweep). The invariants
 * are in checks.c (shared with tests/test_fuzz_regress.c); a broken one aborts, which libFuzzer
 * reports as a crash and saves the input. */
#include <stdio.h>
#include <stdlib.h>

#include "checks.h"

#ifndef FIV_FUZZ_TARGET
#error "compile with -DFIV_FUZZ_TARGET='\"NAME\"' (tests/fuzz/run.sh does)"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fiv_fuzz_check_fn check = fiv_fuzz_check_by_name(FIV_FUZZ_TARGET);
    char why[1024];
    if (!check) {
        fprintf(stderr, "fuzz: no target named %s\n", FIV_FUZZ_TARGET);
        abort();
    }
    if (check(data, size, why, sizeof why)) {
        fprintf(stderr, "fuzz_%s: invariant broken: %s\n", FIV_FUZZ_TARGET, why);
        abort();
    }
    return 0;
}
