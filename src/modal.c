#include "fiv/modal.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/charpoly.h"

int *fiv_modal_multiplicities(const fiv_model_t *m, fiv_func_t f)
{
    int *mult = malloc(sizeof(int) * (m->table.n > 0 ? m->table.n : 1));
    int e1 = f == FIV_FUNC_E1 && m->c.epsN0.d != 0.0;
    for (size_t j = 0; j < m->table.n; j++)
        mult[j] = 1 + (e1 && (!m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j])));
    return mult;
}

/* ---- double ---- */

int fiv_modal_d_init(fiv_modal_d_t *e, const fiv_model_t *m, fiv_func_t f)
{
    long n = (long)m->table.n;
    e->n = n;
    e->f = f;
    double **arrays[] = {&e->w2, &e->b, &e->a11, &e->a12, &e->a22};
    for (size_t k = 0; k < 5; k++) *arrays[k] = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    for (long j = 0; j < n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        double w = 6.283185307179586476925286766559 * md->f_hz.d; /* 2 pi f */
        e->w2[j] = w * w;
        e->b[j] = 2 * md->zeta.d * w;
        e->a11[j] = md->a11.d;
        e->a12[j] = md->a12.d;
        e->a22[j] = md->a22.d;
    }
    e->mu = m->c.mu.d;
    e->inv_kn = 1.0 / m->c.kn.d; /* 1/inf = 0 */
    e->inv_kt = 1.0 / m->c.kt.d;
    e->eps = m->c.epsN0.d;
    e->mult = fiv_modal_multiplicities(m, f);
    return 0;
}

void fiv_modal_d_clear(fiv_modal_d_t *e)
{
    free(e->w2);
    free(e->b);
    free(e->a11);
    free(e->a12);
    free(e->a22);
    free(e->mult);
}

void fiv_modal_d_eval(const fiv_modal_d_t *e, double complex s, double complex *F, double complex *dF,
                      double complex *P_mant, long *P_exp, double complex *dlogP)
{
    fiv_modal_d_eval_mag(e, s, F, dF, P_mant, P_exp, dlogP, NULL);
}

void fiv_modal_d_eval_mag(const fiv_modal_d_t *e, double complex s, double complex *F, double complex *dF,
                          double complex *P_mant, long *P_exp, double complex *dlogP, double *Fmag)
{
    double m11 = 0, m12 = 0, m22 = 0, as = cabs(s);
    double complex S11 = 0, S12 = 0, S22 = 0, dS11 = 0, dS12 = 0, dS22 = 0, L = 0, Pm = 1;
    long Pe = 0;
    for (long j = 0; j < e->n; j++) {
        double complex den = (s + e->b[j]) * s + e->w2[j];
        double complex dden = 2 * s + e->b[j];
        double complex r = 1 / den, r2 = -dden * r * r;
        /* |1/den| times den's own conditioning at s: its rounding error relative to |den| */
        double mr = cabs(r) * (1 + (as * as + e->b[j] * as + e->w2[j]) * cabs(r));
        m11 += fabs(e->a11[j]) * mr;
        m12 += fabs(e->a12[j]) * mr;
        m22 += fabs(e->a22[j]) * mr;
        S11 += e->a11[j] * r;
        S12 += e->a12[j] * r;
        S22 += e->a22[j] * r;
        dS11 += e->a11[j] * r2;
        dS12 += e->a12[j] * r2;
        dS22 += e->a22[j] * r2;
        L += e->mult[j] * dden * r;
        Pm *= e->mult[j] == 2 ? den * den : den;
        int ex;
        double big = fmax(fabs(creal(Pm)), fabs(cimag(Pm)));
        if (big != 0 && isfinite(big)) { /* keep the mantissa near 1 so P never overflows */
            frexp(big, &ex);
            Pm = ldexp(creal(Pm), -ex) + I * ldexp(cimag(Pm), -ex);
            Pe += ex;
        }
    }
    double complex val, der;
    double complex D = S11 + e->mu * S12 + e->inv_kn, dD = dS11 + e->mu * dS12;
    if (e->f == FIV_FUNC_D) {
        val = D;
        der = dD;
    } else if (e->f == FIV_FUNC_E2) {
        double complex B = S22 + e->inv_kt;
        val = 1 + s * e->eps * B;
        der = e->eps * B + s * e->eps * dS22;
    } else {
        double complex A = S11 + e->inv_kn, B = S22 + e->inv_kt;
        double complex G = A * B - S12 * S12;
        double complex dG = dS11 * B + A * dS22 - 2 * S12 * dS12;
        val = D + s * e->eps * G;
        der = dD + e->eps * G + s * e->eps * dG;
    }
    if (Fmag) {
        double mD = m11 + fabs(e->mu) * m12 + e->inv_kn;
        if (e->f == FIV_FUNC_D) *Fmag = mD;
        else if (e->f == FIV_FUNC_E2) *Fmag = 1 + as * e->eps * (m22 + e->inv_kt);
        else *Fmag = mD + as * e->eps * ((m11 + e->inv_kn) * (m22 + e->inv_kt) + m12 * m12);
    }
    if (F) *F = val;
    if (dF) *dF = der;
    if (P_mant) *P_mant = Pm;
    if (P_exp) *P_exp = Pe;
    if (dlogP) *dlogP = L;
}

