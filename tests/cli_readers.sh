#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The files people have, read by fiv: roots as MPSolve (default, -Ob, -Og, .res), Python and numpy
# (repr, printed arrays, savetxt) and Octave (a + bi) write them, certified against their polynomial;
# "-" for standard input (one input per command); --descending for numpy's coefficient order; a UTF-8
# byte order mark in every reader; the decimal-comma trap "2,5" refused; the warning for roots given in
# a file's scaled variable t = s / 2^M; the warning for modal rows no mode can have.
# The root files in tests/data/readers were written once by Debian's mpsolve 3.2.1 (on p8.pol, made
# here, and on the peer suite's wilk20.pol) and by python3-numpy 1.24 (np.roots of p8); p8_octave.txt
# is p8's roots laid out as Octave's `format long` disp prints a complex column (Octave not installed).
#
# Usage (ctest): bash tests/cli_readers.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u

FIV=${1:-}
SHARED=${2:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_readers: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
D=$(cd "$(dirname "$0")/data/readers" && pwd) || exit 1
source "$(dirname "$0")/util/cli_lib.sh"

in_tempdir cli_readers

# certified NAME ROWS STDIN ARGS...: fiv certify exits 0 with ROWS rows, every one ok
certified() {
    local name=$1 rows=$2 in=$3
    shift 3
    run_fiv_in "$in" certify "$@"
    P=""
    [ "$RC" -eq 0 ] || P+=" exit $RC, expected 0;"
    [ "$(tail -n +2 "$OUT" | grep -c .)" -eq "$rows" ] || P+=" $(tail -n +2 "$OUT" | grep -c .) rows, expected $rows;"
    [ "$(col status | sort -u)" = ok ] || P+=" statuses $(col status | sort | uniq -c | tr '\n' ' ');"
    report "$name" "$P"
}
# has_root RE IM: a row of the fiv roots CSV in $OUT is within 1e-9 (relative) of RE + IM i
has_root() {
    awk -F, -v re="$1" -v im="$2" 'NR > 1 && sqrt(($1 - re) ^ 2 + ($2 - im) ^ 2) <= 1e-9 * sqrt(re ^ 2 + im ^ 2) { f = 1 }
        END { exit !f }' "$OUT"
}
N=/dev/null
bom() { printf '\357\273\277' >"$2" && cat "$1" >>"$2"; }

# ---- root files as other programs write them ---------------------------------------------------
for f in p8.mpsolve p8.mpsolve_Ob p8.mpsolve_Og p8_python_repr.txt p8_numpy_printed.txt \
    p8_numpy_array_repr.txt p8_numpy_savetxt.txt p8_octave.txt; do
    certified "roots_from_$f" 8 $N --poly "$D/p8.coef" --roots "$D/$f"
done
certified mpsolve_input_and_output 8 $N --poly "$D/p8.pol" --roots "$D/p8.mpsolve"
# the given values keep their lines: numpy's printed array holds three roots a line
run_fiv_in $N certify --poly "$D/p8.coef" --roots "$D/p8_numpy_printed.txt"
P=""
[ "$(col line | tr '\n' ' ')" = "1 1 1 2 2 2 3 3 " ] || P+=" lines $(col line | tr '\n' ' ');"
report numpy_printed_lines "$P"
# a wrong root in MPSolve's form is judged wrong (the reader takes the values as written)
sed 's/^(0.2e1, 0.e0)$/(0.21e1, 0.e0)/' "$D/p8.mpsolve" >p8_wrong.mpsolve
run_fiv_in $N certify --poly "$D/p8.coef" --roots p8_wrong.mpsolve
P=""
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
[ "$(col status | grep -c wrong)" -eq 1 ] || P+=" not one wrong root;"
report mpsolve_wrong_root_judged "$P"

WILK=$SHARED/peer-tests/mpsolve
if [ -f "$WILK/wilk20.pol" ]; then
    certified mpsolve_wilk20_default 20 $N --poly "$WILK/wilk20.pol" --roots "$D/wilk20.mpsolve"
    certified mpsolve_wilk20_Og 20 $N --poly "$WILK/wilk20.pol" --roots "$D/wilk20.mpsolve_Og"
    [ -f "$WILK/wilk20.res" ] && certified mpsolve_wilk20_res 20 $N --poly "$WILK/wilk20.pol" --roots "$WILK/wilk20.res"
else
    echo "note mpsolve_wilk20 not run: $WILK/wilk20.pol not found (p8's MPSolve output covers the form)"
fi

# ---- standard input -----------------------------------------------------------------------------
certified stdin_roots 8 "$D/p8_python_repr.txt" --poly "$D/p8.coef" --roots -
certified stdin_poly 8 "$D/p8.coef" --poly - --roots "$D/p8.mpsolve"
run_fiv_in "$D/p8.coef" roots --poly -
cp "$OUT" stdin_roots.csv
run_fiv_in $N roots --poly "$D/p8.coef"
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC;"
cmp -s stdin_roots.csv "$OUT" || P+=" roots --poly - differs from roots --poly FILE;"
report stdin_roots_poly "$P"
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,2,896,8.29,-14.37,24.92\ndisc,5,3573,2.21,0,0.25\n' >table.csv
run_fiv_in table.csv poly --model -
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC;"
grep -q '^# model: <stdin>, 2 modes: pin2,disc5' "$OUT" || P+=" the header does not name <stdin> and its modes;"
report stdin_model "$P"
run_fiv_in table.csv roots --model - --function E1 --kn 2e6 --epsN0 10 --method double --certify
P=""
[ "$RC" -le 1 ] || P+=" exit $RC (the model from stdin is read once, certify included);"
[ "$(tail -n +2 "$OUT" | grep -c .)" -ge 9 ] || P+=" $(tail -n +2 "$OUT" | grep -c .) rows;"
report stdin_model_roots_certify "$P"
refused stdin_twice "standard input can be read by one of them only" "$D/p8.coef" certify --poly - --roots -
refused stdin_twice_model "standard input can be read by one of them only" table.csv certify --model - --roots -
refused stdin_empty "<stdin>:1: empty file" $N roots --poly -
printf '(1+2j)\n(abc+0j)\n' >bad_roots.txt
refused stdin_bad_line "<stdin>:2: 'abc' is not a number" bad_roots.txt certify --poly "$D/p8.coef" --roots -

# ---- --descending -------------------------------------------------------------------------------
run_fiv_in $N roots --poly "$D/p8.coef"
cp "$OUT" ascending.csv
run_fiv_in $N roots --poly "$D/p8_numpy_order.txt" --descending
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC;"
cmp -s ascending.csv "$OUT" || P+=" numpy's order with --descending does not give p8's roots;"
report descending_numpy_order "$P"
run_fiv_in $N roots --poly "$D/p8_numpy_order.txt"
P=""
cmp -s ascending.csv "$OUT" && P+=" read ascending, numpy's order gives the same roots (the test has no teeth);"
has_root -0.2 -0.4 || P+=" read ascending, the roots are not the reciprocals (1/(-1+2i) = -0.2-0.4i missing);"
report ascending_is_reciprocal "$P"
certified descending_certify 8 $N --poly "$D/p8_numpy_order.txt" --descending --roots "$D/p8_python_repr.txt"
refused descending_pol "p8.pol:1: an MPSolve .pol file" $N roots --poly "$D/p8.pol" --descending
refused descending_no_poly "--descending" $N roots --modes pin2 --descending
refused descending_twice "--descending: given twice" $N roots --poly "$D/p8.coef" --descending --descending

# ---- byte order marks ---------------------------------------------------------------------------
bom "$D/p8.coef" bom.coef
run_fiv_in $N roots --poly bom.coef
P=""
cmp -s ascending.csv "$OUT" || P+=" a byte order mark changes the roots;"
report bom_coef "$P"
bom "$D/p8.pol" bom.pol
certified bom_pol 8 $N --poly bom.pol --roots "$D/p8.mpsolve"
bom "$D/p8.mpsolve" bom.mpsolve
certified bom_mpsolve_roots 8 $N --poly "$D/p8.coef" --roots bom.mpsolve
bom "$D/p8_python_repr.txt" bom_repr.txt
certified bom_python_roots 8 $N --poly "$D/p8.coef" --roots bom_repr.txt
bom ascending.csv bom_roots.csv
certified bom_fiv_roots_csv 8 $N --poly "$D/p8.coef" --roots bom_roots.csv
bom table.csv bom_table.csv
run_fiv_in $N poly --model bom_table.csv
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC, a byte order mark before the header;"
report bom_model "$P"
printf '\377\376-\0006\000\n\000' >utf16.coef
refused utf16_named "utf16.coef:1: the text is UTF-16 (little-endian)" $N roots --poly utf16.coef

# ---- the decimal-comma trap ---------------------------------------------------------------------
printf '# a linear polynomial with a decimal comma\n1\n2,5\n' >comma.coef
refused decimal_comma "comma.coef:3: '2,5': a comma in a coefficient" $N roots --poly comma.coef
printf 're,im\n1,0\n2,5\n' >comma_header.coef
run_fiv_in $N roots --poly comma_header.coef --digits 10
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC;"
# 1 + (2 + 5i) s = 0: s = -1 / (2 + 5i) = -2/29 + 5i/29
has_root -0.06896551724137931 0.1724137931034483 || P+=" 're,im' under its header is not 2 + 5i;"
report comma_under_header "$P"

# ---- roots given in the scaled variable ---------------------------------------------------------
printf '# variable: t = s / 2^4\n-1\n0\n1\n' >scaled.coef # t^2 - 1: t = +-1, s = +-16
printf '1 0\n-1 0\n' >t_roots.txt
printf '16 0\n-16 0\n' >s_roots.txt
run_fiv_in $N certify --poly scaled.coef --roots t_roots.txt
P=""
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
grep -q "warning: 2 of the 2 given values .* t = s / 2^4" "$ERR" || P+=" no warning naming t = s / 2^4;"
report scaled_variable_warning "$P"
run_fiv_in $N certify --poly scaled.coef --roots s_roots.txt
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC, expected 0;"
grep -q warning "$ERR" && P+=" a warning for roots given in s;"
report scaled_variable_no_warning "$P"

# ---- modal rows no mode can have ----------------------------------------------------------------
printf 'subsystem,mode,freq_hz,a11,a12,a22\npin,2,896,8.29,-14.37,24.92\npin,3,2656,5.72,30.1,49.85\ndisc,5,3573,-2.21,0,0.25\n' \
    >impossible.csv
run_fiv_in $N poly --model impossible.csv
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC, expected 0 (a warning, not a refusal);"
grep -q "^fiv: warning: impossible.csv:3: mode pin3: physically impossible modal products: a12^2" "$ERR" ||
    P+=" no warning for pin3 (a12^2 > a11 a22) on line 3;"
grep -q "^fiv: warning: impossible.csv:4: mode disc5: .*a11 = -2.21 < 0" "$ERR" || P+=" no warning for disc5 (a11 < 0) on line 4;"
[ "$(wc -l <"$ERR")" -eq 2 ] || P+=" $(wc -l <"$ERR") lines on stderr, expected the 2 warnings (pin2 is possible);"
report impossible_rows_warned "$P"
run_fiv_in $N poly
P=""
[ -s "$ERR" ] && P+=" Table 1 (whose rows are possible within its rounding) is warned about;"
report table1_not_warned "$P"

finish
