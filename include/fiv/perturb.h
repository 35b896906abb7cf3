/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The perturbation harness (the paper's Fig. 17, done with certified roots): clouds of every root under
 *  - numerical noise: each coefficient of the exact p multiplied by (1 + delta), |delta| <= REL;
 *  - physical variation: a model parameter swept over a range (mu, kn, kt, epsN0, zeta, f.MODE as a factor);
 *  - table rounding: a11, a12, a22 and f of every mode moved within half a unit of its last printed digit.
 * Every perturbed polynomial is solved to certified accuracy (the cloud is the polynomial's, not the
 * solver's), starting from the nominal roots, so root i of a trial is the continuation of nominal root i.
 * Random numbers are drawn serially from the seed before the trials run in parallel: the clouds do not
 * depend on the number of threads. */
#ifndef FIV_PERTURB_H
#define FIV_PERTURB_H

#include <complex.h>
#include "fiv/model.h"
#include "fiv/params.h"
#include "fiv/roots.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif


typedef struct {
    double noise;        /* REL, default 2^-53 */
    long trials;         /* default 100 */
    int gaussian;        /* delta ~ N(0, REL) instead of uniform */
    unsigned long seed;
    fiv_vary_t vary[8];
    long nvary;          /* 0: no physical cloud */
    long samples;        /* per varied parameter, default 21 */
    int random_samples;  /* random in the range instead of a grid */
    int table_rounding;
    long table_samples;  /* default = trials */
    long digits;         /* digits each perturbed solve is certified to, default 20 */
    int threads;         /* threads for the trials (this call only); 0: OpenMP's default */
    /* Called after each perturbed solve (done of total), from one thread at a time; NULL: none. */
    void (*progress)(void *ctx, long done, long total);
    void *progress_ctx;
} fiv_perturb_opts_t;

/* The defaults given beside each field (noise 2^-53, 100 trials, 21 samples, seed 1); nothing varied. */
void fiv_perturb_opts_default(fiv_perturb_opts_t *o);
/* The paper's physical range when none is given: |mu| from 0.4 to 0.6 around 0.5, i.e. mu over +-20 % of
 * m's value (o->nvary 1). */
void fiv_perturb_vary_default(fiv_perturb_opts_t *o, const fiv_model_t *m);

enum { FIV_CLOUD_NUMERICAL = 0, FIV_CLOUD_PHYSICAL = 1, FIV_CLOUD_TABLE = 2, FIV_CLOUDS = 3 };

typedef struct {
    long n;                    /* roots */
    long digits;               /* digits every solve was certified to */
    double complex *nominal;   /* certified nominal roots (double rounding of them) */
    double *nominal_radius;    /* about the double centre: covers its rounding (rootset.h) */
    fiv_root_status_t *nominal_status; /* the engine's status of each nominal root */
    double *kappa;             /* coefficient condition numbers */
    double *kappa_modal;       /* the modal form's structured condition numbers (modal.h) */
    long members[FIV_CLOUDS];  /* trials in each cloud */
    double complex *cloud[FIV_CLOUDS]; /* members x n, row-major: cloud[k][t * n + i] */
    double *cloud_radius[FIV_CLOUDS];  /* members x n: the certified radius about each member's double */
    char *uncertified[FIV_CLOUDS];     /* members x n: the perturbed root's disc missed the digits */
    double *spread[FIV_CLOUDS];        /* largest |z - nominal| over the cloud, 1/s */
    int *ambiguous;            /* a trial root moved more than half-way to another nominal root */
    double *pred_numerical;    /* kappa REL |z| */
    double *pred_physical;     /* sum over varied parameters of |dz/dtheta| (hi - lo) / 2 */
    /* Correct digits of double-precision results against the certified root, nearest match: the
     * modal form's double Aberth (never expanded), and the double Aberth on the double-rounded expansion. */
    double *digits_modal_double;
    double *digits_monomial_double;
} fiv_perturb_t;

/* The clouds of fiv_perturb_t for m's function f: the nominal roots certified, then every noise trial,
 * parameter sample and table rounding solved to o->digits; clear frees r. */
int fiv_perturb_run(fiv_perturb_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_perturb_opts_t *o,
                    fiv_err_t *err);
void fiv_perturb_clear(fiv_perturb_t *r);

/* dz/dtheta of a root z of m's polynomial for f, theta the parameter name at its value theta0 in m: a
 * central difference of the modal form at 256 bits (an estimate, not a bound); NaN when it cannot be
 * computed (no such parameter, out of memory). */
double complex fiv_root_dz_dtheta(const fiv_model_t *m, fiv_func_t f, const char *name, double theta0,
                                  double complex z);
/* The same for the n roots z[0..n) into out[0..n), the three modal forms (theta0 - h, theta0 + h,
 * theta0) built once for all of them: each out[i] is the bits fiv_root_dz_dtheta gives for z[i].
 * FIV_OK; FIV_EINPUT (name not a parameter of m) or FIV_ENOMEM with err set and out undefined. */
int fiv_roots_dz_dtheta(double complex *out, const fiv_model_t *m, fiv_func_t f, const char *name, double theta0,
                        const double complex *z, long n, fiv_err_t *err);
/* What a root's two clouds say, numerical spread N (coefficient noise) against physical spread P
 * (parameter variation), the verdict of fiv perturb and of fiv sweep:
 *   resolved              N < FIV_PERTURB_RESOLVED P: the noise cloud is a small part of the physical one;
 *   marginal              N < P: the noise is visible against the physics;
 *   numerically-limited   N >= P, or no physical spread: double precision cannot tell numerics from physics;
 *   none                  no parameter was varied ("no-physical-cloud"). */
#define FIV_PERTURB_RESOLVED 0.1
typedef enum {
    FIV_VERDICT_NONE = 0,
    FIV_VERDICT_RESOLVED = 1,
    FIV_VERDICT_MARGINAL = 2,
    FIV_VERDICT_LIMITED = 3
} fiv_verdict_t;
/* The verdict of the spreads N and P (never FIV_VERDICT_NONE). */
fiv_verdict_t fiv_verdict_of(double numerical, double physical);
/* Root i's: FIV_VERDICT_NONE when r has no physical cloud. */
fiv_verdict_t fiv_perturb_verdict(const fiv_perturb_t *r, long i);
/* "no-physical-cloud", "resolved", "marginal", "numerically-limited". */
const char *fiv_verdict_name(fiv_verdict_t v);
/* Every member of cloud k (FIV_CLOUD_*) keeps root i's proven stability: each member's disc classified as
 * the nominal root's, which is not marginal (stability.h). */
int fiv_perturb_stability_kept(const fiv_perturb_t *r, int k, long i);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
