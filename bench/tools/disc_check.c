/* SPDX-License-Identifier: GPL-3.0-or-later */
/* disc_check POLY CSV: proves, with Arb and no code of fiv's engine, that every disc `fiv roots`
 * printed (rows ok and cluster of CSV) holds roots of the polynomial POLY, and as many as it claims.
 *
 * How: Arb's acb_poly_find_roots (Weierstrass-Durand-Kerner in ball arithmetic), seeded with the
 * printed centres, gives balls each holding a root of p (Arb's documented guarantee). A cluster disc
 * (its cluster_size rows print the same disc) is counted by Pellet's test on p(c + r z) (Rouche):
 * exactly cluster_size roots inside. The balls that meet no counted cluster disc must be pairwise
 * disjoint and as many as the roots left; then each holds exactly one root and together with the
 * counted discs they hold all n. Then, with Arb's rigorous comparisons, a ball B(m, e) lies inside
 * the printed disc D(c, r) when |m - c| + e <= r, outside it when |m - c| - e > r. An ok disc must
 * hold exactly one ball and meet no other (a cluster disc Pellet's test could not count: cluster_size
 * balls); every ball must lie in some disc, except as many as the table has uncertified rows.
 * Anything closer than the balls can tell at the precision cap is "not decided" (the precision is
 * doubled from 128 bits until everything is decided). Exact zero roots are divided out exactly first
 * (a multiple root never isolates in Durand-Kerner).
 * The check is only as exact as POLY: a file stating "# precision: B bits, faithful" (fiv poly's
 * output for a model) has every coefficient widened by one unit in its last place at B bits, and
 * the expansion that wrote it is fiv's own code; the summary line says which. Exit status 0: every
 * disc checked and contained; 1: some disc misses its roots (or claims a wrong count); 2: bad input;
 * 3: no fault found but not everything decided. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <acb_poly.h>

#include "disc_check.h"

/* a run of rows printing one disc: ok rows alone, a cluster's rows together */
typedef struct {
    long first, rows, claimed;
    acb_t c;
    arb_t r;
    double cre, cim, rd; /* for the quick rejection test only */
    int quick; /* the doubles are normal numbers (or zero), so the quick test may be used */
    long held, overlaps; /* balls inside, balls neither inside nor outside */
    int pellet; /* a cluster disc Pellet's test proved to hold exactly claimed roots */
} disc_t;

typedef struct {
    long outside, wrong_count, undecided, contained, lost_roots, unsure_roots, size_faults;
} tally_t;

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int quick_ok(double x) { return x == 0 || (isfinite(x) && fabs(x) > 1e-290 && fabs(x) < 1e290); }

static long make_discs(disc_t **out, const dc_table_t *t, slong prec)
{
    disc_t *d = calloc((size_t)(t->count ? t->count : 1), sizeof *d);
    long nd = 0;
    if (!d) return -1;
    for (long k = 0; k < t->count; k++) {
        const dc_row_t *row = t->rows + k;
        /* rows of one status printing the same disc: a cluster's, or ok rows that (wrongly) share one */
        if (nd > 0 && t->rows[d[nd - 1].first].cluster == row->cluster && !strcmp(t->rows[d[nd - 1].first].text, row->text)) {
            d[nd - 1].rows++;
            if (!row->cluster) d[nd - 1].claimed++;
            continue;
        }
        disc_t *g = d + nd++;
        g->first = k;
        g->rows = 1;
        g->claimed = row->cluster_size;
        acb_init(g->c);
        arb_init(g->r);
        arb_set_fmpq(acb_realref(g->c), row->re, prec);
        arb_set_fmpq(acb_imagref(g->c), row->im, prec);
        arb_set_fmpq(g->r, row->radius, prec);
        g->cre = dc_to_double(row->re);
        g->cim = dc_to_double(row->im);
        g->rd = dc_to_double(row->radius);
        g->quick = quick_ok(g->cre) && quick_ok(g->cim) && quick_ok(g->rd);
    }
    *out = d;
    return nd;
}

