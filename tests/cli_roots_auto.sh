#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv roots --method auto (the default) on a model: the library's choice (evaluator.h), the modal form
# unless it declines the model (p(0) = 0), and exactly the output of the method it names. Synthetic
# tables of 47 and 48 modes give p_E1 of degree 189 and 193 (the old expansion/modal threshold of 192).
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
"$FIV" roots --model "$T/m47.csv" "${C[@]}" --method modal >"$T/modal47.csv" 2>/dev/null
"$FIV" roots --model "$T/m48.csv" "${C[@]}" --method modal >"$T/modal48.csv" 2>/dev/null
check "degree 189: auto chose modal and said so" 'grep -q "189 roots.*method modal, chosen" "$T/auto47.err"'
check "degree 189: the same output as --method modal" 'cmp -s "$T/auto47.csv" "$T/modal47.csv"'
check "degree 193: auto chose modal and said so" 'grep -q "193 roots.*method modal, chosen" "$T/auto48.err"'
check "degree 193: the same output as --method modal" 'cmp -s "$T/auto48.csv" "$T/modal48.csv"'
check "both exit 0 with every root certified" 'grep -q "rc 0" "$T/auto47.err" && grep -q "rc 0" "$T/auto48.err"'
# the modal form and the expansion agree: every root of the expansion's run lies in a disc of the modal one
# (the printed centres differ by less than the sum of the printed radii)
check "degree 189: the expansion's roots are the modal form's" \
    'awk -F, '"'"'FNR == 1 { next } NR == FNR { re[FNR] = $1; im[FNR] = $2; r[FNR] = $3; next }
        { d = sqrt(($1 - re[FNR])^2 + ($2 - im[FNR])^2); if (d > $3 + r[FNR] + 1e-9 * sqrt($1^2 + $2^2)) bad++ }
        END { exit bad > 0 }'"'"' "$T/modal47.csv" "$T/aberth47.csv"'
# a model whose p(0) = 0 (D(0) = 1/100^2 - 4/200^2 = 0 exactly, rigid contact): the modal form cannot
# deflate the root at 0 and declines; auto takes the expansion and says why
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,1,100,1,0,1\ndisc,1,200,0,-8,1\n' >"$T/zero.csv"
"$FIV" roots --model "$T/zero.csv" --mu 0.5 >/dev/null 2>"$T/zero.err"
check "p(0) = 0: auto takes the expansion and says why" 'grep -q "method aberth, chosen as the modal form declined" "$T/zero.err"'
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
