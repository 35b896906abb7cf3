#!/usr/bin/env bash
# fiv roots --method auto (the default) on a model: the expanded coefficients up to degree 192, the modal
# form above (cmd_roots.c, AUTO_MODAL_DEGREE), and exactly the output of the method it names. Synthetic
# tables of 47 and 48 modes give p_E1 of degree 189 and 193, one each side of the threshold.
# Usage (ctest): bash tests/cli_roots_auto.sh PATH_TO_FIV SHARED_DIR
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_roots_auto: no fiv; skipping" >&2; exit 77; fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_auto.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1"; fi; }
table() { # N modes, frequencies 60 Hz apart from 100 Hz, modal products of Table 1's size, both signs
    echo "subsystem,mode,freq_hz,a11,a12,a22"
    awk -v n="$1" 'BEGIN { for (i = 1; i <= n; i++)
        printf "%s,%d,%d.5,%.2f,%.2f,%.2f\n", i % 2 ? "pin" : "disc", i, 100 + 60 * i, 2 + (i % 7), (i % 3 - 1) * 1.5, 1 + (i % 5) }'
}
C=(--function E1 --kn 2e6 --epsN0 10)
for n in 47 48; do
    table $n >"$T/m$n.csv"
    "$FIV" roots --model "$T/m$n.csv" "${C[@]}" >"$T/auto$n.csv" 2>"$T/auto$n.err"
    echo "rc $?" >>"$T/auto$n.err"
done
"$FIV" roots --model "$T/m47.csv" "${C[@]}" --method aberth >"$T/aberth47.csv" 2>/dev/null
"$FIV" roots --model "$T/m48.csv" "${C[@]}" --method modal >"$T/modal48.csv" 2>/dev/null
check "degree 189: auto chose aberth and said so" 'grep -q "189 roots.*method aberth, chosen for degree <= 192" "$T/auto47.err"'
check "degree 189: the same output as --method aberth" 'cmp -s "$T/auto47.csv" "$T/aberth47.csv"'
check "degree 193: auto chose modal and said so" 'grep -q "193 roots.*method modal, chosen for degree > 192" "$T/auto48.err"'
check "degree 193: the same output as --method modal" 'cmp -s "$T/auto48.csv" "$T/modal48.csv"'
check "both exit 0 with every root certified" 'grep -q "rc 0" "$T/auto47.err" && grep -q "rc 0" "$T/auto48.err"'
# fiv certify takes the same route for its exact model: the modal form's roots of degree 193, given back
# with their certified digits, are right to every digit they print
awk -F, 'NR > 1 { print $1, $2 }' "$T/auto48.csv" >"$T/given48.txt"
"$FIV" certify --model "$T/m48.csv" "${C[@]}" --roots "$T/given48.txt" >"$T/cert48.csv" 2>"$T/cert48.err"
check "certify, degree 193: every printed root ok against the exact model" \
    '[ "$(awk -F, '"'"'NR > 1 && $10 + 0 >= 15 { n++ } END { print n + 0 }'"'"' "$T/cert48.csv")" -eq 193 ] && grep -q "the 193 of the exact model" "$T/cert48.err"'
printf '2\n-3\n1\n' >"$T/p.txt"
"$FIV" roots --poly "$T/p.txt" >/dev/null 2>"$T/poly.err"
check "--poly: auto is aberth (no model to take the modal form of)" 'grep -q "method aberth" "$T/poly.err"'
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
