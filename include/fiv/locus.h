/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Root loci: the certified roots of a model as one contact parameter sweeps a range (the paper's
 * section 3, Figs. 3-5), followed by continuation, and the limits the paper derives checked.
 *
 * Sweeps: kn, kt, epsN0 log-spaced over positive finite values; mu linear. Only finite values are
 * swept: the degree of p is constant for finite kn, kt and epsN0 > 0 (1/kn = 0 drops it by two), so root
 * i at one step is the continuation of root i at the step before. Each step starts the certified solver
 * from the previous step's roots; a step where some root would move more than a third of the way to
 * its nearest neighbour is split (geometric midpoints for log sweeps) until none does, so that
 * identities are kept where roots pass close to each other; inside the modal band (|s| up to 1.5 times
 * the highest pole) a step is also split while a root moves more than 1 % of that, for smooth loci.
 *
 * Limit checks (solved afresh at an extreme value, roots matched one-to-one to the limit points):
 *   kn -> 0    (kn = 1e-2): the uncoupled poles (twice each for E1 with epsN0 > 0, as p_E1 = E1 P Q);
 *              roots left over are reported (E1/E2 with kt = kn: one near the origin, s ~ -kt/epsN0).
 *   kn -> inf  (kn = 1e14): the roots of the model with 1/kn = 0 (and 1/kt = 0 when kt follows kn);
 *              the roots left over vanish; for D these two run off along the vertical line
 *              Re s = (sum of poles - sum of zeros)/(P - Z) (paper eq. 13 in the s-plane), checked.
 *   kt -> inf  (kt = 1e14): the roots of the model with 1/kt = 0.
 *   epsN0 -> 0   (epsN0 = 1e-8): the roots of p_D and the poles of Q (E1) or of P (E2); the one root left
 *              over runs off along the negative real axis, near s = -kt/epsN0.
 *   epsN0 -> inf (epsN0 = 1e12): E1: the zeros of s [(S11 + 1/kn)(S22 + 1/kt) - S12^2] P Q (the paper's
 *              s det(G + H), eq. 14), one of them the origin; E2: the zeros of s (S22 + 1/kt) P.
 * A limit point matches when |z - limit| <= tol max(|limit|, w_min) (tol 1e-6; w_min = the lowest mode's
 * 2 pi f, the scale for a limit at the origin). */
#ifndef FIV_LOCUS_H
#define FIV_LOCUS_H

#include <complex.h>
#include <stdio.h>
#include "fiv/model.h"
#include "fiv/params.h"
#include "fiv/rootset.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif


typedef struct {
    long digits;        /* certified digits of each root (default 16) */
    int tie_kt;         /* a kn sweep sets kt = kn at every value (default 1: kt defaults to kn, doc/model.md) */
    int max_splits;     /* times a step may be halved for continuation (default 10: 1024 substeps) */
    int checks;         /* run the limit checks (default 1) */
    double tol;         /* relative tolerance of the limit checks (default 1e-6) */
    /* Called after each value of the sweep is solved (done of total values); NULL (default): none. */
    void (*progress)(void *ctx, long done, long total);
    void *progress_ctx;
} fiv_locus_opts_t;

/* The defaults given beside each field of fiv_locus_opts_t. */
void fiv_locus_opts_default(fiv_locus_opts_t *o);

typedef struct {
    char what[200];     /* "kn -> 0: uncoupled poles" */
    double at;          /* parameter value of the solve */
    long roots;         /* roots of p there */
    long limits;        /* limit points */
    long matched;       /* limit points with their root within tol */
    double worst;       /* largest relative distance over the matched pairs (over all limit points) */
    double tol;
    long left;          /* roots with no limit point (vanishing, or near the origin) */
    double complex left_z[8]; /* the first of them */
    int has_asym;       /* the asymptote applies (D, kn -> inf) */
    double asym;        /* its Re s, 1/s */
    double asym_err;    /* largest |Re s - asym| over the left-over roots, 1/s */
    double asym_tol;    /* pass when asym_err <= asym_tol: 1e-3 max(|asym|, 1) */
    long uncertified;   /* roots of that solve (and of the limit points' solve) not certified */
    int pass;
} fiv_locus_check_t;

