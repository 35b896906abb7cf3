/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certifying given approximate roots (certify.h): the true roots from the engine, a one-to-one
 * matching by nearness, rigorous discs around each given value, digits and verdicts. */
#include "fiv/certify.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/bounds.h"

void fiv_cert_opts_default(fiv_cert_opts_t *o)
{
    o->max_digits = 17;
    o->ok_digits = 6;
    o->start_prec = 0; /* the engine's choice: double-double when the values fit, else 128 bits */
    o->cancel = NULL;
}

const char *fiv_cert_status_name(fiv_cert_status_t s)
{
    static const char *const names[] = {"ok", "cluster", "wrong", "missing"};
    return names[s];
}

const char *fiv_cert_dominant_name(fiv_cert_dominant_t d)
{
    static const char *const names[] = {"none", "solver", "representation"};
    return names[d];
}

/* The larger precision of the two parts (mpc_get_prec says 0 when they differ). */
static mpfr_prec_t prec_of(const mpc_t z)
{
    mpfr_prec_t a = mpfr_get_prec(mpc_realref(z)), b = mpfr_get_prec(mpc_imagref(z));
    return a > b ? a : b;
}

/* ---- rigorous distances (64-bit) ---- */

/* Upper bound on |z - w| / |w| for a root known only as D(w, rho): (|z - w| + extra) / (|w| - rho),
 * +Inf when the disc holds 0 (no relative accuracy is defined). extra is rho, or more. */
static void rel_err_up(mpfr_t out, const mpc_t z, const mpc_t w, const mpfr_t rho, const mpfr_t extra)
{
    mpfr_t den;
    mpfr_init2(den, 64);
    fiv_dist_upper(out, z, w);
    mpfr_add(out, out, extra, MPFR_RNDU);
    mpc_abs(den, w, MPFR_RNDD);
    mpfr_sub(den, den, rho, MPFR_RNDD);
    if (mpfr_zero_p(out)) mpfr_set_zero(out, 1);
    else if (mpfr_sgn(den) <= 0 || !mpfr_number_p(out)) mpfr_set_inf(out, 1);
    else mpfr_div(out, out, den, MPFR_RNDU);
    mpfr_clear(den);
}

/* floor(-log10 e) in [0, max]: e is an upper bound, so the digits are never overstated. */
static long digits_of(const mpfr_t e, long max)
{
    if (mpfr_zero_p(e)) return max;
    if (!mpfr_number_p(e) || mpfr_cmp_ui(e, 1) >= 0) return 0;
    mpfr_t l;
    mpfr_init2(l, 64);
    mpfr_log10(l, e, MPFR_RNDU);
    mpfr_neg(l, l, MPFR_RNDD);
    double d = floor(mpfr_get_d(l, MPFR_RNDD));
    mpfr_clear(l);
    return d > (double)max ? max : (long)d;
}

/* Index of the root nearest z (the lowest index on ties); its distance (upward) in d. */
static long nearest(mpfr_t d, const mpc_t z, const fiv_roots_t *r)
{
    long best = -1;
    mpfr_t t;
    mpfr_init2(t, 64);
    for (long k = 0; k < r->n; k++) {
        fiv_dist_upper(t, z, r->r[k].z);
        if (best < 0 || mpfr_cmp(t, d) < 0) mpfr_set(d, t, MPFR_RNDU), best = k;
    }
    mpfr_clear(t);
    return best;
}

/* ---- true roots: groups and the matching ---- */

/* Roots the solver reports with one shared disc (a cluster, or a multiple root at 0 with radius 0)
 * are one target with room for as many claimants as it has roots: group[k] = its first member. */
static void group_roots(long *group, const fiv_roots_t *t)
{
    for (long k = 0; k < t->n; k++) {
        const fiv_root_t *a = &t->r[k];
        group[k] = k;
        if (a->cluster_size == 1 && !mpfr_zero_p(a->radius)) continue;
        for (long j = 0; j < k; j++) {
            const fiv_root_t *b = &t->r[j];
            if (group[j] == j && mpc_cmp(a->z, b->z) == 0 && mpfr_equal_p(a->radius, b->radius)) {
                group[k] = j;
                break;
            }
        }
    }
}

