#!/usr/bin/env bash
# SIGINT during a long run stops fiv with one line, status 130, no output and no file under a final name.
# Usage: cli_interrupt.sh FIV SHARED_DIR
set -u
fiv=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi; }
"$fiv" perturb --function E1 --kn 2e6 --epsN0 10 --trials 100000 --out "$work/o" > "$work/out" 2> "$work/err" &
pid=$!
sleep 2
kill -INT $pid
wait $pid
rc=$?
check "exit status 130 after SIGINT (got $rc)" '[ $rc -eq 130 ]'
check "one line on stderr" '[ $(wc -l < "$work/err") -eq 1 ] && grep -q interrupted "$work/err"'
check "nothing on stdout" '[ ! -s "$work/out" ]'
check "no file under a final name in --out" '[ ! -e "$work/o/roots.csv" ] && [ ! -e "$work/o/clouds.csv" ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
