/* libFuzzer target for the modal CSV: fiv_table_parse on the bytes, named "fuzz.csv".
 * The invariants are in checks.c (shared with tests/test_fuzz_regress.c); build and run with
 * tests/fuzz/run.sh. A broken invariant aborts, which libFuzzer reports as a crash. */
#include <stdio.h>
#include <stdlib.h>

#include "checks.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char why[1024];
    if (fiv_fuzz_check_table(data, size, why, sizeof why)) {
        fprintf(stderr, "fuzz_table: invariant broken: %s\n", why);
        abort();
    }
    return 0;
}
