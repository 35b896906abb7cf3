#include "study_util.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"

#define TWO_PI 6.283185307179586476925286766559

int study_model(fiv_model_t *m, const study_t *s, const char *modes, double fmax, const char *mu,
                const char *kn, const char *epsN0, const char *zeta, fiv_err_t *err)
{
    fiv_table_t sel;
    fiv_contact_t c;
    fiv_contact_default(&c);
    int rc = fiv_table_select(&sel, &s->table, modes, -INFINITY, fmax, err);
    if (rc) return rc;
    if (!(rc = fiv_num_parse(&c.mu, mu, err)) && !(rc = fiv_num_parse_or_inf(&c.kn, kn, err)) &&
        !(rc = fiv_num_parse_or_inf(&c.kt, kn, err)) && !(rc = fiv_num_parse(&c.epsN0, epsN0, err)) &&
        !(rc = fiv_num_parse(&c.zeta, zeta, err)))
        rc = fiv_model_init(m, &sel, &c, err);
    fiv_table_clear(&sel);
    return rc;
}

typedef struct {
    double complex z;
    double radius;
    fiv_root_status_t status;
} disc_t;

static int by_freq(const void *a, const void *b)
{
    double x = cimag(((const disc_t *)a)->z), y = cimag(((const disc_t *)b)->z);
    return x < y ? -1 : x > y;
}

long study_roots(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long *uncertified)
{
    fiv_err_t err;
    if (fiv_rootset_solve(rs, m, f, 16, NULL, 0, &err)) return -1;
    disc_t *d = malloc(sizeof *d * (size_t)(rs->n + 1));
    if (!d) {
        fiv_rootset_clear(rs);
        return -1;
    }
    for (long i = 0; i < rs->n; i++) d[i] = (disc_t){rs->z[i], rs->radius[i], rs->status[i]};
    qsort(d, (size_t)rs->n, sizeof *d, by_freq);
    for (long i = 0; i < rs->n; i++) rs->z[i] = d[i].z, rs->radius[i] = d[i].radius, rs->status[i] = d[i].status;
    free(d);
    if (uncertified) *uncertified = fiv_rootset_uncertified(rs);
    return rs->n;
}

void study_write_points(const study_t *s, const char *name, const double complex *z, long n)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return;
    fputs("freq_hz,growth\n", f);
    for (long i = 0; i < n; i++) fprintf(f, "%.12g,%.12g\n", cimag(z[i]) / TWO_PI, creal(z[i]));
    fclose(f);
}

void study_write_roots(const study_t *s, const char *name, const fiv_rootset_t *rs)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return;
    fputs("freq_hz,growth,radius,status,stability,freq_radius\n", f);
    for (long i = 0; i < rs->n; i++) {
        fiv_decimal_disc_t d;
        fiv_root_status_t st;
        if (fiv_decimal_row_d(&d, &st, rs->z[i], rs->radius[i], rs->status[i], 16) == FIV_OK)
            fprintf(f, "%s,%s,%s,%s,%s,%s\n", d.freq, d.re, d.radius, fiv_root_status_name(st),
                    fiv_stability_name(d.stability), d.freq_radius);
        else cli_outdir_fail(s->out, name, ENOMEM); /* a row left out: the file is not all there */
        fiv_decimal_disc_clear(&d);
    }
    fclose(f);
}

long study_poles(double complex **z, const fiv_model_t *m)
{
    long n = (long)m->table.n;
    *z = malloc(sizeof(double complex) * (size_t)(2 * n + 1));
    for (long j = 0; j < n; j++) {
        double w = TWO_PI * m->table.modes[j].f_hz.d, ze = m->table.modes[j].zeta.d;
        double complex d = ze < 1 ? I * w * sqrt(1 - ze * ze) : w * sqrt(ze * ze - 1);
        (*z)[2 * j] = -ze * w + d;
        (*z)[2 * j + 1] = -ze * w - d;
    }
    return 2 * n;
}

void study_claim(study_t *s, const char *claim, const char *paper, const char *found, int reproduced)
{
    if (s->nclaims >= 32) return;
    snprintf(s->claims[s->nclaims++], sizeof s->claims[0], "| %s | %s | %s | %s |", claim, paper, found,
             reproduced ? "reproduced" : "**not reproduced**");
}

long study_unstable(const fiv_rootset_t *rs, long *marginal, double *max_growth, double *at_freq)
{
    long c[3] = {0, 0, 0};
    *max_growth = -INFINITY;
    *at_freq = NAN;
    for (long i = 0; i < rs->n; i++) {
        double complex z = rs->z[i];
        if (cimag(z) <= 0) continue;
        c[fiv_stability_d(creal(z), rs->radius[i])]++;
        if (creal(z) > *max_growth) *max_growth = creal(z), *at_freq = cimag(z) / TWO_PI;
    }
    if (marginal) *marginal = c[FIV_MARGINAL];
    return c[FIV_UNSTABLE];
}
