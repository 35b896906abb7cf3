#include "fiv/eval_modal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/ball.h"
#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/modal.h"
#include "fiv/sources.h"

struct fiv_eval_modal {
    const fiv_model_t *m;
    fiv_func_t f;
    long n, N;
    int *mult;
    int *inert;              /* modes with a11 = a12 = a22 = 0: no term in the sums */
    long *known;             /* known[i]: the mode whose den gives known root i (two per factor) */
    long *known_mult;
    long nknown;
    fiv_modal_d_t md;
    double *log2c;           /* from the 64-bit expansion */
    mpfr_t *absc;
    mpfr_t lead_lo;
    mpfr_prec_t prec;        /* balls below are at this precision */
    fiv_cball_t *w2, *b, *a11, *a12, *a22;
    fiv_cball_t mu, inv_kn, inv_kt, eps;
    /* the expansion fallback for points on a pole */
    fiv_model_source_t ms;
    fiv_coef_source_t src;
    fiv_eval_poly_t *fb;
    fiv_eval_t fbev;
    mpfr_prec_t fb_prec;
    long fallbacks;
};

/* ---- double stage ---- */

static int newton_d(void *ctx, double complex z, double complex *ratio, int *at_noise)
{
    fiv_eval_modal_t *em = ctx;
    double complex F, dF, Pm, L;
    long Pe;
    double Fmag;
    fiv_modal_d_eval_mag(&em->md, z, &F, &dF, &Pm, &Pe, &L, &Fmag);
    if (!isfinite(creal(F)) || !isfinite(cimag(F)) || !isfinite(creal(dF)) || !isfinite(cimag(dF)))
        return -1;
    *at_noise = cabs(F) <= 16.0 * (double)(em->N + 2) * 0x1p-53 * Fmag;
    if (F == 0) {
        *ratio = 0;
        *at_noise = 1;
        return 0;
    }
    double complex q = dF / F + L;
    if (q == 0 || !isfinite(creal(q)) || !isfinite(cimag(q))) return -1;
    *ratio = 1 / q;
    return 0;
}

static void log2_coeffs(void *ctx, double *out)
{
    const fiv_eval_modal_t *em = ctx;
    memcpy(out, em->log2c, sizeof(double) * (size_t)(em->n + 1));
}

/* ---- multiprecision ---- */

static void balls_clear(fiv_eval_modal_t *em)
{
    if (!em->prec) return;
    fiv_cball_t *arr[] = {em->w2, em->b, em->a11, em->a12, em->a22};
    for (int k = 0; k < 5; k++) {
        for (long j = 0; j < em->N; j++) fiv_cball_clear(&arr[k][j]);
        free(arr[k]);
    }
    fiv_cball_clear(&em->mu);
    fiv_cball_clear(&em->inv_kn);
    fiv_cball_clear(&em->inv_kt);
    fiv_cball_clear(&em->eps);
    em->prec = 0;
}

/* 1/k as a ball (0 for rigid contact). */
static void inverse_stiffness(fiv_cball_t *x, const fiv_num_t *k, mpfr_prec_t prec)
{
    if (k->is_inf) {
        fiv_cball_set_ui(x, 0);
        return;
    }
    fiv_cball_t t;
    fiv_cball_init(&t, prec);
    fiv_cball_set_str(&t, k->text);
    fiv_cball_inv(x, &t);
    fiv_cball_clear(&t);
}

