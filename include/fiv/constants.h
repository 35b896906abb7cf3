/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The numbers fiv writes in more than one place, written once: pi and 2 pi (a root s has frequency
 * Im s / 2 pi Hz; a mode of f Hz the pole pair of w = 2 pi f rad/s) and log2(10), the bits one decimal
 * digit takes. Each to more digits than a long double holds, so every conversion rounds them once. */
#ifndef FIV_CONSTANTS_H
#define FIV_CONSTANTS_H

#ifdef __cplusplus
extern "C" { /* macros only: nothing here has C linkage, but every header of fiv says it the same way */
#endif

#define FIV_PI 3.14159265358979323846264338327950288
#define FIV_TWO_PI 6.28318530717958647692528676655900577
#define FIV_LOG2_10 3.32192809488736234787031942948939018

#ifdef __cplusplus
}
#endif

#endif
