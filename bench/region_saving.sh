#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# What `fiv roots --unstable` saves: the roots proven stable are not refined past the disc that proves
# it. Whole-process wall times (fiv started, the model built, solved, printed), the runs with and
# without --unstable interleaved, RUNS of each (default 7); medians and the spread (min..max).
# Prints a section of bench/RESULTS.md (./bench/run.sh appends it).
# Usage: bench/region_saving.sh [FIV] [RUNS]
set -eu
FIV=${1:-build/fiv}
RUNS=${2:-7}
# E1 of Table 1 at the paper's finite contact, lightly damped so that some roots are unstable
MODEL="--function E1 --kn 2e6 --epsN0 10 --zeta 0.0001 --mu 0.6"
now() { date +%s%N; }
median() { sort -n | awk '{a[NR] = $1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.1f ms (%.1f..%.1f)", m, a[1], a[NR]}'; }
echo
echo "## Regions: what \`fiv roots --unstable\` saves (issue 30)"
echo
echo "A root whose disc is proven in Re s < 0 is final in the engine's judgement: it is not refined to the"
echo "digits asked, and not printed. Whole-process wall times of \`fiv roots\` (bench/region_saving.sh, the runs"
echo "with and without \`--unstable\` interleaved, $RUNS of each; median, min..max; ratio: the median of the"
echo "runs' ratios). At 16 digits the double and double-double tiers certify every root at once and there"
echo "is nothing to save; the saving grows with the digits asked."
echo
for opts in "" "--method aberth --digits 100" "--digits 1000"; do
    all=$(mktemp) unst=$(mktemp)
    i=0
    while [ "$i" -lt "$RUNS" ]; do
        t0=$(now); $FIV roots $MODEL $opts >/dev/null 2>&1 || true; t1=$(now)
        $FIV roots $MODEL $opts --unstable >/dev/null 2>&1 || true; t2=$(now)
        echo "($t1 - $t0) / 1000000" | bc -l >>"$all"
        echo "($t2 - $t1) / 1000000" | bc -l >>"$unst"
        i=$((i + 1))
    done
    kept=$($FIV roots $MODEL $opts --unstable 2>&1 >/dev/null | grep -o '[0-9][0-9]* printed (' | cut -d' ' -f1-2 || true)
    ma=$(median <"$all"); mu=$(median <"$unst")
    ratio=$(paste "$all" "$unst" | awk '{print $1 / $2}' | sort -n | awk '{a[NR] = $1} END {printf "%.2f", NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
    echo "- \`fiv roots $MODEL${opts:+ $opts}\`: every root $ma; \`--unstable\` ($kept of 65) $mu; ratio $ratio"
    rm -f "$all" "$unst"
done
