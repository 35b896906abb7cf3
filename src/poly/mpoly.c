/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/mpoly.h"

#include <stdlib.h>

#include "fiv/error.h"

int fiv_mpoly_init(fiv_mpoly_t *p, long degree, mpfr_prec_t prec)
{
    p->prec = prec;
    p->c = malloc(sizeof(mpfr_t) * (size_t)(degree + 1));
    if (!p->c) {
        p->degree = -1;
        return FIV_ENOMEM;
    }
    p->degree = degree;
    for (long k = 0; k <= degree; k++) mpfr_init2(p->c[k], prec), mpfr_set_zero(p->c[k], 1);
    return FIV_OK;
}

void fiv_mpoly_clear(fiv_mpoly_t *p)
{
    for (long k = 0; k <= p->degree; k++) mpfr_clear(p->c[k]);
    free(p->c);
    p->c = NULL;
    p->degree = -1;
}

int fiv_mpoly_set_degree(fiv_mpoly_t *p, long degree)
{
    if (degree > p->degree) {
        mpfr_t *c = realloc(p->c, sizeof(mpfr_t) * (size_t)(degree + 1));
        if (!c) return FIV_ENOMEM; /* p as it was */
        p->c = c;
        for (long k = p->degree + 1; k <= degree; k++) mpfr_init2(p->c[k], p->prec), mpfr_set_zero(p->c[k], 1);
    } else {
        for (long k = degree + 1; k <= p->degree; k++) mpfr_clear(p->c[k]);
        /* the buffer keeps its size: shrinking needs no memory, so it cannot fail */
    }
    p->degree = degree;
    return FIV_OK;
}

int fiv_mpoly_set(fiv_mpoly_t *dst, const fiv_mpoly_t *src)
{
    if (fiv_mpoly_set_degree(dst, src->degree)) return FIV_ENOMEM;
    for (long k = 0; k <= src->degree; k++) mpfr_set(dst->c[k], src->c[k], MPFR_RNDN);
    return FIV_OK;
}

void fiv_mpoly_swap(fiv_mpoly_t *a, fiv_mpoly_t *b)
{
    fiv_mpoly_t t = *a;
    *a = *b;
    *b = t;
}

int fiv_mpoly_mul(fiv_mpoly_t *r, const fiv_mpoly_t *a, const fiv_mpoly_t *b)
{
    if (fiv_mpoly_set_degree(r, a->degree + b->degree)) return FIV_ENOMEM;
    mpfr_t t;
    mpfr_init2(t, r->prec);
    for (long k = 0; k <= r->degree; k++) mpfr_set_zero(r->c[k], 1);
    for (long i = 0; i <= a->degree; i++) {
        if (mpfr_zero_p(a->c[i])) continue;
        for (long j = 0; j <= b->degree; j++) {
            mpfr_mul(t, a->c[i], b->c[j], MPFR_RNDN);
            mpfr_add(r->c[i + j], r->c[i + j], t, MPFR_RNDN);
        }
    }
    mpfr_clear(t);
    return FIV_OK;
}

int fiv_mpoly_addmul_shift(fiv_mpoly_t *r, const fiv_mpoly_t *a, const mpfr_t x, long shift)
{
    if (r->degree < a->degree + shift && fiv_mpoly_set_degree(r, a->degree + shift)) return FIV_ENOMEM;
    mpfr_t t;
    mpfr_init2(t, r->prec);
    for (long k = 0; k <= a->degree; k++) {
        mpfr_mul(t, a->c[k], x, MPFR_RNDN);
        mpfr_add(r->c[k + shift], r->c[k + shift], t, MPFR_RNDN);
    }
    mpfr_clear(t);
    return FIV_OK;
}
