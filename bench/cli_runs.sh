#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The command line as users run it (issue 29): `fiv roots ... --digits 16` timed as a whole process
# (start-up, reading, output included; default settings, so default threads) beside the same with one
# thread (OMP_NUM_THREADS=1) and beside the mpsolve program (`mpsolve -as -o16` and `-au -o16`) on the
# same polynomial, in interleaved rounds. Inputs (a set by name):
#   dense      p_E1 of the dense modal tables (bench/gen_dense.c: a fixed 20 Hz-20 kHz band, a quarter pin
#              modes; variants exact, rounded, digits40, zeta0, near, doublets) with N = 128, 500, 1000, 2500
#              modes (degree 4N + 1; doublets have more), mu 0.5, kn = kt = 2e6, epsN0 10; fiv reads the
#              table (--model), mpsolve the polynomial fiv poly writes (--format mpsolve, 256 bits)
#   structured x^n - 1 and x^n - x - 1 (n = 100, 1000, 2000, 10000), random integer coefficients in
#              [-1000, 1000] (Park-Miller from seed 2024) at degrees 1000 and 10000
#   suite      MPSolve's test polynomials (../shared-style directory given as SUITE_DIR)
# Each command is run ROUNDS times (default 3; the commands of an input in turn), wall time from the
# clock around it and peak memory from /usr/bin/time, each run under a time limit (LIMIT s, default 60): a command that passes it
# is not run again on that input and its row says so. Prints a markdown section; with --write it
# replaces the section "## Whole processes beside the mpsolve program (issue 29)" at the end of
# bench/RESULTS.md. Usage: bench/cli_runs.sh [--write] SET[:FILTER] ...   (FILTER: an input name's grep
# pattern, e.g. dense:'_128_|_500_').
set -euo pipefail
cd "$(dirname "$0")/.."
write=0
[ "${1:-}" = --write ] && write=1 && shift
rounds=${ROUNDS:-3}
limit=${LIMIT:-60}
b=build-bench
cmake -S . -B $b -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=OFF -DFIV_SANITIZE=OFF -DFIV_BENCH=ON >/dev/null
cmake --build $b -j2 --target fiv fivbench >/dev/null
fiv=$b/fiv
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
E1=(--function E1 --kn 2e6 --epsN0 10 --mu 0.5)

