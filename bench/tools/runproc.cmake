# SPDX-License-Identifier: GPL-3.0-or-later
# runproc (runproc.c): the bench's process runner, built for bench/cli_runs.sh and bench/goals.sh and for its
# own ctest (tests/runproc.sh), so included from bench/ and tests/; whichever comes first defines it. It
# lands in the build's bench/ folder either way, where the scripts look for it.
if(NOT TARGET runproc)
  add_executable(runproc ${CMAKE_CURRENT_LIST_DIR}/runproc.c)
  set_target_properties(runproc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
