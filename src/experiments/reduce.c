/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Automatic mode selection (reduce.h): significance, ranking, union, the scan over frequency. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "fiv/reduce.h"


const char *fiv_measure_name(fiv_measure_t m)
{
    return m == FIV_MEASURE_DAMPED ? "damped" : m == FIV_MEASURE_E2 ? "E2" : "D";
}

const char *fiv_measure_formula(fiv_measure_t m)
{
    switch (m) {
    case FIV_MEASURE_DAMPED: return "|(a11 + mu a12)/(w_n^2 + 2 i zeta_n w_n w_c - w_c^2)| (paper eq. 16)";
    case FIV_MEASURE_E2: return "|a22/(w_n^2 - w_c^2)| (paper eq. 18)";
    default: return "|(a11 + mu a12)/(w_n^2 - w_c^2)| (paper eq. 15)";
    }
}

int fiv_measure_parse(fiv_measure_t *m, const char *text, fiv_err_t *err)
{
    if (!strcmp(text, "D")) *m = FIV_MEASURE_D;
    else if (!strcmp(text, "damped")) *m = FIV_MEASURE_DAMPED;
    else if (!strcmp(text, "E2")) *m = FIV_MEASURE_E2;
    else return fiv_err_set(err, FIV_EINPUT, "--measure: unknown '%s' (expected D, damped or E2)", text);
    return FIV_OK;
}

double fiv_significance(const fiv_mode_t *md, double mu, double f_c_hz, fiv_measure_t meas)
{
    double num = meas == FIV_MEASURE_E2 ? md->a22.d : md->a11.d + mu * md->a12.d;
    if (num == 0) return 0; /* the mode has no term in this function, on resonance or not */
    double fn = md->f_hz.d;
    /* (f_n - f_c)(f_n + f_c) is exactly 0 only when f_c = f_n, and loses no accuracy near it */
    double diff = FIV_TWO_PI * FIV_TWO_PI * ((fn - f_c_hz) * (fn + f_c_hz));
    if (meas == FIV_MEASURE_DAMPED) {
        double im = 2 * md->zeta.d * (FIV_TWO_PI * fn) * (FIV_TWO_PI * f_c_hz);
        double mag = hypot(diff, im);
        return mag == 0 ? INFINITY : fabs(num) / mag;
    }
    return diff == 0 ? INFINITY : fabs(num / diff);
}

void fiv_reduce_opts_default(fiv_reduce_opts_t *o)
{
    o->band = 0.1;
    o->top = 3;
    o->samples = 21;
    o->measure = FIV_MEASURE_D;
}

int fiv_reduce_opts_check(const fiv_reduce_opts_t *o, fiv_err_t *err)
{
    if (!(o->band >= 0 && o->band < 1))
        return fiv_err_set(err, FIV_EINPUT, "--band: %g is not a relative half-width in [0, 1)", o->band);
    if (o->top < 1) return fiv_err_set(err, FIV_EINPUT, "--top: %ld, expected at least 1", o->top);
    if (o->samples < 1) return fiv_err_set(err, FIV_EINPUT, "--samples: %ld, expected at least 1", o->samples);
    return FIV_OK;
}

/* Sample k of n over f (1 +- band): the offset is computed as a multiple of band so that the middle
 * sample of an odd count is f itself, exactly (a mode on f then gets its infinite significance). */
static double sample_freq(double f, double band, long k, long n)
{
    if (n == 1) return f;
    return f * (1 + band * (double)(2 * k - (n - 1)) / (double)(n - 1));
}

typedef struct {
    double s;
    long j;
} ranked_t;

static int cmp_ranked(const void *a, const void *b)
{
    const ranked_t *x = a, *y = b;
    if (x->s != y->s) return x->s > y->s ? -1 : 1; /* most significant first */
    return (x->j > y->j) - (x->j < y->j);          /* ties: the lower-frequency mode */
}

/* One frequency of interest: significance at every sample, the top modes, their union (or'ed into
 * selected). sig, rank may be NULL when only the union is wanted; tmp holds n ranked_t. */
