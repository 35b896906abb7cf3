/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/charpoly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/qpoly.h"
#include "modal_internal.h"
#include "thread_rule.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* Model quantities at one working precision, derived by the modal form's one derivation
 * (modal_params.h). In magnitude mode every input is replaced by its absolute value and every
 * subtraction by an addition, so the same expansion yields, for each coefficient, the sum of the
 * absolute values of its terms: the scale its rounding error lives on. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole, *inert;   /* unused by the expansion (modal_params.h sets them) */
    mpfr_prec_t prec;
    mpfr_t *w2, *b;            /* w_j^2 and 2 zeta_j w_j */
    mpfr_t *a11, *a12, *a22;
    mpfr_t *det;               /* unused by the expansion (modal_params.h sets it) */
    double *split_w;           /* likewise */
    mpfr_t mu, inv_kn, inv_kt, eps;
    mpfr_t *aD;                /* a11 + mu a12 */
} expand_in_t;

#define PM_T expand_in_t
#define PM_R mpfr_t
#define PM_R_INIT(x) mpfr_init2(*(x), p->prec)
#define PM_R_CLEAR(x) mpfr_clear(*(x))
#define PM_SET_NUM(x, num) fiv_num_get_mpfr(*(x), (num))
#define PM_SET_PI(x) mpfr_const_pi(*(x), MPFR_RNDN)
#define PM_SET_0(x) mpfr_set_zero(*(x), 1)
#define PM_MUL(z, x, y) mpfr_mul(*(z), *(x), *(y), MPFR_RNDN)
#define PM_MUL_2(z, x) mpfr_mul_2ui(*(z), *(x), 1, MPFR_RNDN)
#define PM_INV(z, x) mpfr_ui_div(*(z), 1, *(x), MPFR_RNDN)
#define PM_SET_DET(x, md) ((void)(md), mpfr_set_zero(*(x), 1)) /* the expansion never reads det */
#define PM_FN params_init
#define PM_CLEAR_FN params_clear
#include "modal_params.h"

static int in_init(expand_in_t *in, const fiv_model_t *m, mpfr_prec_t wp, int magnitude)
{
    in->prec = wp;
    in->aD = NULL;
    if (params_init(in, m, FIV_FUNC_D, NULL, NULL)) return FIV_ENOMEM;
    long n = in->n;
    if (!(in->aD = malloc(sizeof(mpfr_t) * (size_t)(n > 0 ? n : 1)))) {
        params_clear(in);
        return FIV_ENOMEM;
    }
    if (magnitude) mpfr_abs(in->mu, in->mu, MPFR_RNDN);
    for (long j = 0; j < n; j++) {
        if (magnitude) {
            mpfr_abs(in->a11[j], in->a11[j], MPFR_RNDN);
            mpfr_abs(in->a12[j], in->a12[j], MPFR_RNDN);
            mpfr_abs(in->a22[j], in->a22[j], MPFR_RNDN);
        }
        mpfr_init2(in->aD[j], wp);
        mpfr_mul(in->aD[j], in->mu, in->a12[j], MPFR_RNDN);
        mpfr_add(in->aD[j], in->aD[j], in->a11[j], MPFR_RNDN);
    }
    return FIV_OK;
}

static void in_clear(expand_in_t *in)
{
    for (long j = 0; j < in->n; j++) mpfr_clear(in->aD[j]);
    free(in->aD);
    params_clear(in);
}

/* p <- p * (s^2 + b s + w2), in place, degree grows by two. FIV_ENOMEM leaves p as it was. */
static int mul_quadratic(fiv_mpoly_t *p, const mpfr_t w2, const mpfr_t b, mpfr_t t)
{
    long n = p->degree;
    if (fiv_mpoly_set_degree(p, n + 2)) return FIV_ENOMEM;
    for (long k = n + 2; k >= 0; k--) {
        /* new c_k = c_{k-2} + b c_{k-1} + w2 c_k, with the old coefficients */
        if (k <= n) mpfr_mul(p->c[k], p->c[k], w2, MPFR_RNDN);
        else mpfr_set_zero(p->c[k], 1);
        if (k - 1 >= 0 && k - 1 <= n) {
            mpfr_mul(t, p->c[k - 1], b, MPFR_RNDN);
            mpfr_add(p->c[k], p->c[k], t, MPFR_RNDN);
        }
        if (k - 2 >= 0 && k - 2 <= n) mpfr_add(p->c[k], p->c[k], p->c[k - 2], MPFR_RNDN);
    }
    return FIV_OK;
}

