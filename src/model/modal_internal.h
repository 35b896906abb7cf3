/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form's pieces shared inside the library: the arithmetic-independent shape of a model's
 * characteristic polynomial (which modes carry which pole order, which are inert, which factors are
 * known in closed form), the poles themselves, and the parameter and sum templates' instances
 * (modal_params.h and modal_sums.h are written once; each arithmetic includes them). */
#ifndef FIV_MODAL_INTERNAL_H
#define FIV_MODAL_INTERNAL_H

#include <complex.h>
#include <mpc.h>

#include "fiv/ball.h"
#include "ddball.h"
#include "fiv/modal.h"
#include "fiv/model.h"

/* p = F Pf with Pf = prod_j den_j^pole[j] once the known factors den_j^known[j] are divided out of
 * p = F P (P = prod den_j^mult[j], mult of modal.h): an inert mode (a11 = a12 = a22 = 0) has no term in
 * F, so its den_j^mult[j] is a factor of p; a rank-one mode in E1 (a11 a22 = a12^2 exactly) keeps only a
 * simple pole in F, so one den_j of its P^2 is a factor. */
typedef struct {
    long n;
    fiv_func_t f;
    int *mult;    /* order of den_j in P (modal.h) */
    int *pole;    /* order of den_j in Pf: mult - known */
    int *known;   /* order of the known factor den_j^known divided out */
    int *inert;
    long known_roots;   /* 2 sum known[j]: the roots of the known factors, with multiplicity */
    long degree;        /* degree of F Pf: the roots the engine iterates */
} fiv_modal_shape_t;

/* A mode that adds nothing to f's sums (modal_shape.c): the one place that says which. */
int fiv_modal_mode_inert(const fiv_mode_t *md, fiv_func_t f);
int fiv_modal_shape_init(fiv_modal_shape_t *sh, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err);
void fiv_modal_shape_clear(fiv_modal_shape_t *sh);

/* The pole of den_j = s^2 + 2 zeta w s + w^2 (w = 2 pi f) in the upper half-plane (upper = 1; the real
 * one nearer 0 when overdamped) or the lower (upper = 0), at z's precision, with a radius covering
 * every rounding; the one place that writes this formula. */
void fiv_modal_pole_mp(mpc_t z, mpfr_t radius, const fiv_mode_t *md, int upper);
/* The same rounded to double. */
double complex fiv_modal_pole_d(const fiv_mode_t *md, int upper);

/* ---- the parameters in each arithmetic (modal_params.h) ---- */

/* det = a11 a22 - a12^2 of a mode from its decimal text, as a real ball at det's precision: computed in
 * balls at least 640 bits wide and then rounded, so that a determinant that is a tiny fraction of
 * a11 a22 (a pin mode of rank one but for its 40th digit) is still known to det's own precision. */
void fiv_modal_det_ball(fiv_cball_t *det, const fiv_mode_t *md);

/* Plain double: the double values of the model's numbers (the public fiv_modal_d_t, modal.h). */
typedef fiv_modal_d_t fiv_modal_pd_t;

/* Double-double balls around the model's exact decimal numbers. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole, *inert;
    fiv_ddr_t *w2, *b, *a11, *a12, *a22, *det;
    double *split_w;
    fiv_ddr_t mu, inv_kn, inv_kt, eps;
} fiv_modal_pdd_t;

/* MPC balls at a precision, around the model's exact decimal numbers. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole, *inert;
    mpfr_prec_t prec;
    fiv_cball_t *w2, *b, *a11, *a12, *a22, *det;
    double *split_w;
    fiv_cball_t mu, inv_kn, inv_kt, eps;
} fiv_modal_pmp_t;

/* pole and inert are kept by reference (the caller's arrays outlive the parameters). Each returns
 * FIV_OK or FIV_ENOMEM (then nothing is left to clear). */
int fiv_modal_pd_init(fiv_modal_pd_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert);
void fiv_modal_pd_clear(fiv_modal_pd_t *p);
int fiv_modal_pdd_init(fiv_modal_pdd_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert);
void fiv_modal_pdd_clear(fiv_modal_pdd_t *p);
int fiv_modal_pmp_init(fiv_modal_pmp_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert,
                       mpfr_prec_t prec);
void fiv_modal_pmp_clear(fiv_modal_pmp_t *p);

/* ---- the sums in each arithmetic (modal_sums.h) ---- */

/* temporaries modal_sums.h needs (MS_TEMPS) */
#define FIV_MODAL_TEMPS 19

/* Plain double: F, F', Pf'/Pf, and Fmag, the sum of the magnitudes of F's terms with each 1/den_j
 * weighted by den_j's conditioning at s (the scale of F's rounding error: a stopping test, no bound).
 * Returns 0 when some den_j(s) = 0. */
typedef struct {
    double re, im;
} fiv_dc_t;
typedef struct {
    fiv_dc_t F, dF, L;
    double Fmag;
} fiv_modal_out_d_t;
int fiv_modal_sums_d(const fiv_modal_pd_t *p, fiv_dc_t s, fiv_modal_out_d_t *out);
/* The same with every term formed one mode at a time (no vectors): the same bits (test_modal_terms). */
int fiv_modal_sums_d_scalar(const fiv_modal_pd_t *p, fiv_dc_t s, fiv_modal_out_d_t *out);

/* Double-double balls: F, F', Pf'/Pf as balls, and Pf = Pm 2^Pe (Pm a ball). Returns 0 when some den_j
 * ball may hold 0 (s on or near a pole) or a value left the range the bounds hold in. */
typedef struct {
    fiv_ddb_t F, dF, L, Pm;
    long Pe;
} fiv_modal_out_dd_t;
int fiv_modal_sums_dd(const fiv_modal_pdd_t *p, const fiv_ddb_t *s, fiv_modal_out_dd_t *out);

/* MPC balls at the parameters' precision; w holds the temporaries (fiv_modal_work_mp_init). Returns 0
 * when some den_j ball holds 0. */
typedef struct {
    fiv_cball_t F, dF, L, P;
    fiv_cball_t t[FIV_MODAL_TEMPS];
} fiv_modal_work_mp_t;
void fiv_modal_work_mp_init(fiv_modal_work_mp_t *w, mpfr_prec_t prec);
void fiv_modal_work_mp_clear(fiv_modal_work_mp_t *w);
int fiv_modal_sums_mp(const fiv_modal_pmp_t *p, const fiv_cball_t *s, fiv_modal_work_mp_t *w);

#endif
