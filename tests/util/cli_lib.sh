# SPDX-License-Identifier: GPL-3.0-or-later
# The helpers the command-line test scripts share (sourced, after `set -u`):
#   in_tempdir NAME        a fresh temporary folder $T (removed at exit) as the working folder;
#   run_fiv ARGS...        runs $FIV ARGS (at most 300 s), standard input /dev/null; sets RC, and OUT
#                          and ERR (files in $T holding its stdout and stderr);
#   run_fiv_in FILE ARGS   the same with standard input from FILE;
#   report NAME PROBLEMS   "ok   NAME" when PROBLEMS is empty, else "FAIL NAME:PROBLEMS" with, when a
#                          command was run (RC, OUT, ERR set), its exit status, stderr and stdout;
#   refused NAME WHERE FILE ARGS...  fiv ARGS (stdin FILE) exits 2, writes one line on stderr holding
#                          WHERE and nothing on stdout: reported as NAME;
#   col NAME               the column NAME of the CSV in $OUT, one value per row;
#   finish                 the count line; the script's exit status (0 when nothing failed).
pass=0
fail=0
ncase=0
if command -v timeout >/dev/null 2>&1; then TIMEOUT=(timeout 300); else TIMEOUT=(); fi
in_tempdir() {
    T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_$1.XXXXXX") || { echo "$1: mktemp -d failed" >&2; exit 1; }
    trap 'rm -rf "$T"' EXIT
    cd "$T" || exit 1
}
run_fiv_in() {
    local in=$1
    shift
    ncase=$((ncase + 1))
    OUT=$T/$ncase.stdout
    ERR=$T/$ncase.stderr
    "${TIMEOUT[@]}" "$FIV" "$@" <"$in" >"$OUT" 2>"$ERR"
    RC=$?
}
run_fiv() { run_fiv_in /dev/null "$@"; }
report() {
    if [ -z "$2" ]; then
        pass=$((pass + 1))
        echo "ok   $1"
        return
    fi
    fail=$((fail + 1))
    echo "FAIL $1:$2"
    if [ -n "${ERR:-}" ]; then
        echo "     exit status ${RC:-?}; stderr:"
        head -n 5 "$ERR" | sed 's/^/       | /'
        head -n 5 "$OUT" | sed 's/^/       > /'
    fi
}
refused() {
    local name=$1 where=$2 in=$3
    shift 3
    run_fiv_in "$in" "$@"
    local p=""
    [ "$RC" -eq 2 ] || p+=" exit $RC, expected 2;"
    [ -s "$OUT" ] && p+=" stdout not empty;"
    [ "$(wc -l <"$ERR")" -eq 1 ] || p+=" stderr is not one line;"
    grep -Fq -e "$where" "$ERR" || p+=" message does not contain '$where';"
    report "$name" "$p"
}
col() {
    awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next } { print $c }' "$OUT"
}
finish() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
