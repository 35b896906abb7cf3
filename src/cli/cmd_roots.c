/* fiv roots: every root of a model's characteristic polynomial or of a polynomial file, certified.
 * --descending: the --poly coefficient file lists the highest power first (numpy's order). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fiv/constants.h"
#include "fiv/charpoly.h"
#include "fiv/evaluator.h"
#include "fiv/eval_poly.h"
#include "fiv/gsl_roots.h"
#include "fiv/polyio.h"
#include "fiv/sources.h"
#include "fiv/stability.h"

typedef enum { METHOD_ABERTH, METHOD_DOUBLE, METHOD_GSL, METHOD_MODAL, METHOD_AUTO } method_t;

/* GSL's roots of the polynomial (fiv/gsl_roots.h), its coefficients taken at 128 bits. */
static int gsl_roots(fiv_gsl_roots_t *g, const fiv_coef_source_t *src, fiv_err_t *err)
{
    fiv_cpoly_t c;
    int rc = src->get(src->ctx, &c, 128, err);
    if (rc) return rc;
    rc = fiv_gsl_roots(g, &c, err);
    fiv_cpoly_clear(&c);
    if (rc) { /* the method named in the message */
        char why[sizeof err->msg];
        snprintf(why, sizeof why, "%s", err->msg);
        fiv_err_set(err, rc, "--method gsl: %s", why);
    }
    return rc;
}

static const char *const method_name[] = {"aberth", "double", "gsl", "modal", "auto"};

