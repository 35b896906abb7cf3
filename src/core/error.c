/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/error.h"

#include <stdio.h>

int fiv_err_set(fiv_err_t *err, int code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        /* A message is one line whatever text it quotes (a file's bytes, an argument): control
         * characters (a newline, an escape sequence) become '?'. */
        for (char *c = err->msg; *c; c++)
            if ((unsigned char)*c < 0x20 || *c == 0x7f) *c = '?';
    }
    return code;
}

const char *fiv_strerror(int rc)
{
    switch (rc) {
    case FIV_OK: return "success";
    case FIV_EINPUT: return "bad input or usage";
    case FIV_ENOMEM: return "out of memory or a stated size limit exceeded";
    case FIV_ENUM: return "a numerical limit was reached";
    case FIV_ECANCEL: return "cancelled by the caller";
    default: return "unknown error code";
    }
}