/* Expansion state after the first k modes, with PQ = prod den_j^(1 + dbl_j) (dbl_j = 1 for a mode
 * whose double pole survives in E1, see fiv_charpoly_double_pole):
 *   W_x = S_x PQ for x in {D, 11, 22, 12} (S_D = S11 + mu S12),  H = G PQ for E1,
 *   G = (S11 + 1/kn)(S22 + 1/kt) - S12^2.
 * Adding mode k (den = s^2 + b s + w2, delta = a11 a22 - a12^2):
 *   X = a11 (W22 + PQ/kt) + a22 (W11 + PQ/kn) - 2 a12 W12            (old W, PQ)
 *   H <- (H den + X) den + delta PQ   if dbl,   H den + X   otherwise
 *   W_x <- (W_x den + a_x PQ) den     if dbl,   W_x den + a_x PQ otherwise
 *   PQ <- PQ den^(1 + dbl). */
typedef struct {
    fiv_mpoly_t PQ, W[4], H;
} expand_state_t;

enum { W_D = 0, W_11 = 1, W_22 = 2, W_12 = 3 };

/* r += x * a, with x = mpfr */
static int axpy(fiv_mpoly_t *r, const mpfr_t x, const fiv_mpoly_t *a) { return fiv_mpoly_addmul_shift(r, a, x, 0); }

/* Every step below that allocates leaves its polynomial as it was when it cannot (mpoly.h), so the
 * expansion goes on safely and its failures are collected in `bad` (non-zero: out of memory). */
static int add_mode(expand_state_t *st, const expand_in_t *in, long j, int need_w, int need_h,
                     int dbl, int magnitude, mpfr_t t, mpfr_t x)
{
    const mpfr_t *a[4] = {&in->aD[j], &in->a11[j], &in->a22[j], &in->a12[j]};
    const mpfr_t *w2 = &in->w2[j], *b = &in->b[j];
    int bad = 0;
    if (need_h) {
        fiv_mpoly_t X;
        bad |= fiv_mpoly_init(&X, 0, st->PQ.prec);
        bad |= axpy(&X, in->a11[j], &st->W[W_22]);
        mpfr_mul(x, in->a11[j], in->inv_kt, MPFR_RNDN);
        bad |= axpy(&X, x, &st->PQ);
        bad |= axpy(&X, in->a22[j], &st->W[W_11]);
        mpfr_mul(x, in->a22[j], in->inv_kn, MPFR_RNDN);
        bad |= axpy(&X, x, &st->PQ);
        mpfr_mul_si(x, in->a12[j], magnitude ? 2 : -2, MPFR_RNDN);
        bad |= axpy(&X, x, &st->W[W_12]);
        bad |= mul_quadratic(&st->H, *w2, *b, t);
        mpfr_set_ui(x, 1, MPFR_RNDN);
        bad |= axpy(&st->H, x, &X);
        if (dbl) {
            bad |= mul_quadratic(&st->H, *w2, *b, t);
            /* delta = a11 a22 - a12^2 (magnitude: |a11 a22| + a12^2) */
            mpfr_mul(x, in->a11[j], in->a22[j], MPFR_RNDN);
            mpfr_sqr(t, in->a12[j], MPFR_RNDN);
            if (magnitude) mpfr_add(x, x, t, MPFR_RNDN);
            else mpfr_sub(x, x, t, MPFR_RNDN);
            bad |= axpy(&st->H, x, &st->PQ);
        }
        fiv_mpoly_clear(&X);
    }
    for (int q = 0; q < 4; q++) {
        if (!(need_w & (1 << q))) continue;
        bad |= mul_quadratic(&st->W[q], *w2, *b, t);
        bad |= axpy(&st->W[q], *a[q], &st->PQ);
        if (dbl) bad |= mul_quadratic(&st->W[q], *w2, *b, t);
    }
    bad |= mul_quadratic(&st->PQ, *w2, *b, t);
    if (dbl) bad |= mul_quadratic(&st->PQ, *w2, *b, t);
    return bad;
}

