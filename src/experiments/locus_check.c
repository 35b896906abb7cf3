/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The limits of the root loci (locus.h), checked on certified roots. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "fiv/charpoly.h"
#include "fiv/locus.h"
#include "fiv/match.h"
#include "fiv/modal.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"
#include "fiv/sources.h"

/* ---- the slope polynomial B = dp/d(epsN0) ----
 * p_E1 = D P Q + epsN0 s [(S11 + 1/kn)(S22 + 1/kt) - S12^2] P Q and p_E2 = P + epsN0 s (S22 + 1/kt) P are
 * affine in epsN0, so B = p(epsN0 = 2) - p(epsN0 = 1) exactly: its zeros are where p's roots go as
 * epsN0 -> inf. Each p is expanded faithfully at a working precision wp, so |B_k - computed| <=
 * 2^(1-wp) (|p2_k| + |p1_k|) + the final rounding; wp is raised until that is below 2^-prec |B_k|
 * for every coefficient, and whatever is left goes into coef_relerr: the certificate is for B itself. */
typedef struct {
    fiv_model_t m1, m2;
    fiv_func_t f;
    long degree;
} slope_t;

static int slope_get(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err)
{
    slope_t *sl = ctx;
    mpfr_prec_t wp = prec + 64, cap = 16 * prec + 2048;
    double worst;
    while (1) {
        fiv_mpoly_t p1, p2;
        int rc = fiv_charpoly_mp(&p1, &sl->m1, sl->f, wp, NULL, err);
        if (rc) return rc;
        if ((rc = fiv_charpoly_mp(&p2, &sl->m2, sl->f, wp, NULL, err))) {
            fiv_mpoly_clear(&p1);
            return rc;
        }
        if (fiv_cpoly_init(out, sl->degree, prec)) {
            fiv_mpoly_clear(&p1);
            fiv_mpoly_clear(&p2);
            return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", sl->degree + 1);
        }
        out->is_real = 1;
        mpfr_t b, e, t;
        mpfr_inits2(64, e, t, (mpfr_ptr)0);
        mpfr_init2(b, wp + 2);
        worst = 0;
        mpc_set_ui(out->c[0], 0, MPC_RNDNN); /* structural: B has the factor s */
        for (long k = 1; k <= sl->degree; k++) {
            if (k <= p2.degree) mpfr_set(b, p2.c[k], MPFR_RNDN);
            else mpfr_set_zero(b, 1);
            if (k <= p1.degree) mpfr_sub(b, b, p1.c[k], MPFR_RNDN); /* exact at wp + 2 bits: no rounding */
            mpfr_set_zero(e, 1);
            if (k <= p2.degree) mpfr_abs(t, p2.c[k], MPFR_RNDU), mpfr_add(e, e, t, MPFR_RNDU);
            if (k <= p1.degree) mpfr_abs(t, p1.c[k], MPFR_RNDU), mpfr_add(e, e, t, MPFR_RNDU);
            mpfr_mul_2si(e, e, 1 - (long)wp, MPFR_RNDU);
            double rel = mpfr_zero_p(b) ? INFINITY : mpfr_get_d(e, MPFR_RNDU) / fabs(mpfr_get_d(b, MPFR_RNDD));
            if (!(rel <= worst)) worst = rel;
            mpc_set_fr(out->c[k], b, MPC_RNDNN);
        }
        mpfr_clears(b, e, t, (mpfr_ptr)0);
        fiv_mpoly_clear(&p1);
        fiv_mpoly_clear(&p2);
        if (worst <= ldexp(1.0, -(int)prec) || wp >= cap) break;
        fiv_cpoly_clear(out);
        wp *= 2;
    }
    if (!isfinite(worst)) {
        fiv_cpoly_clear(out);
        return fiv_err_set(err, FIV_ENUM, "locus: a coefficient of the epsN0 -> inf limit polynomial cancels to 0");
    }
    /* relative to the exact B_k: worst / (1 - worst), plus the final rounding to prec */
    out->coef_relerr = worst * 1.01 + ldexp(1.0, -(int)prec);
    return FIV_OK;
}

/* ---- checks ---- */

static double w_min(const fiv_model_t *m)
{
    double w = INFINITY;
    for (size_t j = 0; j < m->table.n; j++) w = fmin(w, FIV_TWO_PI * m->table.modes[j].f_hz.d);
    return w;
}

