/* The parameter strings of the command line: --vary (perturb) and --sweep (locus). Both are
 * NAME=LO:HI[...] with LO and HI strict decimals (num.h: no nan, inf, hex or blanks). Errors are
 * FIV_EINPUT with one line naming the option, the text (unprintable bytes as '?') and the problem. */
#ifndef FIV_PARAMS_H
#define FIV_PARAMS_H

#include "fiv/error.h"
#include "fiv/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A physical range for the perturbation harness (perturb.h). */
typedef struct {
    char name[40];       /* mu, kn, kt, epsN0, zeta, or f.MODE (a factor on that mode's frequency) */
    double lo, hi;
} fiv_vary_t;

/* "mu=0.4:0.6" or "f.pin3=0.9:1.1": LO <= HI, and within the parameter's domain (kn, kt and the
 * f. factor > 0; epsN0 and zeta >= 0; mu any finite value). Whether mode MODE exists is the model's
 * business (fiv_model_vary). */
int fiv_vary_parse(fiv_vary_t *v, const char *text, fiv_err_t *err);

/* A copy of src with parameter v->name set to value (f.MODE: that mode's frequency times value). */
int fiv_model_vary(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, fiv_err_t *err);

/* A root-locus sweep (locus.h). */
typedef struct {
    char name[8];       /* kn, kt, epsN0, mu */
    double lo, hi;      /* first and last value (either order) */
    long steps;         /* values, both ends included, >= 2 */
    int log;            /* log-spaced (kn, kt, epsN0) or linear (mu) */
} fiv_sweep_t;

/* "kn=1e2:1e10", "epsN0=1e-4:1e4:41", "mu=-0.6:-0.4". N defaults to 10 values per decade + 1 for log
 * sweeps (at least 11) and 21 for mu. Errors: unknown parameter, not NAME=LO:HI[:N], (log)
 * non-positive bounds, LO = HI, N outside 2..100000. */
int fiv_sweep_parse(fiv_sweep_t *s, const char *text, fiv_err_t *err);
/* Value k of the sweep (k = 0 and steps - 1 give lo and hi exactly). */
double fiv_sweep_value(const fiv_sweep_t *s, long k);

#ifdef __cplusplus
}
#endif

#endif
