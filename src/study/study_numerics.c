/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's Fig. 17 and its central question, root by root: the global p_E1's coefficients
 * perturbed at the limit of double precision against the paper's parameter perturbations, every
 * perturbed polynomial solved to certified accuracy, so numerical and physical sensitivity come apart. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"
#include "fiv/perturb.h"
#include "study_util.h"

/* Verdict thresholds (stated in the report): the noise cloud against the parameter cloud is perturb's
 * verdict (perturb.h: an artefact unless resolved, N < FIV_PERTURB_RESOLVED P); the study's own, of a
 * resolved root: */
#define PHYSICAL_REL 0.01   /* the parameter cloud at least 1 % of |s|: physically sensitive */

typedef enum { ROOT_ARTEFACT = 0, ROOT_PHYSICAL, ROOT_ROBUST } root_verdict_t;
static const char *const root_verdict_name[] = {"numerical artefact of the expanded double polynomial",
                                                "physically sensitive", "robust"};

static root_verdict_t root_verdict(double numerical, double physical, double modulus)
{
    if (fiv_verdict_of(numerical, physical) != FIV_VERDICT_RESOLVED) return ROOT_ARTEFACT;
    return physical >= PHYSICAL_REL * modulus ? ROOT_PHYSICAL : ROOT_ROBUST;
}

static int perturb(fiv_perturb_t *r, const fiv_model_t *m, double noise, long trials, const char *mode, double mu,
                   fiv_err_t *err)
{
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    o.noise = noise;
    o.trials = trials;
    o.samples = 11;
    if (mode) {
        strcpy(o.vary[0].name, "mu");
        o.vary[0].lo = mu > 0 ? 0.8 * mu : 1.2 * mu;
        o.vary[0].hi = mu > 0 ? 1.2 * mu : 0.8 * mu;
        o.nvary = 1;
        if (mode[0]) {
            snprintf(o.vary[1].name, sizeof o.vary[1].name, "f.%s", mode);
            o.vary[1].lo = 0.9, o.vary[1].hi = 1.1;
            o.nvary = 2;
        }
    }
    return fiv_perturb_run(r, m, FIV_FUNC_E1, &o, err);
}

/* The uncoupled pole nearest z (poles as fiv_uncoupled_poles gives them, two per mode): its mode's name
 * and the distance in Hz. */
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

typedef struct {
    double f;
    long i;
} order_t;

static int by_frequency(const void *a, const void *b)
{
    double x = ((const order_t *)a)->f, y = ((const order_t *)b)->f;
    return x < y ? -1 : x > y;
}

static int write_clouds(const study_t *s, const char *name, const fiv_perturb_t *r, int k)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return -1;
    fputs("freq_hz,growth\n", f);
    for (long t = 0; t < r->members[k]; t++)
        for (long i = 0; i < r->n; i++) {
            double complex z = r->cloud[k][t * r->n + i];
            if (cimag(z) >= 0) fprintf(f, "%.10g,%.10g\n", cimag(z) / FIV_TWO_PI, creal(z));
        }
    return fclose(f);
}

