/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The invariants of the fuzzed readers, shared by the libFuzzer targets (tests/fuzz/fuzz_target.c,
 * built by tests/fuzz/run.sh with clang) and the regression replay (tests/test_fuzz_regress.c,
 * built by CMake with any compiler).
 *
 * Each check runs one input through one reader and checks what the reader promises:
 *  - on success, the structure is sane (table: n > 0, frequencies > 0, every value finite, names
 *    and numbers consistent, no duplicate mode; polynomial: degree within bounds, every array entry
 *    readable, canonical rationals, leading coefficient nonzero, an exact coef round trip; roots:
 *    finite, at the requested precision; numbers: the text is the value; modes: a subset of
 *    the table in ascending frequency, exactly the names listed);
 *  - on failure, the status is FIV_EINPUT (or FIV_ENOMEM), nothing is left allocated, and the
 *    message is one non-empty line without control characters, starting with the file name
 *    (a name containing "fuzz") and a plausible line number where a file is read.
 * Each returns 0 when every invariant holds, else 1 with what broke in why (one line). */
#ifndef FIV_FUZZ_CHECKS_H
#define FIV_FUZZ_CHECKS_H

#include <stddef.h>
#include <stdint.h>

int fiv_fuzz_check_table(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_poly(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_res(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_num(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_modes(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_roots(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_vary(const uint8_t *data, size_t size, char *why, size_t why_size);
int fiv_fuzz_check_sweep(const uint8_t *data, size_t size, char *why, size_t why_size);
/* plain: the plain-data entry point's coefficients (fiv/plain.h): the input's lines as texts, and its bytes
 * as doubles, each polynomial exactly the values given or refused in one line. */
int fiv_fuzz_check_plain(const uint8_t *data, size_t size, char *why, size_t why_size);

/* The targets by name ("table", "poly", "res", "num", "modes", "roots", "vary", "sweep", "plain": the folder names under
 * tests/fuzz/corpus and tests/fuzz/regress); NULL for an unknown name. */
typedef int (*fiv_fuzz_check_fn)(const uint8_t *data, size_t size, char *why, size_t why_size);
fiv_fuzz_check_fn fiv_fuzz_check_by_name(const char *target);

#endif
