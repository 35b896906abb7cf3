/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form's parameters, derived once for every arithmetic (included by modal_params_*.c):
 *   w = 2 pi f, w2 = w^2, b = 2 zeta w, a11, a12, a22 as read, mu, epsN0, 1/kn and 1/kt (0 when rigid),
 *   det = a11 a22 - a12^2 of each mode split off from its decimals (fiv_modal_det_ball: never the
 *   difference of the rounded products, which would lose a near-rank-one mode's determinant; 0 for the
 *   other modes, whose det is never read), and split_w, in double,
 *   the size |a11 a22| + a12^2 of the products whose difference det is (E1 only, and only for a mode
 *   near rank one, |det| < 2^-30 of that size; 0 otherwise), which picks the mode modal_sums.h splits off.
 * The including file defines the parameter struct PM_T (fiv_modal_p*_t) and, over its real number type
 * PM_R: PM_R_INIT(x) / PM_R_CLEAR(x) (set-up and release, may be empty), PM_SET_NUM(x, num) (a model
 * number from its text, with the error of reading it), PM_SET_PI(x), PM_SET_0(x), PM_MUL(z, x, y),
 * PM_MUL_2(z, x) (exact doubling), PM_INV(z, x) (1/x), PM_SET_DET(x, md) (mode md's det, with its
 * error), and PM_FN, the name of the function defined. */

static int PM_FN(PM_T *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert)
{
    long n = (long)m->table.n;
    p->n = n;
    p->f = f;
    p->pole = pole;
    p->inert = inert;
    PM_R **arr[] = {&p->w2, &p->b, &p->a11, &p->a12, &p->a22, &p->det};
    size_t count = (size_t)(n > 0 ? n : 1);
    for (int k = 0; k < 6; k++) *arr[k] = NULL;
    if (!(p->split_w = malloc(sizeof(double) * count))) return FIV_ENOMEM;
    for (int k = 0; k < 6; k++) {
        if (!(*arr[k] = malloc(sizeof(PM_R) * count))) {
            for (int q = 0; q < k; q++) {
                for (long j = 0; j < n; j++) PM_R_CLEAR(&(*arr[q])[j]);
                free(*arr[q]);
            }
            free(p->split_w);
            return FIV_ENOMEM;
        }
        for (long j = 0; j < n; j++) PM_R_INIT(&(*arr[k])[j]);
    }
    PM_R pi, w, t;
    PM_R_INIT(&pi);
    PM_R_INIT(&w);
    PM_R_INIT(&t);
    PM_SET_PI(&pi);
    for (long j = 0; j < n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        PM_SET_NUM(&t, &md->f_hz);
        PM_MUL(&w, &t, &pi);
        PM_MUL_2(&w, &w);                  /* w = 2 pi f */
        PM_MUL(&p->w2[j], &w, &w);
        PM_SET_NUM(&t, &md->zeta);
        PM_MUL(&t, &t, &w);
        PM_MUL_2(&p->b[j], &t);            /* b = 2 zeta w */
        PM_SET_NUM(&p->a11[j], &md->a11);
        PM_SET_NUM(&p->a12[j], &md->a12);
        PM_SET_NUM(&p->a22[j], &md->a22);
        double a11 = md->a11.d, a12 = md->a12.d, a22 = md->a22.d;
        double prod = fabs(a11 * a22) + a12 * a12, det = a11 * a22 - a12 * a12;
        /* only a mode near rank one is split off: elsewhere the whole sums lose at most 30 bits to the
         * cancellation and the split's cost per point is not repaid (the paper's E1: 0.56 -> 0.71 ms) */
        p->split_w[j] = f == FIV_FUNC_E1 && !(inert && inert[j]) && fabs(det) < 0x1p-30 * prod ? prod : 0;
        /* det is read only for a mode split off; elsewhere its 640-bit ball from the decimals was most of
         * the set-up's time (the paper's E1: 16 modes, none split, about 8 % of a solve) */
        if (p->split_w[j] > 0) PM_SET_DET(&p->det[j], md);
        else PM_SET_0(&p->det[j]);
    }
    PM_R_INIT(&p->mu);
    PM_R_INIT(&p->eps);
    PM_R_INIT(&p->inv_kn);
    PM_R_INIT(&p->inv_kt);
    PM_SET_NUM(&p->mu, &m->c.mu);
    PM_SET_NUM(&p->eps, &m->c.epsN0);
    const fiv_num_t *k[2] = {&m->c.kn, &m->c.kt};
    PM_R *inv[2] = {&p->inv_kn, &p->inv_kt};
    for (int q = 0; q < 2; q++) {
        if (k[q]->is_inf) { /* rigid contact */
            PM_SET_0(inv[q]);
            continue;
        }
        PM_SET_NUM(&t, k[q]);
        PM_INV(inv[q], &t);
    }
    PM_R_CLEAR(&pi);
    PM_R_CLEAR(&w);
    PM_R_CLEAR(&t);
    return FIV_OK;
}

static void PM_CLEAR_FN(PM_T *p)
{
    PM_R *arr[] = {p->w2, p->b, p->a11, p->a12, p->a22, p->det};
    free(p->split_w);
    for (int k = 0; k < 6; k++) {
        if (!arr[k]) continue;
        for (long j = 0; j < p->n; j++) PM_R_CLEAR(&arr[k][j]);
        free(arr[k]);
    }
    PM_R_CLEAR(&p->mu);
    PM_R_CLEAR(&p->eps);
    PM_R_CLEAR(&p->inv_kn);
    PM_R_CLEAR(&p->inv_kt);
}
