/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MPSolve's reading of a .pol (bench/pol_mpsolve.c, which fivbench and test_roots_peer share):
 *  - a file with surplus numbers starting a line (exp50.pol's shape, legacy and newer formats) is read as
 *    its first degree + 1 coefficients, *cut set, each coefficient the exact value MPSolve takes;
 *  - a file without surplus reads exactly as fiv_poly_read reads it, *cut 0;
 *  - a surplus starting inside a line ('6 1' pairs under Rational) and every other refusal are returned
 *    as fiv_poly_read returns them, the message unchanged: nothing is guessed;
 *  - fiv_poly_read itself still refuses the surplus (the option lives here, never in the library). */
#include <stdio.h>
#include <string.h>

#include "../bench/pol_mpsolve.h"
#include "fiv/qpoly.h"
#include "testutil.h"

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) fputs(text, f), fclose(f);
}

/* q's coefficient k is the integer v (real). */
static int coef_is(const fiv_qpoly_t *q, long k, long v)
{
    return k <= q->degree && mpq_cmp_si(q->re[k], v, 1) == 0 && (!q->is_complex || mpq_sgn(q->im[k]) == 0);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_pol_mpsolve");
    char dir[] = "/tmp/fiv_pol_mpsolve.XXXXXX", path[64];
    if (!mkdtemp(dir)) return fiv_test_skip(&t, "mkdtemp failed");
    snprintf(path, sizeof path, "%s/p.pol", dir);
    fiv_qpoly_t q;
    fiv_err_t err, plain;
    int cut;

    /* exp50's shape: legacy drq, degree 2, pairs a line, then the surplus from a line of its own */
    static const char *const surplus[] = {"drq\n0\n2\n6 1\n-5 1\n1 1\n7 1\n8 1\n",
                                          "Degree = 2;\nDense;\nReal;\nInteger;\n6\n-5\n1\n7\n8\n9\n"};
    for (int i = 0; i < 2; i++) {
        write_file(path, surplus[i]);
        FIV_CHECK(&t, fiv_poly_read(&q, path, &plain) == FIV_EINPUT && strstr(plain.msg, "more number"),
                  "file %d: fiv_poly_read refuses the surplus (%s)", i, plain.msg);
        int rc = bench_pol_read_as_mpsolve(&q, path, &err, &cut);
        FIV_CHECK(&t, rc == FIV_OK && cut == 1, "file %d: read as MPSolve reads it (rc %d, cut %d: %s)", i, rc, cut,
                  err.msg);
        if (rc) continue;
        FIV_CHECK(&t, q.degree == 2 && coef_is(&q, 0, 6) && coef_is(&q, 1, -5) && coef_is(&q, 2, 1),
                  "file %d: the first degree + 1 coefficients, 6 - 5 s + s^2 (degree %ld)", i, q.degree);
        fiv_qpoly_clear(&q);
    }

    /* no surplus: the library's reading, untouched */
    write_file(path, "Degree = 2;\nDense;\nReal;\nRational;\n6/1\n-5/1\n1/1\n");
    int rc = bench_pol_read_as_mpsolve(&q, path, &err, &cut);
    FIV_CHECK(&t, rc == FIV_OK && cut == 0 && q.degree == 2 && coef_is(&q, 0, 6) && coef_is(&q, 1, -5),
              "no surplus: read as fiv_poly_read reads it, cut 0 (rc %d, cut %d)", rc, cut);
    if (!rc) fiv_qpoly_clear(&q);

    /* surplus inside a line, and another refusal: fiv_poly_read's answer, word for word */
    static const char *const refused[] = {"Degree = 2;\nDense;\nRational;\nReal;\n6 1\n-5 1\n1 1\n",
                                          "Degree = 2;\nDegree = 3;\nDense;\nReal;\n1\n2\n3\n"};
    for (int i = 0; i < 2; i++) {
        write_file(path, refused[i]);
        int want = fiv_poly_read(&q, path, &plain);
        rc = bench_pol_read_as_mpsolve(&q, path, &err, &cut);
        FIV_CHECK(&t, want == FIV_EINPUT && rc == want && cut == 0 && !strcmp(err.msg, plain.msg),
                  "refusal %d kept: rc %d cut %d '%s' (fiv_poly_read: '%s')", i, rc, cut, err.msg, plain.msg);
        if (!rc) fiv_qpoly_clear(&q);
    }
    remove(path);
    remove(dir);
    return fiv_test_end(&t);
}
