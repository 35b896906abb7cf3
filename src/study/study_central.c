/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the central question root by root: for every certified root of the exact global p_E1 (one
 * row per physical root, conjugates once) what the double pipeline, the 2^-53 coefficient noise and the
 * paper's own Fig. 16 parameter clouds do to it, and the verdict of verdict.h's rule. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/decimal.h"
#include "study_util.h"

/* The mode whose uncoupled pole is nearest z (two poles per mode) and its distance in Hz. */
static const char *nearest_pole(const fiv_model_t *m, const double complex *poles, double complex z, double *dist_hz)
{
    *dist_hz = INFINITY;
    const char *name = "";
    for (size_t j = 0; j < 2 * m->table.n; j++) {
        double d = cabs(z - poles[j]) / FIV_TWO_PI;
        if (d < *dist_hz) *dist_hz = d, name = m->table.modes[j / 2].name;
    }
    return name;
}

/* 1 when z's certified disc holds the pole of a mode whose den_j is an exact factor of p_E1: a rank-one
 * mode (a11 a22 = a12^2 exactly) with epsN0 > 0 and the poles not reduced (charpoly.h). */
static int is_pole_factor(const fiv_model_t *m, fiv_func_t f, const double complex *poles, double complex z, double r)
{
    if (f != FIV_FUNC_E1 || m->reduced_poles || !(m->c.epsN0.d > 0)) return 0;
    for (size_t j = 0; j < m->table.n; j++) {
        if (fiv_charpoly_double_pole(&m->table.modes[j])) continue;
        for (int k = 0; k < 2; k++) {
            double complex p = poles[2 * j + (size_t)k];
            if (cabs(z - p) <= r + 0x1p-50 * cabs(p)) return 1; /* the pole's own double rounding */
        }
    }
    return 0;
}

double study_band_hz(const double complex *z, long n, long i)
{
    double best = INFINITY;
    for (long j = 0; j < n; j++)
        if (j != i && z[j] != conj(z[i])) best = fmin(best, cabs(z[j] - z[i]) / FIV_TWO_PI);
    return best;
}

/* The Fig. 16 clouds (clockwise, as Fig. 17): each consecutive triple's first disc mode over +-10 %,
 * the global model's cloud on that grid, from the study's cache (computed by section 4). */
long study_fig16_clouds(study_t *s, const fiv_cloud_t **out, long max)
{
    long n = 0;
    const fiv_mode_t *tm = s->table.modes;
    for (size_t j = 0; j + 2 < s->table.n && n < max; j++) {
        const char *disc = tm[j].name;
        for (size_t q = j; q < j + 3; q++)
            if (tm[q].sub == FIV_DISC) { disc = tm[q].name; break; }
        fiv_grid_t g;
        study_grid(&g, s, s->mu, disc, 0);
        const fiv_cloud_t *c = study_global_cloud(s, FIV_FUNC_E1, s->mu, s->kn, s->eps, &g);
        int seen = 0;
        for (long k = 0; k < n; k++) seen |= out[k] == c;
        if (c && !seen) out[n++] = c;
    }
    return n;
}

/* How far the Fig. 16 clouds move root z: over every grid point of every cloud, the distance from z to
 * the nearest root there (1/s). */
static double fig16_spread(const fiv_cloud_t *const *c, long nc, double complex z)
{
    double worst = 0;
    for (long q = 0; q < nc; q++)
        for (long k = 0; k < c[q]->points; k++) {
            double best = INFINITY;
            for (long i = 0; i < c[q]->n; i++) best = fmin(best, cabs(c[q]->z[k * c[q]->n + i] - z));
            if (isfinite(best)) worst = fmax(worst, best);
        }
    return worst;
}

