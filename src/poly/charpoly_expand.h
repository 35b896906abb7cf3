/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The expansion of the characteristic polynomial, written once for every arithmetic (included by
 * charpoly.c: MPFR at a working precision for the faithful coefficients, fiv_sx_t for the cheap
 * estimate). The including file defines its parameter struct CE_IN (the fields modal_params.h sets,
 * plus aD) with CE_PARAMS_INIT / CE_PARAMS_CLEAR (modal_params.h's functions for it), and over its
 * real type CE_R: CE_R_INIT(x, prec) / CE_R_CLEAR(x), CE_MUL(z, x, y), CE_ADD(z, x, y), CE_SUB(z, x, y),
 * CE_SQR(z, x), CE_MUL_SI(z, x, i), CE_SET_UI(z, u), CE_SET_ZERO(z), CE_ABS(z) (in place), CE_IS_ZERO(x);
 * its polynomial type CE_POLY with CE_PINIT(p, degree, prec), CE_PCLEAR(p), CE_PSET_DEGREE(p, n),
 * CE_PSET(dst, src), CE_PADDMUL(r, a, x, shift) (r += x s^shift a); and CE_NAME(x), the names of the
 * functions defined. Arguments are lvalues of CE_R (for MPFR, mpfr_t expressions). One instance a file. */

enum { W_D = 0, W_11 = 1, W_22 = 2, W_12 = 3 };
enum { NEED_D = 1 << W_D, NEED_11 = 1 << W_11, NEED_22 = 1 << W_22, NEED_12 = 1 << W_12 };

static int CE_NAME(in_init)(CE_IN *in, const fiv_model_t *m, mpfr_prec_t wp, int magnitude)
{
    in->prec = wp;
    in->aD = NULL;
    if (CE_PARAMS_INIT(in, m, FIV_FUNC_D, NULL, NULL)) return FIV_ENOMEM;
    long n = in->n;
    if (!(in->aD = malloc(sizeof(CE_R) * (size_t)(n > 0 ? n : 1)))) {
        CE_PARAMS_CLEAR(in);
        return FIV_ENOMEM;
    }
    if (magnitude) CE_ABS(in->mu);
    for (long j = 0; j < n; j++) {
        if (magnitude) {
            CE_ABS(in->a11[j]);
            CE_ABS(in->a12[j]);
            CE_ABS(in->a22[j]);
        }
        CE_R_INIT(in->aD[j], wp);
        CE_MUL(in->aD[j], in->mu, in->a12[j]);
        CE_ADD(in->aD[j], in->aD[j], in->a11[j]);
    }
    return FIV_OK;
}

static void CE_NAME(in_clear)(CE_IN *in)
{
    for (long j = 0; j < in->n; j++) CE_R_CLEAR(in->aD[j]);
    free(in->aD);
    CE_PARAMS_CLEAR(in);
}

/* p <- p * (s^2 + b s + w2), in place, degree grows by two. FIV_ENOMEM leaves p as it was. */
static int CE_NAME(mul_quadratic)(CE_POLY *p, const CE_R *w2, const CE_R *b, CE_R *t)
{
    long n = p->degree;
    if (CE_PSET_DEGREE(p, n + 2)) return FIV_ENOMEM;
    for (long k = n + 2; k >= 0; k--) {
        /* new c_k = c_{k-2} + b c_{k-1} + w2 c_k, with the old coefficients */
        if (k <= n) CE_MUL(p->c[k], p->c[k], *w2);
        else CE_SET_ZERO(p->c[k]);
        if (k - 1 >= 0 && k - 1 <= n) {
            CE_MUL(*t, p->c[k - 1], *b);
            CE_ADD(p->c[k], p->c[k], *t);
        }
        if (k - 2 >= 0 && k - 2 <= n) CE_ADD(p->c[k], p->c[k], p->c[k - 2]);
    }
    return FIV_OK;
}

/* Expansion state after the first k modes, with PQ = prod den_j^(1 + dbl_j) (dbl_j = 1 for a mode
 * whose double pole survives in E1, see fiv_charpoly_double_pole):
 *   W_x = S_x PQ for x in {D, 11, 22, 12} (S_D = S11 + mu S12),  H = G PQ for E1,
 *   G = (S11 + 1/kn)(S22 + 1/kt) - S12^2.
 * Adding mode k (den = s^2 + b s + w2, delta = a11 a22 - a12^2):
 *   X = a11 (W22 + PQ/kt) + a22 (W11 + PQ/kn) - 2 a12 W12            (old W, PQ)
 *   H <- (H den + X) den + delta PQ   if dbl,   H den + X   otherwise
 *   W_x <- (W_x den + a_x PQ) den     if dbl,   W_x den + a_x PQ otherwise
 *   PQ <- PQ den^(1 + dbl).
 * Every step that allocates leaves its polynomial as it was when it cannot, so the expansion goes on
 * safely and its failures are collected in `bad` (non-zero: out of memory). */
static int CE_NAME(add_mode)(CE_POLY *PQ, CE_POLY W[4], CE_POLY *H, const CE_IN *in, long j, int need_w,
                             int need_h, int dbl, int magnitude, CE_R *t, CE_R *x)
{
    const CE_R *a[4] = {&in->aD[j], &in->a11[j], &in->a22[j], &in->a12[j]};
    const CE_R *w2 = &in->w2[j], *b = &in->b[j];
    int bad = 0;
    if (need_h) {
        CE_POLY X;
        bad |= CE_PINIT(&X, 0, in->prec);
        bad |= CE_PADDMUL(&X, &W[W_22], in->a11[j], 0);
        CE_MUL(*x, in->a11[j], in->inv_kt);
        bad |= CE_PADDMUL(&X, PQ, *x, 0);
        bad |= CE_PADDMUL(&X, &W[W_11], in->a22[j], 0);
        CE_MUL(*x, in->a22[j], in->inv_kn);
        bad |= CE_PADDMUL(&X, PQ, *x, 0);
        CE_MUL_SI(*x, in->a12[j], magnitude ? 2 : -2);
        bad |= CE_PADDMUL(&X, &W[W_12], *x, 0);
        bad |= CE_NAME(mul_quadratic)(H, w2, b, t);
        CE_SET_UI(*x, 1);
        bad |= CE_PADDMUL(H, &X, *x, 0);
        if (dbl) {
            bad |= CE_NAME(mul_quadratic)(H, w2, b, t);
            /* delta = a11 a22 - a12^2 (magnitude: |a11 a22| + a12^2) */
            CE_MUL(*x, in->a11[j], in->a22[j]);
            CE_SQR(*t, in->a12[j]);
            if (magnitude) CE_ADD(*x, *x, *t);
            else CE_SUB(*x, *x, *t);
            bad |= CE_PADDMUL(H, PQ, *x, 0);
        }
        CE_PCLEAR(&X);
    }
    for (int q = 0; q < 4; q++) {
        if (!(need_w & (1 << q))) continue;
        bad |= CE_NAME(mul_quadratic)(&W[q], w2, b, t);
        bad |= CE_PADDMUL(&W[q], PQ, *a[q], 0);
        if (dbl) bad |= CE_NAME(mul_quadratic)(&W[q], w2, b, t);
    }
    bad |= CE_NAME(mul_quadratic)(PQ, w2, b, t);
    if (dbl) bad |= CE_NAME(mul_quadratic)(PQ, w2, b, t);
    return bad;
}

/* The expansion at working precision wp into out (initialised by the caller); magnitude != 0 gives
 * the term magnitudes instead. FIV_OK or FIV_ENOMEM. */
static int CE_NAME(expand)(CE_POLY *out, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t wp, int magnitude)
{
    CE_IN in;
    if (CE_NAME(in_init)(&in, m, wp, magnitude)) return FIV_ENOMEM;
    int has_eps = !CE_IS_ZERO(in.eps);
    int need_h = f == FIV_FUNC_E1 && has_eps;
    int need_w = f == FIV_FUNC_D ? NEED_D : f == FIV_FUNC_E2 ? (has_eps ? NEED_22 : 0)
               : need_h ? NEED_D | NEED_11 | NEED_22 | NEED_12 : NEED_D;
    CE_POLY PQ, W[4], H;
    CE_R t, x;
    CE_R_INIT(t, wp);
    CE_R_INIT(x, wp);
    int bad = CE_PINIT(&PQ, 0, wp) | CE_PINIT(&H, 0, wp);
    for (int q = 0; q < 4; q++) bad |= CE_PINIT(&W[q], 0, wp);
    if (!bad) {
        CE_SET_UI(PQ.c[0], 1);
        CE_MUL(H.c[0], in.inv_kn, in.inv_kt); /* G with no mode: 1/(kn kt) */
    }
    for (long j = 0; j < in.n && !bad; j++) {
        int dbl = need_h && (!m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j]));
        bad |= CE_NAME(add_mode)(&PQ, W, &H, &in, j, need_w, need_h, dbl, magnitude, &t, &x);
    }
    if (!bad && !(bad = CE_PSET_DEGREE(out, 0))) CE_SET_ZERO(out->c[0]);
    if (!bad && f == FIV_FUNC_E2) { /* E2 P = P + s eps (W22 + P/kt) */
        bad |= CE_PSET(out, &PQ);
        if (has_eps) {
            bad |= CE_PADDMUL(&W[W_22], &PQ, in.inv_kt, 0);
            bad |= CE_PADDMUL(out, &W[W_22], in.eps, 1);
        }
    } else if (!bad) { /* D P Q = W_D + PQ/kn, and for E1 + s eps H */
        bad |= CE_PSET(out, &W[W_D]);
        bad |= CE_PADDMUL(out, &PQ, in.inv_kn, 0);
        if (need_h) bad |= CE_PADDMUL(out, &H, in.eps, 1);
    }
    CE_R_CLEAR(t);
    CE_R_CLEAR(x);
    CE_PCLEAR(&PQ);
    for (int q = 0; q < 4; q++) CE_PCLEAR(&W[q]);
    CE_PCLEAR(&H);
    CE_NAME(in_clear)(&in);
    return bad ? FIV_ENOMEM : FIV_OK;
}
