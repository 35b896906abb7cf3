# SPDX-License-Identifier: GPL-3.0-or-later
# fivbench: fiv against MPSolve, Arb and GSL (configure with -DFIV_BENCH=ON; ./bench/run.sh does it).
# Not part of ./test.sh. Each peer is optional: found here with find_path/find_library and compiled
# in through a macro; a missing one is skipped with a message, at configure time and in the run.
find_path(MPSOLVE_INCLUDE mps/mps.h)
find_library(MPSOLVE_LIBRARY mps)
find_path(ARB_INCLUDE NAMES acb_poly.h PATH_SUFFIXES flint arb)
find_library(ARB_LIBRARY NAMES flint-arb arb)
find_library(FLINT_LIBRARY flint)
find_package(Threads)

# libmps exports functions named like GNU MPC's (mpc_init2, mpc_clear, ...): MPSolve runs in a helper
# program of its own, fivbench-mpsolve, which links no fiv code; fivbench execs it beside itself.
set(FIV_BENCH_MPSOLVE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpsolve_main.c ${CMAKE_CURRENT_SOURCE_DIR}/peers_mpsolve.c)
file(GLOB FIV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(REMOVE_ITEM FIV_BENCH_SOURCES ${FIV_BENCH_MPSOLVE_SOURCES})
add_executable(fivbench ${FIV_BENCH_SOURCES})
# fivloop: one polynomial solved REPS times in one process, for A/B timing (tools/ab_suite.sh)
add_executable(fivloop ${CMAKE_CURRENT_SOURCE_DIR}/tools/solve_loop.c)
target_link_libraries(fivloop PRIVATE fivlib)
add_dependencies(fivbench fivloop)
# fivtrace: which roots of a model need MPFR, and what lies next to them (issue 29)
add_executable(fivtrace ${CMAKE_CURRENT_SOURCE_DIR}/tools/dense_trace.c)
target_link_libraries(fivtrace PRIVATE fivlib)
add_dependencies(fivbench fivtrace)
# runproc: one command as a whole process, wall, CPU and peak memory, under a limit (cli_runs.sh, goals.sh)
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/runproc.cmake)
add_dependencies(fivbench runproc)
target_link_libraries(fivbench PRIVATE fivlib)
target_compile_definitions(fivbench PRIVATE FIV_VERSION_STRING="${PROJECT_VERSION}"
                           FIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FIV_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

if(MPSOLVE_INCLUDE AND MPSOLVE_LIBRARY)
  message(STATUS "fivbench: MPSolve found: ${MPSOLVE_LIBRARY}")
  target_compile_definitions(fivbench PRIVATE BENCH_HAVE_MPSOLVE=1)
  add_executable(fivbench-mpsolve ${FIV_BENCH_MPSOLVE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/runner_child.c
                 ${CMAKE_CURRENT_SOURCE_DIR}/roots_store.c ${CMAKE_CURRENT_SOURCE_DIR}/polytext.c)
  target_compile_definitions(fivbench-mpsolve PRIVATE BENCH_HAVE_MPSOLVE=1)
  target_include_directories(fivbench-mpsolve PRIVATE ${MPSOLVE_INCLUDE})
  target_link_libraries(fivbench-mpsolve PRIVATE ${MPSOLVE_LIBRARY} fiv::mpfr Threads::Threads m) # fiv::mpfr brings GMP
  add_dependencies(fivbench fivbench-mpsolve)
else()
  message(STATUS "fivbench: MPSolve not found (Debian package libmps-dev): its rows are skipped")
endif()

if(ARB_INCLUDE AND ARB_LIBRARY AND FLINT_LIBRARY)
  message(STATUS "fivbench: Arb found: ${ARB_LIBRARY}")
  target_compile_definitions(fivbench PRIVATE BENCH_HAVE_ARB=1)
  target_include_directories(fivbench PRIVATE ${ARB_INCLUDE})
  target_link_libraries(fivbench PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY})
else()
  message(STATUS "fivbench: Arb not found (Debian package libflint-arb-dev): its rows are skipped")
endif()

find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(STATUS "fivbench: gnuplot not found (Debian package gnuplot-nox): charts will be skipped")
endif()

# disc_check: fiv's printed discs checked from outside by Arb (bench/check_discs.sh, tests/disc_check.sh)
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/disc_check.cmake)
if(TARGET disc_check)
  add_dependencies(fivbench disc_check)
endif()
