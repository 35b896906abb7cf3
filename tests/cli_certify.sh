#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv certify from the command line: exact, dropped, duplicated and sign-swapped roots of a cubic;
# a `fiv roots` CSV read back; the paper's E1 (degree 65) with GSL's companion-matrix roots of its
# double-rounded coefficients, where the roots wrong by more than 1e-6 (against the exact model's
# certified roots) must be exactly those reported with fewer than 6 correct digits, and none of them
# ok; bad roots files (exit 2, one line "FILE:LINE: problem", nothing on stdout).
#
# Usage (ctest): bash tests/cli_certify.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u

FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_certify: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/cli_lib.sh"

in_tempdir cli_certify
header='re,im,radius,correct_digits,status'
check_csv() { # appends to P: header, row count, statuses
    local rows=$1
    head -n 1 "$OUT" | grep -q "^$header" || P+=" header does not start with $header;"
    [ "$(tail -n +2 "$OUT" | grep -c .)" -eq "$rows" ] || P+=" $(tail -n +2 "$OUT" | grep -c .) rows, expected $rows;"
    [ "$(wc -l <"$ERR")" -eq 1 ] || P+=" stderr is not one summary line;"
}
statuses() { col status | sort | uniq -c | awk '{ printf "%s%s=%s", sep, $2, $1; sep = " " }'; }

# ---- a cubic ------------------------------------------------------------------------------------
printf '# (s - 1)(s - 2)(s - 3)\n-6\n11\n-6\n1\n' >p3.txt
printf '# exact roots\n1 0\n2,0\n\n3.0 0   # comment\n' >exact.txt
printf '1 0\n3 0\n' >dropped.txt
printf '1 0\n1.0000000001 0\n3 0\n' >dup.txt
printf '1 0\n2 0\n-3 0\n' >swapped.txt

run_fiv certify --poly p3.txt --roots exact.txt
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC, expected 0;"
check_csv 3
[ "$(statuses)" = "ok=3" ] || P+=" statuses $(statuses);"
[ "$(col correct_digits | sort -u)" = "17" ] || P+=" digits $(col correct_digits | tr '\n' ' ');"
grep -q 'right to >= 15 digits 3' "$ERR" || P+=" summary does not count 3 roots >= 15 digits;"
report exact_roots "$P"

run_fiv certify --poly p3.txt --roots dropped.txt
P=""
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
check_csv 3
[ "$(statuses)" = "missing=1 ok=2" ] || P+=" statuses $(statuses);"
grep -q '^2\.0*e+00,0,.*,missing,' "$OUT" || P+=" no missing row for the root 2;"
report dropped_root "$P"

run_fiv certify --poly p3.txt --roots dup.txt
P=""
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
check_csv 3
[ "$(statuses)" = "ok=2 wrong=1" ] || P+=" statuses $(statuses);" # one-to-one: the duplicate takes the root 2
[ "$(awk -F, 'NR == 3 { print $5 "," $7 }' "$OUT")" = wrong,2.0000000000000000000000e+00 ] ||
    P+=" the duplicate (line 2) is not wrong against the root 2;"
report duplicated_root "$P"

run_fiv certify --poly p3.txt --roots swapped.txt
P=""
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
[ "$(awk -F, 'NR == 4 { print $4 "," $5 }' "$OUT")" = "0,wrong" ] || P+=" the swapped root is not 0 digits, wrong;"
! grep -q ',missing,' "$OUT" || P+=" a root reported missing (the swapped value is matched to 3);"
report sign_swapped_root "$P"

"$FIV" roots --poly p3.txt >fivroots.csv 2>/dev/null
run_fiv certify --poly p3.txt --roots fivroots.csv
P=""
[ "$RC" -eq 0 ] || P+=" exit $RC, expected 0;"
check_csv 3
[ "$(statuses)" = "ok=3" ] || P+=" statuses $(statuses);"
report fiv_roots_csv_input "$P"

# ---- the paper's E1 with GSL's roots ----------------------------------------------------------
E1=(--function E1 --mu 0.5 --kn 2e6 --epsN0 10)
"$FIV" poly "${E1[@]}" --prec double >e1double.txt 2>/dev/null
"$FIV" roots "${E1[@]}" --digits 30 >reference.csv 2>/dev/null # the exact model's roots, certified

