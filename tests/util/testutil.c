/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"
#include "fiv/evaluator.h"
#include "fiv/solve.h" /* fiv_roots_of_model */

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fiv/eval_poly.h"
#include "fiv/sources.h"

void fiv_test_begin(fiv_test_t *t, const char *name)
{
    const char *env = getenv("FIV_TEST_SEED");
    t->name = name;
    t->checks = 0;
    t->failures = 0;
    t->seed = env ? strtoul(env, NULL, 10) : 20261214UL;
    t->rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(t->rng, t->seed);
}

int fiv_test_end(fiv_test_t *t)
{
    printf("%s: %ld passed, %ld failed\n", t->name, t->checks - t->failures, t->failures);
    if (t->failures) printf("%s: seed %lu (set FIV_TEST_SEED to reproduce)\n", t->name, t->seed);
    gsl_rng_free(t->rng);
    return t->failures ? 1 : 0;
}

int fiv_test_skip(fiv_test_t *t, const char *why)
{
    printf("%s: skipped: %s\n", t->name, why);
    gsl_rng_free(t->rng);
    return 77;
}

double fiv_test_uniform(fiv_test_t *t, double lo, double hi)
{
    return lo + (hi - lo) * gsl_rng_uniform(t->rng);
}

double fiv_test_loguniform(fiv_test_t *t, double lo, double hi)
{
    return exp(fiv_test_uniform(t, log(lo), log(hi)));
}

long fiv_test_int(fiv_test_t *t, long lo, long hi)
{
    return lo + (long)gsl_rng_uniform_int(t->rng, (unsigned long)(hi - lo + 1));
}

int fiv_test_shared(char *buf, size_t size, const char *sub)
{
    struct stat st;
    snprintf(buf, size, "%s/%s", FIV_SHARED_DIR, sub);
    return stat(buf, &st) == 0 && S_ISDIR(st.st_mode);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return strdup("");
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    size_t got = fread(s, 1, (size_t)n, f);
    s[got] = '\0';
    fclose(f);
    return s;
}

int fiv_test_run(const char *cmd, char **out, char **err)
{
    char o[] = "/tmp/fivtest_outXXXXXX", e[] = "/tmp/fivtest_errXXXXXX";
    int fo = mkstemp(o), fe = mkstemp(e);
    if (fo < 0 || fe < 0) return -1;
    close(fo);
    close(fe);
    size_t len = strlen(cmd) + strlen(o) + strlen(e) + 32;
    char *full = malloc(len);
    snprintf(full, len, "%s >%s 2>%s", cmd, o, e);
    int rc = system(full);
    free(full);
    if (out) *out = slurp(o);
    if (err) *err = slurp(e);
    remove(o);
    remove(e);
    if (rc == -1 || !WIFEXITED(rc)) return -1;
    return WEXITSTATUS(rc);
}

void fiv_test_random_model(fiv_test_t *t, fiv_model_t *m, long n, int kn_inf, int kt_inf, int eps_zero)
{
    fiv_table_t tab;
    tab.n = (size_t)n;
    tab.modes = calloc((size_t)n, sizeof(fiv_mode_t));
    for (long j = 0; j < n; j++) {
        fiv_mode_t *md = &tab.modes[j];
        md->sub = j % 3 ? FIV_DISC : FIV_PIN;
        md->number = (int)j + 1;
        snprintf(md->subsystem, sizeof md->subsystem, "%s", md->sub == FIV_PIN ? "pin" : "disc");
        snprintf(md->name, sizeof md->name, "%s%d", md->subsystem, (int)(j + 1));
        fiv_num_from_double(&md->f_hz, fiv_test_loguniform(t, 20, 15000));
        fiv_num_from_double(&md->a11, fiv_test_uniform(t, 0.05, 9));
        fiv_num_from_double(&md->a12, fiv_test_uniform(t, -15, 15));
        fiv_num_from_double(&md->a22, fiv_test_uniform(t, 0.01, 60));
        fiv_num_from_double(&md->zeta, fiv_test_uniform(t, 0, 0.02));
        md->has_zeta = 1;
    }
    fiv_contact_t c;
    fiv_contact_default(&c);
    double mu = fiv_test_uniform(t, 0.3, 0.7) * (gsl_rng_uniform(t->rng) < 0.5 ? -1 : 1);
    fiv_num_from_double(&c.mu, mu);
    if (kn_inf) fiv_num_from_double(&c.kn, INFINITY);
    else fiv_num_from_double(&c.kn, fiv_test_loguniform(t, 1e5, 1e8));
    if (kt_inf) fiv_num_from_double(&c.kt, INFINITY);
    else fiv_num_from_double(&c.kt, fiv_test_loguniform(t, 1e5, 1e8));
    fiv_num_from_double(&c.epsN0, eps_zero ? 0.0 : fiv_test_uniform(t, 1, 30));
    fiv_err_t err;
    if (fiv_model_init(m, &tab, &c, &err)) {
        fprintf(stderr, "fiv_test_random_model: %s\n", err.msg);
        abort();
    }
    fiv_table_clear(&tab);
}

void fiv_test_table1_model(fiv_model_t *m, const char *mu, const char *kn, const char *epsN0,
                           const char *zeta)
{
    fiv_table_t tab;
    fiv_contact_t c;
    fiv_err_t err;
    fiv_contact_default(&c);
    if (fiv_table_default(&tab, &err) || fiv_num_parse(&c.mu, mu, &err) ||
        fiv_num_parse_or_inf(&c.kn, kn, &err) || fiv_num_parse_or_inf(&c.kt, kn, &err) ||
        fiv_num_parse(&c.epsN0, epsN0, &err) || fiv_num_parse(&c.zeta, zeta, &err) ||
        fiv_model_init(m, &tab, &c, &err)) {
        fprintf(stderr, "fiv_test_table1_model: %s\n", err.msg);
        abort();
    }
    fiv_table_clear(&tab);
}