static int prepare(void *ctx, mpfr_prec_t prec, fiv_err_t *err)
{
    (void)err;
    fiv_eval_modal_t *em = ctx;
    if (em->prec == prec) return FIV_OK;
    balls_clear(em);
    fiv_cball_t **arr[] = {&em->w2, &em->b, &em->a11, &em->a12, &em->a22};
    for (int k = 0; k < 5; k++) {
        *arr[k] = malloc(sizeof(fiv_cball_t) * (size_t)(em->N > 0 ? em->N : 1));
        for (long j = 0; j < em->N; j++) fiv_cball_init(&(*arr[k])[j], prec);
    }
    fiv_cball_t w, t, two;
    fiv_cball_init(&w, prec);
    fiv_cball_init(&t, prec);
    fiv_cball_init(&two, prec);
    fiv_cball_set_ui(&two, 2);
    for (long j = 0; j < em->N; j++) {
        const fiv_mode_t *md = &em->m->table.modes[j];
        fiv_cball_set_pi(&t);
        fiv_cball_set_str(&w, md->f_hz.text);
        fiv_cball_mul(&w, &w, &t);
        fiv_cball_mul(&w, &w, &two);                 /* w = 2 pi f */
        fiv_cball_mul(&em->w2[j], &w, &w);
        fiv_cball_set_str(&t, md->zeta.text);
        fiv_cball_mul(&t, &t, &w);
        fiv_cball_mul(&em->b[j], &t, &two);          /* 2 zeta w */
        fiv_cball_set_str(&em->a11[j], md->a11.text);
        fiv_cball_set_str(&em->a12[j], md->a12.text);
        fiv_cball_set_str(&em->a22[j], md->a22.text);
    }
    fiv_cball_clear(&w);
    fiv_cball_clear(&t);
    fiv_cball_clear(&two);
    fiv_cball_init(&em->mu, prec);
    fiv_cball_init(&em->inv_kn, prec);
    fiv_cball_init(&em->inv_kt, prec);
    fiv_cball_init(&em->eps, prec);
    fiv_cball_set_str(&em->mu, em->m->c.mu.text);
    fiv_cball_set_str(&em->eps, em->m->c.epsN0.text);
    inverse_stiffness(&em->inv_kn, &em->m->c.kn, prec);
    inverse_stiffness(&em->inv_kt, &em->m->c.kt, prec);
    em->prec = prec;
    return FIV_OK;
}

enum { S11, S12, S22, D11, D12, D22, L, PF, S, DEN, DDEN, R, R2, T, U, F, DF, G, DG, NB };

/* The modal form in balls: p = F Pf into v[F] * v[PF]; returns 0 when some den ball holds 0. */
static int modal_balls(fiv_eval_modal_t *em, fiv_cball_t *v, const mpc_t z)
{
    fiv_cball_set_mpc(&v[S], z);
    for (int k = 0; k < NB; k++)
        if (k != S) fiv_cball_set_ui(&v[k], 0);
    fiv_cball_set_ui(&v[PF], 1);
    for (long j = 0; j < em->N; j++) {
        fiv_cball_add(&v[DEN], &v[S], &em->b[j]);    /* den = (s + b) s + w2 */
        fiv_cball_mul(&v[DEN], &v[DEN], &v[S]);
        fiv_cball_add(&v[DEN], &v[DEN], &em->w2[j]);
        fiv_cball_mul_si(&v[DDEN], &v[S], 2);        /* den' = 2 s + b */
        fiv_cball_add(&v[DDEN], &v[DDEN], &em->b[j]);
        for (int q = 0; q < em->mult[j]; q++) fiv_cball_mul(&v[PF], &v[PF], &v[DEN]);
        fiv_cball_inv(&v[R], &v[DEN]);
        if (!fiv_cball_is_finite(&v[R])) return 0;
        fiv_cball_mul(&v[T], &v[DDEN], &v[R]);
        fiv_cball_mul_si(&v[T], &v[T], em->mult[j]);
        fiv_cball_add(&v[L], &v[L], &v[T]);          /* Pf'/Pf */
        if (em->inert[j]) continue;
        fiv_cball_mul(&v[R2], &v[R], &v[R]);
        fiv_cball_mul(&v[R2], &v[R2], &v[DDEN]);
        fiv_cball_mul_si(&v[R2], &v[R2], -1);        /* (1/den)' = -den'/den^2 */
        const fiv_cball_t *a[3] = {&em->a11[j], &em->a12[j], &em->a22[j]};
        for (int q = 0; q < 3; q++) {
            fiv_cball_mul(&v[T], &v[R], a[q]);
            fiv_cball_add(&v[S11 + q], &v[S11 + q], &v[T]);
            fiv_cball_mul(&v[T], &v[R2], a[q]);
            fiv_cball_add(&v[D11 + q], &v[D11 + q], &v[T]);
        }
    }
    /* D = S11 + mu S12 + 1/kn, D' = S11' + mu S12' */
    fiv_cball_mul(&v[F], &v[S12], &em->mu);
    fiv_cball_add(&v[F], &v[F], &v[S11]);
    fiv_cball_add(&v[F], &v[F], &em->inv_kn);
    fiv_cball_mul(&v[DF], &v[D12], &em->mu);
    fiv_cball_add(&v[DF], &v[DF], &v[D11]);
    if (em->f == FIV_FUNC_E2) {
        fiv_cball_add(&v[U], &v[S22], &em->inv_kt);
        fiv_cball_mul(&v[U], &v[U], &em->eps);       /* eps (S22 + 1/kt) */
        fiv_cball_mul(&v[F], &v[U], &v[S]);
        fiv_cball_set_ui(&v[T], 1);
        fiv_cball_add(&v[F], &v[F], &v[T]);
        fiv_cball_mul(&v[DF], &v[D22], &em->eps);
        fiv_cball_mul(&v[DF], &v[DF], &v[S]);
        fiv_cball_add(&v[DF], &v[DF], &v[U]);
    } else if (em->f == FIV_FUNC_E1) {
        fiv_cball_add(&v[S11], &v[S11], &em->inv_kn);
        fiv_cball_add(&v[S22], &v[S22], &em->inv_kt);
        fiv_cball_mul(&v[G], &v[S11], &v[S22]);
        fiv_cball_mul(&v[T], &v[S12], &v[S12]);
        fiv_cball_sub(&v[G], &v[G], &v[T]);
        fiv_cball_mul(&v[DG], &v[D11], &v[S22]);
        fiv_cball_mul(&v[T], &v[S11], &v[D22]);
        fiv_cball_add(&v[DG], &v[DG], &v[T]);
        fiv_cball_mul(&v[T], &v[S12], &v[D12]);
        fiv_cball_mul_si(&v[T], &v[T], 2);
        fiv_cball_sub(&v[DG], &v[DG], &v[T]);
        fiv_cball_mul(&v[G], &v[G], &em->eps);
        fiv_cball_mul(&v[DG], &v[DG], &em->eps);
        fiv_cball_mul(&v[T], &v[G], &v[S]);
        fiv_cball_add(&v[F], &v[F], &v[T]);          /* E1 = D + s eps G */
        fiv_cball_mul(&v[T], &v[DG], &v[S]);
        fiv_cball_add(&v[DF], &v[DF], &v[T]);
        fiv_cball_add(&v[DF], &v[DF], &v[G]);        /* E1' = D' + eps G + s eps G' */
    }
    return 1;
}

