/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of the model's parameter table (params.h): every row can be set, read back, varied, swept
 * and checked by its name alone; the defaults are doc/model.md's; which functions depend on each parameter
 * is what doc/model.md's formulas say, checked against the expansion itself. */
#include <math.h>
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"
#include "testutil.h"

/* Property: for every contact parameter, fiv_model_vary sets the value fiv_model_param reads back, and
 * changes nothing else in the contact; f.MODE multiplies that mode's frequency only. */
static void vary_reads_back(fiv_test_t *t, const fiv_model_t *m)
{
    fiv_err_t err;
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        char name[48];
        snprintf(name, sizeof name, "%s", p->offset < 0 ? "f.pin3" : p->name);
        double v = p->domain == FIV_DOMAIN_FINITE ? -0.37 : 0.37;
        fiv_model_t w;
        int rc = fiv_model_vary(&w, m, name, v, &err);
        FIV_CHECK(t, rc == 0, "%s: %s", name, err.msg);
        if (rc) continue;
        if (p->offset >= 0) {
            FIV_CHECK(t, fiv_model_param(&w, name) == v, "%s set to %g reads %g", name, v, fiv_model_param(&w, name));
            for (size_t q = 0; q < fiv_param_count; q++) {
                const fiv_param_t *o = &fiv_param_table[q];
                if (q == k || o->offset < 0) continue;
                FIV_CHECK(t, fiv_model_param(&w, o->name) == fiv_model_param(m, o->name), "varying %s moved %s", name,
                          o->name);
            }
        } else {
            for (size_t j = 0; j < w.table.n; j++) {
                double want = m->table.modes[j].f_hz.d * (strcmp(m->table.modes[j].name, "pin3") ? 1 : v);
                FIV_CHECK(t, w.table.modes[j].f_hz.d == want, "f.pin3 = %g: mode %s at %g Hz", v, w.table.modes[j].name,
                          w.table.modes[j].f_hz.d);
            }
        }
        fiv_model_clear(&w);
    }
    fiv_model_t w;
    FIV_CHECK(t, fiv_model_vary(&w, m, "speed", 1, &err) == FIV_EINPUT && strstr(err.msg, "speed"), "unknown: %s",
              err.msg);
    FIV_CHECK(t, fiv_model_vary(&w, m, "f.pin9", 1, &err) == FIV_EINPUT && strstr(err.msg, "pin9"), "no mode: %s",
              err.msg);
    FIV_CHECK(t, isnan(fiv_model_param(m, "speed")), "an unknown parameter has a value%s", "");
    /* kt follows kn only when tied */
    fiv_model_t a, b;
    fiv_model_vary_tied(&a, m, "kn", 3e6, 1, &err);
    fiv_model_vary_tied(&b, m, "kn", 3e6, 0, &err);
    FIV_CHECK(t, a.c.kt.d == 3e6 && b.c.kt.d == m->c.kt.d, "tied kt %g, untied %g", a.c.kt.d, b.c.kt.d);
    fiv_model_clear(&a);
    fiv_model_clear(&b);
}

/* Property: the defaults are doc/model.md's (mu 0.5, kn inf, kt inf, epsN0 0, zeta 0.005), and each domain
 * refuses exactly its boundary's wrong side, naming the option. */