static void free_discs(disc_t *d, long nd)
{
    for (long k = 0; k < nd; k++) {
        acb_clear(d[k].c);
        arb_clear(d[k].r);
    }
    free(d);
}

/* 1 inside, -1 outside, 0 not decided: ball (mid m, radius e) against disc g */
static int relation(const acb_t m, const arf_t e, const disc_t *g, slong prec)
{
    acb_t z;
    arb_t dist, lo, hi;
    acb_init(z);
    arb_init(dist);
    arb_init(lo);
    arb_init(hi);
    acb_sub(z, m, g->c, prec);
    acb_abs(dist, z, prec);
    arb_add_arf(hi, dist, e, prec);
    arb_sub_arf(lo, dist, e, prec);
    int rel = arb_le(hi, g->r) ? 1 : arb_gt(lo, g->r) ? -1 : 0;
    acb_clear(z);
    arb_clear(dist);
    arb_clear(lo);
    arb_clear(hi);
    return rel;
}

/* Seeds for Durand-Kerner: the printed centres of the nonzero roots (a cluster's repeated centre
 * spread on a small circle, as the iteration needs distinct points), then points on a wide circle
 * for roots the table does not give. */
static void make_seeds(acb_ptr seeds, long m, const dc_table_t *t, long zero_rows, slong prec)
{
    long s = 0, skipped = 0;
    double big = 1;
    for (long k = 0; k < t->count && s < m; k++) {
        const dc_row_t *row = t->rows + k;
        if (fmpq_is_zero(row->re) && fmpq_is_zero(row->im) && skipped < zero_rows) { skipped++; continue; }
        arb_set_fmpq(acb_realref(seeds + s), row->re, prec);
        arb_set_fmpq(acb_imagref(seeds + s), row->im, prec);
        double mod = hypot(dc_to_double(row->re), dc_to_double(row->im));
        if (isfinite(mod) && mod > big) big = mod;
        long j = 0; /* position of this row among the rows before it printing the same centre */
        while (j < k && j < 64 && fmpq_equal(t->rows[k - 1 - j].re, row->re) && fmpq_equal(t->rows[k - 1 - j].im, row->im)) j++;
        if (j > 0) {
            double rad = fmax(dc_to_double(row->radius), 1e-12 * fmax(mod, 1e-300));
            if (!(rad > 0) || !isfinite(rad)) rad = 1e-12;
            acb_t off;
            acb_init(off);
            acb_set_d_d(off, 0.5 * rad * cos(2.3999632 * (double)j), 0.5 * rad * sin(2.3999632 * (double)j));
            acb_add(seeds + s, seeds + s, off, prec);
            acb_clear(off);
        }
        acb_get_mid(seeds + s, seeds + s);
        s++;
    }
    for (long j = 0; s < m; j++, s++) {
        double a = 6.283185307179586 * ((double)j + 0.37) / (double)(m - s + j);
        acb_set_d_d(seeds + s, 1.5 * big * cos(a), 1.5 * big * sin(a));
    }
}

/* p / s^low at prec, each coefficient widened to its stated faithfulness */
static void make_poly(acb_poly_t q, const dc_poly_t *p, long low, slong prec)
{
    long m = p->degree - low;
    acb_poly_fit_length(q, m + 1);
    for (long j = 0; j <= m; j++) {
        acb_ptr c = q->coeffs + j;
        arb_set_fmpq(acb_realref(c), p->re + j + low, prec);
        arb_set_fmpq(acb_imagref(c), p->im + j + low, prec);
        if (p->faithful_bits) {
            mag_t u;
            mag_init(u);
            for (int part = 0; part < 2; part++) {
                arb_ptr x = part ? acb_imagref(c) : acb_realref(c);
                arb_get_mag(u, x);
                mag_mul_2exp_si(u, u, 1 - p->faithful_bits);
                arb_add_error_mag(x, u);
            }
            mag_clear(u);
        }
    }
    _acb_poly_set_length(q, m + 1);
    _acb_poly_normalise(q);
}

