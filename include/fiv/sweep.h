/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Design studies: a model solved, certified, at every sample of a design over its uncertain parameters.
 *
 *  - A design: N points of the unit cube [0, 1]^d, one coordinate per varied parameter (a full grid;
 *    GSL's quasi-random Sobol, Halton or Niederreiter sequences; or uniform random numbers from GSL's
 *    MT19937 with a seed), mapped linearly onto each parameter's range LO:HI.
 *  - A sample: the model with the sample's parameters (fiv_model_vary, one after the other), every root
 *    of its polynomial certified (evaluator.h), and with trials > 0 the perturbation harness's noise
 *    trials on it (perturb.h): how far rounding the coefficients to double moves each root, against
 *    how far the design's own ranges move it.
 *  - Families: root i of the *centre* model (every varied parameter at the middle of its range, the
 *    others as given) and its continuation to first order, z_i + sum_p dz_i/dtheta_p (theta_p - centre_p)
 *    (fiv_root_dz_dtheta). A sample's roots are matched one to one to those predicted positions,
 *    closest pairs first, distance relative to the predicted root's modulus (fiv_match_points): its
 *    family. The relative distance is printed with each row: a large one says the match is a guess
 *    (roots that pass close to each other between the centre and the sample).
 *  - Everything a sample gives is a function of (model, options, sample index) alone, never of the
 *    thread or process that computed it: any split of the samples gives the same bytes. A sample is
 *    kept as one record, a line of text that also serves as its checkpoint (sweep_record.c).
 */
#ifndef FIV_SWEEP_H
#define FIV_SWEEP_H

#include <complex.h>
#include <stdio.h>
#include "fiv/model.h"
#include "fiv/params.h"
#include "fiv/perturb.h"
#include "fiv/stability.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

#define FIV_SWEEP_VARY_MAX 8
#define FIV_SWEEP_SAMPLES_MAX 100000000L

typedef enum {
    FIV_DESIGN_GRID = 0,         /* n points per parameter, both ends included: N = n^d */
    FIV_DESIGN_SOBOL = 1,        /* gsl_qrng_sobol (d <= 40) */
    FIV_DESIGN_HALTON = 2,       /* gsl_qrng_halton */
    FIV_DESIGN_NIEDERREITER = 3, /* gsl_qrng_niederreiter_2 (d <= 12) */
    FIV_DESIGN_RANDOM = 4        /* gsl_rng_mt19937 seeded with the seed */
} fiv_design_kind_t;

const char *fiv_design_name(fiv_design_kind_t k); /* "grid", "sobol", "halton", "niederreiter", "random" */
/* The design named text (fiv_design_name's names); FIV_EINPUT naming the choices otherwise. */
int fiv_design_parse(fiv_design_kind_t *k, const char *text, fiv_err_t *err);

typedef struct {
    fiv_design_kind_t kind;
    long dims, samples;
    long per_dim;   /* grid: points per parameter */
    double *u;      /* samples x dims, row-major, in [0, 1] */
} fiv_design_t;

/* The N points of the design (the seed is used by random only). A grid needs N = n^d for some n >= 1
 * (otherwise FIV_EINPUT naming the nearest such N); grid points vary the last parameter fastest. */
int fiv_design_init(fiv_design_t *d, fiv_design_kind_t kind, long dims, long samples, unsigned long seed,
                    fiv_err_t *err);
void fiv_design_clear(fiv_design_t *d);
/* Parameter dim of sample k: lo (1 - u) + hi u, exactly lo at u = 0 and hi at u = 1, computed from lo's
 * and hi's shortest decimals and rounded once to the nearest double (the middle of -0.6:-0.3 is -0.45). */
double fiv_design_value(const fiv_design_t *d, const fiv_vary_t *v, long k, long dim);

typedef struct {
    fiv_vary_t vary[FIV_SWEEP_VARY_MAX];
    long nvary;           /* >= 1, each parameter once */
    fiv_design_kind_t design;
    long samples;         /* N */
    unsigned long seed;   /* the random design, and each sample's noise trials (seed + sample index) */
    long trials;          /* noise trials per sample; 0: none (no verdicts) */
    double noise;         /* their relative size, default 2^-53 (double rounding of the coefficients) */
    long digits;          /* digits each root is certified to, default 16 */
} fiv_sweep_opts_t;

