/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The dense-spectrum modal models of the benchmark: the shape a refined FE model has, which
 * gen_modal.c's family (its band growing with N at Table 1's density) does not.
 *
 * How a table of N modes is made (deterministic: xorshift64* from the seed):
 *  - a fixed band, 20 Hz to 20 kHz, whatever N: the modal density grows with N;
 *  - a quarter of the modes are pin modes, log-spaced over the band from 20 Hz, jittered within their
 *    slots; the others disc modes, evenly spaced from 150 Hz, jittered; frequencies in thousandths of
 *    a hertz, distinct;
 *  - pin modes have one mode shape (rank one). Exactly (variant exact and those built on it): a11 = u^2,
 *    a22 = v^2, a12 = +-u v with u in 0.30 .. 2.90 and v in 1.0 .. 8.6 (steps of 0.1), so a11 a22 =
 *    a12^2 holds in the printed decimals and E1 P^2 carries each pin mode's den_j as an exact factor.
 *    Rounded (variant rounded): a11 in [0.05, 8.30], a22 in [1, 75], a12 = +-sqrt(a11 a22), each
 *    printed with two decimals as Table 1 prints them: rank one only up to that rounding; digits40: the
 *    same a11 and a22, a12 = +-sqrt(a11 a22) to 40 significant digits (a table given to 40 digits: E1
 *    keeps a double pole at each pin mode, with a residue some 1e-40 of the others);
 *  - disc modes: a11 in [0.05, 2.25], a12 = 0, a22 in [0.01, 0.90] (rank two), as Table 1's;
 *  - zeta0: a zeta column of 0 (no damping: every pole on the imaginary axis);
 *  - near: every eighth mode moved to 0.001 Hz above the mode below it (near-coincident pole pairs);
 *  - doublets: each disc mode (a11, 0, a22) split into the two rank-one modes (0.36 a11, 0.48 w, 0.64
 *    a22) and (0.64 a11, -0.48 w, 0.36 a22) at its frequency, w = sqrt(a11 a22) (a11 = u^2, a22 = v^2 so
 *    that w = u v is exact): their sum is the disc mode, each has one shape (cos, sin = 0.6, 0.8).
 * Every value is printed from integers, so the decimals are exactly the ones meant; the rounded pins'
 * products with the two decimals they were rounded to (a12 = +-sqrt(a11 a22) to nearest is then within
 * the printed rounding of a rank-one mode, as in Table 1; printed with four decimals it would claim
 * a12^2 > a11 a22, which no mode shape gives).
 *
 * Options (bench_dense_opts_t; the defaults give the tables above, byte for byte): another seed; another
 * band [flo, fhi] (the disc modes then start at 7.5 flo, as 150 Hz = 7.5 x 20 Hz); another fraction of pin
 * modes; a zeta column drawn log-uniform in [zeta_lo, zeta_hi] per mode (from a stream of its own, so the
 * frequencies and products are those of the table without it); and the variants mixed: a pin kind (exact,
 * rounded, digits40) with any of zeta0, near, doublets ("digits40+near+doublets"). */
#include "gen_dense.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mpfr.h>

#include "xorshift.h"

static const char *names[DENSE_VARIANTS] = {"exact", "rounded", "digits40", "zeta0", "near", "doublets"};

int bench_dense_variant(const char *s)
{
    for (int v = 0; v < DENSE_VARIANTS; v++)
        if (!strcmp(s, names[v])) return v;
    return -1;
}

void bench_dense_opts_default(bench_dense_opts_t *o)
{
    *o = (bench_dense_opts_t){.seed = BENCH_DENSE_SEED, .flo = 20.0, .fhi = 20000.0, .pin_frac = 0.25};
}

/* one of "exact", "rounded", "digits40" first (or a modifier alone, on exact pins), then "+zeta0",
 * "+near", "+doublets" in any order, each at most once */
int bench_dense_spec_parse(bench_dense_opts_t *o, const char *spec)
{
    char buf[96];
    if (strlen(spec) >= sizeof buf) return -1;
    strcpy(buf, spec);
    o->pins = DENSE_EXACT, o->zeta0 = o->near = o->doublets = 0;
    int first = 1;
    for (char *tok = strtok(buf, "+"); tok; tok = strtok(NULL, "+"), first = 0) {
        int v = bench_dense_variant(tok), *flag = NULL;
        if (v == DENSE_UNDAMPED) flag = &o->zeta0;
        else if (v == DENSE_NEAR) flag = &o->near;
        else if (v == DENSE_DOUBLETS) flag = &o->doublets;
        else if (v >= 0 && first) o->pins = (dense_variant_t)v;
        else return -1;
        if (flag && *flag) return -1;
        if (flag) *flag = 1;
    }
    if (!first) snprintf(o->spec, sizeof o->spec, "%s", spec);
    return first ? -1 : 0;
}

static int opts_default_shape(const bench_dense_opts_t *o)
{
    return o->flo == 20.0 && o->fhi == 20000.0 && o->pin_frac == 0.25 && !(o->zeta_hi > 0);
}

