/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv poly: the characteristic polynomial in coef or MPSolve format. */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fiv/charpoly.h"
#include "fiv/gsl_roots.h"

/* The power-of-two scaling t = s / 2^M that makes the exponents of the nonzero coefficients
 * q_k = c_k 2^(M k) span the least range (gsl_roots.h). -1 when out of memory. */
static int best_scaling(long *M, const fiv_xpoly_t *x)
{
    long *e = malloc(sizeof(long) * (size_t)(x->degree + 1));
    if (!e) return -1;
    for (long k = 0; k <= x->degree; k++) e[k] = x->mant[k] == 0 ? LONG_MIN : x->exp2[k];
    *M = fiv_balance_exponent(e, x->degree);
    free(e);
    return 0;
}

static int write_double(FILE *out, const fiv_xpoly_t *x, int mpsolve)
{
    const char *cm = mpsolve ? "!" : "#";
    int fits = 1;
    double worst = 0, bound = 0;
    for (long k = 0; k <= x->degree; k++) {
        if (x->mant[k] != 0 && (x->exp2[k] > 1023 || x->exp2[k] < -1021)) fits = 0;
        if (x->relerr[k] > worst) worst = x->relerr[k];
        if (x->relerr_bound[k] > bound) bound = x->relerr_bound[k];
    }
    fprintf(out, "%s precision: double (IEEE 53-bit rounding on every operation, exponent unbounded)\n", cm);
    fprintf(out, "%s componentwise relative error against a faithful 128-bit expansion: max %.3e "
                 "(a priori bound %.3e)\n", cm, worst, bound);
    long M = 0, F = 0, under = 0;
    if (!fits) {
        if (best_scaling(&M, x)) return FIV_ENOMEM;
        F = LONG_MIN;
        for (long k = 0; k <= x->degree; k++)
            if (x->mant[k] != 0 && x->exp2[k] + M * k > F) F = x->exp2[k] + M * k;
        for (long k = 0; k <= x->degree; k++)
            if (x->mant[k] != 0 && x->exp2[k] + M * k - F < -1074) under++;
        fprintf(out, "%s variable: t = s / 2^%ld (w_ref = 2^%ld = %.17g 1/s)\n", cm, M, M, ldexp(1.0, (int)M));
        fprintf(out, "%s scale: p(s) = 2^%ld * sum_k q_k t^k (the coefficients of p(s) overflow a double)\n",
                cm, F);
        if (under)
            fprintf(out, "%s %ld coefficients are below double's range in this scaling and are written as 0\n",
                    cm, under);
    }
    if (mpsolve)
        fprintf(out, "Degree = %ld;\nReal;\nPrecision = 16;\nMonomial;\n", x->degree);
    else
        fprintf(out, "# coefficients: %s, ascending powers, one per line\n", fits ? "p(s)" : "q_k of t");
    for (long k = 0; k <= x->degree; k++) {
        double v = x->mant[k] == 0 ? 0.0 : ldexp(x->mant[k], (int)(x->exp2[k] + M * k - F));
        fprintf(out, "%.17g\n", v);
    }
    return FIV_OK;
}

static void write_mp(FILE *out, const fiv_mpoly_t *p, const fiv_charpoly_info_t *info, int mpsolve)
{
    const char *cm = mpsolve ? "!" : "#";
    size_t digits = mpfr_get_str_ndigits(10, p->prec);
    fprintf(out, "%s precision: %ld bits, faithful (each coefficient within one unit in the last place; "
                 "expansion ran at %ld bits)\n", cm, (long)p->prec, (long)info->work_prec);
    if (mpsolve)
        fprintf(out, "Degree = %ld;\nReal;\nPrecision = %zu;\nMonomial;\n", p->degree, digits);
    else
        fprintf(out, "# coefficients: p(s), ascending powers, one per line, %zu significant digits\n", digits);
    for (long k = 0; k <= p->degree; k++) {
        if (mpfr_zero_p(p->c[k])) fputs("0\n", out);
        else mpfr_fprintf(out, "%.*Re\n", (int)digits - 1, p->c[k]);
    }
}

typedef struct {
    cli_model_opts_t mo;
    const char *prec; /* BITS or double */
    int mpsolve;
} poly_args_t;

static void defaults(void *p)
{
    poly_args_t *a = p;
    a->prec = "256";
}

static const char *const formats[] = {"coef", "mpsolve", NULL};

