#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The command line as users run it (issue 29): `fiv roots ... --digits 16` timed as a whole process
# (start-up, reading, output included; default settings, so default threads) beside the same with one
# thread (OMP_NUM_THREADS=1) and beside the mpsolve program (`mpsolve -as -o16` and `-au -o16`) on the
# same polynomial, in interleaved rounds. Inputs (a set by name):
#   paper      the paper's p_E1 (Table 1, kn = kt = 2e6, epsN0 10), mu 0.5 (E1_cw) and -0.5 (E1_acw)
#   dense      p_E1 of the dense modal tables (bench/gen_dense.c: a fixed 20 Hz-20 kHz band, a quarter pin
#              modes; variants exact, rounded, digits40, zeta0, near, doublets) with N = 128, 500, 1000, 2500
#              modes (degree 4N + 1; doublets have more), mu 0.5, kn = kt = 2e6, epsN0 10; fiv reads the
#              table (--model), mpsolve the polynomial fiv poly writes (--format mpsolve, 256 bits)
#   structured x^n - 1 and x^n - x - 1 (n = 100, 1000, 2000, 10000), random integer coefficients in
#              [-1000, 1000] (Park-Miller from seed 2024) at degrees 1000 and 10000
#   unseen     inputs of the same kinds that the engine was not tuned on: dense tables of other seeds, N,
#              bands, pin fractions, damping and mixed variants (fivbench --gen-dense's options), Table 1
#              tiled 32 times over 1-1.4x its frequencies (Table 1's own products; degree 2049), x^n - 1
#              and x^n - x - 1 at n = 5000, random integers of other seeds at degrees 2000 (7), 4000 (123), 5000 (7)
#   suite      MPSolve's test polynomials (the directory given as SUITE_DIR)
# Every run goes through bench/tools/runproc (built here): wall time from the monotonic clock around
# spawn..wait4, CPU time and peak memory from wait4's rusage, the process group killed at the limit;
# its own floor (/bin/true, measured at the start) is printed with the table. Each input is run ROUNDS
# times (default 3), the commands of an input in turn; a command that passes the limit (LIMIT s,
# default 60) or fails is not run again on that input and its row says so. Ratios are taken round by
# round (fiv against one thread, fiv against MPSolve's faster command by median) and quoted as the
# median (min-max) of the rounds' ratios; CPU time likewise. PEERS=0 leaves mpsolve out (fiv alone);
# FIV=PATH times that program instead of build-bench/fiv (e.g. a baseline build, for before and after).
# Prints a markdown section; with --write it replaces the section "## Whole processes beside the mpsolve
# program (issue 29)" at the end of bench/RESULTS.md; --raw DIR appends every run to DIR/runs (the format
# of bench/cli_lib.sh) and one line per input to DIR/inputs (NAME|SET|DEGREE|FIV'S ROOTS), for
# bench/goals.sh. Usage: bench/cli_runs.sh [--write] [--raw DIR] SET[:FILTER] ...   (FILTER: an extended
# regular expression an input's name must match, e.g. dense:'_(128|500)_' or structured:'^x\^2000-1$').
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/cli_lib.sh
write=0
raw=
while [ $# -gt 0 ]; do
    case $1 in
    --write) write=1; shift ;;
    --raw) raw=${2:?--raw: a directory}; mkdir -p "$raw"; shift 2 ;;
    *) break ;;
    esac
