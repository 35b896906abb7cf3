/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: parameter clouds of local and global models on the paper's joint grid (mu with one mode's
 * frequency), the global ones computed once, and one local-against-global figure with its verdict. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_util.h"

#define CACHE_MAX 160 /* the study needs about 90: 2 x 3 x 12 consecutive clouds and the figures' */

struct study_cache {
    long n;
    struct {
        char key[200];
        char csv[128];
        fiv_cloud_t c;
    } e[CACHE_MAX];
};

void study_grid(fiv_grid_t *g, const study_t *s, double mu, const char *mode, int mu_too)
{
    memset(g, 0, sizeof *g);
    g->samples = s->samples;
    double a = fabs(mu) ? fabs(mu) : s->mu, sign = mu < 0 ? -1 : 1;
    if (mu_too) {
        strcpy(g->axis[g->naxes].name, "mu");
        g->axis[g->naxes].lo = sign > 0 ? 0.8 * a : -1.2 * a; /* lo <= hi */
        g->axis[g->naxes].hi = sign > 0 ? 1.2 * a : -0.8 * a;
        g->naxes++;
    }
    if (mode) {
        snprintf(g->axis[g->naxes].name, sizeof g->axis[0].name, "f.%s", mode);
        g->axis[g->naxes].lo = 0.9, g->axis[g->naxes].hi = 1.1;
        g->naxes++;
    }
}

static void cache_key(char *key, size_t size, fiv_func_t f, double mu, const char *kn, const char *eps,
                      const fiv_grid_t *g)
{
    snprintf(key, size, "%s_%s_%s_%s", fiv_func_name(f), strcmp(kn, "inf") ? kn : "rigid", eps, mu > 0 ? "cw" : "acw");
    for (long a = 0; a < g->naxes; a++) {
        size_t l = strlen(key);
        snprintf(key + l, size - l, "_%s", strncmp(g->axis[a].name, "f.", 2) ? g->axis[a].name : g->axis[a].name + 2);
    }
    size_t l = strlen(key);
    snprintf(key + l, size - l, "_%ld", g->samples);
}

const fiv_cloud_t *study_global_cloud(study_t *s, fiv_func_t f, double mu, const char *kn, const char *eps,
                                      const fiv_grid_t *g)
{
    char key[200];
    cache_key(key, sizeof key, f, mu, kn, eps, g);
    if (!s->cache && !(s->cache = calloc(1, sizeof *s->cache))) return NULL;
    struct study_cache *c = s->cache;
    for (long k = 0; k < c->n; k++)
        if (!strcmp(c->e[k].key, key)) return &c->e[k].c;
    if (c->n == CACHE_MAX) {
        fprintf(s->report, "\n*The global cloud %s was not computed: more than %d clouds.*\n", key, CACHE_MAX);
        return NULL;
    }
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, NULL, INFINITY, mu, kn, eps, &err)) return NULL;
    int rc = fiv_cloud_run(&c->e[c->n].c, &m, f, g, STUDY_CLOUD_DIGITS, &err);
    fiv_model_clear(&m);
    if (rc) {
        fprintf(s->report, "\n*The global cloud %s failed: %s.*\n", key, err.msg);
        return NULL;
    }
    strcpy(c->e[c->n].key, key);
    snprintf(c->e[c->n].csv, sizeof c->e[0].csv, "global_%s.csv", key);
    const fiv_cloud_t *cl = &c->e[c->n].c;
    study_write_discs(s, c->e[c->n].csv, cl->z, cl->radius, cl->status, cl->points * cl->n, 1, STUDY_CLOUD_DIGITS);
    return &c->e[c->n++].c;
}

/* The CSV a cached cloud was written to. */
static const char *global_csv(const study_t *s, const fiv_cloud_t *cl)
{
    for (long k = 0; k < s->cache->n; k++)
        if (&s->cache->e[k].c == cl) return s->cache->e[k].csv;
    return "";
}

void study_cache_clear(study_t *s)
{
    study_zeta_cache_clear(s);
    if (!s->cache) return;
    for (long k = 0; k < s->cache->n; k++) fiv_cloud_clear(&s->cache->e[k].c);
    free(s->cache);
    s->cache = NULL;
}

