#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv roots --region R and --unstable: only the rows whose printed disc meets the (closed) region, on a
# polynomial with known roots, some of them exactly on a region's boundary (their discs straddle it and
# must be kept); the summary counts the rows left out as proven outside; the rows kept are the full
# run's rows, certified; a root proven outside is not refined (the precision the run needed says so).
# Usage (ctest): bash tests/cli_region.sh PATH_TO_FIV
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_region: no fiv; skipping" >&2; exit 77; fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_region.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1"; fi; }
# roots 2, -3, 1/2, -1, (-1 +- 4i)/2, 1 +- i, +-3i: the product of (x - 2)(x + 3)(2x - 1)(x + 1)
# (4x^2 + 4x + 17)(x^2 - 2x + 2)(x^2 + 9), ascending
ROOTS="2 0;-3 0;0.5 0;-1 0;-0.5 2;-0.5 -2;1 1;1 -1;0 3;0 -3"
awk 'BEGIN { n = split("-2 1|3 1|-1 2|1 1|17 4 4|2 -2 1|9 0 1", f, "|"); c[0] = 1; d = 0
    for (k = 1; k <= n; k++) { m = split(f[k], g, " "); for (i = 0; i <= d + m - 1; i++) e[i] = 0
        for (i = 0; i <= d; i++) for (j = 1; j <= m; j++) e[i + j - 1] += c[i] * g[j]
        d += m - 1; for (i = 0; i <= d; i++) c[i] = e[i] }
    for (i = 0; i <= d; i++) print c[i] }' >"$T/p.txt"
# the known roots in region R (closed), as "re im" lines sorted
expected() {
    echo "$ROOTS" | tr ';' '\n' | awk -v r="$1" '{ x = $1; y = $2; pi = atan2(0, -1)
        if (r == "right") k = x >= 0; else if (r == "left") k = x <= 0; else if (r == "upper") k = y >= 0
        else if (r == "lower") k = y <= 0; else if (r == "inside") k = x * x + y * y <= 1
        else if (r == "outside") k = x * x + y * y >= 1; else if (r == "real") k = y == 0
        else { split(substr(r, 5), b, ","); f = y / (2 * pi); k = x >= b[1] && x <= b[2] && f >= b[3] && f <= b[4] }
        if (k) print x, y }' | sort
}
# the printed rows matched to the known roots: each row's printed disc must hold its root (checked in
# double with a margin far below the gaps between roots), printed as that root's "re im"
matched() {
    awk -F, -v roots="$ROOTS" 'BEGIN { n = split(roots, L, ";") } NR > 1 { best = -1
        for (i = 1; i <= n; i++) { split(L[i], v, " "); d = sqrt(($1 - v[1])^2 + ($2 - v[2])^2)
            if (d <= $3 + 1e-12) best = i }
        if (best < 0 || $7 != "ok") print "unmatched", $1, $2, $7; else print L[best] }' "$1" | sort
}
for r in right left upper lower inside outside real box:-1,1.5,0,0.4 box:-0.6,-0.4,-0.4,0.4; do
    "$FIV" roots --poly "$T/p.txt" --region "$r" >"$T/out.csv" 2>"$T/err"
    echo "rc $?" >>"$T/err"
    want=$(expected "$r" | wc -l)
    check "--region $r: exactly the known roots in the closed region, each disc holding its root" \
        '[ "$(matched "$T/out.csv")" = "$(expected "$r")" ]'
    check "--region $r: the summary counts $((10 - want)) left out, proven outside; exit 0" \
        'grep -q "; $want printed (--region $r: $((10 - want)) left out, their discs proven outside it)" "$T/err" &&
         grep -q "rc 0" "$T/err"'
done
# on the boundaries: +-3i (Re s = 0) are kept by both right and left, -1 (|s| = 1) by inside and outside
for r in right left; do "$FIV" roots --poly "$T/p.txt" --region $r 2>/dev/null | cut -d, -f1,2 >"$T/$r"; done
check "roots on Re s = 0 (+-3i) kept by right and by left" \
    '[ "$(grep -c "^0,.*3\.0*e+00" "$T/right")" = 2 ] && [ "$(grep -c "^0,.*3\.0*e+00" "$T/left")" = 2 ]'
"$FIV" roots --poly "$T/p.txt" --unstable >"$T/unst.csv" 2>"$T/unst.err"
"$FIV" roots --poly "$T/p.txt" --region right >"$T/right.csv" 2>/dev/null
check "--unstable is --region right (the same rows), its summary says proven stable" \
    'cmp -s "$T/unst.csv" "$T/right.csv" && grep -q "(--unstable: 4 left out, proven stable: their discs lie in Re s < 0)" "$T/unst.err"'
# a model: the rows --unstable keeps are the full run's rows not proven stable, byte for byte; and the
# roots proven outside are not refined: asked 300 digits (60 above), a region that no root meets needs no MPFR
M=(--function E1 --kn 2e6 --epsN0 10 --zeta 0.0001 --mu 0.6)
"$FIV" roots "${M[@]}" --digits 60 2>/dev/null | awk -F, 'NR == 1 || $12 != "stable"' >"$T/full.csv"
"$FIV" roots "${M[@]}" --digits 60 --unstable >"$T/mu.csv" 2>"$T/mu.err"
check "model, --unstable: the full run's rows not proven stable, as printed" \
    '[ "$(wc -l <"$T/mu.csv")" -gt 1 ] && cmp -s "$T/full.csv" "$T/mu.csv"'
"$FIV" roots "${M[@]}" --digits 300 --region inside >"$T/in.csv" 2>"$T/in.err"
"$FIV" roots "${M[@]}" --digits 300 >/dev/null 2>"$T/all.err"
check "model, no root in the unit disc: none printed, and the roots left unrefined (double-double only)" \
    '[ "$(wc -l <"$T/in.csv")" = 1 ] && grep -q "0 printed (--region inside: 65 left out" "$T/in.err" &&
     grep -q "precision up to 106 bits" "$T/in.err" && ! grep -q "precision up to 106 bits" "$T/all.err"'
# refusals: one line, exit 2, nothing on stdout
for bad in "--region sideways" "--region box:1,2,3" "--region box:2,1,0,1" "--region box:0,1,x,2" "--unstable --region left"; do
    "$FIV" roots --poly "$T/p.txt" $bad >"$T/bad.out" 2>"$T/bad.err"
    check "refused: $bad" '[ $? -eq 2 ] && [ ! -s "$T/bad.out" ] && [ "$(wc -l <"$T/bad.err")" = 1 ]'
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
