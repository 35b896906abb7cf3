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

/* CSV text (the format of data/butlin_woodhouse_table1.csv, with a zeta column for zeta0) of an
 * n-mode dense table (n >= 4; doublets: n counts the table's rows), the same for the same (n, seed,
 * variant). malloc'd; the caller frees it; NULL when out of memory. */
char *bench_gen_dense_csv(long n, unsigned long seed, dense_variant_t v);

#endif
