/* --out DIR files and gnuplot charts (cli_files.h). */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_files.h"

int cli_write_file(const char *dir, const char *name, void (*write)(FILE *f, const void *ctx), const void *ctx,
                   fiv_err_t *err)
{
    if (mkdir(dir, 0777) && errno != EEXIST)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot create: %s", dir, strerror(errno));
    char tmp[4096], fin[4096];
    if ((size_t)snprintf(fin, sizeof fin, "%s/%s", dir, name) >= sizeof fin ||
        (size_t)snprintf(tmp, sizeof tmp, "%s/.%s.tmp", dir, name) >= sizeof tmp)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: path too long", dir);
    FILE *f = fopen(tmp, "w");
    if (!f) return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot write %s: %s", dir, name, strerror(errno));
    write(f, ctx);
    int bad = ferror(f);
    if (fclose(f) || bad || rename(tmp, fin)) {
        remove(tmp);
        return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot write %s", dir, name);
    }
    return FIV_OK;
}

int cli_gnuplot(const char *dir, const char *script, const char *who)
{
    /* the directory is quoted for the shell: refuse a quote in it rather than mis-quote */
    if (strchr(dir, '\'') || strchr(script, '\'')) {
        fprintf(stderr, "%s: --out path contains a quote: charts skipped\n", who);
        return 0;
    }
    char cmd[8400];
    snprintf(cmd, sizeof cmd, "command -v gnuplot >/dev/null 2>&1 && gnuplot '%s/%s' 2>/dev/null", dir, script);
    if (system(cmd) != 0) {
        fprintf(stderr, "%s: gnuplot not available or failed: charts skipped (data and %s kept)\n", who, script);
        return 0;
    }
    return 1;
}
