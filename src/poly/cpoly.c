/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/cpoly.h"

#include <limits.h>
#include <stdlib.h>

int fiv_cpoly_init(fiv_cpoly_t *p, long degree, mpfr_prec_t prec)
{
    p->prec = prec;
    p->is_real = 1;
    p->coef_relerr = 0;
    p->c = malloc(sizeof(mpc_t) * (size_t)(degree + 1));
    if (!p->c) {
        p->degree = -1;
        return FIV_ENOMEM;
    }
    p->degree = degree;
    for (long k = 0; k <= degree; k++) mpc_init2(p->c[k], prec), mpc_set_ui(p->c[k], 0, MPC_RNDNN);
    return FIV_OK;
}

void fiv_cpoly_clear(fiv_cpoly_t *p)
{
    for (long k = 0; k <= p->degree; k++) mpc_clear(p->c[k]);
    free(p->c);
    p->c = NULL;
    p->degree = -1;
}

int fiv_cpoly_from_mpoly(fiv_cpoly_t *out, const fiv_mpoly_t *p)
{
    if (fiv_cpoly_init(out, p->degree, p->prec)) return FIV_ENOMEM;
    for (long k = 0; k <= p->degree; k++) mpc_set_fr(out->c[k], p->c[k], MPC_RNDNN);
    out->is_real = 1;
    out->coef_relerr = 0;
    return FIV_OK;
}

long fiv_exponent_spread(const long *e, long n, long M)
{
    long hi = LONG_MIN, lo = LONG_MAX;
    for (long k = 0; k <= n; k++) {
        if (e[k] == LONG_MIN) continue;
        long v = e[k] + M * k;
        hi = v > hi ? v : hi;
        lo = v < lo ? v : lo;
    }
    return hi == LONG_MIN ? 0 : hi - lo;
}

long fiv_balance_exponent(const long *e, long n)
{
    long lo = -200000, hi = 200000; /* ternary search of a convex function over the integers */
    while (hi - lo > 2) {
        long m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (fiv_exponent_spread(e, n, m1) <= fiv_exponent_spread(e, n, m2)) hi = m2;
        else lo = m1;
    }
    long best = lo, best_s = LONG_MAX;
    for (long M = lo; M <= hi; M++) {
        long s = fiv_exponent_spread(e, n, M);
        if (s < best_s) best_s = s, best = M;
    }
    return best;
}
