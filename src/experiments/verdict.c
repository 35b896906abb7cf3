/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verdict rules of fiv study, each written once (verdict.h). */
#include <math.h>

#include "fiv/constants.h"
#include "fiv/verdict.h"

const char *fiv_claim_name(fiv_claim_t v)
{
    static const char *const names[] = {"reproduced", "partly reproduced", "not reproduced", "not applicable"};
    return v >= FIV_CLAIM_REPRODUCED && v <= FIV_CLAIM_NA ? names[v] : "?";
}

fiv_claim_t fiv_claim_of_checks(long passed, long checks)
{
    if (checks <= 0 || passed <= 0) return FIV_CLAIM_NOT;
    if (passed >= checks) return FIV_CLAIM_REPRODUCED;
    return (double)passed >= FIV_CLAIM_PARTLY_SHARE * (double)checks ? FIV_CLAIM_PARTLY : FIV_CLAIM_NOT;
}

fiv_claim_t fiv_claim_of_share(long k, long n)
{
    if (n <= 0) return FIV_CLAIM_NOT;
    if ((double)k >= FIV_CLAIM_SHARE_REPRODUCED * (double)n) return FIV_CLAIM_REPRODUCED;
    return (double)k >= FIV_CLAIM_SHARE_PARTLY * (double)n ? FIV_CLAIM_PARTLY : FIV_CLAIM_NOT;
}

fiv_claim_t fiv_claim_of_ratio(double ratio)
{
    if (ratio >= FIV_CLAIM_GREATER) return FIV_CLAIM_REPRODUCED;
    return ratio > 1 ? FIV_CLAIM_PARTLY : FIV_CLAIM_NOT; /* NaN compares false: not */
}

/* The instability as the paper states it: 1 holds, 0 does not. */
static int instability_holds(const fiv_local_facts_t *f, const fiv_local_expect_t *e)
{
    switch (e->unstable) {
    case FIV_EXPECT_CAPTURED: return f->both_unstable > 0;
    case FIV_EXPECT_MISSED:
        if (f->local_unstable > 0 || f->global_unstable == 0) return 0;
        return e->at_hz > 0 ? f->global_at_hz > 0 : 1;
    case FIV_EXPECT_OUTSIDE: return f->local_outside > 0;
    case FIV_EXPECT_NONE: return f->global_unstable == 0 && f->local_unstable == 0;
    default: return 1;
    }
}

fiv_claim_t fiv_claim_local(const fiv_local_facts_t *f, const fiv_local_expect_t *e)
{
    if (!instability_holds(f, e)) return FIV_CLAIM_NOT;
    int word_fits = (e->verdicts >> f->verdict) & 1;
    int too_much = e->unstable == FIV_EXPECT_CAPTURED && f->local_unstable > 0 &&
                   (double)f->local_only > FIV_CLAIM_FALSE_SHARE * (double)f->local_unstable;
    int edge_missed = e->unstable != FIV_EXPECT_OUTSIDE && f->global_near > 0 && f->local_near == 0;
    int slight = e->unstable == FIV_EXPECT_MISSED &&
                 (double)f->global_unstable < FIV_CLAIM_MIN_UNSTABLE_SHARE * (double)f->points;
    if (!word_fits || too_much || edge_missed || f->nominal_differs || slight) return FIV_CLAIM_PARTLY;
    return FIV_CLAIM_REPRODUCED;
}

const char *fiv_root_verdict_name(fiv_root_verdict_t v)
{
    static const char *const names[] = {"pole factor", "stability changes under rounding", "blurred by double precision",
                                        "physically sensitive", "robust"};
    return v >= FIV_ROOT_POLE_FACTOR && v <= FIV_ROOT_ROBUST ? names[v] : "?";
}

int fiv_root_spread_matters(const fiv_root_facts_t *f, double spread)
{
    if (!(spread > 0)) return 0;
    return spread >= FIV_ROOT_MARGIN_SHARE * fabs(f->growth) || spread / FIV_TWO_PI >= FIV_ROOT_BAND_SHARE * f->band_hz;
}

fiv_root_verdict_t fiv_root_verdict(const fiv_root_facts_t *f)
{
    if (f->pole_factor) return FIV_ROOT_POLE_FACTOR;
    if (f->flips) return FIV_ROOT_FLIPS;
    double numerical = isnan(f->pipeline) ? f->numerical : fmax(f->numerical, f->pipeline);
    if (fiv_root_spread_matters(f, numerical)) return FIV_ROOT_BLURRED;
    if (fiv_root_spread_matters(f, f->physical)) return FIV_ROOT_PHYSICAL;
    return FIV_ROOT_ROBUST;
}
