/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmark's polynomial set (polyset.h). Model-derived polynomials are given to every solver as
 * the same exact polynomial: the faithful 2048-bit expansion of the model (each coefficient within
 * 2^-2047 relative of the exact model's, taken as an exact dyadic rational). The methods that start
 * from the model itself (fiv model, fiv modal) solve the exact model; their roots differ from that
 * polynomial's by at most about cond * 2^-2047 relative. 512 bits were not enough: the roots of the
 * synthetic 128-mode p_E1 have condition numbers near 1e110, so a 512-bit rounding of its
 * coefficients moves them by ~1e-45, which the 64-digit comparisons would see. */
#include <complex.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "polyset.h"
#include "gen_modal.h"
#include "pol_mpsolve.h"
#include "fiv/charpoly.h"
#include "fiv/model.h"
#include "fiv/polyio.h"
#include "fiv/qpoly.h"

#define MODEL_BITS 2048

static bench_poly_t *add(bench_set_t *set, const char *name, const char *family)
{
    if (set->n == set->cap) {
        set->cap = set->cap ? 2 * set->cap : 64;
        set->p = realloc(set->p, sizeof(bench_poly_t) * (size_t)set->cap);
    }
    bench_poly_t *p = &set->p[set->n++];
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%.47s", name);
    snprintf(p->family, sizeof p->family, "%s", family);
    p->func = -1;
    return p;
}

/* p takes q (its arrays; q itself is kept as the owner). */
static void take_qpoly(bench_poly_t *p, fiv_qpoly_t *q)
{
    fiv_qpoly_t *own = malloc(sizeof *own);
    *own = *q;
    p->owner = own;
    p->degree = own->degree;
    p->is_complex = own->is_complex;
    p->re = own->re;
    p->im = own->im;
}

/* only: names or family names ("paper", "synthetic", "classic", "hostile", "peer"), comma-separated */
static int keep1(const char *only, const char *name)
{
    if (!only || !*only) return 1;
    size_t n = strlen(name);
    for (const char *s = only; *s;) {
        const char *e = strchr(s, ',');
        size_t k = e ? (size_t)(e - s) : strlen(s);
        if (k == n && !strncmp(s, name, n)) return 1;
        if (!e) break;
        s = e + 1;
    }
    return 0;
}

static const char *current_family = "";
static int keep(const char *only, const char *name)
{
    return keep1(only, name) || (only && keep1(only, current_family) && strcmp(only, ""));
}

static int model_poly(bench_set_t *set, const char *name, const char *family, const fiv_table_t *tab,
                      fiv_func_t f, const char *mu, const char *kn, const char *epsN0, const char *desc)
{
    fiv_err_t err;
    fiv_contact_t c;
    fiv_contact_default(&c);
    if (fiv_num_parse(&c.mu, mu, &err) || fiv_num_parse_or_inf(&c.kn, kn, &err) ||
        fiv_num_parse_or_inf(&c.kt, kn, &err) || fiv_num_parse(&c.epsN0, epsN0, &err) ||
        fiv_num_parse(&c.zeta, BENCH_ZETA, &err)) {
        fprintf(stderr, "fivbench: %s: %s\n", name, err.msg);
        return -1;
    }
    fiv_model_t *m = malloc(sizeof *m);
    if (fiv_model_init(m, tab, &c, &err)) {
        fprintf(stderr, "fivbench: %s: %s\n", name, err.msg);
        free(m);
        return -1;
    }
    fiv_mpoly_t mp;
    if (fiv_charpoly_mp(&mp, m, f, MODEL_BITS, NULL, &err)) {
        fprintf(stderr, "fivbench: %s: %s\n", name, err.msg);
        fiv_model_clear(m);
        free(m);
        return -1;
    }
    fiv_qpoly_t q;
    fiv_qpoly_init(&q, mp.degree, 0);
    for (long k = 0; k <= mp.degree; k++) mpfr_get_q(q.re[k], mp.c[k]);
    fiv_mpoly_clear(&mp);
    bench_poly_t *p = add(set, name, family);
    take_qpoly(p, &q);
    p->model = m;
    p->func = (int)f;
    p->modes = (long)m->table.n;
    snprintf(p->desc, sizeof p->desc, "%s", desc);
    return 0;
}

static void paper(bench_set_t *set, const char *only)
{
    fiv_table_t tab;
    fiv_err_t err;
    if (fiv_table_default(&tab, &err)) {
        fprintf(stderr, "fivbench: Table 1: %s\n", err.msg);
        return;
    }
    static const struct { const char *name; fiv_func_t f; const char *mu, *kn, *eps, *desc; } P[] = {
        {"D_cw", FIV_FUNC_D, "0.5", "inf", "0", "p_D, Table 1, mu 0.5, rigid contact (kn inf), epsN0 0"},
        {"D_acw", FIV_FUNC_D, "-0.5", "inf", "0", "p_D, Table 1, mu -0.5, rigid contact (kn inf), epsN0 0"},
        {"E1_cw", FIV_FUNC_E1, "0.5", BENCH_KN, BENCH_EPSN0, "p_E1 = E1 P^2, Table 1, mu 0.5, kn = kt = 2e6, epsN0 10"},
        {"E1_acw", FIV_FUNC_E1, "-0.5", BENCH_KN, BENCH_EPSN0, "p_E1 = E1 P^2, Table 1, mu -0.5, kn = kt = 2e6, epsN0 10"},
        {"E2_cw", FIV_FUNC_E2, "0.5", BENCH_KN, BENCH_EPSN0, "p_E2 = E2 P, Table 1, mu 0.5, kn = kt = 2e6, epsN0 10"},
        {"E2_acw", FIV_FUNC_E2, "-0.5", BENCH_KN, BENCH_EPSN0, "p_E2 = E2 P, Table 1, mu -0.5 (E2 does not depend on mu)"},
    };
    for (size_t i = 0; i < sizeof P / sizeof *P; i++)
        if (keep(only, P[i].name))
            model_poly(set, P[i].name, "paper", &tab, P[i].f, P[i].mu, P[i].kn, P[i].eps, P[i].desc);
    fiv_table_clear(&tab);
}

static void synthetic(bench_set_t *set, const char *only)
{
    /* degrees 65 .. 2001: issue 14's slope runs over these; 128 modes (513) and 500 modes (2001) carry
     * goals of their own */
    static const long sizes[] = {16, 32, 64, 128, 256, 500};
    for (size_t i = 0; i < sizeof sizes / sizeof *sizes; i++) {
        char name[48], desc[200];
        snprintf(name, sizeof name, "synth%ld_E1", sizes[i]);
        if (!keep(only, name)) continue;
        char *csv = bench_gen_modal_csv(sizes[i], BENCH_SYNTH_SEED);
        fiv_table_t tab;
        fiv_err_t err;
        if (fiv_table_parse(&tab, csv, strlen(csv), name, &err)) {
            fprintf(stderr, "fivbench: %s\n", err.msg);
            free(csv);
            continue;
        }
        free(csv);
        snprintf(desc, sizeof desc, "p_E1 of a synthetic %ld-mode table (gen_modal.c, seed %lu), mu 0.5, kn = kt = 2e6, epsN0 10",
                 sizes[i], BENCH_SYNTH_SEED);
        model_poly(set, name, "synthetic", &tab, FIV_FUNC_E1, "0.5", BENCH_KN, BENCH_EPSN0, desc);
        fiv_table_clear(&tab);
    }
}

/* q = q * (s - r) over the integers */
static void mul_linear(mpz_t *c, long deg, long r)
{
    for (long k = deg + 1; k >= 0; k--) {
        mpz_t t;
        mpz_init(t);
        if (k <= deg) mpz_mul_si(t, c[k], -r);
        if (k >= 1) mpz_add(t, t, c[k - 1]);
        mpz_swap(c[k], t);
        mpz_clear(t);
    }
}

static void int_poly(bench_set_t *set, const char *name, mpz_t *c, long n, const char *desc)
{
    fiv_qpoly_t q;
    fiv_qpoly_init(&q, n, 0);
    for (long k = 0; k <= n; k++) mpq_set_z(q.re[k], c[k]);
    bench_poly_t *p = add(set, name, "classic");
    take_qpoly(p, &q);
    snprintf(p->desc, sizeof p->desc, "%s", desc);
}

static void classic(bench_set_t *set, const char *only)
{
    for (long n = 20; n <= 40; n += 20) {
        char name[32], desc[96];
        snprintf(name, sizeof name, "wilk%ld", n);
        if (!keep(only, name)) continue;
        mpz_t *c = malloc(sizeof(mpz_t) * (size_t)(n + 2));
        for (long k = 0; k <= n + 1; k++) mpz_init(c[k]);
        mpz_set_ui(c[0], 1);
        for (long r = 1; r <= n; r++) mul_linear(c, r - 1, r);
        snprintf(desc, sizeof desc, "Wilkinson: prod_{k=1..%ld} (s - k), integer coefficients", n);
        int_poly(set, name, c, n, desc);
        for (long k = 0; k <= n + 1; k++) mpz_clear(c[k]);
        free(c);
    }
    if (keep(only, "cheb64")) {
        long n = 64;
        mpz_t *a = malloc(sizeof(mpz_t) * (size_t)(n + 1)), *b = malloc(sizeof(mpz_t) * (size_t)(n + 1)),
              *t = malloc(sizeof(mpz_t) * (size_t)(n + 1));
        for (long k = 0; k <= n; k++) mpz_init(a[k]), mpz_init(b[k]), mpz_init(t[k]);
        mpz_set_ui(a[0], 1); /* T_0 */
        mpz_set_ui(b[1], 1); /* T_1 */
        for (long j = 1; j < n; j++) { /* T_{j+1} = 2 s T_j - T_{j-1} */
            for (long k = 0; k <= n; k++) {
                mpz_set_ui(t[k], 0);
                if (k >= 1) mpz_mul_2exp(t[k], b[k - 1], 1);
                mpz_sub(t[k], t[k], a[k]);
            }
            for (long k = 0; k <= n; k++) mpz_swap(a[k], b[k]), mpz_swap(b[k], t[k]);
        }
        int_poly(set, "cheb64", b, n, "Chebyshev T_64: 64 real roots cos((2k-1) pi / 128), crowding at +-1");
        for (long k = 0; k <= n; k++) mpz_clear(a[k]), mpz_clear(b[k]), mpz_clear(t[k]);
        free(a), free(b), free(t);
    }
    if (keep(only, "mignotte64")) { /* s^64 - 2 (8 s - 1)^2 = s^64 - 128 s^2 + 32 s - 2 */
        long n = 64;
        mpz_t *c = malloc(sizeof(mpz_t) * (size_t)(n + 1));
        for (long k = 0; k <= n; k++) mpz_init(c[k]);
        mpz_set_si(c[0], -2);
        mpz_set_si(c[1], 32);
        mpz_set_si(c[2], -128);
        mpz_set_si(c[n], 1);
        int_poly(set, "mignotte64", c, n,
                 "Mignotte: s^64 - 2 (8 s - 1)^2, two real roots near 1/8 about 1e-28 apart (relative)");
        for (long k = 0; k <= n; k++) mpz_clear(c[k]);
        free(c);
    }
}

static void decimal_poly(bench_set_t *set, const char *name, const char *const *coef, long n, const char *desc)
{
    fiv_qpoly_t q;
    fiv_err_t err;
    fiv_qpoly_init(&q, n, 0);
    for (long k = 0; k <= n; k++) fiv_q_set_decimal(q.re[k], coef[k], &err);
    bench_poly_t *p = add(set, name, "hostile");
    take_qpoly(p, &q);
    snprintf(p->desc, sizeof p->desc, "%s", desc);
}

static void hostile(bench_set_t *set, const char *only)
{
    static const char *const cubic[] = {"7.925965171636945e+112", "-1.6583144507216154e-264",
                                        "6.734565977709723e+185", "3.2842919874852823e-295"};
    static const char *const quad[] = {"9.143252377413755e-293", "2.8756624916409617e+274",
                                       "-3.276309880154409e-28"};
    if (keep(only, "issue3_cubic"))
        decimal_poly(set, "issue3_cubic", cubic, 3,
                     "issue 3's cubic, coefficients 1e-295..1e185; real root near -2.05e480 (MPSolve 3.2.1 runs out of memory at 14 digits)");
    if (keep(only, "issue3_quadratic"))
        decimal_poly(set, "issue3_quadratic", quad, 2,
                     "issue 3's quadratic; roots near 8.8e301 and -3.2e-567 (SIGFPE in MPSolve 3.2.1)");
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* A polynomial file (fiv's coef format or MPSolve's .pol, its decimals exact) into the set, read as MPSolve
 * reads it (pol_mpsolve.h: a .pol's numbers past its degree's needs dropped, as exp50.pol of MPSolve's
 * suite needs, and the description says so); one that cannot be read is listed with why. */
static void pol_file(bench_set_t *set, const char *path, const char *name, const char *family, const char *what)
{
    fiv_qpoly_t q;
    fiv_err_t err;
    int cut;
    if (bench_pol_read_as_mpsolve(&q, path, &err, &cut)) {
        if (set->n_skipped < 64)
            snprintf(set->skipped[set->n_skipped++], sizeof set->skipped[0], "%.40s: %.150s", name, err.msg);
        return;
    }
    if (q.var_log2 != 0) { /* not in these files, but be exact: s = 2^M t */
        fiv_qpoly_clear(&q);
        return;
    }
    bench_poly_t *p = add(set, name, family);
    take_qpoly(p, &q);
    snprintf(p->desc, sizeof p->desc, "%s: %s (degree %ld, %s%s)", what, name, p->degree, p->is_complex ? "complex" : "real",
             cut ? "; the numbers past degree + 1 dropped, as MPSolve reads it (fiv refuses the file)" : "");
}

/* The name of a file without its folder and its extension. */
static void base_name(char *out, size_t n, const char *path)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    const char *dot = strrchr(b, '.');
    snprintf(out, n, "%.*s", (int)(dot && dot > b ? dot - b : (long)strlen(b)), b);
}

/* Files given with --pol (comma-separated): MPSolve's failures written by fiv poly (run.sh: D_inf_cw.pol). */
static void hostile_files(bench_set_t *set, const char *files, const char *only)
{
    for (const char *s = files; s && *s;) {
        const char *e = strchr(s, ',');
        char path[1024], name[64];
        snprintf(path, sizeof path, "%.*s", (int)(e ? e - s : (long)strlen(s)), s);
        base_name(name, sizeof name, path);
        if (keep(only, name)) pol_file(set, path, name, "hostile", "written by `fiv poly --format mpsolve`");
        s = e ? e + 1 : s + strlen(s);
    }
}

static void peer(bench_set_t *set, const char *shared_dir, const char *only)
{
    snprintf(set->peer_dir, sizeof set->peer_dir, "%s/peer-tests/mpsolve", shared_dir ? shared_dir : "../shared");
    DIR *d = opendir(set->peer_dir);
    if (!d) {
        fprintf(stderr, "fivbench: peer suite not found at %s: skipped\n", set->peer_dir);
        return;
    }
    set->have_peer = 1;
    char *names[256];
    int nn = 0;
    struct dirent *e;
    while ((e = readdir(d)) && nn < 256) {
        size_t l = strlen(e->d_name);
        if (l > 4 && !strcmp(e->d_name + l - 4, ".pol")) names[nn++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)nn, sizeof *names, cmp_str);
    for (int i = 0; i < nn; i++) {
        char name[64], path[1024];
        snprintf(name, sizeof name, "%.*s", (int)(strlen(names[i]) - 4), names[i]);
        snprintf(path, sizeof path, "%s/%s", set->peer_dir, names[i]);
        free(names[i]);
        if (keep(only, name)) pol_file(set, path, name, "peer", "MPSolve test suite");
    }
}

int bench_set_build(bench_set_t *set, int quick, const char *shared_dir, const char *only, const char *pol_files)
{
    memset(set, 0, sizeof *set);
    current_family = "paper";
    paper(set, only);
    current_family = "synthetic";
    synthetic(set, only);
    if (!quick) {
        current_family = "classic";
        classic(set, only);
        current_family = "hostile";
        hostile(set, only);
        hostile_files(set, pol_files, only);
        current_family = "peer";
        peer(set, shared_dir, only);
    }
    return set->n > 0 ? 0 : -1;
}

void bench_set_clear(bench_set_t *set)
{
    for (long i = 0; i < set->n; i++) {
        bench_poly_t *p = &set->p[i];
        if (p->owner) {
            fiv_qpoly_clear(p->owner);
            free(p->owner);
        }
        if (p->model) {
            fiv_model_clear(p->model);
            free(p->model);
        }
    }
    free(set->p);
    memset(set, 0, sizeof *set);
}
