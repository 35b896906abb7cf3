/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial as text (bench.h), for handing it to the MPSolve helper process exactly. */
#include <stdlib.h>
#include <string.h>

#include "bench.h"

void bench_poly_write(FILE *f, const bench_poly_t *p)
{
    fprintf(f, "P %ld %d %s\n", p->degree, p->is_complex, p->name);
    for (long k = 0; k <= p->degree; k++) {
        mpq_out_str(f, 10, p->re[k]);
        if (p->im) {
            fputc(' ', f);
            mpq_out_str(f, 10, p->im[k]);
        }
        fputc('\n', f);
    }
}

int bench_poly_read(bench_poly_t *p, FILE *f)
{
    memset(p, 0, sizeof *p);
    int cx;
    if (fscanf(f, "P %ld %d %47s", &p->degree, &cx, p->name) != 3 || p->degree < 0) return -1;
    p->is_complex = cx;
    p->re = malloc(sizeof(mpq_t) * (size_t)(p->degree + 1));
    if (cx) p->im = malloc(sizeof(mpq_t) * (size_t)(p->degree + 1));
    for (long k = 0; k <= p->degree; k++) {
        mpq_init(p->re[k]);
        if (cx) mpq_init(p->im[k]);
    }
    for (long k = 0; k <= p->degree; k++) {
        if (mpq_inp_str(p->re[k], f, 10) == 0) return -1;
        if (cx && mpq_inp_str(p->im[k], f, 10) == 0) return -1;
        mpq_canonicalize(p->re[k]);
        if (cx) mpq_canonicalize(p->im[k]);
    }
    return 0;
}

void bench_poly_free(bench_poly_t *p)
{
    for (long k = 0; k <= p->degree; k++) {
        if (p->re) mpq_clear(p->re[k]);
        if (p->im) mpq_clear(p->im[k]);
    }
    free(p->re);
    free(p->im);
    p->re = p->im = NULL;
}
