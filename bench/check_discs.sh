#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/check_discs.sh [FIV]: every disc `fiv roots` prints, checked from outside by Arb
# (bench/tools/disc_check) on issue 29's inputs: the dense modal tables (N = 128 and 500, every variant),
# x^n - 1 and x^n - x - 1 (n = 100, 1000, 2000), random integer coefficients at degree 1000, and
# MPSolve's suite; each at --digits 16, and a few at --digits 40. FIV: the program to check (default
# build-bench/fiv); the checker and the dense tables come from build-bench/ (bench/run.sh builds it, or
# cmake -DFIV_BENCH=ON). A model's polynomial is what `fiv poly --prec 1024` writes (faithful, fiv's own
# expansion: the checker widens each coefficient by one unit in its last place and says so).
# One line per input, then a total. Exit status 0: every disc of every input contained; 1: a disc
# misses its roots somewhere; 3: nothing wrong found but something not decided or not run (an input fiv
# refuses as bad input, exit 2, as exp50.pol, is counted apart and does not change the status).
#   SUITE_DIR=DIR  MPSolve's .pol files (default ../shared/peer-tests/mpsolve beside the checkout)
#   ONLY=REGEX     only the inputs whose name matches
#   KEEP=DIR       keep every polynomial, CSV and checker output there
#   MIN_PREC=BITS, MAX_PREC=BITS  the checker's first precision and its cap (default 128 and 1024; what it
#                  cannot decide below the cap is "not decided"); POLY_PREC=BITS fiv poly's (default 1024)
#   INPUTS=FILE    these inputs instead, one a line NAME|KIND|ARG|DIGITS: KIND dense (ARG: fivbench
#                  --gen-dense's arguments, "500 digits40 --band 10 40000"), model (ARG: a table's CSV),
#                  pol (ARG: a .pol file), xn_1 or xn_x_1 (ARG: n), random (ARG: the degree)
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
b=$here/build-bench
fiv=${1:-$b/fiv}
check=$b/bench/disc_check
suite=${SUITE_DIR:-$here/../shared/peer-tests/mpsolve}
for x in "$fiv" "$check" "$b/bench/fivbench"; do
    [ -x "$x" ] || { echo "check_discs.sh: $x not built (cmake -S . -B build-bench -DFIV_BENCH=ON; Arb for disc_check)" >&2; exit 2; }
done
if [ -n "${KEEP:-}" ]; then mkdir -p "$KEEP" && w=$KEEP || exit 2; else w=$(mktemp -d) && trap 'rm -rf "$w"' EXIT; fi
E1=(--function E1 --kn 2e6 --epsN0 10 --mu 0.5)