typedef struct {
    long m, low;          /* nonzero roots (balls), exact zero roots */
    acb_ptr mid;          /* m + 1 midpoints (the last: the exact zero root, when low > 0) */
    arf_struct *rad;      /* their radii as discs */
    double *re, *im, *rd; /* doubles of the same, for the quick test */
    long *in;             /* a disc holding the ball, -1 none */
    char *unsure;         /* the ball meets some disc it is not inside of */
    char *excluded;       /* the ball meets a disc Pellet's test counted: its roots are counted there */
} balls_t;

static int quick_outside(const balls_t *b, long i, const disc_t *g)
{
    if (!g->quick || !quick_ok(b->re[i]) || !quick_ok(b->im[i]) || !quick_ok(b->rd[i])) return 0;
    double slack = 2 * (g->rd + b->rd[i]);
    double dx = fabs(b->re[i] - g->cre) - (fabs(b->re[i]) + fabs(g->cre)) * 0x1p-50;
    double dy = fabs(b->im[i] - g->cim) - (fabs(b->im[i]) + fabs(g->cim)) * 0x1p-50;
    return dx > slack || dy > slack;
}

/* 1 when balls i and j are proven disjoint */
static int balls_apart(const balls_t *b, long i, long j, slong prec)
{
    if (quick_ok(b->re[i]) && quick_ok(b->im[i]) && quick_ok(b->rd[i]) && quick_ok(b->re[j]) && quick_ok(b->im[j]) && quick_ok(b->rd[j])) {
        double slack = 2 * (b->rd[i] + b->rd[j]);
        if (fabs(b->re[i] - b->re[j]) - (fabs(b->re[i]) + fabs(b->re[j])) * 0x1p-50 > slack) return 1;
        if (fabs(b->im[i] - b->im[j]) - (fabs(b->im[i]) + fabs(b->im[j])) * 0x1p-50 > slack) return 1;
    }
    acb_t z;
    arb_t dist, e;
    acb_init(z);
    arb_init(dist);
    arb_init(e);
    acb_sub(z, b->mid + i, b->mid + j, prec);
    acb_abs(dist, z, prec);
    arb_set_arf(e, b->rad + i);
    arb_add_arf(e, e, b->rad + j, prec);
    int apart = arb_gt(dist, e);
    acb_clear(z);
    arb_clear(dist);
    arb_clear(e);
    return apart;
}

/* Every ball not counted by Pellet's test, against every other disc. Returns 1 when the balls
 * account for every root (pairwise disjoint, as many as the roots Pellet's test did not count), so
 * that each holds exactly one; *decided then says whether every disc was decided. */
static int match(balls_t *b, disc_t *d, long nd, long n, slong prec, int *decided)
{
    long nb = b->m + (b->low > 0), free_roots = 0, pellet_roots = 0;
    *decided = 1;
    for (long k = 0; k < nd; k++) {
        d[k].held = d[k].overlaps = 0;
        if (d[k].pellet) pellet_roots += d[k].claimed;
    }
    for (long i = 0; i < nb; i++) {
        long weight = i < b->m ? 1 : b->low;
        b->in[i] = -1;
        b->unsure[i] = b->excluded[i] = 0;
        for (long k = 0; k < nd && !b->excluded[i]; k++)
            b->excluded[i] = d[k].pellet && !quick_outside(b, i, d + k) && relation(b->mid + i, b->rad + i, d + k, prec) >= 0;
        if (b->excluded[i]) continue;
        free_roots += weight;
        for (long k = 0; k < nd; k++) {
            if (d[k].pellet || quick_outside(b, i, d + k)) continue;
            int rel = relation(b->mid + i, b->rad + i, d + k, prec);
            if (rel > 0) { d[k].held += weight; b->in[i] = k; }
            if (rel == 0) { d[k].overlaps++; b->unsure[i] = 1; }
        }
        if (b->in[i] < 0 && b->unsure[i]) *decided = 0;
    }
    int accounted = free_roots + pellet_roots == n;
    for (long i = 0; i < nb && accounted; i++)
        for (long j = i + 1; j < nb && accounted; j++)
            if (!b->excluded[i] && !b->excluded[j] && !balls_apart(b, i, j, prec)) accounted = 0;
    for (long k = 0; k < nd; k++)
        if (!d[k].pellet && d[k].overlaps && d[k].held <= d[k].claimed) *decided = 0;
    if (!accounted) *decided = 0;
    return accounted;
}

