#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmarks: fiv against MPSolve, Arb and GSL on the same polynomials in the same run.
#   ./bench/run.sh           the whole set (paper, synthetic 16..128 modes, classic, issue 3, MPSolve's suite),
#                            then fiv sweep's throughput on MPI ranks (bench/sweep_throughput.sh)
#   ./bench/run.sh --quick   the paper's polynomials only (a few minutes)
#   ./bench/run.sh --goals [--quick]   issue 29's goals table alone (bench/goals.sh --write on MPSolve's
#                            suite beside the checkout; 15-25 minutes, --quick about 7)
# Further options go to fivbench (--only NAME,..., --budget S, --timeout S). Installs what is missing
# (apt-get: the build, and the peers libmps-dev, libflint-arb-dev, libgsl-dev, gnuplot-nox; a peer
# that cannot be installed is skipped with a message), builds in build-bench/ with -DFIV_BENCH=ON,
# and writes bench/RESULTS.md, bench/results.csv and bench/charts/. Prints the ratio lines.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
cd "$root"
source tools/deps.sh
fiv_install_deps
missing=()
for p in libmps-dev libflint-arb-dev libgsl-dev gnuplot-nox; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "bench/run.sh: installing ${missing[*]}" >&2
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    if ! { $sudo apt-get update -qq >&2 && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2; }; then
        echo "bench/run.sh: could not install all of ${missing[*]}: the missing peers are skipped" >&2
        for p in "${missing[@]}"; do # one at a time, so one failure does not stop the others
            $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$p" >&2 || echo "bench/run.sh: $p not installed" >&2
        done
    fi
fi
# one run at a time: a second run would rebuild build-bench/ under the first and overwrite its results
mkdir -p build-bench
exec 9>build-bench/.run.lock
if ! flock -n 9; then
    echo "bench/run.sh: another bench/run.sh is running; waiting for it" >&2
    flock 9
fi
shared="$root/../shared"
if [ "${1:-}" = --goals ]; then
    shift
    SUITE_DIR="$shared/peer-tests/mpsolve" bash "$here/goals.sh" --write "$@"
    exit
fi
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=OFF -DFIV_SANITIZE=OFF -DFIV_BENCH=ON >/dev/null
cmake --build build-bench -j"$(nproc)" --target fivbench >/dev/null
# MPSolve's failure issue 15 names: p_D of Table 1 as fiv poly writes it (the mpsolve program dies of SIGFPE on it)
cmake --build build-bench -j"$(nproc)" --target fiv >/dev/null
build-bench/fiv poly --function D --kn inf --mu 0.5 --format mpsolve >build-bench/D_inf_cw.pol
build-bench/bench/fivbench --out "$here" --shared "$shared" --pol build-bench/D_inf_cw.pol "$@"
# the whole set also measures fiv sweep's throughput (bench/sweep_throughput.sh, a few minutes): its
# section goes at the end of the RESULTS.md that fivbench has just written
if [ $# -eq 0 ]; then bash "$here/sweep_throughput.sh"; fi
# and what fiv roots --unstable saves (bench/region_saving.sh, a few seconds)
if [ $# -eq 0 ]; then sh "$here/region_saving.sh" build-bench/fiv 7 >>"$here/RESULTS.md"; fi
# the dense family's findings, traced by hand (bench/tools/dense_trace.c): kept in their own file so
# that a run keeps them in RESULTS.md
if [ $# -eq 0 ]; then { echo; cat "$here/dense_findings.md"; } >>"$here/RESULTS.md"; fi