/* Candidate pairs per given value: its nearest groups. Values farther than that from every free root
 * are no answer to any of them. */
#define MATCH_CANDIDATES 32

typedef struct {
    long i, g;
    mpfr_srcptr d;
} pair_t;

static int cmp_pair(const void *a, const void *b)
{
    const pair_t *x = a, *y = b;
    int c = mpfr_cmp(x->d, y->d);
    if (c) return c;
    if (x->i != y->i) return x->i < y->i ? -1 : 1;
    return (x->g > y->g) - (x->g < y->g);
}

/* A given value's candidates: its K nearest groups (leaders), nearest first, distances upward in d. */
static long candidates(long *g, mpfr_t *d, long K, const mpc_t z, const long *group, const fiv_roots_t *t)
{
    long c = 0;
    mpfr_t x;
    mpfr_init2(x, 64);
    for (long k = 0; k < t->n; k++) {
        if (group[k] != k) continue;
        fiv_dist_upper(x, z, t->r[k].z);
        if (c == K && mpfr_cmp(x, d[K - 1]) >= 0) continue;
        long at = c < K ? c++ : K - 1; /* insertion: the farthest drops out */
        while (at > 0 && mpfr_cmp(x, d[at - 1]) < 0) {
            g[at] = g[at - 1];
            mpfr_swap(d[at], d[at - 1]);
            at--;
        }
        g[at] = k;
        mpfr_set(d[at], x, MPFR_RNDU);
    }
    mpfr_clear(x);
    return c;
}

/* A one-to-one matching of the given values to the true roots, closest pairs first, as MPSolve's own
 * check pairs each computed root with a root of its own: the pairs (value, group) over each value's
 * nearest groups, by increasing distance, are taken while the value is unmatched and the group has
 * room (a group has room for as many values as it has roots). A matched value keeps a member of its
 * group (truth[i], kept[i] = 1); a value left over (more values than roots, or every near root taken
 * by closer values) keeps its nearest root with kept[i] = 0. Members nobody kept are listed in missing
 * (returns their count). Returns -1 when out of memory. */
static long match(long *truth, char *kept, long *missing, const long *group, const fiv_roots_t *t, mpc_t *z,
                  long n)
{
    long m = t->n, K = MATCH_CANDIDATES < m ? MATCH_CANDIDATES : m;
    size_t np = (size_t)(n > 0 ? n : 1) * (size_t)(K > 0 ? K : 1);
    pair_t *p = malloc(sizeof *p * np);
    mpfr_t *d = malloc(sizeof(mpfr_t) * np);
    long *g = malloc(sizeof(long) * np), *used = calloc((size_t)(m > 0 ? m : 1), sizeof(long));
    if (!p || !d || !g || !used) {
        free(p), free(d), free(g), free(used);
        return -1;
    }
    for (size_t q = 0; q < np; q++) mpfr_init2(d[q], 64);
    long npairs = 0;
    for (long i = 0; i < n; i++) {
        long c = candidates(g + i * K, d + i * K, K, z[i], group, t);
        truth[i] = c ? g[i * K] : 0;
        kept[i] = 0;
        for (long q = 0; q < c; q++) p[npairs++] = (pair_t){i, g[i * K + q], d[i * K + q]};
    }
    qsort(p, (size_t)npairs, sizeof *p, cmp_pair);
    for (long q = 0; q < npairs; q++) {
        long i = p[q].i, gl = p[q].g;
        if (kept[i]) continue;
        for (long k = gl, seen = 0; k < m; k++) { /* the used[gl]-th member of the group, in index order */
            if (group[k] != gl) continue;
            if (seen++ == used[gl]) {
                truth[i] = k;
                kept[i] = 1;
                used[gl]++;
                break;
            }
        }
    }
    long nmiss = 0;
    for (long gl = 0; gl < m; gl++) {
        if (group[gl] != gl) continue;
        for (long k = gl, seen = 0; k < m; k++)
            if (group[k] == gl && seen++ >= used[gl]) missing[nmiss++] = k;
    }
    for (size_t q = 0; q < np; q++) mpfr_clear(d[q]);
    free(p), free(d), free(g), free(used);
    return nmiss;
}