/* Pellet's test (Rouche's theorem on the unit circle): when the coefficients b_j of p(c + r z)
 * satisfy |b_k| > sum_{j != k} |b_j|, the open disc D(c, r) holds exactly k roots of p. */
static int pellet(const acb_poly_t p, const disc_t *g, slong prec)
{
    if (arb_is_zero(g->r) || g->claimed < 2 || g->claimed >= p->length) return 0;
    acb_poly_t s;
    arb_t a, sum, bk, pw;
    acb_poly_init(s);
    arb_init(a);
    arb_init(sum);
    arb_init(bk);
    arb_init(pw);
    acb_poly_taylor_shift(s, p, g->c, prec);
    arb_one(pw);
    for (slong j = 0; j < s->length; j++) {
        acb_abs(a, s->coeffs + j, prec);
        arb_mul(a, a, pw, prec);
        if (j == g->claimed) arb_set(bk, a);
        else arb_add(sum, sum, a, prec);
        arb_mul(pw, pw, g->r, prec);
    }
    int holds = s->length > g->claimed && arb_gt(bk, sum);
    acb_poly_clear(s);
    arb_clear(a);
    arb_clear(sum);
    arb_clear(bk);
    arb_clear(pw);
    return holds;
}

/* Pellet's test on each cluster disc not yet counted; two counted discs that may meet are dropped. */
static void count_clusters(disc_t *d, long nd, const acb_poly_t p, slong prec)
{
    for (long k = 0; k < nd; k++)
        if (!d[k].pellet && d[k].claimed >= 2 && d[k].rows == d[k].claimed) d[k].pellet = pellet(p, d + k, prec);
    for (long k = 0; k < nd; k++)
        for (long l = k + 1; l < nd && d[k].pellet; l++) {
            if (!d[l].pellet) continue;
            acb_t z;
            arb_t dist, rr;
            acb_init(z);
            arb_init(dist);
            arb_init(rr);
            acb_sub(z, d[k].c, d[l].c, prec);
            acb_abs(dist, z, prec);
            arb_add(rr, d[k].r, d[l].r, prec);
            if (!arb_gt(dist, rr)) d[k].pellet = d[l].pellet = 0;
            acb_clear(z);
            arb_clear(dist);
            arb_clear(rr);
        }
}

static void set_balls(balls_t *b, acb_srcptr roots, slong prec)
{
    long nb = b->m + (b->low > 0);
    for (long i = 0; i < nb; i++) {
        if (i < b->m) {
            acb_get_mid(b->mid + i, roots + i);
            acb_get_rad_ubound_arf(b->rad + i, roots + i, prec);
        } else {
            acb_zero(b->mid + i);
            arf_zero(b->rad + i);
        }
        b->re[i] = arf_get_d(arb_midref(acb_realref(b->mid + i)), ARF_RND_NEAR);
        b->im[i] = arf_get_d(arb_midref(acb_imagref(b->mid + i)), ARF_RND_NEAR);
        b->rd[i] = arf_get_d(b->rad + i, ARF_RND_UP);
    }
}

static int balls_init(balls_t *b, long m, long low)
{
    long nb = m + 1;
    b->m = m;
    b->low = low;
    b->mid = _acb_vec_init(nb);
    b->rad = malloc((size_t)nb * sizeof *b->rad);
    b->re = malloc((size_t)nb * sizeof(double));
    b->im = malloc((size_t)nb * sizeof(double));
    b->rd = malloc((size_t)nb * sizeof(double));
    b->in = malloc((size_t)nb * sizeof(long));
    b->unsure = malloc((size_t)nb);
    b->excluded = malloc((size_t)nb);
    if (!b->rad || !b->re || !b->im || !b->rd || !b->in || !b->unsure || !b->excluded) return 0;
    for (long i = 0; i < nb; i++) arf_init(b->rad + i);
    return 1;
}