/* The defaults: a Sobol design of 64 samples, seed 1, noise 2^-53, 16 digits, every other field 0. */
void fiv_sweep_opts_default(fiv_sweep_opts_t *o);

/* What every sample needs, computed once (read only afterwards: shared by threads). */
typedef struct {
    fiv_model_t base;                 /* a copy of the model as given */
    fiv_func_t f;
    fiv_sweep_opts_t o;
    fiv_design_t design;
    double centre[FIV_SWEEP_VARY_MAX];
    fiv_model_t centre_model;
    long nfam;                        /* the centre model's roots: one family each */
    double complex *fam_z;            /* their certified values (double centres) */
    double *fam_radius;               /* their radii about those centres */
    fiv_root_status_t *fam_status;
    double complex *fam_dz;           /* nfam x nvary: dz_i/dtheta_p at the centre (0 where not finite) */
    unsigned long long fingerprint;   /* of everything a sample's result depends on */
} fiv_sweep_plan_t;

/* Checks the varied parameters against the model (FIV_EINPUT naming the problem), builds the design,
 * solves the centre model and its sensitivities (OpenMP's default number of threads). */
int fiv_sweep_plan_init(fiv_sweep_plan_t *p, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_opts_t *o,
                        fiv_err_t *err);
/* The same in two steps, for callers that share the sensitivities' work between processes (fiv sweep
 * on MPI ranks): begin does everything but fam_dz (allocated, zero); plan_dz computes fam_dz's rows
 * [lo, hi) on `threads` threads (0: OpenMP's default). A row is the same bits whichever process or
 * thread computes it. On failure plan_dz leaves the plan to fiv_sweep_plan_clear. */
int fiv_sweep_plan_begin(fiv_sweep_plan_t *p, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_opts_t *o,
                         fiv_err_t *err);
int fiv_sweep_plan_dz(fiv_sweep_plan_t *p, long lo, long hi, int threads, fiv_err_t *err);
void fiv_sweep_plan_clear(fiv_sweep_plan_t *p);

/* A root's verdict: perturb's (fiv_verdict_t, fiv_verdict_of in perturb.h), its numerical spread against
 * the physical scale of the sweep's ranges. */

/* One root of a sample, as its record keeps it. */
typedef struct {
    long family;              /* index of the centre root it continues, -1 when left unmatched */
    fiv_stability_t stability;/* of its printed disc */
    int uncertified;          /* its printed status is not ok */
    fiv_verdict_t verdict;
    double growth_lo, growth_hi; /* an interval holding Re of the root (from its disc, rounded outward) */
    double freq_lo, freq_hi;     /* one holding Im / 2 pi */
    char *row;                /* its CSV columns from `family` on (fiv_sweep_rows_header), no newline */
} fiv_sweep_root_t;

typedef struct {
    long sample;
    int failed;               /* the sample's polynomial could not be solved (numerical limit) */
    long n;
    fiv_sweep_root_t *roots;  /* sorted by printed frequency, then growth */
} fiv_sweep_sample_t;

/* Sample k of the plan. FIV_OK also for a failed sample (s->failed); FIV_ENOMEM and other errors of the
 * machine leave nothing (s cleared). threads: 1 inside a caller's parallel loop. */
int fiv_sweep_sample_run(fiv_sweep_sample_t *s, const fiv_sweep_plan_t *p, long k, fiv_err_t *err);
void fiv_sweep_sample_clear(fiv_sweep_sample_t *s);

/* The columns of a sample's rows from `family` on (after sample and one column per parameter). */
void fiv_sweep_rows_header(FILE *out, const fiv_sweep_plan_t *p);

/* A sample as one line of text ending in '\n' with a checksum (sweep_record.c): *line malloc'd. */
int fiv_sweep_record_format(char **line, size_t *len, const fiv_sweep_sample_t *s, fiv_err_t *err);
/* The sample of a line, or -1 when the line is not one complete, intact record of a sample < samples
 * (a torn or corrupted line); FIV_ENOMEM on allocation failure. */
