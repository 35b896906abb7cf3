/* The --vary and --sweep strings (params.h). */
#include "fiv/params.h"

#include <math.h>
#include <string.h>

#include "fiv/num.h"

/* Splits "NAME=A:B[:C]" after the '=' into at most max parts of at most FIV_NUM_TEXT_MAX-1 bytes.
 * Returns the number of parts, or -1 when there are more than max or one is too long. */
static int split_values(const char *p, char part[][FIV_NUM_TEXT_MAX], int max)
{
    int n = 0;
    for (;;) {
        const char *c = strchr(p, ':');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        if (n == max || len >= FIV_NUM_TEXT_MAX) return -1;
        memcpy(part[n], p, len);
        part[n++][len] = '\0';
        if (!c) return n;
        p = c + 1;
    }
}

/* part as a strict finite decimal into *x; on failure a message naming the option and text. */
static int read_bound(double *x, const char *part, const char *opt, const char *text, fiv_err_t *err)
{
    fiv_num_t v;
    fiv_err_t e;
    if (fiv_num_parse(&v, part, &e))
        return fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': %s", opt, text, e.msg);
    *x = v.d;
    return FIV_OK;
}

int fiv_vary_parse(fiv_vary_t *v, const char *text, fiv_err_t *err)
{
    memset(v, 0, sizeof *v);
    const char *eq = strchr(text, '=');
    if (!eq || eq == text)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s' is not NAME=LO:HI (NAME mu, kn, kt, epsN0, zeta or f.MODE)",
                           text);
    size_t len = (size_t)(eq - text);
    if (len >= sizeof v->name)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s': parameter name longer than %zu characters", text,
                           sizeof v->name - 1);
    memcpy(v->name, text, len);
    v->name[len] = '\0';
    static const char *const names[] = {"mu", "kn", "kt", "epsN0", "zeta"};
    int known = strncmp(v->name, "f.", 2) == 0 && v->name[2];
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) known |= !strcmp(v->name, names[k]);
    if (!known)
        return fiv_err_set(err, FIV_EINPUT, "--vary: unknown parameter '%s' (mu, kn, kt, epsN0, zeta, f.MODE)", v->name);
    char part[3][FIV_NUM_TEXT_MAX];
    if (split_values(eq + 1, part, 2) != 2)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s' is not NAME=LO:HI", text);
    int rc = read_bound(&v->lo, part[0], "--vary", text, err);
    if (!rc) rc = read_bound(&v->hi, part[1], "--vary", text, err);
    if (rc) return rc;
    if (v->hi < v->lo) return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s': LO > HI", text);
    int positive = !strcmp(v->name, "kn") || !strcmp(v->name, "kt") || v->name[0] == 'f';
    if (positive && !(v->lo > 0))
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s': %s must stay > 0", text,
                           v->name[0] == 'f' ? "a frequency factor" : v->name);
    if (!positive && strcmp(v->name, "mu") && v->lo < 0)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s': %s must stay >= 0", text, v->name);
    return FIV_OK;
}

static const char *const SWEEP_NAMES[] = {"kn", "kt", "epsN0", "mu"};

