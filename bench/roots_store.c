/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Roots as a solver gave them (bench_roots_t), and their text form on the pipe from a child run. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

void bench_roots_init(bench_roots_t *r, long n, mpfr_prec_t prec)
{
    r->n = n;
    size_t m = (size_t)(n > 0 ? n : 1);
    r->re = malloc(sizeof(mpfr_t) * m);
    r->im = malloc(sizeof(mpfr_t) * m);
    r->rad = malloc(sizeof(mpfr_t) * m);
    r->claimed = calloc(m, 1);
    r->cond = malloc(sizeof(double) * m);
    r->info[0] = 0;
    for (long i = 0; i < n; i++) {
        mpfr_init2(r->re[i], prec);
        mpfr_init2(r->im[i], prec);
        mpfr_init2(r->rad[i], 64);
        mpfr_set_zero(r->re[i], 1);
        mpfr_set_zero(r->im[i], 1);
        mpfr_set_inf(r->rad[i], 1);
        r->cond[i] = NAN;
    }
}

void bench_roots_clear(bench_roots_t *r)
{
    for (long i = 0; i < r->n; i++) {
        mpfr_clear(r->re[i]);
        mpfr_clear(r->im[i]);
        mpfr_clear(r->rad[i]);
    }
    free(r->re);
    free(r->im);
    free(r->rad);
    free(r->claimed);
    free(r->cond);
    memset(r, 0, sizeof *r);
}

/* "R n", then per root "re im rad claimed cond": decimals with the digits the binary values hold. */
void bench_roots_write(FILE *f, const bench_roots_t *r)
{
    if (r->info[0]) fprintf(f, "I %s\n", r->info);
    fprintf(f, "R %ld\n", r->n);
    for (long i = 0; i < r->n; i++) {
        int d = (int)ceil((double)mpfr_get_prec(r->re[i]) / BENCH_LOG2_10) + 2;
        mpfr_fprintf(f, "%.*Re %.*Re %.6Re %d %.6e\n", d, r->re[i], d, r->im[i], r->rad[i],
                     (int)r->claimed[i], r->cond[i]);
    }
}

/* Reads what bench_roots_write wrote, after its "R n" line (n given; an "I" line before it is the
 * caller's to keep). Returns 0 or -1. */
int bench_roots_read(bench_roots_t *r, FILE *f, long n)
{
    bench_roots_init(r, n, 64);
    char *line = NULL;
    size_t cap = 0;
    for (long i = 0; i < n; i++) {
        if (getline(&line, &cap, f) < 0) {
            free(line);
            return -1;
        }
        char *save = NULL, *tok[5];
        int k = 0;
        for (char *t = strtok_r(line, " \n", &save); t && k < 5; t = strtok_r(NULL, " \n", &save)) tok[k++] = t;
        if (k < 5) {
            free(line);
            return -1;
        }
        /* the text's digits give the precision to read it at */
        mpfr_prec_t prec = (mpfr_prec_t)(strlen(tok[0]) * BENCH_LOG2_10) + 16;
        mpfr_set_prec(r->re[i], prec);
        mpfr_set_prec(r->im[i], prec);
        mpfr_set_str(r->re[i], tok[0], 10, MPFR_RNDN);
        mpfr_set_str(r->im[i], tok[1], 10, MPFR_RNDN);
        mpfr_set_str(r->rad[i], tok[2], 10, MPFR_RNDU);
        r->claimed[i] = (char)atoi(tok[3]);
        r->cond[i] = strtod(tok[4], NULL);
    }
    free(line);
    return 0;
}
