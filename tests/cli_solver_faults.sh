#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The solver under fault, through the command line (issue: hostile input). Each case states what must
# happen and checks the roots themselves where there are any:
#   coefficients beyond double's range  certified roots at 1e-200 and 1e+150 (exit 0)
#   NaN, Inf coefficients               refused, exit 2, one line naming file and line
#   zero polynomial                     refused, exit 2
#   degree 0                            no roots, exit 0, a header and nothing else
#   leading zeros                       the degree drops: (s + 1/2) from "1 2 0 0"
#   c_0 = 0, 30 zero roots              30 exact zeros (radius 0) and the rest certified
#   root of multiplicity 20             one cluster of 20 around 1, terminating, exit 0 at 16 digits
#   degree 10^6 in a file               refused with the stated limit, exit 2
#   2600 modes                          refused with the stated limit, exit 2
#   --digits 100000                     the precision cap stated, roots uncertified, exit 1, prompt
# Usage (ctest): bash tests/cli_solver_faults.sh PATH_TO_FIV SHARED_DIR
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_solver_faults: no fiv; skipping" >&2; exit 77; fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_faults.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
if command -v timeout >/dev/null 2>&1; then TIMEOUT=(timeout 120); else TIMEOUT=(); fi
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok   $1"; }
no() { fail=$((fail + 1)); echo "FAIL $1: $2"; sed 's/^/     | /' "$T/err" | head -3; }
run() { "${TIMEOUT[@]}" "$FIV" "$@" >"$T/out" 2>"$T/err" </dev/null; RC=$?; }
# rows NAME AWK-CONDITION: every data row of the CSV in $T/out satisfies the condition (re=$1, im=$2,
# radius=$3, status=$7); prints the number of rows
rows() { tail -n +2 "$T/out" | awk -F, "$1 { n++ } END { print n + 0 }"; }
refused() { # NAME WHERE: exit 2, one line naming WHERE, nothing on stdout
    if [ "$RC" -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -Fq -e "$2" "$T/err" && [ ! -s "$T/out" ]; then ok "$1"
    else no "$1" "exit $RC, expected 2 with one line naming $2 and no output"; fi
}

# beyond double: 1e400 s^2 - 1e0 (roots +-1e-200) and s - 1e150 times it
printf '%s\n' -1 0 1e400 >"$T/tiny.txt"
run roots --poly "$T/tiny.txt"
# (awk reads doubles: a window of 1e-12 relative, the digits themselves are certified by the radius)
n=$(rows '$7 == "ok" && ($1 * 1e200 > 0.999999999999 && $1 * 1e200 < 1.000000000001 || $1 * 1e200 < -0.999999999999 && $1 * 1e200 > -1.000000000001) && $2 == 0 && $3 * 1e200 < 1e-15')
if [ "$RC" -eq 0 ] && [ "$n" -eq 2 ]; then ok beyond_double_small; else no beyond_double_small "exit $RC, $n of 2 roots +-1e-200 ok"; fi
printf '%s\n' 1e150 -1 -1e250 1e100 >"$T/huge.txt" # (1e100 s^2 - 1) (s - 1e150)
run roots --poly "$T/huge.txt" --digits 20
n=$(rows '$7 == "ok"')
big=$(rows '$1 / 1e150 > 0.999999999999 && $1 / 1e150 < 1.000000000001 && $3 / 1e150 < 1e-19')
if [ "$RC" -eq 0 ] && [ "$n" -eq 3 ] && [ "$big" -eq 1 ]; then ok beyond_double_huge; else no beyond_double_huge "exit $RC, $n ok, $big at 1e150"; fi

printf '1\nnan\n1\n' >"$T/nan.txt"; run roots --poly "$T/nan.txt"; refused nan_coefficient "$T/nan.txt:2"
printf '1\n-inf\n1\n' >"$T/inf.txt"; run roots --poly "$T/inf.txt"; refused inf_coefficient "$T/inf.txt:2"
printf '0\n0e5\n-0\n' >"$T/zero.txt"; run roots --poly "$T/zero.txt"; refused zero_polynomial "$T/zero.txt"

printf '7\n' >"$T/deg0.txt"
run roots --poly "$T/deg0.txt"
if [ "$RC" -eq 0 ] && [ "$(wc -l <"$T/out")" -eq 1 ]; then ok degree_0; else no degree_0 "exit $RC, $(wc -l <"$T/out") lines"; fi

printf '1\n2\n0\n0\n' >"$T/lead0.txt"
run roots --poly "$T/lead0.txt"
n=$(rows '$1 == "-5.000000000000000e-01" || $1 + 0 == -0.5')
if [ "$RC" -eq 0 ] && [ "$(rows 1)" -eq 1 ] && [ "$n" -eq 1 ]; then ok leading_zeros; else no leading_zeros "exit $RC, $(rows 1) roots"; fi

{ for _ in $(seq 30); do echo 0; done; printf '%s\n' -2 1; } >"$T/zeros.txt" # s^30 (s - 2)
run roots --poly "$T/zeros.txt"
z=$(rows '$1 + 0 == 0 && $2 + 0 == 0 && $3 + 0 == 0 && $7 == "cluster" && $9 == 30') # one 30-fold root
two=$(rows '$1 + 0 == 2 && $7 == "ok"')
if [ "$RC" -eq 0 ] && [ "$z" -eq 30 ] && [ "$two" -eq 1 ]; then ok zero_roots_30; else no zero_roots_30 "exit $RC, $z exact zeros, $two at 2"; fi

# (s - 1)^20 by the binomial theorem, exactly
awk 'BEGIN { c = 1; for (k = 0; k <= 20; k++) { printf "%.0f\n", ((20 - k) % 2 ? -c : c); c = c * (20 - k) / (k + 1) } }' >"$T/mult20.txt"
run roots --poly "$T/mult20.txt"
n=$(rows '$7 == "cluster" && $9 == 20 && ($1 - 1) * ($1 - 1) + $2 * $2 <= $3 * $3')
if [ "$RC" -eq 0 ] && [ "$n" -eq 20 ]; then ok multiplicity_20; else no multiplicity_20 "exit $RC, $n of 20 rows a 20-cluster whose disc holds 1"; fi

printf 'Degree = 1000000;\nReal;\nSparse;\nInteger;\n0 1\n1000000 1\n' >"$T/big.pol"
run roots --poly "$T/big.pol"; refused degree_1e6 "$T/big.pol"
{ echo "subsystem,mode,freq_hz,a11,a12,a22"; for i in $(seq 2600); do echo "pin,$i,$((100 + i)).5,1.5,0.25,2"; done; } >"$T/modes2600.csv"
run poly --model "$T/modes2600.csv"; refused modes_2600 "$T/modes2600.csv"

start=$(date +%s)
printf '%s\n' -2 0 1 >"$T/sqrt2.txt"
run roots --poly "$T/sqrt2.txt" --digits 100000
secs=$(($(date +%s) - start))
n=$(rows '$7 == "uncertified"')
if [ "$RC" -eq 1 ] && [ "$n" -eq 2 ] && grep -q "precision cap" "$T/err" && [ "$secs" -lt 100 ]; then ok digits_100000
else no digits_100000 "exit $RC, $n uncertified, ${secs}s, cap stated: $(grep -c 'precision cap' "$T/err")"; fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
