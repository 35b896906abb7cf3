# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the tests of output that is complete or absent (cli_write_errors.sh, cli_outdir.sh,
# cli_interrupt.sh, cli_study_output.sh). Source it, then call: output_setup NAME "$@"
#   FIV   the program (absolute), or exit 77 (skipped) when $1 is not one
#   T     a scratch folder, removed at exit; the current folder
#   check NAME PROBLEMS      passes when PROBLEMS is empty, else prints them and the tail of $T/err
#   check_that NAME TEST     passes when the shell test TEST (a string, evaluated) holds
#   leftovers NAME           what is beside NAME in the current folder: .NAME.fiv-* (temporary folders, lock)
#   snapshot DIR [ARGS]      checksums of DIR's files (ARGS: more find(1) tests, e.g. ! -name report.md)
#   output_done              the summary line, and the script's status
output_setup() {
    local name=$1
    FIV=${2:-}
    if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
        echo "$name: fiv program '${FIV}' not given or not executable; skipping" >&2
        exit 77
    fi
    case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
    T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_$name.XXXXXX") || exit 1
    trap 'rm -rf "$T"' EXIT
    cd "$T" || exit 1
    pass=0 fail=0
}
check() {
    if [ -z "$2" ]; then pass=$((pass + 1)); echo "ok   $1"
    else
        fail=$((fail + 1))
        echo "FAIL $1:$2"
        [ -f "$T/err" ] && tail -n 5 "$T/err" | sed 's/^/     | /'
    fi
}
check_that() { if eval "$2"; then check "$1" ""; else check "$1" " not [ $2 ]"; fi; }
leftovers() { ls -A | grep -E "^\.$1\.fiv-" | tr '\n' ' '; }
snapshot() {
    local dir=$1
    shift
    (cd "$dir" && find . -type f "$@" -exec md5sum {} + | sort)
}
output_done() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
