/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's section 5: every consecutive three-mode model against the global model
 * (Fig. 15 rigid and constant friction; the finite-kn case "not shown"; Fig. 16 with kn and epsN0), the
 * first disc mode of each triple varied by +-10 % in both models, each local model kept to its band. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_util.h"

/* Points of a cloud inside [lo, hi] Hz, appended to the growing arrays of a collection. */
typedef struct {
    double complex *z;
    double *r;
    fiv_root_status_t *st;
    long n, cap;
} points_t;

static int collect(points_t *p, const fiv_cloud_t *c, double lo, double hi)
{
    for (long q = 0; q < c->points * c->n; q++) {
        double f = cimag(c->z[q]) / FIV_TWO_PI;
        if (cimag(c->z[q]) < 0 || f < lo || f > hi) continue;
        if (p->n == p->cap) {
            long cap = p->cap ? 2 * p->cap : 1024;
            double complex *z = realloc(p->z, sizeof *z * (size_t)cap);
            if (z) p->z = z;
            double *r = realloc(p->r, sizeof *r * (size_t)cap);
            if (r) p->r = r;
            fiv_root_status_t *st = realloc(p->st, sizeof *st * (size_t)cap);
            if (st) p->st = st;
            if (!z || !r || !st) return -1;
            p->cap = cap;
        }
        p->z[p->n] = c->z[q], p->r[p->n] = c->radius[q], p->st[p->n++] = c->status[q];
    }
    return 0;
}

static void points_free(points_t *p) { free(p->z), free(p->r), free(p->st); }

typedef struct {
    long triples, agree, rough, poor, misses, false_alarm;
    long below_agree, below;                       /* triples whose band lies below 8 kHz */
    double spread_global_above, spread_local_above; /* mean over the triples above 8 kHz of how far a root moves, Hz */
    long global_unstable_pts, local_unstable_pts, both_pts;
    double g_gmax, g_fmax, l_gmax, l_fmax;          /* largest proven-unstable growths (global, local) */
    int ok;
} consecutive_t;