/* ---- discs around the given values ---- */

/* D(z, |z - w| + rho) holds the disc of true root k whole; it holds exactly one root when k is
 * isolated and it meets no disc of another group. (With w the nearest root that is nearly automatic:
 * the digits, not this disc, say how good z is; the disc says which root z is judged against.) */
static int match_disc(mpfr_t R, const mpc_t z, const fiv_roots_t *t, const long *group, long k)
{
    const fiv_root_t *w = &t->r[k];
    fiv_dist_upper(R, z, w->z);
    mpfr_add(R, R, w->radius, MPFR_RNDU);
    if (!mpfr_number_p(R) || w->cluster_size != 1) return 0;
    int iso = 1;
    mpfr_t d, s;
    mpfr_inits2(64, d, s, (mpfr_ptr)0);
    for (long j = 0; j < t->n && iso; j++) {
        if (group[j] == group[k]) { /* a multiple root (at 0, radius 0) is not one root */
            iso = j == k;
            continue;
        }
        mpfr_add(s, R, t->r[j].radius, MPFR_RNDU);
        fiv_dist_lower(d, z, t->r[j].z);
        iso = mpfr_cmp(d, s) > 0;
    }
    mpfr_clears(d, s, (mpfr_ptr)0);
    return iso;
}

/* The engine's inclusion discs of the given set as it stands (no iteration), centred on the given
 * values: eng_r[i] (+Inf when none) and eng_iso[i]. Needs one given value per root; the values nearest
 * 0 stand for the evaluator's exact zero roots and get no disc here. Returns 1 when computed. */
static int given_set_discs(mpfr_t *eng_r, char *eng_iso, const fiv_eval_t *ev, mpc_t *z, long n,
                           mpfr_prec_t prec, fiv_err_t *err, int *rc)
{
    *rc = FIV_OK;
    if (ev->degree < 1 || n != ev->degree + ev->zero_roots) return 0;
    long *idx = malloc(sizeof(long) * (size_t)n);
    mpc_t *start = malloc(sizeof(mpc_t) * (size_t)ev->degree);
    if (!idx || !start) {
        free(idx), free(start);
        *rc = fiv_err_set(err, FIV_ENOMEM, "certify: out of memory for %ld values", n);
        return 0;
    }
    for (long i = 0; i < n; i++) idx[i] = i;
    /* move the zero_roots smallest values to the end (selection: zero_roots is small) */
    mpfr_t a, b;
    mpfr_inits2(64, a, b, (mpfr_ptr)0);
    for (long s = 0; s < ev->zero_roots; s++) {
        long last = n - 1 - s, best = 0;
        for (long i = 1; i <= last; i++) {
            mpc_abs(a, z[idx[i]], MPFR_RNDN);
            mpc_abs(b, z[idx[best]], MPFR_RNDN);
            if (mpfr_cmp(a, b) < 0) best = i;
        }
        long t = idx[best];
        idx[best] = idx[last], idx[last] = t;
    }
    mpfr_clears(a, b, (mpfr_ptr)0);
    long m = ev->degree;
    for (long j = 0; j < m; j++) {
        mpc_init2(start[j], prec_of(z[idx[j]]));
        mpc_set(start[j], z[idx[j]], MPC_RNDNN);
    }
    /* keep_centres: the disc reported must be centred on the value given, not moved onto the axis */
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    ro.goal = FIV_GOAL_ISOLATE;
    ro.keep_centres = 1;
    fiv_roots_t res;
    *rc = fiv_roots_validate(&res, ev, start, m, prec, &ro, err);
    if (*rc == FIV_OK) {
        for (long j = 0; j < m; j++) {
            const fiv_root_t *r = &res.r[j];
            long i = idx[j];
            if (r->cluster_size == 1) {
                mpfr_set(eng_r[i], r->radius, MPFR_RNDU);
            } else { /* the component's disc, seen from the given value */
                fiv_dist_upper(eng_r[i], z[i], r->z);
                mpfr_add(eng_r[i], eng_r[i], r->radius, MPFR_RNDU);
            }
            eng_iso[i] = r->cluster_size == 1 && mpfr_number_p(r->radius);
        }
        fiv_roots_clear(&res);
    }
    for (long j = 0; j < m; j++) mpc_clear(start[j]);
    free(start);
    free(idx);
    return *rc == FIV_OK;
}

