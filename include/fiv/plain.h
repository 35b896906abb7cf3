/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plain-data entry points: the library's one-call solves for a binding (Python, ctypes, another
 * language) that cannot hold GMP, MPFR or MPC types. In: texts, doubles, longs; out: arrays of doubles,
 * ints and strings in structs the library allocates and frees. Nothing here computes anything of its
 * own: each call is the library call the program makes (fiv_solve_qpoly, fiv_solve_model,
 * fiv_certify_of_qpoly, fiv_certify_of_model, fiv_charpoly_mp, fiv_perturb_run, fiv_boundary_find), and the
 * decimals are
 * printed.h's, so that they are `fiv roots`' digit for digit.
 *
 * Every call returns FIV_OK or an error code of error.h (fiv_strerror names it) with one line in err;
 * on failure *out is NULL. A result is freed by its _free function (NULL is fine). */
#ifndef FIV_PLAIN_H
#define FIV_PLAIN_H

#include "fiv/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- coefficients ---- */

/* An exact polynomial (opaque): n coefficients, ascending powers unless descending (numpy's order,
 * highest power first). Vanishing leading coefficients are dropped; the zero polynomial, an empty list and
 * more than FIV_DEGREE_MAX + 1 (polyio.h) coefficients are FIV_EINPUT. */
typedef struct fiv_plain_poly fiv_plain_poly_t;

/* From texts: re[k] (and im[k] when im is not NULL) an exact decimal ("-1.25e-3", "7") or a fraction
 * "p/q" (integers), as a coefficient file's numbers are read (qpoly.h); NULL im[k] is 0. A text that is
 * not one is FIV_EINPUT naming the coefficient ("coefficient 3 (real part): ..."). */
int fiv_plain_poly_new(fiv_plain_poly_t **out, const char *const *re, const char *const *im, long n, int descending,
                       fiv_err_t *err);
/* From doubles, each at its exact binary value; im may be NULL. NaN and infinities are FIV_EINPUT. */
int fiv_plain_poly_new_d(fiv_plain_poly_t **out, const double *re, const double *im, long n, int descending,
                         fiv_err_t *err);
void fiv_plain_poly_free(fiv_plain_poly_t *p);
long fiv_plain_poly_degree(const fiv_plain_poly_t *p);

/* ---- roots ---- */

typedef struct {
    long digits;                /* significant digits each root is certified to (1 to 100000; default 16) */
    const char *method;         /* "auto" (default, NULL too), "aberth", "modal" (a model only), "double", "gsl" */
    int isolate;                /* stop once every disc is isolated (fiv roots --goal isolate) */
    const volatile int *cancel; /* NULL, or a flag that stops the solve (FIV_ECANCEL) once set: roots.h */
    const char *region;         /* NULL: every root; else only the roots whose disc meets this region, as
                                 * fiv roots --region R (region.h: "right", ..., "box:RE0,RE1,F0,F1"), or
                                 * "unstable" (fiv roots --unstable, which is "right"); a bad text is FIV_EINPUT */
} fiv_plain_opts_t;

/* Sets the defaults: 16 digits, method auto, no isolate goal, no cancel flag, no region. */
void fiv_plain_opts_default(fiv_plain_opts_t *o);

/* Every root (with a region, every root whose disc meets it), in the rows' order of `fiv roots` (by printed
 * frequency, then growth). Arrays of n. */
typedef struct {
    long n;
    long region_out;         /* roots left out as proven outside the region (0 without one) */
    double *re, *im;         /* the centre rounded to the nearest double */
    double *radius;          /* the disc about the double centre holds the root (its cluster): the certified
                              * radius plus the centre's rounding, rounded up; +inf when there is none */
    int *status;             /* fiv_root_status_t as printed: 0 ok, 1 cluster, 2 uncertified */
    double *digits;          /* certified significant digits of the printed disc (the CSV's digits) */
    long *cluster_size;      /* roots in its disc's connected component */
    int *stability;          /* fiv_stability_t of the printed disc: 0 stable, 1 marginal, 2 unstable */
    int *real;               /* 1 proven real, 0 proven not real (the printed disc misses the axis), -1 unknown */
    int *on_axis;            /* proven on the imaginary axis (stability.h) */
    double *cond;            /* coefficient condition number (NaN when unknown) */
    /* The CSV's texts: the printed centre, radius, frequency and its radius (each disc as printed holds
     * its root), the status, stability and count_by words. */
    char **re_text, **im_text, **radius_text, **freq_text, **freq_radius_text;
    const char **status_text, **stability_text, **count_by;
    const char *method;      /* the method used (auto resolved) */
    const char *why;         /* why auto chose it, or "as asked" */
    const char *what;        /* what was certified ("the exact model", ...) */
    long prec_max;           /* highest working precision, bits */
} fiv_plain_roots_t;

