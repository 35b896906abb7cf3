/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots CSV of fiv roots: every row the certified disc as printed (decimal.h), sorted by the printed
 * frequency, then growth; its stability, realness and digits read from that printed disc. */
#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "fiv/decimal.h"
#include "fiv/printed.h"
#include "fiv/modal.h"
#include "fiv/region.h"
#include "fiv/stability.h"

typedef struct {
    const fiv_root_t *root;
    fiv_decimal_disc_t *d;
    fiv_root_status_t status; /* as printed: uncertified when the printed disc cannot keep the claim */
    int on_axis;
    const char *count_by;     /* how cluster_size was established (fiv_printed_count_by) */
} row_t;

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
            w->count_by);
}

/* The root is one of a conjugate pair whose other member is a row of its own: its printed disc lies in
 * the lower half-plane, clear of the real axis (with real coefficients the mirror disc, disjoint from it,
 * holds the conjugate). */
static int lower_conjugate(const row_t *w)
{
    if (!w->d->off_real_axis) return 0;
    mpfr_t freq;
    mpfr_init2(freq, 64);
    fiv_decimal_value(freq, w->d->freq);
    int lower = mpfr_sgn(freq) < 0;
    mpfr_clear(freq);
    return lower;
}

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
    row_t *rows = malloc(sizeof *rows * (size_t)(n > 0 ? n : 1));
    fiv_printed_t t = {0};
    fiv_modal_d_t md;
    int have_md = 0, rc = rows ? FIV_OK : FIV_ENOMEM;
    if (!rc && o->model) rc = fiv_modal_d_init(&md, o->model, o->f), have_md = !rc;
    if (!rc) rc = fiv_printed_init(&t, res, o->digits, o->double_centres);
    *counts = (cli_root_counts_t){0};
    *exit_status = EXIT_CERTIFIED;
    if (!rc) {
        for (long k = 0; k < n; k++) {
            long i = t.order[k];
            rows[k] = (row_t){&res->r[i], &t.disc[i], t.status[i], o->on_axis && o->on_axis[i],
                              fiv_printed_count_by(&t, res, i)};
        }
        cli_out_t out;
        cli_out_open(&out);
        write_rows(out.f, rows, n, o, have_md ? &md : NULL, counts, exit_status);
        rc = cli_out_commit(&out, err);
    } else {
        fiv_err_set(err, rc, "out of memory writing %ld roots", n);
    }
    fiv_printed_clear(&t);
    if (have_md) fiv_modal_d_clear(&md);
    free(rows);
    return rc;
}
