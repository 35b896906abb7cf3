/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The perturbation harness (perturb.h): the nominal roots, the tasks with their random numbers drawn
 * serially, the perturbed solves in parallel, then the spreads and first-order predictions. */
#include "fiv/perturb.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "fiv/charpoly.h"
#include "fiv/eval_modal.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/modal.h"
#include "fiv/model_vary.h"
#include "fiv/rootset.h"
#include "fiv/solve.h" /* fiv_roots_of_model */
#include "fiv/sources.h"
#include "fiv/stability.h"

void fiv_perturb_opts_default(fiv_perturb_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->noise = 0x1p-53;
    o->trials = 100;
    o->seed = 1;
    o->samples = 21;
    o->digits = 20;
}

void fiv_perturb_vary_default(fiv_perturb_opts_t *o, const fiv_model_t *m)
{
    strcpy(o->vary[0].name, "mu");
    double a = 0.8 * m->c.mu.d, b = 1.2 * m->c.mu.d;
    o->vary[0].lo = fmin(a, b);
    o->vary[0].hi = fmax(a, b);
    o->nvary = 1;
}

fiv_verdict_t fiv_verdict_of(double numerical, double physical)
{
    if (!(physical > 0)) return FIV_VERDICT_LIMITED;
    return numerical < FIV_PERTURB_RESOLVED * physical ? FIV_VERDICT_RESOLVED
           : numerical < physical                    ? FIV_VERDICT_MARGINAL
                                                     : FIV_VERDICT_LIMITED;
}

fiv_verdict_t fiv_perturb_verdict(const fiv_perturb_t *r, long i)
{
    if (!r->members[FIV_CLOUD_PHYSICAL]) return FIV_VERDICT_NONE;
    return fiv_verdict_of(r->spread[FIV_CLOUD_NUMERICAL][i], r->spread[FIV_CLOUD_PHYSICAL][i]);
}

const char *fiv_verdict_name(fiv_verdict_t v)
{
    static const char *const names[] = {"no-physical-cloud", "resolved", "marginal", "numerically-limited"};
    return (unsigned)v < 4 ? names[v] : "?";
}

int fiv_perturb_stability_kept(const fiv_perturb_t *r, int k, long i)
{
    fiv_stability_t s0 = fiv_stability_d(creal(r->nominal[i]), r->nominal_radius[i]);
    if (s0 == FIV_MARGINAL) return 0;
    for (long t = 0; t < r->members[k]; t++) {
        long q = t * r->n + i;
        if (fiv_stability_d(creal(r->cloud[k][q]), r->cloud_radius[k][q]) != s0) return 0;
    }
    return 1;
}

/* Solves ev's polynomial from the nominal roots: root i < ev->degree of the result continues nominal[i]
 * (the engine keeps its start points' order); the rest (known or exact zero roots) take the nominal
 * indices left over, nearest first. z, rad (the radii about those doubles) and unc receive n values in
 * nominal order. digits_each: the digits each root is asked, or NULL for digits. */
static int solve_from(double complex *z, double *rad, char *unc, const fiv_eval_t *ev, const double complex *nominal,
                      long n, long digits, const long *digits_each, int axis)
{
    long it = ev->degree;
    if (it > n) return -1;
    fiv_err_t err;
    char *taken = calloc((size_t)(n > 0 ? n : 1), 1);
    if (!taken) return FIV_ENOMEM;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    o.digits_each = digits_each;
    fiv_rootset_t rs;
    int rc = fiv_rootset_solve_eval(&rs, ev, &o, nominal, it, axis, &err);
    if (!rc) {
        for (long i = 0; i < n; i++) z[i] = NAN, rad[i] = INFINITY, unc[i] = 1;
        for (long i = 0; i < it && i < rs.n; i++) {
            z[i] = rs.z[i], rad[i] = rs.radius[i];
            unc[i] = rs.status[i] != FIV_ROOT_OK;
            taken[i] = 1;
        }
        for (long i = it; i < rs.n; i++) {
            long best = -1;
            for (long j = 0; j < n; j++)
                if (!taken[j] && (best < 0 || cabs(nominal[j] - rs.z[i]) < cabs(nominal[best] - rs.z[i]))) best = j;
            if (best < 0) break;
            taken[best] = 1;
            z[best] = rs.z[i], rad[best] = rs.radius[i];
            unc[best] = rs.status[i] != FIV_ROOT_OK && rs.status[i] != FIV_ROOT_CLUSTER;
        }
        fiv_rootset_clear(&rs);
    }
    free(taken);
    return rc;
}

