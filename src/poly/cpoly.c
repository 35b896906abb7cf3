/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/cpoly.h"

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
