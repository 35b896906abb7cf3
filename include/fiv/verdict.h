/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every verdict word fiv study prints, each from one rule written here once, with its thresholds as
 * named constants (the report prints them beside the verdicts they decide).
 *
 * Two families:
 *  - claims: how a statement of the paper fares against certified numbers: "reproduced", "partly
 *    reproduced", "not reproduced", "not applicable";
 *  - roots (the central question): what double precision and the parameters do to one certified root
 *    of the exact model: "pole factor", "stability changes under rounding", "blurred by double
 *    precision", "physically sensitive", "robust".
 * The rules take plain numbers (counts, spreads, flags) so that any caller (the study, other study parts,
 * the tests) judges with the same words for the same reasons. */
#ifndef FIV_VERDICT_H
#define FIV_VERDICT_H

#include "fiv/study_cloud.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Claims ---- */

typedef enum { FIV_CLAIM_REPRODUCED = 0, FIV_CLAIM_PARTLY, FIV_CLAIM_NOT, FIV_CLAIM_NA } fiv_claim_t;

/* "reproduced", "partly reproduced", "not reproduced", "not applicable" ("?" otherwise). */
const char *fiv_claim_name(fiv_claim_t v);

/* A claim made of separate checks, each passed or failed (a locus's limit checks, "4N + 1 and 2N + 1
 * solutions"): reproduced when every check passes, partly when at least FIV_CLAIM_PARTLY_SHARE of them
 * do, else not (no checks: not). */
#define FIV_CLAIM_PARTLY_SHARE 0.5
fiv_claim_t fiv_claim_of_checks(long passed, long checks);

/* A claim about how often something holds ("often", "almost the whole frequency range", "similar
 * order of magnitude" root by root): k of n cases. Reproduced when k >= FIV_CLAIM_SHARE_REPRODUCED n,
 * partly when k >= FIV_CLAIM_SHARE_PARTLY n, else not (n = 0: not). */
#define FIV_CLAIM_SHARE_REPRODUCED 0.75
#define FIV_CLAIM_SHARE_PARTLY 0.5
fiv_claim_t fiv_claim_of_share(long k, long n);

/* A claim that one quantity is greater than another ("significantly greater sensitivity in the global
 * predictions"): ratio = the one claimed greater / the other. Reproduced when ratio >=
 * FIV_CLAIM_GREATER, partly when ratio > 1, else not (NaN: not). */
#define FIV_CLAIM_GREATER 2.0
fiv_claim_t fiv_claim_of_ratio(double ratio);

/* What the paper says of a local model's instability in its band of validity. */
enum {
    FIV_EXPECT_ANY = 0,      /* nothing */
    FIV_EXPECT_CAPTURED = 1, /* the local model predicts the global model's instability ("only just predicted") */
    FIV_EXPECT_MISSED = 2,   /* the global model is unstable in the band, the local one never there */
    FIV_EXPECT_OUTSIDE = 3,  /* the local model is unstable outside its band */
    FIV_EXPECT_NONE = 4      /* neither model is unstable in the band */
};

/* What a local model against the global one on the same grid shows (study_cloud.h), as counts. */
typedef struct {
    fiv_local_verdict_t verdict;  /* fiv_cloud_verdict's word */
    long points;                  /* grid points */
    long global_unstable;         /* grid points with a global root proven unstable in the band */
    long local_unstable;          /* the same for the local model */
    long both_unstable;           /* both at the same grid point */
    long local_only;              /* the local model alone */
    long local_outside;           /* local roots proven unstable outside the band */
    long global_near;             /* grid points with a global root proven unstable just outside the band
                                   * (within FIV_CLAIM_NEAR_BAND of its frequency edges) */
    long local_near;              /* the same for the local model */
    long global_at_hz;            /* grid points with a global root proven unstable within FIV_CLAIM_AT_HZ
                                   * of the frequency the paper names (when it names one) */
    int nominal_differs;          /* at the nominal point one model is unstable in the band, the other not */
} fiv_local_facts_t;

