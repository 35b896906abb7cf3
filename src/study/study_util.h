/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small pieces shared by the parts of fiv study: the study's settings, models by name, certified roots
 * to CSV, charts embedded in the report with their captions, and the claims table. */
#ifndef FIV_CLI_STUDY_UTIL_H
#define FIV_CLI_STUDY_UTIL_H

#include <complex.h>
#include <stdio.h>
#include "fiv/constants.h"
#include "fiv/model.h"
#include "fiv/roots.h"
#include "fiv/rootset.h"
#include "fiv/study_cloud.h"
#include "fiv/verdict.h"
#include "fiv/double_pipeline.h"
#include "fiv/perturb.h"
#include "cli_outdir.h"
#include "plot.h"

#define STUDY_CLAIMS_MAX 120

/* How a claim of the paper fares, computed from certified numbers by verdict.h's rules. */
typedef fiv_claim_t study_verdict_t;
#define STUDY_REPRODUCED FIV_CLAIM_REPRODUCED
#define STUDY_PARTLY FIV_CLAIM_PARTLY
#define STUDY_NOT FIV_CLAIM_NOT
#define STUDY_NA FIV_CLAIM_NA

typedef struct {
    char text[1400];
    study_verdict_t v;
} study_claim_t;

/* Where the stability of a model's roots changes with uniform zeta over [0, 0.02] (the boundary call):
 * crossing k brackets [lo[k], hi[k]], its root z[k] at lo. ok 0 when it was not computed. */
#define STUDY_ZETA_MAX 0.02 /* the damping range every conditional conclusion is stated over */
#define STUDY_ZETA_TOL 1e-4 /* the brackets' relative width; the end zeta = 0 is narrowed to about 2e-6 */
typedef struct {
    int ok;
    long n;
    double *lo, *hi;
    double complex *z;
    int *unstable_below;       /* the root is unstable at lo (below the crossing), stable at hi */
    double lo_used, hi_used;   /* the range actually judged (an end where a disc meets the axis narrowed) */
    double seconds;
} study_crossings_t;
void study_crossings_clear(study_crossings_t *c);

/* The lines of "The answer", the report's first screen, in this order. */
enum {
    STUDY_ANSWER_UNSTABLE_D = 0, /* p_D: which roots are unstable, under what damping */
    STUDY_ANSWER_UNSTABLE_E1,    /* p_E1 with the finite contact */
    STUDY_ANSWER_UNSTABLE_E1R,   /* p_E1 rigid, epsN0 (Figs. 12, 21) */
    STUDY_ANSWER_3K,             /* the 3 kHz anticlockwise instability (clouds) */
    STUDY_ANSWER_115,            /* the 11.5 kHz instability of Fig. 21b */
    STUDY_ANSWER_PREDICTIONS,    /* the paper's predictions: the claims' counts */
    STUDY_ANSWER_LOCAL,          /* which local-model claims fail */
    STUDY_ANSWER_DOUBLE,         /* where double precision misleads (the central question) */
    STUDY_ANSWER_PIPELINE,       /* the rebuilt double pipeline */
    STUDY_ANSWERS
};

typedef struct {
    cli_outdir_t *out;     /* output folder, being built */
    FILE *report;          /* report.md being written */
    fiv_table_t table;     /* the global model's modes (Table 1, or --model after --modes, --fmin, --fmax) */
    int paper_table;       /* the table is Table 1 as printed: the paper's mode-by-mode checks apply */
    const char *source;    /* the table's file name, for the report */
    char zeta[FIV_NUM_TEXT_MAX]; /* uniform damping, as text */
    double mu;             /* nominal |mu| (0.5); clouds over mu (1 +- 0.2) */
    char kn[FIV_NUM_TEXT_MAX], eps[FIV_NUM_TEXT_MAX]; /* the finite contact of the paper's section 4.2-5: kn = kt (2e6), epsN0 (10) */
    int reduced_poles;
    long samples;          /* values per axis of each parameter cloud */
    int charts;            /* gnuplot available */
    long nfig;             /* charts written */
    long nclaims;
    study_claim_t claims[STUDY_CLAIMS_MAX];
    struct study_cache *cache; /* global models' clouds, computed once (study_clouds.c) */
    struct study_zeta_cache *zeta_cache; /* models' zeta crossings, computed once (study_zeta.c) */
    char damping_115[300];     /* what the exact Fig. 21b model says near 11.5 kHz over zeta (section 5b) */
    char answer[STUDY_ANSWERS][800]; /* "The answer"'s lines, by slot (empty: none), each linking its section */
} study_t;

