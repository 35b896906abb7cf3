#!/usr/bin/env bash
# fiv roots --method double|gsl --certify: the double results judged like fiv certify does.
# Usage: cli_roots_certify.sh FIV SHARED_DIR
set -u
fiv=$1
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '2\n-3\n1\n' > "$work/q.txt"
"$fiv" roots --poly "$work/q.txt" --method gsl --certify > "$work/o1" 2> "$work/e1"; rc=$?
check "exact roots of (s-1)(s-2) from GSL are certified ok, exit 0" '[ $rc -eq 0 ] && [ $(grep -c ",ok," "$work/o1") -eq 2 ]'
check "the certify columns come first" 'head -1 "$work/o1" | grep -q "^re,im,radius,correct_digits,status"'
# The paper's E1: GSL on the double-rounded coefficients; the rows reported with fewer than 6 correct
# digits are the rows marked wrong, and there are some (PHYSICS.md: 28 of 65 wrong by > 1e-6).
"$fiv" roots --function E1 --mu 0.5 --kn 2e6 --epsN0 10 --method gsl --certify > "$work/o2" 2> "$work/e2"; rc=$?
low=$(awk -F, 'NR > 1 && $4 < 6' "$work/o2" | wc -l)
wrong=$(awk -F, 'NR > 1 && $5 == "wrong"' "$work/o2" | wc -l)
check "E1 with GSL: exit 1 (some not certified)" '[ $rc -eq 1 ]'
check "E1 with GSL: between 20 and 40 roots below 6 digits (got $low)" '[ $low -ge 20 ] && [ $low -le 40 ]'
check "E1 with GSL: every root below 6 digits is wrong ($low low, $wrong wrong)" '[ $low -eq $wrong ]'
"$fiv" roots --function E1 --method aberth --certify > "$work/o3" 2> "$work/e3"; rc=$?
check "--certify without a double method is refused with one line" '[ $rc -eq 2 ] && [ ! -s "$work/o3" ] && [ $(wc -l < "$work/e3") -eq 1 ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
