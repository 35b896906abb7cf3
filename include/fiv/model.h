/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal model of doc/model.md: uncoupled pin and disc modes at the contact point (Table 1),
 * a selection of them, and the contact parameters. */
#ifndef FIV_MODEL_H
#define FIV_MODEL_H

#include <stddef.h>
#include "fiv/contact.h" /* fiv_contact_t, fiv_func_t */
#include "fiv/error.h"
#include "fiv/num.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A mode's subsystem: the pin, the disc, or another body the table names (a pad, a caliper). The model
 * sums every mode alike; the name matters only where the paper's conventions do: the paper's order of
 * mode names (the pin's modes first, then the others, fiv_selection_names) and the mode the study
 * varies in a local model (the first that is not the pin's). */
typedef enum { FIV_PIN = 0, FIV_DISC = 1, FIV_OTHER = 2 } fiv_subsystem_t;

#define FIV_SUBSYSTEM_NAME_MAX 15 /* the longest subsystem name */

typedef struct {
    fiv_subsystem_t sub;
    char subsystem[FIV_SUBSYSTEM_NAME_MAX + 1]; /* as the table names it, lower-case: "pin", "disc", "pad" */
    int number;          /* the mode's number within its subsystem: pin 2 -> 2 */
    char name[32];       /* subsystem and number, "pin2", "disc5", "pad1": the spelling of --modes */
    fiv_num_t f_hz;      /* natural frequency, Hz, > 0 */
    fiv_num_t a11, a12, a22; /* modal products at the contact, 1/kg */
    fiv_num_t zeta;      /* modal damping factor, >= 0 */
    int has_zeta;        /* zeta came from the table's own column (it overrides --zeta) */
    size_t line;         /* the line of the table it was read from (0: not read from a table) */
} fiv_mode_t;

typedef struct {
    fiv_mode_t *modes;   /* owned; in table order */
    size_t n;
} fiv_table_t;

typedef struct {
    fiv_table_t table;   /* the selected modes, each with its zeta resolved */
    fiv_contact_t c;
    /* p_E1 as doc/model.md writes it, E1 P^2 (0, the default), or reduced (1): E1 P Q with Q the product
     * over the modes that keep a double pole in E1 (a11 a22 != a12^2 exactly); see charpoly.h. */
    int reduced_poles;
} fiv_model_t;

/* The paper's Table 1, compiled into the program (data/butlin_woodhouse_table1.csv). */
extern const char fiv_table1_csv[];
extern const char fiv_table1_name[]; /* name used in messages: "data/butlin_woodhouse_table1.csv" */

/* Parses a modal CSV held in memory. `name` is used in messages ("NAME:LINE:COL: ...").
 * Format: a UTF-8 byte order mark skipped (UTF-16 and UTF-32 text refused, naming its mark);
 * '#' comment lines and blank lines ignored; a header line naming the columns in any order;
 * required columns subsystem, mode, freq_hz, a11, a12, a22; optional zeta; others ignored; column names
 * in any case ("Subsystem", "FREQ_HZ"). A subsystem is any name of at most FIV_SUBSYSTEM_NAME_MAX
 * letters, digits or '_', starting with a letter and not ending with a digit (the mode's name adds its
 * number), taken in lower case: "pin" and "disc" are the paper's, any other (a pad) is FIV_OTHER.
 * Errors (FIV_EINPUT, one line naming file, line and column): not a number, NaN, frequency <= 0,
 * negative zeta, duplicate mode, a subsystem that is no such name, bad mode number, wrong field count,
 * missing column (saying so when the header is split by ';' or tabs, not commas), duplicate column,
 * empty table. */
int fiv_table_parse(fiv_table_t *t, const char *text, size_t len, const char *name, fiv_err_t *err);

/* Reads and parses a file (path "-": standard input, named "<stdin>" in messages). A file that cannot
 * be read is FIV_EINPUT naming the file. */
int fiv_table_read(fiv_table_t *t, const char *path, fiv_err_t *err);

/* Modal products no mode can have, beyond the rounding of the table's printed digits (each value
 * taken within half a unit of its last digit): a11 < 0, a22 < 0, or a12^2 > a11 a22 (the products of
 * one mode shape, or of degenerate modes summed, make a positive semidefinite matrix). 1 with what is
 * wrong in why (e.g. "a12^2 = 4 > a11 a22 = 3.684"), 0 when the row is possible. A warning, not an
 * error: the solver takes any numbers. */
int fiv_mode_impossible(const fiv_mode_t *m, char *why, size_t size);

/* The compiled-in Table 1. */
int fiv_table_default(fiv_table_t *t, fiv_err_t *err);

/* Frees a table (from parse, read, default, select or copy); copy makes dst an independent copy of src. */
void fiv_table_clear(fiv_table_t *t);
int fiv_table_copy(fiv_table_t *dst, const fiv_table_t *src);

/* Keeps the modes named in `list` ("pin2,pin3,disc5"; NULL or "" keeps all) whose frequency lies in
 * [fmin, fmax] (pass -INFINITY / INFINITY for no bound). Result in ascending frequency order.
 * Unknown or repeated names, and a selection that leaves no mode, are FIV_EINPUT. */
int fiv_table_select(fiv_table_t *out, const fiv_table_t *in, const char *list, double fmin,
                     double fmax, fiv_err_t *err);

/* Default contact parameters of doc/model.md: mu 0.5, kn = kt = inf, epsN0 0, zeta 0.005. */
void fiv_contact_default(fiv_contact_t *c);

/* The most modes a model may have: E1 of N modes has degree 4N + 1, and the solver's work grows as the
 * square of the degree. */
#define FIV_MODES_MAX 2500

/* Builds a model: copies the table and gives every mode without its own zeta the uniform c->zeta.
 * Checks the contact parameters against their domains (params.h: kn, kt > 0 or inf, epsN0 >= 0,
 * zeta >= 0, mu finite) and the number of modes (1 to FIV_MODES_MAX). */
int fiv_model_init(fiv_model_t *m, const fiv_table_t *t, const fiv_contact_t *c, fiv_err_t *err);
void fiv_model_clear(fiv_model_t *m);

/* "D", "E1", "E2": a characteristic function's name, and its parsing (FIV_EINPUT for any other text). */
const char *fiv_func_name(fiv_func_t f);
int fiv_func_parse(fiv_func_t *f, const char *text, fiv_err_t *err);

#ifdef __cplusplus
}
#endif

#endif
