/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verdict rules (verdict.h): one planted case per verdict word, each chosen next to the rule's
 * threshold so that loosening the rule (dropping a condition, widening a threshold) turns it. */
#include <math.h>
#include <string.h>

#include "fiv/verdict.h"
#include "testutil.h"

static fiv_local_facts_t facts(fiv_local_verdict_t v, long global, long local, long both)
{
    fiv_local_facts_t f;
    memset(&f, 0, sizeof f);
    f.verdict = v, f.points = 121;
    f.global_unstable = global, f.local_unstable = local, f.both_unstable = both, f.local_only = local - both;
    return f;
}

static void claims_of_counts(fiv_test_t *t)
{
    FIV_CHECK(t, fiv_claim_of_checks(2, 2) == FIV_CLAIM_REPRODUCED, "all checks pass");
    FIV_CHECK(t, fiv_claim_of_checks(1, 2) == FIV_CLAIM_PARTLY, "half the checks");
    FIV_CHECK(t, fiv_claim_of_checks(1, 3) == FIV_CLAIM_NOT, "a third of the checks is not 'partly'");
    FIV_CHECK(t, fiv_claim_of_checks(0, 0) == FIV_CLAIM_NOT, "no checks is not a reproduction");
    /* section 5's first-order analysis: 2 of 15 roots within a factor of 10 must not read "partly" */
    FIV_CHECK(t, fiv_claim_of_share(2, 15) == FIV_CLAIM_NOT, "2 of 15");
    FIV_CHECK(t, fiv_claim_of_share(8, 15) == FIV_CLAIM_PARTLY, "8 of 15");
    FIV_CHECK(t, fiv_claim_of_share(11, 15) == FIV_CLAIM_PARTLY, "11 of 15 is below three quarters");
    FIV_CHECK(t, fiv_claim_of_share(12, 15) == FIV_CLAIM_REPRODUCED, "12 of 15");
    /* Fig. 16: a ratio of 0.70 against "significantly greater" is not reproduced */
    FIV_CHECK(t, fiv_claim_of_ratio(0.70) == FIV_CLAIM_NOT, "0.70");
    FIV_CHECK(t, fiv_claim_of_ratio(1.5) == FIV_CLAIM_PARTLY, "1.5: greater, not significantly");
    FIV_CHECK(t, fiv_claim_of_ratio(2.0) == FIV_CLAIM_REPRODUCED, "2");
    FIV_CHECK(t, fiv_claim_of_ratio(NAN) == FIV_CLAIM_NOT, "NaN");
    FIV_CHECK(t, !strcmp(fiv_claim_name(FIV_CLAIM_PARTLY), "partly reproduced"), "name");
    FIV_CHECK(t, !strcmp(fiv_claim_name(FIV_CLAIM_NOT), "not reproduced"), "name");
}