/* ---- rows ---- */

static void row_init(fiv_cert_row_t *r, mpfr_prec_t prec)
{
    mpc_init2(r->z, prec);
    mpfr_inits2(64, r->radius, r->solver_err, r->repr_err, (mpfr_ptr)0);
    mpfr_set_zero(r->repr_err, 1);
    r->exact = -1;
    r->dominant = FIV_DOMINANT_NONE;
    r->left_over = 0;
}

/* A value left over by the matching has no root of its own: nothing of another value's match is its.
 * Against an exact model its digits stay those to its own nearest exact root (the second question is
 * not one of matching); without one they are the first column's, 0. */
static void left_over_row(fiv_cert_row_t *r, int have_exact)
{
    r->left_over = 1;
    r->truth = -1;
    r->digits = 0;
    if (!have_exact) r->exact = -1, r->digits_exact = 0;
    mpfr_set_inf(r->radius, 1);
    r->isolated = 0;
    r->disc_from = FIV_DISC_TRUE_ROOT;
    mpfr_set_nan(r->solver_err);
    mpfr_set_zero(r->repr_err, 1);
    r->dominant = FIV_DOMINANT_NONE;
    r->status = FIV_CERT_WRONG;
}

/* The exact-model columns of a row whose true root is truth.r[k]. */
static void exact_columns(fiv_cert_row_t *r, const fiv_cert_t *c, long k, long max_digits)
{
    if (c->exact.n == 0) {
        r->digits_exact = r->digits;
        if (r->status != FIV_CERT_MISSING) r->dominant = FIV_DOMINANT_SOLVER;
        return;
    }
    const fiv_root_t *w = &c->truth.r[k];
    mpfr_t d, extra;
    mpfr_inits2(64, d, extra, (mpfr_ptr)0);
    if (r->status != FIV_CERT_MISSING) {
        r->exact = nearest(d, r->z, &c->exact);
        const fiv_root_t *u = &c->exact.r[r->exact];
        rel_err_up(d, r->z, u->z, u->radius, u->radius);
        r->digits_exact = digits_of(d, max_digits);
    }
    /* how far the representation moved the root: w to its nearest exact root, both discs allowed for */
    long ku = nearest(d, w->z, &c->exact);
    const fiv_root_t *u = &c->exact.r[ku];
    mpfr_add(extra, w->radius, u->radius, MPFR_RNDU);
    rel_err_up(r->repr_err, w->z, u->z, u->radius, extra);
    if (r->status == FIV_CERT_MISSING) r->exact = ku, r->digits_exact = 0;
    else r->dominant = mpfr_cmp(r->repr_err, r->solver_err) > 0 ? FIV_DOMINANT_REPRESENTATION
                                                                  : FIV_DOMINANT_SOLVER;
    mpfr_clears(d, extra, (mpfr_ptr)0);
}

