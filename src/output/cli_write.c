/* SPDX-License-Identifier: GPL-3.0-or-later */
/* All of a buffer written, or the reason why not (cli_write.h). */
#include "cli_write.h"

#include <errno.h>
#include <unistd.h>

int cli_write_all(int fd, const void *buf, size_t n)
{
    const char *p = buf;
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return w < 0 ? errno : EIO;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}
