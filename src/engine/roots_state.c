/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ground floor of the Aberth engine: the working state every stage reads and writes, the options'
 * defaults and precision cap, and the thread count. The stages (roots_double.c ... roots_cluster.c) and
 * the judgement (roots_judge.c) stand on it; the driver (roots.c) on them. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fiv/constants.h"
#include "roots_state.h"

int fiv_default_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

void fiv_roots_opts_default(fiv_roots_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->goal = FIV_GOAL_DIGITS;
    o->digits = 16;
}

mpfr_prec_t fiv_roots_prec_cap(const fiv_roots_opts_t *o, long degree)
{
    if (o->max_prec) return o->max_prec;
    /* enough for a root of multiplicity 8 to the digits asked, and never less than 4096 bits (a
     * cluster restart that measures a higher multiplicity raises it, mp_levels) */
    double bits = 8.0 * (double)o->digits * FIV_LOG2_10 + 64.0 * log2((double)degree + 2.0);
    if (bits < 4096) bits = 4096;
    if (bits > FIV_PREC_HARD_CAP) bits = FIV_PREC_HARD_CAP;
    return (mpfr_prec_t)bits;
}

/* ---- working state ---- */

int fiv_state_init(fiv_state_t *s, long n, mpfr_prec_t prec)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    memset(s, 0, sizeof *s);
    s->prec = prec;
    s->z = malloc(sizeof(mpc_t) * k);
    s->ub = malloc(sizeof(mpfr_t) * k);
    s->dpabs = malloc(sizeof(mpfr_t) * k);
    s->final = calloc(k, 1);
    s->at_noise = calloc(k, 1);
    s->fresh = calloc(k, 1);
    s->cluster = calloc(k, sizeof(long));
    s->cluster_met = calloc(k, 1);
    s->gon_want = calloc(k, sizeof *s->gon_want);
    s->law_held = calloc(k, sizeof *s->law_held);
    s->settled = calloc(k, 1);
    s->partner = malloc(sizeof(long) * k);
    s->slave = calloc(k, 1);
    if (!s->z || !s->ub || !s->dpabs || !s->final || !s->at_noise || !s->fresh || !s->cluster || !s->cluster_met || !s->gon_want || !s->law_held || !s->settled ||
        !s->partner || !s->slave) {
        fiv_state_clear(s);
        return FIV_ENOMEM;
    }
    s->n = n;
    for (long i = 0; i < n; i++) {
        s->partner[i] = -1;
        mpc_init2(s->z[i], prec);
        mpfr_init2(s->ub[i], 64);
        mpfr_init2(s->dpabs[i], 64);
        mpfr_set_inf(s->ub[i], 1);
        mpfr_set_zero(s->dpabs[i], 1);
    }
    return FIV_OK;
}

void fiv_state_clear(fiv_state_t *s)
{
    for (long i = 0; i < s->n; i++) {
        mpc_clear(s->z[i]);
        mpfr_clear(s->ub[i]);
        mpfr_clear(s->dpabs[i]);
    }
    free(s->z);
    free(s->ub);
    free(s->dpabs);
    free(s->final);
    free(s->at_noise);
    free(s->fresh);
    free(s->cluster);
    free(s->cluster_met);
    free(s->gon_want);
    free(s->law_held);
    free(s->settled);
    free(s->partner);
    free(s->slave);
    memset(s, 0, sizeof *s);
}

void fiv_state_raise_prec(fiv_state_t *s, mpfr_prec_t prec)
{
    for (long i = 0; i < s->n; i++) {
        mpfr_prec_t p = fiv_mpc_prec(s->z[i]);
        if (p < prec) p = prec;
        mpfr_prec_round(mpc_realref(s->z[i]), p, MPFR_RNDN); /* exact: never lowered */
        mpfr_prec_round(mpc_imagref(s->z[i]), p, MPFR_RNDN);
    }
    s->prec = prec;
}

/* Real coefficients: pairs each approximation above the real axis with its mutual nearest below, and
 * makes the pair exactly conjugate; approximations within 2^-40 |z| of the axis are put on it. Each
 * pair is then iterated and evaluated once (the conjugate follows), which halves the work. */
int fiv_state_pair_conjugates(fiv_state_t *s)
{
    long n = s->n;
    double complex *zd = malloc(sizeof(double complex) * (size_t)(n > 0 ? n : 1));
    if (!zd) return FIV_ENOMEM;
    for (long i = 0; i < n; i++) zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
    for (long i = 0; i < n; i++)
        if (fabs(cimag(zd[i])) <= 0x1p-40 * cabs(zd[i])) {
            s->partner[i] = i;
            mpfr_set_zero(mpc_imagref(s->z[i]), 1);
        }
    for (long i = 0; i < n; i++) {
        if (s->partner[i] >= 0 || !(cimag(zd[i]) > 0)) continue;
        long best = -1;
        double bd = INFINITY;
        for (long j = 0; j < n; j++)
            if (s->partner[j] < 0 && cimag(zd[j]) < 0 && cabs(zd[j] - conj(zd[i])) < bd)
                bd = cabs(zd[j] - conj(zd[i])), best = j;
        if (best < 0 || bd > 1e-6 * cabs(zd[i])) continue;
        int mutual = 1; /* no other root above the axis is nearer to best's conjugate */
        for (long k = 0; k < n && mutual; k++)
            if (k != i && s->partner[k] < 0 && cimag(zd[k]) > 0 && cabs(zd[k] - conj(zd[best])) < bd) mutual = 0;
        if (!mutual) continue;
        s->partner[i] = best;
        s->partner[best] = i;
        s->slave[best] = 1;
        mpc_set_prec(s->z[best], fiv_mpc_prec(s->z[i]));
        mpc_conj(s->z[best], s->z[i], MPC_RNDNN);
    }
    free(zd);
    return FIV_OK;
}

void fiv_state_follow_partner(fiv_state_t *s, long i, double complex *zd)
{
    long j = s->partner[i];
    if (j == i) {
        mpfr_set_zero(mpc_imagref(s->z[i]), 1);
        if (zd) zd[i] = creal(zd[i]);
        return;
    }
    if (j < 0) return;
    if (fiv_mpc_prec(s->z[j]) < fiv_mpc_prec(s->z[i])) mpc_set_prec(s->z[j], fiv_mpc_prec(s->z[i]));
    mpc_conj(s->z[j], s->z[i], MPC_RNDNN);
    if (zd) zd[j] = conj(zd[i]);
    mpfr_set(s->ub[j], s->ub[i], MPFR_RNDU);
    mpfr_set(s->dpabs[j], s->dpabs[i], MPFR_RNDN);
    s->at_noise[j] = s->at_noise[i];
    s->fresh[j] = s->fresh[i];
}

int fiv_stage_fail(const fiv_stage_t *st, int rc, const char *where, ...)
{
    char at[256];
    va_list ap;
    va_start(ap, where);
    vsnprintf(at, sizeof at, where, ap);
    va_end(ap);
    if (rc == FIV_ECANCEL) return fiv_err_set(st->err, rc, "cancelled"); /* asked for, not a fault: no place */
    const char *what = rc == FIV_ENOMEM  ? "out of memory"
                       : rc == FIV_ENUM  ? "a numerical limit was reached"
                       : rc == FIV_EINPUT ? "bad input"
                                          : "an evaluation failed";
    if (rc == FIV_ENOMEM || rc == FIV_ENUM || rc == FIV_EINPUT) return fiv_err_set(st->err, rc, "%s %s", what, at);
    return fiv_err_set(st->err, rc, "%s (code %d) %s", what, rc, at);
}
