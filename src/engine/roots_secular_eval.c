/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The secular evaluator: p's Newton ratio in double from its secular form on n nodes b_j,
 *     p(x) = c_n prod_j (x - b_j) S(x),   S(x) = 1 + sum_j L_j / (x - b_j),
 *     L_j = p(b_j) / (c_n prod_{k != j} (b_j - b_k))        (Lagrange interpolation at the nodes).
 * The weights come from an accurate evaluation of p at each node (roots_secular.c); then S in double
 * determines a root near a good node to about 2^-53 of its distance from the node, however badly the
 * coefficients condition that root (Bini and Robol 2014). It is an evaluator for the engine's double
 * stage: the one Aberth iteration runs on it. */
#include <math.h>

#include "roots_state.h"

/* x - b_k for the nearest node k is taken apart from the sum: S has a pole there, and
 *     p / p' = (L_k + d R) / (R + d R' + (L_k + d R) T),   d = x - b_k,
 * with R = 1 + sum_{j != k} L_j / (x - b_j), R' its derivative and T = sum_{j != k} 1 / (x - b_j),
 * stays finite and free of cancellation as x reaches b_k. */
static int secular_newton_d(void *ctx, double complex x, double complex *ratio, int *at_noise)
{
    const fiv_secular_t *sc = ctx;
    long n = sc->n, k = 0;
    double best = INFINITY, xr = creal(x), xi = cimag(x);
    for (long j = 0; j < n; j++) {
        double dr = xr - creal(sc->b[j]), di = xi - cimag(sc->b[j]), a = dr * dr + di * di;
        if (a < best) best = a, k = j;
    }
    double Rr = 1, Ri = 0, Dr = 0, Di = 0, Tr = 0, Ti = 0, mag = 1;
    for (long j = 0; j < n; j++) {
        if (j == k) continue;
        double dr = xr - creal(sc->b[j]), di = xi - cimag(sc->b[j]), q = 1 / (dr * dr + di * di);
        double ir = dr * q, ii = -di * q; /* 1 / (x - b_j) */
        double lr = creal(sc->L[j]), li = cimag(sc->L[j]);
        double wr = lr * ir - li * ii, wi = lr * ii + li * ir; /* L_j / (x - b_j) */
        Rr += wr, Ri += wi;
        Dr -= wr * ir - wi * ii, Di -= wr * ii + wi * ir;
        Tr += ir, Ti += ii;
        mag += fabs(wr) + fabs(wi);
    }
    double complex d = x - sc->b[k], R = CMPLX(Rr, Ri);
    double complex num = sc->L[k] + d * R;
    double complex den = R + d * CMPLX(Dr, Di) + num * CMPLX(Tr, Ti);
    *ratio = num / den;
    /* S's rounding error, times (x - b_k): about n 2^-53 (|L_k| + |d| sum |terms|) */
    *at_noise = cabs(num) <= 4.0 * (double)(n + 2) * 0x1p-53 * (cabs(sc->L[k]) + cabs(d) * mag);
    return isfinite(creal(*ratio)) && isfinite(cimag(*ratio)) ? 0 : -1;
}

void fiv_eval_secular_init(fiv_eval_t *ev, fiv_secular_t *sc)
{
    *ev = (fiv_eval_t){0};
    ev->ctx = sc;
    ev->degree = sc->n;
    ev->newton_d = secular_newton_d;
    ev->what = "the secular form on the current approximations";
}
