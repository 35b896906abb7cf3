# SPDX-License-Identifier: GPL-3.0-or-later
# A project that builds fiv inside its own build with add_subdirectory() (tests/install_consumers.sh):
#   cmake -S tests/install/parent -B B -DFIV_SOURCE=fiv's source folder
cmake_minimum_required(VERSION 3.25)
project(fiv_parent C)
add_subdirectory(${FIV_SOURCE} fiv)
if(TARGET test_roots OR TARGET fivtestutil)
  message(FATAL_ERROR "fiv's tests are built inside a parent project (FIV_BUILD_TESTS should default to OFF)")
endif()
add_executable(solve_model ${FIV_SOURCE}/examples/solve_model.c)
target_link_libraries(solve_model PRIVATE fiv::fiv m)
