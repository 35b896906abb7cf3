/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sxpoly.h"

#include <stdlib.h>

#include "fiv/error.h"

int fiv_sxpoly_init(fiv_sxpoly_t *p, long degree)
{
    p->c = malloc(sizeof(fiv_sx_t) * (size_t)(degree + 1));
    if (!p->c) {
        p->degree = -1;
        p->alloc = 0;
        return FIV_ENOMEM;
    }
    p->degree = degree;
    p->alloc = degree + 1;
    for (long k = 0; k <= degree; k++) p->c[k] = fiv_sx_zero();
    return FIV_OK;
}

void fiv_sxpoly_clear(fiv_sxpoly_t *p)
{
    free(p->c);
    p->c = NULL;
    p->degree = -1;
    p->alloc = 0;
}

int fiv_sxpoly_set_degree(fiv_sxpoly_t *p, long degree)
{
    if (degree + 1 > p->alloc) {
        long want = 2 * p->alloc > degree + 1 ? 2 * p->alloc : degree + 1; /* grown by steps of two */
        fiv_sx_t *c = realloc(p->c, sizeof(fiv_sx_t) * (size_t)want);
        if (!c) return FIV_ENOMEM; /* p as it was */
        p->c = c;
        p->alloc = want;
    }
    for (long k = p->degree + 1; k <= degree; k++) p->c[k] = fiv_sx_zero();
    p->degree = degree;
    return FIV_OK;
}

int fiv_sxpoly_set(fiv_sxpoly_t *dst, const fiv_sxpoly_t *src)
{
    if (fiv_sxpoly_set_degree(dst, src->degree)) return FIV_ENOMEM;
    for (long k = 0; k <= src->degree; k++) dst->c[k] = src->c[k];
    return FIV_OK;
}

int fiv_sxpoly_addmul_shift(fiv_sxpoly_t *r, const fiv_sxpoly_t *a, fiv_sx_t x, long shift)
{
    if (r->degree < a->degree + shift && fiv_sxpoly_set_degree(r, a->degree + shift)) return FIV_ENOMEM;
    for (long k = 0; k <= a->degree; k++) r->c[k + shift] = fiv_sx_add(r->c[k + shift], fiv_sx_mul(a->c[k], x));
    return FIV_OK;
}
