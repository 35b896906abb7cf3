# SPDX-License-Identifier: GPL-3.0-or-later
# disc_check (disc_check.c, disc_check_read.c): fiv's printed discs checked by Arb, built for
# bench/check_discs.sh and for its own ctest (tests/disc_check.sh), so included from bench/ and tests/;
# whichever comes first defines it, in the build's bench/ folder. Only where Arb is installed
# (Debian: libflint-arb-dev); it links no fiv code.
if(NOT TARGET disc_check)
  find_path(DISC_CHECK_ARB_INCLUDE NAMES acb_poly.h PATH_SUFFIXES flint arb)
  find_library(DISC_CHECK_ARB_LIBRARY NAMES flint-arb arb)
  find_library(DISC_CHECK_FLINT_LIBRARY flint)
  if(DISC_CHECK_ARB_INCLUDE AND DISC_CHECK_ARB_LIBRARY AND DISC_CHECK_FLINT_LIBRARY)
    add_executable(disc_check ${CMAKE_CURRENT_LIST_DIR}/disc_check.c ${CMAKE_CURRENT_LIST_DIR}/disc_check_read.c)
    target_include_directories(disc_check PRIVATE ${DISC_CHECK_ARB_INCLUDE})
    target_link_libraries(disc_check PRIVATE ${DISC_CHECK_ARB_LIBRARY} ${DISC_CHECK_FLINT_LIBRARY} fiv::mpfr m)
    set_target_properties(disc_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  endif()
endif()
