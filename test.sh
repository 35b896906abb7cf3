#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds fiv with -Werror, AddressSanitizer and UndefinedBehaviorSanitizer, and runs the test suite.
# Installs missing Debian packages first (apt-get), so it works on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")"
source tools/deps.sh
fiv_install_deps
build=build-test
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIV_WERROR=ON -DFIV_SANITIZE=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd "$build" && ctest --output-on-failure -j"$(nproc)" --timeout 900)
# fiv sweep on MPI ranks (issue 19): a build of its own with -DFIV_MPI=ON and no sanitizers (OpenMPI and
# ASan do not mix), mpirun -n 2 against one process, and a killed rank resumed
cmake -S . -B build-mpi -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIV_WERROR=ON -DFIV_SANITIZE=OFF -DFIV_MPI=ON >/dev/null
cmake --build build-mpi -j"$(nproc)" --target fiv >/dev/null
bash tests/mpi_sweep.sh build-mpi/fiv
# valgrind memcheck over a representative subset, on a build without sanitizers, the program linked
# dynamically (memcheck replaces malloc through the dynamic loader; a static program would hide its leaks)
cmake -S . -B build-valgrind -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIV_WERROR=ON -DFIV_SANITIZE=OFF -DFIV_STATIC_PROGRAM=OFF >/dev/null
cmake --build build-valgrind -j"$(nproc)" --target fiv >/dev/null
bash tests/valgrind.sh build-valgrind/fiv
# the program as Release builds and installs it, one static executable (FIV_STATIC_PROGRAM): the program
# tests that exercise its threads, signals, child processes (gnuplot) and writes, against that build
cmake -S . -B build-static -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIV_WERROR=ON -DFIV_SANITIZE=OFF >/dev/null
cmake --build build-static -j"$(nproc)" --target fiv fiv_python $(command -v help2man >/dev/null && echo fiv_man) >/dev/null
if readelf -d build-static/fiv | grep -q NEEDED; then
    echo "test.sh: build-static/fiv is linked dynamically here (cmake/static_program.cmake says why); its tests skipped"
else
    for t in cli_options cli_outputs cli_count_by cli_roots_auto cli_interrupt cli_write_errors cli_study; do
        bash "$PWD/tests/$t.sh" "$PWD/build-static/fiv" "$(dirname "$PWD")/shared" >"build-static/$t.log" 2>&1 ||
            { cat "build-static/$t.log"; echo "test.sh: tests/$t.sh failed on the static program"; exit 1; }
        echo "static program: tests/$t.sh passed"
    done
fi