/* `fiv roots --poly`: every root of p, certified; *out is allocated (free with fiv_plain_roots_free, NULL
 * after a failure). FIV_OK, or an error code with err set (fiv_strerror). */
int fiv_plain_roots(fiv_plain_roots_t **out, const fiv_plain_poly_t *p, const fiv_plain_opts_t *o, fiv_err_t *err);
/* Frees a result of fiv_plain_roots or fiv_plain_model_roots (NULL is allowed). */
void fiv_plain_roots_free(fiv_plain_roots_t *r);

/* ---- certify ---- */

/* fiv certify's table: the given values in their order, then one row per missing root. Arrays of n_rows. */
typedef struct {
    long n_rows;
    long *given;             /* index of the given value; -1 for a missing root */
    int *status;             /* fiv_cert_status_t: 0 ok, 1 cluster, 2 wrong, 3 missing */
    const char **status_text;
    long *digits;            /* correct significant digits against the polynomial as given */
    long *digits_exact;      /* against the exact model (= digits for an exact polynomial) */
    int *isolated;           /* the disc about the given value holds exactly one root */
    double *radius;          /* that disc about the given value (as a double, exact), rounded up; may be inf */
    double *true_re, *true_im, *true_radius; /* the matched true root's disc, double centre, radius rounded up */
    const char **dominant;   /* "none", "solver", "representation" */
    long ok, cluster, wrong, missing, truth_uncertified;
    const char *given_what;  /* the polynomial as given */
} fiv_plain_cert_t;

/* The n values re[i] + i im[i] (im may be NULL; each at its exact binary value) judged against p's roots. */
int fiv_plain_certify(fiv_plain_cert_t **out, const fiv_plain_poly_t *p, const double *re, const double *im, long n,
                      const volatile int *cancel, fiv_err_t *err);
void fiv_plain_cert_free(fiv_plain_cert_t *c);

/* ---- a model ---- */

/* A modal table (opaque): Table 1 of the paper, or a CSV file as --model reads it (model.h). */
typedef struct fiv_plain_model fiv_plain_model_t;

/* Table 1 of the paper, compiled in; free with fiv_plain_model_free. FIV_OK or an error code. */
int fiv_plain_model_new_paper(fiv_plain_model_t **out, fiv_err_t *err);
/* A modal table read from the CSV file at path (refusals name file, line and problem in err). */
int fiv_plain_model_new_csv(fiv_plain_model_t **out, const char *path, fiv_err_t *err);
/* Frees a model (NULL is allowed). */
void fiv_plain_model_free(fiv_plain_model_t *m);
/* The number of modes in the table. */
long fiv_plain_model_modes(const fiv_plain_model_t *m);
/* Mode i's name ("pin2") and natural frequency (Hz); NULL and NaN out of range. */
const char *fiv_plain_model_mode_name(const fiv_plain_model_t *m, long i);
double fiv_plain_model_mode_freq(const fiv_plain_model_t *m, long i);

/* What the program's model options give: NULL texts take the defaults (model.h, params.h: mu 0.5, kn inf,
 * kt = kn, epsN0 0, zeta 0.005); the numbers are decimals read exactly, as on the command line. */
typedef struct {
    const char *function;    /* "D", "E1" (default), "E2" */
    const char *mu, *kn, *kt, *epsN0, *zeta;
    const char *modes;       /* "pin2,pin3,disc5"; NULL: all */
    double fmin, fmax;       /* modes kept in [fmin, fmax] Hz (default -inf, inf) */
    int reduced_poles;       /* p_E1 without the exact factors of rank-one modes */
} fiv_plain_model_args_t;

/* Sets every model option to NULL (the defaults), E1, all modes, the whole band. */
void fiv_plain_model_args_default(fiv_plain_model_args_t *a);

/* `fiv roots [model options]`. */
int fiv_plain_model_roots(fiv_plain_roots_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                          const fiv_plain_opts_t *o, fiv_err_t *err);
/* `fiv certify [model options]`: the values judged against the model's double-rounded polynomial and the
 * exact model. */
int fiv_plain_model_certify(fiv_plain_cert_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                            const double *re, const double *im, long n, const volatile int *cancel, fiv_err_t *err);

/* `fiv poly --prec BITS`: the coefficients, ascending, each faithful to prec bits, as decimal texts with
 * the digits that bits hold (as fiv poly writes them). */