/* Disc, digits and status of given value i, matched to true root truth[i]. */
static void judge_given(fiv_cert_row_t *r, const fiv_cert_t *c, const long *group, long k, int kept,
                        int have_eng, const mpfr_t eng_r, int eng_iso, long max_digits)
{
    const fiv_root_t *w = &c->truth.r[k];
    mpfr_t R;
    mpfr_init2(R, 64);
    int iso = match_disc(R, r->z, &c->truth, group, k);
    if (have_eng && (eng_iso || (!iso && mpfr_cmp(eng_r, R) < 0))) {
        mpfr_set(r->radius, eng_r, MPFR_RNDU);
        r->disc_from = FIV_DISC_GIVEN_SET;
        r->isolated = eng_iso;
    } else {
        mpfr_set(r->radius, R, MPFR_RNDU);
        r->disc_from = FIV_DISC_TRUE_ROOT;
        r->isolated = iso;
    }
    mpfr_clear(R);
    r->truth = k;
    rel_err_up(r->solver_err, r->z, w->z, w->radius, w->radius);
    r->digits = digits_of(r->solver_err, max_digits);
    r->status = kept ? FIV_CERT_OK : FIV_CERT_WRONG; /* the verdict proper waits for the exact column */
}

/* The verdict, once both digit columns are known. */
static void verdict(fiv_cert_row_t *r, long ok_digits)
{
    if (r->status != FIV_CERT_OK) return; /* a lost claim stays wrong */
    if (r->digits < ok_digits || r->digits_exact < ok_digits) r->status = FIV_CERT_WRONG;
    else if (!r->isolated && !mpfr_zero_p(r->solver_err)) r->status = FIV_CERT_CLUSTER;
}

static void missing_row(fiv_cert_row_t *r, const fiv_cert_t *c, long k)
{
    const fiv_root_t *w = &c->truth.r[k];
    mpc_set_prec(r->z, prec_of(w->z));
    mpc_set(r->z, w->z, MPC_RNDNN);
    mpfr_set(r->radius, w->radius, MPFR_RNDU);
    r->given = -1;
    r->isolated = w->cluster_size == 1 && mpfr_number_p(w->radius);
    r->disc_from = FIV_DISC_TRUE_ROOT;
    r->truth = k;
    r->digits = 0;
    mpfr_set_nan(r->solver_err);
    r->status = FIV_CERT_MISSING;
}

static int solve_truth(fiv_roots_t *out, const fiv_eval_t *ev, long digits, const volatile int *cancel, fiv_err_t *err)
{
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    ro.digits = digits;
    ro.cancel = cancel;
    return fiv_roots_find(out, ev, &ro, err);
}

