#include "study_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/sources.h"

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

static int by_freq(const void *a, const void *b)
{
    double x = cimag(*(const double complex *)a), y = cimag(*(const double complex *)b);
    return x < y ? -1 : x > y;
}

long study_roots(double complex **z, const fiv_model_t *m, fiv_func_t f, long *uncertified)
{
    fiv_err_t err;
    fiv_roots_t r;
    long n = -1;
    if (fiv_roots_of_model(&r, m, f, FIV_EVAL_AUTO, NULL, NULL, &err) == 0) {
        n = r.n;
        *z = malloc(sizeof(double complex) * (size_t)(n + 1));
        long un = 0;
        for (long i = 0; i < n; i++) {
            (*z)[i] = mpc_get_dc(r.r[i].z, MPC_RNDNN);
            un += r.r[i].status != FIV_ROOT_OK;
        }
        if (uncertified) *uncertified = un;
        qsort(*z, (size_t)n, sizeof(double complex), by_freq);
        fiv_roots_clear(&r);
    }
    return n;
}

void study_write_points(const study_t *s, const char *name, const double complex *z, long n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", s->dir, name);
    FILE *f = fopen(path, "w");
    if (!f) return;
    fputs("freq_hz,growth\n", f);
    for (long i = 0; i < n; i++) fprintf(f, "%.12g,%.12g\n", cimag(z[i]) / TWO_PI, creal(z[i]));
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

long study_unstable(const double complex *z, long n, double *max_growth, double *at_freq)
{
    long k = 0;
    *max_growth = -INFINITY;
    *at_freq = NAN;
    for (long i = 0; i < n; i++) {
        if (cimag(z[i]) <= 0) continue;
        if (creal(z[i]) > 0) k++;
        if (creal(z[i]) > *max_growth) *max_growth = creal(z[i]), *at_freq = cimag(z[i]) / TWO_PI;
    }
    return k;
}