static void select_at(const fiv_model_t *m, double f, const fiv_reduce_opts_t *o, long top, double *sig,
                      long *rank, unsigned char *selected, ranked_t *tmp)
{
    long n = (long)m->table.n;
    for (long k = 0; k < o->samples; k++) {
        double fk = sample_freq(f, o->band, k, o->samples);
        for (long j = 0; j < n; j++) {
            tmp[j].s = fiv_significance(&m->table.modes[j], m->c.mu.d, fk, o->measure);
            tmp[j].j = j;
            if (sig) sig[k * n + j] = tmp[j].s;
        }
        qsort(tmp, (size_t)n, sizeof *tmp, cmp_ranked);
        for (long r = 0; r < top; r++) {
            if (rank) rank[k * top + r] = tmp[r].j;
            selected[tmp[r].j] = 1;
        }
    }
}

int fiv_reduce_select(fiv_selection_t *s, const fiv_model_t *m, double f_hz, const fiv_reduce_opts_t *o,
                      fiv_err_t *err)
{
    memset(s, 0, sizeof *s);
    int rc = fiv_reduce_opts_check(o, err);
    if (rc) return rc;
    if (!(f_hz >= 0) || !isfinite(f_hz))
        return fiv_err_set(err, FIV_EINPUT, "--freq: %g Hz, expected a finite frequency >= 0", f_hz);
    long n = (long)m->table.n;
    if (n < 1) return fiv_err_set(err, FIV_EINPUT, "the model has no modes");
    s->f_hz = f_hz;
    s->mu = m->c.mu.d;
    s->measure = o->measure;
    s->n_modes = n;
    s->samples = o->samples;
    s->top = o->top < n ? o->top : n;
    s->sample_hz = malloc(sizeof(double) * (size_t)s->samples);
    s->sig = malloc(sizeof(double) * (size_t)(s->samples * n));
    s->rank = malloc(sizeof(long) * (size_t)(s->samples * s->top));
    s->selected = calloc((size_t)n, sizeof(int));
    unsigned char *sel = calloc((size_t)n, 1);
    ranked_t *tmp = malloc(sizeof(ranked_t) * (size_t)n);
    if (!s->sample_hz || !s->sig || !s->rank || !s->selected || !sel || !tmp) {
        free(sel), free(tmp);
        fiv_selection_clear(s);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    for (long k = 0; k < s->samples; k++) s->sample_hz[k] = sample_freq(f_hz, o->band, k, o->samples);
    select_at(m, f_hz, o, s->top, s->sig, s->rank, sel, tmp);
    for (long j = 0; j < n; j++) {
        s->selected[j] = sel[j];
        s->n_selected += sel[j];
    }
    free(sel);
    free(tmp);
    return FIV_OK;
}

void fiv_selection_clear(fiv_selection_t *s)
{
    free(s->sample_hz);
    free(s->sig);
    free(s->rank);
    free(s->selected);
    memset(s, 0, sizeof *s);
}

size_t fiv_selection_names(char *buf, size_t size, const fiv_selection_t *s, const fiv_model_t *m,
                           fiv_name_order_t order)
{
    size_t len = 0;
    if (size) buf[0] = 0;
    /* paper order: a pass over the pin modes, then one over the others' (the disc's; each already by
     * frequency) */
    for (int pass = 0; pass < (order == FIV_ORDER_PAPER ? 2 : 1); pass++)
        for (long j = 0; j < s->n_modes; j++) {
            const fiv_mode_t *md = &m->table.modes[j];
            if (!s->selected[j] || (order == FIV_ORDER_PAPER && (md->sub == FIV_PIN) != (pass == 0)))
                continue;
            size_t need = strlen(md->name) + (len ? 1 : 0);
            if (len + need < size) {
                if (len) buf[len] = ',';
                strcpy(buf + len + (len ? 1 : 0), md->name);
            }
            len += need;
        }
    return len;
}

int fiv_selection_model(fiv_model_t *local, const fiv_model_t *m, const fiv_selection_t *s, fiv_err_t *err)
{
    fiv_table_t t;
    t.n = 0;
    t.modes = malloc(sizeof(fiv_mode_t) * (size_t)(s->n_selected > 0 ? s->n_selected : 1));
    if (!t.modes) return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    for (long j = 0; j < s->n_modes; j++)
        if (s->selected[j]) t.modes[t.n++] = m->table.modes[j];
    int rc = fiv_model_init(local, &t, &m->c, err);
    if (!rc) local->reduced_poles = m->reduced_poles;
    free(t.modes);
    return rc;
}

void fiv_selection_span(double *lo_hz, double *hi_hz, const fiv_selection_t *s, const fiv_model_t *m)
{
    *lo_hz = INFINITY, *hi_hz = -INFINITY;
    for (long j = 0; j < s->n_modes; j++)
        if (s->selected[j]) {
            double f = m->table.modes[j].f_hz.d;
            *lo_hz = fmin(*lo_hz, f);
            *hi_hz = fmax(*hi_hz, f);
        }
}

int fiv_reduce_scan(fiv_scan_t *sc, const fiv_model_t *m, double lo, double hi, double step,
                    const fiv_reduce_opts_t *o, fiv_err_t *err)
{
    memset(sc, 0, sizeof *sc);
    int rc = fiv_reduce_opts_check(o, err);
    if (rc) return rc;
    if (!(lo >= 0) || !(hi > lo) || !isfinite(hi))
        return fiv_err_set(err, FIV_EINPUT, "--scan: %g:%g, expected 0 <= LO < HI (Hz)", lo, hi);
    if (!(step > 0) || !isfinite(step)) return fiv_err_set(err, FIV_EINPUT, "--step: %g, expected > 0 Hz", step);
    double count = floor((hi - lo) / step + 1e-9) + 1;
    if (count > 1e6) return fiv_err_set(err, FIV_EINPUT, "--scan: %.0f frequencies, at most 1000000", count);
    long n = (long)m->table.n, nf = (long)count, top = o->top < n ? o->top : n;
    sc->n_freq = nf;
    sc->n_modes = n;
    sc->f_hz = malloc(sizeof(double) * (size_t)nf);
    sc->selected = calloc((size_t)(nf * n), 1);
    ranked_t *tmp = malloc(sizeof(ranked_t) * (size_t)(n > 0 ? n : 1));
    if (!sc->f_hz || !sc->selected || !tmp) {
        free(tmp);
        fiv_scan_clear(sc);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    for (long k = 0; k < nf; k++) {
        sc->f_hz[k] = lo + (double)k * step; /* from the index, not accumulated: no drift */
        select_at(m, sc->f_hz[k], o, top, NULL, NULL, sc->selected + k * n, tmp);
    }
    free(tmp);
    return FIV_OK;
}

void fiv_scan_clear(fiv_scan_t *sc)
{
    free(sc->f_hz);
    free(sc->selected);
    memset(sc, 0, sizeof *sc);
}

int fiv_compare_in_band(const fiv_compare_t *c, double complex z)
{
    double f = cimag(z) / FIV_TWO_PI;
    return f >= c->lo_hz && f <= c->hi_hz;
}

/* For each a[i], the index of the nearest b[j] (s-plane distance), -1 when nb = 0. */
static void nearest(long *out, const double complex *a, long na, const double complex *b, long nb)
{
    for (long i = 0; i < na; i++) {
        long best = -1;
        double bd = INFINITY;
        for (long j = 0; j < nb; j++) {
            double d = cabs(a[i] - b[j]);
            if (best < 0 || d < bd) bd = d, best = j;
        }
        out[i] = best;
    }
}

int fiv_reduce_compare(fiv_compare_t *c, const fiv_model_t *global, const fiv_model_t *local, fiv_func_t f,
                       double lo_hz, double hi_hz, long digits, fiv_err_t *err)
{
    memset(c, 0, sizeof *c);
    c->lo_hz = lo_hz;
    c->hi_hz = hi_hz;
    c->digits = digits;
    int rc = fiv_rootset_solve(&c->local, local, f, digits, NULL, 0, err);
    if (rc) return rc;
    if ((rc = fiv_rootset_solve(&c->global, global, f, digits, NULL, 0, err))) {
        fiv_rootset_clear(&c->local);
        return rc;
    }
    c->local_nearest = malloc(sizeof(long) * (size_t)(c->local.n + 1));
    c->global_nearest = malloc(sizeof(long) * (size_t)(c->global.n + 1));
    if (!c->local_nearest || !c->global_nearest) {
        fiv_compare_clear(c);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    nearest(c->local_nearest, c->local.z, c->local.n, c->global.z, c->global.n);
    nearest(c->global_nearest, c->global.z, c->global.n, c->local.z, c->local.n);
    return FIV_OK;
}

void fiv_compare_clear(fiv_compare_t *c)
{
    fiv_rootset_clear(&c->local);
    fiv_rootset_clear(&c->global);
    free(c->local_nearest);
    free(c->global_nearest);
    c->local_nearest = c->global_nearest = NULL;
}
