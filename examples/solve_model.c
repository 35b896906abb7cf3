/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certified roots of p_E1 for three modes of the paper's Table 1 through libfiv's one-call solver.
 * Each root is a centre and a radius: the disc they describe, as printed, holds the root.
 * Build: cc solve_model.c $(pkg-config --cflags --libs fiv) -lm   (README.md, "Using libfiv") */
#include <fiv.h>
#include <float.h>
#include <math.h>
#include <stdio.h>

int main(void)
{
    fiv_err_t err;
    fiv_table_t all, sel;
    fiv_contact_t c;
    fiv_model_t m;
    fiv_rootset_t rs;
    fiv_contact_default(&c); /* mu = 0.5, zeta = 0.005; then the paper's kn = kt = 2e6 N/m, epsN0 = 10 N s/m */
    fiv_num_parse(&c.kn, "2e6", NULL), fiv_num_parse(&c.kt, "2e6", NULL), fiv_num_parse(&c.epsN0, "10", NULL);
    if (fiv_table_default(&all, &err) || fiv_table_select(&sel, &all, "pin2,pin3,disc5", -INFINITY, INFINITY, &err) ||
        fiv_model_init(&m, &sel, &c, &err) || fiv_rootset_solve(&rs, &m, FIV_FUNC_E1, 16, NULL, 0, &err)) {
        fprintf(stderr, "solve_model: %s\n", err.msg);
        return 2;
    }
    printf("fiv %s: the %ld roots of p_E1 (pin2, pin3, disc5), re + im i and a radius\n", fiv_version(), rs.n);
    for (long i = 0; i < rs.n; i++) {
        /* the radius bounds the root's distance to the exact centre; add the double's rounding, then the
         * decimals' (one unit of the last printed place), and round the printed radius up (1%) */
        double r = rs.radius[i] + 2 * DBL_EPSILON * cabs(rs.z[i]);
        int dec = isfinite(r) && r < 1 ? (int)ceil(-log10(r)) : 0;
        if (isfinite(r)) printf("%.*f %+.*fi radius %.2e\n", dec, creal(rs.z[i]), dec, cimag(rs.z[i]), (r + pow(10, -dec)) * 1.01);
        else printf("root %ld: not certified\n", i);
    }
    int status = fiv_rootset_uncertified(&rs) ? 1 : 0;
    fiv_rootset_clear(&rs), fiv_model_clear(&m), fiv_table_clear(&sel), fiv_table_clear(&all);
    return status;
}