/* ---- multiprecision ---- */

int fiv_modal_mp_init(fiv_modal_mp_t *e, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec)
{
    long n = (long)m->table.n;
    e->n = n;
    e->f = f;
    e->prec = prec;
    mpfr_t **arrays[] = {&e->w2, &e->b, &e->a11, &e->a12, &e->a22};
    for (size_t k = 0; k < 5; k++) {
        *arrays[k] = malloc(sizeof(mpfr_t) * (size_t)(n > 0 ? n : 1));
        for (long j = 0; j < n; j++) mpfr_init2((*arrays[k])[j], prec);
    }
    mpfr_t w;
    mpfr_init2(w, prec);
    for (long j = 0; j < n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        fiv_num_get_mpfr(w, &md->f_hz);
        mpfr_const_pi(e->b[j], MPFR_RNDN);
        mpfr_mul(w, w, e->b[j], MPFR_RNDN);
        mpfr_mul_2ui(w, w, 1, MPFR_RNDN);
        mpfr_sqr(e->w2[j], w, MPFR_RNDN);
        fiv_num_get_mpfr(e->b[j], &md->zeta);
        mpfr_mul(e->b[j], e->b[j], w, MPFR_RNDN);
        mpfr_mul_2ui(e->b[j], e->b[j], 1, MPFR_RNDN);
        fiv_num_get_mpfr(e->a11[j], &md->a11);
        fiv_num_get_mpfr(e->a12[j], &md->a12);
        fiv_num_get_mpfr(e->a22[j], &md->a22);
    }
    mpfr_clear(w);
    mpfr_inits2(prec, e->mu, e->inv_kn, e->inv_kt, e->eps, (mpfr_ptr)0);
    fiv_num_get_mpfr(e->mu, &m->c.mu);
    fiv_num_get_mpfr(e->eps, &m->c.epsN0);
    fiv_num_get_mpfr(e->inv_kn, &m->c.kn);
    fiv_num_get_mpfr(e->inv_kt, &m->c.kt);
    mpfr_ui_div(e->inv_kn, 1, e->inv_kn, MPFR_RNDN);
    mpfr_ui_div(e->inv_kt, 1, e->inv_kt, MPFR_RNDN);
    e->mult = fiv_modal_multiplicities(m, f);
    return 0;
}

void fiv_modal_mp_clear(fiv_modal_mp_t *e)
{
    mpfr_t *arrays[] = {e->w2, e->b, e->a11, e->a12, e->a22};
    for (size_t k = 0; k < 5; k++) {
        for (long j = 0; j < e->n; j++) mpfr_clear(arrays[k][j]);
        free(arrays[k]);
    }
    mpfr_clears(e->mu, e->inv_kn, e->inv_kt, e->eps, (mpfr_ptr)0);
    free(e->mult);
}

