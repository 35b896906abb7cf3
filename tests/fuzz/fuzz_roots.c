/* libFuzzer target for the roots file of fiv certify: fiv_given_roots_parse on the bytes.
 * The invariants are in checks.c (shared with tests/test_fuzz_regress.c); build and run with
 * tests/fuzz/run.sh. A broken invariant aborts, which libFuzzer reports as a crash. */
#include <stdio.h>
#include <stdlib.h>

#include "checks.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char why[1024];
    if (fiv_fuzz_check_roots(data, size, why, sizeof why)) {
        fprintf(stderr, "fuzz_roots: invariant broken: %s\n", why);
        abort();
    }
    return 0;
}
