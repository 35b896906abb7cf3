/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Arb's root finder as its documentation and examples/poly_roots.c use it: the exact coefficients
 * rounded into balls at prec bits, acb_poly_find_roots (Durand-Kerner, the previous level's roots as
 * start points), acb_poly_validate_roots (rigorous balls, isolated roots first), precision doubled
 * until every root is isolated and its ball gives the digits asked, or a precision cap is reached.
 * Given the trivial preprocessing of scale.c: exact zero roots deflated and s = 2^M t (exact), since
 * Arb's start points sit near the unit circle. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

#ifdef BENCH_HAVE_ARB
#include <acb_poly.h>
#include <flint/fmpq.h>

int bench_arb_available(const char **why)
{
    *why = "";
    return 1;
}

const char *bench_arb_version(void)
{
    static char v[64];
    snprintf(v, sizeof v, "Arb %s, FLINT %s", arb_version, FLINT_VERSION);
    return v;
}

/* Precision cap of the doubling loop (a multiple root never validates): the rule fiv uses for its own
 * cap (fiv_roots_prec_cap), 8 digits log2(10) + 64 log2(n + 2) bits, at least 4096, at most 65536. */
static slong prec_cap(long digits, long n)
{
    double bits = 8.0 * (double)digits * BENCH_LOG2_10 + 64.0 * log2((double)n + 2.0);
    if (bits < 4096) bits = 4096;
    if (bits > 65536) bits = 65536;
    return (slong)bits;
}

int bench_solve_arb(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    long n = p->degree, low = bench_zero_roots(p), m = n - low;
    long M = bench_balance_exponent(p, low);
    long target_bits = (long)ceil((double)s->digits * BENCH_LOG2_10);
    (void)msg;
    /* exact coefficients of q(t) = p(2^M t) / t^low */
    fmpq *cre = _fmpq_vec_init(m + 1), *cim = _fmpq_vec_init(m + 1);
    for (long j = 0; j <= m; j++) {
        fmpq_set_mpq(cre + j, p->re[j + low]);
        if (p->im) fmpq_set_mpq(cim + j, p->im[j + low]);
        if (M * j >= 0) {
            fmpq_mul_2exp(cre + j, cre + j, (ulong)(M * j));
            fmpq_mul_2exp(cim + j, cim + j, (ulong)(M * j));
        } else {
            fmpq_div_2exp(cre + j, cre + j, (ulong)(-M * j));
            fmpq_div_2exp(cim + j, cim + j, (ulong)(-M * j));
        }
    }
    acb_poly_t poly;
    acb_poly_init(poly);
    acb_ptr roots = _acb_vec_init(m > 0 ? m : 1);
    slong isolated = 0, prec_used = 0;
    int met = m == 0;
    slong cap = prec_cap(s->digits, n);
    for (slong prec = 64; m > 0 && prec <= cap; prec *= 2) {
        prec_used = prec;
        acb_poly_fit_length(poly, m + 1);
        for (long j = 0; j <= m; j++) {
            arb_set_fmpq(acb_realref(poly->coeffs + j), cre + j, prec);
            arb_set_fmpq(acb_imagref(poly->coeffs + j), cim + j, prec);
        }
        _acb_poly_set_length(poly, m + 1);
        _acb_poly_normalise(poly);
        slong maxiter = FLINT_MIN(FLINT_MAX(m, 32), prec);
        acb_poly_find_roots(roots, poly, prec == 64 ? NULL : roots, maxiter, prec);
        isolated = _acb_poly_validate_roots(roots, poly->coeffs, poly->length, prec);
        if (isolated == m) {
            met = 1;
            for (long i = 0; i < m; i++)
                if (acb_rel_accuracy_bits(roots + i) < target_bits) met = 0;
        }
        if (met) break;
    }
    bench_roots_init(out, n, 64);
    snprintf(out->info, sizeof out->info, "up to %ld bits; %ld/%ld isolated%s", (long)prec_used, (long)isolated, m,
             met ? "" : "; precision cap reached");
    mpfr_t rr, ri, az, rel;
    mpfr_inits2(64, rr, ri, az, rel, (mpfr_ptr)0);
    double tol = pow(10.0, -(double)s->digits);
    for (long i = 0; i < m; i++) {
        acb_mul_2exp_si(roots + i, roots + i, M);
        arf_srcptr xr = arb_midref(acb_realref(roots + i)), xi = arb_midref(acb_imagref(roots + i));
        slong br = arf_bits(xr), bi = arf_bits(xi);
        mpfr_prec_t prec = (mpfr_prec_t)FLINT_MAX(FLINT_MAX(br, bi), 64);
        mpfr_set_prec(out->re[i], prec);
        mpfr_set_prec(out->im[i], prec);
        arf_get_mpfr(out->re[i], xr, MPFR_RNDN);
        arf_get_mpfr(out->im[i], xi, MPFR_RNDN);
        /* |error| <= rad_re + rad_im */
        arf_t t;
        arf_init(t);
        arf_set_mag(t, arb_radref(acb_realref(roots + i)));
        arf_get_mpfr(rr, t, MPFR_RNDU);
        arf_set_mag(t, arb_radref(acb_imagref(roots + i)));
        arf_get_mpfr(ri, t, MPFR_RNDU);
        arf_clear(t);
        mpfr_add(out->rad[i], rr, ri, MPFR_RNDU);
        mpfr_hypot(az, out->re[i], out->im[i], MPFR_RNDD);
        mpfr_div(rel, out->rad[i], az, MPFR_RNDU);
        out->claimed[i] = i < isolated && mpfr_number_p(rel) && mpfr_get_d(rel, MPFR_RNDU) <= tol;
    }
    for (long i = m; i < n; i++) { /* the exact zero roots */
        mpfr_set_zero(out->rad[i], 1);
        out->claimed[i] = 1;
    }
    mpfr_clears(rr, ri, az, rel, (mpfr_ptr)0);
    _acb_vec_clear(roots, m > 0 ? m : 1);
    acb_poly_clear(poly);
    _fmpq_vec_clear(cre, m + 1);
    _fmpq_vec_clear(cim, m + 1);
    return 0;
}

#else

int bench_arb_available(const char **why)
{
    *why = "Arb not found at configure time (Debian package libflint-arb-dev): skipped";
    return 0;
}
const char *bench_arb_version(void) { return "not linked"; }
int bench_solve_arb(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    (void)out, (void)p, (void)s;
    snprintf(msg, 256, "Arb not linked");
    return 2;
}

#endif