/* Matches the roots rs to the limit points lim, fills c's counts. FIV_OK or FIV_ENOMEM (err set). */
static int judge(fiv_locus_check_t *c, const fiv_rootset_t *rs, const double complex *lim, long nl, double scale,
                 fiv_err_t *err)
{
    long *match = malloc(sizeof(long) * (size_t)(rs->n + 1));
    double *rel = malloc(sizeof(double) * (size_t)(rs->n + 1));
    c->roots = rs->n;
    c->limits = nl;
    c->matched = 0;
    c->worst = 0;
    c->left = 0;
    c->uncertified += fiv_rootset_uncertified(rs);
    c->pass = 0;
    if (!match || !rel || fiv_match_points(match, rel, rs->z, rs->n, lim, nl, scale)) {
        free(match), free(rel);
        return fiv_err_set(err, FIV_ENOMEM, "locus: out of memory matching %ld roots to %ld limits", rs->n, nl);
    }
    for (long i = 0; i < rs->n; i++) {
        if (match[i] < 0) {
            if (c->left < 8) c->left_z[c->left] = rs->z[i];
            c->left++;
            continue;
        }
        c->worst = fmax(c->worst, rel[i]);
        c->matched += rel[i] <= c->tol;
    }
    c->pass = c->matched == nl;
    free(match);
    free(rel);
    return FIV_OK;
}

/* Roots of m (model at the limit) as limit points. */
static int limit_roots(double complex **lim, long *nl, long *unc, const fiv_model_t *m, fiv_func_t f, long digits,
                       fiv_err_t *err)
{
    fiv_rootset_t rs;
    int rc = fiv_rootset_solve(&rs, m, f, digits, NULL, 0, err);
    if (rc) return rc;
    *lim = rs.z;
    *nl = rs.n;
    *unc += fiv_rootset_uncertified(&rs);
    rs.z = NULL;
    fiv_rootset_clear(&rs);
    return FIV_OK;
}

/* Poles as limit points, each den_j's pair `mult` times (mult from the function's pole factor). */
static long pole_limits(double complex *out, const fiv_model_t *m, fiv_func_t f, int only_q)
{
    long k = 0;
    double complex pair[2];
    for (size_t j = 0; j < m->table.n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        int q = !m->reduced_poles || fiv_charpoly_double_pole(md); /* the mode is in Q */
        int e1 = f == FIV_FUNC_E1 && m->c.epsN0.d != 0;
        int mult = only_q ? q : 1 + (e1 && q);
        fiv_table_t one = {(fiv_mode_t *)md, 1};
        fiv_model_t mm = {one, m->c, 0};
        fiv_uncoupled_poles(pair, &mm);
        for (int r = 0; r < mult; r++) out[k++] = pair[0], out[k++] = pair[1];
    }
    return k;
}

static int check_solve(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, const char *name, double v, int tie,
                       long digits, fiv_err_t *err)
{
    fiv_model_t mv;
    int rc = fiv_model_vary_tied(&mv, m, name, v, tie, err);
    if (rc) return rc;
    rc = fiv_rootset_solve(rs, &mv, f, digits, NULL, 0, err);
    fiv_model_clear(&mv);
    return rc;
}

static void init_check(fiv_locus_check_t *c, const char *what, double at, double tol)
{
    memset(c, 0, sizeof *c);
    snprintf(c->what, sizeof c->what, "%s", what);
    c->at = at;
    c->tol = tol;
    c->asym = NAN;
}

