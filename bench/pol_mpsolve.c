/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An MPSolve .pol read as MPSolve reads it (pol_mpsolve.h): the text cut before its surplus numbers. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pol_mpsolve.h"

/* The line fiv_poly_read's refusal "PATH:LINE: N more numbers ..." names, or 0 when it is not that refusal. */
static long surplus_line(const fiv_err_t *err, const char *path)
{
    size_t n = strlen(path);
    if (strncmp(err->msg, path, n) || err->msg[n] != ':' || !strstr(err->msg, " more number")) return 0;
    char *end;
    long line = strtol(err->msg + n + 1, &end, 10);
    return *end == ':' ? line : 0;
}

int bench_pol_read_as_mpsolve(fiv_qpoly_t *q, const char *path, fiv_err_t *err, int *cut)
{
    *cut = 0;
    int rc = fiv_poly_read(q, path, err);
    long line = rc == FIV_EINPUT ? surplus_line(err, path) : 0;
    if (line < 2) return rc;
    FILE *f = fopen(path, "rb");
    if (!f) return rc;
    size_t cap = 1 << 16, len = 0;
    char *text = malloc(cap);
    for (size_t got = 1; text && got;) {
        if (len == cap) {
            char *more = realloc(text, cap * 2);
            if (!more) {
                free(text), text = NULL;
                break;
            }
            text = more, cap *= 2;
        }
        len += got = fread(text + len, 1, cap - len, f);
    }
    int failed = ferror(f);
    fclose(f);
    if (!text || failed) {
        free(text);
        return rc;
    }
    size_t at = 0; /* the start of the line of the first surplus number */
    for (long l = 1; l < line && at < len; at++) l += text[at] == '\n';
    fiv_err_t refusal = *err;
    int again = fiv_poly_parse(q, text, at, path, err);
    free(text);
    if (again) { /* the surplus starts inside a line: MPSolve's reading is not this text's; keep the refusal */
        *err = refusal;
        return rc;
    }
    *cut = 1;
    return FIV_OK;
}
