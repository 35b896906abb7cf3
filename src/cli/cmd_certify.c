/* fiv certify (--poly FILE | [model options]) --roots FILE [--digits N] [--ok-digits K]
 * judges another program's roots against certified roots, both of the polynomial as that program saw
 * it (a file's exact decimals; from a model, its coefficients rounded to double as `fiv poly --prec
 * double` writes them) and of the exact model (from a file: the file itself). --digits N: the most
 * correct digits reported (default 17, all a double holds; the true roots are certified to N + 5);
 * --ok-digits K: the digits a root needs to be ok (default 6). Verdicts: see fiv/certify.h.
 * CSV columns: re,im (the value as given; for a missing root, the root), radius (certified disc
 * around it), correct_digits, status (ok, cluster, wrong, missing), isolated, true_re, true_im,
 * true_radius (the matched root of the polynomial as given), correct_digits_exact_model,
 * dominant_error (solver or representation), solver_error, representation_error (relative),
 * disc_from (given_set: the given values' own inclusion discs; true_root: reaching the true root),
 * line (of the roots file; 0 for a missing root). Rows: the given values in file order, then the
 * missing roots. Exit 0 when every row is ok, 1 otherwise, 2 for bad input.
 * --descending: the --poly coefficient file lists the highest power first (numpy's order). "-" for
 * --poly, --model or --roots reads standard input (one of them only). */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fiv/certify.h"
#include "fiv/charpoly.h"
#include "fiv/decimal.h"
#include "fiv/evaluator.h"
#include "fiv/eval_poly.h"
#include "fiv/polyio.h"
#include "fiv/rootsfile.h"
#include "fiv/sources.h"

/* The model's double expansion (what `fiv poly --prec double` writes, exponent unbounded) as exact
 * 53-bit values: the polynomial a double-precision program is given. */
static int double_rounded(fiv_cpoly_t *out, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_xpoly_t x;
    int rc = fiv_charpoly_double(&x, m, f, err);
    if (rc) return rc;
    fiv_cpoly_init(out, x.degree, 53);
    for (long k = 0; k <= x.degree; k++) {
        mpc_set_d(out->c[k], x.mant[k], MPC_RNDNN);
        mpc_mul_2si(out->c[k], out->c[k], x.exp2[k], MPC_RNDNN);
    }
    out->is_real = 1;
    out->coef_relerr = 0;
    fiv_xpoly_clear(&x);
    return FIV_OK;
}

/* The rows: a given value printed with every digit its precision holds (it reads back as given), its
 * radius covering that printing; the true roots (and a missing row's root) as certified discs printed
 * (fiv/decimal.h), to the digits they are certified to. */
static int print_rows(FILE *out, const fiv_cert_t *c, const fiv_given_roots_t *g, long max_digits)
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
        const fiv_decimal_disc_t *w = &truth[r->truth];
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
        fprintf(out, "%ld,%s,%s,%s,%s,%s,%ld,%s,", r->digits, fiv_cert_status_name(r->status),
                r->isolated ? "yes" : "no", w->re, w->im, w->radius, r->digits_exact,
                fiv_cert_dominant_name(r->dominant));
        if (mpfr_nan_p(r->solver_err)) fputs("nan", out);
        else mpfr_fprintf(out, "%.3RUe", r->solver_err);
        mpfr_fprintf(out, ",%.3RUe,%s,%ld\n", r->repr_err,
                     r->disc_from == FIV_DISC_GIVEN_SET ? "given_set" : "true_root",
                     r->given >= 0 ? g->line[r->given] : 0L);
    }
    for (long k = 0; k < m; k++) fiv_decimal_disc_clear(&truth[k]);
    free(truth);
    return rc;
}

/* Roots of a file in t = s / 2^M: the given values (in s) are scaled exactly into t before, and
 * every result back into s after. */
static void scale_given(fiv_given_roots_t *g, long e)
{
    for (long i = 0; i < g->n; i++) mpc_mul_2si(g->z[i], g->z[i], e, MPC_RNDNN);
}

static void scale_roots(fiv_roots_t *r, long e)
{
    for (long i = 0; i < r->n; i++) {
        mpc_mul_2si(r->r[i].z, r->r[i].z, e, MPC_RNDNN);
        mpfr_mul_2si(r->r[i].radius, r->r[i].radius, e, MPFR_RNDU);
    }
}