int _fiv_certify(fiv_cert_t *out, const fiv_eval_t *given, const fiv_eval_t *exact, mpc_t *z, long n,
                const fiv_cert_opts_t *o, fiv_err_t *err)
{
    out->n_rows = 0;
    out->row = NULL;
    out->exact.n = 0;
    out->exact.r = NULL;
    out->ok = out->cluster = out->wrong = out->missing = out->truth_uncertified = 0;
    out->given_set_discs = 0;
    out->given_what = given->what;
    out->have_exact = exact != NULL;
    if (n < 0 || o->max_digits < 1 || o->ok_digits < 1 || o->ok_digits > o->max_digits)
        return fiv_err_set(err, FIV_EINPUT, "certify: bad arguments (ok_digits must lie in 1..max_digits)");
    if (given->degree + given->zero_roots < 1)
        return fiv_err_set(err, FIV_EINPUT, "certify: the polynomial has no roots to compare with");
    /* digits beyond those judged, so the true roots' own error cannot move a count */
    int rc = solve_truth(&out->truth, given, o->max_digits + 5, o->cancel, err);
    if (rc) return rc;
    if (exact && (rc = solve_truth(&out->exact, exact, o->max_digits + 5, o->cancel, err))) {
        fiv_roots_clear(&out->truth);
        return rc;
    }
    for (long k = 0; k < out->truth.n; k++) out->truth_uncertified += out->truth.r[k].status == FIV_ROOT_UNCERTIFIED;

    long m = out->truth.n, sz = n > 0 ? n : 1;
    long *group = malloc(sizeof(long) * (size_t)(m > 0 ? m : 1));
    long *truth = malloc(sizeof(long) * (size_t)sz), *missing = malloc(sizeof(long) * (size_t)(m > 0 ? m : 1));
    char *kept = malloc((size_t)sz), *eng_iso = calloc((size_t)sz, 1);
    mpfr_t *eng_r = malloc(sizeof(mpfr_t) * (size_t)sz);
    if (!group || !truth || !missing || !kept || !eng_iso || !eng_r) {
        free(eng_r), free(group), free(truth), free(missing), free(kept), free(eng_iso);
        fiv_roots_clear(&out->truth);
        if (out->exact.r) fiv_roots_clear(&out->exact);
        return fiv_err_set(err, FIV_ENOMEM, "certify: out of memory for %ld values", n);
    }
    for (long i = 0; i < n; i++) {
        mpfr_init2(eng_r[i], 64);
        mpfr_set_inf(eng_r[i], 1);
    }
    group_roots(group, &out->truth);
    long nmiss = match(truth, kept, missing, group, &out->truth, z, n);
    if (nmiss < 0) rc = fiv_err_set(err, FIV_ENOMEM, "certify: out of memory matching %ld values", n);
    else out->given_set_discs = given_set_discs(eng_r, eng_iso, given, z, n, o->start_prec, err, &rc);

    if (rc == FIV_OK) {
        out->n_rows = n + nmiss;
        out->row = malloc(sizeof(fiv_cert_row_t) * (size_t)(out->n_rows > 0 ? out->n_rows : 1));
        if (!out->row) {
            out->n_rows = 0;
            rc = fiv_err_set(err, FIV_ENOMEM, "certify: out of memory for %ld rows", n + nmiss);
        }
    }
    if (rc == FIV_OK) {
        for (long i = 0; i < n; i++) {
            fiv_cert_row_t *r = &out->row[i];
            row_init(r, prec_of(z[i]));
            mpc_set(r->z, z[i], MPC_RNDNN);
            r->given = i;
            judge_given(r, out, group, truth[i], kept[i], out->given_set_discs, eng_r[i], eng_iso[i],
                        o->max_digits);
            exact_columns(r, out, truth[i], o->max_digits);
            verdict(r, o->ok_digits);
            if (!kept[i]) left_over_row(r, out->exact.n > 0);
        }
        for (long q = 0; q < nmiss; q++) {
            fiv_cert_row_t *r = &out->row[n + q];
            row_init(r, 64);
            missing_row(r, out, missing[q]);
            exact_columns(r, out, missing[q], o->max_digits);
        }
        for (long i = 0; i < out->n_rows; i++) {
            fiv_cert_status_t s = out->row[i].status;
            out->ok += s == FIV_CERT_OK, out->cluster += s == FIV_CERT_CLUSTER;
            out->wrong += s == FIV_CERT_WRONG, out->missing += s == FIV_CERT_MISSING;
        }
    }
    for (long i = 0; i < n; i++) mpfr_clear(eng_r[i]);
    free(eng_r), free(group), free(truth), free(missing), free(kept), free(eng_iso);
    if (rc) {
        fiv_roots_clear(&out->truth);
        if (out->exact.r) fiv_roots_clear(&out->exact);
    }
    return rc;
}

void fiv_cert_clear(fiv_cert_t *c)
{
    for (long i = 0; i < c->n_rows; i++) {
        fiv_cert_row_t *r = &c->row[i];
        mpc_clear(r->z);
        mpfr_clears(r->radius, r->solver_err, r->repr_err, (mpfr_ptr)0);
    }
    free(c->row);
    c->row = NULL;
    c->n_rows = 0;
    fiv_roots_clear(&c->truth);
    if (c->exact.r) fiv_roots_clear(&c->exact);
}