/* The paper's words about one local model: the agreement words that fit them (a mask of
 * 1 << fiv_local_verdict_t), what they say of the instability (FIV_EXPECT_*), and the frequency they
 * name for it (Hz; 0 when they name none). */
typedef struct {
    unsigned verdicts;
    int unstable;
    double at_hz;
} fiv_local_expect_t;

/* The rule, in this order:
 *  not reproduced   the instability is not as the paper says: CAPTURED and no grid point unstable in both
 *                   models; MISSED and the local model unstable in the band, or the global model not
 *                   unstable at FIV_CLAIM_MIN_UNSTABLE_SHARE of the grid points, or (a frequency named)
 *                   at no grid point within FIV_CLAIM_AT_HZ of it; OUTSIDE and no local root unstable
 *                   outside the band; NONE and either model unstable in the band;
 *  partly           the instability is as said, but: the agreement word is not one the paper's words fit;
 *                   or the local model is unstable alone at more than FIV_CLAIM_FALSE_SHARE of its
 *                   unstable grid points (CAPTURED: it predicts too much); or the global model is unstable
 *                   just outside the band where the local model never is (not OUTSIDE: an instability
 *                   missed at the band's edge); or the nominal point differs; or (MISSED) the global
 *                   model is unstable at fewer than FIV_CLAIM_MIN_UNSTABLE_SHARE of the grid points
 *                   but at some (an instability at one corner of the grid is not one to miss);
 *  reproduced       otherwise. */
#define FIV_CLAIM_MIN_UNSTABLE_SHARE 0.05
#define FIV_CLAIM_FALSE_SHARE 0.25
#define FIV_CLAIM_NEAR_BAND 0.15
#define FIV_CLAIM_AT_HZ 0.1
fiv_claim_t fiv_claim_local(const fiv_local_facts_t *f, const fiv_local_expect_t *e);

/* ---- Roots: the central question ---- */

typedef enum {
    FIV_ROOT_POLE_FACTOR = 0, /* an exact factor of P: an uncoupled pole, not a coupled mode */
    FIV_ROOT_FLIPS,           /* some rounding trial's certified stability differs from the nominal one */
    FIV_ROOT_BLURRED,         /* the double pipeline's error is large against the question */
    FIV_ROOT_PHYSICAL,        /* the paper's parameter variations move it as much */
    FIV_ROOT_ROBUST
} fiv_root_verdict_t;

/* "pole factor", "stability changes under rounding", "blurred by double precision", "physically
 * sensitive", "robust". */
const char *fiv_root_verdict_name(fiv_root_verdict_t v);

/* One certified root and what moves it. Spreads are |delta s| (1/s): numerical = the 2^-53 coefficient
 * cloud's, pipeline = the rebuilt double pipeline's error (NaN when not run), physical = the parameter
 * cloud's. The questions a root answers: stable or not (margin |growth|, 1/s) and which mode it is
 * (band: the distance in Hz to the nearest other root of the model). */
typedef struct {
    int pole_factor;
    int flips;
    double growth;
    double band_hz;
    double numerical, pipeline, physical;
} fiv_root_facts_t;

/* The rule, in this order: pole factor; stability changes under rounding; blurred when the larger of
 * the numerical spread and the pipeline's error reaches FIV_ROOT_MARGIN_SHARE of the margin |growth|,
 * or (over 2 pi, in Hz) FIV_ROOT_BAND_SHARE of the band; physically sensitive when the physical spread
 * does the same; else robust. */
#define FIV_ROOT_MARGIN_SHARE 0.1
#define FIV_ROOT_BAND_SHARE 0.1
fiv_root_verdict_t fiv_root_verdict(const fiv_root_facts_t *f);
/* 1 when spread (1/s) is large against the root's question under the rule above. */
int fiv_root_spread_matters(const fiv_root_facts_t *f, double spread);

#ifdef __cplusplus
}
#endif

#endif
