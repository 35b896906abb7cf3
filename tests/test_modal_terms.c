/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The double modal sums' terms in vectors (src/eval/modal_terms.c) change no bit:
 *  - the terms of a block of modes (q, 1/den, den'/den, (1/den)') equal the scalar one-mode-at-a-time
 *    form's bit for bit, through the dispatched form (AVX-512 where the processor has it) and through
 *    the build's own width, at block sizes around the lane count (1 .. 17, 63, 64) and offsets, on
 *    random modes at random points of several scales, and at a point on a pole (q = 0) and beyond
 *    double's range (q not finite), where both must agree too;
 *  - fiv_modal_sums_d (the vector terms) equals fiv_modal_sums_d_scalar (modal_sums.h's own
 *    arithmetic) bit for bit, value and failure alike, in F, F', Pf'/Pf and Fmag: for D, E1 and E2 of
 *    Table 1 and for E1 of the dense 128-mode table (rank-one pin modes: the double pole split off), at
 *    random points and next to every pole (1e-3 .. 1e-15 of it away). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/modal.h"
#include "modal_internal.h"
#include "modal_terms.h"
#include "testutil.h"

static int same(double a, double b) { return (a == b && signbit(a) == signbit(b)) || (isnan(a) && isnan(b)); }

static long terms_differ(const fiv_modal_terms_t *x, const fiv_modal_terms_t *y)
{
    long bad = x->lo != y->lo || x->hi != y->hi;
    for (long i = 0; i < x->hi - x->lo; i++)
        bad += !same(x->q[i], y->q[i]) || !same(x->rr[i], y->rr[i]) || !same(x->ri[i], y->ri[i]) ||
               !same(x->ur[i], y->ur[i]) || !same(x->ui[i], y->ui[i]) || !same(x->r2r[i], y->r2r[i]) ||
               !same(x->r2i[i], y->r2i[i]);
    return bad;
}

static void check_terms(fiv_test_t *t)
{
    enum { N = 200 };
    double b[N], w2[N];
    long bad_d = 0, bad_n = 0, blocks = 0;
    fiv_modal_terms_t s, v, w;
    for (int trial = 0; trial < 40; trial++) {
        for (int j = 0; j < N; j++) {
            double w = fiv_test_loguniform(t, 100, 2e5); /* 2 pi f, 16 Hz .. 32 kHz */
            b[j] = 2 * fiv_test_uniform(t, 0, 0.05) * w;
            w2[j] = w * w;
        }
        double scale = fiv_test_loguniform(t, 1, 1e6);
        double sr = scale * fiv_test_uniform(t, -1, 1), si = scale * fiv_test_uniform(t, -1, 1);
        if (trial == 1) sr = -b[5] / 2, si = sqrt(w2[5] - b[5] * b[5] / 4); /* about on mode 5's pole */
        if (trial == 2) sr = 1e200, si = -1e200;                          /* |den|^2 not finite */
        for (long size = 1; size <= 64; size++) {
            if (size > 17 && size != 63 && size != 64) continue;
            for (long lo = 0; lo < 11; lo += 5) {
                fiv_modal_terms_scalar(&s, b, w2, lo, lo + size, sr, si);
                fiv_modal_terms_d(&v, b, w2, lo, lo + size, sr, si);
                fiv_modal_terms_native(&w, b, w2, lo, lo + size, sr, si);
                bad_d += terms_differ(&s, &v) > 0;
                bad_n += terms_differ(&s, &w) > 0;
                blocks++;
            }
        }
    }
    FIV_CHECK(t, bad_d == 0, "dispatched vector terms differ from the scalar form in %ld of %ld blocks", bad_d, blocks);
    FIV_CHECK(t, bad_n == 0, "native-width vector terms differ from the scalar form in %ld of %ld blocks", bad_n, blocks);
}

/* both forms of the sums at s: 1 when they agree bit for bit */
static int sums_agree(const fiv_modal_d_t *e, fiv_dc_t s, long *failed)
{
    fiv_modal_out_d_t a, c;
    memset(&a, 0, sizeof a);
    memset(&c, 0, sizeof c);
    int ra = fiv_modal_sums_d(e, s, &a), rc = fiv_modal_sums_d_scalar(e, s, &c);
    *failed += !ra;
    if (ra != rc) return 0;
    if (!ra) return 1;
    return same(a.F.re, c.F.re) && same(a.F.im, c.F.im) && same(a.dF.re, c.dF.re) && same(a.dF.im, c.dF.im) &&
           same(a.L.re, c.L.re) && same(a.L.im, c.L.im) && same(a.Fmag, c.Fmag);
}

static void check_sums(fiv_test_t *t, const fiv_model_t *m, fiv_func_t f, const char *what)
{
    fiv_modal_d_t e;
    int ok = fiv_modal_d_init(&e, m, f) == FIV_OK;
    FIV_CHECK(t, ok, "%s: the double modal form sets up", what);
    if (!ok) return;
    long n = (long)m->table.n, points = 0, differ = 0, failed = 0, split = 0;
    for (long j = 0; j < n; j++) split += e.split_w[j] > 0;
    double complex *poles = malloc(sizeof(double complex) * (size_t)(2 * n));
    FIV_CHECK(t, poles != NULL, "memory");
    if (!poles) return fiv_modal_d_clear(&e);
    fiv_uncoupled_poles(poles, m);
    for (long j = 0; j < 2 * n; j++)
        for (double off = 1e-3; off >= 1e-15; off *= 1e-3) {
            double complex z = poles[j] * (1 + off * cexp(I * fiv_test_uniform(t, 0, 6.3)));
            differ += !sums_agree(&e, (fiv_dc_t){creal(z), cimag(z)}, &failed);
            points++;
        }
    for (int k = 0; k < 500; k++) {
        double scale = fiv_test_loguniform(t, 10, 1e6);
        fiv_dc_t s = {scale * fiv_test_uniform(t, -1, 0.2), scale * fiv_test_uniform(t, -1, 1)};
        differ += !sums_agree(&e, s, &failed);
        points++;
    }
    FIV_CHECK(t, differ == 0, "%s (%ld modes, %ld split off for E1): the vector and scalar sums differ at %ld of %ld points",
              what, n, split, differ, points);
    FIV_CHECK(t, failed < points / 10, "%s: the sums have a value at most points (%ld of %ld failed)", what, failed, points);
    free(poles);
    fiv_modal_d_clear(&e);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_modal_terms");
    check_terms(&t);
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    check_sums(&t, &m, FIV_FUNC_D, "Table 1, D");
    check_sums(&t, &m, FIV_FUNC_E1, "Table 1, E1");
    check_sums(&t, &m, FIV_FUNC_E2, "Table 1, E2");
    fiv_model_clear(&m);
    fiv_table_t tb;
    int ok = !fiv_test_dense128_model(&tb, &m);
    FIV_CHECK(&t, ok, "the dense 128-mode table reads");
    if (ok) {
        check_sums(&t, &m, FIV_FUNC_E1, "dense 128 modes, digits40, E1");
        fiv_model_clear(&m);
        fiv_table_clear(&tb);
    }
    return fiv_test_end(&t);
}
