/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: checks of the paper's statements that need no chart: the global model's stability and its
 * anticlockwise instability near 3 kHz, the degrees of section 4.3, single-mode models, the three-mode
 * model of Fig. 8a at zero damping, and how the unknown damping moves the conclusions. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/modal.h"
#include "study_util.h"

static void global_stability(study_t *s)
{
    long u[2] = {-1, -1}, marg[2] = {0, 0};
    double g[2] = {NAN, NAN}, f[2] = {NAN, NAN};
    for (int d = 0; d < 2; d++) {
        fiv_model_t m;
        fiv_err_t err;
        fiv_rootset_t rs;
        if (study_model(&m, s, NULL, INFINITY, d ? -s->mu : s->mu, "inf", "0", &err)) continue;
        if (study_roots(&rs, &m, FIV_FUNC_D, NULL) >= 0) {
            u[d] = study_unstable(&rs, &marg[d], &g[d], &f[d]);
            fiv_rootset_clear(&rs);
        }
        fiv_model_clear(&m);
    }
    char found[400];
    char g0[64], g1[64];
    snprintf(found, sizeof found, "proven unstable roots: %ld clockwise, %ld anticlockwise (marginal %ld, %ld); least "
             "damped: %s, %s", u[0], u[1], marg[0], marg[1], study_growth_at(g0, sizeof g0, g[0], f[0]),
             study_growth_at(g1, sizeof g1, g[1], f[1]));
    /* not a claim of the paper (it states no nominal stability): fiv's own observation, said as fiv's */
    fprintf(s->report, "\n- Global p_D (rigid, constant friction) at the nominal |mu| = %g, zeta = %s: %s.\n", s->mu,
            s->zeta, found);
    /* the joint cloud of Figs. 6-8 (cached): the anticlockwise instability near 3 kHz */
    for (int d = 0; d < 2; d++) {
        fiv_grid_t gr;
        const char *mode = d ? "pin3" : "pin2";
        if (!study_has_modes(s, mode)) continue;
        study_grid(&gr, s, d ? -s->mu : s->mu, mode, 1);
        const fiv_cloud_t *c = study_global_cloud(s, FIV_FUNC_D, d ? -s->mu : s->mu, "inf", "0", &gr);
        if (!c) continue;
        fiv_cloud_band_t b, all;
        fiv_cloud_band(&b, c, d ? 2500 : 500, d ? 4000 : 1500);
        fiv_cloud_band(&all, c, 0, INFINITY);
        char grid[128];
        study_grid_text(grid, sizeof grid, &gr);
        char ga[64];
        snprintf(found, sizeof found, "over %s: proven unstable at %ld of %ld grid points in %s (largest growth of an "
                 "unstable root: %s; %ld unstable points anywhere)", grid, b.points_unstable, c->points,
                 d ? "2.5-4 kHz" : "0.5-1.5 kHz",
                 study_growth_at(ga, sizeof ga, b.points_unstable ? b.max_growth : -INFINITY, b.max_growth_hz),
                 all.points_unstable);
        study_claim_table1(s, d ? "Global p_D anticlockwise: instability near 3 kHz as the parameters vary"
                         : "Global p_D clockwise: instability near 1 kHz as the parameters vary",
                    d ? "section 7: \"the instability predicted by the global model near 3 kHz with the disc rotating "
                        "anticlockwise\"; section 4.1: \"the instability near 3.5 kHz in the anticlockwise direction\"; "
                        "section 5: \"near 3.6 kHz\""
                      : "section 7 / Fig. 18b: at 1 kHz clockwise \"the global model prediction of instability and "
                        "sensitivity\"", found, fiv_claim_of_checks(b.points_unstable > 0, 1));
    }
}

static void degrees(study_t *s)
{
    fiv_model_t m;
    fiv_err_t err;
    fiv_rootset_t rs;
    if (study_model(&m, s, NULL, INFINITY, s->mu, s->kn, s->eps, &err)) return;
    long n1 = study_roots(&rs, &m, FIV_FUNC_E1, NULL);
    if (n1 >= 0) fiv_rootset_clear(&rs);
    long n2 = study_roots(&rs, &m, FIV_FUNC_E2, NULL);
    if (n2 >= 0) fiv_rootset_clear(&rs);
    long N = (long)m.table.n;
    char found[200];
    snprintf(found, sizeof found, "E1: %ld roots, E2: %ld roots (N = %ld)%s", n1, n2, N,
             s->reduced_poles ? "; --reduced-poles drops exact factors" : "");
    study_claim(s, "Number of solutions with contact stiffness and velocity-dependent friction", "section 4.3: \"4N + 1 "
                "and 2N + 1 solutions for E1 and E2\"", found,
                s->reduced_poles ? STUDY_NA : fiv_claim_of_checks((n1 == 4 * N + 1) + (n2 == 2 * N + 1), 2));
    fiv_model_clear(&m);
}

