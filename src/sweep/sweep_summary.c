/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The per-family summary of a sweep (sweep.h): counts and ranges accumulated sample by sample. */
#include <math.h>
#include <mpfr.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"
#include "sweep_internal.h"

int fiv_sweep_summary_init(fiv_sweep_summary_t *s, const fiv_sweep_plan_t *p, fiv_err_t *err)
{
    memset(s, 0, sizeof *s);
    s->nfam = p->nfam;
    s->fam = calloc((size_t)(p->nfam + 1), sizeof *s->fam);
    if (!s->fam) return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for %ld families", p->nfam);
    for (long i = 0; i < p->nfam; i++) {
        fiv_sweep_family_t *f = &s->fam[i];
        f->growth_lo = f->freq_lo = INFINITY;
        f->growth_hi = f->freq_hi = -INFINITY;
    }
    return FIV_OK;
}

void fiv_sweep_summary_add(fiv_sweep_summary_t *s, const fiv_sweep_sample_t *x)
{
    s->samples++;
    s->failed += x->failed;
    for (long i = 0; i < x->n; i++) {
        const fiv_sweep_root_t *r = &x->roots[i];
        s->uncertified_roots += r->uncertified;
        if (r->family < 0 || r->family >= s->nfam) {
            s->unmatched_roots++;
            continue;
        }
        fiv_sweep_family_t *f = &s->fam[r->family];
        f->matched++;
        f->unstable += r->stability == FIV_UNSTABLE;
        f->marginal += r->stability == FIV_MARGINAL;
        f->stable += r->stability == FIV_STABLE;
        f->uncertified += r->uncertified;
        f->verdicts += r->verdict != FIV_VERDICT_NONE;
        f->limited += r->verdict == FIV_VERDICT_LIMITED;
        /* NaN (no disc) widens the range to everything */
        f->growth_lo = r->growth_lo >= f->growth_lo ? f->growth_lo : isnan(r->growth_lo) ? -INFINITY : r->growth_lo;
        f->growth_hi = r->growth_hi <= f->growth_hi ? f->growth_hi : isnan(r->growth_hi) ? INFINITY : r->growth_hi;
        f->freq_lo = r->freq_lo >= f->freq_lo ? f->freq_lo : isnan(r->freq_lo) ? -INFINITY : r->freq_lo;
        f->freq_hi = r->freq_hi <= f->freq_hi ? f->freq_hi : isnan(r->freq_hi) ? INFINITY : r->freq_hi;
    }
}

/* v printed with 6 significant digits rounded down (dir < 0) or up: the printed bound still bounds. */
static int print_bound(FILE *out, double v, int dir)
{
    mpfr_t x;
    mpfr_init2(x, 53);
    mpfr_set_d(x, v, MPFR_RNDN); /* exact */
    char *t = NULL;
    int n = dir < 0 ? mpfr_asprintf(&t, "%.5RDe", x) : mpfr_asprintf(&t, "%.5RUe", x);
    mpfr_clear(x);
    if (n < 0) return FIV_ENOMEM;
    fprintf(out, ",%s", t);
    mpfr_free_str(t);
    return FIV_OK;
}

static int print_ranges(FILE *out, const fiv_sweep_family_t *f)
{
    int rc = print_bound(out, f->growth_lo, -1);
    if (!rc) rc = print_bound(out, f->growth_hi, 1);
    if (!rc) rc = print_bound(out, f->freq_lo, -1);
    if (!rc) rc = print_bound(out, f->freq_hi, 1);
    return rc;
}

int fiv_sweep_summary_write(FILE *out, const fiv_sweep_summary_t *s, const fiv_sweep_plan_t *p)
{
    int trials = p->o.trials > 0;
    fputs("family,re,im,radius,freq_hz,growth,stability,samples,unstable,marginal,stable,unstable_fraction,"
          "growth_lo,growth_hi,freq_lo,freq_hi,uncertified",
          out);
    fputs(trials ? ",numerically_limited_fraction\n" : "\n", out);
    for (long i = 0; i < s->nfam; i++) {
        const fiv_sweep_family_t *f = &s->fam[i];
        fiv_decimal_disc_t d;
        fiv_root_status_t printed;
        int rc = fiv_decimal_row_d(&d, &printed, p->fam_z[i], p->fam_radius[i], p->fam_status[i], p->o.digits);
        if (!rc) {
            fprintf(out, "%ld,%s,%s,%s,%s,%s,%s,%ld,%ld,%ld,%ld,%.4f", i, d.re, d.im, d.radius, d.freq, d.re,
                    fiv_stability_name(d.stability), f->matched, f->unstable, f->marginal, f->stable,
                    f->matched ? (double)f->unstable / (double)f->matched : 0.0);
            if (f->matched == 0) fputs(",,,,", out); /* no sample's root: no range */
            else rc = print_ranges(out, f);
            fprintf(out, ",%ld", f->uncertified);
            if (trials && f->verdicts) fprintf(out, ",%.4f", (double)f->limited / (double)f->verdicts);
            else if (trials) fputs(",", out);
            fputc('\n', out);
        }
        fiv_decimal_disc_clear(&d);
        if (rc) return rc;
    }
    return FIV_OK;
}

void fiv_sweep_summary_clear(fiv_sweep_summary_t *s)
{
    free(s->fam);
    s->fam = NULL;
}
