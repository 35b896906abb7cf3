/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial of few nonzero terms evaluated by those terms alone (poly_sparse.c), for the evaluator
 * on coefficients (eval_poly.c): sum_j q_j z^(k_j) with the powers by repeated squaring, in
 * double-double with an exponent of its own (no range limit at any degree), and a rigorous bound on
 * the error. Horner spends a step on every coefficient, zeros included: x^2000 - 1 takes 2000 steps
 * there and about 22 products here. */
#ifndef FIV_POLY_SPARSE_H
#define FIV_POLY_SPARSE_H

#include <complex.h>

#include "fiv/eval.h"

typedef struct {
    long m;          /* nonzero terms */
    long n;          /* degree (the largest k) */
    long *k;         /* their powers, ascending */
    fiv_ddc_t *q;    /* q_j = q[j] 2^ex[j], the coefficients in double-double (each part exact) */
    long *ex;
    double relerr;   /* |exact - double-double coefficient| <= relerr |exact coefficient| */
} fiv_sparse_t;

/* The products a point costs by the terms (powers by squaring), against n + 1 Horner steps. */
long fiv_sparse_cost(const long *k, long m);
/* From the nonzero coefficients re + i im at powers k[0..m) ascending (the parts' high and low doubles
 * hi_re, lo_re, hi_im, lo_im scaled by 2^ex), degree n = k[m - 1]. FIV_OK or FIV_ENOMEM (sp is then
 * cleared). */
int fiv_sparse_init(fiv_sparse_t *sp, const long *k, long m, const double *hi_re, const double *lo_re,
                    const double *hi_im, const double *lo_im, const long *ex, double relerr);
void fiv_sparse_clear(fiv_sparse_t *sp);
/* p at the double-double point z with the bound of eval.h (fiv_eval_dd_t); 0, or -1 (z = 0 with no
 * constant term, a value beyond the exponent's range). */
int fiv_sparse_eval_dd(const fiv_sparse_t *sp, const fiv_ddc_t *z, fiv_eval_dd_t *out);
/* The Newton ratio p / p' from that evaluation (double-double values: steering only), and at_noise
 * when |p| is within double Horner's rounding level 4 (n + 2) 2^-53 sum |q_j| |z|^(k_j) (the double
 * stage's criterion, as if evaluated in double). 0 or -1. */
int fiv_sparse_newton(const fiv_sparse_t *sp, double complex z, double complex *ratio, int *at_noise);
/* sum_j |q_j| r^(k_j), an estimate. */
fiv_xd_t fiv_sparse_abs_eval(const fiv_sparse_t *sp, fiv_xd_t r);

#endif
