/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sample as one line of text (sweep.h): what the final CSV files are assembled from, and what a
 * checkpoint keeps. Numbers in C99 hexadecimal (exact), each row's printed CSV text as it will appear:
 *     K FAILED N {FAMILY STABILITY UNCERTIFIED VERDICT GLO GHI FLO FHI ROW}*N #CHECKSUM\n
 * The checksum (FNV-1a of everything before " #") tells an intact line from a torn or damaged one. */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_internal.h"

int fiv_sweep_record_format(char **line, size_t *len, const fiv_sweep_sample_t *s, fiv_err_t *err)
{
    *line = NULL;
    *len = 0;
    FILE *f = open_memstream(line, len);
    if (!f) return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory writing sample %ld", s->sample);
    fprintf(f, "%ld %d %ld", s->sample, s->failed, s->n);
    for (long i = 0; i < s->n; i++) {
        const fiv_sweep_root_t *x = &s->roots[i];
        fprintf(f, " %ld %d %d %d %a %a %a %a %s", x->family, (int)x->stability, x->uncertified, (int)x->verdict,
                x->growth_lo, x->growth_hi, x->freq_lo, x->freq_hi, x->row);
    }
    int bad = fflush(f) || ferror(f);
    if (!bad) fprintf(f, " #%016llx\n", fiv_sweep_hash(FIV_SWEEP_HASH_INIT, *line, *len));
    bad |= ferror(f);
    if (fclose(f) || bad) {
        free(*line);
        *line = NULL;
        return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory writing sample %ld", s->sample);
    }
    return FIV_OK;
}

long fiv_sweep_record_index(const char *line)
{
    char *end;
    errno = 0;
    long k = strtol(line, &end, 10);
    return end == line || *end != ' ' || errno || k < 0 ? -1 : k;
}

/* The next space-separated token of *p (advanced past it and one space); NULL at the end. */
static const char *token(const char **p, const char *end, size_t *n)
{
    const char *a = *p, *b = a;
    while (b < end && *b != ' ') b++;
    if (b == a) return NULL;
    *n = (size_t)(b - a);
    *p = b < end ? b + 1 : b;
    return a;
}

static int get_long(long *v, const char **p, const char *end, long lo, long hi)
{
    size_t n;
    const char *t = token(p, end, &n);
    char buf[32], *e;
    if (!t || n >= sizeof buf) return -1;
    memcpy(buf, t, n), buf[n] = 0;
    errno = 0;
    *v = strtol(buf, &e, 10);
    return *e || errno || *v < lo || *v > hi ? -1 : 0;
}

static int get_double(double *v, const char **p, const char *end)
{
    size_t n;
    const char *t = token(p, end, &n);
    char buf[48], *e;
    if (!t || n >= sizeof buf) return -1;
    memcpy(buf, t, n), buf[n] = 0;
    *v = strtod(buf, &e);
    return *e ? -1 : 0;
}

int fiv_sweep_record_parse(fiv_sweep_sample_t *s, const char *line, size_t len, long samples)
{
    memset(s, 0, sizeof *s);
    if (len < 20 || line[len - 1] != '\n' || memcmp(line + len - 19, " #", 2)) return -1;
    size_t body = len - 19;
    char hex[17];
    memcpy(hex, line + body + 2, 16), hex[16] = 0;
    char *e;
    unsigned long long sum = strtoull(hex, &e, 16);
    if (*e || sum != fiv_sweep_hash(FIV_SWEEP_HASH_INIT, line, body)) return -1;
    const char *p = line, *end = line + body;
    long k, failed, n;
    if (get_long(&k, &p, end, 0, samples - 1) || get_long(&failed, &p, end, 0, 1) ||
        get_long(&n, &p, end, 0, (long)(body / 10)))
        return -1;
    s->sample = k;
    s->failed = (int)failed;
    s->roots = calloc((size_t)(n + 1), sizeof(fiv_sweep_root_t));
    if (!s->roots) return FIV_ENOMEM;
    for (long i = 0; i < n; i++, s->n++) {
        fiv_sweep_root_t *x = &s->roots[i];
        long fam, stab, unc, ver;
        size_t rn;
        const char *row;
        if (get_long(&fam, &p, end, -1, 1L << 40) || get_long(&stab, &p, end, 0, 2) || get_long(&unc, &p, end, 0, 1) ||
            get_long(&ver, &p, end, 0, 3) || get_double(&x->growth_lo, &p, end) || get_double(&x->growth_hi, &p, end) ||
            get_double(&x->freq_lo, &p, end) || get_double(&x->freq_hi, &p, end) || !(row = token(&p, end, &rn))) {
            fiv_sweep_sample_clear(s);
            return -1;
        }
        x->family = fam, x->stability = (fiv_stability_t)stab, x->uncertified = (int)unc;
        x->verdict = (fiv_verdict_t)ver;
        if (!(x->row = malloc(rn + 1))) {
            fiv_sweep_sample_clear(s);
            return FIV_ENOMEM;
        }
        memcpy(x->row, row, rn), x->row[rn] = 0;
    }
    if (p != end) {
        fiv_sweep_sample_clear(s);
        return -1;
    }
    return FIV_OK;
}