inputs() {
    local n v f
    if [ -n "${INPUTS:-}" ]; then grep -v '^#' "$INPUTS"; return; fi
    for n in 128 500; do for v in exact rounded digits40 zeta0 near doublets; do echo "dense_${n}_$v|dense|$n $v|16"; done; done
    echo "dense_128_exact|dense|128 exact|40"
    for n in 100 1000 2000; do echo "x^$n-1|xn_1|$n|16"; echo "x^$n-x-1|xn_x_1|$n|16"; done
    echo "x^1000-1|xn_1|1000|40"
    echo "random_int_1000|random|1000|16"
    if [ -d "$suite" ]; then
        for f in "$suite"/*.pol; do
            # MPSolve's user-program polynomials (type u..) hold no coefficients: neither program reads them
            if grep -v '^[!#]' "$f" | grep -m 1 -q '^u'; then echo "check_discs.sh: $(basename "$f"): a user-program polynomial, no coefficients: skipped" >&2; continue; fi
            echo "$(basename "$f" .pol)|pol|$f|16"
        done
        for f in wilk20 mig1_100 kam3_3 lar1_200; do [ -f "$suite/$f.pol" ] && echo "$f|pol|$suite/$f.pol|40"; done
    else
        echo "check_discs.sh: MPSolve's suite not found at $suite: skipped" >&2
    fi
}

# prepare NAME KIND ARG: writes $f.poly and sets src (fiv roots' input options); the same inputs as
# bench/cli_runs.sh writes them
prepare() {
    local f=$w/$1 n v
    case $2 in
    dense)
        read -r -a v <<<"$3"
        "$b/bench/fivbench" --gen-dense "${v[@]}" >"$f.csv" || return 1
        src=(--model "$f.csv" "${E1[@]}")
        "$fiv" poly "${src[@]}" --prec "${POLY_PREC:-1024}" >"$f.poly" || return 1 ;;
    model)
        src=(--model "$3" "${E1[@]}")
        "$fiv" poly "${src[@]}" --prec "${POLY_PREC:-1024}" >"$f.poly" || return 1 ;;
    xn_1) awk -v n="$3" 'BEGIN {print "dri\n0\n" n; print -1; for (k = 1; k < n; k++) print 0; print 1}' >"$f.poly" ;;
    xn_x_1) awk -v n="$3" 'BEGIN {print "dri\n0\n" n; print -1; print -1; for (k = 2; k < n; k++) print 0; print 1}' >"$f.poly" ;;
    random)
        awk -v n="$3" 'BEGIN {s = 2024; print "dri\n0\n" n
            for (k = 0; k <= n; k++) { s = (s * 16807) % 2147483647; c = s % 2001 - 1000; if (k == n && c == 0) c = 1; print c } }' >"$f.poly" ;;
    pol) cp "$3" "$f.poly" || return 1 ;;
    esac
    [ "$2" = dense ] || [ "$2" = model ] || src=(--poly "$f.poly")
}

total=0 good=0 faults=0 undecided=0 skipped=0 refused=0
while IFS='|' read -r name kind arg digits; do
    [ -n "${ONLY:-}" ] && ! [[ $name =~ $ONLY ]] && continue
    total=$((total + 1))
    tag=${name//^/}_$digits
    if ! prepare "$tag" "$kind" "$arg" 2>"$w/$tag.err"; then
        echo "$name digits $digits: input not written ($(head -n 1 "$w/$tag.err"))"; skipped=$((skipped + 1)); continue
    fi
    nice "$fiv" roots "${src[@]}" --digits "$digits" >"$w/$tag.roots" 2>"$w/$tag.err"
    rc=$?
    if [ "$rc" -eq 2 ]; then # refused as bad input (exp50.pol's surplus numbers): nothing printed to check
        echo "$name digits $digits: refused by fiv: $(head -n 1 "$w/$tag.err")"; refused=$((refused + 1)); continue
    elif [ "$rc" -ne 0 ]; then
        echo "$name digits $digits: fiv roots failed (exit $rc): $(head -n 1 "$w/$tag.err")"; skipped=$((skipped + 1)); continue
    fi
    t0=$(date +%s.%N)
    nice "$check" --min-prec "${MIN_PREC:-128}" --max-prec "${MAX_PREC:-1024}" "$w/$tag.poly" "$w/$tag.roots" >"$w/$tag.check" 2>&1
    rc=$?
    t1=$(date +%s.%N)
    line=$(grep '^disc_check: checked' "$w/$tag.check" | sed 's/^disc_check: //')
    bits=$(grep -o 'at [0-9]* bits' "$w/$tag.check" | head -n 1)
    case $rc in
    0) good=$((good + 1)); verdict=ok ;;
    1) faults=$((faults + 1)); verdict=FAULT ;;
    3) undecided=$((undecided + 1)); verdict="NOT DECIDED" ;;
    *) skipped=$((skipped + 1)); verdict="checker refused: $(head -n 1 "$w/$tag.check")" ;;
    esac
    printf '%s digits %s: %s (Arb %s, %.1f s): %s\n' "$name" "$digits" "${line:-no summary}" "${bits#at }" "$(echo "$t1 - $t0" | bc)" "$verdict"
    [ "$rc" -eq 1 ] && grep -E '^(OUTSIDE|fault)' "$w/$tag.check" | head -n 5 | sed 's/^/    /'
done < <(inputs)
echo "check_discs.sh: $total inputs checked against $fiv: $good every disc contained, $faults with a disc missing its roots, $undecided not decided, $skipped not run, $refused refused by fiv as bad input"
[ "$faults" -gt 0 ] && exit 1
[ "$undecided" -gt 0 ] || [ "$skipped" -gt 0 ] && exit 3
exit 0