void fiv_test_dense_contact(fiv_contact_t *c)
{
    fiv_contact_default(c);
    fiv_num_from_double(&c->mu, 0.5);
    fiv_num_from_double(&c->kn, 2e6);
    fiv_num_from_double(&c->kt, 2e6);
    fiv_num_from_double(&c->epsN0, 10);
}

int fiv_test_dense128_model(fiv_table_t *tb, fiv_model_t *m)
{
    return fiv_test_dense_model(tb, m, FIV_SOURCE_DIR "/tests/data/dense128_digits40.csv");
}

long fiv_test_count_ok(const fiv_roots_t *r)
{
    long ok = 0;
    for (long i = 0; i < r->n; i++) ok += r->r[i].status == FIV_ROOT_OK;
    return ok;
}

int fiv_test_dense_model(fiv_table_t *tb, fiv_model_t *m, const char *path)
{
    fiv_err_t err;
    fiv_contact_t c;
    fiv_test_dense_contact(&c);
    if (fiv_table_read(tb, path, &err)) return -1;
    if (fiv_model_init(m, tb, &c, &err)) {
        fiv_table_clear(tb);
        return -1;
    }
    return 0;
}

int fiv_test_solve_poly(fiv_roots_t *res, const fiv_cpoly_t *p, long digits, int no_fp_tier)
{
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, p, "test polynomial");
    fiv_eval_t ev;
    fiv_err_t err;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    o.no_fp_tier = no_fp_tier;
    int rc = fiv_eval_poly_init(&ev, &src, &err);
    if (!rc) {
        rc = fiv_roots_find(res, &ev, &o, &err);
        fiv_eval_clear(&ev);
    }
    if (rc) fprintf(stderr, "solve: %s\n", err.msg);
    fiv_fixed_source_clear(&fs);
    return rc;
}

int fiv_test_solve_with_reference(fiv_roots_t *r, fiv_roots_t *ref, const fiv_model_t *m, int ref_kind)
{
    fiv_err_t err;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.threads = 1;
    if (fiv_roots_of_model(r, m, FIV_FUNC_E1, FIV_EVAL_MODAL, &o, NULL, &err)) return -1;
    o.no_fp_tier = 1;
    o.digits = 24;
    if (fiv_roots_of_model(ref, m, FIV_FUNC_E1, (fiv_eval_kind_t)ref_kind, &o, NULL, &err)) {
        fiv_roots_clear(r);
        return -1;
    }
    return 0;
}

long fiv_test_discs_missing(const fiv_roots_t *r, const fiv_roots_t *ref)
{
    mpc_t d;
    mpfr_t a, best, lim;
    mpc_init2(d, 512);
    mpfr_inits2(512, a, best, lim, (mpfr_ptr)0);
    long out = 0;
    for (long i = 0; i < r->n; i++) {
        long kb = -1;
        for (long k = 0; k < ref->n; k++) {
            mpc_sub(d, r->r[i].z, ref->r[k].z, MPC_RNDNN);
            mpc_abs(a, d, MPFR_RNDD);
            if (kb < 0 || mpfr_less_p(a, best)) mpfr_set(best, a, MPFR_RNDD), kb = k;
        }
        if (kb < 0) return r->n;
        mpfr_add(lim, r->r[i].radius, ref->r[kb].radius, MPFR_RNDU);
        out += mpfr_greater_p(best, lim);
    }
    mpc_clear(d);
    mpfr_clears(a, best, lim, (mpfr_ptr)0);
    return out;
}

void fiv_test_check_discs_clear(fiv_test_t *t, fiv_roots_t *r, fiv_roots_t *ref)
{
    long outside = fiv_test_discs_missing(r, ref);
    FIV_CHECK(t, outside == 0, "every disc holds a reference root (%ld do not)", outside);
    fiv_roots_clear(r);
    fiv_roots_clear(ref);
}

void fiv_test_poly_from_roots(fiv_cpoly_t *p, const double complex *r, long n, mpfr_prec_t prec)
{
    fiv_cpoly_init(p, n, prec);
    mpc_set_ui(p->c[0], 1, MPC_RNDNN);
    mpc_t t, root;
    mpc_init2(t, prec);
    mpc_init2(root, 64);
    for (long i = 0; i < n; i++) {
        mpc_set_dc(root, r[i], MPC_RNDNN);
        for (long k = i + 1; k >= 0; k--) { /* c_k <- c_{k-1} - r c_k */
            if (k <= i) mpc_mul(t, p->c[k], root, MPC_RNDNN), mpc_neg(t, t, MPC_RNDNN);
            else mpc_set_ui(t, 0, MPC_RNDNN);
            if (k >= 1) mpc_add(t, t, p->c[k - 1], MPC_RNDNN);
            mpc_set(p->c[k], t, MPC_RNDNN);
        }
    }
    p->is_real = 1;
    for (long k = 0; k <= n; k++) p->is_real &= mpfr_zero_p(mpc_imagref(p->c[k])) != 0;
    p->coef_relerr = 0;
    mpc_clear(t);
    mpc_clear(root);
}

int fiv_test_solve_model(fiv_roots_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_roots_opts_t *o)
{
    fiv_err_t err;
    int rc = fiv_roots_of_model(r, m, f, FIV_EVAL_EXPANDED, o, NULL, &err);
    if (rc) fprintf(stderr, "fiv_test_solve_model: %s\n", err.msg);
    return rc;
}