static void one_variant(study_t *s, consecutive_t *out, const char *fig, const char *stem, double mu, fiv_func_t f,
                        const char *kn, const char *eps, int chart)
{
    memset(out, 0, sizeof *out);
    out->g_gmax = out->l_gmax = -INFINITY;
    points_t loc = {0}, glo = {0};
    const fiv_mode_t *tm = s->table.modes;
    int failed = 0;
    double above_g = 0, above_l = 0;
    long above_n = 0;
    for (size_t j = 0; j + 2 < s->table.n && !failed; j++) {
        char modes[96];
        snprintf(modes, sizeof modes, "%s,%s,%s", tm[j].name, tm[j + 1].name, tm[j + 2].name);
        const char *disc = NULL;
        for (size_t q = j; q < j + 3; q++)
            if (tm[q].sub != FIV_PIN) { disc = tm[q].name; break; } /* the disc's, or another body's */
        fiv_grid_t g;
        study_grid(&g, s, mu, disc ? disc : tm[j].name, 0);
        const fiv_cloud_t *gc = study_global_cloud(s, f, mu, kn, eps, &g);
        fiv_model_t m;
        fiv_err_t err;
        fiv_cloud_t lc;
        if (!gc || study_model(&m, s, modes, INFINITY, mu, kn, eps, &err)) { failed = 1; break; }
        int rc = fiv_cloud_run(&lc, &m, f, &g, STUDY_CLOUD_DIGITS, &err);
        fiv_model_clear(&m);
        if (rc) { failed = 1; break; }
        double lo = tm[j].f_hz.d, hi = tm[j + 2].f_hz.d;
        const char *v = disc ? disc : tm[j].name;
        if (!strcmp(v, tm[j].name)) lo *= 0.9;
        if (!strcmp(v, tm[j + 2].name)) hi *= 1.1;
        fiv_cloud_compare_t c;
        fiv_cloud_band_t bg, bl;
        if (fiv_cloud_compare(&c, &lc, gc, lo, hi, STUDY_GOOD, &err) == 0) {
            fiv_local_verdict_t verdict = fiv_cloud_verdict(&c, STUDY_GOOD);
            out->triples++;
            out->agree += verdict == FIV_LOCAL_AGREES || verdict == FIV_LOCAL_PARTIAL;
            out->rough += verdict == FIV_LOCAL_ROUGH;
            out->poor += verdict == FIV_LOCAL_POOR || verdict == FIV_LOCAL_EMPTY;
            out->misses += verdict == FIV_LOCAL_MISSES;
            out->false_alarm += verdict == FIV_LOCAL_FALSE_ALARM || verdict == FIV_LOCAL_OVERPREDICTS;
            if (hi < 8000) out->below++, out->below_agree += verdict <= FIV_LOCAL_ROUGH;
            fiv_cloud_band(&bg, gc, lo, hi);
            fiv_cloud_band(&bl, &lc, lo, hi);
            if (lo >= 8000) /* how far the roots move over the grid, Hz */
                above_g += fiv_cloud_move(gc, gc->points / 2, lo, hi) / FIV_TWO_PI,
                    above_l += fiv_cloud_move(&lc, lc.points / 2, lo, hi) / FIV_TWO_PI, above_n++;
            out->global_unstable_pts += bg.points_unstable, out->local_unstable_pts += bl.points_unstable;
            out->both_pts += c.points_both_unstable;
            if (bg.points_unstable && bg.max_growth > out->g_gmax) out->g_gmax = bg.max_growth, out->g_fmax = bg.max_growth_hz;
            if (bl.points_unstable && bl.max_growth > out->l_gmax) out->l_gmax = bl.max_growth, out->l_fmax = bl.max_growth_hz;
            if (chart)
                fprintf(s->report, "| %s | %s | %.0f-%.0f | %s | %ld | %ld | %.2g %% |\n", modes, v, lo, hi,
                        fiv_local_verdict_name(verdict), bg.points_unstable, bl.points_unstable, 100 * c.local_median);
        }
        if (collect(&loc, &lc, lo, hi) || collect(&glo, gc, lo, hi)) failed = 1;
        fiv_cloud_clear(&lc);
    }
    out->spread_global_above = above_n ? above_g / (double)above_n : NAN;
    out->spread_local_above = above_n ? above_l / (double)above_n : NAN;
    out->ok = !failed && out->triples > 0;
    if (chart && out->ok) {
        char lcsv[96], gcsv[96], title[200], caption[500];
        snprintf(lcsv, sizeof lcsv, "%s_local.csv", stem);
        snprintf(gcsv, sizeof gcsv, "%s_global.csv", stem);
        study_write_discs(s, lcsv, loc.z, loc.r, loc.st, loc.n, 1, STUDY_CLOUD_DIGITS);
        study_write_discs(s, gcsv, glo.z, glo.r, glo.st, glo.n, 1, STUDY_CLOUD_DIGITS);
        study_pts_t pts[2];
        study_pts_of(&pts[0], glo.z, glo.n);
        study_pts_of(&pts[1], loc.z, loc.n);
        study_range_t r;
        study_range(&r, pts, 2, 0, s->table.modes[s->table.n - 1].f_hz.d * 1.1, 1);
        study_pts_free(&pts[0]), study_pts_free(&pts[1]);
        snprintf(title, sizeof title, "%s: consecutive three-mode models against the global model, %s", fig,
                 mu > 0 ? "clockwise" : "anticlockwise");
        snprintf(caption, sizeof caption, "%s (p_%s, %s%s%s): each consecutive triple's roots inside its band (dots) over "
                 "the global model's roots in the same bands (circles), the triple's first disc mode varied by +-10 %% "
                 "(%ld values) in both; black triangles: proven unstable", title, fiv_func_name(f),
                 strcmp(kn, "inf") ? "kn = kt = " : "rigid contact", strcmp(kn, "inf") ? kn : "",
                 strcmp(eps, "0") ? ", epsN0 = 10 N s/m" : ", constant friction", s->samples);
        plot_t p = {.out = s->out, .name = stem, .title = title, .xlabel = "frequency Im s / 2 pi (Hz)",
                    .ylabel = "growth rate Re s (1/s)"};
        const char *unstable_using = "1:(strcol(5) eq \"unstable\" ? $2 : 1/0)";
        plot_series_t ser[4] = {{gcsv, "1:2", "points pt 6 ps 1.1 lc rgb '#808080'", "global"},
                                {lcsv, "1:2", "points pt 7 ps 0.5 lc rgb '#d02020'", "consecutive triples"},
                                {gcsv, unstable_using, "points pt 9 ps 1.2 lc rgb 'black'", "proven unstable (global)"},
                                {lcsv, unstable_using, "points pt 8 ps 1.0 lc rgb 'black'", "proven unstable (local)"}};
        study_figure(s, &p, ser, 4, caption, &r);
    }
    points_free(&loc), points_free(&glo);
}

