/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fivtrace: which roots of a model's p_E1 the floating-point tier cannot certify, and what lies next
 * to them (issue 29's question: why the dense family goes to MPFR).
 *     fivtrace TABLE.csv [DIGITS]
 * p_E1 of the table (mu 0.5, kn = kt = 2e6, epsN0 10, as bench/cli_runs.sh) is solved with the modal
 * form to DIGITS (default 16); then the certified centres are validated again in the double-double
 * tier alone (fiv_roots_validate at the floating-point tier's precision): a root whose disc there does
 * not reach DIGITS is one that needed MPFR, whatever the iteration did (the centres rounded to 100
 * bits, since one beyond double-double sends every root to MPFR). For each root it finds the
 * nearest uncoupled pole s_j = -zeta w_j + i w_j sqrt(1 - zeta^2) and that mode's relative
 * determinant |a11 a22 - a12^2| / (a11 a22) (0: exactly rank one), and the nearest other root. Prints
 * a line per root that needed MPFR and a summary by the distance to the nearest pole. */
#define _DEFAULT_SOURCE /* M_PI */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fiv.h"

typedef struct {
    double complex pole;
    double det_rel;
    int pin;
    const char *name;
} pole_t;

static int setup(fiv_model_t *m, const char *path, fiv_err_t *err)
{
    fiv_table_t t;
    if (fiv_table_read(&t, path, err)) return -1;
    fiv_contact_t c;
    fiv_contact_default(&c);
    fiv_num_from_double(&c.mu, 0.5);
    fiv_num_from_double(&c.kn, 2e6);
    fiv_num_from_double(&c.kt, 2e6);
    fiv_num_from_double(&c.epsN0, 10);
    int rc = fiv_model_init(m, &t, &c, err);
    fiv_table_clear(&t);
    return rc;
}

static void poles(pole_t *p, const fiv_model_t *m)
{
    for (size_t j = 0; j < m->table.n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        double w = 2 * M_PI * md->f_hz.d, z = md->zeta.d, a11 = md->a11.d, a12 = md->a12.d, a22 = md->a22.d;
        p[j].pole = -z * w + I * w * sqrt(1 - z * z);
        p[j].det_rel = a11 * a22 > 0 ? fabs(a11 * a22 - a12 * a12) / (a11 * a22) : 0;
        p[j].pin = md->sub == FIV_PIN;
        p[j].name = md->name;
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: fivtrace TABLE.csv [DIGITS]\n");
        return 2;
    }
    long digits = argc > 2 ? atol(argv[2]) : 16;
    fiv_err_t err;
    fiv_model_t m;
    if (setup(&m, argv[1], &err)) {
        fprintf(stderr, "fivtrace: %s\n", err.msg);
        return 2;
    }
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    o.threads = 1;
    fiv_roots_t r, v;
    fiv_eval_t ev;
    if (fiv_roots_of_model(&r, &m, FIV_FUNC_E1, FIV_EVAL_MODAL, &o, NULL, &err) ||
        fiv_eval_model_init(&ev, &m, FIV_FUNC_E1, FIV_EVAL_MODAL, NULL, NULL, &err)) {
        fprintf(stderr, "fivtrace: %s\n", err.msg);
        return 1;
    }
    mpc_t *z = malloc(sizeof(mpc_t) * (size_t)r.n);
    pole_t *p = malloc(sizeof(pole_t) * m.table.n);
    if (!z || !p) return 1;
    for (long i = 0; i < r.n; i++) {
        mpc_init2(z[i], 100); /* rounded: a centre beyond double-double would send every root to MPFR */
        mpc_set(z[i], r.r[i].approx, MPC_RNDNN);
    }
    if (fiv_roots_validate(&v, &ev, z, r.n, 0, &o, &err)) {
        fprintf(stderr, "fivtrace: %s\n", err.msg);
        return 1;
    }
    poles(p, &m);
    /* summary by log10 of the distance to the nearest pole, relative to |pole| */
    long bins[8] = {0}, bins_mp[8] = {0}, need = 0, need_pin = 0, need_cluster = 0;
    printf("root_re,root_im,digits_fp,radius_fp_rel,component_fp,nearest_mode,pin,det_rel,dist_pole_rel,nearest_root_rel\n");
    for (long i = 0; i < r.n; i++) {
        double complex zi = mpc_get_dc(r.r[i].approx, MPC_RNDNN);
        double best = INFINITY, nr = INFINITY;
        size_t bj = 0;
        for (size_t j = 0; j < m.table.n; j++) {
            double d = fmin(cabs(zi - p[j].pole), cabs(zi - conj(p[j].pole))) / cabs(p[j].pole);
            if (d < best) best = d, bj = j;
        }
        for (long k = 0; k < r.n; k++)
            if (k != i) {
                double d = cabs(zi - mpc_get_dc(r.r[k].approx, MPC_RNDNN)) / cabs(zi);
                if (d < nr) nr = d;
            }
        int b = best > 0 ? (int)floor(-log10(best) / 5) : 7;
        if (b < 0) b = 0;
        if (b > 7) b = 7;
        bins[b]++;
        int mp = v.r[i].status != FIV_ROOT_OK || v.r[i].digits < (double)digits;
        if (!mp) continue;
        bins_mp[b]++;
        need++;
        need_pin += p[bj].pin;
        need_cluster += nr < 1e-12;
        printf("%.17g,%.17g,%.1f,%.3g,%ld,%s,%d,%.3g,%.3g,%.3g\n", creal(zi), cimag(zi), v.r[i].digits,
               mpfr_get_d(v.r[i].radius, MPFR_RNDU) / cabs(zi), v.r[i].cluster_size, p[bj].name, p[bj].pin,
               p[bj].det_rel, best, nr);
    }
    printf("# %ld roots; %ld not certified to %ld digits by the floating-point tier from the final centres (%ld ok "
           "there); of those, %ld nearest a pin mode's pole, %ld within 1e-12 of another root\n",
           r.n, need, digits, r.n - need, need_pin, need_cluster);
    printf("# the validation: precision up to %ld bits, %ld certified in floating point; the solve: up to %ld bits, %ld fp-certified\n",
           (long)v.prec_max, v.fp_certified, (long)r.prec_max, r.fp_certified);
    printf("# distance to the nearest pole / |pole|: roots (of them needing MPFR)\n");
    for (int b = 0; b < 8; b++)
        printf("#   1e-%d .. 1e-%d%s: %ld (%ld)\n", 5 * b, 5 * b + 5, b == 7 ? " and below" : "", bins[b], bins_mp[b]);
    for (long i = 0; i < r.n; i++) mpc_clear(z[i]);
    free(z);
    free(p);
    fiv_roots_clear(&v);
    fiv_roots_clear(&r);
    fiv_eval_clear(&ev);
    fiv_model_clear(&m);
    mpfr_free_cache();
    return 0;
}