static void pct(char *buf, size_t size, double rel)
{
    if (isnan(rel)) snprintf(buf, size, "none");
    else if (isinf(rel)) snprintf(buf, size, "no partner");
    else snprintf(buf, size, "%.2g %%", 100 * rel);
}

/* "+586 1/s at 11525 Hz (unstable)", or "none" for a band without roots. */
static void least_damped(char *buf, size_t size, const fiv_cloud_band_t *b)
{
    if (!b->roots) snprintf(buf, size, "none");
    else
        snprintf(buf, size, "%+.4g 1/s at %.0f Hz (%s)", b->max_growth, b->max_growth_hz,
                 fiv_stability_name(fiv_stability_d(b->max_growth, b->max_growth_radius)));
}

/* One model's part of the comparison text: its roots in the band, the points where one is proven
 * unstable (with the largest growth), and its unstable roots outside the band. Returns what snprintf
 * would have written (0 when size is 0). */
static size_t model_bands(char *buf, size_t size, const char *Name, const char *name, long roots,
                          const fiv_cloud_band_t *in, const fiv_cloud_band_t *out)
{
    if (!size) return 0;
    size_t n = (size_t)snprintf(buf, size, "%s: %ld roots in the band, proven unstable at %ld points", Name, roots,
                                in->points_unstable);
    if (in->points_unstable && n < size)
        n += (size_t)snprintf(buf + n, size - n, " (largest growth %+.4g 1/s at %.0f Hz)", in->max_growth,
                              in->max_growth_hz);
    if (out->unstable && n < size)
        n += (size_t)snprintf(buf + n, size - n, "; outside the band %ld unstable %s roots (up to %+.4g 1/s at %.0f Hz)",
                              out->unstable, name, out->max_growth, out->max_growth_hz);
    return n;
}

void study_compare_text(char *buf, size_t size, const study_local_result_t *r)
{
    const fiv_cloud_compare_t *c = &r->cmp;
    char lm[32], lw[32], gm[32];
    pct(lm, sizeof lm, c->local_median), pct(lw, sizeof lw, c->local_worst), pct(gm, sizeof gm, c->global_median);
    size_t n = (size_t)snprintf(buf, size, "Band of validity %.0f-%.0f Hz, %ld grid points. ", r->lo, r->hi, c->points);
    n += model_bands(buf + n, n < size ? size - n : 0, "Global", "global", c->global_roots, &r->global, &r->global_outside);
    if (n < size) n += (size_t)snprintf(buf + n, size - n, ". ");
    n += model_bands(buf + n, n < size ? size - n : 0, "Local", "local", c->local_roots, &r->local, &r->local_outside);
    if (r->has_nominal && n < size) {
        char gs[96], ls[96];
        least_damped(gs, sizeof gs, &r->global_nominal), least_damped(ls, sizeof ls, &r->local_nominal);
        n += (size_t)snprintf(buf + n, size - n, ". At the nominal point the least damped root in the band: global %s, "
                              "local %s", gs, ls);
    }
    if (n < size)
        n += (size_t)snprintf(buf + n, size - n, ". Local to nearest global root: median %s (worst %s), %ld of %ld beyond "
                              "%.0f %%; global to nearest local root: median %s, %ld of %ld global roots of the band "
                              "without a local partner within %.0f %%. Instability at the same grid points: %ld both, "
                              "%ld global only, %ld local only.", lm, lw, c->local_unpartnered, c->local_roots,
                              100 * c->tol, gm, c->global_unpartnered, c->global_roots, 100 * c->tol,
                              c->points_both_unstable, c->points_global_only, c->points_local_only);
    if ((r->uncertified_global || r->uncertified_local) && n < size)
        snprintf(buf + n, size - n, " Not certified to the digits asked: %ld global and %ld local cloud roots (their "
                 "discs are wider; stability is still read from them).", r->uncertified_global, r->uncertified_local);
}

/* Band of validity: the local model's lowest to highest mode frequency, widened by the varied mode's
 * +-10 %; a single mode's band (a line) is its +-10 %. */