static void scale_results(fiv_cert_t *c, long e)
{
    for (long i = 0; i < c->n_rows; i++) {
        mpc_mul_2si(c->row[i].z, c->row[i].z, e, MPC_RNDNN);
        mpfr_mul_2si(c->row[i].radius, c->row[i].radius, e, MPFR_RNDU);
    }
    scale_roots(&c->truth, e);
    scale_roots(&c->exact, e);
}

static void summary(const fiv_cert_t *c, long n_given, const char *given_what, int have_exact, long ok_digits,
                    double secs)
{
    long at[2][3] = {{0, 0, 0}, {0, 0, 0}};
    static const long level[3] = {15, 10, 5};
    for (long i = 0; i < c->n_rows; i++) {
        const fiv_cert_row_t *r = &c->row[i];
        if (r->status == FIV_CERT_WRONG || r->status == FIV_CERT_MISSING) continue;
        for (int k = 0; k < 3; k++) at[0][k] += r->digits >= level[k], at[1][k] += r->digits_exact >= level[k];
    }
    fprintf(stderr, "fiv certify: %ld given roots against the %ld roots of %s", n_given, c->truth.n, given_what);
    if (have_exact) fprintf(stderr, " and the %ld of the exact model", c->exact.n);
    fprintf(stderr, ": right to >= 15 digits %ld, >= 10 %ld, >= 5 %ld", at[0][0], at[0][1], at[0][2]);
    if (have_exact)
        fprintf(stderr, " (exact model: %ld, %ld, %ld)", at[1][0], at[1][1], at[1][2]);
    fprintf(stderr, "; %ld ok, %ld cluster, %ld wrong, %ld missing", c->ok, c->cluster, c->wrong, c->missing);
    if (c->truth_uncertified) fprintf(stderr, "; %ld true roots not certified", c->truth_uncertified);
    fprintf(stderr, "; ok needs %ld digits; %s; %.3f s\n", ok_digits,
            c->given_set_discs ? "the given set's own inclusion discs computed (one value per root)"
                               : "no inclusion discs of the given set (count differs from the degree)", secs);
}

/* The polynomial as given and, from a model, the exact model; each evaluator refers into this struct,
 * which therefore stays where it is until closed. The file's polynomial or the model is the caller's. */
typedef struct {
    fiv_fixed_source_t fs;
    int have_fs;
    fiv_coef_source_t src_given;
    fiv_eval_t ev_given, ev_exact;   /* the exact model's: the library's choice (evaluator.h) */
    int have_exact;
    long var_log2;
} polys_t;

static int polys_open(polys_t *p, const fiv_qpoly_t *q, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    memset(p, 0, sizeof *p);
    int rc;
    if (q) { /* a file's decimals are exact: the polynomial as given is the exact one */
        fiv_qpoly_source_init(&p->src_given, q);
        p->var_log2 = q->var_log2;
        return fiv_eval_poly_init(&p->ev_given, &p->src_given, err);
    }
    fiv_cpoly_t dbl;
    if ((rc = double_rounded(&dbl, m, f, err))) return rc;
    fiv_fixed_source_init(&p->fs, &p->src_given, &dbl, "the model's coefficients rounded to double");
    p->have_fs = 1;
    fiv_cpoly_clear(&dbl);
    if ((rc = fiv_eval_poly_init(&p->ev_given, &p->src_given, err))) return rc;
    if ((rc = fiv_eval_model_init(&p->ev_exact, m, f, FIV_EVAL_AUTO, NULL, NULL, err))) return rc;
    p->have_exact = 1;
    return FIV_OK;
}

static void polys_close(polys_t *p)
{
    fiv_eval_clear(&p->ev_given);
    fiv_eval_clear(&p->ev_exact);
    if (p->have_fs) fiv_fixed_source_clear(&p->fs);
}