#define A(field) offsetof(poly_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "prec", .metavar = "BITS", .kind = CLI_TEXT, .offset = A(prec), .def = "256",
     .domain = "2..1048576, or double",
     .help = "BITS: every coefficient faithful to BITS bits (the expansion redone with more guard bits until its error "
             "bound says so); double: the same expansion in IEEE double rounding with an unbounded exponent, its "
             "measured error stated, written in t = s / 2^M when the coefficients overflow a double"},
    {.name = "format", .metavar = "F", .kind = CLI_CHOICE, .offset = A(mpsolve), .choices = formats, .def = "coef",
     .help = "coef: '#' lines stating the model, then one coefficient per line, ascending powers; mpsolve: a dense "
             "real MPSolve input file"},
    {0}};

static int run(void *args)
{
    poly_args_t *a = args;
    cli_model_opts_t mo = a->mo;
    fiv_err_t err;
    long prec = 256;
    int dbl = !strcmp(a->prec, "double"), mpsolve = a->mpsolve;
    if (!dbl && cli_parse_long(&prec, "--prec", a->prec, 2, 1L << 20, &err)) goto bad;
    fiv_model_t m;
    if (cli_model_build(&m, &mo, &err)) goto bad;
    cli_out_t out;
    cli_out_open(&out);
    const char *cm = mpsolve ? "!" : "#";
    /* epsN0 = 0: E1 = D, and the library writes p_D (E1 P^2 would only add the factor P) */
    int e1_is_d = mo.f == FIV_FUNC_E1 && m.c.epsN0.d == 0;
    const char *factor = mo.f == FIV_FUNC_D || e1_is_d ? "D(s) P(s)" : mo.f == FIV_FUNC_E2 ? "E2(s) P(s)"
                       : m.reduced_poles ? "E1(s) P(s) Q(s)" : "E1(s) P(s)^2";
    fprintf(out.f, "%s fiv poly: p_%s(s) = %s, s = i omega (1/s); P = prod_j (s^2 + 2 zeta_j w_j s + w_j^2)%s%s\n",
            cm, e1_is_d ? "D" : fiv_func_name(mo.f), factor,
            mo.f == FIV_FUNC_E1 && m.reduced_poles && !e1_is_d
                ? ", Q = prod of den_j over modes with a11 a22 != a12^2 (their double poles)" : "",
            e1_is_d ? "; --function E1 with epsN0 = 0: E1 = D, so p_D is written (E1 P^2 = p_D P adds only the "
                      "uncoupled poles), degree 2N or 2N - 2 (rigid contact)" : "");
    char prefix[4];
    snprintf(prefix, sizeof prefix, "%s ", cm);
    cli_model_describe(out.f, prefix, &m, &mo);
    fiv_mpoly_t p;
    fiv_charpoly_info_t info;
    int rc = fiv_charpoly_mp(&p, &m, mo.f, dbl ? 64 : (mpfr_prec_t)prec, &info, &err);
    if (rc) {
        cli_out_discard(&out);
        fiv_model_clear(&m);
        goto bad;
    }
    fprintf(out.f, "%s degree: %ld (closed form %ld", cm, p.degree, fiv_charpoly_degree(&m, mo.f));
    if (info.trimmed) fprintf(out.f, "; %ld vanishing leading coefficients trimmed", info.trimmed);
    if (info.zeroed) fprintf(out.f, "; %ld coefficients cancel to zero", info.zeroed);
    fprintf(out.f, ")\n");
    if (dbl) {
        fiv_xpoly_t x;
        rc = fiv_charpoly_double(&x, &m, mo.f, &err);
        if (!rc) {
            if (write_double(out.f, &x, mpsolve)) rc = fiv_err_set(&err, FIV_ENOMEM, "out of memory");
            fiv_xpoly_clear(&x);
        }
    } else {
        write_mp(out.f, &p, &info, mpsolve);
    }
    fiv_mpoly_clear(&p);
    fiv_model_clear(&m);
    if (rc) {
        cli_out_discard(&out);
        goto bad;
    }
    if (cli_out_commit(&out, &err)) goto bad;
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv poly: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_poly = {
    .name = "poly",
    .summary = "write the characteristic polynomial p_D, p_E1 or p_E2 of a model",
    .usage = "[model options] [--prec BITS|double] [--format coef|mpsolve]",
    .about = "Writes p_D = D P, p_E1 = E1 P^2 or p_E2 = E2 P (P the monic product of the modes' den_j) in ascending "
             "powers of s = i omega, exactly: not rescaled or normalised (where double cannot hold them, in the "
             "scaled variable t = s / 2^M, M stated).",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(poly_args_t),
    .defaults = defaults,
    .run = run,
};