int fiv_sweep_record_parse(fiv_sweep_sample_t *s, const char *line, size_t len, long samples);
/* The sample index a record line claims (without checking it), -1 when none. */
long fiv_sweep_record_index(const char *line);

/* Checkpoints: one append-only file per process, its first line naming the plan's fingerprint; every
 * record written whole with one write() and fsync()ed. */
typedef struct {
    int fd;
    char path[4096];
} fiv_sweep_ckpt_t;

/* Opens (creates) DIR/rank-RANK.ckpt for appending: a torn last line (a crash mid-write) is cut off,
 * and an existing file must carry the plan's fingerprint. */
int fiv_sweep_ckpt_open(fiv_sweep_ckpt_t *c, const char *dir, int rank, const fiv_sweep_plan_t *p, fiv_err_t *err);
int fiv_sweep_ckpt_append(fiv_sweep_ckpt_t *c, const char *line, size_t len, fiv_err_t *err);
int fiv_sweep_ckpt_close(fiv_sweep_ckpt_t *c, fiv_err_t *err);
/* Number of checkpoint files in DIR (0 when DIR does not exist), -1 when DIR cannot be read. */
long fiv_sweep_ckpt_count(const char *dir);
/* Reads every checkpoint file in DIR: each intact record of a sample in [lo, hi) not yet in slots
 * (slots[k - lo].n < 0 marks an empty slot) is parsed into its slot; *found counts them. A file of
 * another plan (fingerprint) is FIV_EINPUT naming it. */
int fiv_sweep_ckpt_load(fiv_sweep_sample_t *slots, long lo, long hi, long *found, const char *dir,
                        const fiv_sweep_plan_t *p, fiv_err_t *err);

/* Samples [lo, hi) of a block: those with slots[k - lo].n < 0 are computed (OpenMP threads over
 * samples, threads 0: OpenMP's default), each appended to ck (may be NULL) as it completes; progress
 * (may be NULL) is called from one thread at a time after each. */
/* The number of threads a block runs on for `threads` (0: OpenMP's default; 1 without OpenMP). */
int fiv_sweep_threads(int threads);
typedef void (*fiv_sweep_progress_t)(void *ctx, long done, long todo);
int fiv_sweep_run_block(fiv_sweep_sample_t *slots, long lo, long hi, const fiv_sweep_plan_t *p, int threads,
                        fiv_sweep_ckpt_t *ck, fiv_sweep_progress_t progress, void *ctx, fiv_err_t *err);

/* The per-family summary, accumulated sample by sample in any order. */
typedef struct {
    long matched, unstable, marginal, stable, uncertified, verdicts, limited;
    double growth_lo, growth_hi, freq_lo, freq_hi;
} fiv_sweep_family_t;

typedef struct {
    long nfam;
    fiv_sweep_family_t *fam;
    long samples, failed, unmatched_roots, uncertified_roots;
} fiv_sweep_summary_t;

/* A summary of p's families with no sample yet (FIV_ENOMEM); add counts sample x into it. */
int fiv_sweep_summary_init(fiv_sweep_summary_t *s, const fiv_sweep_plan_t *p, fiv_err_t *err);
void fiv_sweep_summary_add(fiv_sweep_summary_t *s, const fiv_sweep_sample_t *x);
/* CSV, one row per family: the centre root's disc as printed, then the counts, growth and frequency
 * ranges (outward-rounded decimals holding every matched sample's root), the unstable and numerically
 * limited fractions. FIV_OK or FIV_ENOMEM. */
int fiv_sweep_summary_write(FILE *out, const fiv_sweep_summary_t *s, const fiv_sweep_plan_t *p);
void fiv_sweep_summary_clear(fiv_sweep_summary_t *s);

/* The sample's parameters as CSV fields ",v1,v2..." (each the shortest decimal that reads back to the
 * exact double used), written to out or into text (FIV_SWEEP_PARAMS_MAX bytes, NUL-terminated). */
void fiv_sweep_write_params(FILE *out, const fiv_sweep_plan_t *p, long k);
#define FIV_SWEEP_PARAMS_MAX (FIV_SWEEP_VARY_MAX * 26 + 1)
void fiv_sweep_params_text(char *text, const fiv_sweep_plan_t *p, long k);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
