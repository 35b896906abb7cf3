# SPDX-License-Identifier: GPL-3.0-or-later
# The libraries libfiv links, found as imported targets: fiv::gmp, fiv::mpfr, fiv::mpc (Debian ships no
# CMake package for them), GSL::gsl (CMake's FindGSL) and, when the compiler has it, OpenMP::OpenMP_C.
# Used by fiv's own build and, installed beside fivConfig.cmake, by find_package(fiv).
# fiv_find_dependencies(MISSING) sets MISSING to the Debian packages of what was not found.
include_guard(GLOBAL)

function(fiv_find_mp target header lib package missing)
  if(TARGET ${target})
    return()
  endif()
  find_path(FIV_${lib}_INCLUDE_DIR ${header})
  find_library(FIV_${lib}_LIBRARY ${lib})
  if(NOT FIV_${lib}_INCLUDE_DIR OR NOT FIV_${lib}_LIBRARY)
    set(${missing} ${${missing}} ${package} PARENT_SCOPE)
    return()
  endif()
  add_library(${target} UNKNOWN IMPORTED)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${FIV_${lib}_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${FIV_${lib}_INCLUDE_DIR}")
endfunction()

macro(fiv_find_dependencies missing)
  set(${missing} "")
  fiv_find_mp(fiv::gmp gmp.h gmp libgmp-dev ${missing})
  fiv_find_mp(fiv::mpfr mpfr.h mpfr libmpfr-dev ${missing})
  fiv_find_mp(fiv::mpc mpc.h mpc libmpc-dev ${missing})
  if(TARGET fiv::mpc AND TARGET fiv::mpfr AND TARGET fiv::gmp)
    set_property(TARGET fiv::mpc APPEND PROPERTY INTERFACE_LINK_LIBRARIES fiv::mpfr)
    set_property(TARGET fiv::mpfr APPEND PROPERTY INTERFACE_LINK_LIBRARIES fiv::gmp)
  endif()
  find_package(GSL QUIET)
  if(NOT GSL_FOUND)
    list(APPEND ${missing} libgsl-dev)
  endif()
  find_package(OpenMP QUIET COMPONENTS C)
endmacro()