enum { NEED_D = 1 << W_D, NEED_11 = 1 << W_11, NEED_22 = 1 << W_22, NEED_12 = 1 << W_12 };

/* The expansion at working precision wp; magnitude != 0 gives the term magnitudes instead. */
static int expand(fiv_mpoly_t *out, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t wp, int magnitude)
{
    expand_in_t in;
    if (in_init(&in, m, wp, magnitude)) return FIV_ENOMEM;
    int has_eps = !mpfr_zero_p(in.eps);
    int need_h = f == FIV_FUNC_E1 && has_eps;
    int need_w = f == FIV_FUNC_D ? NEED_D : f == FIV_FUNC_E2 ? (has_eps ? NEED_22 : 0)
               : need_h ? NEED_D | NEED_11 | NEED_22 | NEED_12 : NEED_D;
    expand_state_t st;
    mpfr_t t, x;
    mpfr_inits2(wp, t, x, (mpfr_ptr)0);
    int bad = fiv_mpoly_init(&st.PQ, 0, wp) | fiv_mpoly_init(&st.H, 0, wp);
    for (int q = 0; q < 4; q++) bad |= fiv_mpoly_init(&st.W[q], 0, wp);
    if (!bad) {
        mpfr_set_ui(st.PQ.c[0], 1, MPFR_RNDN);
        mpfr_mul(st.H.c[0], in.inv_kn, in.inv_kt, MPFR_RNDN); /* G with no mode: 1/(kn kt) */
    }
    for (long j = 0; j < in.n && !bad; j++) {
        int dbl = need_h && (!m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j]));
        bad |= add_mode(&st, &in, j, need_w, need_h, dbl, magnitude, t, x);
    }
    if (!bad && !(bad = fiv_mpoly_set_degree(out, 0))) mpfr_set_zero(out->c[0], 1);
    if (!bad && f == FIV_FUNC_E2) { /* E2 P = P + s eps (W22 + P/kt) */
        bad |= fiv_mpoly_set(out, &st.PQ);
        if (has_eps) {
            bad |= axpy(&st.W[W_22], in.inv_kt, &st.PQ);
            bad |= fiv_mpoly_addmul_shift(out, &st.W[W_22], in.eps, 1);
        }
    } else if (!bad) { /* D P Q = W_D + PQ/kn, and for E1 + s eps H */
        bad |= fiv_mpoly_set(out, &st.W[W_D]);
        bad |= axpy(out, in.inv_kn, &st.PQ);
        if (need_h) bad |= fiv_mpoly_addmul_shift(out, &st.H, in.eps, 1);
    }
    mpfr_clears(t, x, (mpfr_ptr)0);
    fiv_mpoly_clear(&st.PQ);
    for (int q = 0; q < 4; q++) fiv_mpoly_clear(&st.W[q]);
    fiv_mpoly_clear(&st.H);
    in_clear(&in);
    return bad ? FIV_ENOMEM : FIV_OK;
}

