/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots CSV of fiv roots: every row the certified disc as printed (decimal.h), sorted by the printed
 * frequency, then growth; its stability, realness and digits read from that printed disc. */
#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "fiv/decimal.h"
#include "fiv/modal.h"
#include "fiv/region.h"
#include "fiv/stability.h"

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

/* How the row's count (cluster_size) was established: an isolated disc holds exactly one root; a
 * cluster's count is always that of its discs' connected component (their union holds exactly that
 * many), and a cluster restart may have placed those discs' centres on an m-gon about a root of
 * p^(m-1); none when the disc is not certified. */
static const char *count_by(const row_t *w)
{
    if (w->status == FIV_ROOT_UNCERTIFIED) return "none";
    if (w->status == FIV_ROOT_OK) return "isolated";
    return w->root->gon > 0 ? "component_after_restart" : "component";
}

static void print_row(FILE *out, const row_t *w, const fiv_modal_d_t *modal)
{
    const fiv_root_t *r = w->root;
    const fiv_decimal_disc_t *d = w->d;
    fprintf(out, "%s,%s,%s,", d->re, d->im, d->radius);
    if (isnan(r->cond)) fputs("nan", out);
    else fprintf(out, "%.3e", r->cond);
    fprintf(out, ",%s,%s,%s,%.1f,%ld,%s", d->freq, d->re, fiv_root_status_name(w->status), d->digits, r->cluster_size,
            r->is_real ? "yes" : d->off_real_axis ? "no" : "unknown");
    if (modal) fprintf(out, ",%.3e", fiv_modal_cond_d(modal, mpc_get_dc(r->z, MPC_RNDNN)));
    fprintf(out, ",%s,%s,%s,%s\n", fiv_stability_name(d->stability), w->on_axis ? "yes" : "no", d->freq_radius,
            count_by(w));
}

/* The root is one of a conjugate pair whose other member is a row of its own: its printed disc lies in
 * the lower half-plane, clear of the real axis (with real coefficients the mirror disc, disjoint from it,
 * holds the conjugate). */
static int lower_conjugate(const row_t *w) { return w->d->off_real_axis && mpfr_sgn(w->freq) < 0; }

static void write_rows(FILE *out, row_t *rows, long n, const cli_print_opts_t *o, const fiv_modal_d_t *modal,
                       cli_root_counts_t *k, int *exit_status)
{
    fputs(modal ? "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real,cond_modal,"
                  "stability,on_axis,freq_radius,count_by\n"
                : "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real,"
                  "stability,on_axis,freq_radius,count_by\n",
          out);
    for (long i = 0; i < n; i++) {
        const row_t *w = &rows[i];
        /* the printed disc lies in D(z, reach): proven outside, the row is no claim and is not printed */
        if (o->region && fiv_region_disc_outside(o->region, w->root->z, w->d->reach)) {
            k->region_out++;
            continue;
        }
        if (w->status == FIV_ROOT_UNCERTIFIED || (w->status == FIV_ROOT_CLUSTER && w->d->digits < (double)o->digits))
            *exit_status = EXIT_UNCERTIFIED;
        if (o->positive && lower_conjugate(w)) {
            k->left_out++;
            continue;
        }
        print_row(out, w, modal);
        k->ok += w->status == FIV_ROOT_OK;
        k->cluster += w->status == FIV_ROOT_CLUSTER;
        k->uncertified += w->status == FIV_ROOT_UNCERTIFIED;
        k->unstable += w->d->stability == FIV_UNSTABLE;
        k->marginal += w->d->stability == FIV_MARGINAL;
        k->stable += w->d->stability == FIV_STABLE;
    }
}

int cli_print_roots(const fiv_roots_t *res, const cli_print_opts_t *o, cli_root_counts_t *counts, int *exit_status,
                    fiv_err_t *err)
{
    long n = res->n;
    size_t sz = (size_t)(n > 0 ? n : 1);
    fiv_decimal_disc_t *discs = malloc(sizeof *discs * sz);
    char *kept = calloc(sz, 1);
    row_t *rows = malloc(sizeof *rows * sz);
    fiv_modal_d_t md;
    int have_md = 0, rc = discs && kept && rows ? FIV_OK : FIV_ENOMEM;
    if (!rc && o->model) rc = fiv_modal_d_init(&md, o->model, o->f), have_md = !rc;
    fiv_decimal_opts_t dopt;
    if (o->double_centres) fiv_decimal_opts_double(&dopt, o->digits);
    else fiv_decimal_opts_default(&dopt, o->digits);
    int printed = !rc; /* the discs are made (all n to clear, whatever the result) */
    if (printed) rc = fiv_decimal_roots(discs, kept, res, &dopt);
    long made = rc ? 0 : n;
    for (long i = 0; i < made; i++) {
        row_t *w = &rows[i];
        w->root = &res->r[i];
        w->d = &discs[i];
        w->status = kept[i] ? res->r[i].status : FIV_ROOT_UNCERTIFIED;
        w->on_axis = o->on_axis && o->on_axis[i];
        mpfr_inits2(64, w->freq, w->growth, (mpfr_ptr)0);
        fiv_decimal_value(w->freq, w->d->freq);
        fiv_decimal_value(w->growth, w->d->re);
    }
    *counts = (cli_root_counts_t){0};
    *exit_status = EXIT_CERTIFIED;
    if (!rc) {
        qsort(rows, (size_t)n, sizeof *rows, cmp_rows);
        cli_out_t out;
        cli_out_open(&out);
        write_rows(out.f, rows, n, o, have_md ? &md : NULL, counts, exit_status);
        rc = cli_out_commit(&out, err);
    } else {
        fiv_err_set(err, rc, "out of memory writing %ld roots", n);
    }
    for (long i = 0; printed && i < n; i++) fiv_decimal_disc_clear(&discs[i]);
    for (long i = 0; i < made; i++) mpfr_clears(rows[i].freq, rows[i].growth, (mpfr_ptr)0);
    if (have_md) fiv_modal_d_clear(&md);
    free(discs), free(kept), free(rows);
    return rc;
}