void fiv_modal_mp_eval(const fiv_modal_mp_t *e, const mpc_t s, mpc_ptr F, mpc_ptr dF, mpc_ptr P, mpc_ptr dP)
{
    mpfr_prec_t p = e->prec;
    enum { S11, S12, S22, D11, D12, D22, L, PP, DEN, DDEN, R, R2, T, A, B, G, DG, U, NT };
    mpc_t v[NT];
    for (int k = 0; k < NT; k++) mpc_init2(v[k], p), mpc_set_ui(v[k], 0, MPC_RNDNN);
    mpc_set_ui(v[PP], 1, MPC_RNDNN);
    for (long j = 0; j < e->n; j++) {
        mpc_add_fr(v[DEN], s, e->b[j], MPC_RNDNN);       /* den = (s + b) s + w2 */
        mpc_mul(v[DEN], v[DEN], s, MPC_RNDNN);
        mpc_add_fr(v[DEN], v[DEN], e->w2[j], MPC_RNDNN);
        mpc_mul_2ui(v[DDEN], s, 1, MPC_RNDNN);           /* den' = 2 s + b */
        mpc_add_fr(v[DDEN], v[DDEN], e->b[j], MPC_RNDNN);
        mpc_ui_div(v[R], 1, v[DEN], MPC_RNDNN);
        mpc_sqr(v[R2], v[R], MPC_RNDNN);
        mpc_mul(v[R2], v[R2], v[DDEN], MPC_RNDNN);
        mpc_neg(v[R2], v[R2], MPC_RNDNN);                /* -den'/den^2 */
        const mpfr_t *a[3] = {&e->a11[j], &e->a12[j], &e->a22[j]};
        for (int q = 0; q < 3; q++) {
            mpc_mul_fr(v[T], v[R], *a[q], MPC_RNDNN);
            mpc_add(v[S11 + q], v[S11 + q], v[T], MPC_RNDNN);
            mpc_mul_fr(v[T], v[R2], *a[q], MPC_RNDNN);
            mpc_add(v[D11 + q], v[D11 + q], v[T], MPC_RNDNN);
        }
        mpc_mul(v[T], v[DDEN], v[R], MPC_RNDNN);
        mpc_mul_ui(v[T], v[T], (unsigned long)e->mult[j], MPC_RNDNN);
        mpc_add(v[L], v[L], v[T], MPC_RNDNN);
        for (int q = 0; q < e->mult[j]; q++) mpc_mul(v[PP], v[PP], v[DEN], MPC_RNDNN);
    }
    /* D = S11 + mu S12 + 1/kn and D' into A, B */
    mpc_mul_fr(v[A], v[S12], e->mu, MPC_RNDNN);
    mpc_add(v[A], v[A], v[S11], MPC_RNDNN);
    mpc_add_fr(v[A], v[A], e->inv_kn, MPC_RNDNN);
    mpc_mul_fr(v[B], v[D12], e->mu, MPC_RNDNN);
    mpc_add(v[B], v[B], v[D11], MPC_RNDNN);
    if (e->f == FIV_FUNC_E2) {
        mpc_add_fr(v[U], v[S22], e->inv_kt, MPC_RNDNN);  /* S22 + 1/kt */
        mpc_mul_fr(v[U], v[U], e->eps, MPC_RNDNN);       /* eps (S22 + 1/kt) */
        mpc_mul(v[A], v[U], s, MPC_RNDNN);
        mpc_add_ui(v[A], v[A], 1, MPC_RNDNN);
        mpc_mul_fr(v[B], v[D22], e->eps, MPC_RNDNN);
        mpc_mul(v[B], v[B], s, MPC_RNDNN);
        mpc_add(v[B], v[B], v[U], MPC_RNDNN);
    } else if (e->f == FIV_FUNC_E1) {
        /* G = (S11 + 1/kn)(S22 + 1/kt) - S12^2, G' = S11'(S22 + 1/kt) + (S11 + 1/kn) S22' - 2 S12 S12' */
        mpc_add_fr(v[S11], v[S11], e->inv_kn, MPC_RNDNN);
        mpc_add_fr(v[S22], v[S22], e->inv_kt, MPC_RNDNN);
        mpc_mul(v[G], v[S11], v[S22], MPC_RNDNN);
        mpc_sqr(v[T], v[S12], MPC_RNDNN);
        mpc_sub(v[G], v[G], v[T], MPC_RNDNN);
        mpc_mul(v[DG], v[D11], v[S22], MPC_RNDNN);
        mpc_mul(v[T], v[S11], v[D22], MPC_RNDNN);
        mpc_add(v[DG], v[DG], v[T], MPC_RNDNN);
        mpc_mul(v[T], v[S12], v[D12], MPC_RNDNN);
        mpc_mul_2ui(v[T], v[T], 1, MPC_RNDNN);
        mpc_sub(v[DG], v[DG], v[T], MPC_RNDNN);
        mpc_mul_fr(v[G], v[G], e->eps, MPC_RNDNN);       /* eps G */
        mpc_mul_fr(v[DG], v[DG], e->eps, MPC_RNDNN);     /* eps G' */
        mpc_mul(v[T], v[G], s, MPC_RNDNN);
        mpc_add(v[A], v[A], v[T], MPC_RNDNN);            /* E1 = D + s eps G */
        mpc_mul(v[T], v[DG], s, MPC_RNDNN);
        mpc_add(v[B], v[B], v[T], MPC_RNDNN);
        mpc_add(v[B], v[B], v[G], MPC_RNDNN);            /* E1' = D' + eps G + s eps G' */
    }
    if (F) mpc_set(F, v[A], MPC_RNDNN);
    if (dF) mpc_set(dF, v[B], MPC_RNDNN);
    if (P) mpc_set(P, v[PP], MPC_RNDNN);
    if (dP) mpc_mul(dP, v[PP], v[L], MPC_RNDNN);
    for (int k = 0; k < NT; k++) mpc_clear(v[k]);
}