int study_central_rows(study_t *s, study_central_t *cq, const fiv_model_t *m, const fiv_perturb_t *r,
                       const fiv_double_pipeline_t *dp, const study_crossings_t *zc)
{
    double complex *poles = NULL;
    const fiv_cloud_t *clouds[FIV_MODES_MAX];
    long nc = study_fig16_clouds(s, clouds, FIV_MODES_MAX);
    memset(cq, 0, sizeof *cq);
    cq->row = malloc(sizeof *cq->row * (size_t)(r->n + 1));
    if (!cq->row || study_poles(&poles, m) < 0) {
        free(poles);
        return -1;
    }
    for (long i = 0; i < r->n; i++) {
        double complex z = r->nominal[i];
        if (cimag(z) < 0) continue;
        study_central_row_t *w = &cq->row[cq->n++];
        memset(w, 0, sizeof *w);
        w->i = i, w->z = z, w->radius = r->nominal_radius[i];
        w->kappa = r->kappa[i], w->kappa_modal = r->kappa_modal[i];
        w->pole = nearest_pole(m, poles, z, &w->pole_hz);
        w->pole_factor = is_pole_factor(m, FIV_FUNC_E1, poles, z, w->radius);
        w->stability = fiv_stability_d(creal(z), w->radius);
        w->flips = w->stability != FIV_MARGINAL && !fiv_perturb_stability_kept(r, FIV_CLOUD_NUMERICAL, i);
        w->band_hz = study_band_hz(r->nominal, r->n, i);
        fiv_root_facts_t f = {w->pole_factor, w->flips, creal(z), w->band_hz, r->spread[FIV_CLOUD_NUMERICAL][i],
                              dp ? dp->error[i] : NAN, fig16_spread(clouds, nc, z)};
        w->facts = f;
        w->verdict = fiv_root_verdict(&f);
        w->pipeline_wrong = dp ? dp->wrong[i] : 0;
    }
    free(poles);
    cq->zeta_known = zc && zc->ok;
    for (long k = 0; cq->zeta_known && k < zc->n; k++) { /* each crossing to the root of nearest frequency */
        long best = -1;
        for (long q = 0; q < cq->n; q++)
            if (best < 0 || fabs(cimag(cq->row[q].z) - fabs(cimag(zc->z[k]))) <
                                fabs(cimag(cq->row[best].z) - fabs(cimag(zc->z[k]))))
                best = q;
        if (best < 0) continue;
        char *t = cq->row[best].zeta;
        size_t l = strlen(t);
        snprintf(t + l, sizeof cq->row[best].zeta - l, "%s%.6g..%.6g", l ? ";" : "", zc->lo[k], zc->hi[k]);
    }
    /* sorted by frequency: the nominal roots come sorted from the solve, but say it, not assume it */
    for (long a = 1; a < cq->n; a++)
        for (long b = a; b > 0 && cimag(cq->row[b].z) < cimag(cq->row[b - 1].z); b--) {
            study_central_row_t t = cq->row[b];
            cq->row[b] = cq->row[b - 1], cq->row[b - 1] = t;
        }
    return 0;
}

void study_central_clear(study_central_t *cq)
{
    free(cq->row);
    memset(cq, 0, sizeof *cq);
}

/* Digits and 1/s the double pipeline loses on a root: "4.0 digits, 13.7 1/s". */
static void lost(char *buf, size_t size, const study_central_row_t *w)
{
    double e = w->facts.pipeline;
    double d = e > 0 ? log10(cabs(w->z) / e) : INFINITY;
    if (isnan(e)) snprintf(buf, size, "not run");
    else snprintf(buf, size, "%.1f correct digits, %.3g 1/s off", fmin(d, 16.0), e);
}

