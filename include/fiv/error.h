/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Error reporting shared by every fiv module.
 * Functions that can fail return an int status (FIV_OK or one of the codes below) and, on failure,
 * fill a caller-owned fiv_err_t with one line: "FILE:LINE:COL: what is wrong" where a location exists.
 * fiv_err_set keeps it one line: control characters in what it quotes are shown as '?'. */
#ifndef FIV_ERROR_H
#define FIV_ERROR_H

#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    FIV_OK = 0,
    FIV_EINPUT = 2,   /* bad input or usage: the caller exits with status 2 */
    FIV_ENOMEM = 3,   /* allocation failed or a stated size limit was exceeded */
    FIV_ENUM = 4,     /* a numerical limit was reached (reported, never silent) */
    FIV_ECANCEL = 5   /* the caller asked the work to stop (fiv_roots_opts_t.cancel): nothing returned */
};

typedef struct {
    char msg[512];
} fiv_err_t;

/* printf-style: sets err->msg (when err is not NULL) and returns code. */
int fiv_err_set(fiv_err_t *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* What a status code means, one short phrase ("bad input or usage", ...); "unknown error code" for a
 * code not listed above. The details of a failure are in the fiv_err_t the call filled. */
const char *fiv_strerror(int rc);

#ifdef __cplusplus
}
#endif

#endif
