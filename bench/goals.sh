#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Issue 29's goals in one table, every figure measured in this one run (whole processes, bench/cli_runs.sh
# and its runner bench/tools/runproc): for each goal the target, the measured figure (median, and min-max
# over the rounds) and met or not met by the rule stated beside it. The inputs:
#   - the paper's p_E1 (E1_cw), the dense 128-mode tables digits40 and rounded (degree 513), x^2000 - 1 and,
#     when SUITE_DIR names MPSolve's test polynomials, the suite: ROUNDS rounds (default 5), LIMIT s each
#     (default 30), fiv (default threads), fiv with one thread, mpsolve -as and -au;
#   - the dense digits40 tables of 500, 1000 and 2500 modes (degrees 2001, 4001, 10001): ROUNDS_LARGE rounds
#     (default 3), LIMIT_LARGE s each (default 120), fiv and fiv with one thread; mpsolve only with
#     MPSOLVE_LARGE=1 (it takes minutes from degree 2001 on, and no goal there is a ratio to it).
# A full run takes about 15-25 minutes on 2 cores (most of it the degree-4001 and 10001 tables and
# MPSolve's -au on the 513s and x^2000 - 1). --quick: 3 rounds, the large tables only to degree 2001 with a
# 30 s limit (about 7 minutes). --write replaces the section "## Issue 29's goals, whole processes in one
# run" at the end of bench/RESULTS.md. --raw DIR keeps the runs in DIR (a new directory); --from DIR
# prints the table again from such a directory without running anything (the run's options, limits and
# times as it recorded them). SMALL and LARGE replace the two groups' inputs (below).
# Usage: [SUITE_DIR=DIR] bench/goals.sh [--write] [--quick] [--raw DIR | --from DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/cli_lib.sh
args="$*"
write=0
quick=0
keep=
from=
usage="usage: [SUITE_DIR=DIR] bench/goals.sh [--write] [--quick] [--raw DIR | --from DIR]"
while [ $# -gt 0 ]; do
    case $1 in
    --write) write=1 ;;
    --quick) quick=1 ;;
    --raw) keep=${2:?$usage}; shift ;;
    --from) from=${2:?$usage}; shift ;;
    *) echo "$usage" >&2; exit 2 ;;
    esac
    shift
done
rounds=${ROUNDS:-5}
limit=${LIMIT:-30}
rounds_large=${ROUNDS_LARGE:-3}
rounds_fast=${ROUNDS_FAST:-15} # cli_runs.sh: inputs whose fiv run takes under FAST_S s get this many rounds
fast_s=${FAST_S:-0.1}
limit_large=${LIMIT_LARGE:-120}
large='^dense_(500|1000|2500)_digits40$'
if [ $quick -eq 1 ]; then
    rounds=3 rounds_large=3 limit_large=30 large='^dense_500_digits40$'
fi
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
raw=${keep:-${from:-$w/raw}}
[ -z "$keep" ] || [ ! -e "$keep/runs" ] || { echo "goals.sh: $keep/runs exists: --raw wants a new directory" >&2; exit 2; }
runs=$raw/runs
load0=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date -u '+%Y-%m-%d %H:%M UTC')