typedef struct {
    fiv_sweep_t sweep;
    fiv_func_t f;
    int tie_kt;
    long digits;                /* digits each root is certified to */
    long steps, n;              /* sweep values; roots per value */
    double *value;              /* [steps] */
    double complex *z;          /* [steps * n]: z[k * n + i], root i continued along the sweep */
    double *radius;             /* [steps * n], certified inclusion radius */
    fiv_root_status_t *status;  /* [steps * n] */
    long uncertified;           /* (value, root) pairs not certified */
    long solves;                /* certified solves, substeps included */
    long ambiguous;             /* steps still ambiguous after max_splits halvings */
    long ntrace;                /* every accepted solve, substeps included, in sweep order (for smooth charts) */
    double *trace_value;        /* [ntrace] */
    double complex *trace_z;    /* [ntrace * n] */
    long npoles;                /* 2 N */
    double complex *poles;      /* uncoupled poles */
    long nchecks;
    fiv_locus_check_t checks[2];
    double seconds;             /* wall time of the sweep and checks */
    /* An epsN0 sweep of E1: the certified roots of p_D at the same modes and contact (epsN0 -> 0), the
     * "simple coupled roots (from D)" the paper's Fig. 5 marks as crosses; otherwise nrigid = 0. */
    long nrigid;
    double complex *rigid;      /* [nrigid] */
} fiv_locus_t;

/* Runs the sweep on m (the swept parameter's value in m is ignored). A degree change along the sweep
 * (a cancelling leading coefficient at some mu) is FIV_ENUM naming the value. */
int fiv_locus_run(fiv_locus_t *l, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_t *sw,
                  const fiv_locus_opts_t *o, fiv_err_t *err);
void fiv_locus_clear(fiv_locus_t *l);
/* The checks for this sweep (0, 1 or 2 of them), as fiv_locus_run does when o->checks. */
int fiv_locus_checks(fiv_locus_check_t *out, long *count, const fiv_model_t *m, fiv_func_t f,
                     const fiv_sweep_t *sw, const fiv_locus_opts_t *o, fiv_err_t *err);
/* One line: "kn -> 0: uncoupled poles at kn = 0.01: 32 of 32 within 1e-06 (worst 2.1e-09): pass". */
void fiv_locus_check_describe(char *buf, size_t size, const fiv_locus_check_t *c);

/* Writers.
 * csv:    NAME,root,re,im,radius,status,freq_hz,growth,stability,freq_radius   (NAME the swept parameter;
 *         rows by value, then by frequency and growth, root the continued root's index; each disc as printed
 *         holds its root, fiv/decimal.h; stability read from it, stability.h). Returns FIV_OK, or FIV_ENOMEM
 *         with the output incomplete.
 * paths:  freq_hz,growth,NAME,root   a header line, then one block per root, blank line between (gnuplot
 *         draws each as a line); from the trace, so the substeps the continuation took smooth the curves
 * points: kind,freq_hz,growth        kind "pole" (uncoupled), "final" (roots at the sweep's last value) or
 *         "D" (the roots of p_D, epsN0 -> 0, of an epsN0 sweep of E1)
 * checks: check,at,roots,limits,matched,worst_rel,tol,left,asymptote,asymptote_err,pass
 * gnuplot: DIR/BASE_paths.csv, DIR/BASE_points.csv and DIR/BASE.csv (the csv writer's: its proven-unstable
 *          rows drawn as red filled points) into DIR/BASE.png and .svg (and DIR/BASE_zoom.png
 *          when the loci run far beyond the poles and end points), the loci in the
 *          (frequency, growth) plane, positive frequencies up to fmax_hz, the asymptote dashed; the crosses
 *          are the "D" points where there are any (the sweep's last roots then small squares), else the
 *          sweep's last roots. */
int fiv_locus_write_csv(FILE *out, const fiv_locus_t *l);
void fiv_locus_write_paths(FILE *out, const fiv_locus_t *l);
void fiv_locus_write_points(FILE *out, const fiv_locus_t *l);
void fiv_locus_write_checks(FILE *out, const fiv_locus_t *l);
void fiv_locus_write_gnuplot(FILE *out, const fiv_locus_t *l, double fmax_hz, const char *dir, const char *base,
                             const char *title);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
