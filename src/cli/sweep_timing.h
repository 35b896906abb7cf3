/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where a rank of fiv sweep spends its time (FIV_SWEEP_TIMING=1 in the environment; off by default):
 * wall and CPU seconds (getrusage: every thread of the process) per phase, one stderr line per rank at
 * the end. CPU beside wall because the machine may be shared: a phase whose wall grows while its CPU
 * does not was waiting (for a core, or for another rank), not working. */
#ifndef FIV_CLI_SWEEP_TIMING_H
#define FIV_CLI_SWEEP_TIMING_H

typedef enum {
    SWEEP_PHASE_START,   /* MPI_Init, options, the --out folder */
    SWEEP_PHASE_PLAN,    /* the model, the design, the centre model's roots */
    SWEEP_PHASE_DZ,      /* their dz/dtheta: this rank's block of the families, then all blocks exchanged */
    SWEEP_PHASE_CKPT,    /* the checkpoint folder: made, read (--resume), opened */
    SWEEP_PHASE_SAMPLES, /* this rank's block of samples */
    SWEEP_PHASE_WAIT,    /* until every rank has its block (the slowest rank's lead) */
    SWEEP_PHASE_GATHER,  /* records sent to rank 0, or received and assembled into the files' bytes */
    SWEEP_PHASE_WRITE,   /* the files, charts and checkpoints committed to --out, or stdout */
    SWEEP_PHASE_END,     /* the last agreement between ranks, cleanup, MPI_Finalize */
    SWEEP_PHASES
} sweep_phase_t;

typedef struct {
    int on;
    int threads;                        /* OpenMP threads of this rank's samples, for the report */
    double wall0, cpu0;                 /* at the last lap */
    double wall[SWEEP_PHASES], cpu[SWEEP_PHASES];
} sweep_timing_t;

/* Starts the clock; on when FIV_SWEEP_TIMING is set to anything but "" or "0". */
void sweep_timing_start(sweep_timing_t *t);
/* The time since the last lap, charged to phase ph. */
void sweep_timing_lap(sweep_timing_t *t, sweep_phase_t ph);
/* "fiv sweep timing: rank R of P (T threads): start W s wall C s cpu, plan ...", when on. */
void sweep_timing_report(const sweep_timing_t *t, int rank, int size);

#endif