int cli_certify_given(const fiv_given_roots_t *gin, const fiv_qpoly_t *q, const fiv_model_t *m, fiv_func_t f,
                      const fiv_cert_opts_t *co, fiv_err_t *err, int *rc_out)
{
    clock_t t0 = clock();
    fiv_given_roots_t g = *gin; /* scaled in place and back: the values are the caller's */
    polys_t p;
    int status = EXIT_BAD_INPUT;
    int rc = polys_open(&p, q, m, f, err);
    if (!rc) {
        fiv_cert_t c;
        scale_given(&g, -p.var_log2);
        rc = fiv_certify(&c, &p.ev_given, p.have_exact ? &p.ev_exact : NULL, g.z, g.n, co, err);
        scale_given(&g, p.var_log2);
        if (!rc) {
            scale_results(&c, p.var_log2);
            cli_out_t out;
            cli_out_open(&out);
            if ((rc = print_rows(out.f, &c, &g, co->max_digits))) {
                cli_out_discard(&out);
                fiv_err_set(err, rc, "out of memory writing %ld rows", c.n_rows);
            } else if (!(rc = cli_out_commit(&out, err))) {
                summary(&c, g.n, p.ev_given.what, p.have_exact, co->ok_digits,
                        (double)(clock() - t0) / CLOCKS_PER_SEC);
                cli_certify_scaled_hint(stderr, &c, &g, p.var_log2);
                status = c.ok == c.n_rows && c.truth_uncertified == 0 ? EXIT_CERTIFIED : EXIT_UNCERTIFIED;
            }
            fiv_cert_clear(&c);
        }
    }
    polys_close(&p);
    *rc_out = rc;
    return status;
}

int cmd_certify(int argc, char **argv)
{
    cli_model_opts_t mo;
    cli_model_opts_default(&mo);
    fiv_err_t err;
    int rc = FIV_EINPUT;
    const char *poly_path = NULL, *roots_path = NULL;
    fiv_cert_opts_t co;
    fiv_cert_opts_default(&co);
    int model_opts = 0, ok_given = 0, order = FIV_POLY_ASCENDING;
    for (int i = 1; i < argc; i++) {
        int r = cli_model_opt(&mo, argc, argv, &i, &err);
        if (r < 0) goto bad;
        if (r > 0) { model_opts = 1; continue; }
        const char *v;
        if (!strcmp(argv[i], "--poly") || !strcmp(argv[i], "--roots")) {
            int is_poly = argv[i][2] == 'p';
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            *(is_poly ? &poly_path : &roots_path) = v;
        } else if (!strcmp(argv[i], "--descending")) {
            order = FIV_POLY_DESCENDING;
        } else if (!strcmp(argv[i], "--digits")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (cli_parse_long(&co.max_digits, "--digits", v, 1, 100000, &err)) goto bad;
        } else if (!strcmp(argv[i], "--ok-digits")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (cli_parse_long(&co.ok_digits, "--ok-digits", v, 1, 100000, &err)) goto bad;
            ok_given = 1;
        } else {
            fiv_err_set(&err, FIV_EINPUT, "certify: unknown option '%s'", argv[i]);
            goto bad;
        }
    }
    if (poly_path && model_opts) {
        fiv_err_set(&err, FIV_EINPUT, "--poly cannot be combined with model options");
        goto bad;
    }
    if (order == FIV_POLY_DESCENDING && !poly_path) {
        fiv_err_set(&err, FIV_EINPUT, "--descending gives the order of a --poly coefficient file: there is no --poly");
        goto bad;
    }
    if (co.ok_digits > co.max_digits) {
        if (ok_given) {
            fiv_err_set(&err, FIV_EINPUT, "--ok-digits: %ld is more than the %ld digits judged (--digits)",
                        co.ok_digits, co.max_digits);
            goto bad;
        }
        co.ok_digits = co.max_digits;
    }
    if (!roots_path) {
        fiv_err_set(&err, FIV_EINPUT, "--roots FILE is required (the roots to certify)");
        goto bad;
    }
    const char *in_name = poly_path ? "--poly" : "--model", *in_path = poly_path ? poly_path : mo.model_path;
    if (!strcmp(roots_path, "-") && in_path && !strcmp(in_path, "-")) {
        fiv_err_set(&err, FIV_EINPUT, "--roots - and %s -: standard input can be read by one of them only", in_name);
        goto bad;
    }

    fiv_given_roots_t g;
    if ((rc = fiv_given_roots_read(&g, roots_path, &err))) goto bad;
    fiv_qpoly_t q;
    fiv_model_t m;
    int status = EXIT_BAD_INPUT;
    if (!(rc = poly_path ? fiv_poly_read_order(&q, poly_path, order, &err) : cli_model_build(&m, &mo, &err))) {
        status = cli_certify_given(&g, poly_path ? &q : NULL, poly_path ? NULL : &m, mo.f, &co, &err, &rc);
        if (poly_path) fiv_qpoly_clear(&q);
        else fiv_model_clear(&m);
    }
    fiv_given_roots_clear(&g);
    if (rc) goto bad;
    return status;
bad:
    fprintf(stderr, "fiv certify: %s\n", err.msg);
    return rc == FIV_ENUM ? EXIT_UNCERTIFIED : EXIT_BAD_INPUT;
}
