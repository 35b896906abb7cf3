#!/usr/bin/env bash
# Memcheck over a representative subset of fiv runs (a build without sanitizers: ASan and valgrind do
# not mix). Usage: tests/valgrind.sh PATH_TO_FIV. Fails on any memcheck error or a definite leak.
set -u
fiv=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '7\n-3\n0\n2\n' > "$work/p.txt"
printf '0.5 0.5\n0.5 -0.5\n-1.5 0\n' > "$work/r.txt"
cases=(
  "roots --function E1 --modes pin2,pin3,disc5 --kn 2e6 --epsN0 10"
  "roots --function D --modes pin2,pin3,disc5 --method modal"
  "roots --function E2 --modes pin3,disc4 --kn 2e6 --epsN0 10 --method gsl"
  "roots --poly $work/p.txt --digits 30"
  "certify --poly $work/p.txt --roots $work/r.txt"
  "poly --function E1 --kn 2e6 --epsN0 10 --prec 128"
  "perturb --function D --modes pin2,pin3,disc5 --trials 3 --samples 3 --threads 1"
  "roots --poly $work/missing.txt"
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
