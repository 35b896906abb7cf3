cmake_minimum_required(VERSION 3.25)
project(fiv VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FIV_WERROR "Treat warnings as errors" OFF)
option(FIV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIV_BENCH "Build the benchmarks in bench/ (links the peers when installed)" OFF)
option(FIV_STATIC_MP "Link the fiv program with the static GMP, MPFR and MPC when installed" ON)

add_compile_options(-Wall -Wextra)
if(FIV_WERROR)
  add_compile_options(-Werror)
endif()
if(FIV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The floating-point tier's error-free products want the processor's fused multiply-add (src/dd.h):
# added when this machine has one, since the build runs where fiv runs. No contraction of a*b+c
# anywhere else: the error-free transformations and the error bounds count every rounding.
include(CheckCSourceRuns)
check_c_source_runs("int main(void) { __builtin_cpu_init(); return !__builtin_cpu_supports(\"fma\"); }" FIV_HAVE_FMA)
if(FIV_HAVE_FMA)
  add_compile_options(-mfma)
endif()
add_compile_options(-ffp-contract=off)
# POSIX for getline, strdup, mkstemp, rename; the code itself is C11.
add_compile_definitions(_POSIX_C_SOURCE=200809L)

# Dependencies: each must be found, or configuration stops naming the Debian package to install.
find_package(PkgConfig QUIET)
function(fiv_require var header lib package)
  find_path(${var}_INCLUDE ${header})
  find_library(${var}_LIBRARY ${lib})
  if(NOT ${var}_INCLUDE OR NOT ${var}_LIBRARY)
    message(FATAL_ERROR "fiv needs ${header} and lib${lib}: install the Debian package ${package} "
                        "(apt-get install ${package})")
  endif()
  set(${var}_INCLUDE ${${var}_INCLUDE} PARENT_SCOPE)
  set(${var}_LIBRARY ${${var}_LIBRARY} PARENT_SCOPE)
endfunction()
fiv_require(GMP gmp.h gmp libgmp-dev)
fiv_require(MPFR mpfr.h mpfr libmpfr-dev)
fiv_require(MPC mpc.h mpc libmpc-dev)
fiv_require(GSL gsl/gsl_poly.h gsl libgsl-dev)
find_library(GSLCBLAS_LIBRARY gslcblas)
if(NOT GSLCBLAS_LIBRARY)
  message(FATAL_ERROR "fiv needs libgslcblas: install the Debian package libgsl-dev")
endif()
find_package(OpenMP COMPONENTS C)

# Table 1 compiled into the binary, so fiv works from any folder.
set(FIV_TABLE1 ${CMAKE_SOURCE_DIR}/data/butlin_woodhouse_table1.csv)
set(FIV_TABLE1_C ${CMAKE_BINARY_DIR}/generated/table1_data.c)
add_custom_command(
  OUTPUT ${FIV_TABLE1_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${FIV_TABLE1} -DOUT=${FIV_TABLE1_C} -P ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${FIV_TABLE1} ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding data/butlin_woodhouse_table1.csv")

file(GLOB FIV_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.c)
add_library(fivlib STATIC ${FIV_LIB_SOURCES} ${FIV_TABLE1_C})
set_target_properties(fivlib PROPERTIES OUTPUT_NAME fiv)
target_include_directories(fivlib PUBLIC ${CMAKE_SOURCE_DIR}/include
                           ${GMP_INCLUDE} ${MPFR_INCLUDE} ${MPC_INCLUDE} ${GSL_INCLUDE})
target_link_libraries(fivlib PUBLIC ${MPC_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      ${GSL_LIBRARY} ${GSLCBLAS_LIBRARY} m)
if(OpenMP_C_FOUND)
  target_link_libraries(fivlib PUBLIC OpenMP::OpenMP_C)
endif()

file(GLOB FIV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.c)
add_executable(fiv ${FIV_CLI_SOURCES})
target_link_libraries(fiv PRIVATE fivlib)
# The program links GMP, MPFR and MPC statically when their archives are there (Debian's -dev packages
# ship them): the shared MPFR reaches its thread-local state through __tls_get_addr on every operation,
# 9% of a solve's time; static, it is a plain TLS access (fiv double on E1: 12-17% faster). Placed
# before fivlib's own -lmpc -lmpfr -lgmp, the archives resolve every reference. The library and the
# tests keep the shared ones.
if(FIV_STATIC_MP)
  find_library(GMP_STATIC libgmp.a)
  find_library(MPFR_STATIC libmpfr.a)
  find_library(MPC_STATIC libmpc.a)
  if(GMP_STATIC AND MPFR_STATIC AND MPC_STATIC)
    target_link_libraries(fiv PRIVATE ${MPC_STATIC} ${MPFR_STATIC} ${GMP_STATIC})
  endif()
endif()

enable_testing()
add_subdirectory(tests)
if(FIV_BENCH)
  add_subdirectory(bench)
endif()