static void band_of(double *lo, double *hi, const fiv_model_t *m, const char *vary)
{
    *lo = INFINITY, *hi = -INFINITY;
    for (size_t j = 0; j < m->table.n; j++) {
        double f = m->table.modes[j].f_hz.d;
        int varied = vary && !strcmp(vary, m->table.modes[j].name);
        *lo = fmin(*lo, varied || m->table.n == 1 ? 0.9 * f : f);
        *hi = fmax(*hi, varied || m->table.n == 1 ? 1.1 * f : f);
    }
}

static void band_merge(fiv_cloud_band_t *a, const fiv_cloud_band_t *b)
{
    a->roots += b->roots, a->unstable += b->unstable, a->marginal += b->marginal, a->stable += b->stable;
    a->points_unstable += b->points_unstable;
    if (b->max_growth > a->max_growth)
        a->max_growth = b->max_growth, a->max_growth_hz = b->max_growth_hz, a->max_growth_radius = b->max_growth_radius;
}

static const char *dir_name(double mu) { return mu > 0 ? "clockwise" : "anticlockwise"; }

static const char *contact_name(fiv_func_t f, const char *kn, const char *eps, char *buf, size_t size)
{
    int finite = strcmp(kn, "inf") != 0, velocity = strcmp(eps, "0") != 0;
    snprintf(buf, size, "p_%s, %s%s N/m, %s%s%s", fiv_func_name(f), finite ? "kn = kt = " : "rigid contact",
             finite ? kn : "", velocity ? "epsN0 = " : "constant friction", velocity ? eps : "", velocity ? " N s/m" : "");
    if (!finite) { /* "rigid contact N/m" reads wrong */
        char *u = strstr(buf, " N/m");
        if (u) memmove(u, u + 4, strlen(u + 4) + 1);
    }
    return buf;
}

void study_grid_text(char *buf, size_t size, const fiv_grid_t *g)
{
    size_t n = 0;
    buf[0] = 0;
    for (long a = 0; a < g->naxes && n < size; a++)
        n += (size_t)snprintf(buf + n, size - n, "%s%s %.3g..%.3g", a ? " x " : "", g->axis[a].name, g->axis[a].lo,
                              g->axis[a].hi);
    if (n < size)
        snprintf(buf + n, size - n, g->naxes == 2 ? " (%ld x %ld points)" : g->naxes ? " (%ld points)" : "nominal",
                 g->samples, g->samples);
}

/* Over which damping the nominal point's stability holds: the boundary call on the global and the local
 * model at the nominal mu (one call a model, shared); the cloud's other grid points are not called. */
static void nominal_damping(char *buf, size_t size, study_t *s, const study_local_case_t *c,
                            const study_local_result_t *res)
{
    const study_crossings_t *zc[2] = {study_zeta_cached(s, NULL, c->f, c->mu, c->kn, c->eps),
                                      study_zeta_cached(s, c->modes, c->f, c->mu, c->kn, c->eps)};
    char holds[120];
    study_zeta_holds_text(holds, sizeof holds, zc, 2, strtod(s->zeta, NULL));
    if (res->has_nominal)
        snprintf(buf, size, "the nominal point's stability (global %ld, local %ld roots of the band proven unstable) %s "
                 "(the boundary call over zeta in [0, %g], both models; the other grid points at zeta = %s only)",
                 res->global_nominal.unstable, res->local_nominal.unstable, holds, STUDY_ZETA_MAX, s->zeta);
    else
        snprintf(buf, size, "the nominal models' stability %s (the boundary call over zeta in [0, %g], both models; "
                 "the grid points at zeta = %s only)", holds, STUDY_ZETA_MAX, s->zeta);
}

