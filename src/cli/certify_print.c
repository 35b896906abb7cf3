/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What fiv certify prints, for fiv certify and fiv roots --certify: the CSV of its judgement on standard
 * output, a summary line and the scaled-variable hint on stderr. */
#include <stdlib.h>

#include "cli.h"
#include "fiv/decimal.h"

/* The rows: a given value printed with every digit its precision holds (it reads back as given), its
 * radius covering that printing; the true roots (and a missing row's root) as certified discs printed
 * (fiv/decimal.h), to the digits they are certified to. */
static int print_rows(FILE *out, const fiv_cert_t *c, const long *line, long max_digits)
{
    long m = c->truth.n;
    fiv_decimal_disc_t *truth = malloc(sizeof *truth * (size_t)(m > 0 ? m : 1));
    if (!truth) return FIV_ENOMEM;
    fiv_decimal_opts_t to, go;
    fiv_decimal_opts_default(&to, max_digits + 5); /* the true roots are certified to this many digits */
    fiv_decimal_opts_default(&go, max_digits);
    go.round_trip = 1;
    int rc = fiv_decimal_roots(truth, NULL, &c->truth, &to);
    fputs("re,im,radius,correct_digits,status,isolated,true_re,true_im,true_radius,"
          "correct_digits_exact_model,dominant_error,solver_error,representation_error,disc_from,line\n",
          out);
    for (long i = 0; i < c->n_rows && !rc; i++) {
        const fiv_cert_row_t *r = &c->row[i];
        const fiv_decimal_disc_t *w = r->truth >= 0 ? &truth[r->truth] : NULL; /* NULL: left over */
        fiv_decimal_disc_t given;
        if (r->given >= 0) {
            if ((rc = fiv_decimal_disc(&given, r->z, r->radius, &go))) {
                fiv_decimal_disc_clear(&given);
                break;
            }
            fprintf(out, "%s,%s,%s,", given.re, given.im, given.radius);
            fiv_decimal_disc_clear(&given);
        } else { /* a missing root: its own certified disc */
            fprintf(out, "%s,%s,%s,", w->re, w->im, w->radius);
        }
        /* a value left over has no true root: those columns empty */
        fprintf(out, "%ld,%s,%s,%s,%s,%s,%ld,%s,", r->digits, fiv_cert_status_name(r->status),
                r->isolated ? "yes" : "no", w ? w->re : "", w ? w->im : "", w ? w->radius : "", r->digits_exact,
                fiv_cert_dominant_name(r->dominant));
        if (mpfr_nan_p(r->solver_err)) fputs("nan", out);
        else mpfr_fprintf(out, "%.3RUe", r->solver_err);
        mpfr_fprintf(out, ",%.3RUe,%s,%ld\n", r->repr_err,
                     r->left_over ? "none" : r->disc_from == FIV_DISC_GIVEN_SET ? "given_set" : "true_root",
                     r->given >= 0 ? line[r->given] : 0L);
    }
    for (long k = 0; k < m; k++) fiv_decimal_disc_clear(&truth[k]);
    free(truth);
    return rc;
}

static void summary(const fiv_cert_t *c, long n_given, long ok_digits, double secs)
{
    long at[2][3] = {{0, 0, 0}, {0, 0, 0}};
    static const long level[3] = {15, 10, 5};
    for (long i = 0; i < c->n_rows; i++) {
        const fiv_cert_row_t *r = &c->row[i];
        if (r->status == FIV_CERT_WRONG || r->status == FIV_CERT_MISSING) continue;
        for (int k = 0; k < 3; k++) at[0][k] += r->digits >= level[k], at[1][k] += r->digits_exact >= level[k];
    }
    fprintf(stderr, "fiv certify: %ld given %s against the %ld %s of %s", n_given, cli_plural(n_given, "root", "roots"),
            c->truth.n, cli_plural(c->truth.n, "root", "roots"), c->given_what);
    if (c->have_exact) fprintf(stderr, " and the %ld of the exact model", c->exact.n);
    fprintf(stderr, ": right to >= 15 digits %ld, >= 10 %ld, >= 5 %ld", at[0][0], at[0][1], at[0][2]);
    if (c->have_exact) fprintf(stderr, " (exact model: %ld, %ld, %ld)", at[1][0], at[1][1], at[1][2]);
    fprintf(stderr, "; %ld ok, %ld cluster, %ld wrong, %ld missing", c->ok, c->cluster, c->wrong, c->missing);
    if (c->truth_uncertified)
        fprintf(stderr, "; %ld true %s not certified", c->truth_uncertified, cli_plural(c->truth_uncertified, "root", "roots"));
    fprintf(stderr, "; ok needs %ld %s; %s; %.3f s\n", ok_digits, cli_plural(ok_digits, "digit", "digits"),
            c->given_set_discs ? "the given set's own inclusion discs computed (one value per root)"
                               : "no inclusion discs of the given set (count differs from the degree)", secs);
}

int cli_certify_print(const fiv_cert_t *c, const fiv_given_roots_t *g, long var_log2, const fiv_cert_opts_t *co,
                      double secs, fiv_err_t *err, int *status)
{
    cli_out_t out;
    cli_out_open(&out);
    int rc = print_rows(out.f, c, g->line, co->max_digits);
    if (rc) {
        cli_out_discard(&out);
        return fiv_err_set(err, rc, "out of memory writing %ld rows", c->n_rows);
    }
    if ((rc = cli_out_commit(&out, err))) return rc;
    summary(c, g->n, co->ok_digits, secs);
    cli_certify_scaled_hint(stderr, c, g, var_log2);
    *status = c->ok == c->n_rows && c->truth_uncertified == 0 ? EXIT_CERTIFIED : EXIT_UNCERTIFIED;
    return FIV_OK;
}
