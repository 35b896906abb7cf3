/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The judgement (roots_state.h): which roots meet the goal, from the discs (roots_radii.c) of the state;
 * and a cluster's enclosing disc, which the results use too. */
#include "roots_state.h"

/* Enclosing disc of a component: centre = mean of its approximations, radius = max(|z_i - c| + r_i). */
void fiv_component_disc(mpc_t c, mpfr_t R, const fiv_state_t *s, const fiv_discs_t *d, long comp)
{
    long m = 0;
    mpc_set_ui(c, 0, MPC_RNDNN);
    for (long i = 0; i < s->n; i++)
        if (d->comp[i] == comp) mpc_add(c, c, s->z[i], MPC_RNDNN), m++;
    mpc_div_ui(c, c, (unsigned long)m, MPC_RNDNN);
    mpfr_t t, dr, di;
    mpfr_inits2(64, t, dr, di, (mpfr_ptr)0);
    mpfr_set_zero(R, 1);
    for (long i = 0; i < s->n; i++) {
        if (d->comp[i] != comp) continue;
        mpfr_sub(dr, mpc_realref(s->z[i]), mpc_realref(c), MPFR_RNDA);
        mpfr_sub(di, mpc_imagref(s->z[i]), mpc_imagref(c), MPFR_RNDA);
        mpfr_hypot(t, dr, di, MPFR_RNDU);
        mpfr_add(t, t, d->radius[i], MPFR_RNDU);
        if (mpfr_cmp(t, R) > 0) mpfr_set(R, t, MPFR_RNDU);
    }
    mpfr_clears(t, dr, di, (mpfr_ptr)0);
}

/* Marks final the roots that meet the goal: an isolated disc with the digits asked (or proven outside the
 * options' region), or an isolated
 * cluster whose enclosing disc has them (its k roots each known to the digits asked): at once when a
 * restart placed it as an m-gon (m >= 2: the m-fold law held from outside the cluster in to the
 * radius this precision resolves, so no sweep at this precision could separate its roots, and a
 * double root is as final as a 20-fold one), else once it has met them at two judgements in a row
 * (after a level's sweeps, after a restart round, or at the next level: the sweeps or a doubling
 * between them let distinct roots closer than the digits asked separate, as the Mignotte pair
 * 1e-20 apart does: there the law breaks at the pair's distance, and no m-gon is placed). */
/* A root of the region's no concern: its isolated disc proven outside it (the options' region). */
static int region_out(const fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o, long i)
{
    if (!o->region_outside) return 0;
    double re, im, r = fiv_disc_double(&re, &im, s->z[i], d->radius[i]);
    return fiv_region_out(o, s, i, re, im, r);
}

long fiv_judge(fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    long left = 0;
    mpc_t c;
    mpfr_t R;
    mpc_init2(c, s->prec);
    mpfr_init2(R, 64);
    for (long i = 0; i < s->n; i++) {
        if (s->final[i]) continue;
        if (d->comp_size[i] == 1) {
            if (o->goal == FIV_GOAL_ISOLATE || fiv_disc_digits(s->z[i], d->radius[i]) >= fiv_want_digits(o, i) ||
                region_out(s, d, o, i))
                s->final[i] = 1;
        } else if (o->goal == FIV_GOAL_DIGITS && d->comp[i] == i) {
            fiv_component_disc(c, R, s, d, i);
            double want = 0;
            for (long j = i; j < s->n; j++)
                if (d->comp[j] == i && fiv_want_digits(o, j) > want) want = fiv_want_digits(o, j);
            int met = fiv_disc_digits(c, R) >= want && !fiv_discs_meets_other(d, s->z, c, R, i);
            int multiple = 0;
            for (long j = i; j < s->n; j++)
                if (d->comp[j] == i && s->cluster[j] >= 2) multiple = 1;
            for (long j = i; j < s->n; j++) {
                if (d->comp[j] != i) continue;
                s->cluster_met[j] = met ? s->cluster_met[j] + 1 : 0;
                if (s->cluster_met[j] >= 2 || (met && multiple)) s->final[j] = 1;
            }
        }
    }
    for (long i = 0; i < s->n; i++) left += !s->final[i];
    mpc_clear(c);
    mpfr_clear(R);
    s->left = left;
    return left;
}