typedef struct {
    long degree;
    long prec;
    char **coef;             /* degree + 1 texts */
} fiv_plain_coefs_t;

/* `fiv poly --prec prec`; *out freed with fiv_plain_coefs_free. FIV_OK or an error code. */
int fiv_plain_model_poly(fiv_plain_coefs_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                         long prec, fiv_err_t *err);
/* Frees a result of fiv_plain_model_poly (NULL is allowed). */
void fiv_plain_coefs_free(fiv_plain_coefs_t *c);

/* `fiv perturb`: each root's clouds and the verdict, rows by frequency then growth. */
typedef struct {
    double noise;            /* relative coefficient noise (default 2^-53) */
    long trials;             /* noise trials (default 100) */
    unsigned long seed;
    const char *const *vary; /* nvary (at most 8) texts "NAME=LO:HI" (params.h); none: mu over +-20 % */
    long nvary;
    int no_physical;         /* no physical cloud (and no default vary) */
    int gaussian;            /* the noise N(0, noise) instead of uniform */
    long samples;            /* per varied parameter (default 21) */
    int table_rounding;      /* a cloud of the table's rounding too */
    long digits;             /* each perturbed solve certified to (default 20) */
    int threads;             /* 0: OpenMP's default */
} fiv_plain_perturb_args_t;

/* Sets the defaults of fiv perturb (perturb.h's fiv_perturb_opts_default: the fields' comments above). */
void fiv_plain_perturb_args_default(fiv_plain_perturb_args_t *a);

typedef struct {
    long n;
    double *re, *im, *radius;    /* the nominal root's disc (radius about the double centre) */
    double *numerical_spread, *physical_spread, *table_spread; /* largest |z - nominal|, 1/s (NaN: no cloud) */
    double *kappa, *kappa_modal; /* coefficient and modal-form condition numbers */
    double *pred_numerical, *pred_physical;
    const char **verdict;        /* fiv_verdict_name */
    int *stable_certain;         /* every noise and physical member keeps the nominal root's proven stability */
    long trials[3];              /* members of the numerical, physical and table clouds */
} fiv_plain_perturb_t;

/* `fiv perturb [model options]`; *out freed with fiv_plain_perturb_free. FIV_OK or an error code. */
int fiv_plain_model_perturb(fiv_plain_perturb_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                            const fiv_plain_perturb_args_t *p, fiv_err_t *err);
/* Frees a result of fiv_plain_model_perturb (NULL is allowed). */
void fiv_plain_perturb_free(fiv_plain_perturb_t *r);

/* `fiv boundary`: every value of one parameter at which a root's certified stability changes, as brackets
 * (boundary.h). kt follows a varied kn unless the model options give kt, as on the command line. */
typedef struct {
    const char *vary;        /* "PARAM=LO:HI" (params.h), required */
    double tol;              /* relative bracket width (default 1e-6) */
    long digits;             /* digits each root is certified to (default 16) */
    long scan;               /* values of the initial scan (default 33) */
    int threads;             /* 0: OpenMP's default */
    int conjugates;          /* both members of each conjugate pair */
} fiv_plain_boundary_args_t;

/* Sets the boundary search's defaults (tol 1e-6, 16 digits, a scan of 33); vary stays NULL. */
void fiv_plain_boundary_args_default(fiv_plain_boundary_args_t *a);

typedef struct {
    long n;                                   /* crossings, sorted by lo, then frequency, then growth */
    double *lo, *hi;                          /* the bracket: the exact doubles solved at */
    double *freq_hz, *growth_lo, *growth_hi;  /* doubles (not certified decimals) */
    double *re_lo, *im_lo, *re_hi, *im_hi;    /* the root's certified disc centres at lo and hi */
    double *radius_lo, *radius_hi;            /* their radii, rounded up */
    const char **stability_lo, **stability_hi;
    int *narrowed;                            /* the bracket met the tolerance */
    double lo_used, hi_used;                  /* the ends after narrowing marginal discs */
    long marginal_lo, marginal_hi, on_axis, roots, solves, points, uncertified, unresolved, unnarrowed;
    char *csv;                                /* fiv boundary's CSV, as the program prints it */
} fiv_plain_boundary_t;

/* `fiv boundary [model options] --vary`; *out freed with fiv_plain_boundary_free. FIV_OK or an error code. */
int fiv_plain_model_boundary(fiv_plain_boundary_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                             const fiv_plain_boundary_args_t *b, fiv_err_t *err);
/* Frees a result of fiv_plain_model_boundary (NULL is allowed). */
void fiv_plain_boundary_free(fiv_plain_boundary_t *b);

#ifdef __cplusplus
}
#endif

#endif