/* kn -> 0 (tie: kt too): the uncoupled poles. */
static int check_kn_zero(fiv_locus_check_t *c, const fiv_model_t *m, fiv_func_t f, int tie, const fiv_locus_opts_t *o,
                         fiv_err_t *err)
{
    init_check(c, "kn -> 0: every root on an uncoupled pole", 1e-2, o->tol);
    fiv_rootset_t rs;
    int rc = check_solve(&rs, m, f, "kn", c->at, tie, o->digits, err);
    if (rc) return rc;
    double complex *lim = malloc(sizeof(double complex) * (4 * m->table.n + 1));
    if (!lim) {
        fiv_rootset_clear(&rs);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    long nl = pole_limits(lim, m, f, 0);
    rc = judge(c, &rs, lim, nl, w_min(m), err);
    free(lim);
    fiv_rootset_clear(&rs);
    return rc;
}

/* kn -> inf (or kt -> inf): the roots of the rigid model; for D the vanishing pair on the asymptote. */
static int check_stiff_inf(fiv_locus_check_t *c, const fiv_model_t *m, fiv_func_t f, const char *name, int tie,
                           const fiv_locus_opts_t *o, fiv_err_t *err)
{
    char what[200];
    snprintf(what, sizeof what, "%s -> inf: roots on the zeros of %s with 1/%s = 0%s, the rest vanish", name,
             fiv_func_name(f), name, tie ? " (and 1/kt = 0)" : "");
    init_check(c, what, 1e14, o->tol);
    fiv_model_t rigid;
    int rc = fiv_model_vary_tied(&rigid, m, name, INFINITY, tie, err);
    if (rc) return rc;
    if (tie) fiv_num_from_double(&rigid.c.kt, INFINITY);
    double complex *lim = NULL;
    long nl = 0;
    rc = limit_roots(&lim, &nl, &c->uncertified, &rigid, f, o->digits, err);
    fiv_model_clear(&rigid);
    if (rc) return rc;
    fiv_rootset_t rs;
    if ((rc = check_solve(&rs, m, f, name, c->at, tie, o->digits, err))) {
        free(lim);
        return rc;
    }
    rc = judge(c, &rs, lim, nl, w_min(m), err);
    if (!rc && f == FIV_FUNC_D && !strcmp(name, "kn") && c->left > 0) {
        /* eq. 13 in the s-plane: Re s = (sum of poles - sum of zeros) / (P - Z); sum of poles = -sum 2 zeta w */
        double sp = 0, sz = 0;
        for (size_t j = 0; j < m->table.n; j++)
            sp -= 2 * m->table.modes[j].zeta.d * FIV_TWO_PI * m->table.modes[j].f_hz.d;
        for (long i = 0; i < nl; i++) sz += creal(lim[i]);
        c->has_asym = 1;
        c->asym = (sp - sz) / (double)(2 * (long)m->table.n - nl);
        c->asym_tol = 1e-3 * fmax(fabs(c->asym), 1);
        for (long i = 0; i < c->left && i < 8; i++) c->asym_err = fmax(c->asym_err, fabs(creal(c->left_z[i]) - c->asym));
        c->pass = c->pass && c->asym_err <= c->asym_tol;
    }
    free(lim);
    fiv_rootset_clear(&rs);
    return rc;
}

/* epsN0 -> 0: the roots of p_D, and the poles of Q (E1) or P (E2); one root runs off. */
static int check_eps_zero(fiv_locus_check_t *c, const fiv_model_t *m, fiv_func_t f, const fiv_locus_opts_t *o,
                          fiv_err_t *err)
{
    init_check(c, f == FIV_FUNC_E1 ? "epsN0 -> 0: roots on the zeros of D and the uncoupled poles, one runs off"
                                   : "epsN0 -> 0: roots on the uncoupled poles, one runs off",
               1e-8, o->tol);
    double complex *zd = NULL;
    long nd = 0;
    int rc;
    if (f == FIV_FUNC_E1) {
        fiv_model_t md;
        if ((rc = fiv_model_vary(&md, m, "epsN0", 0.0, err))) return rc;
        rc = limit_roots(&zd, &nd, &c->uncertified, &md, FIV_FUNC_D, o->digits, err);
        fiv_model_clear(&md);
        if (rc) return rc;
    }
    double complex *lim = malloc(sizeof(double complex) * (size_t)(nd + 2 * (long)m->table.n + 1));
    if (!lim) {
        free(zd);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    if (nd) memcpy(lim, zd, sizeof(double complex) * (size_t)nd);
    free(zd);
    long nl = nd + pole_limits(lim + nd, m, f, f == FIV_FUNC_E1);
    fiv_rootset_t rs;
    if ((rc = check_solve(&rs, m, f, "epsN0", c->at, 0, o->digits, err))) {
        free(lim);
        return rc;
    }
    rc = judge(c, &rs, lim, nl, w_min(m), err);
    free(lim);
    fiv_rootset_clear(&rs);
    return rc;
}

/* epsN0 -> inf: the zeros of the slope polynomial B. */
static int check_eps_inf(fiv_locus_check_t *c, const fiv_model_t *m, fiv_func_t f, const fiv_locus_opts_t *o,
                         fiv_err_t *err)
{
    init_check(c, f == FIV_FUNC_E1 ? "epsN0 -> inf: roots on the zeros of s[(S11 + 1/kn)(S22 + 1/kt) - S12^2] P Q"
                                   : "epsN0 -> inf: roots on the zeros of s (S22 + 1/kt) P",
               1e12, o->tol);
    slope_t sl;
    int rc = fiv_model_vary(&sl.m1, m, "epsN0", 1.0, err);
    if (rc) return rc;
    if ((rc = fiv_model_vary(&sl.m2, m, "epsN0", 2.0, err))) {
        fiv_model_clear(&sl.m1);
        return rc;
    }
    sl.f = f;
    /* degree of B from the closed form (charpoly.h's s H term): 1 + 2N + 2 #Q - 2 (rigid kn) - 2 (rigid kt) */
    long n = (long)m->table.n, nq = 0;
    for (long j = 0; j < n; j++) nq += !m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j]);
    sl.degree = f == FIV_FUNC_E1 ? 1 + 2 * n + 2 * nq - 2 * (m->c.kn.is_inf + m->c.kt.is_inf)
                                 : 1 + 2 * n - 2 * m->c.kt.is_inf;
    fiv_coef_source_t src = {&sl, sl.degree, 1, slope_get, "the epsN0 -> inf limit polynomial"};
    fiv_rootset_t lim;
    rc = fiv_rootset_solve_source(&lim, &src, o->digits, NULL, 0, err);
    fiv_model_clear(&sl.m1);
    fiv_model_clear(&sl.m2);
    if (rc) return rc;
    c->uncertified += fiv_rootset_uncertified(&lim);
    fiv_rootset_t rs;
    if ((rc = check_solve(&rs, m, f, "epsN0", c->at, 0, o->digits, err))) {
        fiv_rootset_clear(&lim);
        return rc;
    }
    rc = judge(c, &rs, lim.z, lim.n, w_min(m), err);
    fiv_rootset_clear(&lim);
    fiv_rootset_clear(&rs);
    return rc;
}

