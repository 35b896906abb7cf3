/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model's named parameters, in one table: the contact parameters of fiv_contact_t (mu, kn, kt,
 * epsN0, zeta) and f.MODE, a factor on one mode's natural frequency. Whatever reads, sets, checks,
 * varies or sweeps a parameter by name goes through the table: fiv_contact_default and fiv_model_init's
 * checks, --vary (perturb) and --sweep (locus), fiv_model_vary and fiv_model_param (model_vary.h), and
 * the program's model options, their help and the model's description. A new contact parameter is one row here (and
 * its field in fiv_contact_t, and its physics).
 *
 * The parameter strings --vary and --sweep are NAME=LO:HI[...] with LO and HI strict decimals (num.h: no
 * nan, inf, hex or blanks). Errors are FIV_EINPUT with one line naming the option, the text (unprintable
 * bytes as '?') and the problem. */
#ifndef FIV_PARAMS_H
#define FIV_PARAMS_H

#include <stddef.h>
#include "fiv/error.h"
#include "fiv/contact.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The values a parameter may take. */
typedef enum {
    FIV_DOMAIN_FINITE = 0,   /* any finite value (mu: its sign is the direction of rotation) */
    FIV_DOMAIN_NONNEG = 1,   /* finite and >= 0 */
    FIV_DOMAIN_POSITIVE = 2  /* > 0 */
} fiv_domain_t;

typedef struct {
    const char *name;        /* "kn": the spelling of --kn, --vary kn=..., --sweep kn=... */
    const char *meaning;     /* "normal contact stiffness" */
    const char *unit;        /* "N/m"; "" for a pure number */
    const char *default_text;/* what fiv_contact_default sets ("inf"); NULL for f.MODE */
    fiv_domain_t domain;
    int rigid_inf;           /* "inf" allowed: rigid contact (1/k = 0) */
    int sweep_log;           /* swept on a log scale (its bounds > 0), else evenly */
    unsigned funcs;          /* the characteristic functions that depend on it: bit 1 << FIV_FUNC_* */
    const char *follows;     /* the parameter it equals unless given (kt follows kn), or NULL */
    long offset;             /* of its fiv_num_t in fiv_contact_t; -1 for f.MODE */
} fiv_param_t;

/* The table, fiv_param_count rows; the last is f.MODE (name "f.MODE"). */
extern const fiv_param_t fiv_param_table[];
extern const size_t fiv_param_count;

/* The row of name ("mu", "f.pin3" gives the f.MODE row), or NULL when there is none. */
const fiv_param_t *fiv_param_find(const char *name);
/* "mu, kn, kt, epsN0, zeta or f.MODE" into buf (truncated to size), returned. */
const char *fiv_param_names(char *buf, size_t size);
/* The contact parameter's number in c (NULL for f.MODE). */
fiv_num_t *fiv_param_num(const fiv_param_t *p, fiv_contact_t *c);
const fiv_num_t *fiv_param_num_const(const fiv_param_t *p, const fiv_contact_t *c);
/* The parameter that follows name unless given (kn: kt), or NULL. */
const fiv_param_t *fiv_param_follower(const char *name);
/* Whether p_f depends on the parameter; tie: its follower (fiv_param_follower) moves with it. */
int fiv_param_affects(const fiv_param_t *p, fiv_func_t f, int tie);
/* FIV_OK when x lies in p's domain ("inf" only where rigid_inf), else FIV_EINPUT with "--kn: must be
 * positive (or inf for rigid), got '0'". */
int fiv_param_check(const fiv_param_t *p, const fiv_num_t *x, fiv_err_t *err);
/* "> 0, or inf for rigid", ">= 0", "finite": the domain as help and messages say it. */
const char *fiv_param_domain_text(const fiv_param_t *p);

/* A physical range for the perturbation harness (perturb.h). */
typedef struct {
    char name[40];       /* a parameter of the table: mu, kn, kt, epsN0, zeta, or f.MODE */
    double lo, hi;
} fiv_vary_t;

/* "mu=0.4:0.6" or "f.pin3=0.9:1.1": LO <= HI, both in the parameter's domain. Whether mode MODE
 * exists is the model's business (fiv_model_vary). */
int fiv_vary_parse(fiv_vary_t *v, const char *text, fiv_err_t *err);

/* A root-locus sweep (locus.h). */
typedef struct {
    char name[40];      /* a parameter of the table */
    double lo, hi;      /* first and last value (either order) */
    long steps;         /* values, both ends included, >= 2 */
    int log;            /* log-spaced (the table's sweep_log: kn, kt, epsN0) or even (mu, zeta, f.MODE) */
} fiv_sweep_t;

/* "kn=1e2:1e10", "epsN0=1e-4:1e4:41", "mu=-0.6:-0.4", "zeta=0:0.02". N defaults to 10 values per decade
 * + 1 for log sweeps (at least 11) and 21 for even ones. Errors: unknown parameter, not NAME=LO:HI[:N],
 * bounds outside the parameter's domain (> 0 on a log scale), LO = HI, N outside 2..100000. */
int fiv_sweep_parse(fiv_sweep_t *s, const char *text, fiv_err_t *err);
/* Value k of the sweep (k = 0 and steps - 1 give lo and hi exactly). */
double fiv_sweep_value(const fiv_sweep_t *s, long k);

#ifdef __cplusplus
}
#endif

#endif
