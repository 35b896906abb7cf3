/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Synthetic modal models for the degree sweep (see gen_modal.c for how they are made). */
#ifndef FIV_BENCH_GEN_MODAL_H
#define FIV_BENCH_GEN_MODAL_H

/* CSV text (the format of data/butlin_woodhouse_table1.csv) of a synthetic table of n >= 2 modes,
 * the same for the same (n, seed). malloc'd; the caller frees it. */
char *bench_gen_modal_csv(long n, unsigned long seed);

#endif
