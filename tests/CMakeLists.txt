# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per test file; each registers as a ctest test of the same name.
# Tests find the shared peer suite through FIV_SHARED_DIR (../shared beside the checkout).
get_filename_component(FIV_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
file(GLOB FIV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
add_library(fivtestutil STATIC ${CMAKE_CURRENT_SOURCE_DIR}/util/testutil.c)
target_link_libraries(fivtestutil PUBLIC fivlib)
target_include_directories(fivtestutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/util)
# the tests of internals include the library's internal headers by bare name (src/<layer>/)
target_include_directories(fivtestutil PUBLIC ${FIV_INTERNAL_INCLUDES})
target_compile_definitions(fivtestutil PUBLIC FIV_SHARED_DIR="${FIV_SHARED_DIR}"
                           FIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FIV_BINARY="$<TARGET_FILE:fiv>")
foreach(src ${FIV_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fivtestutil)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# test_perturb checks that the library leaves OpenMP's thread count as it was (omp.h).
if(OpenMP_C_FOUND)
  target_link_libraries(test_perturb PRIVATE OpenMP::OpenMP_C)
  target_link_libraries(test_charpoly_threads PRIVATE OpenMP::OpenMP_C)
endif()
# The frontier charts' label placement lives with the bench (bench/chart_labels.c).
target_sources(test_chart_labels PRIVATE ${PROJECT_SOURCE_DIR}/bench/chart_labels.c)
# MPSolve's suite read as MPSolve reads it (exp50.pol's surplus dropped), shared with the bench.
target_sources(test_roots_peer PRIVATE ${PROJECT_SOURCE_DIR}/bench/pol_mpsolve.c)
target_sources(test_pol_mpsolve PRIVATE ${PROJECT_SOURCE_DIR}/bench/pol_mpsolve.c)
# The fuzz targets' invariants (tests/fuzz/checks.c), replayed on the corpus and regress inputs.
target_sources(test_fuzz_regress PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/checks.c)
# Command-line tests: shell scripts run against the built program.
file(GLOB FIV_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.sh)
foreach(script ${FIV_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script} $<TARGET_FILE:fiv> ${FIV_SHARED_DIR})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# The bench's process runner (bench/tools/runproc.c): its fields and exit status on a command that succeeds,
# one that fails and one that passes its limit (killed with its children, in time).
include(${PROJECT_SOURCE_DIR}/bench/tools/runproc.cmake)
add_test(NAME runproc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runproc.sh $<TARGET_FILE:runproc>)
set_tests_properties(runproc PROPERTIES SKIP_RETURN_CODE 77)
# The outside check of fiv's printed discs in Arb (bench/tools/disc_check.c): accepts fiv's discs, rejects
# planted faults (skipped where Arb is not installed).
include(${PROJECT_SOURCE_DIR}/bench/tools/disc_check.cmake)
if(TARGET disc_check)
  add_test(NAME disc_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disc_check.sh $<TARGET_FILE:disc_check> $<TARGET_FILE:fiv> ${FIV_SHARED_DIR})
else()
  add_test(NAME disc_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disc_check.sh "" $<TARGET_FILE:fiv>)
endif()
set_tests_properties(disc_check PROPERTIES SKIP_RETURN_CODE 77)
# libfiv installed and used by outside projects (pkg-config, find_package, add_subdirectory): its own
# configure and build without sanitizers, on two cores.
add_test(NAME install_consumers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumers.sh ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_C_COMPILER})
set_tests_properties(install_consumers PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
# The licence: LICENSE and an SPDX line in every tracked source file.
add_test(NAME licence COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/licence.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(licence PROPERTIES SKIP_RETURN_CODE 77)
# The C API reference: doxygen doc/Doxyfile documents every public function of include/fiv/.
add_test(NAME api_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/api_doc.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(api_doc PROPERTIES SKIP_RETURN_CODE 77)
# The documentation names only files the repository has, and its links resolve.
add_test(NAME docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs PROPERTIES SKIP_RETURN_CODE 77)
# The Python module (python/): its pytest tests against the built module and the program.
if(FIV_WITH_PYTHON)
  add_test(NAME python COMMAND bash ${PROJECT_SOURCE_DIR}/python/tests/run.sh ${FIV_PYTHON_EXECUTABLE}
           ${PROJECT_BINARY_DIR}/python $<TARGET_FILE:fiv> ${FIV_SANITIZE} ${CMAKE_C_COMPILER})
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77)
endif()
# No library function over 120 lines (src/core ... src/sweep, src/plain).
add_test(NAME function_length COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/function_length.sh ${PROJECT_SOURCE_DIR})
