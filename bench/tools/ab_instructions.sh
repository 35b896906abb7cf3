#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A/B of two fiv builds on MPSolve's test suite by instructions executed (valgrind's callgrind), one
# solve per polynomial and build: deterministic, so it tells a 3% change apart on a machine whose
# timings wander by 25% (but it counts work, not time: threads and cache effects do not show).
#     bench/tools/ab_instructions.sh FIVLOOP_A FIVLOOP_B [DIGITS [NAME...]]
# FIVLOOP_X: a fivloop binary (see ab_suite.sh). Without names: the suite less umand31 and the four
# that take minutes under valgrind (kir1_20, kir1_40, mig1_500_1, spiral20). Per polynomial: A's and
# B's instruction counts and B/A; last, the geometric mean of B/A.
set -euo pipefail
a=$1 b=$2 digits=${3:-16}
shift $(( $# < 3 ? $# : 3 ))
command -v valgrind >/dev/null || { echo "ab_instructions.sh: valgrind is not installed" >&2; exit 2; }
dir=${FIV_PEER_DIR:-"$(cd "$(dirname "$0")/../.." && pwd)/../shared/peer-tests/mpsolve"}
[ -d "$dir" ] || { echo "ab_instructions.sh: no $dir (MPSolve's test polynomials)" >&2; exit 2; }
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$dir"/*.pol; do
    n=$(basename "$f" .pol)
    case $n in umand31 | kir1_20 | kir1_40 | mig1_500_1 | spiral20) ;; *) names+=("$n") ;; esac
  done
fi
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null | awk '/Collected/ { print $4 }'; }
logsum=0 n=0
for name in "${names[@]}"; do
  ia=$(count "$a" "$dir/$name.pol" 1 "$digits") ib=$(count "$b" "$dir/$name.pol" 1 "$digits")
  r=$(awk -v a="$ia" -v b="$ib" 'BEGIN { printf "%.3f", b / a }')
  echo "$name $ia $ib $r"
  logsum=$(awk -v s="$logsum" -v r="$r" 'BEGIN { print s + log(r) }'); n=$((n + 1))
done
awk -v s="$logsum" -v n="$n" -v d="$digits" 'BEGIN { printf "geometric mean of instructions B/A %.3f over %d polynomials at %s digits\n", exp(s / n), n, d }'
