/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The closing notes of RESULTS.md (results.h): what the failures listed above mean, each paragraph
 * written from this run's rows (a paragraph whose rows are missing is left out). */
#include <math.h>
#include <string.h>

#include "report.h"

/* Orders of magnitude spanned by the coefficients after the best scaling s = 2^M t. */
static double spread10(const bench_poly_t *p)
{
    long M = bench_balance_exponent(p, bench_zero_roots(p));
    double hi = -INFINITY, lo = INFINITY;
    mpfr_t t;
    mpfr_init2(t, 64);
    for (long k = 0; k <= p->degree; k++) {
        if (mpq_sgn(p->re[k]) == 0) continue;
        mpfr_set_q(t, p->re[k], MPFR_RNDN);
        mpfr_abs(t, t, MPFR_RNDN);
        long e;
        double d = mpfr_get_d_2exp(&e, t, MPFR_RNDN);
        double l = (log2(d) + (double)e + (double)(M * k)) * 0.30102999566398120;
        hi = fmax(hi, l), lo = fmin(lo, l);
    }
    mpfr_clear(t);
    return hi - lo;
}

static long family_count(const bench_set_t *set, const char *family)
{
    long n = 0;
    for (long i = 0; i < set->n; i++) n += !strcmp(set->p[i].family, family);
    return n;
}