void study_part_numerics(study_t *s)
{
    study_progress("Fig. 17: coefficient noise against parameter variation");
    const char *mode = study_has_modes(s, "pin3") ? "pin3" : "";
    fprintf(s->report, "\n## 5. Numerics or physics? (Fig. 17, section 5) and the central question root by root\n\n"
                       "The global p_E1 (kn = kt = %s N/m, epsN0 = %s N s/m, clockwise: the paper shows clockwise only): "
                       "every coefficient of the exact polynomial multiplied by (1 + delta), |delta| <= 2^-53, 100 times, "
                       "each perturbed polynomial solved to certified accuracy (red), against the paper's parameter "
                       "perturbations (blue): |mu| over 0.4..0.6%s%s (11 values each, one at a time), every root continued "
                       "from the nominal one. (A root also moves with its own mode's frequency, by about 10 %% of it for "
                       "a +-10 %% change, as in the paper's Fig. 16 clouds; the table does not count that.)\n", s->kn, s->eps, mode[0] ? " and the frequency of " : "",
            mode[0] ? "pin 3 over +-10 %" : "");
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, NULL, INFINITY, s->mu, s->kn, s->eps, &err)) return;
    fiv_perturb_t r, big;
    double t0 = study_now();
    if (perturb(&r, &m, 0x1p-53, 100, mode, s->mu, &err)) {
        fprintf(s->report, "\n*The perturbation run failed: %s.*\n", err.msg);
        fiv_model_clear(&m);
        return;
    }
    int have_big = perturb(&big, &m, 0x1p-47, 30, NULL, s->mu, &err) == 0;
    double complex *poles = NULL;
    if (study_poles(&poles, &m) < 0) cli_outdir_fail(s->out, "central_question.csv", ENOMEM);
    double secs = study_now() - t0;
    write_clouds(s, "fig17_numerical.csv", &r, FIV_CLOUD_NUMERICAL);
    write_clouds(s, "fig17_physical.csv", &r, FIV_CLOUD_PHYSICAL);

    /* the central question: one row per physical root (upper half-plane, real roots once) */
    const char *rf = "central_question.csv";
    FILE *fr = cli_outdir_open(s->out, rf);
    long count[3] = {0, 0, 0}, phys = 0, mono_bad = 0, next_to_pole = 0, artefact_next_to_pole = 0, big_exceeds = 0,
         small_exceeds = 0, fo_alike = 0, fo_n = 0;
    double kmax = 0, kmodal_max = 0, modal_min = INFINITY;
    fo_alike = fo_n = 0;
    char artefacts[1200] = "";
    if (fr)
        fputs("freq_hz,growth,radius,stability,cond_monomial,cond_modal,numerical_spread,physical_spread,ratio,"
              "first_order_numerical,first_order_physical,digits_monomial_double,digits_modal_double,nearest_pole,"
              "pole_distance_hz,verdict\n", fr);
    fprintf(s->report, "\nVerdict per root: *%s* when the 2^-53 cloud is at least %.0f %% of the parameter cloud (the two "
                       "look alike, as in the paper's Fig. 17), else *physically sensitive* when the parameter cloud "
                       "reaches %.0f %% of |s|, else *robust*. Spreads are the largest distance of a cloud member from the "
                       "nominal root (1/s).\n\n| frequency (Hz) | growth (1/s) | radius | cond (monomial) | cond (modal) "
                       "| numerical spread | physical spread | digits of the double monomial pipeline | nearest pole "
                       "(Hz away) | verdict |\n|---|---|---|---|---|---|---|---|---|---|\n",
            root_verdict_name[0], 100 * FIV_PERTURB_RESOLVED, 100 * PHYSICAL_REL);
    order_t *ord = malloc(sizeof *ord * (size_t)(r.n + 1));
    double *fo_q = malloc(sizeof(double) * (size_t)(r.n + 1)), *grow = malloc(sizeof(double) * (size_t)(r.n + 1));
    long ngrow = 0;
    if (!ord || !fo_q || !grow) cli_outdir_fail(s->out, rf, ENOMEM);
    for (long i = 0; ord && i < r.n; i++) ord[i] = (order_t){cimag(r.nominal[i]), i};
    if (ord) qsort(ord, (size_t)r.n, sizeof *ord, by_frequency);
    for (long q = 0; ord && fo_q && grow && poles && q < r.n; q++) {
        long i = ord[q].i;
        kmax = fmax(kmax, r.kappa[i]), kmodal_max = fmax(kmodal_max, r.kappa_modal[i]); /* fmax skips NaN */
        modal_min = fmin(modal_min, r.digits_modal_double[i]);
        double complex z = r.nominal[i];
        if (cimag(z) < 0) continue;
        phys++;
        double num = r.spread[FIV_CLOUD_NUMERICAL][i], ph = r.spread[FIV_CLOUD_PHYSICAL][i];
        root_verdict_t v = root_verdict(num, ph, cabs(z));
        count[v]++;
        mono_bad += r.digits_monomial_double[i] < 6;
        double dist;
        const char *pole = nearest_pole(&m, poles, z, &dist);
        int near = dist < 1e-3 * cabs(z) / FIV_TWO_PI;
        next_to_pole += near;
        if (v == ROOT_ARTEFACT) {
            artefact_next_to_pole += near;
            size_t l = strlen(artefacts);
            snprintf(artefacts + l, sizeof artefacts - l, "%s%.0f", l ? ", " : "", cimag(z) / FIV_TWO_PI);
            if (r.pred_physical[i] > 0) {
                double qq = r.pred_numerical[i] / r.pred_physical[i];
                fo_q[fo_n++] = qq, fo_alike += qq >= 0.1 && qq <= 10;
            }
        }
        if (have_big && big.n == r.n) {
            small_exceeds += num >= ph;
            big_exceeds += big.spread[FIV_CLOUD_NUMERICAL][i] >= ph;
            if (num > 0) grow[ngrow++] = big.spread[FIV_CLOUD_NUMERICAL][i] / num;
        }
        fiv_decimal_disc_t dd, dr;
        fiv_root_status_t st;
        int ok = fiv_decimal_row_d(&dd, &st, z, r.nominal_radius[i], FIV_ROOT_OK, r.digits) == FIV_OK &&
                 fiv_decimal_row_d(&dr, &st, z, r.nominal_radius[i], FIV_ROOT_OK, 8) == FIV_OK;
        if (!ok) cli_outdir_fail(s->out, rf, ENOMEM);
        else {
            if (fr)
                fprintf(fr, "%s,%s,%s,%s,%.3e,%.3e,%.3e,%.3e,%.3e,%.3e,%.3e,%.1f,%.1f,%s,%.4g,%s\n", dd.freq, dd.re,
                        dd.radius, fiv_stability_name(dd.stability), r.kappa[i], r.kappa_modal[i], num, ph,
                        ph > 0 ? num / ph : INFINITY, r.pred_numerical[i], r.pred_physical[i],
                        r.digits_monomial_double[i], r.digits_modal_double[i], pole, dist, root_verdict_name[v]);
            char km[32];
            if (isfinite(r.kappa_modal[i])) snprintf(km, sizeof km, "%.3g", r.kappa_modal[i]);
            else snprintf(km, sizeof km, "n/a"); /* a root on a pole of the modal form */
            fprintf(s->report, "| %s | %s | %s | %.2e | %s | %.3g | %.3g | %.1f | %s (%.3g)%s | %s |\n", dr.freq, dr.re,
                    dr.radius, r.kappa[i], km, num, ph, r.digits_monomial_double[i], pole, dist,
                    near ? " **next to it**" : "", root_verdict_name[v]);
        }
        fiv_decimal_disc_clear(&dd);
        fiv_decimal_disc_clear(&dr);
    }
    double fo_median = fo_q ? fiv_median(fo_q, fo_n) : NAN, grow_median = grow ? fiv_median(grow, ngrow) : NAN;
    free(ord), free(fo_q), free(grow);
    if (fr) fclose(fr);
    fprintf(s->report, "\nData: [%s](%s) (%.1f s for the runs). A root is *next to* its pole when closer than 1e-3 |s|.\n",
            rf, rf, secs);
    /* Fig. 17's chart */
    study_pts_t pts[2];
    for (int k = 0; k < 2; k++) study_pts_of(&pts[k], r.cloud[k], r.members[k] * r.n);
    study_range_t rg;
    study_range(&rg, pts, 2, 0, s->table.modes[s->table.n - 1].f_hz.d * 1.1, 1);
    for (int k = 0; k < 2; k++) study_pts_free(&pts[k]);
    char caption[400];
    snprintf(caption, sizeof caption, "Fig. 17: p_E1 clockwise, coefficients x (1 + delta), |delta| <= 2^-53, 100 times "
             "(red) against |mu| 0.4..0.6%s (blue); circles: the certified nominal roots", mode[0] ? " and pin 3 +-10 %" : "");
    plot_t p = {.out = s->out, .name = "fig17", .title = "Fig. 17: numerical (red) against physical (blue) clouds, p_E1 clockwise",
                .xlabel = "frequency Im s / 2 pi (Hz)", .ylabel = "growth rate Re s (1/s)"};
    plot_series_t ser[3] = {{"fig17_physical.csv", "1:2", "points pt 7 ps 0.4 lc rgb '#3060c0'", "physical"},
                            {"fig17_numerical.csv", "1:2", "points pt 7 ps 0.4 lc rgb '#d02020'", "numerical (2^-53)"},
                            {rf, "1:2", "points pt 6 ps 1.3 lc rgb 'black'", "nominal (certified)"}};
    study_figure(s, &p, ser, 3, caption, &rg);

    fprintf(s->report, "\n**Verdict (Fig. 17 and the central question):** of %ld physical roots (conjugates once), %ld are "
                       "numerical artefacts of the expanded double polynomial (at %s Hz), %ld physically sensitive, %ld "
                       "robust; %ld of the %ld artefacts lie next to an uncoupled pole (E1's extra roots, near pole-zero "
                       "cancellations; %ld of the %ld roots lie next to one). The double-rounded monomial pipeline gets "
                       "%ld of them wrong in the 6th digit or worse; the modal form in double gets every root to at "
                       "least %.1f digits. The largest coefficient condition number is %.2e; the modal form's largest "
                       "condition number against relative changes of every model parameter is %.3g: %s.\n",
            phys, count[ROOT_ARTEFACT], artefacts[0] ? artefacts : "none", count[ROOT_PHYSICAL], count[ROOT_ROBUST],
            artefact_next_to_pole, count[ROOT_ARTEFACT], next_to_pole, phys, mono_bad, modal_min, kmax, kmodal_max,
            kmodal_max < 1e3 && kmax > 1e10
                ? "the model's data fix every root well, and the sensitivity the paper saw comes from expanding the "
                  "polynomial and rounding its coefficients to double"
                : "the model's own conditioning does not separate numerics from physics here");
    char found[1000];
    snprintf(found, sizeof found, "%ld of %ld physical roots have a 2^-53 cloud at least %.0f %% of the parameter cloud "
             "(%s Hz); certified, the model fixes them (modal condition number <= %.3g, against %.2e for the "
             "coefficients)", count[ROOT_ARTEFACT], phys, 100 * FIV_PERTURB_RESOLVED, artefacts[0] ? artefacts : "none",
             kmodal_max, kmax);
    study_claim(s, "Fig. 17: coefficient noise at double precision moves the high-frequency roots as much as parameter "
                "changes; the paper suspects numerics", "section 5: \"the very small polynomial perturbations should have "
                "an effect on the predictions that is similar in magnitude to much larger parameter perturbations. One "
                "possibility is that this uncertainty is a purely numerical artefact\"", found,
                count[ROOT_ARTEFACT] > 0 && kmodal_max < 1e3 ? STUDY_REPRODUCED : STUDY_NOT);
    if (have_big) {
        snprintf(found, sizeof found, "64 times larger noise (2^-47, 30 trials) makes the noise clouds a median %.3g times "
                 "larger; roots whose noise cloud reaches the parameter cloud: %ld of %ld at 2^-53, %ld at 2^-47",
                 grow_median, small_exceeds, phys, big_exceeds);
        study_claim(s, "Fig. 17: larger coefficient noise, larger spread", "section 5: \"increasing the amplitude of the "
                    "random coefficient perturbations significantly increased the resulting uncertainties beyond that of "
                    "the parametric uncertainties\"", found,
                    big_exceeds > small_exceeds && grow_median > 8 ? STUDY_REPRODUCED
                    : grow_median > 8 ? STUDY_PARTLY : STUDY_NOT);
        fiv_perturb_clear(&big);
    }
    snprintf(found, sizeof found, "for %ld of the %ld numerical artefacts the first-order predictions kappa 2^-53 |s| "
             "(coefficients) and sum |ds/dtheta| dtheta (mu%s) are within a factor of 10 of each other; median ratio "
             "%.3g: under these parameters the first-order numerical uncertainty is the larger", fo_alike, fo_n,
             mode[0] ? ", pin 3" : "", fo_median);
    study_claim(s, "Fig. 17: first-order analysis gives similar magnitudes for both perturbation types", "section 5: \"A "
                "first-order perturbation analysis ... also results in prediction uncertainties of a similar order of "
                "magnitude for both perturbation types\"", found,
                fo_n && 2 * fo_alike >= fo_n ? STUDY_REPRODUCED : fo_alike ? STUDY_PARTLY : STUDY_NOT);
    free(poles);
    fiv_perturb_clear(&r);
    fiv_model_clear(&m);
}