int fiv_charpoly_lead(mpfr_t out, const fiv_model_t *m, fiv_func_t f)
{
    /* the model's parameters as the expansion reads them (modal_params.h), 64 bits beyond out's */
    expand_in_t in;
    in.prec = mpfr_get_prec(out) + 64;
    if (params_init(&in, m, FIV_FUNC_D, NULL, NULL)) return FIV_ENOMEM;
    mpfr_t sD, s11, t;
    mpfr_inits2(in.prec, sD, s11, t, (mpfr_ptr)0);
    mpfr_set_zero(sD, 1);
    mpfr_set_zero(s11, 1);
    for (long j = 0; j < in.n; j++) {
        mpfr_add(s11, s11, in.a11[j], MPFR_RNDN);
        mpfr_mul(t, in.mu, in.a12[j], MPFR_RNDN);
        mpfr_add(t, t, in.a11[j], MPFR_RNDN);
        mpfr_add(sD, sD, t, MPFR_RNDN);
    }
    int kn_fin = !mpfr_zero_p(in.inv_kn), kt_fin = !mpfr_zero_p(in.inv_kt), has_eps = !mpfr_zero_p(in.eps);
    if (f == FIV_FUNC_E2) {
        if (has_eps && kt_fin) mpfr_mul(out, in.eps, in.inv_kt, MPFR_RNDN);
        else mpfr_set_ui(out, 1, MPFR_RNDN);
    } else if (f == FIV_FUNC_D || !has_eps || !kt_fin) {
        /* D, E1 = D, and E1 with rigid tangential contact: p_D P Q leads */
        mpfr_set(out, kn_fin ? in.inv_kn : sD, MPFR_RNDN);
    } else {
        mpfr_mul(t, in.eps, in.inv_kt, MPFR_RNDN);
        mpfr_mul(out, t, kn_fin ? in.inv_kn : s11, MPFR_RNDN);
    }
    mpfr_clears(sD, s11, t, (mpfr_ptr)0);
    params_clear(&in);
    return FIV_OK;
}

/* A number's exact rational value (decimal text, or the hexadecimal of a double). */
static void num_to_q(mpq_t q, const fiv_num_t *x)
{
    if (strstr(x->text, "0x") || strstr(x->text, "0X")) {
        mpfr_t v;
        mpfr_init2(v, 64);
        mpfr_set_str(v, x->text, 0, MPFR_RNDN); /* exact: a double's hex text */
        mpfr_get_q(q, v);
        mpfr_clear(v);
    } else if (fiv_q_set_decimal(q, x->text, NULL) != FIV_OK) {
        mpq_set_d(q, x->d);
    }
}

int fiv_charpoly_double_pole(const fiv_mode_t *md)
{
    mpq_t a11, a22, a12, l, r;
    mpq_inits(a11, a22, a12, l, r, (mpq_ptr)0);
    num_to_q(a11, &md->a11);
    num_to_q(a22, &md->a22);
    num_to_q(a12, &md->a12);
    mpq_mul(l, a11, a22);
    mpq_mul(r, a12, a12);
    int dbl = !mpq_equal(l, r);
    mpq_clears(a11, a22, a12, l, r, (mpq_ptr)0);
    return dbl;
}

long fiv_charpoly_degree(const fiv_model_t *m, fiv_func_t f)
{
    long n = (long)m->table.n, dbl = 0;
    int kn_fin = !m->c.kn.is_inf, kt_fin = !m->c.kt.is_inf, eps = m->c.epsN0.d != 0.0;
    if (n == 0) return kn_fin ? 0 : -1;
    long dD = kn_fin ? 2 * n : 2 * n - 2;
    switch (f) {
    case FIV_FUNC_D: return dD;
    case FIV_FUNC_E2: return eps && kt_fin ? 2 * n + 1 : 2 * n;
    default:
        if (!eps) return dD; /* E1 = D: p_E1 = p_D */
        for (long j = 0; j < n; j++) dbl += !m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j]);
        {
            long dDPQ = dD + 2 * dbl, dsH = 1 + 2 * n + 2 * dbl - 2 * (!kn_fin + !kt_fin);
            return dDPQ > dsH ? dDPQ : dsH;
        }
    }
}

/* Bound on the relative error of the expansion's terms at working precision wp: every term is a
 * product of at most 2N + 4 rounded factors built with a few roundings each, summed; a generous
 * count of roundings per term times the unit roundoff. */
static double gamma_count(long n) { return (double)(16 * n + 64); }

/* The bound as a double, for wp <= 1000 (2^-wp is then a normal double). */
static double gamma_bound(long n, mpfr_prec_t wp) { return gamma_count(n) * ldexp(1.0, -(int)wp); }

/* Highest k with mag_k != 0 (-1 if none). */
static long top_nonzero(const fiv_mpoly_t *mag)
{
    long k = mag->degree;
    while (k >= 0 && mpfr_zero_p(mag->c[k])) k--;
    return k;
}

/* Measured serial cost of one pass of the expansion, per squared mode count (each mode updates six
 * polynomials of degree up to 4N, some 70 MPFR operations a coefficient): both passes took about 19 s
 * at 2500 modes (1 and 2 limbs). The rule needs the order of magnitude only. */
