#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The rough edges a new user hit (issue 30), each as the command they typed: a one-column root file
# (np.savetxt of a real array) is read; numpy-order coefficients read ascending get the --descending hint;
# an MPSolve .pol with more numbers than its degree needs, or a header key given twice, is refused at
# its line, never read as another polynomial; a modal table's header in any case, a hint when it is split
# by ';' or tabs, and subsystems of any name (a pad) read, the paper's order keeping the pin first;
# certify's row for a value given twice describes itself; values echoed as shortest round-trip decimals;
# a stopped sweep says what its checkpoints hold, --resume how many it reused, the wall time covers all;
# the centre digits printed are those the README's contract states.
# Usage (ctest): bash tests/cli_edges.sh PATH_TO_FIV
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_edges: no fiv; skipping" >&2; exit 77; fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_edges.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1"; fi; }
run() { "$FIV" "$@" >"$T/out" 2>"$T/err"; RC=$?; }
refused() { # refused FILE:LINE TEXT: exit 2, one line naming the place and saying TEXT, nothing on stdout
    [ "$RC" -eq 2 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -qF "$1: " "$T/err" && grep -qF "$2" "$T/err"
}
# (x - 2)(x - 3) ascending, and the same in numpy's order
printf '6\n-5\n1\n' >"$T/asc.txt"
printf '1\n-5\n6\n' >"$T/np.txt"
# ---- one-column real roots: np.savetxt(f, np.roots([1, -5, 6])) ----
printf '3.000000000000000444e+00\n1.999999999999999778e+00\n' >"$T/real.txt"
run certify --poly "$T/asc.txt" --roots "$T/real.txt"
check "one-column root file: read as real roots, both ok" \
    '[ "$RC" -eq 0 ] && [ "$(awk -F, '"'"'NR > 1 && $5 == "ok" && $2 == "0"'"'"' "$T/out" | wc -l)" -eq 2 ]'
printf '3\n2 0\n' >"$T/mixed.txt"
run certify --poly "$T/asc.txt" --roots "$T/mixed.txt"
check "one-column root file: a later line of two numbers is refused at its line" \
    'refused mixed.txt:2 "expected one real root per line, as line 1 has"'
# ---- numpy's order read ascending: the values are the reciprocals of the roots read ----
printf '2 0\n3 0\n' >"$T/r23.txt"
run certify --poly "$T/np.txt" --roots "$T/r23.txt"
check "numpy order without --descending: wrong, and the hint to give --descending" \
    '[ "$RC" -eq 1 ] && grep -q "2 wrong" "$T/err" && grep -q "near roots once inverted.*give --descending" "$T/err"'
run certify --poly "$T/asc.txt" --roots "$T/r23.txt" --descending
check "fiv's order given --descending: the hint to drop it" 'grep -q "near roots once inverted.*drop --descending" "$T/err"'
run certify --poly "$T/np.txt" --roots "$T/r23.txt" --descending
check "the right order: ok, no hint" '[ "$RC" -eq 0 ] && ! grep -q "inverted" "$T/err"'
printf '7 0\n9 0\n' >"$T/r79.txt"
run certify --poly "$T/np.txt" --roots "$T/r79.txt"
check "values that are no polynomial's roots: no order hint" '[ "$RC" -eq 1 ] && ! grep -q "inverted" "$T/err"'
# ---- MPSolve .pol: numbers beyond the degree, keys given twice ----
printf 'Degree = 2; Dense; Rational; Real;\n6 1\n-5 1\n1 1\n' >"$T/pairs.pol"
run roots --poly "$T/pairs.pol"
check ".pol: Rational over numerator-denominator pairs: refused at the first surplus number, not misread" \
    'refused pairs.pol:3 "more than its degree 2 needs" && grep -q "6/1" "$T/err"'
printf 'Degree = 2; Dense; Rational; Real;\n6/1\n-5/1\n1\n' >"$T/ratio.pol"
run roots --poly "$T/ratio.pol"
check ".pol: Rational written p/q (MPSolve's documented form): roots 2 and 3" \
    '[ "$RC" -eq 0 ] && [ "$(cut -d, -f1,2,7 "$T/out" | tail -n +2 | tr "\n" " ")" = "2.0000000000000000e+00,0,ok 3.0000000000000000e+00,0,ok " ]'
printf 'drq\n0\n2\n6 1\n-5 1\n1 1\n' >"$T/legacy.pol"
run roots --poly "$T/legacy.pol"
check ".pol legacy drq: numerator-denominator pairs, roots 2 and 3" \
    '[ "$RC" -eq 0 ] && [ "$(cut -d, -f1 "$T/out" | tail -n +2 | tr "\n" " ")" = "2.0000000000000000e+00 3.0000000000000000e+00 " ]'
printf 'dri\n0\n1\n-2\n1\n7\n' >"$T/surplus.pol"
run roots --poly "$T/surplus.pol"
check ".pol legacy: a number beyond degree + 1 coefficients refused at its line" 'refused surplus.pol:6 "1 more number from '"'"'7'"'"'"'
printf 'Degree = 5;\nDegree = 2;\nReal;\n6\n-5\n1\n' >"$T/twice.pol"
run roots --poly "$T/twice.pol"
check ".pol: Degree given twice refused at the second" 'refused twice.pol:2 "given once"'
printf 'Degree = 2;\nReal;\nComplex;\n6 0\n-5 0\n1 0\n' >"$T/field.pol"
run roots --poly "$T/field.pol"
check ".pol: Real then Complex refused (one of the alternatives, once)" 'refused field.pol:3 "after '"'"'Real'"'"' on line 2"'
# ---- modal tables: headers in any case, a hint for ';' and tabs, subsystems of any name ----
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,1,100,1,0.5,1\ndisc,2,200,1,0,1\n' >"$T/lower.csv"
printf 'Subsystem,Mode,FREQ_HZ,A11,a12,A22\nPin,1,100,1,0.5,1\nDISC,2,200,1,0,1\n' >"$T/upper.csv"
"$FIV" roots --model "$T/lower.csv" --mu 0.3 >"$T/lower.out" 2>/dev/null
run roots --model "$T/upper.csv" --mu 0.3
check "modal table: capitalised header and subsystems read as the lower-case table" \
    '[ "$RC" -eq 0 ] && [ -s "$T/out" ] && cmp -s "$T/out" "$T/lower.out"'
printf 'subsystem;mode;freq_hz;a11;a12;a22\npin;1;100;1;0,5;1\n' >"$T/semi.csv"
run roots --model "$T/semi.csv"
check "modal table split by ';': refused at line 1, saying the header is split by ';'" \
    'refused semi.csv:1:1 "split by '"'"';'"'"'" && grep -q "commas" "$T/err"'
printf 'subsystem\tmode\tfreq_hz\ta11\ta12\ta22\npin\t1\t100\t1\t0.5\t1\n' >"$T/tab.csv"
run roots --model "$T/tab.csv"
check "modal table split by tabs: refused at line 1, saying so" 'refused tab.csv:1:1 "split by tabs"'
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,1,100,1,0.5,1\npad,1,200,1,0,1\n' >"$T/pad.csv"
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,1,100,1,0.5,1\ndisc,1,200,1,0,1\n' >"$T/disc.csv"
"$FIV" roots --model "$T/disc.csv" --mu 0.3 >"$T/disc.out" 2>/dev/null
run roots --model "$T/pad.csv" --mu 0.3 --modes pad1,pin1
check "modal table: a subsystem named pad reads, its mode is pad1 (--modes), the model the same as a disc's" \
    '[ "$RC" -eq 0 ] && cmp -s "$T/out" "$T/disc.out"'
run reduce --model "$T/pad.csv" --mu 0.3 --freq 150 --no-roots
check "fiv reduce names a pad's modes after the pin's (the paper's order: the pin first)" \
    '[ "$RC" -eq 0 ] && grep -q "selected: pin1,pad1" "$T/err"'
printf 'subsystem,mode,freq_hz,a11,a12,a22\npad2,1,100,1,0.5,1\n' >"$T/pad2.csv"
run roots --model "$T/pad2.csv"
check "modal table: a subsystem name ending in a digit (pad2 + mode 1 would read as pad21) refused" \
    'refused pad2.csv:2:1 "not a subsystem name"'
# ---- certify: a value given twice; the row left over describes itself, not the other value's root ----
printf '2 0\n3 0\n3 0\n' >"$T/dup.txt"
run certify --poly "$T/asc.txt" --roots "$T/dup.txt"
check "certify, a value given twice: the extra row wrong, radius inf, 0 digits, no true root, disc_from none" \
    '[ "$RC" -eq 1 ] && [ "$(sed -n 4p "$T/out" | cut -d, -f3-10,14,15)" = "inf,0,wrong,no,,,,0,none,3" ]'
check "certify, a value given twice: the two matched rows ok with their own roots" \
    '[ "$(sed -n 2,3p "$T/out" | cut -d, -f5,7 | tr "\n" " ")" = "ok,2.0000000000000000000000e+00 ok,3.0000000000000000000000e+00 " ]'
# ---- values echoed as given, or as shortest round-trip decimals ----
printf '1\n0\n1\n' >"$T/x2p1.txt"
printf '0.8660254 0.5\n-0.8660254 -0.5\n' >"$T/given.txt"
run certify --poly "$T/x2p1.txt" --roots "$T/given.txt"
check "certify echoes a given 0.8660254 as 8.660254e-01 (shortest round trip), not 8.6602539999999995e-01" \
    '[ "$(sed -n 2p "$T/out" | cut -d, -f1,2)" = "8.660254e-01,5e-01" ]'
run sweep --vary mu=-0.6:-0.3 --samples 3 --design grid
check "sweep echoes the grid middle of mu=-0.6:-0.3 as -0.45" \
    '[ "$RC" -eq 0 ] && [ "$(cut -d, -f2 "$T/out" | tail -n +2 | sort -u | tr "\n" " ")" = "-0.3 -0.45 -0.6 " ]'
# ---- fiv sweep --out D: what a stop kept, what --resume reused, a wall time that covers everything ----
S=(sweep --function E1 --kn 2e6 --epsN0 10 --vary mu=0.4:0.6 --samples 400 --threads 1)
"$FIV" "${S[@]}" --out "$T/D" >"$T/out" 2>"$T/err" &
pid=$!
for _ in $(seq 1 600); do # until a few samples are checkpointed (a header line, then one line a sample)
    [ "$(cat "$T/D/checkpoints/rank-0.ckpt" 2>/dev/null | wc -l)" -ge 4 ] && break
    sleep 0.05
done
kill -INT $pid
wait $pid
RC=$?
held=$(($(wc -l <"$T/D/checkpoints/rank-0.ckpt") - 1))
check "sweep stopped by SIGINT: exit 130, one line saying the checkpoints hold the $held samples they hold" \
    '[ "$RC" -eq 130 ] && [ "$(wc -l <"$T/err")" -eq 1 ] &&
     grep -qF "D/checkpoints/rank-0.ckpt holds $held samples, kept for --resume" "$T/err" &&
     grep -q "no output was written (.*D'"'"'s files unchanged but for its checkpoints)" "$T/err" && [ ! -e "$T/D/sweep.csv" ]'
