/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Replays the fuzzing inputs through the invariants of the fuzz targets (tests/fuzz/checks.c):
 * every file of tests/fuzz/regress/TARGET/ (inputs that once broke a reader, kept after the fix)
 * and of the seed corpus tests/fuzz/corpus/TARGET/. Runs with the normal build, any compiler;
 * under ./test.sh the sanitizers catch the memory errors the fuzzer found. */
#include "fuzz/checks.h"
#include "testutil.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static unsigned char *read_all(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0, got;
    unsigned char *b = malloc(cap);
    while (b && (got = fread(b + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            unsigned char *bigger = realloc(b, 2 * cap);
            if (!bigger) free(b);
            b = bigger;
            cap *= 2;
        }
    }
    fclose(f);
    *size = n;
    return b;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every regular file of FIV_SOURCE_DIR/tests/fuzz/KIND/TARGET through the target's check, in name
 * order; returns how many were replayed. */
static long replay(fiv_test_t *t, const char *kind, const char *target)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/tests/fuzz/%s/%s", FIV_SOURCE_DIR, kind, target);
    fiv_fuzz_check_fn check = fiv_fuzz_check_by_name(target);
    FIV_CHECK(t, check != NULL, "a check for target %s", target);
    DIR *d = opendir(dir);
    if (!d || !check) {
        if (d) closedir(d);
        return 0;
    }
    char **names = NULL;
    size_t n = 0, cap = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (e->d_name[0] == '.') continue;
        if (n == cap) {
            char **tmp = realloc(names, (cap = cap ? 2 * cap : 64) * sizeof *names);
            if (!tmp) break;
            names = tmp;
        }
        names[n++] = strdup(e->d_name);
    }
    closedir(d);
    if (n) qsort(names, n, sizeof *names, by_name);
    long replayed = 0;
    for (size_t i = 0; i < n; i++) {
        char path[2048];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
        size_t size = 0;
        unsigned char *data = read_all(path, &size);
        FIV_CHECK(t, data != NULL, "%s: readable", path);
        if (!data) continue;
        char why[1024] = "";
        int bad = check(data, size, why, sizeof why);
        FIV_CHECK(t, bad == 0, "%s/%s/%s: %s", kind, target, names[i], why);
        free(data);
        replayed++;
    }
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
    return replayed;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_fuzz_regress");
    static const char *const targets[] = {"table", "poly", "res", "num", "modes", "roots", "vary", "sweep", "plain"};
    long seeds = 0, regress = 0;
    for (size_t i = 0; i < sizeof targets / sizeof targets[0]; i++) {
        long s = replay(&t, "corpus", targets[i]), r = replay(&t, "regress", targets[i]);
        printf("  %-6s %3ld seeds, %3ld regression inputs\n", targets[i], s, r);
        FIV_CHECK(&t, s > 0, "target %s has a seed corpus", targets[i]);
        seeds += s;
        regress += r;
    }
    printf("  %ld seeds and %ld regression inputs replayed\n", seeds, regress);
    return fiv_test_end(&t);
}