#define FIV_NS_EXPAND_PASS_PER_MODE2 1400.0

/* The magnitude pass (64 bits) and the first value pass (wp) are independent: on two threads, where
 * the rule says they pay, they run side by side; each does the same operations in the same order as
 * alone, so the coefficients are the same bits either way. Non-zero: out of memory. */
static int expand_both(fiv_mpoly_t *mag, fiv_mpoly_t *val, const fiv_model_t *m, fiv_func_t f,
                       mpfr_prec_t wp)
{
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    double n = (double)m->table.n;
    int par = fiv_threads_pay(threads, FIV_NS_EXPAND_PASS_PER_MODE2 * n * n);
    int bad_mag = 0, bad_val = 0;
#pragma omp parallel sections num_threads(2) if (par)
    {
#pragma omp section
        bad_mag = fiv_mpoly_init(mag, 0, 64) || expand(mag, m, f, 64, 1);
#pragma omp section
        bad_val = fiv_mpoly_init(val, 0, wp) || expand(val, m, f, wp, 0);
    }
    (void)par;
    return bad_mag || bad_val;
}

int fiv_charpoly_mp(fiv_mpoly_t *p, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec,
                    fiv_charpoly_info_t *info, fiv_err_t *err)
{
    if (prec < 2 || prec > (1L << 24))
        return fiv_err_set(err, FIV_EINPUT, "precision %ld bits out of range", (long)prec);
    if (m->table.n == 0) return fiv_err_set(err, FIV_EINPUT, "the model has no modes");
    long n = (long)m->table.n;
    mpfr_prec_t cap = 16 * prec + 1024;
    mpfr_prec_t wp = prec + 32 + (mpfr_prec_t)ceil(log2((double)(16 * n + 64)));
    fiv_mpoly_t mag = {-1, NULL, 0}, val = {-1, NULL, 0};
    if (expand_both(&mag, &val, m, f, wp)) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
    }
    long sdeg = top_nonzero(&mag);
    if (sdeg < 0) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_EINPUT, "%s vanishes identically for this model",
                           fiv_func_name(f));
    }
    double worst = 0;
    long zeroed = 0;
    for (;;) {
        /* deficit: how many more bits the worst coefficient needs */
        /* the bound's power of two apart: 2^-wp is no double past 1074 bits, where an exact
         * cancellation takes the loop (it read as a zero bound, which stopped the loop and kept the
         * rounding residue of a cancelled coefficient as its value) */
        double gc = gamma_count(n), need = 0;
        worst = 0;
        for (long k = 0; k <= sdeg; k++) {
            if (mpfr_zero_p(mag.c[k])) continue;
            double ratio; /* bound on |error| / |c_k|, as a log2 */
            if (mpfr_zero_p(val.c[k])) ratio = INFINITY;
            else {
                long e_mag, e_val;
                double mm = mpfr_get_d_2exp(&e_mag, mag.c[k], MPFR_RNDN);
                double vv = fabs(mpfr_get_d_2exp(&e_val, val.c[k], MPFR_RNDN));
                ratio = log2(gc * mm / vv) + (double)(e_mag - e_val - wp);
            }
            double deficit = ratio + (double)prec + 1;
            if (deficit > need) need = deficit;
            if (ratio > worst || worst == 0) worst = ratio;
        }
        if (need <= 0 || wp >= cap) break;
        mpfr_prec_t next = wp + (mpfr_prec_t)(isinf(need) ? prec : ceil(need)) + 32;
        wp = next > cap ? cap : next;
        fiv_mpoly_clear(&val); /* the value pass again, at wp */
        if (fiv_mpoly_init(&val, 0, wp) || expand(&val, m, f, wp, 0)) {
            fiv_mpoly_clear(&mag);
            fiv_mpoly_clear(&val);
            return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
        }
    }
    /* At the cap, coefficients whose bound still exceeds their value cancel to zero. */
    for (long k = 0; k <= sdeg; k++) {
        if (mpfr_zero_p(mag.c[k]) || mpfr_zero_p(val.c[k])) continue;
        mpfr_t bound;
        mpfr_init2(bound, 64);
        mpfr_mul_ui(bound, mag.c[k], (unsigned long)gamma_count(n), MPFR_RNDU);
        mpfr_mul_2si(bound, bound, -(long)wp, MPFR_RNDU); /* exact */
        if (mpfr_cmpabs(val.c[k], bound) <= 0) {
            mpfr_set_zero(val.c[k], 1);
            zeroed++;
        }
        mpfr_clear(bound);
    }
    long deg = sdeg;
    while (deg > 0 && mpfr_zero_p(val.c[deg])) deg--;
    long trimmed = sdeg - deg;
    for (long k = deg + 1; k <= sdeg; k++)
        if (!mpfr_zero_p(mag.c[k])) zeroed--; /* counted as trimmed, not as interior zeros */
    if (deg == 0 && mpfr_zero_p(val.c[0])) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_EINPUT, "%s cancels to zero for this model", fiv_func_name(f));
    }
    if (fiv_mpoly_init(p, deg, prec)) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", deg + 1);
    }
    for (long k = 0; k <= deg; k++) mpfr_set(p->c[k], val.c[k], MPFR_RNDN);
    if (info) {
        info->structural_degree = sdeg;
        info->trimmed = trimmed;
        info->zeroed = zeroed > 0 ? zeroed : 0;
        info->work_prec = wp;
        info->max_relerr = exp2(worst);
    }
    fiv_mpoly_clear(&mag);
    fiv_mpoly_clear(&val);
    return FIV_OK;
}