/* Pin 3 alone with kn, kt and epsN0: E2 of degree 3; E1 of degree 3 only when pin 3 is rank one
 * (a11 a22 = a12^2). Table 1 prints it rank one to its rounding: a double pole stays, and E1's two
 * extra roots sit next to the pole (a near pole-zero cancellation). */
static void single_mode(study_t *s)
{
    if (!study_has_modes(s, "pin3")) return;
    fiv_model_t m;
    fiv_err_t err;
    fiv_rootset_t r1, r2;
    if (study_model(&m, s, "pin3", INFINITY, s->mu, s->kn, s->eps, &err)) return;
    m.reduced_poles = 1;
    long n1 = study_roots(&r1, &m, FIV_FUNC_E1, NULL), n2 = study_roots(&r2, &m, FIV_FUNC_E2, NULL);
    const fiv_mode_t *md = &m.table.modes[0];
    double a11 = md->a11.d, a12 = md->a12.d, a22 = md->a22.d;
    double defect = fabs(a11 * a22 - a12 * a12) / (a12 * a12);
    /* Table 1's two decimals: is an exact rank one within half a unit of each printed value? */
    double h = 0.005, plo = (a11 - h) * (a22 - h), phi = (a11 + h) * (a22 + h);
    double qlo = (fabs(a12) - h) * (fabs(a12) - h), qhi = (fabs(a12) + h) * (fabs(a12) + h);
    int within = plo <= qhi && qlo <= phi;
    double complex poles[2]; /* one mode: its pole and conjugate, upper first */
    fiv_uncoupled_poles(poles, &m);
    double complex pole = poles[0];
    long near = 0;
    double far = 0;
    for (long i = 0; n1 > 0 && i < r1.n; i++)
        if (cimag(r1.z[i]) > 0 && cabs(r1.z[i] - pole) < 1e-3 * cabs(pole)) near++, far = fmax(far, cabs(r1.z[i] - pole));
    char found[600];
    snprintf(found, sizeof found, "pin 3 alone: E2 %ld roots; E1 %ld roots, of which %ld (and conjugate) within %.3g Hz of "
             "pin 3's pole (%.3f Hz): a near pole-zero cancellation, because Table 1's pin 3 is rank one only to its "
             "printed digits (|a11 a22 - a12^2| / a12^2 = %.2g; an exact rank one %s within half a unit of the printed "
             "a11, a12, a22); without that pair E1 has %ld roots", n2, n1, near, far / FIV_TWO_PI, md->f_hz.d, defect,
             within ? "lies" : "does not lie", n1 - 2 * near);
    study_claim_table1(s, "Single-mode models with contact stiffness and velocity-dependent friction", "section 4.3: \"the order "
                "of the characteristic polynomial of each model is three for both E1 and E2\"", found,
                fiv_claim_of_checks((n2 == 3) + (n1 - 2 * near == 3 && within), 2));
    if (n1 >= 0) fiv_rootset_clear(&r1);
    if (n2 >= 0) fiv_rootset_clear(&r2);
    fiv_model_clear(&m);
}

/* The three modes of Fig. 8a, undamped, nominal mu: doc/model.md's check, read from the discs. */
static void three_modes(study_t *s)
{
    if (!study_has_modes(s, "pin2,pin3,disc5")) return;
    long u[2] = {-1, -1}, marg[2] = {0, 0};
    double g[2] = {NAN, NAN}, f[2] = {NAN, NAN};
    char saved[FIV_NUM_TEXT_MAX];
    snprintf(saved, sizeof saved, "%s", s->zeta);
    snprintf(s->zeta, sizeof s->zeta, "0");
    for (int d = 0; d < 2; d++) {
        fiv_model_t m;
        fiv_err_t err;
        fiv_rootset_t rs;
        if (study_model(&m, s, "pin2,pin3,disc5", INFINITY, d ? s->mu : -s->mu, "inf", "0", &err)) continue;
        if (study_roots(&rs, &m, FIV_FUNC_D, NULL) >= 0) {
            u[d] = study_unstable(&rs, &marg[d], &g[d], &f[d]);
            fiv_rootset_clear(&rs);
        }
        fiv_model_clear(&m);
    }
    snprintf(s->zeta, sizeof s->zeta, "%s", saved);
    char found[400];
    snprintf(found, sizeof found, "zeta = 0: anticlockwise %ld proven unstable (growth %+.2f 1/s at %.2f Hz); clockwise %ld "
             "unstable, %ld marginal (roots proven on the imaginary axis: undamped and symmetric, never counted "
             "unstable)", u[0], g[0], f[0], u[1], marg[1]);
    /* a check of fiv's own (the paper gives no undamped figure for these three modes): not a claims row */
    fprintf(s->report, "\n- Fig. 8a's three modes (pin 2, pin 3, disc 5) at the nominal |mu| = %g, undamped (fiv's own "
                       "check, not a statement of the paper): %s.\n", s->mu, found);
}