/* The study itself, from a built table (cmd_study.c parses the options into s). */
int study_run(study_t *s, fiv_err_t *err);

void study_progress(const char *what);
/* Sets the line of "The answer" in slot (printf-style). */
void study_answer(study_t *s, int slot, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The crossings of uniform zeta over [0, 0.02] of the model (f, mu, kn = kt, epsN0 as study_model
 * takes them) from the boundary call (study_zeta.c); c->ok 0 when they could not be computed. */
void study_zeta_crossings(study_t *s, study_crossings_t *c, fiv_func_t f, double mu, const char *kn, const char *eps);
/* The same for a built model (its zeta ignored). */
void study_zeta_crossings_of(study_crossings_t *c, const fiv_model_t *m, fiv_func_t f);
/* The crossings of the model of `modes` (NULL: all) as study_model builds it, computed once a study
 * (study_zeta_cache_clear frees them); NULL when they could not be computed. */
const study_crossings_t *study_zeta_cached(study_t *s, const char *modes, fiv_func_t f, double mu, const char *kn,
                                           const char *eps);
void study_zeta_cache_clear(study_t *s);
/* Narrows [*a, *b] to the zeta around z0 over which no root of c changes its stability: the nearest
 * crossings' bracket ends (the hi below z0, the lo above), else the ends judged. 0, or -1 when c is not
 * known or a bracket holds z0. */
int study_zeta_holds(const study_crossings_t *c, double z0, double *a, double *b);
/* "holds for zeta in [a, b]" over every model of c[0..nc) (a rounded up, b down, 4 digits, so the
 * interval printed lies inside), or "at zeta = Z0 only" when some stability changes at z0 or is unknown. */
void study_zeta_holds_text(char *buf, size_t size, const study_crossings_t *const *c, int nc, double z0);
/* The crossing whose root's frequency is nearest f_hz, -1 when none. */
long study_crossing_near(const study_crossings_t *c, double f_hz);
double study_now(void);

/* A model of the table's modes `modes` (NULL: all) below fmax with friction mu and kn = kt, epsN0 as
 * text ("inf" for rigid), the study's damping. */
int study_model(fiv_model_t *m, const study_t *s, const char *modes, double fmax, double mu, const char *kn,
                const char *epsN0, fiv_err_t *err);
/* 1 when the table has every mode named in the comma-separated list. */
int study_has_modes(const study_t *s, const char *list);
/* Certified roots (16 digits; those on the imaginary axis proven there when the model is symmetric)
 * as double discs, sorted by frequency; returns the count or -1 (rs then empty). uncertified (may be
 * NULL) counts roots not ok. */
long study_roots(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long *uncertified);
/* Writes freq_hz,growth rows of z to NAME (header "freq_hz,growth"): points without discs (poles). */
void study_write_points(const study_t *s, const char *name, const double complex *z, long n);
/* Writes discs to NAME as printed certified to `digits` (fiv/decimal.h): freq_hz,growth,radius,status,stability,
 * freq_radius,digits (status ok: the digits asked are certified; digits: those the printed disc holds) (then the cloud's parameter columns, when values is not NULL); only those of positive
 * frequency when positive_only. */
void study_write_discs(const study_t *s, const char *name, const double complex *z, const double *radius,
                       const fiv_root_status_t *status, long n, int positive_only, long digits);
#define STUDY_CLOUD_DIGITS 10 /* digits every cloud root is certified to, and printed with */
void study_write_roots(const study_t *s, const char *name, const fiv_rootset_t *rs);
/* The uncoupled poles of m (two per mode), malloc'd; returns the count, -1 out of memory. */
long study_poles(double complex **z, const fiv_model_t *m);
/* Appends a row to the claims table: the claim, the paper's own statement (with section / figure),
 * what fiv finds (numbers), the verdict. */
void study_claim(study_t *s, const char *claim, const char *paper, const char *found, study_verdict_t v);
const char *study_verdict_name(study_verdict_t v);
/* The same for a claim about Table 1's own numbers: not applicable when the model is not Table 1. */
void study_claim_table1(study_t *s, const char *claim, const char *paper, const char *found, study_verdict_t v);
/* Roots of positive frequency proven unstable by their discs (growth > radius), and in *marginal (may
 * be NULL) those whose disc meets the axis; the largest growth (centre) among them and its frequency. */
long study_unstable(const fiv_rootset_t *rs, long *marginal, double *max_growth, double *at_freq);

/* "+1.234 1/s at 2656 Hz" (the growth and frequency of a root), or "no root" when growth is -inf. */
const char *study_growth_at(char *buf, size_t size, double growth, double f_hz);

/* Charts. A point set for the ranges: freq_hz and growth. */
typedef struct {
    const double *f, *g;
    long n;
} study_pts_t;
/* Axis ranges from the data: x over [x_lo, x_hi] widened to hold every point with growth > 0 (every
 * unstable root visible) when widen; y over every point in the x range with growth >= the lower cut
 * (strongly damped outliers below it are counted off the chart) up to the largest growth. When the
 * largest growth dwarfs the bulk, a second panel zooms on the bulk. The range texts go into p. */
typedef struct {
    char xr[64], yr[64], zoom[64];
    long shown, off_x, off_below, off_zoom;  /* points on the chart, off it left/right, off below */
    double y_cut;
} study_range_t;
void study_range(study_range_t *r, const study_pts_t *sets, int nsets, double x_lo, double x_hi, int widen);
/* Draws the chart and embeds it with its caption (the image's alt text; naming the paper figure) and
 * the off-chart counts of r (NULL: none); says when charts were skipped. */
void study_figure(study_t *s, plot_t *p, const plot_series_t *ser, int nser, const char *caption,
                  const study_range_t *r);
/* Embeds a chart drawn elsewhere (a library's gnuplot script): base.png, its data file. */
void study_embed(study_t *s, const char *base, const char *caption, int drawn, const char *data);
/* The points of z[0..n) in the upper half-plane as a point set (freq_hz, growth), its arrays malloc'd
 * (free with study_pts_free; empty when out of memory). */
void study_pts_of(study_pts_t *p, const double complex *z, long n);
void study_pts_free(study_pts_t *p);

/* Clouds (study_clouds.c). The grid of the paper's figures: mu over |mu| (1 +- 0.2) (0.4..0.6) with
 * the sign of mu, and f.MODE over 0.9..1.1 when mode is not NULL (mode alone when mu_too is 0). */
void study_grid(fiv_grid_t *g, const study_t *s, double mu, const char *mode, int mu_too);
/* The global model's cloud (all modes) on grid g, computed once per study and kept in s->cache;
 * NULL when it failed (said in the report). */
const fiv_cloud_t *study_global_cloud(study_t *s, fiv_func_t f, double mu, const char *kn, const char *eps,
                                      const fiv_grid_t *g);
void study_cache_clear(study_t *s);

/* A local model against the global one on the paper's grid: one chart and a verdict under it. What the
 * paper says of its instability: verdict.h's FIV_EXPECT_*. */
enum {
    STUDY_EXPECT_ANY = FIV_EXPECT_ANY,
    STUDY_EXPECT_CAPTURED = FIV_EXPECT_CAPTURED,
    STUDY_EXPECT_MISSED = FIV_EXPECT_MISSED,
    STUDY_EXPECT_OUTSIDE = FIV_EXPECT_OUTSIDE,
    STUDY_EXPECT_NONE = FIV_EXPECT_NONE
};
/* The grid as text: "mu -0.6..-0.4 x f.pin3 0.9..1.1 (11 x 11 points)". */
void study_grid_text(char *buf, size_t size, const fiv_grid_t *g);

typedef struct {
    const char *fig;      /* "Fig. 6b" */
    const char *stem;     /* file stem, "fig06b" */
    const char *modes;    /* the local model */
    double mu;            /* nominal, signed: > 0 clockwise */
    fiv_func_t f;
    const char *kn, *eps; /* "inf" rigid; epsN0 "0" constant friction */
    const char *vary;     /* the mode varied with mu (NULL: mu alone) */
    int mu_too;           /* mu varied too (the paper's Figs. 6-14, 18-21), else the mode alone */
    const char *paper;    /* the paper's words, with section */
    unsigned expect;      /* the verdicts (1 << fiv_local_verdict_t) that agree with the paper */
    int expect_unstable;  /* what the paper says of instability in the band: STUDY_EXPECT_* */
    int quiet;            /* numbers only: no chart, no text, no claims row */
    double at_hz;         /* the frequency the paper names for the instability (0: none) */
} study_local_case_t;

typedef struct {
    int ok;
    double lo, hi;                    /* band of validity, Hz */
    fiv_cloud_compare_t cmp;
    fiv_cloud_band_t global, local, local_outside, global_outside;
    long uncertified_global, uncertified_local; /* cloud roots not certified to the digits asked */
    int has_nominal;                  /* the grid's middle point is the nominal model (odd samples) */
    fiv_cloud_band_t global_nominal, local_nominal; /* the band at that point */
    fiv_local_verdict_t verdict;
    fiv_local_facts_t facts;          /* what fiv_claim_local judged */
    study_verdict_t claim;
} study_local_result_t;

#define STUDY_GOOD 0.02 /* relative distance of roots that agree (2 %) */
/* Runs the case: the chart, 2-5 lines of verdict, a claims row (claim text given, or the case's fig). */
void study_local_case(study_t *s, const study_local_case_t *c, study_local_result_t *res);
/* The verdict sentence of a comparison into buf: numbers both ways and the instability per grid point. */
void study_compare_text(char *buf, size_t size, const study_local_result_t *r);


/* One root of the central question (study_central.c). */
typedef struct {
    long i;                    /* index in the perturbation run */
    double complex z;
    double radius, kappa, kappa_modal;
    int pole_factor;
    const char *pole;          /* the nearest uncoupled pole's mode */
    double pole_hz;            /* its distance */
    double band_hz;            /* distance to the nearest other root, Hz */
    fiv_stability_t stability;
    int flips;
    int pipeline_wrong;        /* the double pipeline answers this root's question wrongly */
    fiv_root_facts_t facts;
    fiv_root_verdict_t verdict;
    char zeta[160];            /* "lo..hi" of each crossing in zeta, ";" between; empty: none */
} study_central_row_t;
typedef struct {
    long n;
    study_central_row_t *row;  /* sorted by frequency */
    int zeta_known;
} study_central_t;
/* Distance in Hz from z[i] to the nearest other root of z[0..n) (its conjugate excepted). */
double study_band_hz(const double complex *z, long n, long i);
/* The Fig. 16 clouds (global p_E1 clockwise, each triple's first disc mode over +-10 %), distinct, at most max. */
long study_fig16_clouds(study_t *s, const fiv_cloud_t **out, long max);
/* The rows of r's positive-frequency roots; dp (may be NULL) the double pipeline on the same roots, zc
 * (may be NULL) the zeta crossings. 0, or -1 out of memory. */
int study_central_rows(study_t *s, study_central_t *cq, const fiv_model_t *m, const fiv_perturb_t *r,
                       const fiv_double_pipeline_t *dp, const study_crossings_t *zc);
/* central_question.csv (name) and the report's table. */
void study_central_write(study_t *s, const study_central_t *cq, const char *name);
void study_central_clear(study_central_t *cq);

/* The parts, one file each. */
void study_part_nominal(study_t *s);       /* Fig. 2 (study_fig02.c) */
void study_part_loci(study_t *s);          /* Figs. 3-5 (study_loci.c) */
void study_part_local(study_t *s);         /* Figs. 6-14 (study_local.c) */
void study_part_consecutive(study_t *s);   /* Figs. 15-16 (study_consecutive.c) */
void study_part_numerics(study_t *s);      /* Fig. 17 and the central question (study_numerics.c) */
void study_part_reduction(study_t *s);     /* Figs. 18-21 (study_reduction.c) */
void study_part_pipeline(study_t *s);      /* the paper's double pipeline rebuilt (study_pipeline.c) */
void study_part_checks(study_t *s);        /* damping, degrees, single-mode models (study_checks.c) */
/* A root locus as the part of Figs. 3-5 draws it (study_loci.c): chart, checks, verdict, claims row. */
void study_locus(study_t *s, const char *fig, const char *base, const char *what, double fmax, double mu,
                 const char *eps, fiv_func_t f, const char *sweep, const char *paper);

#endif