int fiv_charpoly_double(fiv_xpoly_t *p, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_mpoly_t ref, val, mag;
    int rc = fiv_charpoly_mp(&ref, m, f, 128, NULL, err); /* the degree, its trimming, the reference */
    if (rc) return rc;
    int bad = fiv_mpoly_init(&val, 0, 53) | fiv_mpoly_init(&mag, 0, 64);
    if (bad || expand(&val, m, f, 53, 0) || expand(&mag, m, f, 64, 1)) {
        fiv_mpoly_clear(&val);
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&ref);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
    }
    double g = gamma_bound((long)m->table.n, 53);
    size_t len = (size_t)(ref.degree + 1);
    p->degree = ref.degree;
    p->mant = malloc(sizeof(double) * len);
    p->exp2 = malloc(sizeof(long) * len);
    p->relerr = malloc(sizeof(double) * len);
    p->relerr_bound = malloc(sizeof(double) * len);
    if (!p->mant || !p->exp2 || !p->relerr || !p->relerr_bound) {
        fiv_xpoly_clear(p);
        fiv_mpoly_clear(&val);
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&ref);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", p->degree + 1);
    }
    mpfr_t d;
    mpfr_init2(d, 128);
    for (long k = 0; k <= p->degree; k++) {
        p->mant[k] = 0;
        p->exp2[k] = 0;
        p->relerr[k] = 0;
        p->relerr_bound[k] = 0;
        if (mpfr_zero_p(ref.c[k])) continue; /* cancels exactly: written as 0 */
        p->mant[k] = mpfr_get_d_2exp(&p->exp2[k], val.c[k], MPFR_RNDN);
        mpfr_sub(d, val.c[k], ref.c[k], MPFR_RNDN);
        mpfr_div(d, d, ref.c[k], MPFR_RNDN);
        p->relerr[k] = fabs(mpfr_get_d(d, MPFR_RNDU));
        mpfr_div(d, mag.c[k], ref.c[k], MPFR_RNDU);
        p->relerr_bound[k] = g * fabs(mpfr_get_d(d, MPFR_RNDU));
    }
    mpfr_clear(d);
    fiv_mpoly_clear(&mag);
    fiv_mpoly_clear(&val);
    fiv_mpoly_clear(&ref);
    return FIV_OK;
}

void fiv_xpoly_clear(fiv_xpoly_t *p)
{
    free(p->mant);
    free(p->exp2);
    free(p->relerr);
    free(p->relerr_bound);
    p->mant = NULL;
    p->exp2 = NULL;
    p->relerr = p->relerr_bound = NULL;
}
