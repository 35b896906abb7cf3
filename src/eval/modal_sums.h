/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form, written once for every arithmetic (included by modal.c, modal_dd.c and modal_mp.c,
 * each after its arithmetic's macros):
 *   S_pq = sum_j a_pq^(j) / den_j,  den_j = s^2 + b_j s + w2_j,  (1/den_j)' = -den_j' / den_j^2,
 *   D  = S11 + mu S12 + 1/kn,              D'  = S11' + mu S12',
 *   E1 = D + s eps G,  G = (S11 + 1/kn)(S22 + 1/kt) - S12^2,
 *   E1' = D' + eps G + s eps G',  G' = S11'(S22 + 1/kt) + (S11 + 1/kn) S22' - 2 S12 S12',
 *   E2 = 1 + s eps (S22 + 1/kt),           E2' = eps (S22 + 1/kt) + s eps S22',
 * and the pole factor Pf = prod_j den_j^pole_j with Pf'/Pf = sum_j pole_j den_j' / den_j (doc/model.md;
 * p = F Pf). Modes with pole_j = 0 that are inert contribute nothing and are skipped.
 *
 * The including file defines MS_FN (the function's name), MS_PARAMS (its parameter struct), MS_T (the
 * complex type: a value or a ball), MS_PT (the pole factor's accumulator), and the operations, all on
 * pointers: MS_SET_0(z), MS_ADD(z, x, y), MS_SUB(z, x, y), MS_MUL(z, x, y), MS_ADD_R(z, x, r) and
 * MS_MUL_R(z, x, r) with a real parameter r, MS_MUL_2(z, x), MS_NEG(z, x), MS_INV(z, x) (an expression,
 * 0 when x has no inverse), MS_SET(z, x), MS_SET_1(z) (z = 1), MS_P_INIT(P), MS_P_MUL(P, den) and,
 * optionally (plain arithmetic), MS_MAG(m11, m12, m22, j, s, r) and MS_MAG_TOTAL(mag, m11, m12, m22, s)
 * to accumulate a rounding-error scale. tmp points at MS_TEMPS temporaries of type MS_T. Every
 * operation allows its output to alias an input. */

#define MS_TEMPS 13

static int MS_FN(const MS_PARAMS *p, const MS_T *s, MS_T *F, MS_T *dF, MS_T *L, MS_PT *P, MS_T *tmp, double *mag)
{
    MS_T *den = &tmp[0], *dden = &tmp[1], *r = &tmp[2], *r2 = &tmp[3], *t = &tmp[4], *u = &tmp[5];
    MS_T *S11 = &tmp[6], *S12 = &tmp[7], *S22 = &tmp[8], *d11 = &tmp[9], *d12 = &tmp[10], *d22 = &tmp[11];
    MS_T *L_sum = &tmp[12];
    double m11 = 0, m12 = 0, m22 = 0;
    (void)m11, (void)m12, (void)m22, (void)mag;
    MS_SET_0(S11);
    MS_SET_0(S12);
    MS_SET_0(S22);
    MS_SET_0(d11);
    MS_SET_0(d12);
    MS_SET_0(d22);
    MS_SET_0(L_sum);
    MS_P_INIT(P);
    int ok = 1;
    for (long j = 0; j < p->n && ok; j++) {
        if (p->inert[j] && p->pole[j] == 0) continue;
        MS_ADD_R(t, s, &p->b[j]);
        MS_MUL(den, t, s);
        MS_ADD_R(den, den, &p->w2[j]);          /* den = (s + b) s + w2 */
        MS_MUL_2(dden, s);
        MS_ADD_R(dden, dden, &p->b[j]);         /* den' = 2 s + b */
        if (!MS_INV(r, den)) {
            ok = 0;
            break;
        }
        for (int q = 0; q < p->pole[j]; q++) MS_P_MUL(P, den);
        MS_MUL(u, dden, r);                     /* den'/den */
        if (p->pole[j] == 1) MS_ADD(L_sum, L_sum, u);
        else if (p->pole[j] == 2) {
            MS_MUL_2(t, u);
            MS_ADD(L_sum, L_sum, t);            /* Pf'/Pf */
        }
        if (p->inert[j]) continue;
        MS_MUL(r2, u, r);
        MS_NEG(r2, r2);                         /* (1/den)' = -(den'/den) / den */
        MS_MUL_R(t, r, &p->a11[j]);
        MS_ADD(S11, S11, t);
        MS_MUL_R(t, r, &p->a12[j]);
        MS_ADD(S12, S12, t);
        MS_MUL_R(t, r, &p->a22[j]);
        MS_ADD(S22, S22, t);
        MS_MUL_R(t, r2, &p->a11[j]);
        MS_ADD(d11, d11, t);
        MS_MUL_R(t, r2, &p->a12[j]);
        MS_ADD(d12, d12, t);
        MS_MUL_R(t, r2, &p->a22[j]);
        MS_ADD(d22, d22, t);
#ifdef MS_MAG
        MS_MAG(m11, m12, m22, j, s, r);
#endif
    }
    if (!ok) return 0;
    /* u = D' (from d11, d12), then the function's value into F and derivative into dF */
    MS_MUL_R(u, d12, &p->mu);
    MS_ADD(u, u, d11);                          /* D' */
    if (p->f == FIV_FUNC_E2) {
        MS_ADD_R(t, S22, &p->inv_kt);
        MS_MUL_R(t, t, &p->eps);                /* eps (S22 + 1/kt) */
        MS_MUL(dF, d22, s);
        MS_MUL_R(dF, dF, &p->eps);
        MS_ADD(dF, dF, t);                      /* E2' */
        MS_MUL(F, t, s);
        MS_SET_1(t);
        MS_ADD(F, F, t);                        /* E2 */
    } else {
        MS_MUL_R(F, S12, &p->mu);
        MS_ADD(F, F, S11);
        MS_ADD_R(F, F, &p->inv_kn);             /* D */
        if (p->f == FIV_FUNC_E1) {
            MS_ADD_R(S11, S11, &p->inv_kn);     /* A = S11 + 1/kn */
            MS_ADD_R(S22, S22, &p->inv_kt);     /* B = S22 + 1/kt */
            MS_MUL(den, d11, S22);
            MS_MUL(t, S11, d22);
            MS_ADD(den, den, t);
            MS_MUL(t, S12, d12);
            MS_MUL_2(t, t);
            MS_SUB(den, den, t);                /* G' */
            MS_MUL(r, S11, S22);
            MS_MUL(t, S12, S12);
            MS_SUB(r, r, t);                    /* G */
            MS_MUL_R(r, r, &p->eps);            /* eps G */
            MS_MUL_R(den, den, &p->eps);        /* eps G' */
            MS_MUL(t, den, s);
            MS_ADD(u, u, t);
            MS_ADD(u, u, r);                    /* E1' = D' + eps G + s eps G' */
            MS_MUL(t, r, s);
            MS_ADD(F, F, t);                    /* E1 = D + s eps G */
        }
        MS_SET(dF, u);
    }
#ifdef MS_MAG
    MS_MAG_TOTAL(mag, m11, m12, m22, s);
#endif
    MS_SET(L, L_sum);
    return 1;
}