FIV_SWEEP_TIMING=1 "$FIV" "${S[@]}" --out "$T/D" --resume >"$T/out" 2>"$T/err"
RC=$?
check "--resume says how many samples it read back ($held of 400) and how many it computed" \
    '[ "$RC" -eq 0 ] && grep -qF "fiv sweep: --resume: $held of 400 samples read back from $T/D/checkpoints, $((400 - held)) to compute" "$T/err" &&
     grep -qF "; $held read back from the checkpoints;" "$T/err"'
# the reported wall time spans every phase after the start (plan .. write, the charts' drawing in write):
# at least their sum, up to the rounding of the printed values
check "sweep's reported wall time covers every phase, the charts included" \
    'awk '"'"'/s wall \(files and charts included\)/ { for (i = 1; i <= NF; i++) if ($(i + 1) == "s" && $(i + 2) == "wall") w = $i }
          / timing: rank 0 / { for (i = 1; i <= NF; i++) if ($i ~ /^(plan|dz|ckpt|samples|wait|gather|write)$/) { split($(i + 1), v, "/"); sum += v[1] } }
          END { exit !(w != "" && sum > 0 && w + 0.006 >= sum) }'"'"' "$T/err"'
# ---- the centre digits: what the README's contract says is what is printed ----
printf '2.000000000000000000000000000002\n-3.000000000000000000000000000001\n-1e-30\n1\n' >"$T/close.txt"
run roots --poly "$T/close.txt" --digits 16
sig() { echo "$1" | sed 's/e.*//; s/^-//; s/\.//; s/^0*//' | awk '{ print length($0) }'; }
README=$(dirname "$0")/../README.md
said=$(tr '\n' ' ' <"$README" | tr -s ' ' | sed -n 's/.*16 digits prints its root 1 + 1e-30 with \([0-9]*\) centre digits and a radius of \([0-9]*\) digits.*/\1 \2/p')
near=$(awk -F, 'NR > 1 && $1 ~ /^1\.00000000000000000/ { print $1, $3 }' "$T/out")
check "centre digits: rows clear of the others print at most N + 1 = 17 digits" \
    '[ "$(sig "$(sed -n 2p "$T/out" | cut -d, -f1)")" -le 17 ] && [ "$(sig "$(sed -n 3p "$T/out" | cut -d, -f1)")" -le 17 ]'
check "centre digits: the root 1 + 1e-30 prints with the digits and radius digits the README states ($said)" \
    '[ -n "$said" ] && [ "$(sig "${near% *}") $(sig "${near#* }")" = "$said" ]'
check "centre digits: that row keeps its claims as printed (ok, count_by isolated; test_printed checks such discs exactly)" \
    'awk -F, '"'"'NR > 1 && $1 ~ /^1\.00000000000000000/ { exit !($7 == "ok" && $14 == "isolated") }'"'"' "$T/out"'
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