static void table_head(study_t *s)
{
    fprintf(s->report, "\n| triple | varied | band (Hz) | verdict | global unstable points | local unstable points | "
                       "local median distance |\n|---|---|---|---|---|---|---|\n");
}

/* Appends to buf over which damping the global model's stability at the nominal mu holds (one direction,
 * mu as given; or both, mu and -mu, when dirs is 2): the boundary call, shared with the other claims. */
static void global_damping(char *buf, size_t size, study_t *s, fiv_func_t f, double mu, const char *kn, const char *eps,
                           int dirs)
{
    const study_crossings_t *zc[2] = {study_zeta_cached(s, NULL, f, mu, kn, eps),
                                      dirs == 2 ? study_zeta_cached(s, NULL, f, -mu, kn, eps) : NULL};
    char holds[120];
    study_zeta_holds_text(holds, sizeof holds, zc, dirs, strtod(s->zeta, NULL));
    size_t n = strlen(buf);
    snprintf(buf + n, size - n, "; over the damping: the global model's stability at the nominal mu%s %s (the boundary "
             "call over zeta in [0, %g]); the triples and the other grid points at zeta = %s only",
             dirs == 2 ? " (both directions)" : "", holds, STUDY_ZETA_MAX, s->zeta);
}

void study_part_consecutive(study_t *s)
{
    study_progress("consecutive three-mode models (Figs. 15-16)");
    fprintf(s->report, "\n<a id=\"consecutive\"></a>\n\n## 4. Consecutive three-mode models (Figs. 15-16, section 5)\n\nEvery triple of consecutive "
                       "modes (frequency order); its first disc mode's frequency varied over +-10 %% (%ld values), the "
                       "same mode varied in the global model; each triple's roots kept to its band (lowest to highest "
                       "mode, widened by the varied mode's +-10 %%). Verdicts as in section 3.\n", s->samples);
    consecutive_t r15[2], rk[2], r16[2];
    for (int d = 0; d < 2 && cli_outdir_ok(s->out); d++) {
        double mu = d ? -s->mu : s->mu;
        fprintf(s->report, "\n### Fig. 15%s: rigid contact, constant friction, %s\n", d ? "b" : "a",
                d ? "anticlockwise" : "clockwise");
        table_head(s);
        one_variant(s, &r15[d], d ? "Fig. 15b" : "Fig. 15a", d ? "fig15b" : "fig15a", mu, FIV_FUNC_D, "inf", "0", 1);
        one_variant(s, &rk[d], "", "", mu, FIV_FUNC_D, s->kn, "0", 0);
        fprintf(s->report, "\n### Fig. 16%s: kn = kt = %s N/m, epsN0 = %s N s/m (p_E1), %s\n", d ? "b" : "a", s->kn, s->eps,
                d ? "anticlockwise" : "clockwise");
        table_head(s);
        one_variant(s, &r16[d], d ? "Fig. 16b" : "Fig. 16a", d ? "fig16b" : "fig16a", mu, FIV_FUNC_E1, s->kn, s->eps, 1);
    }
    char found[1000];
    if (r15[1].ok) {
        snprintf(found, sizeof found, "anticlockwise: the global model proven unstable at %ld (triple, grid point) pairs "
                 "(largest %+.4g 1/s at %.0f Hz); the triples proven unstable at %ld pairs, at the same pairs as the "
                 "global model %ld (largest local %+.4g 1/s at %.0f Hz); %ld of %ld triples miss an instability of their band; "
                 "rule: the global model unstable at %.0f %% of the (triple, point) pairs at least, the triples at none "
                 "of them", r15[1].global_unstable_pts,
                 r15[1].global_unstable_pts ? r15[1].g_gmax : 0, r15[1].global_unstable_pts ? r15[1].g_fmax : 0,
                 r15[1].local_unstable_pts, r15[1].both_pts, r15[1].local_unstable_pts ? r15[1].l_gmax : 0,
                 r15[1].local_unstable_pts ? r15[1].l_fmax : 0, r15[1].misses, r15[1].triples,
                 100 * FIV_CLAIM_MIN_UNSTABLE_SHARE);
        global_damping(found, sizeof found, s, FIV_FUNC_D, -s->mu, "inf", "0", 1);
        study_claim_table1(s, "Fig. 15b: consecutive triples miss the anticlockwise instability", "section 5: \"the instability "
                    "near 3.6 kHz in the anticlockwise direction is not predicted\"", found,
                    fiv_claim_of_checks((r15[1].both_pts == 0 && r15[1].global_unstable_pts > 0) +
                                            ((double)r15[1].global_unstable_pts >=
                                             FIV_CLAIM_MIN_UNSTABLE_SHARE * (double)(r15[1].triples * s->samples)), 2));
        fprintf(s->report, "\n**Verdict (Fig. 15b):** %s.\n", found);
    }
    if (rk[0].ok && rk[1].ok) {
        snprintf(found, sizeof found, "kn = kt = %s, p_D: %ld + %ld of %ld + %ld triples agree or roughly agree "
                 "(clockwise + anticlockwise); the global model proven unstable at %ld + %ld (triple, point) pairs", s->kn,
                 rk[0].agree + rk[0].rough, rk[1].agree + rk[1].rough, rk[0].triples, rk[1].triples,
                 rk[0].global_unstable_pts, rk[1].global_unstable_pts);
        global_damping(found, sizeof found, s, FIV_FUNC_D, s->mu, s->kn, "0", 2);
        long good = rk[0].agree + rk[0].rough + rk[1].agree + rk[1].rough, all = rk[0].triples + rk[1].triples;
        int stable = rk[0].global_unstable_pts + rk[1].global_unstable_pts == 0;
        study_claim_table1(s, "Section 5: consecutive triples with contact stiffness (not shown in the paper)", "section 5: "
                    "\"remarkably good agreement across the bandwidth of the global model (not shown). In this case the "
                    "global model predictions are all stable\"", found,
                    fiv_claim_of_checks((fiv_claim_of_share(good, all) == FIV_CLAIM_REPRODUCED) + stable, 2));
        fprintf(s->report, "\n**Section 5, finite kn (no figure in the paper):** %s.\n", found);
    }
    if (r16[0].ok && r16[1].ok) {
        snprintf(found, sizeof found, "below 8 kHz %ld + %ld of %ld + %ld triples agree at least roughly; above 8 kHz a "
                 "global root moves at most %.3g Hz from the nominal roots over the grid (clockwise, mean over the "
                 "triples) against %.3g Hz for the triples (anticlockwise %.3g against %.3g)", r16[0].below_agree, r16[1].below_agree, r16[0].below,
                 r16[1].below, r16[0].spread_global_above, r16[0].spread_local_above, r16[1].spread_global_above,
                 r16[1].spread_local_above);
        long ok = r16[0].below_agree + r16[1].below_agree, all = r16[0].below + r16[1].below;
        double ratio = r16[0].spread_local_above > 0 ? r16[0].spread_global_above / r16[0].spread_local_above : NAN;
        int wider = fiv_claim_of_ratio(ratio) == FIV_CLAIM_REPRODUCED;
        study_claim_table1(s, "Fig. 16: consecutive triples with kn and epsN0 agree below 8 kHz", "section 5: \"similarly "
                    "good agreement between local and global predictions below 8 kHz\"", found, fiv_claim_of_share(ok, all));
        char greater[300];
        snprintf(greater, sizeof greater, "above 8 kHz the global roots move %.3g times as far as the triples' (clockwise; "
                 "anticlockwise %.3g); rule: reproduced at a ratio of %g or more, partly above 1", ratio,
                 r16[1].spread_local_above > 0 ? r16[1].spread_global_above / r16[1].spread_local_above : NAN,
                 FIV_CLAIM_GREATER);
        study_claim_table1(s, "Fig. 16: greater global sensitivity above 8 kHz", "section 5: \"Above this frequency ... "
                    "significantly greater sensitivity in the global predictions. This is largely a result of numerical "
                    "sensitivity\"", greater, fiv_claim_of_ratio(ratio));
        fprintf(s->report, "\n**Verdict (Fig. 16):** %s. With certified roots, at zeta %s, the global model's sensitivity above 8 "
                           "kHz is %s the triples' (a ratio of %.3g clockwise): %s\n", found, s->zeta,
                wider ? "greater than" : "not greater than",
                ratio, wider ? "the extra sensitivity the paper saw is there in the exact model."
                      : "the greater sensitivity the paper saw is absent from the exact model, as the paper's own "
                        "explanation (numerical sensitivity) predicts; section 5 shows it root by root.");
    }
}
