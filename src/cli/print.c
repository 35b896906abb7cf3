/* Printing certified numbers: never a digit that the radius does not certify. */
#include <math.h>

#include "cli.h"

void cli_print_certified(FILE *out, const mpfr_t x, const mpfr_t r, long max_digits)
{
    if (mpfr_zero_p(x)) {
        fputs("0", out);
        return;
    }
    long digits = max_digits;
    if (!mpfr_zero_p(r)) {
        if (!mpfr_number_p(r) || mpfr_cmpabs(x, r) <= 0) {
            fputs("0", out);
            return;
        }
        /* significant digits left by an absolute error r: floor(log10(|x| / r)) */
        mpfr_t q;
        mpfr_init2(q, 64);
        mpfr_div(q, x, r, MPFR_RNDZ);
        mpfr_abs(q, q, MPFR_RNDZ);
        mpfr_log10(q, q, MPFR_RNDZ);
        long d = (long)floor(mpfr_get_d(q, MPFR_RNDZ));
        mpfr_clear(q);
        if (d < digits) digits = d;
    }
    if (digits < 1) {
        fputs("0", out);
        return;
    }
    mpfr_fprintf(out, "%.*Re", (int)(digits - 1), x);
}

static const char *status_name(fiv_root_status_t s)
{
    return s == FIV_ROOT_OK ? "ok" : s == FIV_ROOT_CLUSTER ? "cluster" : "uncertified";
}

int cli_print_roots(FILE *out, fiv_roots_t *res, long digits, long var_log2, const fiv_modal_d_t *modal)
{
    int status = EXIT_CERTIFIED;
    fputs(modal ? "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real,cond_modal\n"
                : "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real\n", out);
    mpfr_t f, rf, two_pi;
    for (long i = 0; i < res->n; i++) {
        fiv_root_t *r = &res->r[i];
        if (var_log2) { /* roots of the file's variable t = s / 2^M: exact rescaling */
            mpc_mul_2si(r->z, r->z, var_log2, MPC_RNDNN);
            mpfr_mul_2si(r->radius, r->radius, var_log2, MPFR_RNDU);
        }
    }
    fiv_roots_sort(res);
    for (long i = 0; i < res->n; i++) {
        fiv_root_t *r = &res->r[i];
        mpfr_prec_t p = mpc_get_prec(r->z);
        mpfr_inits2(p + 16, f, rf, two_pi, (mpfr_ptr)0);
        cli_print_certified(out, mpc_realref(r->z), r->radius, digits);
        fputc(',', out);
        cli_print_certified(out, mpc_imagref(r->z), r->radius, digits);
        mpfr_fprintf(out, ",%.3RUe,", r->radius);
        if (isnan(r->cond)) fputs("nan", out);
        else fprintf(out, "%.3e", r->cond);
        fputc(',', out);
        /* freq = im / 2 pi: its radius is r / 2 pi plus the rounding of the division */
        mpfr_const_pi(two_pi, MPFR_RNDD);
        mpfr_mul_2ui(two_pi, two_pi, 1, MPFR_RNDD);
        mpfr_div(f, mpc_imagref(r->z), two_pi, MPFR_RNDN);
        mpfr_div(rf, r->radius, two_pi, MPFR_RNDU);
        mpfr_t ulp;
        mpfr_init2(ulp, 64);
        mpfr_abs(ulp, f, MPFR_RNDU);
        mpfr_mul_2si(ulp, ulp, -(long)p + 2, MPFR_RNDU);
        mpfr_add(rf, rf, ulp, MPFR_RNDU);
        mpfr_clear(ulp);
        if (r->is_real && mpfr_zero_p(mpc_imagref(r->z))) fputs("0", out);
        else cli_print_certified(out, f, rf, digits);
        fputc(',', out);
        cli_print_certified(out, mpc_realref(r->z), r->radius, digits);
        double dg = r->digits > 9999 ? 9999 : r->digits;
        fprintf(out, ",%s,%.1f,%ld,%s", status_name(r->status), dg, r->cluster_size, r->is_real ? "yes" : "no");
        if (modal) fprintf(out, ",%.3e", fiv_modal_cond_d(modal, mpc_get_dc(r->z, MPC_RNDNN)));
        fputc('\n', out);
        if (r->status == FIV_ROOT_UNCERTIFIED ||
            (r->status == FIV_ROOT_CLUSTER && r->digits < (double)digits))
            status = EXIT_UNCERTIFIED;
        mpfr_clears(f, rf, two_pi, (mpfr_ptr)0);
    }
    return status;
}
