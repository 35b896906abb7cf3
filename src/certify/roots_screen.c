/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rows' discs apart (roots_screen.h). */
#include "fiv/roots_screen.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/bounds.h"

/* Whether rows i and j share one disc (a cluster's rows do). */
static int same_disc(const fiv_root_t *a, const fiv_root_t *b)
{
    return mpc_cmp(a->z, b->z) == 0 && mpfr_equal_p(a->radius, b->radius);
}

int fiv_roots_screen_init(fiv_roots_screen_t *s, const fiv_roots_t *r)
{
    s->n = r->n;
    s->z = malloc(sizeof(double complex) * (size_t)(r->n > 0 ? r->n : 1));
    s->r = malloc(sizeof(double) * (size_t)(r->n > 0 ? r->n : 1));
    if (!s->z || !s->r) {
        fiv_roots_screen_clear(s);
        return FIV_ENOMEM;
    }
    for (long j = 0; j < r->n; j++) {
        s->z[j] = mpc_get_dc(r->r[j].z, MPC_RNDNN);
        s->r[j] = mpfr_get_d(r->r[j].radius, MPFR_RNDU);
    }
    return FIV_OK;
}

void fiv_roots_screen_clear(fiv_roots_screen_t *s)
{
    free(s->z), free(s->r);
    s->z = NULL, s->r = NULL;
}

int fiv_roots_disc_meets_other(const fiv_roots_t *r, const fiv_roots_screen_t *s, long self, const mpc_t c,
                               const mpfr_t R)
{
    if (!mpfr_number_p(R)) return 1;
    double complex cd = mpc_get_dc(c, MPC_RNDNN);
    double Rd = mpfr_get_d(R, MPFR_RNDU), cabs_c = cabs(cd);
    mpfr_t d, t;
    mpfr_inits2(64, d, t, (mpfr_ptr)0);
    int meets = 0;
    double l1_c = fabs(creal(cd)) + fabs(cimag(cd));
    for (long j = 0; j < r->n && !meets; j++) {
        /* screen in double: the centres' rounding and the subtraction cost at most 1e-15 of their moduli;
         * first by squares (no hypot: the printer screens every pair of n rows), |re| + |im| >= the
         * moduli in the slack, 1e-14 more covering the squares' roundings; then as it was */
        double dr = creal(cd) - creal(s->z[j]), di = cimag(cd) - cimag(s->z[j]), q = dr * dr + di * di;
        double far = (Rd + s->r[j]) * (1 + 1e-15) + 1e-15 * (l1_c + fabs(creal(s->z[j])) + fabs(cimag(s->z[j]))) + 1e-300;
        if (q > 1e-290 && q < 1e290 && far < 1e145 && q > far * far * (1 + 1e-14)) continue;
        double gap = cabs(cd - s->z[j]), scale = cabs_c + cabs(s->z[j]), rs = Rd + s->r[j];
        if (isfinite(gap) && isfinite(scale) && isfinite(rs) && gap - 1e-15 * scale - 1e-300 > rs * (1 + 1e-15))
            continue;
        const fiv_root_t *w = &r->r[j];
        if (j == self || same_disc(w, &r->r[self])) continue;
        if (!mpfr_number_p(w->radius)) {
            meets = 1;
            break;
        }
        fiv_dist_lower(d, c, w->z);
        mpfr_add(t, R, w->radius, MPFR_RNDU);
        meets = mpfr_cmp(d, t) <= 0;
    }
    mpfr_clears(d, t, (mpfr_ptr)0);
    return meets;
}