/* Half a unit of the last printed digit of a decimal ("16.89" -> 0.005); 0 for an exact "0". */
static double half_last_digit(const char *text)
{
    const char *dot = strchr(text, '.'), *e = strpbrk(text, "eE");
    long decimals = 0;
    if (dot) decimals = (long)((e ? e : text + strlen(text)) - dot - 1);
    double scale = pow(10.0, -(double)decimals) * 0.5;
    if (e) scale *= pow(10.0, atof(e + 1));
    if (!dot && !e && atof(text) == 0) return 0;
    return scale;
}

typedef struct {
    int kind;            /* FIV_CLOUD_* */
    double *delta;       /* numerical: n+1 relative perturbations; table: 4 per mode */
    int param;           /* physical: index into o->vary */
    double value;
} task_t;

/* Each coefficient of exact times (1 + delta_k) (zero coefficients stay zero, and so does p's symmetry),
 * solved from the nominal roots. */
static int noise_task(const task_t *tk, double complex *z, double *rad, char *unc, int axis, const fiv_cpoly_t *exact,
                      const fiv_perturb_opts_t *o, const double complex *nominal, long n, const long *digits_noise)
{
    fiv_err_t err;
    fiv_cpoly_t q;
    if (fiv_cpoly_init(&q, exact->degree, 128)) return FIV_ENOMEM;
    mpfr_t one;
    mpfr_init2(one, 128);
    for (long k = 0; k <= exact->degree; k++) {
        mpfr_set_d(one, tk->delta[k], MPFR_RNDN);
        mpfr_add_ui(one, one, 1, MPFR_RNDN);
        mpc_mul_fr(q.c[k], exact->c[k], one, MPFR_RNDN);
    }
    mpfr_clear(one);
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    int rc = fiv_fixed_source_init(&fs, &src, &q, "perturbed coefficients");
    fiv_cpoly_clear(&q);
    if (rc) return rc;
    fiv_eval_t ev;
    if (!(rc = fiv_eval_poly_init(&ev, &src, &err))) {
        rc = solve_from(z, rad, unc, &ev, nominal, n, o->digits, digits_noise, axis);
        fiv_eval_clear(&ev);
    }
    fiv_fixed_source_clear(&fs);
    return rc;
}

static int run_task(const task_t *tk, double complex *z, double *rad, char *unc, const fiv_model_t *m, fiv_func_t f,
                    const fiv_cpoly_t *exact, const fiv_perturb_opts_t *o, const double complex *nominal, long n,
                    const long *digits_noise)
{
    if (tk->kind == FIV_CLOUD_NUMERICAL)
        return noise_task(tk, z, rad, unc, fiv_model_axis_symmetric(m, f), exact, o, nominal, n, digits_noise);
    fiv_err_t err;
    fiv_model_t v;
    if (tk->kind == FIV_CLOUD_PHYSICAL) {
        if (fiv_model_vary(&v, m, o->vary[tk->param].name, tk->value, &err)) return -1;
    } else {
        if (fiv_model_init(&v, &m->table, &m->c, &err)) return -1;
        v.reduced_poles = m->reduced_poles;
        for (size_t j = 0; j < v.table.n; j++) {
            fiv_mode_t *md = &v.table.modes[j];
            fiv_num_t *x[4] = {&md->a11, &md->a12, &md->a22, &md->f_hz};
            for (int q = 0; q < 4; q++)
                fiv_num_from_double(x[q], x[q]->d + tk->delta[4 * j + (size_t)q] * half_last_digit(x[q]->text));
        }
    }
    fiv_eval_t ev;
    int rc = fiv_eval_model_init(&ev, &v, f, FIV_EVAL_AUTO, NULL, NULL, &err);
    if (!rc) {
        rc = solve_from(z, rad, unc, &ev, nominal, n, o->digits, NULL, fiv_model_axis_symmetric(&v, f));
        fiv_eval_clear(&ev);
    }
    fiv_model_clear(&v);
    return rc;
}

