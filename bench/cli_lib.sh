# SPDX-License-Identifier: GPL-3.0-or-later
# shellcheck shell=bash
# The figures bench/cli_runs.sh and bench/goals.sh take from a file of timed runs (sourced). One run a line:
#   INPUT COMMAND ROUND WALL_S CPU_S PEAK_KB STATUS CODE
# as bench/tools/runproc prints them (STATUS ok, failed or timeout; fiv's exit status 1, some root not
# certified, is recorded as ok: its counts are in the roots column). COMMAND is one of fiv (default
# threads), fiv1 (OMP_NUM_THREADS=1), mps_s (mpsolve -as -o16), mps_u (mpsolve -au -o16).
#   runs_stat RUNS INPUT CMD FIELD       "median min max n" of FIELD (wall, cpu, peak) over the finished runs
#   runs_count RUNS INPUT CMD STATUS     how many runs ended so (STATUS any: how many runs)
#   runs_paired RUNS INPUT A B FIELD     "median min max n" of A/B taken round by round (rounds both finished)
#   runs_best_mps RUNS INPUT             mps_s or mps_u: the one with the lower median wall time (empty: neither finished)
#   geo_mean                             the geometric mean, "max" and its name, of "NAME RATIO" lines on stdin
#   replace_section RESULTS HEADING FILE the section "## HEADING" of RESULTS (to the next "## ") dropped, FILE's at the end

runs_awk() { # MODE RUNS INPUT A B FIELD: the one awk program behind the figures
    awk -v mode="$1" -v input="$3" -v a="$4" -v b="${5:-}" -v field="${6:-wall}" '
        function median(v, n,    i, j, t) {
            for (i = 2; i <= n; i++) { t = v[i]; for (j = i - 1; j >= 1 && v[j] > t; j--) v[j + 1] = v[j]; v[j + 1] = t }
            return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
        }
        BEGIN { col = field == "cpu" ? 5 : field == "peak" ? 6 : 4 }
        $1 != input { next }
        mode == "stat" && $2 == a && $7 == "ok" { v[++n] = $col; lo = n == 1 || $col < lo ? $col : lo; hi = n == 1 || $col > hi ? $col : hi }
        mode == "count" && $2 == a && ($7 == b || b == "any") { n++ }
        mode == "paired" && $7 == "ok" && ($2 == a || $2 == b) { x[$2, $3] = $col; r[$3] = 1 }
        END {
            if (mode == "count") { print n + 0; exit }
            if (mode == "paired") {
                for (k in r) if (((a, k) in x) && ((b, k) in x) && x[b, k] > 0) {
                    q = x[a, k] / x[b, k]; v[++n] = q; lo = n == 1 || q < lo ? q : lo; hi = n == 1 || q > hi ? q : hi }
            }
            if (n) print median(v, n), lo, hi, n
        }' "$2"
}
runs_stat() { runs_awk stat "$1" "$2" "$3" "" "$4"; }
runs_count() { runs_awk count "$1" "$2" "$3" "$4"; }
runs_paired() { runs_awk paired "$1" "$2" "$3" "$4" "$5"; }
runs_best_mps() {
    local s u
    s=$(runs_stat "$1" "$2" mps_s wall | cut -d' ' -f1)
    u=$(runs_stat "$1" "$2" mps_u wall | cut -d' ' -f1)
    if [ -n "$s" ] && { [ -z "$u" ] || awk -v s="$s" -v u="$u" 'BEGIN { exit !(s <= u) }'; }; then echo mps_s
    elif [ -n "$u" ]; then echo mps_u; fi
}
geo_mean() {
    awk '$2 > 0 { s += log($2); n++; if ($2 > m) { m = $2; who = $1 } }
         END { if (n) printf "%.3f %.3f %s %d\n", exp(s / n), m, who, n }'
}
# fmt_stat "median min max n" [DIGITS]: "median (min-max)", "median" for one value, "-" for none
fmt_stat() {
    [ -n "$1" ] || { printf -- "-"; return 0; }
    awk -v d="${2:-3}" '{ f = "%." d "g"; if ($4 > 1) printf f " (" f "-" f ")", $1, $2, $3; else printf f, $1 }' <<<"$1"
}
replace_section() {
    local rest
    rest=$(mktemp)
    awk -v h="## $2" '$0 == h { skip = 1; next } /^## / { skip = 0 } !skip' "$1" >"$rest"
    { cat "$rest"; echo; cat "$3"; } >"$1"
    rm -f "$rest"
}
