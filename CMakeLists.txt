# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(fiv VERSION 0.1.0
        DESCRIPTION "Certified roots of the characteristic polynomials of friction-coupled systems"
        LANGUAGES C)

# Everything below is relative to this project (PROJECT_SOURCE_DIR, PROJECT_BINARY_DIR), so that fiv
# builds alone or inside another project through add_subdirectory().
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FIV_WERROR "Treat warnings as errors" OFF)
option(FIV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIV_BENCH "Build the benchmarks in bench/ (links the peers when installed)" OFF)
option(FIV_STATIC_MP "Link the fiv program with the static GMP, MPFR and MPC when installed" ON)
option(FIV_STATIC_PROGRAM "Link the fiv program as one static executable (C library, GSL, OpenMP, GMP, MPFR, MPC) when their archives are installed and neither sanitizers nor MPI are on" ON)
option(FIV_BUILD_TESTS "Build the tests (ctest); on by default only when fiv is the top-level project"
       ${PROJECT_IS_TOP_LEVEL})
option(FIV_INSTALL "Install rules for the headers, the libraries, the program, fiv.pc and the CMake package" ON)
option(FIV_MPI "fiv sweep on MPI ranks (mpirun -n P fiv sweep ...): Debian's libopenmpi-dev" OFF)

add_compile_options(-Wall -Wextra)
if(FIV_WERROR)
  add_compile_options(-Werror)