# inputs: one line each, "NAME|FIV_ARGS|POL_FILE" (POL_FILE for mpsolve)
inputs() {
    local set=$1 n v f
    case $set in
    dense)
        for n in 128 500 1000 2500; do
            for v in exact rounded digits40 zeta0 near doublets; do
                f="$w/dense_${n}_$v"
                $b/bench/fivbench --gen-dense $n $v >"$f.csv"
                echo "dense_${n}_$v|--model $f.csv ${E1[*]}|$f.pol"
            done
        done ;;
    structured)
        for n in 100 1000 2000 10000; do
            awk -v n=$n 'BEGIN {print "dri\n0\n" n; print -1; for (k = 1; k < n; k++) print 0; print 1}' >"$w/xn_1_$n.pol"
            echo "x^${n}-1||$w/xn_1_$n.pol"
            awk -v n=$n 'BEGIN {print "dri\n0\n" n; print -1; print -1; for (k = 2; k < n; k++) print 0; print 1}' >"$w/xn_x_1_$n.pol"
            echo "x^${n}-x-1||$w/xn_x_1_$n.pol"
        done
        for n in 1000 10000; do
            # Park and Miller's generator from the seed (exact in any awk's doubles): the same integers everywhere
            awk -v n=$n 'BEGIN {s = 2024; print "dri\n0\n" n
                for (k = 0; k <= n; k++) { s = (s * 16807) % 2147483647; c = s % 2001 - 1000; if (k == n && c == 0) c = 1; print c } }' >"$w/rand_$n.pol"
            echo "random_int_$n||$w/rand_$n.pol"
        done ;;
    suite)
        for f in "${SUITE_DIR:?SUITE_DIR: the directory of MPSolve test polynomials}"/*.pol; do
            echo "$(basename "$f" .pol)||$f"
        done ;;
    *) echo "cli_runs.sh: no set '$set' (dense, structured, suite)" >&2; exit 2 ;;
    esac
}

# one CMD...: one timed run under the limit; prints "wall peak_kB status" (status: ok, timeout or failed)
one() {
    local out="$w/run.out" tf="$w/run.time" rc=0 t0 t1
    t0=$(date +%s%N)
    /usr/bin/time -f "%M" -o "$tf" timeout "$limit" "$@" >"$out" 2>"$w/run.err" || rc=$?
    t1=$(date +%s%N)
    local wall peak
    wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", (b - a) / 1e9}')
    peak=$(tail -1 "$tf")
    if [ $rc -eq 124 ]; then echo "$wall $peak timeout"
    elif [ $rc -gt 1 ]; then echo "$wall $peak failed"
    else echo "$wall $peak ok"; fi
}

med() { sort -g | awk '{v[NR] = $1} END {if (NR) printf "%.3g", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
range() { sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END {if (NR) printf "%.3g-%.3g", lo, hi}'; }

run_input() { # NAME FIV_ARGS POL
    local name=$1 args=$2 pol=$3 c r
    local -a src
    if [ -n "$args" ]; then
        read -r -a src <<<"$args"
        # the polynomial for mpsolve, exactly as fiv expands it (256-bit coefficients)
        $fiv poly "${src[@]}" --format mpsolve >"$pol" 2>/dev/null || : >"$pol"
    else
        src=(--poly "$pol")
    fi
    local -a cmds=("fiv" "fiv1" "mps_s" "mps_u")
    : >"$w/$name.summary"
    for c in "${cmds[@]}"; do : >"$w/$name.$c"; done
    for ((r = 0; r < rounds; r++)); do
        for c in "${cmds[@]}"; do
            grep -q "timeout\|failed" "$w/$name.$c" && continue
            case $c in
            fiv) one env -u OMP_NUM_THREADS $fiv roots "${src[@]}" --digits 16 >>"$w/$name.$c"
                [ $r -eq 0 ] && tail -1 "$w/run.err" | sed -E 's/.*; ([0-9]+ ok, [0-9]+ cluster, [0-9]+ uncertified).*precision up to ([0-9]+) bits.*/\1; \2 bits/' >"$w/$name.status" ;;
            fiv1) one env OMP_NUM_THREADS=1 $fiv roots "${src[@]}" --digits 16 >>"$w/$name.$c" ;;
            mps_s) if [ -s "$pol" ]; then one mpsolve -as -o16 "$pol" >>"$w/$name.$c"; fi ;;
            mps_u) if [ -s "$pol" ]; then one mpsolve -au -o16 "$pol" >>"$w/$name.$c"; fi ;;
            esac
        done
    done
    local deg
    deg=$(grep -m1 -oE 'Degree = [0-9]+' "$pol" | grep -oE '[0-9]+' || awk 'NR == 3' "$pol")
    local row="| $name | $deg |"
    for c in "${cmds[@]}"; do
        local f="$w/$name.$c"
        local over
        over=$(grep -c timeout "$f" || :)
        if [ ! -s "$f" ]; then row+=" - |"
        elif grep -q failed "$f"; then row+=" failed |"
        elif ! grep -q " ok$" "$f"; then row+=" > ${limit} s |"
        else
            row+=" $(awk '$3 == "ok" {print $1}' "$f" | med) ($(awk '$3 == "ok" {print $1}' "$f" | range))"
            [ "$over" -gt 0 ] && row+="; then 1 run > ${limit} s"
            row+=" |"
        fi
    done
    local fm f1 ms mu best
    fm=$(awk '$3 == "ok" {print $1}' "$w/$name.fiv" | med)
    f1=$(awk '$3 == "ok" {print $1}' "$w/$name.fiv1" | med)
    ms=$(awk '$3 == "ok" {print $1}' "$w/$name.mps_s" | med)
    mu=$(awk '$3 == "ok" {print $1}' "$w/$name.mps_u" | med)
    best=$(printf '%s\n%s\n' "$ms" "$mu" | grep -v '^$' | sort -g | head -1 || :) # empty when neither finished
    row+=" $(awk -v a="$fm" -v b="$f1" 'BEGIN {if (a != "" && b > 0) printf "%.2f", a / b; else printf "-"}') |"
    row+=" $(awk -v a="$fm" -v b="$best" 'BEGIN {if (a != "" && b > 0) printf "%.3f", a / b; else printf "-"}') |"
    row+=" $(awk '{print $2}' "$w/$name.fiv" | sort -g | tail -1 | awk '{printf "%.0f", $1 / 1024}') | $(cat "$w/$name.status" 2>/dev/null) |"
    echo "$row"
}

sec="$w/section"
{
    echo "## Whole processes beside the mpsolve program (issue 29)"
    echo
    echo "Written by \`bench/cli_runs.sh $*\` ($(date -u '+%Y-%m-%d %H:%M UTC'), load $(cut -d' ' -f1-3 /proc/loadavg), ${rounds} rounds, each run limited to ${limit} s)."
    echo "Wall seconds of whole processes, median (min-max): \`fiv roots ... --digits 16\` with default settings (fiv), the same"
    echo "with OMP_NUM_THREADS=1 (fiv 1t), \`mpsolve -as -o16\` (secsolve) and \`mpsolve -au -o16\` (unisolve) on the polynomial fiv poly"
    echo "writes; fiv/1t is the default threads' cost against one thread, fiv/mps against MPSolve's faster; MiB: fiv's peak memory."
    echo
    echo "| input | degree | fiv s | fiv 1t s | mpsolve -as s | mpsolve -au s | fiv/1t | fiv/mps | MiB | fiv's roots |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    for spec in "$@"; do
        set_name=${spec%%:*}
        filter=.
        [ "$spec" != "$set_name" ] && filter=${spec#*:}
        inputs "$set_name" | grep -E -- "^[^|]*($filter)" | while IFS='|' read -r name args pol; do
            run_input "$name" "$args" "$pol"
        done
    done
} >"$sec"
cat "$sec"
if [ $write -eq 1 ]; then
    res=bench/RESULTS.md
    awk '/^## Whole processes beside the mpsolve program \(issue 29\)$/ {skip = 1; next} /^## / {skip = 0} !skip' $res >"$w/rest"
    { cat "$w/rest"; echo; cat "$sec"; } >$res
fi