/* Correct digits of each nominal root in a double-precision solve's output (nearest root). */
static void double_digits(double *digits, const fiv_perturb_t *r, fiv_eval_t *ev)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.double_only = 1;
    fiv_roots_t d;
    fiv_err_t err;
    for (long i = 0; i < r->n; i++) digits[i] = NAN;
    if (fiv_roots_find(&d, ev, &o, &err)) return;
    for (long i = 0; i < r->n; i++) {
        double best = INFINITY;
        for (long j = 0; j < d.n; j++) best = fmin(best, cabs(mpc_get_dc(d.r[j].z, MPC_RNDNN) - r->nominal[i]));
        double rel = best / cabs(r->nominal[i]);
        digits[i] = rel > 0 ? fmax(0, -log10(rel)) : 17;
    }
    fiv_roots_clear(&d);
}

/* The double results of the modal form and of the double-rounded monomial expansion (NaN digits where
 * a pipeline could not run). */
static int compare_double(fiv_perturb_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_cpoly_t *exact)
{
    r->digits_modal_double = malloc(sizeof(double) * (size_t)(r->n + 1));
    r->digits_monomial_double = malloc(sizeof(double) * (size_t)(r->n + 1));
    if (!r->digits_modal_double || !r->digits_monomial_double) return FIV_ENOMEM;
    for (long i = 0; i < r->n; i++) r->digits_modal_double[i] = r->digits_monomial_double[i] = NAN;
    fiv_err_t err;
    fiv_eval_t ev;
    if (fiv_eval_modal_init(&ev, m, f, &err) == 0) {
        double_digits(r->digits_modal_double, r, &ev);
        fiv_eval_clear(&ev);
    }
    fiv_cpoly_t q;
    if (fiv_cpoly_init(&q, exact->degree, 53)) return FIV_ENOMEM;
    for (long k = 0; k <= exact->degree; k++) mpc_set(q.c[k], exact->c[k], MPC_RNDNN); /* rounded to double */
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    int rc = fiv_fixed_source_init(&fs, &src, &q, "double-rounded coefficients");
    fiv_cpoly_clear(&q);
    if (rc) return rc;
    if (fiv_eval_poly_init(&ev, &src, &err) == 0) {
        double_digits(r->digits_monomial_double, r, &ev);
        fiv_eval_clear(&ev);
    }
    fiv_fixed_source_clear(&fs);
    return FIV_OK;
}

/* p = F P (p may be NULL) and p' = F' P + F P' (dp may be NULL) of evaluator e at s; F, dF, P, dP scratch.
 * Nonzero when e cannot be evaluated at s (s on a pole). */
static int eval_p(const fiv_modal_mp_t *e, const mpc_t s, mpc_ptr p, mpc_ptr dp, mpc_ptr F, mpc_ptr dF, mpc_ptr P,
                   mpc_ptr dP)
{
    if (fiv_modal_mp_eval(e, s, F, dp ? dF : NULL, P, dp ? dP : NULL)) return 1;
    if (dp) {
        mpc_mul(dF, dF, P, MPC_RNDNN);
        mpc_mul(dP, F, dP, MPC_RNDNN);
        mpc_add(dp, dF, dP, MPC_RNDNN);
    }
    if (p) mpc_mul(p, F, P, MPC_RNDNN);
    return 0;
}