# wrong_vs_digits NAME ROOTSFILE: certifies ROOTSFILE against the model; checks that the roots wrong by
# more than 1e-6 relative (nearest reference root) are exactly those with < 6 exact-model digits, that
# none of them is ok, and that every exact-model digit count is within one of the truth.
wrong_vs_digits() {
    local name=$1 roots=$2
    run_fiv certify "${E1[@]}" --roots "$roots"
    P=""
    [ "$RC" -eq 1 ] || P+=" exit $RC, expected 1 (GSL's roots are not all right);"
    check_csv "$(awk -F, 'NR > 1' "$OUT" | grep -c .)"
    # rows of given values only (line > 0), with the given value as the CSV prints it
    awk -F, -v ref=reference.csv '
        BEGIN { while ((getline l < ref) > 0) { if (l ~ /^re,/) continue; split(l, f, ","); n++; rr[n] = f[1]; ri[n] = f[2] } }
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $(c["line"]) > 0 {
            zr = $(c["re"]); zi = $(c["im"]); best = -1
            for (k = 1; k <= n; k++) {
                d = sqrt((zr - rr[k]) ^ 2 + (zi - ri[k]) ^ 2) / sqrt(rr[k] ^ 2 + ri[k] ^ 2)
                if (best < 0 || d < best) best = d
            }
            dg = $(c["correct_digits_exact_model"]); st = $(c["status"])
            truth = best == 0 ? 17 : best >= 1 ? 0 : int(-log(best) / log(10)); if (truth > 17) truth = 17
            wrong = best > 1e-6; few = dg < 6
            nw += wrong; nf += few; if (wrong != few) mis++; if (wrong && st == "ok") okw++
            if (dg - truth > 1 || truth - dg > 1) off++
        }
        END { printf "%d %d %d %d %d\n", nw, nf, mis, okw, off }' "$OUT" >counts.txt
    read -r nw nf mis okw off <counts.txt
    [ "$mis" -eq 0 ] || P+=" $nw roots wrong by > 1e-6 but $nf reported with < 6 digits ($mis differ);"
    [ "$okw" -eq 0 ] || P+=" $okw roots wrong by > 1e-6 are ok;"
    [ "$off" -eq 0 ] || P+=" $off digit counts off by more than one;"
    [ "$nw" -gt 0 ] || P+=" no GSL root wrong by > 1e-6 (the test has no teeth);"
    report "$name" "$P"
    echo "     $name: $nw roots wrong by > 1e-6, $nf reported with < 6 correct digits; $(statuses)"
}

# GSL as `fiv roots --method gsl` writes it (its re and im columns hold only the certified digits)
"$FIV" roots --poly e1double.txt --method gsl >gsl_fiv.csv 2>/dev/null
wrong_vs_digits e1_gsl_via_fiv_roots gsl_fiv.csv

# GSL's raw roots: gsl_poly_complex_solve on the doubles `fiv poly --prec double` wrote, unscaled, as a
# user's program would call it (a tiny C program, when a C compiler and GSL's headers are at hand)
cat >gslroots.c <<'EOF'
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
int main(void)
{
    double a[4096], z[8192];
    char line[512];
    size_t n = 0;
    while (n < 4096 && fgets(line, sizeof line, stdin))
        if (line[0] != '#') a[n++] = strtod(line, NULL);
    gsl_set_error_handler_off();
    gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(n);
    if (gsl_poly_complex_solve(a, n, w, z) != GSL_SUCCESS) return 1;
    printf("# GSL gsl_poly_complex_solve, companion matrix\n");
    for (size_t i = 0; i + 1 < n; i++) printf("%.17g %.17g\n", z[2 * i], z[2 * i + 1]);
    return 0;
}
EOF
if cc -O2 -o gslroots gslroots.c -lgsl -lgslcblas -lm 2>/dev/null && ./gslroots <e1double.txt >gsl_raw.txt; then
    wrong_vs_digits e1_gsl_raw gsl_raw.txt
    # the polynomial as given from the model is the one `fiv poly --prec double` wrote: same verdicts
    cp "$OUT" model.csv
    run_fiv certify --poly e1double.txt --roots gsl_raw.txt
    P=""
    [ "$(col correct_digits)" = "$(OUT=model.csv col correct_digits)" ] ||
        P+=" --poly of the double coefficients and the model disagree on correct_digits;"
    report e1_double_file_same_as_model "$P"
else
    echo "note e1_gsl_raw not run: no C compiler with GSL's headers (the fiv roots --method gsl case covers GSL)"
fi

# ---- bad input ----------------------------------------------------------------------------------
# bad NAME WHERE ARGS...: exit 2, one line on stderr containing WHERE, nothing on stdout
bad() {
    local name=$1 where=$2
    shift 2
    refused "$name" "$where" /dev/null "$@"
}
printf '1 0\n2 0\nabc 0\n' >nan_line.txt
printf '1 0\n2 0 7\n' >three.txt
printf 're,im,radius\n1,0,1e-9\n2,0\n' >csv_fields.txt
: >empty.txt
printf '# only\n\n# comments\n' >comments.txt
printf '1 0\n2 inf\n' >inf.txt
mkdir adir
printf '# coefficients\n-6\nxyz\n1\n' >badpoly.txt
bad roots_not_a_number "nan_line.txt:3:" certify --poly p3.txt --roots nan_line.txt
bad roots_three_fields "three.txt:2:" certify --poly p3.txt --roots three.txt
bad roots_csv_fields "csv_fields.txt:3:" certify --poly p3.txt --roots csv_fields.txt
bad roots_empty "empty.txt:1:" certify --poly p3.txt --roots empty.txt
bad roots_only_comments "comments.txt:3:" certify --poly p3.txt --roots comments.txt
bad roots_infinite "inf.txt:2:" certify --poly p3.txt --roots inf.txt
bad roots_missing_file "nonexistent.txt:1:" certify --poly p3.txt --roots nonexistent.txt
bad roots_directory "adir:1:" certify --poly p3.txt --roots adir
bad roots_option_missing "--roots" certify --poly p3.txt
bad roots_value_missing "--roots" certify --poly p3.txt --roots
bad poly_bad_file "badpoly.txt:3:" certify --poly badpoly.txt --roots exact.txt
bad poly_with_model_option "--poly" certify --poly p3.txt --mu 0.3 --roots exact.txt
bad unknown_option "--frobnicate" certify --poly p3.txt --roots exact.txt --frobnicate
bad digits_zero "--digits" certify --poly p3.txt --roots exact.txt --digits 0
bad ok_digits_too_many "--ok-digits" certify --poly p3.txt --roots exact.txt --ok-digits 20

finish
