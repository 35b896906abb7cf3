# SPDX-License-Identifier: GPL-3.0-or-later
# Whether the fiv program can be one static executable, and the archives it then links.
# Why: a small polynomial's whole `fiv roots` run is a few milliseconds, and the dynamic loader's work for
# libgsl, libgslcblas and libgomp (mapping, relocations, page faults) was about 40 % of it: 4.0 ms against
# 2.3 ms static on MPSolve's lar1 (perf stat -r 80, 2026-12-25). The library (libfiv.a, libfiv.so), the
# tests' and bench's programs and the Python module keep the shared libraries.
# Not with sanitizers (ASan does not link statically), not with MPI (OpenMPI's launcher wants its shared
# libraries), and not with an OpenMP other than GCC's libgomp. glibc's static libgomp warns at link that
# dlopen (used only for offloading to accelerators, which fiv never asks for) needs the shared glibc.
# fiv_static_program_ok(OUT) sets OUT and FIV_STATIC_ARCHIVES (GSL, GMP, MPFR and MPC archives).
include_guard(GLOBAL)
include(CheckCSourceRuns)

function(fiv_static_program_ok out)
  set(${out} OFF PARENT_SCOPE)
  if(NOT FIV_STATIC_PROGRAM OR FIV_SANITIZE OR FIV_MPI OR NOT CMAKE_C_COMPILER_ID STREQUAL "GNU")
    return()
  endif()
  set(archives "")
  foreach(lib mpc mpfr gmp gsl gslcblas)
    find_library(FIV_${lib}_ARCHIVE lib${lib}.a)
    if(NOT FIV_${lib}_ARCHIVE)
      message(STATUS "fiv program linked dynamically: lib${lib}.a not found")
      return()
    endif()
    list(APPEND archives ${FIV_${lib}_ARCHIVE})
  endforeach()
  # -static must link and run a program that uses libgomp (OpenMP's archive is in GCC's own folder), MPC
  # and GSL from the archives found (so that they match the headers, and an old glibc's static threads
  # that link but fail at run time are caught)
  set(CMAKE_REQUIRED_FLAGS "-static ${OpenMP_C_FLAGS}")
  set(CMAKE_REQUIRED_INCLUDES ${GSL_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_LIBRARIES ${archives} m)
  set(CMAKE_REQUIRED_QUIET ON)
  check_c_source_runs("#include <omp.h>
#include <mpc.h>
#include <gsl/gsl_sf_bessel.h>
int main(void) { int n = 0;
#pragma omp parallel reduction(+ : n)
  n += 1;
  mpc_t z; mpc_init2(z, 64); mpc_set_ui(z, 1, MPC_RNDNN); int one = mpc_cmp_si(z, 1) == 0; mpc_clear(z);
  return n > 0 && one && gsl_sf_bessel_J0(0.0) == 1.0 ? 0 : 1; }" FIV_STATIC_PROGRAM_RUNS)
  if(NOT FIV_STATIC_PROGRAM_RUNS)
    message(STATUS "fiv program linked dynamically: a -static program with OpenMP, MPC and GSL does not link or run here")
    return()
  endif()
  set(FIV_STATIC_ARCHIVES ${archives} PARENT_SCOPE)
  set(${out} ON PARENT_SCOPE)
endfunction()
