#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every fiv command on the paper's model and on MPSolve's suite with two builds of the program and
# says where their outputs differ: the check that a refactoring changed no printed byte.
#
# Usage: tools/same_output.sh OLD_FIV NEW_FIV [SUITE_DIR]   (SUITE_DIR: ../shared/peer-tests/mpsolve)
# Exit status 0 when every output (stdout, stderr with timings removed, exit status, --out files but the
# charts' PNG/SVG renderings) is the same, 1 otherwise.
set -u
old=$1 new=$2
here=$(cd "$(dirname "$0")/.." && pwd)
suite=${3:-$here/../shared/peer-tests/mpsolve}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
n=0 bad=0
# what differs between two runs of one program: wall times, rates, process ids, the study's time table
times='s/[0-9.]+ (ms|s)\b/T/g; s/[0-9.e+]+ samples\/s/R/g; s/pid [0-9]+/pid P/g; s/^(\| [^|]+ \| )[0-9.]+ \|$/\1T |/'

# run NAME ARGS...: both programs, outputs kept side by side; --out DIR given as @OUT
run() {
    local name=$1 side bin
    shift
    for side in old new; do
        bin=$old
        [ $side = new ] && bin=$new
        local args=("${@//@OUT/$work/$side.$name.out}")
        "$bin" "${args[@]}" >"$work/$side.$name.stdout" 2>"$work/$side.$name.stderr"
        echo "exit $?" >>"$work/$side.$name.stdout"
        # wall times and paths of the run are not output of the computation
        sed -E -i "s#$work/$side\.#$work/X.#g; $times" "$work/$side.$name.stderr"
        if [ -d "$work/$side.$name.out" ]; then
            (cd "$work/$side.$name.out" && find . -type f ! -name '*.png' ! -name '*.svg' | sort |
                while read -r f; do echo "== $f"; sed -E "$times" "$f"; done) >"$work/$side.$name.files"
        fi
    done
    n=$((n + 1))
    local f
    for f in stdout stderr files; do
        [ -e "$work/old.$name.$f" ] || continue
        if ! cmp -s "$work/old.$name.$f" "$work/new.$name.$f"; then
            echo "DIFFERENT: $name ($f)"
            diff "$work/old.$name.$f" "$work/new.$name.$f" | head -5
            bad=$((bad + 1))
        fi
    done
}

P=(--modes pin2,pin3,disc5 --kn 2e6 --epsN0 10)
for fn in D E1 E2; do
    run "poly_$fn" poly --function $fn
    run "poly_${fn}_d" poly --function $fn --prec double
    run "roots_$fn" roots --function $fn
    run "roots_${fn}_40" roots --function $fn --digits 40
    run "roots_${fn}_cw" roots "${P[@]}" --function $fn --mu -0.5
done
run roots_modal roots --function E1 --method modal
run roots_double roots --function E1 --method double
run roots_gsl roots --function E1 --method gsl
run roots_reduced roots --function E1 --reduced-poles
run perturb perturb "${P[@]}" --function E1 --trials 8 --samples 5
run reduce reduce --freq 3000
run locus locus "${P[@]}" --sweep mu=-1:1:9 --out @OUT
run sweep sweep "${P[@]}" --vary mu=0.1:0.9 --samples 6 --out @OUT
run study study --out @OUT
"$old" roots --function E1 --method double 2>/dev/null | awk -F, 'NR > 1 { print $1 " " $2 }' >"$work/approx.txt"
run certify certify --function E1 --roots "$work/approx.txt"
if [ -d "$suite" ]; then
    for pol in "$suite"/*.pol; do
        b=$(basename "$pol" .pol)
        run "suite_${b}_16" roots --poly "$pol" --digits 16
        run "suite_${b}_100" roots --poly "$pol" --digits 100
    done
else
    echo "same_output: no suite at $suite (the paper's model only)"
fi
echo "same_output: $n commands, $bad outputs different"
[ $bad -eq 0 ]
