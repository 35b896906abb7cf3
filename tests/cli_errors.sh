#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Bad input to the fiv command line (doc/output.md, "Exit status"): every case must exit with status
# exactly 2, write exactly one line on stderr that names the file and line (or the option) and
# says what is wrong, and write nothing at all on stdout (no partial output).
# Positive controls run the same kind of command on good input, so that the checks have teeth.
#
# Usage (ctest): bash tests/cli_errors.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u

FIV=${1:-}
SHARED=${2:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_errors: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac

T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_cli_errors.XXXXXX") || { echo "cli_errors: mktemp -d failed" >&2; exit 1; }
trap 'chmod -R u+rwx "$T" 2>/dev/null; rm -rf "$T"' EXIT
mkdir "$T/run" "$T/out"
cd "$T/run" || exit 1 # so that a stray output file would land in the temporary directory

# A hung or looping fiv is a failure, not a hung test suite.
if command -v timeout >/dev/null 2>&1; then TIMEOUT=(timeout 120); else TIMEOUT=(); fi

pass=0
fail=0
ncase=0

# run_fiv TAG ARGS...: runs fiv; sets RC, OUT (stdout file), ERR (stderr file).
run_fiv() {
    local tag=$1
    shift
    ncase=$((ncase + 1))
    OUT=$T/out/$ncase.$tag.stdout
    ERR=$T/out/$ncase.$tag.stderr
    "${TIMEOUT[@]}" "$FIV" "$@" </dev/null >"$OUT" 2>"$ERR"
    RC=$?
}

describe_rc() {
    if [ "$RC" -eq 124 ] && [ ${#TIMEOUT[@]} -gt 0 ]; then echo "timed out"
    elif [ "$RC" -gt 128 ]; then echo "killed by signal $((RC - 128)) (crash)"
    else echo "$RC"; fi
}

report() { # report NAME PROBLEMS ARGS...
    local name=$1 problems=$2
    shift 2
    if [ -z "$problems" ]; then
        pass=$((pass + 1))
        echo "ok   $name"
    else
        fail=$((fail + 1))
        echo "FAIL $name:$problems"
        echo "     command: fiv $*"
        echo "     exit status: $(describe_rc)"
        echo "     stderr ($(wc -l <"$ERR") lines, $(wc -c <"$ERR") bytes):"
        head -n 8 "$ERR" | sed 's/^/       | /'
        [ -s "$ERR" ] && [ "$(tail -c 1 "$ERR" | wc -l)" -eq 0 ] && echo " [no newline at the end]"
        if [ -s "$OUT" ]; then
            echo "     stdout ($(wc -l <"$OUT") lines, $(wc -c <"$OUT") bytes):"
            head -n 5 "$OUT" | sed 's/^/       | /'
            [ "$(tail -c 1 "$OUT" | wc -l)" -eq 0 ] && echo " [no newline at the end]"
        fi
    fi
}

# bad NAME WHERE LINE KEY... -- ARGS...
#   WHERE: text the message must contain literally (the file name for file input, else the option
#          or other word naming the culprit); "" for none.
#   LINE:  for file input, the line the message must name right after the file name ("FILE:N")
#          or as "line N": a number, "any" (some line number), or "-" (no line asked for: the
#          problem is the file as a whole, e.g. it does not exist).
#   KEY:   extended regular expressions (case-insensitive) the message must all match.
bad() {
    local name=$1 where=$2 line=$3
    shift 3
    local keys=()
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do keys+=("$1"); shift; done
    shift # the --
    run_fiv "$name" "$@"
    local p=""
    [ "$RC" -eq 2 ] || p+=" exit status $(describe_rc), expected 2;"
    [ -s "$OUT" ] && p+=" stdout not empty ($(wc -c <"$OUT") bytes);"
    if [ -n "$(ls -A "$T/run")" ]; then # a --out folder or file left behind
        p+=" left $(ls -A "$T/run" | head -3 | tr '\n' ' ')in the working folder;"
        rm -rf "${T:?}/run/"* "$T/run/".[!.]* 2>/dev/null
    fi
    local nl
    nl=$(wc -l <"$ERR")
    if [ ! -s "$ERR" ]; then
        p+=" stderr empty;"
    elif [ "$nl" -ne 1 ] || [ "$(tail -c 1 "$ERR" | wc -l)" -ne 1 ]; then
        p+=" stderr is not exactly one line ($nl newlines);"
    fi
    local msg
    msg=$(cat "$ERR")
    if [ -n "$where" ] && ! grep -Fq -e "$where" "$ERR"; then
        p+=" message does not name '$where';"
    elif [ -n "$where" ] && [ "$line" != "-" ]; then
        local rest=${msg#*"$where"} n
        if [ "$line" = any ]; then n='[0-9]+'; else n=$line; fi
        if ! printf '%s\n' "$rest" | head -n 1 | grep -Eq -e "^:${n}([^0-9]|\$)|[Ll]ine ${n}([^0-9]|\$)"; then
            p+=" message does not give line $line of $where;"
        fi
    fi
    local k
    for k in "${keys[@]}"; do
        grep -Eiq -e "$k" "$ERR" || p+=" message does not match /$k/;"
    done
    report "$name" "$p" "$@"
}

# good NAME ARGS...: must exit 0 with something on stdout (further checks by the caller via
# OUT/ERR and the returned problems in GOOD_P).
good() {
    local name=$1
    shift
    run_fiv "$name" "$@"
    GOOD_P=""
    [ "$RC" -eq 0 ] || GOOD_P+=" exit status $(describe_rc), expected 0;"
    [ -s "$OUT" ] || GOOD_P+=" stdout empty;"
}

roots_header='re,im,radius,cond,freq_hz,growth,status'
check_roots_csv() { # appends to GOOD_P
    head -n 1 "$OUT" | grep -q "^$roots_header" || GOOD_P+=" CSV header does not start with $roots_header;"
    local rows
    rows=$(tail -n +2 "$OUT" | grep -c .)
    [ "$rows" -ge 1 ] || GOOD_P+=" no root rows;"
}

# ---- inputs -------------------------------------------------------------------------------------

H=subsystem,mode,freq_hz,a11,a12,a22
# A good modal table: comments on lines 1-2, header on line 3, modes on lines 4-6 (Table 1 rows).
# csv FILE [LINE REPLACEMENT]...: that table with the given lines replaced.
csv() {
    local f=$T/$1
    shift
    local l=("# modal table for the fiv command-line tests" "# pin2, disc5, pin3 of Butlin & Woodhouse Table 1"
             "$H" "pin,2,896,8.29,-14.37,24.92" "disc,5,3573,2.21,0,0.25" "pin,3,2656,5.72,16.89,49.85")
    while [ $# -ge 2 ]; do l[$(($1 - 1))]=$2; shift 2; done
    printf '%s\n' "${l[@]}" >"$f"
}

csv good.csv
csv not_number.csv 5 "disc,5,35x73,2.21,0,0.25"
csv nan_freq.csv 5 "disc,5,nan,2.21,0,0.25"
csv nan_a11.csv 5 "disc,5,3573,NaN,0,0.25"
csv neg_freq.csv 5 "disc,5,-3573,2.21,0,0.25"
csv zero_freq.csv 5 "disc,5,0,2.21,0,0.25"
csv duplicate.csv 6 "pin,2,2656,5.72,16.89,49.85"
csv subsystem.csv 5 "rotor5,5,3573,2.21,0,0.25"
csv missing_col.csv 3 "subsystem,mode,freq_hz,a11,a12" 4 "pin,2,896,8.29,-14.37" \
    5 "disc,5,3573,2.21,0" 6 "pin,3,2656,5.72,16.89"
csv too_few.csv 5 "disc,5,3573,2.21,0"
csv too_many.csv 5 "disc,5,3573,2.21,0,0.25,7"
csv empty_field.csv 5 "disc,5,3573,,0,0.25"
csv inf_value.csv 5 "disc,5,3573,inf,0,0.25"
csv mode_number.csv 5 "disc,five,3573,2.21,0,0.25"
csv neg_zeta.csv 3 "$H,zeta" 4 "pin,2,896,8.29,-14.37,24.92,0.01" 5 "disc,5,3573,2.21,0,0.25,-0.1" \
    6 "pin,3,2656,5.72,16.89,49.85,"
printf '# a modal table\n# with no modes\n%s\n' "$H" >"$T/only_header.csv"
printf '# only\n# comments\n' >"$T/only_comments.csv"
: >"$T/empty.csv"
mkdir "$T/a_directory.csv"
cp "$T/good.csv" "$T/unreadable.csv"
chmod 000 "$T/unreadable.csv"

printf '# p(s) = s^3 - 6 s^2 + 11 s - 6 = (s-1)(s-2)(s-3), ascending powers\n-6\n11\n-6\n1\n' >"$T/good.txt"
printf '# coefficients\n-6\n11\nabc\n1\n' >"$T/coef_nan_line.txt"
: >"$T/coef_empty.txt"
printf '\n  \n\n' >"$T/coef_blank.txt"
printf '# only\n# comments\n' >"$T/coef_comments.txt"
printf '0\n0\n0.0\n-0e3\n' >"$T/coef_zero.txt"
printf '! MPSolve legacy input: dense, real, floating point\ndrf\n0\n3\n-6\n11\n-6\n1\n' >"$T/good.pol"
printf '! MPSolve legacy input with a bad type code\ndrx\n0\n3\n-6\n11\n-6\n1\n' >"$T/bad_type.pol"
printf '! MPSolve legacy input: degree 3 needs 4 coefficients\ndrf\n0\n3\n-6\n11\n' >"$T/too_few.pol"
printf 'Degree = 3;\nReal;\nMonomial;\n-6\n11\n' >"$T/too_few_newer.pol"
printf 'uri\n0\n3\n' >"$T/user.pol"
mkdir "$T/a_directory.pol"

# ---- positive controls --------------------------------------------------------------------------

good control_poly_E1 poly --function E1 --kn 2e6 --epsN0 10
n=$(grep -vc '^#' "$OUT")
[ "$n" -eq 66 ] || GOOD_P+=" $n coefficient lines, expected 66;"
grep -v '^#' "$OUT" | grep -Eqv '^[-+]?[0-9]' && GOOD_P+=" a coefficient line is not a number;"
report control_poly_E1 "$GOOD_P" poly --function E1 --kn 2e6 --epsN0 10

good control_roots_D roots --function D --modes pin2,pin3,disc5 --zeta 0 --mu -0.5
check_roots_csv
report control_roots_D "$GOOD_P" roots --function D --modes pin2,pin3,disc5 --zeta 0 --mu -0.5

# The good files the bad ones are made from, and the good values next to the bad ones.
good control_good_csv poly --model "$T/good.csv"
report control_good_csv "$GOOD_P" poly --model "$T/good.csv"
good control_good_csv_zeta roots --model "$T/good.csv" --zeta 0.01
check_roots_csv
report control_good_csv_zeta "$GOOD_P" roots --model "$T/good.csv" --zeta 0.01
good control_good_values poly --modes pin2,disc5 --mu -0.3 --kn 1e7 --kt 5e6 --epsN0 1 --zeta 0.01 \
    --function E2 --prec 64 --format mpsolve
report control_good_values "$GOOD_P" poly --modes pin2,disc5 --mu -0.3 --kn 1e7 --kt 5e6 --epsN0 1 \
    --zeta 0.01 --function E2 --prec 64 --format mpsolve
good control_roots_digits roots --modes pin2,pin3 --digits 20
check_roots_csv
report control_roots_digits "$GOOD_P" roots --modes pin2,pin3 --digits 20
good control_roots_coef roots --poly "$T/good.txt"
check_roots_csv
report control_roots_coef "$GOOD_P" roots --poly "$T/good.txt"
good control_roots_pol roots --poly "$T/good.pol"
check_roots_csv
report control_roots_pol "$GOOD_P" roots --poly "$T/good.pol"

# ---- modal table (--model FILE) -----------------------------------------------------------------

bad csv_not_a_number "$T/not_number.csv" 5 '35x73' 'not a( valid)? number|invalid number' -- poly --model "$T/not_number.csv"
bad csv_nan_freq "$T/nan_freq.csv" 5 'nan' -- poly --model "$T/nan_freq.csv"
bad csv_nan_a11 "$T/nan_a11.csv" 5 'nan' 'a11' -- poly --model "$T/nan_a11.csv"
bad csv_negative_freq "$T/neg_freq.csv" 5 'freq' 'positive|negative|> ?0' -- poly --model "$T/neg_freq.csv"
bad csv_zero_freq "$T/zero_freq.csv" 5 'freq' 'positive|zero|> ?0' -- poly --model "$T/zero_freq.csv"
bad csv_duplicate_mode "$T/duplicate.csv" 6 'duplicate|twice|repeated' 'pin ?,?2' -- poly --model "$T/duplicate.csv"
bad csv_unknown_subsystem "$T/subsystem.csv" 5 'rotor5' 'subsystem' -- poly --model "$T/subsystem.csv"
bad csv_missing_column "$T/missing_col.csv" 3 'a22' 'missing|required|no column' -- poly --model "$T/missing_col.csv"
bad csv_only_header "$T/only_header.csv" any 'empty|no mode' -- poly --model "$T/only_header.csv"
bad csv_only_comments "$T/only_comments.csv" any 'empty|no (header|mode)' -- poly --model "$T/only_comments.csv"
bad csv_empty_file "$T/empty.csv" - 'empty|no (header|mode)' -- poly --model "$T/empty.csv"
bad csv_too_few_fields "$T/too_few.csv" 5 'field|column' 'few|missing|expected 6' -- poly --model "$T/too_few.csv"
bad csv_too_many_fields "$T/too_many.csv" 5 'field|column' 'many|extra|expected 6' -- poly --model "$T/too_many.csv"
bad csv_empty_field "$T/empty_field.csv" 5 'a11' 'empty|missing|number' -- poly --model "$T/empty_field.csv"
bad csv_inf_value "$T/inf_value.csv" 5 'inf' 'a11' -- poly --model "$T/inf_value.csv"
bad csv_bad_mode_number "$T/mode_number.csv" 5 'five' 'mode' -- poly --model "$T/mode_number.csv"
bad csv_negative_zeta "$T/neg_zeta.csv" 5 'zeta' '>= ?0|negative|non-?negative' -- poly --model "$T/neg_zeta.csv"
bad csv_errors_in_roots_too "$T/duplicate.csv" 6 'duplicate|twice|repeated' -- roots --model "$T/duplicate.csv"
bad csv_missing_file "$T/no_such_table.csv" - 'no such file|cannot|not found|does not exist' -- poly --model "$T/no_such_table.csv"
bad csv_directory "$T/a_directory.csv" - 'directory|cannot|not a (regular )?file' -- poly --model "$T/a_directory.csv"
if [ "$(id -u)" -ne 0 ]; then
    bad csv_unreadable "$T/unreadable.csv" - 'permission|cannot|denied' -- poly --model "$T/unreadable.csv"
else
    echo "note csv_unreadable not run: root reads a mode-000 file (csv_directory covers a file that cannot be read)"
fi

# ---- model options ------------------------------------------------------------------------------

bad modes_unknown --modes - 'pin9' 'unknown|no (such )?mode|not found' -- poly --modes pin2,pin9
bad mu_abc --mu - 'abc|number' -- poly --mu abc
bad kn_zero --kn - 'positive|> ?0|zero' -- poly --kn 0
bad kn_negative --kn - 'positive|negative|> ?0' -- poly --kn -5
bad epsN0_negative --epsN0 - '>= ?0|negative|non-?negative' -- poly --epsN0 -1
bad zeta_nan --zeta - 'nan' -- poly --zeta nan
bad function_E3 function - 'E3' 'unknown|expected|D, E1' -- poly --function E3
bad roots_mu_abc --mu - 'abc|number' -- roots --mu abc
bad roots_kn_zero --kn - 'positive|> ?0|zero' -- roots --kn 0
bad roots_function_E3 function - 'E3' -- roots --function E3

# ---- options of poly and roots ------------------------------------------------------------------

bad poly_unknown_option --bogus - 'unknown|unrecognized|invalid' -- poly --bogus
bad roots_unknown_option --frobnicate - 'unknown|unrecognized|invalid' -- roots --frobnicate 3
bad missing_value_mu --mu - 'missing|value|requires|expects' -- poly --mu
bad missing_value_model --model - 'missing|value|requires|expects' -- poly --model
bad missing_value_poly --poly - 'missing|value|requires|expects' -- roots --poly
bad missing_value_digits --digits - 'missing|value|requires|expects' -- roots --modes pin2 --digits
bad poly_prec_1 --prec - 'range|at least|too small|minimum|must be' -- poly --prec 1
bad poly_format_xml --format - 'xml' -- poly --format xml
bad roots_digits_0 --digits - 'range|at least|positive|>= ?1|must be' -- roots --digits 0
bad roots_digits_abc --digits - 'abc|integer|number' -- roots --digits abc
bad roots_digits_blank --digits - 'integer' -- roots --digits ' 5'
bad perturb_trials_hex --trials - 'integer' -- perturb --trials 0x10

# ---- roots --poly FILE --------------------------------------------------------------------------

bad poly_missing_file "$T/no_such_poly.txt" - 'no such file|cannot|not found|does not exist' -- roots --poly "$T/no_such_poly.txt"
bad poly_directory "$T/a_directory.pol" - 'directory|cannot|not a (regular )?file' -- roots --poly "$T/a_directory.pol"
bad coef_not_a_number "$T/coef_nan_line.txt" 4 'abc' 'not a( valid)? number|invalid|number' -- roots --poly "$T/coef_nan_line.txt"
bad coef_empty_file "$T/coef_empty.txt" - 'empty|no coefficient' -- roots --poly "$T/coef_empty.txt"
bad coef_blank_lines "$T/coef_blank.txt" - 'empty|no coefficient' -- roots --poly "$T/coef_blank.txt"
bad coef_only_comments "$T/coef_comments.txt" - 'empty|no coefficient' -- roots --poly "$T/coef_comments.txt"
bad coef_all_zero "$T/coef_zero.txt" any 'zero' -- roots --poly "$T/coef_zero.txt"
bad pol_bad_type_code "$T/bad_type.pol" 2 'drx' 'type' -- roots --poly "$T/bad_type.pol"
bad pol_too_few_coefs "$T/too_few.pol" any 'too few|missing|expected 4' -- roots --poly "$T/too_few.pol"
bad pol_newer_too_few_coefs "$T/too_few_newer.pol" any 'too few|missing|expected 4' -- roots --poly "$T/too_few_newer.pol"
bad pol_user_program "$T/user.pol" 1 'uri|user' -- roots --poly "$T/user.pol"
bad poly_with_mu --poly - '--mu|model option|combin|together|both' -- roots --poly "$T/good.txt" --mu 0.3
bad mu_with_poly --poly - '--mu|model option|combin|together|both' -- roots --mu 0.3 --poly "$T/good.txt"
bad poly_with_function --poly - '--function|model option|combin|together|both' -- roots --poly "$T/good.txt" --function E1

printf '# p(s) = 1 + 2.5 s, with a decimal comma\n1\n2,5\n' >"$T/coef_comma.txt"
printf 're,im\n1,0\n2\n' >"$T/coef_header_short.txt"
printf '\377\376-\0006\000\n\000' >"$T/coef_utf16.txt"
bad coef_decimal_comma "$T/coef_comma.txt" 3 "'2,5'" 'comma' -- roots --poly "$T/coef_comma.txt"
bad coef_header_short_line "$T/coef_header_short.txt" 3 "re,im" -- roots --poly "$T/coef_header_short.txt"
bad coef_utf16 "$T/coef_utf16.txt" 1 'UTF-16' -- roots --poly "$T/coef_utf16.txt"
bad poly_stdin_empty "<stdin>" 1 'empty' -- roots --poly -
bad descending_without_poly --descending - 'no --poly' -- roots --modes pin2 --descending
bad descending_pol "$T/good.pol" 1 'MPSolve .pol' 'descending' -- roots --poly "$T/good.pol" --descending
bad descending_given_twice --descending - 'twice' -- roots --poly "$T/good.txt" --descending --descending
bad model_stdin_empty "<stdin>" 1 'empty table' -- poly --model -

# ---- certify --roots FILE -----------------------------------------------------------------------

printf '1 0\n2.0000000000000001 0\n3 -1e-30\n' >"$T/r_good.txt"
printf '# roots\n1 2\nnan 0\n' >"$T/r_nan.txt"
printf '1 2\n\n3 inf\n' >"$T/r_inf.txt"
printf '1 2\n3 4 5\n' >"$T/r_three.txt"
printf '1 2\n3\n' >"$T/r_one.txt"
printf '1,2\n3,,4\n' >"$T/r_commas.txt"
printf '1 2\n0x1p3 0\n' >"$T/r_hex.txt"
printf 're,radius\n1,2\n' >"$T/r_no_im.csv"
printf 're,im,status\n1,2,ok\n3,4\n' >"$T/r_short_row.csv"
printf 're,im\n1,\n' >"$T/r_empty_im.csv"
printf ',,,\n1 2\n' >"$T/r_only_commas.txt"
printf 're i,re,im\n1 2\n' >"$T/r_csv_header.txt"
printf '1 2\n\000\n' >"$T/r_nul.txt"
printf '# nothing\n\n' >"$T/r_comments.txt"
: >"$T/r_empty.txt"
mkdir "$T/r_directory"

good control_certify certify --poly "$T/good.txt" --roots "$T/r_good.txt"
head -n 1 "$OUT" | grep -q '^re,im,radius,correct_digits,status' || GOOD_P+=" header;"
report control_certify "$GOOD_P" certify --poly "$T/good.txt" --roots "$T/r_good.txt"

bad certify_nan "$T/r_nan.txt" 3 'nan' -- certify --poly "$T/good.txt" --roots "$T/r_nan.txt"
bad certify_inf "$T/r_inf.txt" 3 'inf' -- certify --poly "$T/good.txt" --roots "$T/r_inf.txt"
bad certify_three_fields "$T/r_three.txt" 2 'field|number' -- certify --poly "$T/good.txt" --roots "$T/r_three.txt"
bad certify_one_field "$T/r_one.txt" 2 'field|number' -- certify --poly "$T/good.txt" --roots "$T/r_one.txt"
bad certify_two_commas "$T/r_commas.txt" 2 'comma|field' -- certify --poly "$T/good.txt" --roots "$T/r_commas.txt"
bad certify_hex "$T/r_hex.txt" 2 '0x1p3' -- certify --poly "$T/good.txt" --roots "$T/r_hex.txt"
bad certify_header_no_im "$T/r_no_im.csv" 1 'im' -- certify --poly "$T/good.txt" --roots "$T/r_no_im.csv"
bad certify_short_row "$T/r_short_row.csv" 3 'field' -- certify --poly "$T/good.txt" --roots "$T/r_short_row.csv"
bad certify_empty_im "$T/r_empty_im.csv" 2 'empty|im' -- certify --poly "$T/good.txt" --roots "$T/r_empty_im.csv"
bad certify_only_commas "$T/r_only_commas.txt" 1 'field|number' -- certify --poly "$T/good.txt" --roots "$T/r_only_commas.txt"
bad certify_csv_header_not_re "$T/r_csv_header.txt" 1 'field|number' -- certify --poly "$T/good.txt" --roots "$T/r_csv_header.txt"
bad certify_nul "$T/r_nul.txt" 2 'NUL|binary' -- certify --poly "$T/good.txt" --roots "$T/r_nul.txt"
bad certify_only_comments "$T/r_comments.txt" any 'no roots|empty' -- certify --poly "$T/good.txt" --roots "$T/r_comments.txt"
bad certify_empty "$T/r_empty.txt" any 'empty' -- certify --poly "$T/good.txt" --roots "$T/r_empty.txt"
bad certify_missing "$T/r_missing.txt" - 'no such file|cannot' -- certify --poly "$T/good.txt" --roots "$T/r_missing.txt"
bad certify_directory "$T/r_directory" - 'directory|cannot' -- certify --poly "$T/good.txt" --roots "$T/r_directory"
bad certify_no_roots --roots - 'required' -- certify --poly "$T/good.txt"
bad certify_bad_poly "$T/coef_nan_line.txt" 4 'abc' -- certify --poly "$T/coef_nan_line.txt" --roots "$T/r_good.txt"
bad certify_model_error --kn - 'positive' -- certify --kn 0 --roots "$T/r_good.txt"
printf '(1, 0)\n2 0\n' >"$T/r_mixed.txt"
printf '[1.+0.j 2.+0.j\n' >"$T/r_open_array.txt"
bad certify_mixed_forms "$T/r_mixed.txt" 2 'one form per file' -- certify --poly "$T/good.txt" --roots "$T/r_mixed.txt"
bad certify_open_array "$T/r_open_array.txt" 1 "no closing" -- certify --poly "$T/good.txt" --roots "$T/r_open_array.txt"
bad certify_stdin_twice --roots - 'standard input' -- certify --poly - --roots -
bad certify_stdin_model_twice --roots - 'standard input' -- certify --model - --roots -
bad certify_roots_stdin_empty "<stdin>" 1 'empty' -- certify --poly "$T/good.txt" --roots -
bad certify_descending_model --descending - 'no --poly' -- certify --roots "$T/r_good.txt" --descending

# ---- perturb, locus, reduce, study options ------------------------------------------------------

M=(--modes pin2,pin3 --function E1 --kn 2e6)
bad perturb_vary_no_range --vary - 'NAME=LO:HI' -- perturb "${M[@]}" --vary mu
bad perturb_vary_unknown --vary - 'unknown' 'xi' -- perturb "${M[@]}" --vary xi=0:1
bad perturb_vary_reversed --vary - 'LO > HI' -- perturb "${M[@]}" --vary mu=0.6:0.4
bad perturb_vary_nan --vary - 'nan' -- perturb "${M[@]}" --vary mu=nan:0.6
bad perturb_vary_hex --vary - '0x1' -- perturb "${M[@]}" --vary mu=0x1:2
bad perturb_vary_kn_zero --vary - '> 0' -- perturb "${M[@]}" --vary kn=0:1e6
bad perturb_vary_no_mode --vary - 'pin9' -- perturb "${M[@]}" --vary f.pin9=0.9:1.1 --out "$T/run/pert"
bad perturb_trials --trials - 'range' -- perturb "${M[@]}" --trials -1
bad perturb_noise --noise - 'noise' -- perturb "${M[@]}" --noise 2
bad perturb_out_missing_parent "$T/no/such/dir" - 'cannot|no such' -- perturb "${M[@]}" --trials 1 --out "$T/no/such/dir"
bad locus_no_sweep --sweep - 'required' -- locus "${M[@]}"
bad locus_sweep_equal --sweep - 'LO = HI' -- locus "${M[@]}" --sweep kn=1e6:1e6
bad locus_sweep_log_negative --sweep - '> 0' -- locus "${M[@]}" --sweep kt=-1:1e6
bad locus_sweep_steps --sweep - '2..100000' -- locus "${M[@]}" --sweep mu=0:1:1
bad locus_sweep_inf --sweep - 'inf' -- locus "${M[@]}" --sweep kn=1e3:inf
bad locus_sweep_twice --sweep - 'twice' -- locus "${M[@]}" --sweep mu=0:1 --sweep kn=1e3:1e6
bad locus_bad_option_out --sweep - 'abc' -- locus "${M[@]}" --sweep mu=0:1:abc --out "$T/run/loc"
bad reduce_freq --freq - 'abc' -- reduce --freq abc
bad reduce_freq_negative --freq - 'negative|>= ?0' -- reduce --freq -5
bad reduce_scan --scan - 'LO' -- reduce --scan 5:1
bad reduce_both --freq - 'exactly one' -- reduce --freq 100 --scan 100:200
bad study_unknown --bogus - 'unknown' -- study --bogus --out "$T/run/study"
bad study_out_missing_parent "$T/no/such/study" - 'cannot|no such' -- study --out "$T/no/such/study"

# ---- arguments: repeated, empty, unprintable ----------------------------------------------------

bad poly_given_twice --poly - 'twice' -- roots --poly "$T/good.txt" --poly "$T/good.pol"
bad roots_given_twice --roots - 'twice' -- certify --poly "$T/good.txt" --roots "$T/r_good.txt" --roots "$T/r_nan.txt"
bad mu_given_twice --mu - 'twice' -- poly --mu 0.3 --mu 0.4
bad modes_empty --modes - 'empty' -- roots --modes ''
bad modes_newline --modes - 'pin2' -- roots --modes $'pin2\npin3'
bad mu_escape --mu - 'number' -- roots --mu $'0.5\033[2J'
bad command_newline "" - 'unknown command' -- $'ro\nots'

# ---- the command itself -------------------------------------------------------------------------

bad unknown_subcommand frobnicate - 'unknown|command' -- frobnicate --mu 0.5
bad no_arguments "" - 'command|usage' --

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
