#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ctest's python test: pytest over python/tests with the module built in MODULE_DIR and the program FIV.
# pytest's exit 5 (no tests collected) is a failure, as is a missing pytest (python3-pytest, tools/deps.sh).
# A sanitized build (SANITIZE ON) loads the extension into a Python that is not: the ASan runtime of the
# compiler CC is preloaded, leak checks off (Python's own allocations at exit are not the module's).
#
# Usage: bash python/tests/run.sh PYTHON MODULE_DIR FIV SANITIZE CC
set -u
py=$1 moddir=$2 fiv=$3 sanitize=$4 cc=$5
here=$(cd "$(dirname "$0")" && pwd)
if ! "$py" -c 'import pytest' 2>/dev/null; then
    echo "python: pytest is not installed for $py (Debian: python3-pytest, in tools/deps.sh)" >&2
    exit 1
fi
export PYTHONPATH=$moddir FIV_BINARY=$fiv
if [ "$sanitize" = ON ]; then
    asan=$("$cc" -print-file-name=libasan.so)
    if [ ! -f "$asan" ]; then
        echo "python: the sanitized module needs $cc's libasan.so, not found: skipped" >&2
        exit 77
    fi
    export LD_PRELOAD=$asan ASAN_OPTIONS=detect_leaks=0:abort_on_error=0
    echo "python: a sanitized module: $asan preloaded, leak checks off"
fi
"$py" -m pytest -q -p no:cacheprovider "$here"
rc=$?
# the python3 on PATH, when it is another interpreter of the same version (a pyenv one, say, often
# without NumPy): the module must import and solve there too, as the README's one-liner runs it
other=$(command -v python3)
if [ $rc -eq 0 ] && [ -n "$other" ] && [ "$("$other" -c 'import sys; print(sys.executable)' 2>/dev/null)" != "$("$py" -c 'import sys; print(sys.executable)')" ] &&
    [ "$("$other" -c 'import sys; print(sys.version_info[:2])' 2>/dev/null)" = "$("$py" -c 'import sys; print(sys.version_info[:2])')" ]; then
    got=$("$other" -c 'import fiv; r = fiv.roots([6, -5, 1]); print(sorted(round(z.real, 12) for z in r.center))' 2>&1)
    if [ "$got" = "[2.0, 3.0]" ]; then
        echo "python: the python3 on PATH ($other) imports the module and solves: $got"
    else
        echo "python: the python3 on PATH ($other) cannot use the module: $got" >&2
        rc=1
    fi
fi
if [ $rc -eq 5 ]; then
    echo "python: pytest collected no tests" >&2
    exit 1
fi
exit $rc
