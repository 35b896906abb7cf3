/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parts of fiv study for what the paper discusses beyond its figures (E2, eq. 16, the mode sets of
 * sections 4.1-4.2, the high-frequency reduction with kn and epsN0, the wider epsN0 locus, every
 * single-mode model, Table 1's disc rows as doublets), one file each, and the pieces they share. */
#ifndef FIV_STUDY_PARTS_H
#define FIV_STUDY_PARTS_H

#include "study_util.h"

void study_part_e2(study_t *s);           /* E2's loci and reduced models (study_e2.c) */
void study_part_significance(study_t *s); /* eq. 16 against eq. 15 (study_significance.c) */
void study_part_modesets(study_t *s);     /* single modes, section 4.1's steps, kn = 4e6 (study_modesets.c) */
void study_part_highfreq(study_t *s);     /* reduction with kn and epsN0 (study_highfreq.c) */
void study_part_doublets(study_t *s);     /* disc rows split into rank-one modes (study_doublets.c) */

/* Discs gathered from several clouds, each kept to its own band, for one superimposed chart. */
typedef struct {
    double complex *z;
    double *radius;
    fiv_root_status_t *status;
    long n;
} study_discs_t;

/* Appends the positive-frequency roots of c inside [lo, hi] Hz; FIV_ENOMEM (d unchanged) or FIV_OK. */
int study_discs_add(study_discs_t *d, const fiv_cloud_t *c, double lo, double hi);
void study_discs_free(study_discs_t *d);
/* Writes both sets (study_write_discs, certified to digits) and draws them: global (the reference) circles, local dots, proven-unstable
 * discs marked; the x range from lo to hi Hz, widened to every unstable root. */
void study_discs_chart(study_t *s, const char *stem, const study_discs_t *global, const study_discs_t *local,
                       double lo, double hi, const char *title, const char *caption, const char *global_name,
                       const char *local_name, long digits);

#endif