void study_central_write(study_t *s, const study_central_t *cq, const char *name)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (f)
        fputs("freq_hz,growth,radius,digits,cond_monomial,cond_modal,pole_factor,nearest_pole,numerical_spread,"
              "double_pipeline_error,physical_spread,stability,flips_under_rounding,zeta_boundary,verdict\n", f);
    fprintf(s->report, "\nEvery row is a certified root of the exact model (its disc proven to hold exactly one root of "
                       "the exact p_E1): what double precision does to it is the pipeline's error, not the root's. "
                       "Verdict rule (verdict.h), in this order: *pole factor* (an exact factor of P: a rank-one mode's "
                       "den_j, not a coupled mode); *stability changes under rounding* (some 2^-53 trial's certified "
                       "verdict differs); *blurred by double precision* when the larger of the 2^-53 spread and the "
                       "double pipeline's error reaches %.0f %% of the stability margin |growth| or (in Hz) %.0f %% of "
                       "the band (the distance to the nearest other root); *physically sensitive* when the Fig. 16 "
                       "spread does; else *robust*. Spreads: the largest distance from the nominal root (1/s). cond (monomial) "
                       "is sum |c_k| |z|^k / (|z| |p'(z)|) of the full expanded p_E1 = E1 P^2, the polynomial the double "
                       "pipeline expands; `fiv roots` prints the same formula for the polynomial its modal evaluator "
                       "solves, with the exact pole factors left out (F Pf: disc 9's den_j divided out), so its numbers "
                       "differ where those factors matter (3.2e14 against 1.17e15 at 11571 Hz); `fiv perturb "
                       "--reduced-poles` gives `fiv roots`' numbers.\n\n"
                       "| frequency (Hz) | growth (1/s) | radius | cond (monomial) | cond (modal) | 2^-53 spread | double "
                       "pipeline error | Fig. 16 spread | band (Hz) | nearest pole (Hz away) | zeta where stability "
                       "changes | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
            100 * FIV_ROOT_MARGIN_SHARE, 100 * FIV_ROOT_BAND_SHARE);
    for (long q = 0; q < cq->n; q++) {
        const study_central_row_t *w = &cq->row[q];
        fiv_decimal_disc_t dd, dr;
        fiv_root_status_t st;
        int ok = fiv_decimal_row_d(&dd, &st, w->z, w->radius, FIV_ROOT_OK, 16) == FIV_OK &&
                 fiv_decimal_row_d(&dr, &st, w->z, w->radius, FIV_ROOT_OK, 8) == FIV_OK;
        if (!ok) cli_outdir_fail(s->out, name, ENOMEM);
        else {
            const fiv_root_facts_t *fa = &w->facts;
            if (f)
                fprintf(f, "%s,%s,%s,%.1f,%.3e,%.3e,%s,%s,%.3e,%.3e,%.3e,%s,%s,%s,%s\n", dd.freq, dd.re, dd.radius, dd.digits,
                        w->kappa, w->kappa_modal, w->pole_factor ? "yes" : "no", w->pole, fa->numerical, fa->pipeline,
                        fa->physical, fiv_stability_name(w->stability), w->flips ? "yes" : "no", cq->zeta_known ? w->zeta : "not computed",
                        fiv_root_verdict_name(w->verdict));
            char km[32], why[96] = "";
            if (isfinite(w->kappa_modal)) snprintf(km, sizeof km, "%.3g", w->kappa_modal);
            else snprintf(km, sizeof km, "n/a"); /* a root on a pole of the modal form */
            if (w->verdict == FIV_ROOT_BLURRED) {
                char l[64];
                lost(l, sizeof l, w);
                snprintf(why, sizeof why, " (the double pipeline: %s)", l);
            }
            fprintf(s->report, "| %s | %s | %s | %.2e | %s | %.3g | %.3g | %.3g | %.3g | %s (%.3g) | %s | %s%s |\n", dr.freq,
                    dr.re, dr.radius, w->kappa, km, fa->numerical, fa->pipeline, fa->physical, w->band_hz, w->pole,
                    w->pole_hz, w->zeta[0] ? w->zeta : cq->zeta_known ? "none in [0, 0.02]" : "not computed", fiv_root_verdict_name(w->verdict), why);
        }
        fiv_decimal_disc_clear(&dd);
        fiv_decimal_disc_clear(&dr);
    }
    if (f && fclose(f)) cli_outdir_fail(s->out, name, errno);
}