/* The same at 256 bits with a step of 1e-12 |theta|, for the roots marked in redo (out[i] set there). */
static int dz_dtheta_mp(double complex *out, const fiv_model_t *m, fiv_func_t f, const char *name, double theta0,
                        const double complex *z, long n, const char *redo, fiv_err_t *err)
{
    const mpfr_prec_t prec = 256;
    double h = fabs(theta0) * 1e-12 + 1e-300;
    /* the evaluators of m at theta0 - h, theta0 + h and theta0, built once for all n roots */
    fiv_model_t mv[2];
    fiv_modal_mp_t e[3] = {{NULL}, {NULL}, {NULL}};
    int rc = fiv_model_vary(&mv[0], m, name, theta0 - h, err);
    if (rc) return rc;
    if ((rc = fiv_model_vary(&mv[1], m, name, theta0 + h, err))) {
        fiv_model_clear(&mv[0]);
        return rc;
    }
    for (int k = 0; k < 3 && !rc; k++) rc = fiv_modal_mp_init(&e[k], k < 2 ? &mv[k] : m, f, prec);
    fiv_model_clear(&mv[0]);
    fiv_model_clear(&mv[1]);
    if (rc) {
        for (int k = 0; k < 3; k++) fiv_modal_mp_clear(&e[k]);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for the modal form at 256 bits");
    }
    mpc_t s, F, dF, P, dP, pm, pp, dp;
    mpc_init2(s, prec); mpc_init2(F, prec); mpc_init2(dF, prec); mpc_init2(P, prec);
    mpc_init2(dP, prec); mpc_init2(pm, prec); mpc_init2(pp, prec); mpc_init2(dp, prec);
    for (long i = 0; i < n; i++) { /* dz/dtheta = -(dp/dtheta) / p' */
        if (!redo[i]) continue;
        mpc_set_dc(s, z[i], MPC_RNDNN);
        int pole = eval_p(&e[0], s, pm, NULL, F, dF, P, dP) | eval_p(&e[1], s, pp, NULL, F, dF, P, dP) |
                   eval_p(&e[2], s, NULL, dp, F, dF, P, dP);
        mpc_sub(pp, pp, pm, MPC_RNDNN);
        mpc_div(pp, pp, dp, MPC_RNDNN);
        out[i] = pole ? NAN : -mpc_get_dc(pp, MPC_RNDNN) / (2 * h); /* on a pole: no estimate */
    }
    mpc_clear(s); mpc_clear(F); mpc_clear(dF); mpc_clear(P);
    mpc_clear(dP); mpc_clear(pm); mpc_clear(pp); mpc_clear(dp);
    for (int k = 0; k < 3; k++) fiv_modal_mp_clear(&e[k]);
    return FIV_OK;
}

/* dz/dtheta = -(dp/dtheta)(z) / p'(z) by central differences of the modal form in double, p = F P,
 * with steps h = 1e-6 |theta| and 10 h: the modal form is well conditioned (kappa_modal of a few
 * units on Table 1's roots), so where theta moves a root at all the two agree to about ten digits
 * (truncation about h^2); where they do not agree to six (a root that theta barely moves: the
 * difference is then rounding), that root is done again at 256 bits (dz_dtheta_mp). P (which varies
 * with zeta and the frequencies) is taken relative to the nominal P, mantissas and exponents apart. */