int cmd_roots(int argc, char **argv)
{
    cli_model_opts_t mo;
    cli_model_opts_default(&mo);
    fiv_err_t err;
    int rc = FIV_EINPUT;
    const char *poly_path = NULL;
    long digits = 16;
    method_t method = METHOD_AUTO;
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    int model_opts = 0, prec_double = 0, certify = 0, order = FIV_POLY_ASCENDING;
    for (int i = 1; i < argc; i++) {
        int r = cli_model_opt(&mo, argc, argv, &i, &err);
        if (r < 0) goto bad;
        if (r > 0) { model_opts = 1; continue; }
        const char *v;
        if (!strcmp(argv[i], "--poly")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            poly_path = v;
        } else if (!strcmp(argv[i], "--digits")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (cli_parse_long(&digits, "--digits", v, 1, 100000, &err)) goto bad;
        } else if (!strcmp(argv[i], "--method")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (!strcmp(v, "aberth")) method = METHOD_ABERTH;
            else if (!strcmp(v, "auto")) method = METHOD_AUTO;
            else if (!strcmp(v, "double")) method = METHOD_DOUBLE;
            else if (!strcmp(v, "gsl")) method = METHOD_GSL;
            else if (!strcmp(v, "modal")) method = METHOD_MODAL;
            else {
                fiv_err_set(&err, FIV_EINPUT, "--method: unknown '%.40s' (expected auto, aberth, modal, double or gsl)", v);
                goto bad;
            }
        } else if (!strcmp(argv[i], "--prec")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (strcmp(v, "double")) {
                fiv_err_set(&err, FIV_EINPUT, "--prec: roots take 'double' (the precision is otherwise adaptive)");
                goto bad;
            }
            prec_double = 1;
        } else if (!strcmp(argv[i], "--descending")) {
            order = FIV_POLY_DESCENDING;
        } else if (!strcmp(argv[i], "--certify")) {
            certify = 1;
        } else if (!strcmp(argv[i], "--goal")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            if (!strcmp(v, "isolate")) ro.goal = FIV_GOAL_ISOLATE;
            else if (strcmp(v, "digits")) {
                fiv_err_set(&err, FIV_EINPUT, "--goal: unknown '%s' (expected digits or isolate)", v);
                goto bad;
            }
        } else {
            fiv_err_set(&err, FIV_EINPUT, "unknown option '%.60s'", argv[i]);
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
    if (poly_path && method == METHOD_MODAL) {
        fiv_err_set(&err, FIV_EINPUT, "--method modal evaluates a model's modal form: it takes model options, not --poly");
        goto bad;
    }
    if (prec_double && (method == METHOD_ABERTH || method == METHOD_AUTO)) method = METHOD_DOUBLE;
    if (poly_path && method == METHOD_AUTO) method = METHOD_ABERTH;
    const char *method_label = NULL; /* the summary's name for the method: why, when auto chose it */
    char label_buf[160];
    fiv_model_source_t ms;
    if (certify && method != METHOD_DOUBLE && method != METHOD_GSL) {
        fiv_err_set(&err, FIV_EINPUT, "--certify judges double-precision results: use it with --method double or gsl");
        goto bad;
    }
    ro.digits = digits;
    ro.want_cond = 1;
    if (method == METHOD_DOUBLE || prec_double) ro.double_only = 1;

    if ((double)digits * FIV_LOG2_10 + 64 > (double)fiv_roots_prec_cap(&ro, 1))
        fprintf(stderr, "fiv roots: --digits %ld needs more than the precision cap of %ld bits (about %ld digits): "
                        "roots that cannot reach it are reported uncertified\n",
                digits, (long)fiv_roots_prec_cap(&ro, 1), (long)((double)fiv_roots_prec_cap(&ro, 1) / FIV_LOG2_10));
    clock_t t0 = clock();
    fiv_model_t m;
    fiv_qpoly_t q;
    fiv_coef_source_t src;
    long var_log2 = 0;
    fiv_eval_t ev;
    memset(&ev, 0, sizeof ev);
    if (poly_path) {
        if (fiv_poly_read_order(&q, poly_path, order, &err)) goto bad;
        fiv_qpoly_source_init(&src, &q);
        var_log2 = q.var_log2;
        rc = fiv_eval_poly_init(&ev, &src, &err);
    } else {
        if (cli_model_build(&m, &mo, &err)) goto bad;
        /* the library chooses for auto; double and gsl judge double results on the expansion */
        fiv_eval_kind_t kind = method == METHOD_AUTO ? FIV_EVAL_AUTO : method == METHOD_MODAL ? FIV_EVAL_MODAL
                                                                                             : FIV_EVAL_EXPANDED, got;
        const char *why = NULL;
        rc = fiv_eval_model_init(&ev, &m, mo.f, kind, &got, &why, &err);
        if (method == METHOD_AUTO) {
            method = got == FIV_EVAL_MODAL ? METHOD_MODAL : METHOD_ABERTH;
            snprintf(label_buf, sizeof label_buf, "%s, %s", fiv_eval_kind_name(got), why);
            method_label = label_buf;
        }
        if (!rc && method == METHOD_GSL) rc = fiv_model_source_init(&ms, &src, &m, mo.f, &err);
    }
    fiv_roots_t res;
    fiv_gsl_roots_t gsl = {0};
    if (!rc && method == METHOD_GSL) {
        rc = gsl_roots(&gsl, &src, &err);
        if (!rc && gsl.n - gsl.zero_roots != ev.degree)
            rc = fiv_err_set(&err, FIV_ENUM, "--method gsl: GSL deflated %ld zero roots, the evaluator %ld",
                             gsl.zero_roots, ev.zero_roots);
    }
    /* GSL's approximations judged as they are, against the exact polynomial; its nonzero roots come
     * first, the exact zeros are the engine's */
    if (!rc) rc = method == METHOD_GSL ? fiv_roots_validate(&res, &ev, gsl.z, gsl.n - gsl.zero_roots, 0, &ro, &err)
                                       : fiv_roots_find(&res, &ev, &ro, &err);
    int status = EXIT_BAD_INPUT;
    if (!rc && certify) { /* the double results, judged by fiv certify: as given and for the exact model */
        fiv_given_roots_t g;
        g.n = res.n;
        g.z = malloc(sizeof(mpc_t) * (size_t)(res.n + 1));
        g.line = calloc((size_t)(res.n + 1), sizeof(long));
        for (long i = 0; i < res.n; i++) {
            /* GSL's values as it returned them; the double Aberth's as it computed them (approx: for a
             * cluster member its own value, not the cluster's centre) */
            mpc_init2(g.z[i], 53);
            mpc_set(g.z[i], i < gsl.n ? gsl.z[i] : res.r[i].approx, MPC_RNDNN);
            mpc_mul_2si(g.z[i], g.z[i], var_log2, MPC_RNDNN);
        }
        fiv_cert_opts_t co;
        fiv_cert_opts_default(&co);
        status = cli_certify_given(&g, poly_path ? &q : NULL, poly_path ? NULL : &m, mo.f, &co, &err, &rc);
        fiv_given_roots_clear(&g);
        fiv_roots_clear(&res);
    } else if (!rc) {
        cli_out_t out;
        cli_out_open(&out);
        fiv_modal_d_t md;
        if (!poly_path) fiv_modal_d_init(&md, &m, mo.f);
        cli_print_opts_t po = {digits, var_log2, poly_path ? NULL : &md, method == METHOD_DOUBLE || method == METHOD_GSL,
                               poly_path ? fiv_qpoly_axis_symmetric(&q) : fiv_model_axis_symmetric(&m, mo.f)};
        cli_root_counts_t k;
        rc = cli_print_roots(out.f, &res, &po, &k, &status);
        if (!poly_path) fiv_modal_d_clear(&md);
        if (rc) {
            cli_out_discard(&out);
            fiv_err_set(&err, rc, "out of memory writing %ld roots", res.n);
        } else if (!(rc = cli_out_commit(&out, &err))) {
            fprintf(stderr, "fiv roots: %ld roots of %s (method %s); %ld ok, %ld cluster, %ld uncertified "
                            "at %ld digits; %ld unstable, %ld marginal, %ld stable (from the printed discs",
                    res.n, ev.what, method_label ? method_label : method_name[method], k.ok, k.cluster,
                    k.uncertified, digits, k.unstable, k.marginal, k.stable);
            if (po.axis_symmetric) fprintf(stderr, "; %ld proven on the imaginary axis, p(-s) = +-p(s)", k.on_axis);
            if (gsl.underflowed)
                fprintf(stderr, "; %ld of GSL's scaled coefficients underflowed to 0 in double", gsl.underflowed);
            fprintf(stderr, "); precision up to %ld bits%s; %.3f s\n", (long)res.prec_max,
                    ro.double_only ? " (double-precision roots; their discs certified)" : "",
                    (double)(clock() - t0) / CLOCKS_PER_SEC);
        }
        fiv_roots_clear(&res);
    }
    if (gsl.z) fiv_gsl_roots_clear(&gsl);
    fiv_eval_clear(&ev);
    if (poly_path) fiv_qpoly_clear(&q);
    else fiv_model_clear(&m);
    if (rc) goto bad;
    return status;
bad:
    fprintf(stderr, "fiv roots: %s\n", err.msg);
    return rc == FIV_ENUM ? EXIT_UNCERTIFIED : EXIT_BAD_INPUT;
}