const char *bench_dense_variant_name(dense_variant_t v)
{
    return names[v];
}

/* a mode: frequency in mHz; a11, a12, a22 in units of 1e-4 (exact integers) */
typedef struct {
    int pin;
    long long f_mhz, a11, a12, a22;
    char a12_text[64]; /* when not empty: a12 as printed (digits40) */
} dmode_t;

static int cmp_f(const void *a, const void *b)
{
    const dmode_t *x = a, *y = b;
    return (x->f_mhz > y->f_mhz) - (x->f_mhz < y->f_mhz);
}

/* a12 = sign sqrt(a11 a22) (a11, a22 in 1e-4) to 40 significant digits, as text */
static void a12_digits40(dmode_t *x, long long sign)
{
    mpfr_t t;
    mpfr_init2(t, 256);
    mpfr_set_si(t, (long)(x->a11 * x->a22), MPFR_RNDN); /* exact: < 2^63 */
    mpfr_sqrt(t, t, MPFR_RNDN);
    mpfr_div_ui(t, t, 10000, MPFR_RNDN);
    if (sign < 0) mpfr_neg(t, t, MPFR_RNDN);
    mpfr_snprintf(x->a12_text, sizeof x->a12_text, "%.39Re", t);
    mpfr_clear(t);
}

static void pin_mode(dmode_t *x, bench_rng_t *r, int exact, int digits40)
{
    long long sign = bench_uniform(r) < 0.5 ? -1 : 1;
    if (exact) { /* u = k/100 in 0.30..2.90 by 0.10, v = j/10 in 1.0..8.6: products in 1e-4 exactly */
        long long u = 30 + 10 * (long long)(27 * bench_uniform(r)), v = 10 + (long long)(77 * bench_uniform(r));
        x->a11 = u * u, x->a22 = v * v * 100, x->a12 = sign * u * v * 10;
    } else { /* two decimals, as Table 1 prints them */
        double a11 = 0.05 + 8.25 * bench_uniform(r), a22 = 1.0 + 74.0 * bench_uniform(r);
        x->a11 = 100 * llround(100 * a11), x->a22 = 100 * llround(100 * a22);
        x->a12 = sign * 100 * llround(100 * sqrt((double)x->a11 * (double)x->a22) * 1e-4);
        if (digits40) a12_digits40(x, sign);
    }
}

static void disc_mode(dmode_t *x, bench_rng_t *r)
{
    long long u = 23 + (long long)(128 * bench_uniform(r)), v = 10 + (long long)(85 * bench_uniform(r));
    x->a11 = u * u, x->a12 = 0, x->a22 = v * v; /* u/100 in 0.23..1.50, v/100 in 0.10..0.94 */
}

/* q in units of 1e-4, printed with four decimals, or with two (q then a multiple of 100) */
static void put_value(char *out, size_t *len, size_t cap, long long q, int two)
{
    long long a = q < 0 ? -q : q;
    if (two) *len += (size_t)snprintf(out + *len, cap - *len, ",%s%lld.%02lld", q < 0 ? "-" : "", a / 10000, a % 10000 / 100);
    else *len += (size_t)snprintf(out + *len, cap - *len, ",%s%lld.%04lld", q < 0 ? "-" : "", a / 10000, a % 10000);
}

/* a mode's damping in millionths, log-uniform in [lo, hi] */
static long long zeta_micro(bench_rng_t *r, double lo, double hi)
{
    return llround(1e6 * lo * pow(hi / lo, bench_uniform(r)));
}

static void put_zeta(char *out, size_t *len, size_t cap, long long z)
{
    *len += (size_t)snprintf(out + *len, cap - *len, ",%lld.%06lld", z / 1000000, z % 1000000);
}

/* the rows of mode x (two for a split doublet), numbered by *pins / *discs; zeta < 0: no zeta column */
static void put_mode(char *out, size_t *len, size_t cap, const dmode_t *x, const bench_dense_opts_t *o,
                     long long zeta, int *pins, int *discs)
{
    int split = o->doublets && !x->pin, two = x->pin && o->pins == DENSE_ROUNDED;
    for (int h = 0; h < 1 + split; h++) {
        if (split) { /* a11 = u^2, a22 = v^2 in 1e-4: w = u v; the shares 36/100, 48/100, 64/100 */
            long long w = llround(sqrt((double)(x->a11 * x->a22)));
            long long c2 = h ? 64 : 36, s2 = h ? 36 : 64;
            long long q[3] = {x->a11 * c2, (h ? -1 : 1) * 48 * w, x->a22 * s2}; /* now in 1e-6 */
            *len += (size_t)snprintf(out + *len, cap - *len, "disc,%d,%lld.%03lld", ++*discs, x->f_mhz / 1000, x->f_mhz % 1000);
            for (int c = 0; c < 3; c++) {
                long long a = q[c] < 0 ? -q[c] : q[c];
                *len += (size_t)snprintf(out + *len, cap - *len, ",%s%lld.%06lld", q[c] < 0 ? "-" : "", a / 1000000, a % 1000000);
            }
        } else {
            *len += (size_t)snprintf(out + *len, cap - *len, "%s,%d,%lld.%03lld", x->pin ? "pin" : "disc",
                                     x->pin ? ++*pins : ++*discs, x->f_mhz / 1000, x->f_mhz % 1000);
            put_value(out, len, cap, x->a11, two);
            if (x->a12_text[0]) *len += (size_t)snprintf(out + *len, cap - *len, ",%s", x->a12_text);
            else put_value(out, len, cap, x->a12, two);
            put_value(out, len, cap, x->a22, two);
        }
        if (o->zeta0) *len += (size_t)snprintf(out + *len, cap - *len, ",0");
        else if (zeta >= 0) put_zeta(out, len, cap, zeta);
        *len += (size_t)snprintf(out + *len, cap - *len, "\n");
    }
}