/* "f1, f2 Hz" of the roots proven unstable (positive frequency), at most four, then "and N more". */
static void unstable_list(char *buf, size_t size, const fiv_rootset_t *rs)
{
    long shown = 0, more = 0;
    buf[0] = 0;
    for (long i = 0; i < rs->n; i++) {
        if (cimag(rs->z[i]) < 0 || fiv_stability_d(creal(rs->z[i]), rs->radius[i]) != FIV_UNSTABLE) continue;
        size_t l = strlen(buf);
        if (shown < 4) snprintf(buf + l, size - l, "%s%.0f Hz", shown ? ", " : "", cimag(rs->z[i]) / FIV_TWO_PI), shown++;
        else more++;
    }
    if (more) {
        size_t l = strlen(buf);
        snprintf(buf + l, size - l, " and %ld more", more);
    }
}

/* One direction's clause of The answer's damping line: from the certified crossings zc over zeta (the
 * boundary call, study_zeta.c), where the model's roots change stability, and the grid's counts at
 * zeta 0 and at the top of the range as a check; the grid's words alone (and saying so) when zc is not
 * known. Returns the characters written, as snprintf. */
static size_t answer_damping(char *buf, size_t size, const char *dir, const study_crossings_t *zc,
                             const char *at_zero, long unstable_at_0, long unstable_at_top)
{
    if (!zc || !zc->ok) {
        int k = snprintf(buf, size, " %s %s at zeta 0; other damping: see the table (the certified search over zeta "
                         "failed, so no interval is claimed);", dir, unstable_at_0 > 0 ? "unstable" : "no root unstable");
        return k > 0 ? (size_t)k : 0;
    }
    char lo[32];
    snprintf(lo, sizeof lo, "%.1e", zc->lo_used); /* the end zeta = 0 as narrowed (undamped poles on the axis) */
    if (zc->n == 0) {
        int k = snprintf(buf, size, " %s %s zeta in [%s, %g] (no certified change of stability);", dir,
                         unstable_at_0 > 0 ? "some root unstable at every" : "no root unstable at any", lo, STUDY_ZETA_MAX);
        return k > 0 ? (size_t)k : 0;
    }
    double last = 0; /* the highest zeta at which some root's stability changes: its bracket's hi */
    for (long i = 0; i < zc->n; i++)
        if (zc->hi[i] > last) last = zc->hi[i];
    /* printed with 4 significant digits rounded up, so that the interval printed lies inside the certified one */
    double e = floor(log10(last)), up = ceil(last * (1 + 1e-12) * pow(10, 3 - e)) / pow(10, 3 - e);
    int k;
    if (unstable_at_top == 0)
        k = snprintf(buf, size, " %s unstable at zeta 0 (%s), none for zeta in [%.4g, %g] (certified: the last of the %ld "
                     "changes of stability in [%s, %g] is bracketed below %.4g);", dir,
                     unstable_at_0 > 0 ? at_zero : "none", up, STUDY_ZETA_MAX, zc->n, lo, STUDY_ZETA_MAX, up);
    else
        k = snprintf(buf, size, " %s unstable at zeta 0 (%s) and still at zeta %g (%ld certified changes of stability "
                     "between);", dir, unstable_at_0 > 0 ? at_zero : "none", STUDY_ZETA_MAX, zc->n);
    return k > 0 ? (size_t)k : 0;
}

static long table_zeta_modes(const study_t *s)
{
    long n = 0;
    for (size_t j = 0; j < s->table.n; j++) n += s->table.modes[j].has_zeta != 0;
    return n;
}