static void eval_fallback(fiv_eval_modal_t *em, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    fiv_err_t e;
    if (!em->fb) fiv_eval_poly_new(&em->fb, &em->fbev, &em->src, &e);
    if (em->fb_prec != em->prec) {
        em->fbev.prepare(em->fb, em->prec, &e);
        em->fb_prec = em->prec;
    }
    em->fallbacks++;
    /* zero roots are refused at set-up, so the expansion is not deflated here */
    em->fbev.eval_mp(em->fb, z, p, dp, err);
}

static void eval_mp(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    fiv_eval_modal_t *em = ctx;
    fiv_cball_t v[NB];
    for (int k = 0; k < NB; k++) fiv_cball_init(&v[k], em->prec);
    if (!modal_balls(em, v, z)) {
        for (int k = 0; k < NB; k++) fiv_cball_clear(&v[k]);
        eval_fallback(em, z, p, dp, err);
        return;
    }
    fiv_cball_t pb;
    fiv_cball_init(&pb, mpc_get_prec(p));
    fiv_cball_mul(&pb, &v[F], &v[PF]);
    mpc_set(p, pb.c, MPC_RNDNN);
    mpfr_set(err, pb.r, MPFR_RNDU);
    /* p' = Pf (F' + F Pf'/Pf): only steers the iteration, so plain centres */
    mpc_mul(dp, v[F].c, v[L].c, MPC_RNDNN);
    mpc_add(dp, dp, v[DF].c, MPC_RNDNN);
    mpc_mul(dp, dp, v[PF].c, MPC_RNDNN);
    fiv_cball_clear(&pb);
    for (int k = 0; k < NB; k++) fiv_cball_clear(&v[k]);
}

static void lead_lower(void *ctx, mpfr_t out)
{
    const fiv_eval_modal_t *em = ctx;
    mpfr_set(out, em->lead_lo, MPFR_RNDD);
}

static void abs_eval(void *ctx, const mpc_t z, mpfr_t out)
{
    const fiv_eval_modal_t *em = ctx;
    fiv_abs_horner_upper(out, em->absc, em->n, z);
}

/* Root i of the divided-out factors den_j = s^2 + 2 zeta w s + w^2: -zeta w +- w sqrt(zeta^2 - 1),
 * at z's precision, with a radius covering the handful of roundings. */