static void balls_clear(balls_t *b)
{
    if (b->rad)
        for (long i = 0; i <= b->m; i++) arf_clear(b->rad + i);
    _acb_vec_clear(b->mid, b->m + 1);
    free(b->rad);
    free(b->re);
    free(b->im);
    free(b->rd);
    free(b->in);
    free(b->unsure);
    free(b->excluded);
}

#define SHOW 20 /* fault lines shown of each kind */

static double nearest(const balls_t *b, const disc_t *g)
{
    double best = INFINITY;
    for (long i = 0; i < b->m + (b->low > 0); i++) best = fmin(best, hypot(b->re[i] - g->cre, b->im[i] - g->cim));
    return best;
}

/* 1 when the printed discs g and h are proven to meet (|c_g - c_h| < r_g + r_h) */
static int discs_meet(const disc_t *g, const disc_t *h, slong prec)
{
    if (g->quick && h->quick) {
        double slack = 2 * (g->rd + h->rd);
        if (fabs(g->cre - h->cre) - (fabs(g->cre) + fabs(h->cre)) * 0x1p-50 > slack) return 0;
        if (fabs(g->cim - h->cim) - (fabs(g->cim) + fabs(h->cim)) * 0x1p-50 > slack) return 0;
    }
    acb_t z;
    arb_t dist, rr;
    acb_init(z);
    arb_init(dist);
    arb_init(rr);
    acb_sub(z, g->c, h->c, prec);
    acb_abs(dist, z, prec);
    arb_add(rr, g->r, h->r, prec);
    int meet = arb_lt(dist, rr);
    acb_clear(z);
    arb_clear(dist);
    arb_clear(rr);
    return meet;
}

/* What the table says of itself, whatever the roots are: a cluster's rows as many as its
 * cluster_size, an ok row's disc printed by no other row, and every disc clear of every other (a
 * row that claims how many roots its disc holds must print a disc clear of the others). */
static void report_sizes(tally_t *ty, const disc_t *d, long nd, const dc_table_t *t, const char *csv, slong prec)
{
    for (long k = 0; k < nd; k++) {
        const dc_row_t *row = t->rows + d[k].first;
        if (row->cluster && d[k].rows != d[k].claimed && ty->size_faults++ < SHOW)
            printf("fault: %s:%ld: cluster_size %ld, but %ld rows print this disc (%s)\n", csv, row->line, d[k].claimed, d[k].rows, row->text);
        if (!row->cluster && d[k].rows > 1 && ty->size_faults++ < SHOW)
            printf("fault: %s:%ld: %ld ok rows print the same disc (%s), each claiming it holds exactly one root\n", csv, row->line, d[k].rows, row->text);
        for (long l = k + 1; l < nd; l++)
            if (discs_meet(d + k, d + l, prec) && ty->size_faults++ < SHOW)
                printf("fault: %s:%ld and %ld: the discs %s and %s meet\n", csv, row->line, t->rows[d[l].first].line, row->text, t->rows[d[l].first].text);
    }
}

