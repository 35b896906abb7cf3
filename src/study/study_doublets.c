/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: Table 1's disc rows as doublets. A disc mode with n nodal diameters is a sine/cosine pair;
 * with the contact on one of its nodal lines the cosine shape moves the contact point normally
 * (g_u = A) and the sine shape tangentially (g_v = B), so the pair's sum is a11 = A^2, a22 = B^2,
 * a12 = 0: the row a12 = 0 with a11, a22 > 0 that Table 1 prints, which no single mode shape gives
 * (a11 a22 = a12^2 for one shape, eq. 17's premise). Each such row is split into its two rank-one
 * halves: the normal one (a11, 0, 0) keeps the row's number, the tangential one (0, 0, a22) is
 * numbered 100 + n (disc 105 is disc 5's tangential half). At the row's own frequency the halves give
 * the same S11, S12, S22 as the row, so every characteristic function is unchanged; a real disc
 * splits its doublets, so the halves are also put at f (1 -+ delta). The study's key conclusions are
 * rerun on those tables. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/reduce.h"
#include "fiv/verdict.h"
#include "study_parts.h"

#define SPLIT_TEXT_MAX 8192

/* A disc row that is a merged doublet: a12 = 0, a11 > 0 and a22 > 0 as printed. */
static int is_doublet(const fiv_mode_t *md)
{
    return md->sub == FIV_DISC && md->a12.d == 0 && md->a11.d > 0 && md->a22.d > 0;
}

/* The table with every doublet row split, its halves at f (1 - delta) (normal) and f (1 + delta)
 * (tangential), as modal CSV text (the table's own decimals where a value is kept). */
static int split_csv(char *buf, size_t size, const fiv_table_t *t, double delta, long *split)
{
    size_t n = (size_t)snprintf(buf, size, "subsystem,mode,freq_hz,a11,a12,a22\n");
    *split = 0;
    for (size_t j = 0; j < t->n && n < size; j++) {
        const fiv_mode_t *md = &t->modes[j];
        const char *sub = md->sub == FIV_PIN ? "pin" : "disc";
        if (!is_doublet(md)) {
            n += (size_t)snprintf(buf + n, size - n, "%s,%d,%s,%s,%s,%s\n", sub, md->number, md->f_hz.text, md->a11.text,
                                  md->a12.text, md->a22.text);
            continue;
        }
        (*split)++;
        if (delta == 0)
            n += (size_t)snprintf(buf + n, size - n, "disc,%d,%s,%s,0,0\ndisc,%d,%s,0,0,%s\n", md->number, md->f_hz.text,
                                  md->a11.text, 100 + md->number, md->f_hz.text, md->a22.text);
        else
            n += (size_t)snprintf(buf + n, size - n, "disc,%d,%.12g,%s,0,0\ndisc,%d,%.12g,0,0,%s\n", md->number,
                                  md->f_hz.d * (1 - delta), md->a11.text, 100 + md->number, md->f_hz.d * (1 + delta),
                                  md->a22.text);
    }
    return n < size ? FIV_OK : FIV_ENOMEM;
}

typedef struct {
    const char *name;   /* "as printed", "split at f", "split at f (1 -+ 1e-3)" */
    const char *file;   /* its CSV in the folder */
    double delta;       /* -1: the table as printed */
    fiv_table_t table;
    int ok;
} variant_t;

/* One contact case of the study's conclusions. */
typedef struct {
    const char *what;
    fiv_func_t f;
    double sign;        /* of mu: +1 clockwise */
    const char *kn, *eps;
    double mu_scale;    /* |mu| = mu_scale times the study's */
    const char *zeta;   /* NULL: the study's damping */
} contact_case_t;

typedef struct {
    long n, unstable;
    double gmax, fmax;
    fiv_rootset_t rs;
    int ok;
} solved_t;

/* Solves a case on the variant's table (s->table swapped for the solve: nothing cached is used). */
static void solve_on(solved_t *out, study_t *s, const variant_t *v, const contact_case_t *c)
{
    memset(out, 0, sizeof *out);
    fiv_table_t saved = s->table;
    char zeta[FIV_NUM_TEXT_MAX];
    snprintf(zeta, sizeof zeta, "%s", s->zeta);
    s->table = v->table;
    if (c->zeta) snprintf(s->zeta, sizeof s->zeta, "%s", c->zeta);
    fiv_model_t m;
    fiv_err_t err;
    if (!study_model(&m, s, NULL, INFINITY, c->sign * c->mu_scale * s->mu, c->kn, c->eps, &err)) {
        m.reduced_poles = 1; /* the exact pole factors of rank-one modes left out: the same roots count for all */
        if ((out->n = study_roots(&out->rs, &m, c->f, NULL)) >= 0) {
            out->ok = 1;
            out->unstable = study_unstable(&out->rs, NULL, &out->gmax, &out->fmax);
        }
        fiv_model_clear(&m);
    }
    s->table = saved;
    snprintf(s->zeta, sizeof s->zeta, "%s", zeta);
}

/* Each root of a matched to its nearest root of b (in the s-plane): the largest change of growth (1/s)
 * and of frequency (Hz) over the pairs, and in *beyond the roots of a whose partner lies outside the two
 * discs (0 when b holds every root of a). */
static void moves(const fiv_rootset_t *a, const fiv_rootset_t *b, double *dgrowth, double *dfreq, long *beyond)
{
    *dgrowth = *dfreq = 0;
    *beyond = 0;
    for (long i = 0; i < a->n; i++) {
        double best = INFINITY;
        long at = -1;
        for (long k = 0; k < b->n; k++)
            if (cabs(a->z[i] - b->z[k]) < best) best = cabs(a->z[i] - b->z[k]), at = k;
        if (at < 0) continue;
        *beyond += best > a->radius[i] + b->radius[at];
        *dgrowth = fmax(*dgrowth, fabs(creal(a->z[i] - b->z[at])));
        *dfreq = fmax(*dfreq, fabs(cimag(a->z[i] - b->z[at])) / FIV_TWO_PI);
    }
}

/* Single-mode E1 with kn, kt and epsN0 for every doublet row: the row alone, and each half alone. */
static void single_orders(study_t *s, const variant_t *exact, long *row3, long *half3, long *rows)
{
    *row3 = *half3 = *rows = 0;
    for (size_t j = 0; j < s->table.n; j++) {
        if (!is_doublet(&s->table.modes[j])) continue;
        (*rows)++;
        char names[3][sizeof s->table.modes[j].name];
        snprintf(names[0], sizeof names[0], "%s", s->table.modes[j].name);
        snprintf(names[1], sizeof names[1], "disc%d", s->table.modes[j].number);
        snprintf(names[2], sizeof names[2], "disc%d", 100 + s->table.modes[j].number);
        long deg[3] = {-1, -1, -1};
        for (int q = 0; q < 3; q++) {
            fiv_table_t saved = s->table;
            if (q) s->table = exact->table;
            fiv_model_t m;
            fiv_err_t err;
            fiv_rootset_t rs;
            if (!study_model(&m, s, names[q], INFINITY, s->mu, s->kn, s->eps, &err)) {
                m.reduced_poles = 1;
                if ((deg[q] = study_roots(&rs, &m, FIV_FUNC_E1, NULL)) >= 0) fiv_rootset_clear(&rs);
                fiv_model_clear(&m);
            }
            s->table = saved;
        }
        *row3 += deg[0] == 3;
        *half3 += deg[1] == 3 && deg[2] == 3;
    }
}

static void write_table(study_t *s, const char *name, const char *csv)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return;
    if (fputs(csv, f) == EOF) cli_outdir_fail(s->out, name, errno);
    fclose(f);
}

/* The automatic selection of eq. 15 on a table: the halves named after their row. */
static void selection(char *buf, size_t size, study_t *s, const fiv_table_t *t, double f_hz, double mu)
{
    fiv_table_t saved = s->table;
    s->table = *t;
    fiv_model_t g;
    fiv_err_t err;
    snprintf(buf, size, "failed");
    if (!study_model(&g, s, NULL, INFINITY, mu, "inf", "0", &err)) {
        fiv_reduce_opts_t o;
        fiv_reduce_opts_default(&o);
        fiv_selection_t sel;
        if (!fiv_reduce_select(&sel, &g, f_hz, &o, &err)) {
            fiv_selection_names(buf, size, &sel, &g, FIV_ORDER_PAPER);
            fiv_selection_clear(&sel);
        }
        fiv_model_clear(&g);
    }
    s->table = saved;
}

static void chart(study_t *s, const solved_t *printed, const solved_t *split, const char *what, double delta)
{
    fiv_cloud_t a = {.points = 1, .n = printed->rs.n, .z = printed->rs.z, .radius = printed->rs.radius,
                     .status = printed->rs.status};
    fiv_cloud_t b = {.points = 1, .n = split->rs.n, .z = split->rs.z, .radius = split->rs.radius,
                     .status = split->rs.status};
    study_discs_t ga = {0}, gb = {0};
    if (!study_discs_add(&ga, &a, 0, INFINITY) && !study_discs_add(&gb, &b, 0, INFINITY)) {
        char title[200], caption[600], name[64];
        snprintf(title, sizeof title, "Section 7, eq. 17: Table 1's doublet rows split into rank-one halves, %s", what);
        snprintf(caption, sizeof caption, "%s: the certified roots of the table as printed (circles) and of the table "
                 "with each doublet row split into its normal and tangential halves at f (1 -+ %g) (dots); p_E1 without "
                 "the exact pole factors of rank-one modes; black triangles: proven unstable", title, delta);
        snprintf(name, sizeof name, "doublets_split_roots");
        study_discs_chart(s, name, &ga, &gb, 0, s->table.modes[s->table.n - 1].f_hz.d * 1.1, title, caption,
                          "as printed", "doublets split", 16);
    }
    study_discs_free(&ga), study_discs_free(&gb);
}

/* The anticlockwise instability near 3 kHz as the parameters vary (the joint cloud of mu and pin 3's
 * frequency, p_D rigid, constant friction): unstable grid points in 2.5-4 kHz on a table. */
static long cloud_3khz(study_t *s, const variant_t *v, double *gmax)
{
    *gmax = NAN;
    if (!study_has_modes(s, "pin3")) return -1;
    fiv_grid_t g;
    study_grid(&g, s, -s->mu, "pin3", 1);
    fiv_cloud_band_t b;
    if (v->delta < 0) { /* the table as printed: the study's own cloud */
        const fiv_cloud_t *c = study_global_cloud(s, FIV_FUNC_D, -s->mu, "inf", "0", &g);
        if (!c) return -1;
        fiv_cloud_band(&b, c, 2500, 4000);
    } else {
        fiv_table_t saved = s->table;
        s->table = v->table;
        fiv_model_t m;
        fiv_err_t err;
        fiv_cloud_t c;
        int rc = study_model(&m, s, NULL, INFINITY, -s->mu, "inf", "0", &err);
        s->table = saved;
        if (rc) return -1;
        rc = fiv_cloud_run(&c, &m, FIV_FUNC_D, &g, STUDY_CLOUD_DIGITS, &err);
        fiv_model_clear(&m);
        if (rc) return -1;
        fiv_cloud_band(&b, &c, 2500, 4000);
        fiv_cloud_clear(&c);
    }
    *gmax = b.max_growth;
    return b.points_unstable;
}

void study_part_doublets(study_t *s)
{
    study_progress("Table 1's disc rows as doublets");
    fprintf(s->report, "\n<a id=\"doublets\"></a>\n\n## Table 1's disc rows as doublets (eq. 17's premise)\n\nEq. 17 drops its second term because "
                       "a11 a22 = a12^2, \"(for proportionally damped systems with realvalued modal coefficients)\". ");
    long n_rows = 0;
    for (size_t j = 0; j < s->table.n; j++) n_rows += is_doublet(&s->table.modes[j]);
    if (!n_rows) {
        fprintf(s->report, "No row of this table has a12 = 0 with a11, a22 > 0: nothing to split.\n");
        return;
    }
    fprintf(s->report, "%ld disc rows of the table have a12 = 0 with a11 > 0 and a22 > 0, so a11 a22 > a12^2: they are "
                       "not one mode shape. A disc mode with nodal diameters is a sine/cosine doublet; with the contact "
                       "on a nodal line one shape moves the contact normally (a11), the other tangentially (a22), and "
                       "their sum is such a row. Each is split here into its two rank-one halves, the normal one (a11, 0, "
                       "0) under the row's number, the tangential one (0, 0, a22) numbered 100 + n. At the row's own "
                       "frequency the halves sum to the row, so the characteristic functions are unchanged; a real "
                       "disc's doublets are split a little, so the halves are also put at f (1 - delta) and f (1 + "
                       "delta). Every p_E1 and p_D below leaves out the exact pole factors of rank-one modes "
                       "(`--reduced-poles`), so the tables give polynomials of one degree.\n", n_rows);
    variant_t v[4] = {{"as printed", NULL, -1, {0}, 0},
                      {"split at f", "doublets_split_exact.csv", 0, {0}, 0},
                      {"split at f (1 -+ 0.001)", "doublets_split_1e-3.csv", 1e-3, {0}, 0},
                      {"split at f (1 -+ 0.01)", "doublets_split_1e-2.csv", 1e-2, {0}, 0}};
    v[0].table = s->table, v[0].ok = 1;
    char *csv = malloc(SPLIT_TEXT_MAX + (size_t)s->table.n * 256);
    for (int k = 1; k < 4 && csv; k++) {
        long split;
        fiv_err_t err;
        if (split_csv(csv, SPLIT_TEXT_MAX + (size_t)s->table.n * 256, &s->table, v[k].delta, &split)) continue;
        write_table(s, v[k].file, csv);
        v[k].ok = !fiv_table_parse(&v[k].table, csv, strlen(csv), v[k].file, &err);
    }
    free(csv);
    const contact_case_t cases[] = {
        {"p_D, rigid, constant friction, clockwise", FIV_FUNC_D, 1, "inf", "0", 1, NULL},
        {"p_D, rigid, constant friction, anticlockwise", FIV_FUNC_D, -1, "inf", "0", 1, NULL},
        {"p_D, rigid, constant friction, anticlockwise, mu 1.2 times the nominal", FIV_FUNC_D, -1, "inf", "0", 1.2, NULL},
        {"p_E1, rigid, epsN0, clockwise", FIV_FUNC_E1, 1, "inf", s->eps, 1, NULL},
        {"p_E1, rigid, epsN0, anticlockwise", FIV_FUNC_E1, -1, "inf", s->eps, 1, NULL},
        {"p_E1, rigid, epsN0, anticlockwise, zeta = 0", FIV_FUNC_E1, -1, "inf", s->eps, 1, "0"},
        {"p_E1, kn = kt, epsN0, clockwise", FIV_FUNC_E1, 1, s->kn, s->eps, 1, NULL},
        {"p_E1, kn = kt, epsN0, anticlockwise", FIV_FUNC_E1, -1, s->kn, s->eps, 1, NULL}};
    enum { NC = sizeof cases / sizeof *cases };
    fprintf(s->report, "\nNominal global models (epsN0 = %s N s/m, kn = kt = %s N/m where finite): proven-unstable roots "
                       "(positive frequency), the least damped root, and how far the roots move from the table as "
                       "printed (each printed root against its nearest split one: the largest change of growth and of "
                       "frequency, and how many pairs lie outside each other's discs; the split tables' extra roots of "
                       "p_D are the tangential halves' poles, which D does not see):\n\n| model | table | roots | "
                       "unstable | least damped | largest growth change (1/s) | largest frequency change (Hz) | outside "
                       "the discs |\n|---|---|---|---|---|---|---|---|\n", s->eps, s->kn);
    long flips = 0, exact_beyond = 0;
    double move_1e3 = 0, move_1e2 = 0, fmove_1e3 = 0, fmove_1e2 = 0;
    solved_t keep_printed = {0}, keep_split = {0};
    for (int c = 0; c < NC && cli_outdir_ok(s->out); c++) {
        solved_t r[4];
        for (int k = 0; k < 4; k++) {
            memset(&r[k], 0, sizeof r[k]);
            if (v[k].ok && (k == 0 || r[0].ok)) solve_on(&r[k], s, &v[k], &cases[c]);
            if (!r[k].ok) continue;
            char ga[64], mv[96] = "- | -", bd[64] = "-";
            if (k) {
                long beyond;
                double dg, df;
                moves(&r[0].rs, &r[k].rs, &dg, &df, &beyond);
                flips += r[k].unstable != r[0].unstable;
                if (k == 1) exact_beyond += beyond;
                if (k == 2) move_1e3 = fmax(move_1e3, dg), fmove_1e3 = fmax(fmove_1e3, df);
                if (k == 3) move_1e2 = fmax(move_1e2, dg), fmove_1e2 = fmax(fmove_1e2, df);
                snprintf(mv, sizeof mv, "%.3g | %.3g", dg, df), snprintf(bd, sizeof bd, "%ld of %ld", beyond, r[0].n);
            }
            fprintf(s->report, "| %s | %s | %ld | %ld | %s | %s | %s |\n", k ? "" : cases[c].what, v[k].name, r[k].n,
                    r[k].unstable, study_growth_at(ga, sizeof ga, r[k].gmax, r[k].fmax), mv, bd);
        }
        if (c == 6 && r[0].ok && r[2].ok) keep_printed = r[0], keep_split = r[2], r[0].ok = r[2].ok = 0;
        for (int k = 0; k < 4; k++)
            if (r[k].ok) fiv_rootset_clear(&r[k].rs);
    }
    if (keep_printed.ok && keep_split.ok) {
        chart(s, &keep_printed, &keep_split, "p_E1 with kn = kt and epsN0, clockwise", 1e-3);
        fiv_rootset_clear(&keep_printed.rs), fiv_rootset_clear(&keep_split.rs);
    }
    long c3[4];
    double g3[4];
    for (int k = 0; k < 4; k++) c3[k] = v[k].ok ? cloud_3khz(s, &v[k], &g3[k]) : -1, g3[k] = v[k].ok ? g3[k] : NAN;
    fprintf(s->report, "\nThe anticlockwise instability near 3 kHz as the parameters vary (p_D, rigid contact, constant "
                       "friction, mu over -0.6..-0.4 with pin 3's frequency over +-10 %%, %ld x %ld points): proven "
                       "unstable grid points in 2.5-4 kHz, %s %ld (largest growth %+.4g 1/s), %s %ld (%+.4g), %s %ld "
                       "(%+.4g), %s %ld (%+.4g).\n", s->samples, s->samples, v[0].name, c3[0], g3[0], v[1].name, c3[1],
            g3[1], v[2].name, c3[2], g3[2], v[3].name, c3[3], g3[3]);
    long row3, half3, rows;
    single_orders(s, &v[1], &row3, &half3, &rows);
    char sel[3][2][160];
    const double fq[3] = {1000, 3000, 11000}, dir[3] = {1, -1, 1};
    long same_sel = 0;
    for (int q = 0; q < 3; q++) {
        selection(sel[q][0], sizeof sel[q][0], s, &v[0].table, fq[q], dir[q] * s->mu);
        selection(sel[q][1], sizeof sel[q][1], s, &v[2].table, fq[q], dir[q] * s->mu);
        same_sel += !strcmp(sel[q][0], sel[q][1]);
    }
    char found[900];
    snprintf(found, sizeof found, "split at the row's frequency: %ld roots of %d models outside the discs of the printed "
             "table's (the same functions); split by -+0.1 %%: %ld stability counts of the %d models change, the roots "
             "change their growth by up to %.3g 1/s and their frequency by up to %.3g Hz, by -+1 %% up to %.3g 1/s and "
             "%.3g Hz; a single-mode p_E1 (kn, epsN0) "
             "has 3 roots for %ld of %ld doublet rows as printed and for both halves of %ld of them; eq. 15's selections "
             "at 1 kHz cw, 3 kHz acw, 11 kHz cw the same on the -+0.1 %% table for %ld of 3; the 3 kHz anticlockwise "
             "cloud unstable at %ld grid points as printed, %ld, %ld, %ld split (at f, -+0.1 %%, -+1 %%)",
             exact_beyond, NC, flips, 3 * NC, move_1e3, fmove_1e3, move_1e2, fmove_1e2, row3, rows, half3, same_sel, c3[0],
             c3[1], c3[2], c3[3]);
    fprintf(s->report, "\nThe tables are in the folder: [%s](%s), [%s](%s), [%s](%s).\n\n**What changes when the "
                       "doublets are split:** %s. Eq. 15 sees only a11 and a12, so each normal half ranks as its row did "
                       "and each tangential half has S_D = 0: on the -+0.1 %% table `selected: %s`, `%s`, `%s` (as printed: "
                       "`%s`, `%s`, `%s`; a name 100 + n is row n's tangential half).\n", v[1].file, v[1].file, v[2].file,
            v[2].file, v[3].file, v[3].file, found, sel[0][1], sel[1][1], sel[2][1], sel[0][0], sel[1][0], sel[2][0]);
    /* the premise, row by row: a disc row with a12 = 0 is rank one only when a11 a22 = 0 */
    long disc_rows = 0;
    for (size_t j = 0; j < s->table.n; j++) disc_rows += s->table.modes[j].sub == FIV_DISC;
    char premise[1200];
    snprintf(premise, sizeof premise, "%ld of %ld disc rows have a12 = 0 with a11, a22 > 0 (not rank one: the verdict, "
             "read from the table's coefficients, does not depend on the damping); %s", n_rows, disc_rows, found);
    study_claim(s, "Eq. 17: its premise, each mode rank one (a11 a22 = a12^2), for the table's disc rows", "section 7: \"the "
                "second term in square brackets is zero because ... (for proportionally damped systems with "
                "realvalued modal coefficients)\"", premise, fiv_claim_of_share(disc_rows - n_rows, disc_rows));
    char orders[500];
    snprintf(orders, sizeof orders, "a single-mode p_E1 with kn = kt = %s and epsN0 = %s has 3 roots for %ld of %ld disc "
             "doublet rows as printed, and for both halves of %ld of them once split", s->kn, s->eps, row3, rows, half3);
    study_claim(s, "Section 4.3: single-mode p_E1 (kn, epsN0) of order three for every disc row as printed", "section 4.3: \"the order of the "
                "characteristic polynomial of each model is three for both E1 and E2\"", orders,
                fiv_claim_of_share(row3, rows));
    for (int k = 1; k < 4; k++)
        if (v[k].ok) fiv_table_clear(&v[k].table);
}