static void known_root(void *ctx, long i, mpc_t z, mpfr_t radius, long *multiplicity)
{
    const fiv_eval_modal_t *em = ctx;
    const fiv_mode_t *md = &em->m->table.modes[em->known[i]];
    mpfr_prec_t p = mpc_get_prec(z) + 32;
    mpfr_t w, zeta, d, a;
    mpfr_inits2(p, w, zeta, d, a, (mpfr_ptr)0);
    mpfr_set_str(w, md->f_hz.text, 0, MPFR_RNDN);
    mpfr_const_pi(d, MPFR_RNDN);
    mpfr_mul(w, w, d, MPFR_RNDN);
    mpfr_mul_2ui(w, w, 1, MPFR_RNDN);
    mpfr_set_str(zeta, md->zeta.text, 0, MPFR_RNDN);
    mpfr_sqr(d, zeta, MPFR_RNDN);
    mpfr_sub_ui(d, d, 1, MPFR_RNDN);                      /* zeta^2 - 1 */
    int upper = i % 2 == 0;
    if (mpfr_sgn(d) < 0) {                                /* underdamped: a conjugate pair */
        mpfr_neg(d, d, MPFR_RNDN);
        mpfr_sqrt(d, d, MPFR_RNDN);
        mpfr_mul(d, d, w, MPFR_RNDN);
        mpfr_mul(a, zeta, w, MPFR_RNDN);
        mpfr_neg(a, a, MPFR_RNDN);
        mpc_set_fr_fr(z, a, d, MPC_RNDNN);
        if (!upper) mpc_conj(z, z, MPC_RNDNN);
    } else {                                              /* overdamped: two real roots, product w^2 */
        mpfr_sqrt(d, d, MPFR_RNDN);
        mpfr_add(d, d, zeta, MPFR_RNDN);
        mpfr_mul(d, d, w, MPFR_RNDN);
        mpfr_neg(d, d, MPFR_RNDN);                        /* the larger: -w (zeta + sqrt) */
        if (!upper) {
            mpfr_sqr(a, w, MPFR_RNDN);
            mpfr_div(d, a, d, MPFR_RNDN);
        }
        mpc_set_fr(z, d, MPC_RNDNN);
    }
    mpc_abs(radius, z, MPFR_RNDU);
    mpfr_mul_2si(radius, radius, 4 - (long)mpc_get_prec(z), MPFR_RNDU); /* rounding of z plus the steps */
    *multiplicity = em->known_mult[i];
    mpfr_clears(w, zeta, d, a, (mpfr_ptr)0);
}

/* ---- set-up ---- */

/* q <- q / (s^2 + b s + w2), exact division by a known factor (the remainder, rounding only, is dropped). */
static void divide_quadratic(fiv_mpoly_t *q, const mpfr_t b, const mpfr_t w2)
{
    long n = q->degree;
    mpfr_t t;
    mpfr_init2(t, q->prec);
    /* from the top: quotient c'_{k-2} = c_k - b c'_{k-1} - w2 c'_k */
    for (long k = n; k >= 2; k--) {
        /* c_k now holds the quotient coefficient of s^(k-2) */
        mpfr_mul(t, q->c[k], b, MPFR_RNDN);
        mpfr_sub(q->c[k - 1], q->c[k - 1], t, MPFR_RNDN);
        mpfr_mul(t, q->c[k], w2, MPFR_RNDN);
        mpfr_sub(q->c[k - 2], q->c[k - 2], t, MPFR_RNDN);
    }
    for (long k = 0; k + 2 <= n; k++) mpfr_swap(q->c[k], q->c[k + 2]);
    fiv_mpoly_set_degree(q, n - 2);
    mpfr_clear(t);
}

/* The known factor den_j at precision prec: b = 2 zeta w, w2 = w^2. */
static void den_coeffs(mpfr_t b, mpfr_t w2, const fiv_mode_t *md)
{
    mpfr_t w;
    mpfr_init2(w, mpfr_get_prec(b));
    mpfr_set_str(w, md->f_hz.text, 0, MPFR_RNDN);
    mpfr_const_pi(w2, MPFR_RNDN);
    mpfr_mul(w, w, w2, MPFR_RNDN);
    mpfr_mul_2ui(w, w, 1, MPFR_RNDN);
    mpfr_sqr(w2, w, MPFR_RNDN);
    mpfr_set_str(b, md->zeta.text, 0, MPFR_RNDN);
    mpfr_mul(b, b, w, MPFR_RNDN);
    mpfr_mul_2ui(b, b, 1, MPFR_RNDN);
    mpfr_clear(w);
}