void study_local_case(study_t *s, const study_local_case_t *c, study_local_result_t *res)
{
    memset(res, 0, sizeof *res);
    fiv_grid_t g;
    study_grid(&g, s, c->mu, c->vary, c->mu_too);
    const fiv_cloud_t *gc = study_global_cloud(s, c->f, c->mu, c->kn, c->eps, &g);
    fiv_model_t m;
    fiv_err_t err;
    fiv_cloud_t lc;
    if (!gc || study_model(&m, s, c->modes, INFINITY, c->mu, c->kn, c->eps, &err)) return;
    band_of(&res->lo, &res->hi, &m, c->vary);
    int rc = fiv_cloud_run(&lc, &m, c->f, &g, STUDY_CLOUD_DIGITS, &err);
    fiv_model_clear(&m);
    if (rc) {
        fprintf(s->report, "\n*%s: the local cloud failed: %s.*\n", c->fig, err.msg);
        return;
    }
    if (fiv_cloud_compare(&res->cmp, &lc, gc, res->lo, res->hi, STUDY_GOOD, &err)) {
        fiv_cloud_clear(&lc);
        return;
    }
    res->ok = 1;
    fiv_cloud_band(&res->global, gc, res->lo, res->hi);
    fiv_cloud_band(&res->local, &lc, res->lo, res->hi);
    fiv_cloud_band_t above;
    fiv_cloud_band(&res->local_outside, &lc, 0, res->lo * (1 - 1e-12));
    fiv_cloud_band(&above, &lc, res->hi * (1 + 1e-12), INFINITY);
    band_merge(&res->local_outside, &above);
    fiv_cloud_band(&res->global_outside, gc, 0, res->lo * (1 - 1e-12));
    fiv_cloud_band(&above, gc, res->hi * (1 + 1e-12), INFINITY);
    band_merge(&res->global_outside, &above);
    res->uncertified_global = gc->uncertified, res->uncertified_local = lc.uncertified;
    res->has_nominal = g.samples % 2 == 1;
    if (res->has_nominal) { /* the middle point alone, as a one-point cloud */
        const fiv_cloud_t *both[2] = {gc, &lc};
        fiv_cloud_band_t *out[2] = {&res->global_nominal, &res->local_nominal};
        for (int q = 0; q < 2; q++) {
            fiv_cloud_t one = *both[q];
            long k = one.points / 2;
            one.points = 1, one.z += k * one.n, one.radius += k * one.n, one.status += k * one.n;
            fiv_cloud_band(out[q], &one, res->lo, res->hi);
        }
    }
    res->verdict = fiv_cloud_verdict(&res->cmp, STUDY_GOOD);
    /* the nominal model itself: a local instability the global model lacks there, or the reverse, is a
     * disagreement however close the clouds are */
    int nominal_differs = res->has_nominal && (res->global_nominal.unstable > 0) != (res->local_nominal.unstable > 0);
    fiv_local_facts_t *fa = &res->facts;
    memset(fa, 0, sizeof *fa);
    fa->verdict = res->verdict, fa->points = res->cmp.points;
    fa->global_unstable = res->global.points_unstable, fa->local_unstable = res->local.points_unstable;
    fa->both_unstable = res->cmp.points_both_unstable, fa->local_only = res->cmp.points_local_only;
    fa->local_outside = res->local_outside.unstable, fa->nominal_differs = nominal_differs;
    fiv_cloud_band_t edge;
    const fiv_cloud_t *clouds[2] = {gc, &lc};
    long *near[2] = {&fa->global_near, &fa->local_near};
    for (int q = 0; q < 2; q++) {
        fiv_cloud_band(&edge, clouds[q], res->lo * (1 - FIV_CLAIM_NEAR_BAND), res->lo * (1 - 1e-12));
        *near[q] = edge.points_unstable;
        fiv_cloud_band(&edge, clouds[q], res->hi * (1 + 1e-12), res->hi * (1 + FIV_CLAIM_NEAR_BAND));
        *near[q] += edge.points_unstable;
    }
    if (c->at_hz > 0) {
        fiv_cloud_band(&edge, gc, c->at_hz * (1 - FIV_CLAIM_AT_HZ), c->at_hz * (1 + FIV_CLAIM_AT_HZ));
        fa->global_at_hz = edge.points_unstable;
    }
    fiv_local_expect_t ex = {c->expect, c->expect_unstable, c->at_hz};
    res->claim = fiv_claim_local(fa, &ex);
    if (c->quiet) {
        fiv_cloud_clear(&lc);
        return;
    }

    /* the chart: global circles, local dots, proven-unstable discs marked */
    char lcsv[128], title[256], caption[400], cn[96];
    snprintf(lcsv, sizeof lcsv, "%s_local.csv", c->stem);
    study_write_discs(s, lcsv, lc.z, lc.radius, lc.status, lc.points * lc.n, 1, STUDY_CLOUD_DIGITS);
    const char *gcsv = global_csv(s, gc);
    study_pts_t pts[2];
    study_pts_of(&pts[0], gc->z, gc->points * gc->n);
    study_pts_of(&pts[1], lc.z, lc.points * lc.n);
    study_range_t r;
    double w = 0.1 * (res->hi - res->lo) + 0.1 * res->hi; /* around the band; unstable roots widen it */
    study_range(&r, pts, 2, fmax(0, res->lo - w), res->hi + w, 1);
    study_pts_free(&pts[0]), study_pts_free(&pts[1]);
    contact_name(c->f, c->kn, c->eps, cn, sizeof cn);
    snprintf(title, sizeof title, "%s: local %s against global, %s", c->fig, c->modes, dir_name(c->mu));
    char gt[128];
    study_grid_text(gt, sizeof gt, &g);
    snprintf(caption, sizeof caption, "%s (%s, %s): local model %s (dots) against the global %zu-mode model "
             "(circles) over %s; black triangles: roots proven unstable by their discs; dashed: band of validity",
             c->fig, cn, dir_name(c->mu), c->modes, s->table.n, gt);
    plot_t p = {.out = s->out, .name = c->stem, .title = title, .xlabel = "frequency Im s / 2 pi (Hz)",
                .ylabel = "growth rate Re s (1/s)", .vlines = {res->lo, res->hi}, .nvlines = 2};
    const char *unstable_using = "1:(strcol(5) eq \"unstable\" ? $2 : 1/0)";
    plot_series_t ser[4] = {{gcsv, "1:2", "points pt 6 ps 1.1 lc rgb '#808080'", "global"},
                            {lcsv, "1:2", "points pt 7 ps 0.5 lc rgb '#d02020'", "local"},
                            {gcsv, unstable_using, "points pt 9 ps 1.2 lc rgb 'black'", "proven unstable (global)"},
                            {lcsv, unstable_using, "points pt 8 ps 1.0 lc rgb 'black'", "proven unstable (local)"}};
    fprintf(s->report, "\n### %s: %s, %s\n", c->fig, c->modes, dir_name(c->mu));
    study_figure(s, &p, ser, 4, caption, &r);
    char text[2000], damping[400];
    study_compare_text(text, sizeof text, res);
    nominal_damping(damping, sizeof damping, s, c, res);
    fprintf(s->report, "\n%s\n\n**Verdict: %s.** The paper: %s. Against the paper: %s. Over the damping: %s.\n", text,
            fiv_local_verdict_name(res->verdict), c->paper,
            s->paper_table ? study_verdict_name(res->claim) : "not applicable (the model is not Table 1)", damping);
    char claim[200], found[1300], lm[32];
    pct(lm, sizeof lm, res->cmp.local_median);
    snprintf(claim, sizeof claim, "%s: local %s, %s (%s)", c->fig, c->modes, dir_name(c->mu), cn);
    char peak[96] = "";
    if (res->global.points_unstable)
        snprintf(peak, sizeof peak, " (up to %+.0f 1/s at %.0f Hz)", res->global.max_growth, res->global.max_growth_hz);
    char nominal[300] = "";
    if (nominal_differs) {
        char gs[96], ls[96];
        least_damped(gs, sizeof gs, &res->global_nominal), least_damped(ls, sizeof ls, &res->local_nominal);
        snprintf(nominal, sizeof nominal, "; at the nominal point the two differ: global %s, local %s", gs, ls);
    }
    snprintf(found, sizeof found, "%s: local roots %s from the global ones (median), %ld of %ld global roots of the band "
             "without a partner; unstable grid points: global %ld%s, local %ld, both %ld; local unstable roots outside "
             "the band: %ld%s", fiv_local_verdict_name(res->verdict), lm, res->cmp.global_unpartnered,
             res->cmp.global_roots, res->global.points_unstable, peak, res->local.points_unstable,
             res->cmp.points_both_unstable, res->local_outside.unstable, nominal);
    size_t used = strlen(found);
    snprintf(found + used, sizeof found - used, "; over the damping: %s", damping);
    study_claim_table1(s, claim, c->paper, found, res->claim);
    fiv_cloud_clear(&lc);
}
