/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Each mode's terms of the modal sums in double (modal.c, modal_sums.h) for a block of consecutive
 * modes at once, in vectors (modal_terms.c): at s,
 *   den_j = (s + b_j) s + w2_j,  q_j = |den_j|^2,  r_j = 1/den_j = (re den_j / q_j, -im den_j / q_j),
 *   u_j = den_j' r_j with den_j' = 2 s + b_j,  r2_j = -(u_j r_j) = (1/den_j)',
 * every operation the one modal.c's scalar arithmetic does, in the same order, rounded once (no
 * contraction: the build's -ffp-contract=off), so each lane's results are the scalar ones bit for bit
 * on every processor and at every vector width; the sums over modes stay in mode order in modal.c, so
 * the vector form changes no bit of F, F', Pf'/Pf or Fmag. q_j is kept: the caller decides as
 * modal.c's dc_inv does that den_j has no inverse when !(q_j > 0) or q_j is not finite. */
#ifndef FIV_MODAL_TERMS_H
#define FIV_MODAL_TERMS_H

#define FIV_MODAL_BLOCK 64 /* modes a block holds: a multiple of the 8 lanes */

typedef struct {
    long lo, hi; /* the modes lo <= j < hi, at index j - lo */
    double q[FIV_MODAL_BLOCK], rr[FIV_MODAL_BLOCK], ri[FIV_MODAL_BLOCK], ur[FIV_MODAL_BLOCK], ui[FIV_MODAL_BLOCK];
    double r2r[FIV_MODAL_BLOCK], r2i[FIV_MODAL_BLOCK];
} fiv_modal_terms_t;

/* The terms of modes lo <= j < hi (hi - lo <= FIV_MODAL_BLOCK) at s = sr + i si from b[j], w2[j]: in
 * vectors (an AVX-512 form taken at run time where the processor has it and the build can make it). */
void fiv_modal_terms_d(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                       double si);
/* The same one mode at a time in plain scalar code: the definition the vector form is tested against. */
void fiv_modal_terms_scalar(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                            double si);
/* The vector form at the build's own width only (no AVX-512), for the test that compares the two. */
void fiv_modal_terms_native(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                            double si);

#endif