/* Structured condition number of a root z of p = F Pf against relative perturbations of every model
 * parameter theta (a11, a12, a22, w and zeta of each mode, mu, 1/kn, 1/kt, epsN0):
 *   kappa_modal = sum_theta |theta dp/dtheta| / (|z| |p'(z)|),
 * with everything divided by Pf (a common factor): dp/dtheta / Pf = dF/dtheta + F (dPf/dtheta) / Pf. */
double fiv_modal_cond_d(const fiv_modal_d_t *e, double complex s)
{
    double complex S11 = 0, S12 = 0, S22 = 0, F, dF, Pm, L;
    long Pe;
    fiv_modal_d_eval(e, s, &F, &dF, &Pm, &Pe, &L);
    for (long j = 0; j < e->n; j++) {
        double complex r = 1 / ((s + e->b[j]) * s + e->w2[j]);
        S11 += e->a11[j] * r, S12 += e->a12[j] * r, S22 += e->a22[j] * r;
    }
    int E1 = e->f == FIV_FUNC_E1, E2 = e->f == FIV_FUNC_E2;
    double complex se = s * e->eps, A = S11 + e->inv_kn, B = S22 + e->inv_kt;
    double sum = 0;
    for (long j = 0; j < e->n; j++) {
        double w = sqrt(e->w2[j]), zeta = w > 0 ? e->b[j] / (2 * w) : 0;
        double complex den = (s + e->b[j]) * s + e->w2[j], r = 1 / den;
        /* dF / d a_pq^(j) */
        double complex d11 = E2 ? 0 : r + (E1 ? se * B * r : 0);
        double complex d12 = E2 ? 0 : e->mu * r - (E1 ? 2 * se * S12 * r : 0);
        double complex d22 = E2 ? se * r : E1 ? se * A * r : 0;
        sum += cabs(e->a11[j] * d11) + cabs(e->a12[j] * d12) + cabs(e->a22[j] * d22);
        /* d/d den_j of F (through the sums) and of Pf (order mult_j), then den's dependence on w, zeta */
        double complex dFden = -(d11 * e->a11[j] + d12 * e->a12[j] + d22 * e->a22[j]) * r;
        double complex dpden = dFden + F * e->mult[j] * r;
        sum += cabs(w * dpden * (2 * zeta * s + 2 * w)) + cabs(zeta * dpden * 2 * w * s);
    }
    if (!E2) sum += cabs(e->mu * S12) + cabs(e->inv_kn * (1 + (E1 ? se * B : 0)));
    if (E1) sum += cabs(e->inv_kt * se * A) + cabs(e->eps * s * (A * B - S12 * S12));
    if (E2) sum += cabs(e->inv_kt * se) + cabs(se * B);
    double complex dp = dF + F * L;
    return sum / (cabs(s) * cabs(dp));
}
