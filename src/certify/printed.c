/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots table as printed (printed.h): the discs of decimal.h, the claims they keep, the rows' order. */
#include <stdlib.h>

#include "fiv/printed.h"

typedef struct {
    long index;
    mpfr_t freq, growth; /* the printed values */
} sort_key_t;

static int cmp_keys(const void *a, const void *b)
{
    const sort_key_t *x = a, *y = b;
    int c = mpfr_cmp(x->freq, y->freq);
    if (!c) c = mpfr_cmp(x->growth, y->growth);
    return c ? c : (x->index > y->index) - (x->index < y->index);
}

static int sort_rows(fiv_printed_t *t)
{
    long n = t->n;
    sort_key_t *k = malloc(sizeof *k * (size_t)(n > 0 ? n : 1));
    if (!k) return FIV_ENOMEM;
    for (long i = 0; i < n; i++) {
        k[i].index = i;
        mpfr_inits2(64, k[i].freq, k[i].growth, (mpfr_ptr)0);
        fiv_decimal_value(k[i].freq, t->disc[i].freq);
        fiv_decimal_value(k[i].growth, t->disc[i].re);
    }
    qsort(k, (size_t)n, sizeof *k, cmp_keys);
    for (long i = 0; i < n; i++) {
        t->order[i] = k[i].index;
        mpfr_clears(k[i].freq, k[i].growth, (mpfr_ptr)0);
    }
    free(k);
    return FIV_OK;
}

int fiv_printed_init(fiv_printed_t *t, const fiv_roots_t *r, long digits, int double_centres)
{
    long n = r->n;
    size_t sz = (size_t)(n > 0 ? n : 1);
    t->n = 0;
    t->disc = malloc(sizeof *t->disc * sz);
    t->status = malloc(sizeof *t->status * sz);
    t->order = malloc(sizeof *t->order * sz);
    char *kept = calloc(sz, 1);
    int rc = t->disc && t->status && t->order && kept ? FIV_OK : FIV_ENOMEM;
    fiv_decimal_opts_t dopt;
    if (double_centres) fiv_decimal_opts_double(&dopt, digits);
    else fiv_decimal_opts_default(&dopt, digits);
    if (!rc) {
        rc = fiv_decimal_roots(t->disc, kept, r, &dopt);
        t->n = n; /* every disc is made, whatever rc: all n to clear */
    }
    for (long i = 0; !rc && i < n; i++) t->status[i] = kept[i] ? r->r[i].status : FIV_ROOT_UNCERTIFIED;
    if (!rc) rc = sort_rows(t);
    free(kept);
    if (rc) fiv_printed_clear(t);
    return rc;
}

void fiv_printed_clear(fiv_printed_t *t)
{
    for (long i = 0; t->disc && i < t->n; i++) fiv_decimal_disc_clear(&t->disc[i]);
    free(t->disc), free(t->status), free(t->order);
    t->disc = NULL, t->status = NULL, t->order = NULL;
    t->n = 0;
}

const char *fiv_printed_count_by(const fiv_printed_t *t, const fiv_roots_t *r, long i)
{
    if (t->status[i] == FIV_ROOT_UNCERTIFIED) return "none";
    if (t->status[i] == FIV_ROOT_OK) return "isolated";
    return r->r[i].gon > 0 ? "component_after_restart" : "component";
}
