/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Dense-spectrum modal models: a fixed band whose modal density grows with the number of modes (see
 * gen_dense.c for how they are made and what each variant changes). */
#ifndef FIV_BENCH_GEN_DENSE_H
#define FIV_BENCH_GEN_DENSE_H

/* The variants of the dense family (names as fivbench --gen-dense takes them). */
typedef enum {
    DENSE_EXACT,   /* "exact": pin modes exactly of rank one (a11 a22 = a12^2 in their decimals) */
    DENSE_ROUNDED, /* "rounded": pin products rounded to two decimals, as Table 1 prints them */
    DENSE_DIGITS40, /* "digits40": pin a12 = +-sqrt(a11 a22) to 40 significant digits (rank one but for 1e-40) */
    DENSE_UNDAMPED, /* "zeta0": as exact, every mode undamped (a zeta column of 0) */
    DENSE_NEAR,    /* "near": as exact, every eighth mode 0.001 Hz from the one below it */
    DENSE_DOUBLETS, /* "doublets": as exact, each disc mode split into two rank-one modes at one frequency */
    DENSE_VARIANTS
} dense_variant_t;

/* The variant named s, or -1. */
int bench_dense_variant(const char *s);
const char *bench_dense_variant_name(dense_variant_t v);

/* The shape of a table (gen_dense.c's header): bench_dense_opts_default gives the bench's own. */
#define BENCH_DENSE_SEED 2024UL
typedef struct {
    unsigned long seed;
    double flo, fhi;          /* the band, Hz (20 .. 20000) */
    double pin_frac;          /* the fraction of pin modes (0.25) */
    double zeta_lo, zeta_hi;  /* zeta_hi > 0: a zeta column, log-uniform in [zeta_lo, zeta_hi] per mode */
    dense_variant_t pins;     /* DENSE_EXACT, DENSE_ROUNDED or DENSE_DIGITS40 */
    int zeta0, near, doublets; /* the other variants, any mixture */
    char spec[96];            /* the variant as named (the table's first line), when parsed */
} bench_dense_opts_t;

void bench_dense_opts_default(bench_dense_opts_t *o);
/* A variant or a mixture, "digits40+near+doublets" (a pin kind first, then modifiers): 0, or -1 when
 * spec names none. Sets o's pins, zeta0, near, doublets and spec. */
int bench_dense_spec_parse(bench_dense_opts_t *o, const char *spec);
/* The table of n modes of shape o (as bench_gen_dense_csv); malloc'd, NULL when out of memory. */
char *bench_gen_dense_table(long n, const bench_dense_opts_t *o);

/* CSV text (the format of data/butlin_woodhouse_table1.csv, with a zeta column for zeta0) of an
 * n-mode dense table (n >= 4; doublets: n counts the table's rows), the same for the same (n, seed,
 * variant). malloc'd; the caller frees it; NULL when out of memory. */
char *bench_gen_dense_csv(long n, unsigned long seed, dense_variant_t v);

#endif