int fiv_locus_checks(fiv_locus_check_t *out, long *count, const fiv_model_t *m, fiv_func_t f,
                     const fiv_sweep_t *sw, const fiv_locus_opts_t *o, fiv_err_t *err)
{
    *count = 0;
    int rc = FIV_OK;
    int uses_kt = f != FIV_FUNC_D, eps = m->c.epsN0.d != 0;
    if (!strcmp(sw->name, "kn")) {
        int tie = o->tie_kt && uses_kt;
        if (f != FIV_FUNC_E2 || tie) { /* E2 does not depend on kn itself */
            if (!(rc = check_kn_zero(&out[*count], m, f, tie, o, err))) (*count)++;
            if (!rc && !(rc = check_stiff_inf(&out[*count], m, f, "kn", tie, o, err))) (*count)++;
        }
    } else if (!strcmp(sw->name, "kt")) {
        if (uses_kt && eps && !(rc = check_stiff_inf(&out[*count], m, f, "kt", 0, o, err))) (*count)++;
    } else if (!strcmp(sw->name, "epsN0") && uses_kt) {
        if (!(rc = check_eps_zero(&out[*count], m, f, o, err))) (*count)++;
        if (!rc && !(rc = check_eps_inf(&out[*count], m, f, o, err))) (*count)++;
    }
    return rc;
}

void fiv_locus_check_describe(char *buf, size_t size, const fiv_locus_check_t *c)
{
    int n = snprintf(buf, size, "%s: at %.3g, %ld of %ld limit points have their root within %.0e relative "
                                "(worst %.2e); %ld roots left over",
                     c->what, c->at, c->matched, c->limits, c->tol, c->worst, c->left);
    for (long i = 0; i < c->left && i < 2 && n > 0 && (size_t)n < size; i++)
        n += snprintf(buf + n, size - (size_t)n, "%s%.6g%+.6gi", i ? ", " : " (", creal(c->left_z[i]), cimag(c->left_z[i]));
    if (c->left > 0 && n > 0 && (size_t)n < size) n += snprintf(buf + n, size - (size_t)n, "%s)", c->left > 2 ? ", ..." : "");
    if (c->has_asym && n > 0 && (size_t)n < size)
        n += snprintf(buf + n, size - (size_t)n, "; asymptote Re s = %.6g 1/s (eq. 13), vanishing roots off it by %.2e",
                      c->asym, c->asym_err);
    if (c->uncertified && n > 0 && (size_t)n < size)
        n += snprintf(buf + n, size - (size_t)n, "; %ld roots uncertified", c->uncertified);
    if (n > 0 && (size_t)n < size) snprintf(buf + n, size - (size_t)n, ": %s", c->pass ? "pass" : "FAIL");
}