static void report_discs(tally_t *ty, const balls_t *b, const disc_t *d, long nd, const dc_table_t *t, const char *csv)
{
    for (long k = 0; k < nd; k++) {
        const disc_t *g = d + k;
        const dc_row_t *row = t->rows + g->first;
        if (g->pellet && !row->cluster) { /* ok rows sharing a disc that holds as many roots */
            if (ty->wrong_count++ < SHOW)
                printf("fault: %s:%ld: the disc %s holds %ld roots of p (Pellet's test), printed as %ld ok rows each claiming exactly one\n", csv, row->line, row->text, g->claimed, g->rows);
        } else if (g->pellet) ty->contained++; /* Pellet's test counted its roots */
        else if (g->held > g->claimed) {
            if (ty->wrong_count++ < SHOW)
                printf("fault: %s:%ld: the disc %s holds %ld roots of p, claims %ld\n", csv, row->line, row->text, g->held, g->claimed);
        } else if (g->overlaps) ty->undecided++;
        else if (g->held == 0) {
            if (ty->outside++ < SHOW)
                printf("OUTSIDE: %s:%ld: the disc %s holds no root of p (the nearest root is %.3e away)\n", csv, row->line, row->text, nearest(b, g));
        } else if (g->held != g->claimed) {
            if (ty->wrong_count++ < SHOW)
                printf("fault: %s:%ld: the disc %s holds %ld roots of p, claims %ld\n", csv, row->line, row->text, g->held, g->claimed);
        } else ty->contained++;
    }
    for (long i = 0; i < b->m + (b->low > 0); i++) {
        long weight = i < b->m ? 1 : b->low;
        if (b->in[i] >= 0 || b->excluded[i]) continue;
        if (b->unsure[i]) { ty->unsure_roots += weight; continue; }
        if (ty->lost_roots < SHOW && t->uncertified == 0)
            printf("fault: the root of p at %.17g%+.17gi (radius %.1e) lies in no printed disc\n", b->re[i], b->im[i], b->rd[i]);
        ty->lost_roots += weight;
    }
}

static int usage(void)
{
    fprintf(stderr, "usage: disc_check [--min-prec BITS] [--max-prec BITS] [--maxiter N] POLY CSV\n"
                    "  POLY: MPSolve .pol or fiv's coef format; CSV: the output of fiv roots on it\n");
    return 2;
}

/* Raises the precision until every disc is decided, or the cap; returns whether the balls accounted
 * for every root at the last precision (*decided: and every disc was decided). */
static int solve_and_match(balls_t *b, disc_t *d, long nd, const dc_poly_t *p, const dc_table_t *t,
                           slong min_prec, slong max_prec, slong maxiter, slong *prec_out, long *isolated_out, int *decided)
{
    long m = b->m;
    acb_ptr roots = _acb_vec_init(m + 1), seeds = _acb_vec_init(m + 1);
    acb_poly_t q, full;
    acb_poly_init(q);
    acb_poly_init(full);
    int accounted = 0;
    for (slong prec = min_prec; prec <= max_prec; prec *= 2) {
        *prec_out = prec;
        if (m > 0) {
            make_poly(q, p, b->low, prec);
            /* Each level starts again from the printed centres (a level whose arithmetic was too
             * short can throw its points far off): Durand-Kerner converges quadratically from them,
             * so log2(prec / 32) sweeps and a few more. The balls are rigorous however many. */
            slong sweeps = maxiter + (slong)ceil(log2((double)prec / 32));
            make_seeds(seeds, m, t, b->low > 0 ? b->low : 0, prec);
            *isolated_out = acb_poly_find_roots(roots, q, seeds, sweeps, prec);
        }
        set_balls(b, roots, prec);
        for (long k = 0; k < nd; k++) { /* the printed decimals as balls at this precision */
            const dc_row_t *row = t->rows + d[k].first;
            arb_set_fmpq(acb_realref(d[k].c), row->re, prec);
            arb_set_fmpq(acb_imagref(d[k].c), row->im, prec);
            arb_set_fmpq(d[k].r, row->radius, prec);
            d[k].pellet = 0;
        }
        make_poly(full, p, 0, prec);
        count_clusters(d, nd, full, prec);
        accounted = match(b, d, nd, p->degree, prec, decided);
        if (*decided) break;
    }
    acb_poly_clear(q);
    acb_poly_clear(full);
    _acb_vec_clear(roots, m + 1);
    _acb_vec_clear(seeds, m + 1);
    return accounted;
}

