/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary's CSV (boundary.h): every printed number true as printed. */
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "boundary_internal.h"
#include "fiv/constants.h"

/* The decimal exponent of v != 0: 10^e <= |v| < 10^(e+1). */
static int decade(double v)
{
    v = fabs(v);
    int e = (int)floor(log10(v));
    if (pow(10, e) > v) e--;
    if (pow(10, e + 1) <= v) e++;
    return e;
}

/* v rounded to nearest at the decimal place 10^k (|printed - v| <= 10^k / 2), at most 17 digits. */
static void at_place(char *buf, size_t size, double v, int k)
{
    if (v == 0) {
        snprintf(buf, size, "0");
        return;
    }
    int sig = decade(v) - k + 1;
    if (sig > 17) sig = 17;
    if (sig >= 1) {
        snprintf(buf, size, "%.*e", sig - 1, v);
        return;
    }
    double q = nearbyint(v / pow(10, k)); /* -1, 0 or 1 */
    if (q == 0) snprintf(buf, size, "0");
    else snprintf(buf, size, "%se%d", q < 0 ? "-1" : "1", k);
}

/* freq_hz of a disc of radius r about z: the frequency's own radius (r / 2 pi, with the rounding of
 * pi, of the division and of the centre) covered, printed at the first place 10^k >= twice it, so
 * that |printed - true| <= 10^k, one unit of the last digit printed. */
static void print_freq(char *buf, size_t size, double complex z, double r)
{
    double f = cimag(z) / (2 * FIV_PI);
    double rf = r / (2 * FIV_PI) * (1 + 1e-15) + fabs(f) * 1e-15;
    if (rf == 0) {
        at_place(buf, size, f, -300);
        return;
    }
    at_place(buf, size, f, decade(2 * rf) + (pow(10, decade(2 * rf)) < 2 * rf));
}

/* A certified growth as a bound rounded toward zero: g - r for an unstable root (it grows at least so
 * fast), g + r for a stable one, one unit nearer zero than its rounding in double, then printed to 6
 * significant digits (fewer when the radius' decade comes first) rounded toward zero by MPFR. */
static void print_growth(char *buf, size_t size, double g, double r, fiv_stability_t s)
{
    if (s == FIV_MARGINAL) {
        snprintf(buf, size, "0");
        return;
    }
    double b = s == FIV_UNSTABLE ? g - r : g + r;
    b = nextafter(b, 0);
    if (b == 0) {
        snprintf(buf, size, "0");
        return;
    }
    int sig = 6;
    if (r > 0 && decade(b) - decade(r) + 1 < sig) sig = decade(b) - decade(r) + 1;
    if (sig < 1) sig = 1;
    mpfr_t x;
    mpfr_init2(x, 53);
    mpfr_set_d(x, b, MPFR_RNDN); /* exact */
    mpfr_snprintf(buf, size, "%.*RZe", sig - 1, x);
    mpfr_clear(x);
}

int fiv_boundary_write_csv(FILE *out, const fiv_boundary_t *r)
{
    int bad = fputs("param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi\n", out) < 0;
    for (long k = 0; k < r->n && !bad; k++) {
        const fiv_crossing_t *x = &r->crossing[k];
        char lo[40], hi[40], f[48], glo[48], ghi[48];
        fiv_shortest_decimal(lo, x->lo);
        fiv_shortest_decimal(hi, x->hi);
        print_freq(f, sizeof f, x->z_lo, x->radius_lo);
        print_growth(glo, sizeof glo, creal(x->z_lo), x->radius_lo, x->stability_lo);
        print_growth(ghi, sizeof ghi, creal(x->z_hi), x->radius_hi, x->stability_hi);
        bad = fprintf(out, "%s,%s,%s,%s,%s,%s,%s,%s\n", x->param, lo, hi, f, glo, ghi, fiv_stability_name(x->stability_lo),
                      fiv_stability_name(x->stability_hi)) < 0;
    }
    if (bad || ferror(out)) return FIV_EINPUT;
    return FIV_OK;
}
