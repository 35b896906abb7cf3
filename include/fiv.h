/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv: certified roots of the characteristic polynomials of friction-coupled systems.
 * The umbrella header: every public header of libfiv, and the version (FIV_VERSION_MAJOR, _MINOR,
 * _PATCH, _STRING; fiv_version()). Link with `pkg-config --cflags --libs fiv`, or in CMake
 * find_package(fiv) and target_link_libraries(... fiv::fiv). Each header is usable from C++ too. */
#ifndef FIV_H
#define FIV_H

#include "fiv/version.h"
#include "fiv/ball.h"
#include "fiv/boundary.h"
#include "fiv/bounds.h"
#include "fiv/certify.h"
#include "fiv/constants.h"
#include "fiv/charpoly.h"
#include "fiv/cpoly.h"
#include "fiv/decimal.h"
#include "fiv/double_pipeline.h"
#include "fiv/error.h"
#include "fiv/eval_modal.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/fp.h"
#include "fiv/gsl_roots.h"
#include "fiv/locus.h"
#include "fiv/match.h"
#include "fiv/modal.h"
#include "fiv/model.h"
#include "fiv/mpoly.h"
#include "fiv/num.h"
#include "fiv/params.h"
#include "fiv/perturb.h"
#include "fiv/polyio.h"
#include "fiv/qpoly.h"
#include "fiv/reduce.h"
#include "fiv/roots.h"
#include "fiv/rootset.h"
#include "fiv/rootsfile.h"
#include "fiv/solve.h"
#include "fiv/sources.h"
#include "fiv/stability.h"
#include "fiv/study_cloud.h"
#include "fiv/sweep.h"
#include "fiv/verdict.h"

#endif