int main(int argc, char **argv)
{
    slong max_prec = 8192, maxiter = 4, min_prec = 128;
    int a = 1;
    for (; a + 1 < argc && !strncmp(argv[a], "--", 2); a += 2) {
        if (!strcmp(argv[a], "--max-prec")) max_prec = atol(argv[a + 1]);
        else if (!strcmp(argv[a], "--maxiter")) maxiter = atol(argv[a + 1]);
        else if (!strcmp(argv[a], "--min-prec")) min_prec = atol(argv[a + 1]);
        else return usage();
    }
    if (argc - a != 2 || min_prec < 64 || max_prec < min_prec || maxiter < 1) return usage();
    const char *polyfile = argv[a], *csv = argv[a + 1];
    char msg[512];
    dc_poly_t p = {0};
    dc_table_t t = {0};
    if (dc_read_poly(&p, polyfile, msg) || dc_read_table(&t, csv, msg)) {
        fprintf(stderr, "%s\n", msg);
        dc_table_clear(&t);
        dc_poly_clear(&p);
        flint_cleanup();
        return 2;
    }
    long n = p.degree, low = 0;
    while (fmpq_is_zero(p.re + low) && fmpq_is_zero(p.im + low)) low++;
    double t0 = seconds();
    disc_t *d;
    long nd = make_discs(&d, &t, 128);
    balls_t b = {0};
    if (nd < 0 || !balls_init(&b, n - low, low)) { fprintf(stderr, "disc_check: out of memory\n"); return 2; }
    slong prec = 0;
    long isolated = 0;
    int decided = 0;
    int accounted = solve_and_match(&b, d, nd, &p, &t, min_prec, max_prec, maxiter, &prec, &isolated, &decided);
    tally_t ty = {0};
    report_sizes(&ty, d, nd, &t, csv, prec);
    if (accounted) report_discs(&ty, &b, d, nd, &t, csv);
    else ty.undecided = nd;
    long fault_rows = t.count + t.uncertified != n;
    if (fault_rows) printf("fault: %s: %ld rows (%ld certified, %ld uncertified) for a polynomial of degree %ld\n", csv, t.count + t.uncertified, t.count, t.uncertified, n);
    int lost_fault = ty.lost_roots > t.uncertified;
    if (lost_fault && t.uncertified) printf("fault: %ld roots of p lie in no printed disc, only %ld rows are uncertified\n", ty.lost_roots, t.uncertified);
    long faults = ty.outside + ty.wrong_count + ty.size_faults + fault_rows + lost_fault;
    printf("disc_check: %s, degree %ld (%ld exact zero roots divided out), coefficients %s", polyfile, n, low,
           p.faithful_bits ? "faithful to " : "exact as written");
    if (p.faithful_bits) printf("%ld bits as the file states, each widened by one unit in its last place (the expansion is the writer's own code, for a model fiv's)", p.faithful_bits);
    printf("\ndisc_check: %s: %ld rows (%ld ok/cluster in %ld discs, %ld uncertified); Arb %s acb_poly_find_roots at %ld bits: %ld of %ld roots isolated by Arb, %s; %.2f s\n",
           csv, t.count + t.uncertified, t.count, nd, t.uncertified, arb_version, (long)prec, isolated, b.m,
           accounted ? "every root in one ball or a counted cluster disc" : "the balls do not account for every root", seconds() - t0);
    printf("disc_check: checked %ld discs: contained %ld, outside %ld, wrong count %ld, not decided %ld; roots in no disc %ld (uncertified rows %ld), roots not decided %ld; the table against itself: %ld faults: %s\n",
           nd, ty.contained, ty.outside, ty.wrong_count, ty.undecided, ty.lost_roots, t.uncertified, ty.unsure_roots, ty.size_faults,
           faults ? "FAULT" : decided && !ty.undecided ? "every disc holds its roots" : "NOT DECIDED");
    balls_clear(&b);
    free_discs(d, nd);
    dc_table_clear(&t);
    dc_poly_clear(&p);
    flint_cleanup();
    if (fflush(stdout) || ferror(stdout)) return 2;
    return faults ? 1 : decided && !ty.undecided ? 0 : 3;
}