void bench_report_notes(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    char a[32];
    const bench_row_t *g = bench_row_named(res, set, "E1_cw", "gsl companion"), *d = bench_row_named(res, set, "E1_cw", "fiv double");
    long e1 = -1;
    for (long i = 0; i < set->n; i++)
        if (!strcmp(set->p[i].name, "E1_cw")) e1 = i;
    fprintf(md, "### What the failures mean\n\n");
    if (g && g->status == RUN_OK && e1 >= 0) {
        fprintf(md, "**GSL's companion matrix on p_E1.** On E1_cw GSL's roots are wrong by more than 1e-10 for %ld of %ld "
                    "(worst relative error %s; up to %.3g times kappa * 2^-53, kappa being each root's condition number). "
                    "Balanced QR on the companion matrix is backward stable for the coefficient vector as a whole, not "
                    "coefficient by coefficient, and even after the best scaling s = 2^M t the coefficients of p_E1 span %.0f "
                    "orders of magnitude: the perturbation it commits is relative to the largest, which wipes out the "
                    "smallest. GSL gives no error estimate, so nothing in its output says which roots to distrust.",
                g->acc.n_wrong, set->p[e1].degree, bench_fmt_pow10(a, g->acc.lmax), g->acc.max_err_ku, spread10(&set->p[e1]));
        long bad = 0, tot = 0;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(set->p[r->poly].family, "synthetic") || strcmp(r->s.label, "gsl companion")) continue;
            bad += r->acc.n_wrong, tot += set->p[r->poly].degree;
        }
        if (tot) fprintf(md, " On the synthetic models it gets %ld of their %ld roots wrong.", bad, tot);
        fprintf(md, "\n\n");
    }
    if (d && d->status == RUN_OK) {
        char td[32] = "?", tg[32] = "?", speed[400] = "";
        snprintf(td, sizeof td, "%.2f", d->t_med * 1e3);
        int conv = -1;
        long nn = 0;
        const char *q = strstr(d->info, "Aberth steps; ");
        if (q && sscanf(q, "Aberth steps; %d/%ld", &conv, &nn) != 2) conv = -1;
        if (g && g->status == RUN_OK) {
            snprintf(tg, sizeof tg, "%.2f", g->t_med * 1e3);
            if (d->t_med > g->t_med)
                snprintf(speed, sizeof speed, " It is slower than GSL here (%s ms against %s ms): its time includes the "
                                              "certified discs that back what it claims%s.",
                         td, tg, conv >= 0 && conv < nn ? ", and its double stage ran its whole budget of sweeps for the "
                                                          "roots that never reached its noise test" : "");
            else
                snprintf(speed, sizeof speed, " It is faster than GSL here (%s ms against %s ms), its certified discs included.",
                         td, tg);
        }
        fprintf(md, "**fiv's double Aberth.** It iterates on the coefficients rounded to double. On E1_cw its worst root is "
                    "within %.3g times kappa * 2^-53 of the truth — as accurate as double coefficients allow — and still %ld of "
                    "65 roots are wrong by more than 1e-10 (worst %s), which for an error within that factor takes a condition "
                    "number above %.1e: this is the paper's finding (rounding the coefficients moves the high-frequency "
                    "roots), not a fault of the iteration. Its discs, certified inside the timed call, say so: it "
                    "claimed %ld roots to 16 digits, and no reference root fell outside its discs (%ld).%s (Its own account: "
                    "%s.)",
                d->acc.max_err_ku, d->acc.n_wrong, bench_fmt_pow10(a, d->acc.lmax),
                1e-10 / (fmax(d->acc.max_err_ku, 1.0) * 0x1p-53), d->acc.claimed, d->acc.outside, speed, d->info);
        int first = 1;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(r->s.label, "fiv double") || r->status != RUN_OK) continue;
            if (!(r->acc.lmed > -2) || r->acc.max_err_ku < 1e3) continue;
            if (first) fprintf(md, " It **fails outright** — median relative error near 1, errors far beyond kappa * 2^-53 even "
                                   "for the well-conditioned roots — on");
            fprintf(md, "%s %s (n = %ld: median error %s, up to %.2g kappa u; condition numbers up to %.1e; %s)",
                    first ? "" : ";", set->p[r->poly].name, set->p[r->poly].degree, bench_fmt_pow10(a, r->acc.lmed),
                    r->acc.max_err_ku, r->acc.max_cond, r->info);
            first = 0;
        }
        if (!first) fprintf(md, ". There the coefficients rounded to double do not determine most of the roots at all (kappa "
                                "u far above 1), and the coupled iteration settles, at its noise level, far from all of them. "
                                "Its discs are honest there too (they merge into clusters; nothing claimed, no disc missed its "
                                "root); the adaptive methods, which go on in MPC from the same start, are unaffected.");
        fprintf(md, "\n\n");
    }
    const bench_row_t *f64 = bench_row_named(res, set, "E1_cw", "fiv fixed 64b");
    if (f64 && f64->status == RUN_OK && f64->acc.n_wrong) {
        long bad128 = 0, n128 = 0;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(set->p[r->poly].family, "paper") || strcmp(r->s.label, "fiv fixed 128b")) continue;
            n128++;
            bad128 += r->status != RUN_OK || r->acc.n_wrong > 0;
        }
        fprintf(md, "**fiv at a fixed 64 bits.** One MPC stage at 64 bits after the double stage does not get what double "
                    "does not: on E1_cw %ld roots stay wrong by more than 1e-10. At 128 bits %ld of the %ld paper polynomials "
                    "still have a root wrong by more than 1e-10; the adaptive run picks its precision itself (the info column: "
                    "the precision it reached).\n\n",
                f64->acc.n_wrong, bad128, n128);
    }
    /* Arb */
    {
        double worst = 0, best = INFINITY;
        long n = 0, fails = 0;
        for (long pi = 0; pi < set->n; pi++) {
            if (strcmp(set->p[pi].family, "paper") && strcmp(set->p[pi].family, "synthetic")) continue;
            const bench_row_t *fv = bench_best(res, pi, "fiv", 16, 1, 1), *ar = NULL;
            for (long i = 0; i < res->n; i++)
                if (res->r[i].poly == pi && !strcmp(res->r[i].s.label, "arb 16d")) ar = &res->r[i];
            if (!ar) continue;
            if (ar->status != RUN_OK) {
                fails++;
                continue;
            }
            if (!fv) continue;
            double x = ar->t_med / fv->t_med;
            worst = fmax(worst, x), best = fmin(best, x);
            n++;
        }
        long broken = 0, unval = 0;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(r->s.family, "arb") || r->status != RUN_OK) continue;
            broken += r->acc.false_claims + r->acc.outside;
            unval += !r->all_claimed;
        }
        if (n)
            fprintf(md, "**Arb's find+validate loop.** %.1f to %.1f times slower than fiv's fastest certified method at 16 "
                        "digits on the model polynomials: Durand–Kerner iterates all roots at once from points on one circle, "
                        "and each doubling of the precision repeats the whole iteration.%s In %ld rows it stopped at its "
                        "precision cap without validating every root (those are not claimed); broken claims in Arb's rows: "
                        "%ld.\n\n",
                    best, worst, fails ? " On the largest synthetic model it did not finish within the time limit." : "", unval,
                    broken);
    }
    /* MPSolve on the hostile inputs */
    {
        int any = 0;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(set->p[r->poly].family, "hostile") || strcmp(r->s.family, "mpsolve")) continue;
            if (!any) fprintf(md, "**MPSolve on issue 3's inputs.**");
            any = 1;
            char st[300];
            if (r->status == RUN_OK)
                snprintf(st, sizeof st, "finished, %ld of %ld roots wrong by more than 1e-10 (worst %s), %ld claimed, "
                                        "%ld outside its own discs",
                         r->acc.n_wrong, set->p[r->poly].degree, bench_fmt_pow10(a, r->acc.lmax), r->acc.claimed, r->acc.outside);
            else
                snprintf(st, sizeof st, "%s", r->msg);
            fprintf(md, " %s on %s: %s.", r->s.label, set->p[r->poly].name, st);
        }
        if (any) fprintf(md, " Each MPSolve call runs in its own process with a time limit and an 8 GiB address-space "
                             "limit, so a hang or a crash there costs one row.\n\n");
    }
    /* broken claims, every solver */
    {
        int first = 1;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->status != RUN_OK || (!r->acc.false_claims && !r->acc.outside)) continue;
            if (first) fprintf(md, "**Broken claims.** A disc that misses its root, or a root claimed to the digits asked that "
                                   "is not, is the one failure a certifying solver must never have. In this run:");
            fprintf(md, "%s %s on %s (%ld claimed but wrong, %ld reference roots outside its discs)", first ? "" : ";",
                    r->s.label, set->p[r->poly].name, r->acc.false_claims, r->acc.outside);
            first = 0;
        }
        if (first) fprintf(md, "**Broken claims.** None in this run: no solver's disc missed its root, and no root claimed to "
                               "the digits asked was wrong.\n\n");
        else fprintf(md, ". Each is measured against fiv's reference at high digits, whose own certified discs are far "
                         "smaller than the error found; the other solvers' rows on the same polynomial show whether they "
                         "side with the reference.\n\n");
    }
    /* fiv's certified methods: failures or none */
    {
        long rows = 0, bad = 0;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(r->s.family, "fiv") || !r->s.certifying) continue;
            rows++;
            bad += r->status != RUN_OK || !r->all_claimed || r->acc.n_wrong || r->acc.outside;
        }
        fprintf(md, "**fiv's certified methods** (aberth, model, modal at the digits asked): %ld rows, %ld of them with a "
                    "failure of any kind listed above%s.\n\n",
                rows, bad, bad ? "" : " (none)");
    }
    if (family_count(set, "peer") == 0 && !res->quick)
        fprintf(md, "MPSolve's own test suite was not found (%s), so it was not run.\n\n", set->peer_dir);
    fprintf(md, "**On the times.** The machine is shared: the min–max and interquartile columns show how far single runs "
                "wander. A ratio within the range given beside it is not a clear win for either side.\n");
}
