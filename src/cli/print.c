/* The roots CSV of fiv roots: every row the certified disc as printed (decimal.h), sorted by the printed
 * frequency, then growth; its stability, realness and digits read from that printed disc. */
#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "fiv/decimal.h"

typedef struct {
    const fiv_root_t *root;
    fiv_decimal_disc_t *d;
    fiv_root_status_t status; /* as printed: uncertified when the printed disc cannot keep the claim */
    int on_axis;
    mpfr_t freq, growth;      /* the printed values, for sorting */
} row_t;

static int cmp_rows(const void *a, const void *b)
{
    const row_t *x = a, *y = b;
    int c = mpfr_cmp(x->freq, y->freq);
    if (!c) c = mpfr_cmp(x->growth, y->growth);
    return c ? c : (x->root > y->root) - (x->root < y->root);
}

static void print_row(FILE *out, const row_t *w, const cli_print_opts_t *o)
{
    const fiv_root_t *r = w->root;
    const fiv_decimal_disc_t *d = w->d;
    fprintf(out, "%s,%s,%s,", d->re, d->im, d->radius);
    if (isnan(r->cond)) fputs("nan", out);
    else fprintf(out, "%.3e", r->cond);
    fprintf(out, ",%s,%s,%s,%.1f,%ld,%s", d->freq, d->re, fiv_root_status_name(w->status), d->digits, r->cluster_size,
            r->is_real ? "yes" : d->off_real_axis ? "no" : "unknown");
    if (o->modal) fprintf(out, ",%.3e", fiv_modal_cond_d(o->modal, mpc_get_dc(r->z, MPC_RNDNN)));
    fprintf(out, ",%s,%s,%s\n", fiv_stability_name(d->stability), w->on_axis ? "yes" : "no", d->freq_radius);
}

int cli_print_roots(FILE *out, fiv_roots_t *res, const cli_print_opts_t *o, cli_root_counts_t *counts,
                    int *exit_status)
{
    long n = res->n;
    for (long i = 0; i < n; i++) {
        fiv_root_t *r = &res->r[i];
        if (o->var_log2) { /* roots of the file's variable t = s / 2^M: exact rescaling */
            mpc_mul_2si(r->z, r->z, o->var_log2, MPC_RNDNN);
            mpfr_mul_2si(r->radius, r->radius, o->var_log2, MPFR_RNDU);
        }
    }
    size_t sz = (size_t)(n > 0 ? n : 1);
    fiv_decimal_disc_t *discs = malloc(sizeof *discs * sz);
    char *kept = calloc(sz, 1), *axis = calloc(sz, 1);
    row_t *rows = malloc(sizeof *rows * sz);
    if (!discs || !kept || !axis || !rows) {
        free(discs), free(kept), free(axis), free(rows);
        return FIV_ENOMEM;
    }
    *counts = (cli_root_counts_t){0};
    if (o->axis_symmetric) counts->on_axis = fiv_roots_prove_on_axis(res, axis, o->digits);
    fiv_decimal_opts_t dopt;
    if (o->double_centres) fiv_decimal_opts_double(&dopt, o->digits);
    else fiv_decimal_opts_default(&dopt, o->digits);
    int rc = fiv_decimal_roots(discs, kept, res, &dopt);
    for (long i = 0; i < n; i++) {
        row_t *w = &rows[i];
        w->root = &res->r[i];
        w->d = &discs[i];
        w->status = kept[i] || rc ? res->r[i].status : FIV_ROOT_UNCERTIFIED;
        w->on_axis = axis[i];
        mpfr_inits2(64, w->freq, w->growth, (mpfr_ptr)0);
        if (rc) continue;
        fiv_decimal_value(w->freq, w->d->freq);
        fiv_decimal_value(w->growth, w->d->re);
    }
    *exit_status = EXIT_CERTIFIED;
    if (!rc) {
        qsort(rows, (size_t)n, sizeof *rows, cmp_rows);
        fputs(o->modal ? "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real,cond_modal,"
                         "stability,on_axis,freq_radius\n"
                       : "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real,"
                         "stability,on_axis,freq_radius\n",
              out);
        for (long i = 0; i < n; i++) {
            const row_t *w = &rows[i];
            print_row(out, w, o);
            counts->ok += w->status == FIV_ROOT_OK;
            counts->cluster += w->status == FIV_ROOT_CLUSTER;
            counts->uncertified += w->status == FIV_ROOT_UNCERTIFIED;
            counts->unstable += w->d->stability == FIV_UNSTABLE;
            counts->marginal += w->d->stability == FIV_MARGINAL;
            counts->stable += w->d->stability == FIV_STABLE;
            if (w->status == FIV_ROOT_UNCERTIFIED ||
                (w->status == FIV_ROOT_CLUSTER && w->d->digits < (double)o->digits))
                *exit_status = EXIT_UNCERTIFIED;
        }
    }
    for (long i = 0; i < n; i++) {
        fiv_decimal_disc_clear(&discs[i]);
        mpfr_clears(rows[i].freq, rows[i].growth, (mpfr_ptr)0);
    }
    free(discs), free(kept), free(axis), free(rows);
    return rc;
}
