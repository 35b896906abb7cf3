/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one checked write under every file the program writes (standard output, an --out folder's files):
 * the bottom of the output layer. */
#ifndef FIV_CLI_WRITE_H
#define FIV_CLI_WRITE_H

#include <stddef.h>

/* Writes all n bytes to fd (retrying short writes and EINTR). Returns 0, or the errno of the failure. */
int cli_write_all(int fd, const void *buf, size_t n);

#endif