done
[ $# -gt 0 ] || { echo "usage: bench/cli_runs.sh [--write] [--raw DIR] SET[:FILTER] ...  (sets: paper, dense, structured, unseen, suite)" >&2; exit 2; }
rounds=${ROUNDS:-3}
rounds_fast=${ROUNDS_FAST:-15}
fast_s=${FAST_S:-0.1}
limit=${LIMIT:-60}
peers=${PEERS:-1}
b=build-bench
cmake -S . -B $b -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=OFF -DFIV_SANITIZE=OFF -DFIV_BENCH=ON >/dev/null
cmake --build $b -j2 --target fiv fivbench runproc >/dev/null
fiv=${FIV:-$b/fiv} # FIV=PATH times another build of the program (a baseline) in the same way
runproc=$b/bench/runproc
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
E1=(--function E1 --kn 2e6 --epsN0 10 --mu 0.5)
runs=$w/runs
: >"$runs"

# inputs SET: one line each, "NAME|KIND|ARG" (KIND model: ARG the fiv options; pol: ARG a .pol file)
inputs() {
    local n v
    case $1 in
    paper)
        echo "E1_cw|model|${E1[*]}"
        echo "E1_acw|model|--function E1 --kn 2e6 --epsN0 10 --mu -0.5" ;;
    dense)
        for n in 128 500 1000 2500; do
            for v in exact rounded digits40 zeta0 near doublets; do echo "dense_${n}_$v|dense|$n $v"; done
        done ;;
    structured)
        for n in 100 1000 2000 10000; do
            echo "x^${n}-1|xn_1|$n"
            echo "x^${n}-x-1|xn_x_1|$n"
        done
        echo "random_int_1000|random|1000"
        echo "random_int_10000|random|10000" ;;
    unseen)
        echo "dense_u128_s5_digits40|dense|128 digits40 --seed 5"
        echo "dense_u500_band10-40k_digits40|dense|500 digits40 --band 10 40000"
        echo "dense_u500_band50-5k_digits40|dense|500 digits40 --band 50 5000"
        echo "dense_u500_pinshalf_digits40|dense|500 digits40 --pins 0.5"
        echo "dense_u500_zeta.0005-.05_digits40|dense|500 digits40 --zeta 0.0005 0.05"
        echo "dense_u300_s11_digits40+near+doublets|dense|300 digits40+near+doublets --seed 11"
        echo "dense_u1500_s13_rounded+zeta0|dense|1500 rounded+zeta0 --seed 13"
        echo "table1_tiled_32|table1x|32"
        echo "x^5000-1|xn_1|5000"
        echo "x^5000-x-1|xn_x_1|5000"
        echo "random_int_2000_s7|random|2000 7"
        echo "random_int_4000_s123|random|4000 123"
        echo "random_int_5000_s7|random|5000 7" ;;
    suite)
        local f
        for f in "${SUITE_DIR:?SUITE_DIR: the directory of MPSolve test polynomials}"/*.pol; do
            echo "$(basename "$f" .pol)|pol|$f"
        done ;;
    *) echo "cli_runs.sh: no set '$1' (paper, dense, structured, unseen, suite)" >&2; exit 2 ;;
    esac
}

# prepare NAME KIND ARG: the input's files; sets src (fiv's options) and pol (mpsolve's file, or empty)
prepare() {
    local name=$1 kind=$2 arg=$3 f="$w/$1" n v opts
    pol=
    case $kind in
    model) read -r -a src <<<"$arg" ;;
    dense)
        read -r n v opts <<<"$arg"
        # shellcheck disable=SC2086 # opts: fivbench --gen-dense's options, one word each
        $b/bench/fivbench --gen-dense "$n" "$v" $opts >"$f.csv"
        src=(--model "$f.csv" "${E1[@]}") ;;
    table1x) # Table 1 tiled ARG times: copy c's frequencies scaled by 1 + 0.4 c / ARG (plus < 1 mHz), its products
        { echo "subsystem,mode,freq_hz,a11,a12,a22"
          awk -F, -v K="$arg" '/^#/ || /^subsystem/ { next } { row[++n] = $0 }
            END { for (c = 0; c < K; c++) for (i = 1; i <= n; i++) { split(row[i], a, ",")
                fr = a[3] * (1 + 0.4 * c / K) + 0.001 * ((i * 7919 + c * 104729) % 997) / 997
                printf "%.3f %s,%d,%.3f,%s,%s,%s\n", fr, a[1], 100 * c + a[2], fr, a[4], a[5], a[6] } }' \
              data/butlin_woodhouse_table1.csv | sort -g | cut -d' ' -f2; } >"$f.csv"
        src=(--model "$f.csv" "${E1[@]}") ;;
    xn_1) awk -v n="$arg" 'BEGIN {print "dri\n0\n" n; print -1; for (k = 1; k < n; k++) print 0; print 1}' >"$f.pol" ;;
    xn_x_1) awk -v n="$arg" 'BEGIN {print "dri\n0\n" n; print -1; print -1; for (k = 2; k < n; k++) print 0; print 1}' >"$f.pol" ;;
    random)
        # Park and Miller's generator from the seed (exact in any awk's doubles; ARG "DEGREE [SEED]", 2024 by default)
        read -r n v <<<"$arg"
        awk -v n="$n" -v s="${v:-2024}" 'BEGIN {print "dri\n0\n" n
            for (k = 0; k <= n; k++) { s = (s * 16807) % 2147483647; c = s % 2001 - 1000; if (k == n && c == 0) c = 1; print c } }' >"$f.pol" ;;
    pol) pol=$arg ;;
    esac
    case $kind in
    model | dense | table1x)
        if [ "$peers" = 1 ]; then
            # the polynomial for mpsolve, exactly as fiv expands it (256-bit coefficients)
            pol=$f.pol
            $fiv poly "${src[@]}" --format mpsolve >"$pol" 2>/dev/null || : >"$pol"
        fi ;;
    pol) ;;
    *) pol=$f.pol ;;
    esac
    [ ${#src[@]} -gt 0 ] || src=(--poly "$pol")
}

# one NAME CMD ROUND: one timed run under the limit, recorded in $runs (and DIR/runs); fiv's stderr kept
one() {
    local name=$1 c=$2 r=$3 line
    local -a cmd
    case $c in
    fiv) cmd=(env -u OMP_NUM_THREADS "$runproc" -t "$limit" -o "$w/run.out" -e "$w/$name.$c.err" -- "$fiv" roots "${src[@]}" --digits 16) ;;
    fiv1) cmd=(env OMP_NUM_THREADS=1 "$runproc" -t "$limit" -o "$w/run.out" -e "$w/$name.$c.err" -- "$fiv" roots "${src[@]}" --digits 16) ;;
    mps_s) cmd=("$runproc" -t "$limit" -o "$w/run.out" -e "$w/run.err" -- mpsolve -as -o16 "$pol") ;;
    mps_u) cmd=("$runproc" -t "$limit" -o "$w/run.out" -e "$w/run.err" -- mpsolve -au -o16 "$pol") ;;
    esac
    line=$("${cmd[@]}") || :
    [ -n "$line" ] || line="0 0 0 failed runproc"
    # fiv's exit status 1: computed, some root not certified (the roots column counts them)
    case $c:$line in fiv*:*" failed exit=1") line=${line/ failed / ok } ;; esac
    echo "$name $c $r $line" >>"$runs"
    [ -z "$raw" ] || echo "$name $c $r $line" >>"$raw/runs"
}

# degree NAME: fiv's own count of roots (its summary line), else the .pol file's header, else the table's 4 x modes + 1
degree() {
    local name=$1 d=""
    d=$(cat "$w/$name".fiv*.err 2>/dev/null | grep -m1 -oE '^fiv roots: [0-9]+ roots' | grep -oE '[0-9]+' || :)
    if [ -z "$d" ] && [ -s "$pol" ]; then
        # MPSolve's header: "Degree = N;" (its newer format), else the third line that is no comment
        # (type, digits, degree) of the older one; fiv poly also states it in a "! degree: N" comment
        d=$(awk '/^! degree: [0-9]+/ { print $3; exit } /^[ \t]*!/ || /^[ \t]*$/ { next }
                 /[Dd]egree *=/ { sub(/.*[Dd]egree *= */, ""); sub(/[^0-9].*/, ""); print; exit }
                 { if (++k == 3) { print $1; exit } }' "$pol")
    fi
    [ -n "$d" ] || [ ! -s "$w/$name.csv" ] || d=$(grep -vc '^#\|^subsystem' "$w/$name.csv" | awk '{ print 4 * $1 + 1 }')
    echo "${d:--}"
}

