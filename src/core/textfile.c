/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "textfile.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int why_set(char *why, size_t size, int code, const char *what, int errnum)
{
    if (errnum) snprintf(why, size, "%s: %s", what, strerror(errnum));
    else snprintf(why, size, "%s", what);
    return code;
}

static int too_large(char *why, size_t size, size_t max)
{
    snprintf(why, size, "larger than %zu MiB", max >> 20);
    return FIV_EINPUT;
}

int fiv_text_read(fiv_text_t *t, const char *path, size_t max, char *why, size_t why_size)
{
    int from_stdin = strcmp(path, "-") == 0;
    t->buf = NULL;
    t->len = 0;
    t->name = from_stdin ? FIV_STDIN_NAME : path;
    FILE *f = from_stdin ? stdin : fopen(path, "rb");
    if (!f) return why_set(why, why_size, FIV_EINPUT, "cannot open", errno);
    /* A huge regular file is refused before a pointless read; the check while reading covers pipes. */
    struct stat st;
    int rc = FIV_OK;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && (unsigned long long)st.st_size > max)
        rc = too_large(why, why_size, max);
    size_t cap = 0, n = 0;
    char *b = NULL;
    while (rc == FIV_OK) {
        if (n == cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            if (ncap > max + 1) ncap = max + 1; /* one byte more than allowed tells "too large" */
            char *nb = ncap > cap ? realloc(b, ncap) : NULL;
            if (!nb) {
                rc = why_set(why, why_size, FIV_ENOMEM, "out of memory", 0);
                break;
            }
            b = nb;
            cap = ncap;
        }
        size_t got = fread(b + n, 1, cap - n, f);
        n += got;
        if (n > max) rc = too_large(why, why_size, max);
        else if (got == 0 && ferror(f)) rc = why_set(why, why_size, FIV_EINPUT, "cannot read", errno);
        else if (got == 0) break;
    }
    if (!from_stdin) fclose(f);
    if (rc) {
        free(b);
        return rc;
    }
    t->buf = b;
    t->len = n;
    return FIV_OK;
}

void fiv_text_free(fiv_text_t *t)
{
    free(t->buf);
    t->buf = NULL;
    t->len = 0;
}

int fiv_text_bom(const char *s, size_t len, size_t *skip, char *why, size_t why_size)
{
    static const struct { const char *bytes; size_t n; const char *what; } marks[] = {
        {"\x00\x00\xFE\xFF", 4, "UTF-32 (big-endian)"}, {"\xFF\xFE\x00\x00", 4, "UTF-32 (little-endian)"},
        {"\xFE\xFF", 2, "UTF-16 (big-endian)"},         {"\xFF\xFE", 2, "UTF-16 (little-endian)"}};
    *skip = 0;
    if (len >= 3 && !memcmp(s, "\xEF\xBB\xBF", 3)) {
        *skip = 3;
        return FIV_OK;
    }
    for (size_t k = 0; k < sizeof marks / sizeof *marks; k++)
        if (len >= marks[k].n && !memcmp(s, marks[k].bytes, marks[k].n)) {
            snprintf(why, why_size, "the text is %s, as its byte order mark says: save it as UTF-8 or ASCII",
                     marks[k].what);
            return FIV_EINPUT;
        }
    return FIV_OK;
}

static size_t blanks(const char *s, size_t i, size_t e)
{
    while (i < e && isspace((unsigned char)s[i])) i++;
    return i;
}

int fiv_text_paren_pair(const char *s, size_t b, size_t e, size_t f[4])
{
    size_t i = blanks(s, b, e);
    if (i >= e || s[i] != '(') return 0;
    f[0] = i = blanks(s, i + 1, e);
    while (i < e && !isspace((unsigned char)s[i]) && s[i] != ',') i++;
    f[1] = i;
    i = blanks(s, i, e);
    if (i >= e || s[i] != ',') return 0;
    f[2] = i = blanks(s, i + 1, e);
    while (i < e && !isspace((unsigned char)s[i]) && s[i] != ')') i++;
    f[3] = i;
    i = blanks(s, i, e);
    if (i >= e || s[i] != ')') return 0;
    return f[1] > f[0] && f[3] > f[2] && blanks(s, i + 1, e) == e;
}