# SMALL and LARGE (each a space-separated list of cli_runs.sh's SET:REGEX) replace the two groups' inputs,
# to try the script in a minute (SMALL='paper:^E1_cw$' LARGE='dense:^dense_128_exact$'); the table's rows
# for inputs not run say so
if [ -n "${SMALL+set}" ]; then read -r -a small <<<"$SMALL"; else small=(paper:'^E1_cw$' dense:'^dense_128_(digits40|rounded)$' structured:'^x\^2000-1$'); fi
if [ -n "${LARGE+set}" ]; then read -r -a large_sets <<<"$LARGE"; else large_sets=(dense:"$large"); fi
suite_note=""
if [ -n "${SUITE_DIR:-}" ] && ls "$SUITE_DIR"/*.pol >/dev/null 2>&1; then
    [ -n "${SMALL+set}" ] || small+=(suite)
else
    suite_note="MPSolve's suite not run: SUITE_DIR does not name a directory of its .pol files."
    [ -n "$from" ] || echo "goals.sh: $suite_note" >&2
fi
if [ -n "$from" ]; then # the run's own times, loads and options
    IFS='|' read -r start load0 end load1 args rounds limit rounds_large limit_large rounds_fast fast_s <"$from/meta"
    if awk -F'|' '$2 == "suite" { f = 1 } END { exit !f }' "$raw/inputs"; then suite_note=""; fi
else
    mkdir -p "$raw"
    : >"$raw/small.md"
    : >>"$raw/inputs"
    : >>"$raw/runs"
    : >"$raw/large.md"
    [ ${#small[@]} -eq 0 ] || ROUNDS=$rounds ROUNDS_FAST=$rounds_fast FAST_S=$fast_s LIMIT=$limit bash bench/cli_runs.sh --raw "$raw" "${small[@]}" >"$raw/small.md"
    [ ${#large_sets[@]} -eq 0 ] || ROUNDS=$rounds_large LIMIT=$limit_large PEERS=${MPSOLVE_LARGE:-0} bash bench/cli_runs.sh --raw "$raw" "${large_sets[@]}" >"$raw/large.md"
    end=$(date -u '+%H:%M UTC')
    load1=$(cut -d' ' -f1-3 /proc/loadavg)
    echo "$start|$load0|$end|$load1|$args|$rounds|$limit|$rounds_large|$limit_large|$rounds_fast|$fast_s" >"$raw/meta"
fi

# FPML (Cameron and Steckley's double Laguerre-Aberth, Fortran, uncertified) cannot be built here: its times
# are copied from another run. Source: FPML, measured on this machine in December 2026, a whole process
# (gfortran -O2, a small driver, FPML's default 30 iterations), load 1.2-2.8; it cannot run at degree 4001
# and 10001 (the coefficients' exponents pass double's range even after scaling).
fpml_s() { # DEGREE: FPML's wall seconds on the paper's p_E1 (65) and the dense family (513, 2001)
    case $1 in 65) echo 0.0042 ;; 513) echo 0.02 ;; 2001) echo 0.19 ;; esac
}

degree_of() { awk -F'|' -v n="$1" '$1 == n { print $3; exit }' "$raw/inputs"; }
ran() { awk -F'|' -v n="$1" '$1 == n { f = 1 } END { exit !f }' "$raw/inputs"; }
# figure "median min max n": "median (min-max)" with 3 significant digits
figure() { fmt_stat "$1" 3; }
# verdict MEDIAN RULE TARGET: met when MEDIAN RULE TARGET holds (RULE <= or <)
verdict() {
    if [ -z "$1" ]; then echo "not measured"
    elif awk -v a="$1" -v b="$3" -v r="$2" 'BEGIN { exit !(r == "<" ? a + 0 < b + 0 : a + 0 <= b + 0) }'; then echo "**met**"
    else echo "not met"; fi
}
row() { echo "| $1 | $2 | $3 | $4 |"; }

# ratio_goal NAME LABEL TARGET: fiv against MPSolve's faster command, round by round
ratio_goal() {
    local name=$1 label=$2 target=$3 best s
    if ! ran "$name"; then row "$label" "<= $target x" "not run" "not measured"; return; fi
    best=$(runs_best_mps "$runs" "$name")
    s=$([ -z "$best" ] || runs_paired "$runs" "$name" fiv "$best" wall)
    if [ -z "$s" ]; then row "$label" "<= $target x" "$(wall_or_limit "$name" fiv) against MPSolve's $(wall_or_limit "$name" mps_s) / $(wall_or_limit "$name" mps_u)" "not measured"; return; fi
    row "$label" "<= $target x MPSolve's best" "$(figure "$s") x \`mpsolve -a${best#mps_}\` (CPU $(figure "$(runs_paired "$runs" "$name" fiv "$best" cpu)") x)" "$(verdict "${s%% *}" "<=" "$target")"
}
wall_or_limit() { # NAME CMD: the median seconds, or why there is none
    local s
    s=$(runs_stat "$runs" "$1" "$2" wall)
    if [ -n "$s" ]; then echo "$(figure "$s") s"
    elif [ "$(runs_count "$runs" "$1" "$2" timeout)" -gt 0 ]; then echo "> $(limit_of "$1") s (the limit)"
    elif [ "$(runs_count "$runs" "$1" "$2" any)" -gt 0 ]; then echo "failed"
    else echo "not run"; fi
}
limit_of() { case $1 in dense_500_* | dense_1000_* | dense_2500_*) echo "$limit_large" ;; *) echo "$limit" ;; esac; }
# seconds_goal NAME LABEL TARGET_S: fiv's own wall time with default threads
seconds_goal() {
    local name=$1 s
    s=$(runs_stat "$runs" "$name" fiv wall)
    if ! ran "$name"; then row "$2" "<= $3 s" "not run" "not measured"
    elif [ -z "$s" ]; then row "$2" "<= $3 s" "$(wall_or_limit "$name" fiv)" "not met"
    else row "$2" "<= $3 s" "$(figure "$s") s (CPU $(figure "$(runs_stat "$runs" "$name" fiv cpu)") s)" "$(verdict "${s%% *}" "<=" "$3")"; fi
}
memory_goal() { # NAME LABEL: fiv's peak resident memory under 2 GiB (at the limit too: the peak so far)
    local name=$1 kb
    ran "$name" || { row "$2" "< 2 GiB" "not run" "not measured"; return; }
    kb=$(awk -v n="$name" '$1 == n && $2 == "fiv" && $6 > m { m = $6 } END { print m + 0 }' "$runs")
    local what
    what=$(awk -v k="$kb" 'BEGIN { printf "%.0f MiB", k / 1024 }')
    local v
    v=$(verdict "$kb" "<" 2097152)
    if [ "$(runs_count "$runs" "$name" fiv timeout)" -gt 0 ]; then # the peak so far: a lower bound
        what+=" (when stopped at the limit)"
        [ "$v" != "**met**" ] || v="not known (a lower bound)"
    fi
    row "$2" "< 2 GiB" "$what" "$v"
}
# slope: least squares of log(fiv's median time) on log(degree) over the dense digits40 tables measured; a
# table that passed the limit enters at the limit, a lower bound on its time, and so (its degree being above
# the mean) on the slope. The spread: the same fit round by round (round r's time at each degree).
slope_goal() {
    local pts="" n s t d r
    for n in dense_128_digits40 dense_500_digits40 dense_1000_digits40 dense_2500_digits40; do
        ran "$n" || continue
        d=$(degree_of "$n")
        s=$(runs_stat "$runs" "$n" fiv wall)
        if [ -n "$s" ]; then pts+="$d ${s%% *} exact"$'\n'
        elif [ "$(runs_count "$runs" "$n" fiv timeout)" -gt 0 ]; then pts+="$d $(limit_of "$n") bound"$'\n'; fi
    done
    local fit
    fit=$(printf '%s' "$pts" | awk 'NF { x[++n] = log($1); y[n] = log($2); deg[n] = $1; if ($3 == "bound") b = b " " $1 }
        END { if (n < 2) exit; for (i = 1; i <= n; i++) { mx += x[i]; my += y[i] } mx /= n; my /= n
              for (i = 1; i <= n; i++) { sxy += (x[i] - mx) * (y[i] - my); sxx += (x[i] - mx) ^ 2 }
              printf "%.2f %d-%d%s\n", sxy / sxx, deg[1], deg[n], b }')
    if [ -z "$fit" ]; then row "slope of log time on log degree, dense digits40" "<= 2.0" "fewer than two degrees measured" "not measured"; return; fi
    read -r t r rest <<<"$fit"
    # round by round: the fit of each round's times, over the tables that finished that round
    local spread
    spread=$(for n in dense_128_digits40 dense_500_digits40 dense_1000_digits40 dense_2500_digits40; do
        awk -v n="$n" -v d="$(degree_of "$n")" '$1 == n && $2 == "fiv" && $7 == "ok" { print $3, d, $4 }' "$runs"
    done | awk '{ x[$1, ++k[$1]] = log($2); y[$1, k[$1]] = log($3) }
        END { for (r in k) { m = k[r]; if (m < 2) continue; mx = my = sxy = sxx = 0
                  for (i = 1; i <= m; i++) { mx += x[r, i]; my += y[r, i] } mx /= m; my /= m
                  for (i = 1; i <= m; i++) { sxy += (x[r, i] - mx) * (y[r, i] - my); sxx += (x[r, i] - mx) ^ 2 }
                  s = sxy / sxx; lo = c++ == 0 || s < lo ? s : lo; hi = c == 1 || s > hi ? s : hi }
              if (c > 1) printf " (rounds %.2f-%.2f, over the tables each round finished)", lo, hi }')
    local label="slope of log time on log degree, dense digits40, least squares over degrees $r"
    if [ -n "$rest" ]; then # a lower bound decides only against the goal
        local v="not known (a lower bound)"
        [ "$(verdict "$t" "<=" 2.0)" = "**met**" ] || v="not met"
        row "$label" "<= 2.0" "at least $t (degree $rest entered at its limit)$spread" "$v"
    else row "$label" "<= 2.0" "$t$spread" "$(verdict "$t" "<=" 2.0)"; fi
}
fpml_goal() { # NAME: fiv's time against FPML's (another run), at most 10x
    local name=$1 d f s
    ran "$name" || return 0
    d=$(degree_of "$name")
    f=$(fpml_s "$d")
    [ -n "$f" ] || return 0
    s=$(runs_stat "$runs" "$name" fiv wall)
    if [ -z "$s" ]; then row "$name (degree $d) within 10x of FPML's $f s" "<= 10 x" "$(wall_or_limit "$name" fiv)" "not met"; return; fi
    local q
    q=$(awk -v f="$f" '{ print $1 / f, $2 / f, $3 / f, $4 }' <<<"$s")
    row "$name (degree $d) within 10x of FPML's $f s" "<= 10 x" "$(figure "$q") x" "$(verdict "${q%% *}" "<=" 10)"
}
suite_goals() {
    [ -z "$suite_note" ] || { row "MPSolve's suite" "every <= 1.0 x, geometric mean <= 0.2" "$suite_note" "not measured"; return; }
    local g
    g=$(awk -F'|' '$2 == "suite" { print $1 }' "$raw/inputs" | while read -r n; do
        best=$(runs_best_mps "$runs" "$n")
        [ -z "$best" ] || echo "$n $(runs_paired "$runs" "$n" fiv "$best" wall | cut -d' ' -f1)"
    done | geo_mean)
    if [ -z "$g" ]; then row "MPSolve's suite" "every <= 1.0 x" "no polynomial both solved" "not measured"; return; fi
    read -r gm mx who k <<<"$g"
    row "MPSolve's suite: the largest fiv/MPSolve's best (per polynomial: the median of the rounds)" "<= 1.0 x on every polynomial" "$mx ($who; $k polynomials both solved)" "$(verdict "$mx" "<=" 1.0)"
    row "MPSolve's suite: geometric mean of the same" "<= 0.2" "$gm" "$(verdict "$gm" "<=" 0.2)"
}
threads_goal() { # every input: fiv's default threads against one thread, round by round
    local g worst s over
    cut -d'|' -f1 "$raw/inputs" | while read -r n; do
        s=$(runs_paired "$runs" "$n" fiv fiv1 wall)
        [ -z "$s" ] || echo "$n ${s%% *}"
    done >"$w/threads"
    g=$(geo_mean <"$w/threads")
    [ -n "$g" ] || { row "default threads against one thread" "<= 1.1 x on every input" "no input both finished" "not measured"; return; }
    read -r _ mx worst k <<<"$g"
    over=$(awk '$2 > 1.1 { n++ } END { print n + 0 }' "$w/threads")
    s=$(runs_paired "$runs" "$worst" fiv fiv1 wall)
    # CPU time shows a team that spins where the wall time of a small input is mostly noise
    row "default threads ($(nproc) here) against OMP_NUM_THREADS=1, the worst input's median of the rounds" "<= 1.1 x on every input" \
        "$(figure "$s") x ($worst; CPU $(figure "$(runs_paired "$runs" "$worst" fiv fiv1 cpu)") x); $over of $k inputs above 1.1" "$(verdict "$mx" "<=" 1.1)"
}

{
    echo "## Issue 29's goals, whole processes in one run"
    echo
    echo "Written by \`bench/goals.sh $args\` ($start to $end, load $load0 at the start, $load1 at the end)."
    echo "Every figure is from this run: whole processes timed by bench/tools/runproc, the commands of an input in turn,"
    echo "$rounds rounds (limit $limit s) on the small inputs (${rounds_fast:-$rounds} on those whose fiv run took under ${fast_s:-0} s) and $rounds_large (limit $limit_large s) on the dense tables of degree 2001 and"
    echo "above. A ratio is taken round by round and quoted as the median (min-max) of the rounds; a goal is met when that"
    echo "median (for a time, fiv's median) meets the target; on inputs of a few milliseconds single ratios within about"
    echo "10 % of 1 are noise on a shared machine (the min-max says how much). MPSolve's best is the faster of \`mpsolve -as -o16\` and"
    echo "\`-au -o16\` (by median) on the polynomial fiv poly writes. FPML's times are not from this run: FPML, measured on"
    echo "this machine in December 2026, a whole process (65: 4.2 ms, 513: 0.02 s, 2001: 0.19 s; it cannot run at 4001"
    echo "and 10001); which dense variant it was given is not recorded, so each variant measured at its degree is compared."
    echo
    echo "| goal | target | measured | met |"
    echo "|---|---|---|---|"
    ratio_goal dense_128_digits40 "dense 513 (128 modes, digits40) against MPSolve" 0.1
    ratio_goal dense_128_rounded "dense 513 (128 modes, rounded) against MPSolve" 0.1
    seconds_goal dense_500_digits40 "dense 2001 (500 modes, digits40), default threads ($(nproc) here)" 2
    seconds_goal dense_1000_digits40 "dense 4001 (1000 modes, digits40), default threads ($(nproc) here)" 6
    seconds_goal dense_2500_digits40 "dense 10001 (2500 modes, digits40), default threads ($(nproc) here)" 30
    memory_goal dense_2500_digits40 "dense 10001: fiv's peak memory"
    slope_goal
    fpml_goal E1_cw
    fpml_goal dense_128_digits40
    fpml_goal dense_128_rounded
    fpml_goal dense_500_digits40
    ratio_goal "x^2000-1" "x^2000 - 1 against MPSolve" 1.0
    suite_goals
    threads_goal
    ratio_goal E1_cw "the paper's p_E1 (mu 0.5) against MPSolve (issue 29: no regression from 0.05 x, an in-process figure)" 0.05
    echo
    echo "### The runs behind it"
    echo
    grep -E '^(\||- )' "$raw/small.md" || :
    echo
    grep -E '^(\||- )' "$raw/large.md" || :
    [ -z "$suite_note" ] || { echo; echo "$suite_note"; }
} >"$w/section"
cat "$w/section"
[ $write -eq 0 ] || replace_section bench/RESULTS.md "Issue 29's goals, whole processes in one run" "$w/section"
