#!/usr/bin/env bash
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
# valgrind memcheck over a representative subset, on a build without sanitizers
cmake -S . -B build-valgrind -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIV_WERROR=ON -DFIV_SANITIZE=OFF >/dev/null
cmake --build build-valgrind -j"$(nproc)" --target fiv >/dev/null
bash tests/valgrind.sh build-valgrind/fiv
