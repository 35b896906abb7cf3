/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Automatic mode selection (the paper's section 7) and the local model it gives, compared with the
 * global one.
 *
 * Significance of mode n at a frequency of interest w_c (w = 2 pi f, rad/s):
 *   D      |(a11 + mu a12) / (w_n^2 - w_c^2)|                        eq. 15 (the default)
 *   damped |(a11 + mu a12) / (w_n^2 + 2 i zeta_n w_n w_c - w_c^2)|   eq. 16
 *   E2     |a22 / (w_n^2 - w_c^2)|                                   eq. 18 (E2's tangential term)
 * i.e. the mode's own term of D (or E2) at s = i w_c. It does not depend on kn, kt or epsN0. On the
 * mode's natural frequency (w_c = w_n exactly) D and E2 give +inf: the term is unbounded there, which
 * is the ranking the paper means, not an error; a mode whose numerator is 0 has significance 0.
 * Selection: S at `samples` frequencies evenly spread over w_c (1 - band) .. w_c (1 + band), the `top`
 * most significant modes at each (ties to the lower-frequency mode), and the union of those. */
#ifndef FIV_REDUCE_H
#define FIV_REDUCE_H

#include <complex.h>
#include <stdio.h>
#include "fiv/model.h"
#include "fiv/rootset.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

typedef enum { FIV_MEASURE_D = 0, FIV_MEASURE_DAMPED = 1, FIV_MEASURE_E2 = 2 } fiv_measure_t;

const char *fiv_measure_name(fiv_measure_t m);            /* "D", "damped", "E2" */
const char *fiv_measure_formula(fiv_measure_t m);         /* the formula above, for headers */
/* "D", "damped" or "E2" (--measure); FIV_EINPUT naming the choices otherwise. */
int fiv_measure_parse(fiv_measure_t *m, const char *text, fiv_err_t *err);

/* S of one mode at f_c_hz (Hz) with friction coefficient mu. */
double fiv_significance(const fiv_mode_t *md, double mu, double f_c_hz, fiv_measure_t meas);

typedef struct {
    double band;            /* half-width of the band, relative (default 0.1: +-10 %) */
    long top;               /* modes kept at each sample (default 3) */
    long samples;           /* sample frequencies (default 21); 1 takes w_c alone */
    fiv_measure_t measure;  /* default D */
} fiv_reduce_opts_t;

/* The defaults: band 0.1, top 3, 21 samples, measure D. */
void fiv_reduce_opts_default(fiv_reduce_opts_t *o);
/* band in [0, 1), top >= 1, samples >= 1: FIV_EINPUT otherwise. */
int fiv_reduce_opts_check(const fiv_reduce_opts_t *o, fiv_err_t *err);

typedef struct {
    double f_hz;            /* frequency of interest */
    double mu;              /* friction coefficient the significance used */
    fiv_measure_t measure;
    long n_modes;           /* the model's modes, in its order (ascending frequency) */
    long samples;
    long top;               /* min(opts top, n_modes) */
    double *sample_hz;      /* [samples], ascending; the middle one is f_hz exactly when samples is odd */
    double *sig;            /* [samples * n_modes]: sig[k * n_modes + j] */
    long *rank;             /* [samples * top]: mode indices, most significant first */
    int *selected;          /* [n_modes]: 1 for the union of the top modes */
    long n_selected;
} fiv_selection_t;

/* f_hz >= 0 and finite (FIV_EINPUT otherwise). */
int fiv_reduce_select(fiv_selection_t *s, const fiv_model_t *m, double f_hz, const fiv_reduce_opts_t *o,
                      fiv_err_t *err);
void fiv_selection_clear(fiv_selection_t *s);
/* The selected modes' names as --modes spells them, comma separated. FIV_ORDER_PAPER: pin modes, then
 * disc modes, each in frequency order ("pin2,pin3,disc4,disc5", as the paper and issue 7 write them);
 * FIV_ORDER_FREQ: all by frequency ("pin2,disc4,pin3,disc5"). Returns the length it needed
 * (snprintf-style; buf is truncated, NUL-terminated, when size is too small). */
typedef enum { FIV_ORDER_PAPER = 0, FIV_ORDER_FREQ = 1 } fiv_name_order_t;
size_t fiv_selection_names(char *buf, size_t size, const fiv_selection_t *s, const fiv_model_t *m,
                           fiv_name_order_t order);
/* The local model: the selected modes of m with m's contact parameters (and reduced_poles). */
int fiv_selection_model(fiv_model_t *local, const fiv_model_t *m, const fiv_selection_t *s, fiv_err_t *err);
/* Lowest and highest natural frequency of the selected modes, Hz (the paper's band of validity). */
void fiv_selection_span(double *lo_hz, double *hi_hz, const fiv_selection_t *s, const fiv_model_t *m);

/* The selection as a function of the frequency of interest (the paper's Fig. 20): frequencies
 * lo, lo + step, ... up to hi (hi included when it falls on the grid, within 1e-9 step). */
typedef struct {
    long n_freq, n_modes;
    double *f_hz;               /* [n_freq] */
    unsigned char *selected;    /* [n_freq * n_modes]: selected[k * n_modes + j] */
} fiv_scan_t;

/* 0 <= lo < hi finite, step > 0, at most 10^6 frequencies: FIV_EINPUT otherwise. */
int fiv_reduce_scan(fiv_scan_t *sc, const fiv_model_t *m, double lo, double hi, double step,
                    const fiv_reduce_opts_t *o, fiv_err_t *err);
void fiv_scan_clear(fiv_scan_t *sc);

/* Local against global: both models' certified roots, and for each root the nearest root of the
 * other model (in the s-plane). Roots "in the band" are those with lo_hz <= Im s / 2 pi <= hi_hz
 * (positive frequencies: the conjugates carry nothing new). */
typedef struct {
    double lo_hz, hi_hz;
    long digits;            /* digits each root is certified to */
    fiv_rootset_t local, global;
    long *local_nearest;    /* [local.n]: index into global, -1 when global has no roots */
    long *global_nearest;   /* [global.n]: index into local */
} fiv_compare_t;

/* Fills c as described above, each root certified to digits; clear frees it; in_band says whether z lies
 * in c's band. */
int fiv_reduce_compare(fiv_compare_t *c, const fiv_model_t *global, const fiv_model_t *local, fiv_func_t f,
                       double lo_hz, double hi_hz, long digits, fiv_err_t *err);
void fiv_compare_clear(fiv_compare_t *c);
int fiv_compare_in_band(const fiv_compare_t *c, double complex z);

/* Writers (CSV with a header line; numbers in %.6g or full precision where they are roots).
 * ranking:  sample,sample_hz,rank,mode,mode_freq_hz,significance       (rank 1 = most significant)
 * modes:    mode,mode_freq_hz,selected,times_in_top,max_significance,significance_at_freq
 * compare:  model,re,im,freq_hz,growth,radius,status,nearest_re,nearest_im,nearest_freq_hz,
 *           nearest_growth,nearest_radius,distance,rel_distance,same_stability,stability,
 *           nearest_stability,freq_radius,nearest_freq_radius
 *           (model "local": a local root in the band and its nearest global root; "global" the reverse;
 *           each model's rows by frequency, then growth;
 *           each root's disc as printed holds it, fiv/decimal.h; distance between the double centres;
 *           stability from the printed discs, same_stability yes, no or unknown (a marginal disc));
 *           returns FIV_OK, or FIV_ENOMEM with the output incomplete
 * scan:     freq_hz,n_selected,selected       (selected: names joined by ';', frequency order)
 * marks:    freq_hz,mode_index,mode,mode_freq_hz   (one row per selected mode: the chart's data) */
void fiv_selection_write_ranking(FILE *out, const fiv_selection_t *s, const fiv_model_t *m);
void fiv_selection_write_modes(FILE *out, const fiv_selection_t *s, const fiv_model_t *m);
int fiv_compare_write(FILE *out, const fiv_compare_t *c);
void fiv_scan_write_csv(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m);
void fiv_scan_write_marks(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m);
/* gnuplot script drawing DIR/BASE_marks.csv into DIR/BASE.png and DIR/BASE.svg: frequency of interest
 * across, one row per mode (ordered by frequency) up, a mark where the mode is selected, and an open
 * circle at each mode's own frequency (the paper's Fig. 20). */
void fiv_scan_write_gnuplot(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m, const char *dir,
                            const char *base, const char *title);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
