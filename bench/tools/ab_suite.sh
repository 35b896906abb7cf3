#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A/B timing of two fiv builds on MPSolve's test suite, each polynomial in one process (fivloop), the
# two builds interleaved so that the machine's load falls on both alike:
#     bench/tools/ab_suite.sh FIVLOOP_A FIVLOOP_B [DIGITS [RUNS [NAME...]]]
# FIVLOOP_X: a fivloop binary (build-bench/bench/fivloop, built by run.sh or `cmake --build
# build-bench --target fivloop`; copy one aside before changing the engine). Per polynomial: the
# minimum over RUNS of A's and B's time per solve (ms), B/A, and both status lines when they differ;
# last, the geometric mean of B/A. Reads ../shared/peer-tests/mpsolve (FIV_PEER_DIR to override).
set -euo pipefail
a=$1 b=$2 digits=${3:-16} runs=${4:-3}
shift $(( $# < 4 ? $# : 4 ))
dir=${FIV_PEER_DIR:-"$(cd "$(dirname "$0")/../.." && pwd)/../shared/peer-tests/mpsolve"}
[ -d "$dir" ] || { echo "ab_suite.sh: no $dir (MPSolve's test polynomials)" >&2; exit 2; }
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$dir"/*.pol; do n=$(basename "$f" .pol); [ "$n" = umand31 ] || names+=("$n"); done
fi
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (b < a) ? b : a }'; }
logsum=0 count=0
for n in "${names[@]}"; do
  f=$dir/$n.pol
  once=$("$a" "$f" 1 "$digits" | awk '{ print $1 }')
  reps=$(awk -v t="$once" 'BEGIN { r = int(60 / (t + 0.01)); print (r < 1 ? 1 : (r > 200 ? 200 : r)) }')
  ta=1e300 tb=1e300
  for _ in $(seq "$runs"); do
    la=$("$a" "$f" "$reps" "$digits"); lb=$("$b" "$f" "$reps" "$digits")
    ta=$(min "$ta" "$(echo "$la" | awk '{ print $1 }')"); tb=$(min "$tb" "$(echo "$lb" | awk '{ print $1 }')")
  done
  ratio=$(awk -v a="$ta" -v b="$tb" 'BEGIN { printf "%.3f", b / a }')
  sa=${la#*; } sb=${lb#*; }
  if [ "$sa" = "$sb" ]; then echo "$n $ta $tb $ratio"; else echo "$n $ta $tb $ratio   A: $sa   B: $sb"; fi
  logsum=$(awk -v s="$logsum" -v r="$ratio" 'BEGIN { print s + log(r) }'); count=$((count + 1))
done
awk -v s="$logsum" -v n="$count" -v d="$digits" 'BEGIN { printf "geometric mean B/A %.3f over %d polynomials at %s digits\n", exp(s / n), n, d }'
