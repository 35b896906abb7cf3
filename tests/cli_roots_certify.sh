#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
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
# digits are the rows marked wrong, and there are some (doc/model.md: 28 of 65 wrong by > 1e-6).
"$fiv" roots --function E1 --mu 0.5 --kn 2e6 --epsN0 10 --method gsl --certify > "$work/o2" 2> "$work/e2"; rc=$?
low=$(awk -F, 'NR > 1 && $4 < 6' "$work/o2" | wc -l)
wrong=$(awk -F, 'NR > 1 && $5 == "wrong"' "$work/o2" | wc -l)
check "E1 with GSL: exit 1 (some not certified)" '[ $rc -eq 1 ]'
check "E1 with GSL: between 20 and 40 roots below 6 digits (got $low)" '[ $low -ge 20 ] && [ $low -le 40 ]'
check "E1 with GSL: every root below 6 digits is wrong ($low low, $wrong wrong)" '[ $low -eq $wrong ]'
# Chebyshev T_64 (its coefficients as awk's doubles hold them): fiv double's discs merge into one
# cluster, but what is judged is each double approximation, not the cluster's centre: many of them are
# right (the centre, 0, would be one value wrong 64 times).
awk 'BEGIN { n = 64; for (k = 0; k <= n; k++) t[0, k] = t[1, k] = 0; t[0, 0] = 1; t[1, 1] = 1
    for (m = 2; m <= n; m++) for (k = 0; k <= m; k++) t[m, k] = (k ? 2 * t[m - 1, k - 1] : 0) - t[m - 2, k]
    for (k = 0; k <= n; k++) printf "%.0f\n", t[n, k] }' > "$work/cheb64.txt"
"$fiv" roots --poly "$work/cheb64.txt" --method double --certify > "$work/o4" 2> "$work/e4"
distinct=$(awk -F, 'NR > 1 && $5 != "missing" { print $1 "," $2 }' "$work/o4" | sort -u | wc -l)
okc=$(awk -F, 'NR > 1 && $5 == "ok"' "$work/o4" | wc -l)
check "T_64 with fiv double: 64 distinct approximations judged (got $distinct), at least 20 ok (got $okc)" \
    '[ $distinct -eq 64 ] && [ $okc -ge 20 ]'
"$fiv" roots --function E1 --method aberth --certify > "$work/o3" 2> "$work/e3"; rc=$?
check "--certify without a double method is refused with one line" '[ $rc -eq 2 ] && [ ! -s "$work/o3" ] && [ $(wc -l < "$work/e3") -eq 1 ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
