/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/version.h"

const char *fiv_version(void) { return FIV_VERSION_STRING; }