int fiv_sweep_parse(fiv_sweep_t *s, const char *text, fiv_err_t *err)
{
    memset(s, 0, sizeof *s);
    const char *eq = strchr(text, '=');
    size_t k, nn = sizeof SWEEP_NAMES / sizeof *SWEEP_NAMES;
    if (!eq) return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s' is not NAME=LO:HI[:N] (NAME kn, kt, epsN0 or mu)", text);
    for (k = 0; k < nn; k++)
        if (strlen(SWEEP_NAMES[k]) == (size_t)(eq - text) && !strncmp(text, SWEEP_NAMES[k], (size_t)(eq - text))) break;
    if (k == nn)
        return fiv_err_set(err, FIV_EINPUT, "--sweep: unknown parameter '%.*s' (expected kn, kt, epsN0 or mu)",
                           (int)(eq - text < 40 ? eq - text : 40), text);
    strcpy(s->name, SWEEP_NAMES[k]);
    s->log = k < 3;
    char part[3][FIV_NUM_TEXT_MAX];
    int parts = split_values(eq + 1, part, 3);
    if (parts < 2) return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s' is not NAME=LO:HI[:N]", text);
    int rc = read_bound(&s->lo, part[0], "--sweep", text, err);
    if (!rc) rc = read_bound(&s->hi, part[1], "--sweep", text, err);
    if (rc) return rc;
    if (s->log && !(s->lo > 0 && s->hi > 0))
        return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': %s is swept on a log scale, its bounds must be > 0", text,
                           s->name);
    if (s->lo == s->hi) return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': LO = HI, nothing to sweep", text);
    if (parts == 3) {
        const char *d = part[2];
        long n = 0;
        size_t i = 0;
        for (; d[i] >= '0' && d[i] <= '9' && n <= 100000; i++) n = 10 * n + (d[i] - '0');
        if (i == 0 || d[i] || n < 2 || n > 100000)
            return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': N = '%s', expected an integer in 2..100000", text, d);
        s->steps = n;
    } else if (s->log) { /* 10 values per decade */
        double n = ceil(10 * fabs(log10(s->hi / s->lo)) - 1e-9) + 1;
        s->steps = n < 11 ? 11 : n > 100000 ? 100000 : (long)n;
    } else s->steps = 21;
    return FIV_OK;
}

double fiv_sweep_value(const fiv_sweep_t *s, long k)
{
    if (k <= 0) return s->lo;
    if (k >= s->steps - 1) return s->hi;
    double t = (double)k / (double)(s->steps - 1);
    if (s->log) {
        /* In logarithms: hi / lo can overflow or underflow (1e-300 to 1e300). exp(log(lo)) is not lo
         * exactly, so the value is kept within the bounds (a monotone clamp of a monotone function). */
        double x = exp(log(s->lo) + t * (log(s->hi) - log(s->lo)));
        double a = fmin(s->lo, s->hi), b = fmax(s->lo, s->hi);
        return x < a ? a : x > b ? b : x;
    }
    double width = s->hi - s->lo;
    /* -1e308:1e308 has no finite width; the two terms then have one sign each way and grow together */
    return isfinite(width) ? s->lo + t * width : (1 - t) * s->lo + t * s->hi;
}

int fiv_model_vary(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, fiv_err_t *err)
{
    fiv_contact_t c = src->c;
    int rc = fiv_model_init(dst, &src->table, &c, err);
    if (rc) return rc;
    dst->reduced_poles = src->reduced_poles;
    if (!strcmp(name, "mu")) fiv_num_from_double(&dst->c.mu, value);
    else if (!strcmp(name, "kn")) fiv_num_from_double(&dst->c.kn, value);
    else if (!strcmp(name, "kt")) fiv_num_from_double(&dst->c.kt, value);
    else if (!strcmp(name, "epsN0")) fiv_num_from_double(&dst->c.epsN0, value);
    else if (!strcmp(name, "zeta")) {
        for (size_t j = 0; j < dst->table.n; j++) fiv_num_from_double(&dst->table.modes[j].zeta, value);
    } else if (!strncmp(name, "f.", 2)) {
        size_t j;
        for (j = 0; j < dst->table.n; j++)
            if (!strcmp(dst->table.modes[j].name, name + 2)) break;
        if (j == dst->table.n) {
            fiv_model_clear(dst);
            return fiv_err_set(err, FIV_EINPUT, "--vary: no mode '%s' in the model", name + 2);
        }
        fiv_num_from_double(&dst->table.modes[j].f_hz, dst->table.modes[j].f_hz.d * value);
    } else {
        fiv_model_clear(dst);
        return fiv_err_set(err, FIV_EINPUT, "--vary: unknown parameter '%s'", name);
    }
    return FIV_OK;
}
