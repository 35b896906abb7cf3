/* SPDX-License-Identifier: GPL-3.0-or-later */
/* disc_check: an outside check of fiv's printed discs in Arb (see disc_check.c). Its readers share no
 * code with fiv: the polynomial (MPSolve .pol or fiv's coef format) and the `fiv roots` CSV. */
#ifndef DISC_CHECK_H
#define DISC_CHECK_H

#include <flint/fmpq.h>

/* The polynomial: exact rational coefficients, ascending powers; every coefficient may be known only
 * to within one unit in the last place of faithful_bits bits (0: exact as written). */
typedef struct {
    long degree, alloc; /* alloc: length of re and im */
    fmpq *re, *im; /* degree + 1 each */
    int complex;
    long faithful_bits;
    long scale_exp; /* the file's coefficients are of q(t), t = s / 2^scale_exp; re/im hold p(s)'s */
} dc_poly_t;

/* One printed row: status ok or cluster (others are counted, not kept as discs). */
typedef struct {
    long line;
    fmpq_t re, im, radius;
    char *text; /* re,im,radius as printed, for messages */
    int cluster;
    long cluster_size;
} dc_row_t;

typedef struct {
    dc_row_t *rows;
    long count, uncertified, other_lines;
} dc_table_t;

/* Exact value of a printed number: [+-]digits, [+-]digits/digits or a decimal with an optional
 * exponent. 1 when read, 0 when s is not such a number. */
int dc_parse_exact(fmpq_t out, const char *s);

/* x rounded to a double (infinite when too large), for quick tests only. */
double dc_to_double(const fmpq *x);

/* 0 when read; else 2 with one line "FILE:LINE: problem" in msg (size 512). */
int dc_read_poly(dc_poly_t *p, const char *file, char *msg);
void dc_poly_clear(dc_poly_t *p);
int dc_read_table(dc_table_t *t, const char *file, char *msg);
void dc_table_clear(dc_table_t *t);

#endif
