/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Start points from a Newton polygon, for the evaluators on coefficients (start_points.c). */
#ifndef FIV_START_POINTS_H
#define FIV_START_POINTS_H

/* Start points from the Newton polygon (upper convex hull of (k, log2|c_k|)): for each hull edge
 * from i to j, j - i points on the circle of radius 2^((l_i - l_j)/(j - i)). Each point is given as
 * log2 of its modulus and its angle, so radii beyond double's range are fine. Returns FIV_OK or
 * FIV_ENOMEM. */
int fiv_start_points(double *log2r, double *angle, const double *log2c, long n);

#endif