static void defaults_and_domains(fiv_test_t *t)
{
    fiv_contact_t c;
    fiv_contact_default(&c);
    FIV_CHECK(t, c.mu.d == 0.5 && c.kn.is_inf && c.kt.is_inf && c.epsN0.d == 0 && c.zeta.d == 0.005,
              "defaults mu %s kn %s kt %s epsN0 %s zeta %s", c.mu.text, c.kn.text, c.kt.text, c.epsN0.text, c.zeta.text);
    fiv_err_t err;
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        fiv_num_t x;
        const char *bad = p->domain == FIV_DOMAIN_POSITIVE ? "0" : p->domain == FIV_DOMAIN_NONNEG ? "-1e-300" : NULL;
        const char *good = p->domain == FIV_DOMAIN_FINITE ? "-1e300" : p->domain == FIV_DOMAIN_NONNEG ? "0" : "1e-300";
        fiv_num_parse(&x, good, NULL);
        FIV_CHECK(t, fiv_param_check(p, &x, &err) == FIV_OK, "%s = %s refused: %s", p->name, good, err.msg);
        if (bad) {
            fiv_num_parse(&x, bad, NULL);
            char want[48];
            snprintf(want, sizeof want, "--%s: must be", p->name);
            FIV_CHECK(t, fiv_param_check(p, &x, &err) == FIV_EINPUT && strstr(err.msg, want), "%s = %s: %s", p->name,
                      bad, err.msg);
        }
        fiv_num_parse_or_inf(&x, "inf", NULL);
        FIV_CHECK(t, (fiv_param_check(p, &x, &err) == FIV_OK) == !!p->rigid_inf, "%s = inf: %d", p->name,
                  fiv_param_check(p, &x, &err));
        /* every name sweeps, log-spaced as the table says */
        char text[64];
        fiv_sweep_t s;
        snprintf(text, sizeof text, "%s=%s:%s", p->offset < 0 ? "f.pin3" : p->name, p->sweep_log ? "1" : "0.5",
                 p->sweep_log ? "10" : "0.9");
        FIV_CHECK(t, fiv_sweep_parse(&s, text, &err) == FIV_OK && s.log == p->sweep_log, "%s: %s", text, err.msg);
    }
}

/* Property: p_f changes with a parameter exactly when the table says f depends on it: the expansion at
 * two values of the parameter, coefficient by coefficient (Table 1's first four modes, all finite). */
static void functions_depend_as_the_table_says(fiv_test_t *t, const fiv_model_t *m)
{
    fiv_err_t err;
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        const char *name = p->offset < 0 ? "f.pin2" : p->name;
        double v0 = fiv_model_param(m, name), v1 = v0 * 1.25 + (v0 == 0 ? 0.5 : 0);
        for (int f = FIV_FUNC_D; f <= FIV_FUNC_E2; f++) {
            fiv_model_t a, b;
            fiv_mpoly_t pa, pb;
            fiv_model_vary(&a, m, name, v0, &err);
            fiv_model_vary(&b, m, name, v1, &err);
            int ra = fiv_charpoly_mp(&pa, &a, (fiv_func_t)f, 128, NULL, &err);
            int rb = fiv_charpoly_mp(&pb, &b, (fiv_func_t)f, 128, NULL, &err);
            int differ = ra || rb || pa.degree != pb.degree;
            for (long q = 0; !differ && q <= pa.degree; q++) differ = mpfr_cmp(pa.c[q], pb.c[q]) != 0;
            FIV_CHECK(t, differ == fiv_param_affects(p, (fiv_func_t)f, 0), "%s: p_%s %s, the table says %d", name,
                      fiv_func_name((fiv_func_t)f), differ ? "changes" : "does not change", fiv_param_affects(p, f, 0));
            if (!ra) fiv_mpoly_clear(&pa);
            if (!rb) fiv_mpoly_clear(&pb);
            fiv_model_clear(&a);
            fiv_model_clear(&b);
        }
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_params");
    fiv_model_t m, m4;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    fiv_err_t err;
    fiv_table_t sel;
    fiv_table_select(&sel, &m.table, "pin1,disc1,disc2,pin2", -INFINITY, INFINITY, &err);
    fiv_model_init(&m4, &sel, &m.c, &err);
    vary_reads_back(&t, &m);
    defaults_and_domains(&t);
    functions_depend_as_the_table_says(&t, &m4);
    fiv_table_clear(&sel);
    fiv_model_clear(&m4);
    fiv_model_clear(&m);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