int fiv_eval_modal_new(fiv_eval_modal_t **out, fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_mpoly_t c;
    int rc = fiv_charpoly_mp(&c, m, f, 256, NULL, err);
    if (rc) return rc;
    if (mpfr_zero_p(c.c[0])) { /* the modal form has no way to deflate a root at 0 */
        fiv_mpoly_clear(&c);
        return fiv_err_set(err, FIV_EINPUT, "--method modal: p(0) = 0 for this model; use --method aberth");
    }
    fiv_eval_modal_t *em = calloc(1, sizeof *em);
    em->m = m;
    em->f = f;
    em->N = (long)m->table.n;
    em->mult = fiv_modal_multiplicities(m, f);
    em->inert = calloc((size_t)(em->N > 0 ? em->N : 1), sizeof(int));
    /* Factors of p known in closed form: den_j^k with k = the order of den_j in Pf minus the order of
     * F's pole there (none for an inert mode, one for a rank-one mode in E1). Dividing them out leaves
     * roots exactly on a pole out of the iteration, where the modal form cannot be evaluated. */
    em->known = malloc(sizeof(long) * (size_t)(4 * em->N + 1));
    em->known_mult = malloc(sizeof(long) * (size_t)(4 * em->N + 1));
    fiv_modal_d_init(&em->md, m, f);
    mpfr_t b, w2;
    mpfr_inits2(256, b, w2, (mpfr_ptr)0);
    for (long j = 0; j < em->N; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        em->inert[j] = md->a11.d == 0 && md->a12.d == 0 && md->a22.d == 0;
        int pole = em->inert[j] ? 0 : (em->mult[j] == 2 && !fiv_charpoly_double_pole(md)) ? 1 : em->mult[j];
        int k = em->mult[j] - pole;
        for (int r = 0; r < 2 * k; r++) {
            em->known[em->nknown] = j;
            em->known_mult[em->nknown++] = k;
        }
        if (k) den_coeffs(b, w2, md);
        for (int r = 0; r < k && c.degree >= 2; r++) divide_quadratic(&c, b, w2);
        em->mult[j] = pole;
        em->md.mult[j] = pole;
    }
    mpfr_clears(b, w2, (mpfr_ptr)0);
    em->n = c.degree;
    em->log2c = malloc(sizeof(double) * (size_t)(em->n + 1));
    em->absc = malloc(sizeof(mpfr_t) * (size_t)(em->n + 1));
    for (long k = 0; k <= em->n; k++) {
        mpfr_init2(em->absc[k], 64);
        mpfr_abs(em->absc[k], c.c[k], MPFR_RNDU);
        em->log2c[k] = -INFINITY;
        if (!mpfr_zero_p(c.c[k])) {
            long e;
            double mant = mpfr_get_d_2exp(&e, c.c[k], MPFR_RNDN);
            em->log2c[k] = log2(fabs(mant)) + (double)e;
        }
    }
    /* the leading coefficient is p's (each den is monic), faithful to 256 bits */
    mpfr_init2(em->lead_lo, 64);
    mpfr_abs(em->lead_lo, c.c[em->n], MPFR_RNDD);
    mpfr_mul_d(em->lead_lo, em->lead_lo, 1 - 0x1p-62, MPFR_RNDD);
    fiv_mpoly_clear(&c);
    fiv_model_source_init(&em->ms, &em->src, m, f, err);
    *out = em;
    memset(ev, 0, sizeof *ev);
    ev->ctx = em;
    ev->degree = em->n;
    ev->zero_roots = 0;
    ev->known_roots = em->nknown;
    ev->known_root = known_root;
    ev->is_real = 1;
    ev->prepare = prepare;
    ev->log2_coeffs = log2_coeffs;
    ev->newton_d = newton_d;
    ev->newton_dd = NULL; /* its double evaluation is already as accurate as the modal form allows */
    ev->eval_mp = eval_mp;
    ev->lead_lower = lead_lower;
    ev->abs_eval = abs_eval;
    ev->what = "the exact model (modal form, never expanded)";
    return FIV_OK;
}

void fiv_eval_modal_free(fiv_eval_modal_t *em)
{
    if (!em) return;
    balls_clear(em);
    fiv_eval_poly_free(em->fb);
    for (long k = 0; k <= em->n; k++) mpfr_clear(em->absc[k]);
    free(em->absc);
    mpfr_clear(em->lead_lo);
    free(em->log2c);
    free(em->mult);
    free(em->inert);
    free(em->known);
    free(em->known_mult);
    fiv_modal_d_clear(&em->md);
    free(em);
}

long fiv_eval_modal_fallbacks(const fiv_eval_modal_t *em) { return em->fallbacks; }
