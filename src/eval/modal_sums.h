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
 * E1's G with one mode k split off (the one whose products a11 a22 |r_k|^2 + a12^2 |r_k|^2 are largest at
 * s, r_k = 1/den_k): with A', B', S12' the sums over the other modes,
 *   G  = G_k' + r_k X + r_k^2 det_k,  G_k' = A' B' - S12'^2,  X = a11 B' + a22 A' - 2 a12 S12',
 *   G' = G_k'' + r_k X' + r_k' (X + 2 r_k det_k),
 * det_k = a11 a22 - a12^2 from the mode's decimals (modal_params.h). Next to the pole of a pin mode of
 * rank one but for its last digits, A B - S12^2 formed from the whole sums cancels a11 a22 r_k^2 down to
 * det_k r_k^2, some 1e-40 of it: the rounding of a12 to the working precision, carried in every product,
 * then swamps G (double-double cannot reach 16 digits there). Split so, the cancellation is exact, in
 * det_k, and the rest is summed without mode k (never S - a r_k, which would bring it back). The mode is
 * chosen in the same pass: the sums hold every mode but the largest so far, whose terms are added when a
 * larger one displaces it, so each term is added once. D, E2 and D's part of E1 use the whole sums.
 *
 * The including file defines MS_FN (the function's name), MS_PARAMS (its parameter struct), MS_T (the
 * complex type: a value or a ball), MS_PT (the pole factor's accumulator), and the operations, all on
 * pointers: MS_SET_0(z), MS_ADD(z, x, y), MS_SUB(z, x, y), MS_MUL(z, x, y), MS_ADD_R(z, x, r) and
 * MS_MUL_R(z, x, r) with a real parameter r, MS_MUL_2(z, x), MS_NEG(z, x), MS_INV(z, x) (an expression,
 * 0 when x has no inverse), MS_SET(z, x), MS_SET_1(z) (z = 1), MS_P_INIT(P), MS_P_MUL(P, den), MS_ABS2(x)
 * (|x|^2 roughly, in double: it only chooses the mode split off) and, optionally (plain arithmetic),
 * MS_MAG(m11, m12, m22, j, s, r) and MS_MAG_TOTAL(mag, m11, m12, m22, s, k, rk) to accumulate a
 * rounding-error scale (k the mode split off or -1, rk its 1/den). tmp points at MS_TEMPS temporaries of type MS_T. Every
 * operation allows its output to alias an input. MS_FN_ATTR, optional, is put on the functions defined
 * (an inlining attribute). Optionally (plain double, without a pole factor) MS_BLOCK_DECL declares
 * what MS_BLOCK(j, r, u, r2) reads: MS_BLOCK sets r = 1/den_j, u = den_j'/den_j and r2 = (1/den_j)' as
 * the operations above would, or returns 0 where MS_INV would (modal_terms.h makes them a block of
 * modes at once, in vectors); the sums are still added in mode order. */

#define MS_TEMPS FIV_MODAL_TEMPS
#ifndef MS_FN_ATTR
#define MS_FN_ATTR
#endif

/* mode j's terms a_pq r and a_pq r' into the sums (and its rounding scale) */
#ifdef MS_MAG
#define MS_MODE_MAG(j, rr) MS_MAG(m11, m12, m22, (j), s, (rr))
#else
#define MS_MODE_MAG(j, rr) ((void)0)
#endif
#define MS_ADD_MODE(j, rr, rr2)                                                                          \
    do {                                                                                                \
        MS_MUL_R(t, (rr), &p->a11[j]);                                                                  \
        MS_ADD(S11, S11, t);                                                                            \
        MS_MUL_R(t, (rr), &p->a12[j]);                                                                  \
        MS_ADD(S12, S12, t);                                                                            \
        MS_MUL_R(t, (rr), &p->a22[j]);                                                                  \
        MS_ADD(S22, S22, t);                                                                            \
        MS_MUL_R(t, (rr2), &p->a11[j]);                                                                 \
        MS_ADD(d11, d11, t);                                                                            \
        MS_MUL_R(t, (rr2), &p->a12[j]);                                                                 \
        MS_ADD(d12, d12, t);                                                                            \
        MS_MUL_R(t, (rr2), &p->a22[j]);                                                                 \
        MS_ADD(d22, d22, t);                                                                            \
        MS_MODE_MAG(j, rr);                                                                             \
    } while (0)

#define MS_CAT_(a, b) a##b
#define MS_CAT(a, b) MS_CAT_(a, b)
#define MS_G_FN MS_CAT(MS_FN, _g)

/* E1's G and G' into tmp[17], tmp[18] from the sums without mode k (tmp[6..11]) and mode k's 1/den and
 * its derivative (tmp[13], tmp[14]; k < 0: no mode split off). Once per point, so kept out of line:
 * inlined, it made MS_FN too large for the compiler to inline the double-double operations of the loop
 * (1.7 times slower per mode). */
__attribute__((noinline)) MS_FN_ATTR static void MS_G_FN(const MS_PARAMS *p, long k, MS_T *tmp)
{
    MS_T *den = &tmp[0], *dden = &tmp[1], *r = &tmp[2], *r2 = &tmp[3], *t = &tmp[4];
    MS_T *S12 = &tmp[7], *d11 = &tmp[9], *d12 = &tmp[10], *d22 = &tmp[11];
    MS_T *S11 = &tmp[6], *S22 = &tmp[8], *rk = &tmp[13], *rk2 = &tmp[14], *X = &tmp[15], *dX = &tmp[16];
    MS_T *Gk = &tmp[17], *dGk = &tmp[18];
    MS_ADD_R(r, S11, &p->inv_kn);           /* A' = S11' + 1/kn */
    MS_ADD_R(r2, S22, &p->inv_kt);          /* B' = S22' + 1/kt */
    MS_MUL(Gk, r, r2);
    MS_MUL(t, S12, S12);
    MS_SUB(Gk, Gk, t);                      /* G_k' = A' B' - S12'^2 */
    MS_MUL(dGk, d11, r2);
    MS_MUL(t, r, d22);
    MS_ADD(dGk, dGk, t);
    MS_MUL(t, S12, d12);
    MS_MUL_2(t, t);
    MS_SUB(dGk, dGk, t);                    /* its derivative */
    if (k >= 0) {
        MS_MUL_R(X, r2, &p->a11[k]);
        MS_MUL_R(t, r, &p->a22[k]);
        MS_ADD(X, X, t);
        MS_MUL_R(t, S12, &p->a12[k]);
        MS_MUL_2(t, t);
        MS_SUB(X, X, t);                    /* X = a11 B' + a22 A' - 2 a12 S12' */
        MS_MUL_R(dX, d22, &p->a11[k]);
        MS_MUL_R(t, d11, &p->a22[k]);
        MS_ADD(dX, dX, t);
        MS_MUL_R(t, d12, &p->a12[k]);
        MS_MUL_2(t, t);
        MS_SUB(dX, dX, t);                  /* X' */
        MS_MUL_R(t, rk, &p->det[k]);        /* r_k det_k */
        MS_ADD(den, X, t);                  /* X + r_k det_k */
        MS_ADD(dden, den, t);               /* X + 2 r_k det_k */
        MS_MUL(den, den, rk);
        MS_ADD(Gk, Gk, den);                /* G */
        MS_MUL(dden, dden, rk2);
        MS_ADD(dGk, dGk, dden);
        MS_MUL(t, dX, rk);
        MS_ADD(dGk, dGk, t);                /* G' */
    }
}

MS_FN_ATTR static int MS_FN(const MS_PARAMS *p, const MS_T *s, MS_T *F, MS_T *dF, MS_T *L, MS_PT *P, MS_T *tmp, double *mag)
{
    MS_T *den = &tmp[0], *dden = &tmp[1], *r = &tmp[2], *r2 = &tmp[3], *t = &tmp[4], *u = &tmp[5];
    MS_T *S11 = &tmp[6], *S12 = &tmp[7], *S22 = &tmp[8], *d11 = &tmp[9], *d12 = &tmp[10], *d22 = &tmp[11];
    MS_T *L_sum = &tmp[12], *rk = &tmp[13], *rk2 = &tmp[14], *Gk = &tmp[17], *dGk = &tmp[18];
    double m11 = 0, m12 = 0, m22 = 0, best = 0;
    long k = -1; /* the mode split off: the largest split_w |r|^2 so far */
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
#ifdef MS_BLOCK
    MS_BLOCK_DECL;
    (void)dden;
#endif
    for (long j = 0; j < p->n && ok; j++) {
        if (p->inert[j] && p->pole[j] == 0) continue;
#ifdef MS_BLOCK
        if (!MS_BLOCK(j, r, u, r2)) {           /* r, den'/den and (1/den)' made ahead, a block of modes */
            ok = 0;
            break;
        }
#else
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
#endif
        if (p->pole[j] == 1) MS_ADD(L_sum, L_sum, u);
        else if (p->pole[j] == 2) {
            MS_MUL_2(t, u);
            MS_ADD(L_sum, L_sum, t);            /* Pf'/Pf */
        }
        if (p->inert[j]) continue;
#ifndef MS_BLOCK
        MS_MUL(r2, u, r);
        MS_NEG(r2, r2);                         /* (1/den)' = -(den'/den) / den */
#endif
        double wj = p->split_w[j] > 0 ? p->split_w[j] * MS_ABS2(r) : 0;
        if (wj > best) { /* j is split off instead of k, whose terms join the sums */
            if (k >= 0) MS_ADD_MODE(k, rk, rk2);
            k = j;
            best = wj;
            MS_SET(rk, r);
            MS_SET(rk2, r2);
        } else
            MS_ADD_MODE(j, r, r2);
    }
    if (!ok) return 0;
    if (p->f == FIV_FUNC_E1) MS_G_FN(p, k, tmp);
#ifdef MS_MAG
    MS_MAG_TOTAL(mag, m11, m12, m22, s, k, rk);
#endif
    if (k >= 0) MS_ADD_MODE(k, rk, rk2);        /* the whole sums, for D and E2 */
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
            MS_MUL_R(r, Gk, &p->eps);           /* eps G */
            MS_MUL_R(den, dGk, &p->eps);        /* eps G' */
            MS_MUL(t, den, s);
            MS_ADD(u, u, t);
            MS_ADD(u, u, r);                    /* E1' = D' + eps G + s eps G' */
            MS_MUL(t, r, s);
            MS_ADD(F, F, t);                    /* E1 = D + s eps G */
        }
        MS_SET(dF, u);
    }
    MS_SET(L, L_sum);
    return 1;
}
#undef MS_ADD_MODE
#undef MS_G_FN
#undef MS_FN_ATTR
#undef MS_CAT
#undef MS_CAT_
#undef MS_MODE_MAG
