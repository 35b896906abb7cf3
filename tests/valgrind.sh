#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Memcheck over a representative subset of fiv runs (a build without sanitizers: ASan and valgrind do
# not mix). Usage: tests/valgrind.sh PATH_TO_FIV. Fails on any memcheck error or a definite leak.
set -u
fiv=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '7\n-3\n0\n2\n' > "$work/p.txt"
printf '0.5 0.5\n0.5 -0.5\n-1.5 0\n' > "$work/r.txt"
printf 're,im\n1,2\nnan,0\n' > "$work/r_bad.csv"
printf '0\n0\n0\n-1\n3\n-3\n1\n' > "$work/zeros_mult3.txt" # s^3 (s - 1)^3
printf '1\n1e700\n1\n' > "$work/gsl_range.txt" # beyond double's range for GSL even scaled
"$fiv" roots --function E1 --modes pin2,pin3,disc5 --kn 2e6 --method gsl > "$work/gsl.csv" 2>/dev/null
cases=(
  "roots --function E1 --modes pin2,pin3,disc5 --kn 2e6 --epsN0 10"
  "roots --function D --modes pin2,pin3,disc5 --method modal"
  "roots --function E2 --modes pin3,disc4 --kn 2e6 --epsN0 10 --method gsl"
  "roots --poly $work/p.txt --digits 30"
  "certify --poly $work/p.txt --roots $work/r.txt"
  "poly --function E1 --kn 2e6 --epsN0 10 --prec 128"
  "perturb --function D --modes pin2,pin3,disc5 --trials 3 --samples 3 --threads 1"
  "roots --poly $work/missing.txt"
  "roots --poly $work/zeros_mult3.txt --digits 20"
  "roots --function E1 --modes pin2,pin3,disc5 --kn 2e6 --prec double"
  "certify --function E1 --modes pin2,pin3,disc5 --kn 2e6 --roots $work/gsl.csv"
  "certify --poly $work/p.txt --roots $work/r_bad.csv"
  "locus --modes pin2,pin3 --function E1 --kn 2e6 --sweep mu=0.4:0.6:3"
  "roots --poly $work/gsl_range.txt --method gsl"
  "roots --modes pin2,pin3,disc5 --zeta 0"
  "reduce --freq 3000 --mu -0.5 --samples 5"
  "roots --poly $here/data/wilkinson40.txt --digits 16" # the secular restarts (34 noise roots)
)
pass=0 fail=0
for c in "${cases[@]}"; do
  # shellcheck disable=SC2086
  valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
    "$fiv" $c > "$work/out" 2> "$work/err"
  rc=$?
  if [ $rc -eq 99 ]; then
    fail=$((fail + 1)); echo "FAIL (memcheck): fiv $c"; cat "$work/err"
  else
    pass=$((pass + 1)); echo "ok   (exit $rc): fiv $c"
  fi
done
echo "valgrind: $pass passed, $fail failed"
[ $fail -eq 0 ]