int fiv_roots_dz_dtheta(double complex *out, const fiv_model_t *m, fiv_func_t f, const char *name, double theta0,
                        const double complex *z, long n, fiv_err_t *err)
{
    double h = theta0 != 0 ? fabs(theta0) * 1e-6 : 1e-6;
    const double step[4] = {-h, h, -10 * h, 10 * h};
    /* the evaluators of m at theta0 + step[k] and at theta0 (e[4]), built once for all n roots; made:
     * how many were */
    fiv_modal_d_t e[5];
    int made = 0, rc = FIV_OK;
    while (made < 5 && !rc) {
        fiv_model_t mv;
        const fiv_model_t *at = m;
        if (made < 4 && (rc = fiv_model_vary(&mv, m, name, theta0 + step[made], err))) break;
        if (made < 4) at = &mv;
        if (fiv_modal_d_init(&e[made], at, f)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory for the modal form");
        else made++;
        if (at == &mv) fiv_model_clear(&mv);
    }
    char *redo = rc ? NULL : calloc((size_t)(n > 0 ? n : 1), 1);
    if (!rc && !redo) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld roots", n);
    long redone = 0;
    for (long i = 0; i < n && !rc; i++) {
        double complex F[5], dF, Pm[5], L, g[2];
        long Pe[5];
        for (int k = 0; k < 5; k++) fiv_modal_d_eval(&e[k], z[i], &F[k], k == 4 ? &dF : NULL, &Pm[k], &Pe[k], k == 4 ? &L : NULL);
        double complex dp = dF + F[4] * L; /* p' over the nominal P */
        for (int q = 0; q < 2; q++) {
            double complex r0 = Pm[2 * q] / Pm[4] * ldexp(1.0, (int)(Pe[2 * q] - Pe[4]));
            double complex r1 = Pm[2 * q + 1] / Pm[4] * ldexp(1.0, (int)(Pe[2 * q + 1] - Pe[4]));
            g[q] = -(F[2 * q + 1] * r1 - F[2 * q] * r0) / (step[2 * q + 1] - step[2 * q]) / dp;
        }
        int finite = isfinite(creal(g[0])) && isfinite(cimag(g[0])) && isfinite(creal(g[1])) && isfinite(cimag(g[1]));
        out[i] = g[0];
        if (!finite || !(cabs(g[0] - g[1]) <= 1e-6 * cabs(g[0]))) redo[i] = 1, redone++;
    }
    for (int k = 0; k < made; k++) fiv_modal_d_clear(&e[k]);
    if (!rc && redone) rc = dz_dtheta_mp(out, m, f, name, theta0, z, n, redo, err);
    free(redo);
    return rc;
}

double complex fiv_root_dz_dtheta(const fiv_model_t *m, fiv_func_t f, const char *name, double theta0,
                                  double complex z)
{
    double complex out = NAN;
    fiv_err_t err;
    return fiv_roots_dz_dtheta(&out, m, f, name, theta0, &z, 1, &err) ? NAN : out;
}

/* The coefficient condition number sum |c_k||z|^k / (|z||p'(z)|) of the full expanded polynomial c
 * (the one the noise trials perturb) at z, by Horner at 64 bits. */
static double coef_cond(const fiv_cpoly_t *c, double complex z)
{
    mpc_t zz, v, dv;
    mpfr_t az, mag, a;
    mpc_init2(zz, 64), mpc_init2(v, 64), mpc_init2(dv, 64);
    mpfr_inits2(64, az, mag, a, (mpfr_ptr)0);
    mpc_set_dc(zz, z, MPC_RNDNN);
    mpc_abs(az, zz, MPFR_RNDN);
    mpc_set_ui(v, 0, MPC_RNDNN), mpc_set_ui(dv, 0, MPC_RNDNN);
    mpfr_set_zero(mag, 1);
    for (long k = c->degree; k >= 0; k--) {
        mpc_mul(dv, dv, zz, MPC_RNDNN);
        mpc_add(dv, dv, v, MPC_RNDNN);
        mpc_mul(v, v, zz, MPC_RNDNN);
        mpc_add(v, v, c->c[k], MPC_RNDNN);
        mpc_abs(a, c->c[k], MPFR_RNDN);
        mpfr_mul(mag, mag, az, MPFR_RNDN);
        mpfr_add(mag, mag, a, MPFR_RNDN);
    }
    mpc_abs(a, dv, MPFR_RNDN);
    mpfr_mul(a, a, az, MPFR_RNDN);
    mpfr_div(mag, mag, a, MPFR_RNDN);
    double out = mpfr_get_d(mag, MPFR_RNDN);
    mpc_clear(zz), mpc_clear(v), mpc_clear(dv);
    mpfr_clears(az, mag, a, (mpfr_ptr)0);
    return out;
}

/* The nominal roots of the exact model (the evaluator the library chooses) as doubles with their radii,
 * and the per-root numbers that need only them. exact: the expansion at 128 bits. */
static int nominal_roots(fiv_perturb_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_cpoly_t *exact,
                         const fiv_perturb_opts_t *o, fiv_err_t *err)
{
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    ro.digits = o->digits;
    fiv_roots_t nom;
    int rc = fiv_roots_of_model(&nom, m, f, FIV_EVAL_AUTO, &ro, NULL, err);
    if (rc) return rc;
    if (fiv_model_axis_symmetric(m, f)) fiv_roots_prove_on_axis(&nom, NULL, o->digits);
    long n = nom.n;
    size_t sz = (size_t)(n + 1);
    r->n = n;
    r->digits = o->digits;
    r->nominal = malloc(sizeof(double complex) * sz);
    r->nominal_radius = malloc(sizeof(double) * sz);
    r->nominal_status = malloc(sizeof(fiv_root_status_t) * sz);
    r->kappa = malloc(sizeof(double) * sz);
    r->kappa_modal = malloc(sizeof(double) * sz);
    r->ambiguous = calloc(sz, sizeof(int));
    r->pred_numerical = calloc(sz, sizeof(double));
    r->pred_physical = calloc(sz, sizeof(double));
    fiv_modal_d_t md;
    rc = r->nominal && r->nominal_radius && r->nominal_status && r->kappa && r->kappa_modal && r->ambiguous && r->pred_numerical &&
                 r->pred_physical
             ? fiv_modal_d_init(&md, m, f)
             : FIV_ENOMEM;
    if (!rc) {
        for (long i = 0; i < n; i++) {
            r->nominal_radius[i] = fiv_root_to_double(&r->nominal[i], nom.r[i].z, nom.r[i].radius);
            r->nominal_status[i] = nom.r[i].status;
            r->kappa[i] = coef_cond(exact, r->nominal[i]);
            r->pred_numerical[i] = r->kappa[i] * o->noise * cabs(r->nominal[i]);
            r->kappa_modal[i] = fiv_modal_cond_d(&md, r->nominal[i]);
        }
        fiv_modal_d_clear(&md);
    }
    fiv_roots_clear(&nom);
    return rc ? fiv_err_set(err, FIV_ENOMEM, "perturb: out of memory for %ld roots", n) : FIV_OK;
}

static void tasks_free(task_t *tasks, long ntask)
{
    if (!tasks) return;
    for (long t = 0; t < ntask; t++) free(tasks[t].delta);
    free(tasks);
}

/* The tasks, with every random number drawn here, serially (the clouds do not depend on the threads);
 * NULL when out of memory. */
static task_t *make_tasks(const fiv_perturb_opts_t *o, const fiv_model_t *m, long degree, long nphys, long ntab)
{
    long ntask = o->trials + nphys + ntab;
    task_t *tasks = calloc((size_t)(ntask > 0 ? ntask : 1), sizeof(task_t));
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    int ok = tasks && rng;
    if (ok) gsl_rng_set(rng, o->seed);
    long q = 0;
    for (long t = 0; ok && t < o->trials; t++, q++) {
        tasks[q].kind = FIV_CLOUD_NUMERICAL;
        if (!(tasks[q].delta = malloc(sizeof(double) * (size_t)(degree + 1)))) ok = 0;
        for (long k = 0; ok && k <= degree; k++)
            tasks[q].delta[k] = o->gaussian ? gsl_ran_gaussian(rng, o->noise) : o->noise * (2 * gsl_rng_uniform(rng) - 1);
    }
    for (long k = 0; ok && k < o->nvary; k++)
        for (long t = 0; t < o->samples; t++, q++) {
            const fiv_vary_t *v = &o->vary[k];
            double u = o->random_samples ? gsl_rng_uniform(rng) : (o->samples > 1 ? (double)t / (double)(o->samples - 1) : 0.5);
            tasks[q].kind = FIV_CLOUD_PHYSICAL;
            tasks[q].param = (int)k;
            tasks[q].value = v->lo + u * (v->hi - v->lo);
        }
    for (long t = 0; ok && t < ntab; t++, q++) {
        tasks[q].kind = FIV_CLOUD_TABLE;
        if (!(tasks[q].delta = malloc(sizeof(double) * 4 * (m->table.n > 0 ? m->table.n : 1)))) ok = 0;
        for (size_t j = 0; ok && j < 4 * m->table.n; j++) tasks[q].delta[j] = 2 * gsl_rng_uniform(rng) - 1;
    }
    if (rng) gsl_rng_free(rng);
    if (ok) return tasks;
    tasks_free(tasks, ntask);
    return NULL;
}

/* Each root's spread in each cloud, and whether a member came closer to another root than halfway. */
static void spreads(fiv_perturb_t *r)
{
    long n = r->n;
    for (long i = 0; i < n; i++) {
        double sep = INFINITY;
        for (long j = 0; j < n; j++)
            if (j != i && cabs(r->nominal[i] - r->nominal[j]) < sep) sep = cabs(r->nominal[i] - r->nominal[j]);
        for (int k = 0; k < FIV_CLOUDS; k++)
            for (long t = 0; t < r->members[k]; t++) {
                double dd = cabs(r->cloud[k][t * n + i] - r->nominal[i]);
                if (!(dd <= r->spread[k][i])) r->spread[k][i] = dd; /* NaN propagates as the spread */
                if (dd > 0.5 * sep) r->ambiguous[i] = 1;
            }
    }
}

int fiv_perturb_run(fiv_perturb_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_perturb_opts_t *o,
                    fiv_err_t *err)
{
    memset(r, 0, sizeof *r);
    for (long k = 0; k < o->nvary; k++) {
        fiv_model_t t;
        if (fiv_model_vary(&t, m, o->vary[k].name, o->vary[k].lo, err)) return FIV_EINPUT;
        fiv_model_clear(&t);
    }
    /* the expansion at 128 bits, for the noise trials and the coefficient condition numbers */
    fiv_model_source_t ms;
    fiv_coef_source_t src;
    fiv_cpoly_t exact;
    int rc = fiv_model_source_init(&ms, &src, m, f, err);
    if (rc || (rc = src.get(src.ctx, &exact, 128, err))) return rc;
    if ((rc = nominal_roots(r, m, f, &exact, o, err))) {
        fiv_cpoly_clear(&exact);
        fiv_perturb_clear(r);
        return rc;
    }
    long n = r->n;
    /* a noise trial's root moves by about kappa REL |z|: three digits of that move are all its cloud
     * needs (the fewest bits), at least 4 digits, at most the digits asked */
    long *digits_noise = malloc(sizeof(long) * (size_t)(n + 1));
    long nphys = o->nvary * o->samples, ntab = o->table_rounding ? (o->table_samples ? o->table_samples : o->trials) : 0;
    long ntask = o->trials + nphys + ntab;
    task_t *tasks = make_tasks(o, m, exact.degree, nphys, ntab);
    long counts[FIV_CLOUDS] = {o->trials, nphys, ntab};
    int ok = digits_noise && tasks;
    for (int k = 0; ok && k < FIV_CLOUDS; k++) {
        r->members[k] = counts[k];
        r->cloud[k] = malloc(sizeof(double complex) * (size_t)(counts[k] * n + 1));
        r->cloud_radius[k] = malloc(sizeof(double) * (size_t)(counts[k] * n + 1));
        r->uncertified[k] = calloc((size_t)(counts[k] * n + 1), 1);
        r->spread[k] = calloc((size_t)(n + 1), sizeof(double));
        ok = r->cloud[k] && r->cloud_radius[k] && r->uncertified[k] && r->spread[k];
    }
    if (!ok) {
        free(digits_noise);
        tasks_free(tasks, ntask);
        fiv_cpoly_clear(&exact);
        fiv_perturb_clear(r);
        return fiv_err_set(err, FIV_ENOMEM, "perturb: out of memory for %ld roots' clouds", n);
    }
    for (long i = 0; i < n; i++) {
        double d = ceil(3 - log10(fmax(r->kappa[i], 1) * o->noise));
        digits_noise[i] = !isfinite(d) || d > (double)o->digits ? o->digits : d < 4 ? 4 : (long)d;
    }
    long failed = 0, done = 0;
    /* the thread count is this call's (a clause, not omp_set_num_threads: no state left behind) */
#ifdef _OPENMP
    int threads = o->threads > 0 ? o->threads : omp_get_max_threads();
#endif
#pragma omp parallel num_threads(threads) reduction(+ : failed)
    {
#pragma omp for schedule(dynamic, 1)
        for (long t = 0; t < ntask; t++) {
            int k = tasks[t].kind;
            long row = t - (k == FIV_CLOUD_NUMERICAL ? 0 : k == FIV_CLOUD_PHYSICAL ? o->trials : o->trials + nphys);
            if (run_task(&tasks[t], r->cloud[k] + row * n, r->cloud_radius[k] + row * n, r->uncertified[k] + row * n,
                         m, f, &exact, o, r->nominal, n, digits_noise))
                failed++;
            if (o->progress) {
#pragma omp critical(fiv_perturb_progress)
                o->progress(o->progress_ctx, ++done, ntask);
            }
        }
        mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    }
    tasks_free(tasks, ntask);
    free(digits_noise);
    rc = compare_double(r, m, f, &exact);
    fiv_cpoly_clear(&exact);
    if (rc || failed) {
        fiv_perturb_clear(r);
        if (rc) return fiv_err_set(err, FIV_ENOMEM, "perturb: out of memory comparing the double pipelines");
        return fiv_err_set(err, FIV_ENUM, "%ld perturbed polynomials could not be solved", failed);
    }
    spreads(r);
    double complex *dz = malloc(sizeof(double complex) * (size_t)(n + 1));
    for (long k = 0; k < o->nvary; k++) { /* each root's sum in the order of the parameters */
        double th = fiv_model_param(m, o->vary[k].name);
        double dev = fmax(fabs(o->vary[k].hi - th), fabs(o->vary[k].lo - th));
        rc = dz ? fiv_roots_dz_dtheta(dz, m, f, o->vary[k].name, th, r->nominal, n, err)
                : fiv_err_set(err, FIV_ENOMEM, "perturb: out of memory for %ld roots", n);
        if (rc) {
            free(dz);
            fiv_perturb_clear(r);
            return rc;
        }
        for (long i = 0; i < n; i++) r->pred_physical[i] += cabs(dz[i]) * dev;
    }
    free(dz);
    return FIV_OK;
}

void fiv_perturb_clear(fiv_perturb_t *r)
{
    free(r->nominal);
    free(r->nominal_radius);
    free(r->nominal_status);
    free(r->kappa);
    free(r->kappa_modal);
    free(r->ambiguous);
    free(r->pred_numerical);
    free(r->pred_physical);
    free(r->digits_modal_double);
    free(r->digits_monomial_double);
    for (int k = 0; k < FIV_CLOUDS; k++) {
        free(r->cloud[k]);
        free(r->cloud_radius[k]);
        free(r->uncertified[k]);
        free(r->spread[k]);
    }
    memset(r, 0, sizeof *r);
}