static void claims_of_local_models(fiv_test_t *t)
{
    unsigned agree = 1u << FIV_LOCAL_AGREES | 1u << FIV_LOCAL_PARTIAL;
    /* Fig. 11b: "the instability is only just predicted": a local model with no unstable point */
    fiv_local_expect_t just = {agree | 1u << FIV_LOCAL_MISSES, FIV_EXPECT_CAPTURED, 0};
    fiv_local_facts_t f = facts(FIV_LOCAL_MISSES, 19, 0, 0);
    FIV_CHECK(t, fiv_claim_local(&f, &just) == FIV_CLAIM_NOT, "no local instability against 'only just predicted'");
    f = facts(FIV_LOCAL_AGREES, 19, 1, 1);
    FIV_CHECK(t, fiv_claim_local(&f, &just) == FIV_CLAIM_REPRODUCED, "one shared unstable point: just predicted");
    /* Fig. 18a: 29 local against 18 global unstable points, 11 local-only */
    f = facts(FIV_LOCAL_PARTIAL, 18, 29, 18);
    FIV_CHECK(t, fiv_claim_local(&f, &just) == FIV_CLAIM_PARTLY, "11 of 29 local-only is too much");
    f = facts(FIV_LOCAL_PARTIAL, 18, 23, 18);
    FIV_CHECK(t, fiv_claim_local(&f, &just) == FIV_CLAIM_REPRODUCED, "5 of 23 local-only is within the share");
    /* Fig. 15b: the global model unstable at 1 of 154 points: "not predicted" is only partly reproduced */
    fiv_local_expect_t missed = {1u << FIV_LOCAL_MISSES, FIV_EXPECT_MISSED, 0};
    f = facts(FIV_LOCAL_MISSES, 1, 0, 0), f.points = 154;
    FIV_CHECK(t, fiv_claim_local(&f, &missed) == FIV_CLAIM_PARTLY, "1 of 154");
    f = facts(FIV_LOCAL_MISSES, 20, 0, 0), f.points = 154;
    FIV_CHECK(t, fiv_claim_local(&f, &missed) == FIV_CLAIM_REPRODUCED, "20 of 154");
    /* Fig. 21b: the paper names 11.5 kHz; the missed instability is elsewhere */
    fiv_local_expect_t missed_at = {1u << FIV_LOCAL_MISSES, FIV_EXPECT_MISSED, 11500};
    f = facts(FIV_LOCAL_MISSES, 33, 0, 0);
    FIV_CHECK(t, fiv_claim_local(&f, &missed_at) == FIV_CLAIM_NOT, "an instability missed at 3.3 kHz, not 11.5");
    f.global_at_hz = 33;
    FIV_CHECK(t, fiv_claim_local(&f, &missed_at) == FIV_CLAIM_REPRODUCED, "missed where the paper says");
    /* Fig. 7b: good agreement in the band, the global branch just outside it missed */
    fiv_local_expect_t any = {agree | 1u << FIV_LOCAL_ROUGH, FIV_EXPECT_ANY, 0};
    f = facts(FIV_LOCAL_ROUGH, 0, 0, 0), f.global_near = 18;
    FIV_CHECK(t, fiv_claim_local(&f, &any) == FIV_CLAIM_PARTLY, "branch at the band's edge missed");
    f.local_near = 18;
    FIV_CHECK(t, fiv_claim_local(&f, &any) == FIV_CLAIM_REPRODUCED, "branch at the edge in both");
    /* a word the paper's words do not fit */
    f = facts(FIV_LOCAL_POOR, 0, 0, 0);
    FIV_CHECK(t, fiv_claim_local(&f, &any) == FIV_CLAIM_PARTLY, "poor against 'good agreement'");
    f = facts(FIV_LOCAL_AGREES, 0, 0, 0), f.nominal_differs = 1;
    FIV_CHECK(t, fiv_claim_local(&f, &any) == FIV_CLAIM_PARTLY, "nominal point differs");
    fiv_local_expect_t none = {agree, FIV_EXPECT_NONE, 0};
    f = facts(FIV_LOCAL_AGREES, 1, 0, 0);
    FIV_CHECK(t, fiv_claim_local(&f, &none) == FIV_CLAIM_NOT, "'no instability' with one unstable global point");
}

static void roots(fiv_test_t *t)
{
    /* the 11571 Hz root: margin 364 1/s, spread 58: blurred (58 >= 36.4); 30 would not be by margin,
     * but its doublet partner 0.13 Hz away makes a frequency error of 4.8 Hz matter */
    fiv_root_facts_t r = {0, 0, -364, 0.13, 58, NAN, 0.001};
    FIV_CHECK(t, fiv_root_verdict(&r) == FIV_ROOT_BLURRED, "11571 Hz");
    r.band_hz = 1000, r.numerical = 30;
    FIV_CHECK(t, fiv_root_verdict(&r) == FIV_ROOT_ROBUST, "30 1/s against a margin of 364 and a band of 1 kHz");
    r.pipeline = 40;
    FIV_CHECK(t, fiv_root_verdict(&r) == FIV_ROOT_BLURRED, "the pipeline's own error counts");
    /* 5380 Hz: 0.0049 1/s against a margin of 171 1/s and a band of 10 Hz is not blurred */
    fiv_root_facts_t q = {0, 0, -171, 10.5, 0.0049, NAN, 0.0025};
    FIV_CHECK(t, fiv_root_verdict(&q) == FIV_ROOT_ROBUST, "5380 Hz");
    q.physical = 20;
    FIV_CHECK(t, fiv_root_verdict(&q) == FIV_ROOT_PHYSICAL, "physical spread of 20 1/s against 171");
    q.flips = 1;
    FIV_CHECK(t, fiv_root_verdict(&q) == FIV_ROOT_FLIPS, "flips");
    q.pole_factor = 1;
    FIV_CHECK(t, fiv_root_verdict(&q) == FIV_ROOT_POLE_FACTOR, "a pole factor first");
    FIV_CHECK(t, !strcmp(fiv_root_verdict_name(FIV_ROOT_BLURRED), "blurred by double precision"), "name");
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "verdict");
    claims_of_counts(&t);
    claims_of_local_models(&t);
    roots(&t);
    return fiv_test_end(&t);
}