static void damping(study_t *s)
{
    long own = table_zeta_modes(s);
    fprintf(s->report, "\n<a id=\"damping\"></a>\n\n## 8. The unknown damping\n\nThe paper gives no damping. Proven-unstable roots (positive "
                       "frequency) of the global models at nominal |mu| for uniform zeta, zeta = 0 included (E1: kn = kt = %s, epsN0 = %s; E1 rigid: epsN0 = %s, as Figs. 12 and 21)%s:"
                       "\n\n| zeta | D cw | D acw | E1 cw | E1 acw | E1 rigid cw | E1 rigid acw | least damped root, D acw |\n"
                       "|---|---|---|---|---|---|---|---|\n",
            s->kn, s->eps, s->eps, own ? "" : ". Where each root of the central question changes its stability with zeta: section 5");
    if (own)
        fprintf(s->report, "\n**The table gives its own zeta for %ld of its %zu modes:** those modes keep it in every row "
                           "below; the zeta column applies to the other modes only.%s\n\n", own, s->table.n,
                own == (long)s->table.n ? " Every mode has its own, so every row is the same model." : "");
    const char *zetas[] = {"0", "0.0005", "0.001", "0.002", "0.005", "0.01", "0.02"};
    char saved[FIV_NUM_TEXT_MAX];
    snprintf(saved, sizeof saved, "%s", s->zeta);
    enum { NZ = sizeof zetas / sizeof *zetas };
    long unstable[NZ][6];
    char at_zero[6][200] = {"", "", "", "", "", ""};
    for (size_t k = 0; k < NZ; k++) {
        snprintf(s->zeta, sizeof s->zeta, "%s", zetas[k]);
        long *u = unstable[k];
        double gmax = NAN, fq = NAN;
        for (int c = 0; c < 6; c++) {
            fiv_model_t m;
            fiv_err_t err;
            u[c] = -1;
            /* D rigid; E1 with the finite contact (Figs. 16-17); E1 rigid with epsN0 (Figs. 12, 21) */
            if (study_model(&m, s, NULL, INFINITY, c % 2 ? -s->mu : s->mu, c < 2 || c >= 4 ? "inf" : s->kn,
                            c < 2 ? "0" : s->eps, &err))
                continue;
            fiv_rootset_t rs;
            double g, f;
            if (study_roots(&rs, &m, c < 2 ? FIV_FUNC_D : FIV_FUNC_E1, NULL) >= 0) {
                u[c] = study_unstable(&rs, NULL, &g, &f);
                if (c == 1) gmax = g, fq = f;
                if (k == 0) unstable_list(at_zero[c], sizeof at_zero[c], &rs);
                fiv_rootset_clear(&rs);
            }
            fiv_model_clear(&m);
        }
        char ga[64];
        fprintf(s->report, "| %s | %ld | %ld | %ld | %ld | %ld | %ld | %s |\n", zetas[k], u[0], u[1], u[2], u[3], u[4],
                u[5], gmax == 0 ? "on the imaginary axis (undamped)" : study_growth_at(ga, sizeof ga, gmax, fq));
    }
    snprintf(s->zeta, sizeof s->zeta, "%s", saved);
    if (own) return; /* the answer's damping lines are for a uniform zeta */
    static const char *const names[3] = {"p_D (rigid contact, constant friction)", "p_E1 (finite contact)",
                                         "p_E1 (rigid contact, epsN0, Figs. 12 and 21)"};
    for (int mdl = 0; mdl < 3; mdl++) {
        char line[900];
        size_t l = (size_t)snprintf(line, sizeof line, "%s at the nominal |mu| = %g:", names[mdl], s->mu);
        for (int d = 0; d < 2 && l < sizeof line; d++) {
            int c = 2 * mdl + d;
            const char *dir = d ? "anticlockwise" : "clockwise";
            /* the certified changes of stability over zeta (the boundary call), not the table's grid */
            const study_crossings_t *zc = study_zeta_cached(s, NULL, mdl ? FIV_FUNC_E1 : FIV_FUNC_D, d ? -s->mu : s->mu,
                                                            mdl == 1 ? s->kn : "inf", mdl ? s->eps : "0");
            l += answer_damping(line + l, sizeof line - l, dir, zc, at_zero[c], unstable[0][c],
                                unstable[NZ - 1][c]);
        }
        if (l < sizeof line) snprintf(line + l - 1, sizeof line - l + 1, " ([8](#damping)).");
        study_answer(s, STUDY_ANSWER_UNSTABLE_D + mdl, "%s", line);
    }
}

void study_part_checks(study_t *s)
{
    study_progress("checks without charts");
    fprintf(s->report, "\n<a id=\"own\"></a>\n\n## 7. fiv's own checks (not statements of the paper)\n");
    global_stability(s);
    degrees(s);
    single_mode(s);
    three_modes(s);
    damping(s);
}