cell() { # NAME CMD: median (min-max) seconds, or why there is none
    local f t n
    f=$(runs_stat "$runs" "$1" "$2" wall)
    t=$(runs_count "$runs" "$1" "$2" timeout)
    n=$(runs_count "$runs" "$1" "$2" any)
    if [ "$n" -eq 0 ]; then printf -- "-"
    elif [ "$(runs_count "$runs" "$1" "$2" failed)" -gt 0 ]; then printf "failed"
    elif [ -z "$f" ]; then printf "> %s s" "$limit"
    else
        fmt_stat "$f"
        [ "$t" -eq 0 ] || printf "; then 1 run > %s s" "$limit"
    fi
}

run_input() { # NAME SET KIND ARG
    local name=$1 set=$2 c r
    local -a src=()
    prepare "$name" "$3" "$4"
    local -a cmds=(fiv fiv1)
    [ "$peers" = 1 ] && [ -s "$pol" ] && cmds+=(mps_s mps_u)
    # inputs whose fiv run takes under FAST_S (default 0.1 s) get ROUNDS_FAST rounds in all (default 15): a
    # few milliseconds' process swings by 10-20 % on a shared machine, more rounds narrow the median
    local all=$rounds fast
    local -a order
    for ((r = 0; r < all; r++)); do
        # odd rounds run the commands in the reverse order: none always follows the same other program
        order=("${cmds[@]}")
        [ $((r % 2)) -eq 0 ] || order=($(printf '%s\n' "${cmds[@]}" | tac))
        for c in "${order[@]}"; do
            [ "$(runs_count "$runs" "$name" "$c" timeout)$(runs_count "$runs" "$name" "$c" failed)" = 00 ] || continue
            one "$name" "$c" "$r"
        done
        if [ $r -eq $((rounds - 1)) ]; then
            fast=$(runs_stat "$runs" "$name" fiv wall | cut -d' ' -f1)
            if [ -n "$fast" ] && awk -v t="$fast" -v f="$fast_s" 'BEGIN { exit !(t < f) }'; then
                all=$((rounds > rounds_fast ? rounds : rounds_fast))
            fi
        fi
    done
    local deg best roots
    deg=$(degree "$name")
    best=$(runs_best_mps "$runs" "$name")
    roots=$(tail -1 "$w/$name.fiv.err" 2>/dev/null | sed -E 's/.*; ([0-9]+ ok, [0-9]+ cluster, [0-9]+ uncertified).*precision up to ([0-9]+) bits.*/\1; \2 bits/')
    [ -z "${SUITE_DIR:-}" ] || roots=${roots//"${SUITE_DIR%/}/"/SUITE_DIR/} # the table names no directory of this machine
    [ -z "$raw" ] || echo "$name|$set|$deg|$roots" >>"$raw/inputs"
    local row="| $name | $deg |"
    for c in fiv fiv1 mps_s mps_u; do row+=" $(cell "$name" $c) |"; done
    row+=" $(fmt_stat "$(runs_paired "$runs" "$name" fiv fiv1 wall)") |"
    if [ -n "$best" ] && [ -n "$(runs_paired "$runs" "$name" fiv "$best" wall)" ]; then
        row+=" $(fmt_stat "$(runs_paired "$runs" "$name" fiv "$best" wall)") ${best#mps_} |"
        row+=" $(fmt_stat "$(runs_paired "$runs" "$name" fiv "$best" cpu)") |"
    else
        row+=" - | - |"
    fi
    local peak
    peak=$(awk -v n="$name" '$1 == n && ($2 == "fiv" || $2 == "fiv1") && $6 > m { m = $6 } END { printf "%.0f", m / 1024 }' "$runs")
    row+=" $peak | $roots |"
    echo "$row"
}

# set_summary NAMES...: the geometric mean and the largest of the per-input median ratios
set_summary() {
    local set=$1 n best g t
    shift
    [ $# -gt 1 ] || return 0
    g=$(for n in "$@"; do
        best=$(runs_best_mps "$runs" "$n")
        # (not `[ -n ] && echo`: its false status, last in the loop, fails the pipeline under pipefail)
        [ -z "$best" ] || echo "$n $(runs_paired "$runs" "$n" fiv "$best" wall | cut -d' ' -f1)"
    done | geo_mean)
    t=$(for n in "$@"; do echo "$n $(runs_paired "$runs" "$n" fiv fiv1 wall | cut -d' ' -f1)"; done | geo_mean)
    [ -z "$g" ] || { read -r gm mx who k <<<"$g"; echo "- $set: fiv/mps over the $k inputs both finished: geometric mean **$gm**, largest **$mx** ($who)."; }
    [ -z "$t" ] || { read -r gm mx who k <<<"$t"; echo "- $set: default threads against one thread: at most **$mx** ($who) over $k inputs."; }
}

floor=$(for _ in $(seq 21); do "$runproc" /bin/true; done | awk '{ print $1 }' | sort -g | awk '{ v[NR] = $1 } END { printf "%.1f", 1000 * v[(NR + 1) / 2] }')
load0=$(cut -d' ' -f1-3 /proc/loadavg)
sec="$w/section"
{
    echo "| input | degree | fiv s | fiv 1t s | mpsolve -as s | mpsolve -au s | fiv/1t | fiv/mps | CPU fiv/mps | MiB | fiv's roots |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    for spec in "$@"; do
        set_name=${spec%%:*}
        filter=.
        [ "$spec" != "$set_name" ] && filter=${spec#*:}
        names=()
        while IFS='|' read -r name kind arg; do
            [[ $name =~ $filter ]] || continue
            run_input "$name" "$set_name" "$kind" "$arg"
            names+=("$name")
        done < <(inputs "$set_name")
        set_summary "$set_name" "${names[@]}" >>"$w/summary"
    done
} >"$w/table"
{
    echo "## Whole processes beside the mpsolve program (issue 29)"
    echo
    echo "Written by \`bench/cli_runs.sh $*\` ($(date -u '+%Y-%m-%d %H:%M UTC'), load $load0 at the start, $(cut -d' ' -f1-3 /proc/loadavg) at the end; ${rounds} rounds, ${rounds_fast} on inputs whose fiv run took under ${fast_s} s, each run limited to ${limit} s)."
    [ -z "${FIV:-}" ] || echo "fiv: \`$FIV\` ($("$fiv" --version 2>/dev/null | head -1))."
    echo "Wall seconds of whole processes, median (min-max), each timed by bench/tools/runproc (its floor, /bin/true, ${floor} ms here):"
    echo "\`fiv roots ... --digits 16\` with default settings (fiv), the same with OMP_NUM_THREADS=1 (fiv 1t), \`mpsolve -as -o16\`"
    echo "(secsolve) and \`mpsolve -au -o16\` (unisolve) on the polynomial fiv poly writes. fiv/1t and fiv/mps are ratios taken"
    echo "round by round (fiv against MPSolve's faster command by median, named after it), median (min-max) over the rounds;"
    echo "CPU fiv/mps the same of CPU time (user + system); MiB: fiv's peak resident memory."
    echo
    cat "$w/table"
    if [ -s "$w/summary" ]; then echo; cat "$w/summary"; fi
} >"$sec"
cat "$sec"
[ $write -eq 0 ] || replace_section bench/RESULTS.md "Whole processes beside the mpsolve program (issue 29)" "$sec"