endif()
if(FIV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The floating-point tier's error-free products want the processor's fused multiply-add (src/core/dd.h):
# added when this machine has one, since the build runs where fiv runs. No contraction of a*b+c
# anywhere else: the error-free transformations and the error bounds count every rounding.
include(CheckCSourceRuns)
check_c_source_runs("int main(void) { __builtin_cpu_init(); return !__builtin_cpu_supports(\"fma\"); }" FIV_HAVE_FMA)
if(FIV_HAVE_FMA)
  add_compile_options(-mfma)
endif()
add_compile_options(-ffp-contract=off)
# Aberth's correction sum (src/engine/aberth_sum.c) and the modal terms (src/eval/modal_terms.c) also in
# an AVX-512 form, taken at run time where the processor has it and the compiler can build it: never
# -march=native.
include(CheckCSourceCompiles)
check_c_source_compiles("__attribute__((target(\"avx512f\"))) static int f(int x) { return x + 1; }
int main(void) { return __builtin_cpu_supports(\"avx512f\") ? f(-1) : 0; }" FIV_HAVE_TARGET_AVX512)
if(FIV_HAVE_TARGET_AVX512)
  set_property(SOURCE src/engine/aberth_sum.c src/eval/modal_terms.c APPEND PROPERTY COMPILE_DEFINITIONS
               FIV_HAVE_TARGET_AVX512)
endif()
# GCC 12's straight-line vectorizer turns complex products (a*b - c*d, a*d + c*b) into vfmaddsub, one
# rounding for two, despite -ffp-contract=off: the double modal sums' bits then hung on its choices and
# differed from their vector terms' (src/eval/modal_terms.c; test_modal_terms compares them bit for bit).
# modal_terms.c's own scalar form (a block's tail) has the same shapes; its vectors are explicit types.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE src/eval/modal.c src/eval/modal_terms.c APPEND PROPERTY COMPILE_OPTIONS -fno-tree-slp-vectorize)
endif()
# POSIX for getline, strdup, mkstemp, rename; the code itself is C11.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
include(GNUInstallDirs)

# Dependencies: each must be found, or configuration stops naming the Debian package to install.
include(${PROJECT_SOURCE_DIR}/cmake/fivDependencies.cmake)
fiv_find_dependencies(FIV_MISSING)
if(FIV_MISSING)
  message(FATAL_ERROR "fiv needs the Debian packages ${FIV_MISSING} (apt-get install ${FIV_MISSING})")
endif()
set(FIV_WITH_OPENMP ${OpenMP_C_FOUND})

# The version macros, generated from project() above.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/fiv/version.h @ONLY)

# Table 1 compiled into the library, so fiv works from any folder.
set(FIV_TABLE1 ${PROJECT_SOURCE_DIR}/data/butlin_woodhouse_table1.csv)
set(FIV_TABLE1_C ${PROJECT_BINARY_DIR}/generated/table1_data.c)
add_custom_command(
  OUTPUT ${FIV_TABLE1_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${FIV_TABLE1} -DOUT=${FIV_TABLE1_C} -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${FIV_TABLE1} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding data/butlin_woodhouse_table1.csv")

# libfiv: the sources compiled once, position-independent, for both the static and the shared library
# (-fno-semantic-interposition: calls inside the library stay direct, as in a static build).
# src/ has one folder per layer, bottom-up as the data flow: core, model, poly, eval, engine, certify,
# solve, experiments, sweep, plain (the library); output, study, cli (the program). Internal headers are found
# by bare name inside the library and by the tests that check internals (FIV_INTERNAL_INCLUDES).
set(FIV_LIB_LAYERS core model poly eval engine certify solve experiments sweep plain)
set(FIV_LIB_SOURCES "")
set(FIV_INTERNAL_INCLUDES "")
foreach(layer ${FIV_LIB_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.c)
  list(APPEND FIV_LIB_SOURCES ${layer_sources})
  list(APPEND FIV_INTERNAL_INCLUDES ${PROJECT_SOURCE_DIR}/src/${layer})
endforeach()
add_library(fiv_objects OBJECT ${FIV_LIB_SOURCES} ${FIV_TABLE1_C})
target_include_directories(fiv_objects PRIVATE ${FIV_INTERNAL_INCLUDES})
set_target_properties(fiv_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(fiv_objects PRIVATE -fno-semantic-interposition)
set(FIV_PUBLIC_INCLUDES $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_include_directories(fiv_objects PUBLIC ${FIV_PUBLIC_INCLUDES})
# The public headers use GMP, MPFR and MPC types; GSL and OpenMP are the library's own business.
set(FIV_PUBLIC_DEPS fiv::mpc fiv::mpfr fiv::gmp)
set(FIV_PRIVATE_DEPS GSL::gsl m)
if(OpenMP_C_FOUND)
  list(APPEND FIV_PRIVATE_DEPS OpenMP::OpenMP_C)
endif()
target_link_libraries(fiv_objects PUBLIC ${FIV_PUBLIC_DEPS} PRIVATE ${FIV_PRIVATE_DEPS})

# fivlib: libfiv.a (tests, bench and the program link it); fivshared: libfiv.so.MAJOR. A static
# library's private dependencies are still linked by its users ($<LINK_ONLY:...>), -fopenmp included.
add_library(fivlib STATIC $<TARGET_OBJECTS:fiv_objects>)
add_library(fivshared SHARED $<TARGET_OBJECTS:fiv_objects>)
set_target_properties(fivlib PROPERTIES OUTPUT_NAME fiv EXPORT_NAME fiv_static)
set_target_properties(fivshared PROPERTIES OUTPUT_NAME fiv EXPORT_NAME fiv VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR})
foreach(lib fivlib fivshared)
  target_include_directories(${lib} PUBLIC ${FIV_PUBLIC_INCLUDES} $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${lib} PUBLIC ${FIV_PUBLIC_DEPS} PRIVATE ${FIV_PRIVATE_DEPS})
endforeach()
add_library(fiv::fiv ALIAS fivshared)
add_library(fiv::fiv_static ALIAS fivlib)

set(FIV_PROGRAM_LAYERS output study cli)
set(FIV_CLI_SOURCES "")
foreach(layer ${FIV_PROGRAM_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.c)
  list(APPEND FIV_CLI_SOURCES ${layer_sources})
endforeach()
add_executable(fiv ${FIV_CLI_SOURCES})
foreach(layer ${FIV_PROGRAM_LAYERS})
  target_include_directories(fiv PRIVATE ${PROJECT_SOURCE_DIR}/src/${layer})
endforeach()
set_target_properties(fiv PROPERTIES EXPORT_NAME fiv_program)
include(${PROJECT_SOURCE_DIR}/cmake/static_program.cmake)
fiv_static_program_ok(FIV_PROGRAM_STATIC)
if(FIV_PROGRAM_STATIC)
  # fivlib's usage requirements without its link line (whose shared GSL and libgomp a -static link refuses)
  add_dependencies(fiv fivlib)
  target_include_directories(fiv PRIVATE $<TARGET_PROPERTY:fivlib,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(fiv PRIVATE $<TARGET_FILE:fivlib> ${FIV_STATIC_ARCHIVES} m)
  target_link_options(fiv PRIVATE -static ${OpenMP_C_FLAGS})
else()
  target_link_libraries(fiv PRIVATE fivlib)
endif()
if(FIV_MPI) # only src/cli/sweep_ranks.c speaks MPI; the library never does
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(fiv PRIVATE MPI::MPI_C)
  target_compile_definitions(fiv PRIVATE FIV_MPI)
endif()
# The program links GMP, MPFR and MPC statically when their archives are there (Debian's -dev packages
# ship them): the shared MPFR reaches its thread-local state through __tls_get_addr on every operation,
# the static one by a plain TLS access (bench/ measures what that is worth). Placed before fivlib's own
# -lmpc -lmpfr -lgmp, the archives resolve every reference. The library and the tests keep the shared
# ones.
if(FIV_STATIC_MP AND NOT FIV_PROGRAM_STATIC)
  find_library(GMP_STATIC libgmp.a)
  find_library(MPFR_STATIC libmpfr.a)
  find_library(MPC_STATIC libmpc.a)
  if(GMP_STATIC AND MPFR_STATIC AND MPC_STATIC)
    target_link_libraries(fiv PRIVATE ${MPC_STATIC} ${MPFR_STATIC} ${GMP_STATIC})
  endif()
endif()

find_package(Threads REQUIRED)
target_link_libraries(fiv PRIVATE Threads::Threads) # the progress clock (src/cli/progress.c)

# The man page fiv(1), made by help2man from the program's own --help-all (so from the option tables that
# parse the options) and doc/fiv.h2m (EXAMPLES, FILES, ENVIRONMENT, SEE ALSO), into doc/fiv.1 of the
# build (cmake/man_page.cmake); the install hook (cmake/install.cmake) installs it.
find_program(FIV_HELP2MAN help2man)
if(FIV_HELP2MAN)
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/doc/fiv.1
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/doc
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${FIV_HELP2MAN} -DFIV=$<TARGET_FILE:fiv>
            -DINCLUDE=${PROJECT_SOURCE_DIR}/doc/fiv.h2m -DVERSION=${PROJECT_VERSION}
            "-DNAME=certified roots of the characteristic polynomials of friction-coupled systems"
            -DOUT=${PROJECT_BINARY_DIR}/doc/fiv.1 -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS fiv ${PROJECT_SOURCE_DIR}/doc/fiv.h2m ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Writing the man page fiv(1) with help2man")
  add_custom_target(fiv_man ALL DEPENDS ${PROJECT_BINARY_DIR}/doc/fiv.1)
else()
  message(STATUS "help2man not found: no man page fiv(1) (apt-get install help2man)")
endif()

if(FIV_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)
endif()
# The Python module fiv (python/), when Python's headers and NumPy are found.
option(FIV_PYTHON "Build the Python module fiv when python3-dev and python3-numpy are installed" ${PROJECT_IS_TOP_LEVEL})
set(FIV_WITH_PYTHON OFF)
if(FIV_PYTHON)
  add_subdirectory(python)
endif()
if(FIV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FIV_BENCH)
  add_subdirectory(bench)
endif()

# fiv --version lists the optional parts built in (src/cli/help.c): OpenMP in libfiv, MPI in the program
# (FIV_MPI), the Python module (FIV_WITH_PYTHON, set true where CMake builds it; so this stays last).
if(OpenMP_C_FOUND)
  target_compile_definitions(fiv PRIVATE FIV_PART_OPENMP="${OpenMP_C_VERSION}")
endif()
if(FIV_MPI)
  target_compile_definitions(fiv PRIVATE FIV_PART_MPI="${MPI_C_VERSION}")
endif()
if(FIV_WITH_PYTHON)
  target_compile_definitions(fiv PRIVATE FIV_PART_PYTHON)
endif()