/* the table's comment lines and header; the default shape's exactly as before the options existed */
static void put_header(char *out, size_t *len, size_t cap, long n, long npin, const bench_dense_opts_t *o,
                       const char *name, int zeta_col)
{
    *len += (size_t)snprintf(out + *len, cap - *len,
                             "# Dense modal table for fivbench: %ld modes (%ld pin, %ld disc), variant %s, seed %lu.\n",
                             n, npin, n - npin, name, o->seed);
    if (opts_default_shape(o))
        *len += (size_t)snprintf(out + *len, cap - *len, "# Made by bench/gen_dense.c (see its header for how); 20 Hz .. 20 kHz.\n");
    else {
        *len += (size_t)snprintf(out + *len, cap - *len, "# Made by bench/gen_dense.c (see its header for how); %.6g Hz .. %.6g Hz, pin fraction %.6g",
                                 o->flo, o->fhi, o->pin_frac);
        if (o->zeta_hi > 0 && !o->zeta0)
            *len += (size_t)snprintf(out + *len, cap - *len, ", zeta log-uniform in [%.6g, %.6g]", o->zeta_lo, o->zeta_hi);
        *len += (size_t)snprintf(out + *len, cap - *len, ".\n");
    }
    *len += (size_t)snprintf(out + *len, cap - *len, "subsystem,mode,freq_hz,a11,a12,a22%s\n", zeta_col ? ",zeta" : "");
}

char *bench_gen_dense_table(long n, const bench_dense_opts_t *o)
{
    if (n < 4) n = 4;
    bench_rng_t r, rz;
    bench_rng_init(&r, o->seed);
    bench_rng_init(&rz, o->seed ^ 0x5A5A5A5AUL); /* the damping's own stream */
    long npin = (long)floor(o->pin_frac * (double)n), ndisc = n - npin;
    double flo = o->flo, fhi = o->fhi, fdisc = 7.5 * flo;
    int digits40 = o->pins == DENSE_DIGITS40, exact = o->pins == DENSE_EXACT;
    dmode_t *m = calloc((size_t)n, sizeof *m);
    if (!m) return NULL;
    for (long k = 0; k < npin; k++) {
        m[k].pin = 1;
        m[k].f_mhz = llround(1e3 * flo * pow(fhi / flo, ((double)k + (k ? 0.8 * bench_uniform(&r) : 0.0)) / (double)npin));
        pin_mode(&m[k], &r, exact, digits40);
    }
    for (long k = 0; k < ndisc; k++) {
        m[npin + k].f_mhz = llround(1e3 * (fdisc + (fhi - fdisc) * ((double)k + 0.1 + 0.8 * bench_uniform(&r)) / (double)ndisc));
        disc_mode(&m[npin + k], &r);
    }
    qsort(m, (size_t)n, sizeof *m, cmp_f);
    for (long k = 1; k < n; k++)
        if (m[k].f_mhz <= m[k - 1].f_mhz + 1) m[k].f_mhz = m[k - 1].f_mhz + 2; /* distinct, still ascending */
    if (o->near)
        for (long k = 8; k < n; k += 8) m[k].f_mhz = m[k - 1].f_mhz + 1;
    size_t cap = 1024 + (size_t)n * 2 * 112, len = 0;
    char *out = malloc(cap);
    if (!out) {
        free(m);
        return NULL;
    }
    int zeta_col = o->zeta0 || o->zeta_hi > 0;
    put_header(out, &len, cap, n, npin, o, o->spec[0] ? o->spec : names[o->pins], zeta_col);
    int pins = 0, discs = 0;
    for (long k = 0; k < n; k++)
        put_mode(out, &len, cap, &m[k], o, o->zeta0 ? 0 : zeta_col ? zeta_micro(&rz, o->zeta_lo, o->zeta_hi) : -1, &pins, &discs);
    free(m);
    return out;
}

char *bench_gen_dense_csv(long n, unsigned long seed, dense_variant_t v)
{
    bench_dense_opts_t o;
    bench_dense_opts_default(&o);
    o.seed = seed;
    if (bench_dense_spec_parse(&o, names[v])) return NULL;
    return bench_gen_dense_table(n, &o);
}
