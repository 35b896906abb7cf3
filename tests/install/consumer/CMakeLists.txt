# SPDX-License-Identifier: GPL-3.0-or-later
# A project outside fiv that finds the installed package (tests/install_consumers.sh):
#   cmake -S tests/install/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX -DFIV_SOURCE=fiv's source folder
cmake_minimum_required(VERSION 3.25)
project(fiv_consumer C)
find_package(fiv 0.1 REQUIRED)
add_executable(solve_model ${FIV_SOURCE}/examples/solve_model.c)
target_link_libraries(solve_model PRIVATE fiv::fiv m)
add_executable(openmp_user_static ${FIV_SOURCE}/tests/install/openmp_user.c)
target_link_libraries(openmp_user_static PRIVATE fiv::fiv_static)
