#include "fiv/version.h"

const char *fiv_version(void) { return FIV_VERSION_STRING; }
