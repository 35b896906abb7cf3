#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Outputs people can read with any CSV reader (issue 17): one CSV per stdout (a header, then rows of as
# many fields, no comment lines) for roots, perturb, reduce --freq, reduce --scan and locus; the other
# tables under --out with plain headers; rows by frequency, then growth; --positive keeps one root of
# each conjugate pair (the rows it leaves out have their conjugate printed); perturb's verdicts follow
# its printed spreads; locus sweeps zeta as perturb varies it; singular and plural by count; progress
# on stderr when it is a terminal, and none when it is not.
#
# Usage (ctest): bash tests/cli_outputs.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_outputs: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/cli_lib.sh"
in_tempdir cli_outputs

# one_csv FILE: a header line naming columns, then rows with as many fields; no comment or blank line
one_csv() {
    awk -F, 'NR == 1 { n = NF; if ($0 !~ /^[a-z_]+(,[a-z_]+)*$/) { print " header '\''" $0 "'\'';"; bad = 1 }; next }
             /^#/ || /^$/ { print " line " NR " is a comment or blank;"; bad = 1; exit }
             NF != n { print " line " NR " has " NF " fields, the header " n ";"; bad = 1; exit }
             END { if (NR < 2) print " no rows;" }' "$1" || echo " (awk failed)"
}
# sorted FILE [GROUP]: rows by freq_hz, then growth (within each value of column GROUP, when given)
sorted() {
    awk -F, -v group="${2:-}" 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "freq_hz") f = i; if ($i == "growth") g = i; if ($i == group) k = i }; next }
        { key = k ? $k : ""
          if (NR > 2 && key == pk && ($f + 0 < pf + 0 || ($f + 0 == pf + 0 && $g + 0 < pg + 0))) { print " line " NR " is out of order;"; exit }
          pf = $f; pg = $g; pk = key }' "$1" || echo " (awk failed)"
}

M=(--modes pin2,pin3,disc5 --function E1 --kn 2e6 --epsN0 10)

# ---- fiv roots ------------------------------------------------------------------------------------
run_fiv roots "${M[@]}"
cp "$OUT" all.csv
p="$(one_csv all.csv)$(sorted all.csv)"
[ "$(($(wc -l <all.csv) - 1))" -eq 13 ] || p+=" $(($(wc -l <all.csv) - 1)) rows, expected 13;"
report "roots: one CSV, by frequency then growth" "$p"
run_fiv roots "${M[@]}" --positive
cp "$OUT" positive.csv
# each row of all.csv left out is in the lower half-plane, clear of the real axis, and its conjugate (a
# printed disc meeting the mirror image of its disc) is a row of positive.csv; every row kept is a row of
# all.csv
p="$(one_csv positive.csv)$(sorted positive.csv)"
p+=$(awk -F, 'FNR == 1 { next } FILENAME == ARGV[1] { n++; re[n] = $1; im[n] = $2; r[n] = $3; kept[$1 "," $2] = 1; next }
    { if (!(($1 "," $2) in kept)) { left++
          if (!($2 < 0 && -$2 > $3)) print " left out " $1 "," $2 " (not clear of the real axis below it);"
          found = 0
          for (k = 1; k <= n; k++) { d = sqrt(($1 - re[k]) ^ 2 + ($2 + im[k]) ^ 2); if (d <= $3 + r[k]) found = 1 }
          if (!found) print " left out " $1 "," $2 " without its conjugate printed;" }
      else seen++ }
    END { if (seen != n) print " a printed row is not a row of the full table;"
          if (left != 6) print " " left " rows left out, expected the 6 of the lower half-plane;" }' positive.csv all.csv ||
    echo " (awk failed)")
grep -q "7 printed (--positive: 6 conjugates left out)" "$ERR" || p+=" the summary does not count the rows left out;"
report "roots --positive: one of each conjugate pair" "$p"
printf '1\n0\n1 1\n' >complex.txt
refused "roots --positive refuses complex coefficients" "complex coefficients" /dev/null roots --poly complex.txt --positive

# ---- fiv perturb ---------------------------------------------------------------------------------
run_fiv perturb "${M[@]}" --trials 4 --samples 3
cp "$OUT" perturb.csv
p="$(one_csv perturb.csv)$(sorted perturb.csv)"
[ "$(($(wc -l <perturb.csv) - 1))" -eq 13 ] || p+=" $(($(wc -l <perturb.csv) - 1)) rows, expected 13;"
# the verdict from the printed spreads: resolved < 0.1, marginal < 1, numerically-limited at least 1
p+=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "numerical_spread") n = i; if ($i == "physical_spread") ph = i; if ($i == "verdict") v = i }; next }
    { want = !($ph > 0) ? "numerically-limited" : $n < 0.1 * $ph ? "resolved" : $n < $ph ? "marginal" : "numerically-limited"
      if ($v != want) print " line " NR ": verdict " $v " for spreads " $n " and " $ph ";" }' perturb.csv ||
    echo " (awk failed)")
report "perturb: one CSV, by frequency then growth, verdicts from the spreads" "$p"
run_fiv perturb "${M[@]}" --trials 4 --samples 3 --positive
p="$(one_csv "$OUT")$(sorted "$OUT")"
[ "$(($(wc -l <"$OUT") - 1))" -eq 7 ] || p+=" $(($(wc -l <"$OUT") - 1)) rows, expected 7;"
awk -F, 'NR > 1 && $1 < 0' "$OUT" | grep -q . && p+=" a negative frequency printed;"
report "perturb --positive: one of each conjugate pair" "$p"

# ---- fiv reduce ----------------------------------------------------------------------------------
run_fiv reduce --modes pin2,pin3,disc4,disc5 --freq 3000 --mu -0.5 --out R
p="$(one_csv "$OUT")"
for f in ranking modes compare; do
    [ -s "R/$f.csv" ] && p+=$(one_csv "R/$f.csv" | sed "s/^/ $f.csv:/") || p+=" R/$f.csv missing;"
done
[ -s R/compare.csv ] && p+=$(sorted R/compare.csv model)
grep -q "^fiv reduce: selected: pin2,pin3,disc4,disc5 " "$ERR" || p+=" the selection is not on stderr;"
report "reduce --freq: one CSV on stdout, the other tables under --out" "$p"
run_fiv reduce --modes pin2,pin3,disc4,disc5 --scan 0:5000
report "reduce --scan: one CSV on stdout" "$(one_csv "$OUT")"

# ---- fiv locus -----------------------------------------------------------------------------------
run_fiv locus --modes pin2,pin3 --function E1 --kn 2e6 --epsN0 10 --sweep zeta=0:0.02:5 --out L
p="$(one_csv "$OUT")$(sorted "$OUT" zeta)"
[ "$RC" -le 1 ] || p+=" exit $RC;"
[ "$(cut -d, -f1 "$OUT" | sed 1d | sort -u | tr '\n' ' ')" = "0 0.005 0.01 0.015 0.02 " ] || p+=" zeta values $(cut -d, -f1 "$OUT" | sed 1d | sort -u | tr '\n' ' ');"
[ "$(head -n 1 L/locus_paths.csv)" = "freq_hz,growth,zeta,root" ] || p+=" locus_paths.csv header '$(head -n 1 L/locus_paths.csv)';"
for f in locus locus_points locus_checks; do [ "$(head -c 1 "L/$f.csv")" = "#" ] && p+=" $f.csv starts with a comment;"; done
report "locus --sweep zeta: one CSV, by value then frequency; plain headers under --out" "$p"
# the sweep's roots at zeta = 0.01 are fiv roots' roots of the model with --zeta 0.01 (its discs meet theirs)
awk -F, 'NR > 1 && $1 == 0.01 { print $3 "," $4 "," $5 }' "$OUT" >swept.csv
run_fiv roots --modes pin2,pin3 --function E1 --kn 2e6 --epsN0 10 --zeta 0.01
p=$(awk -F, 'FILENAME == ARGV[1] { n++; re[n] = $1; im[n] = $2; r[n] = $3; next } FNR > 1 { m++
        found = 0
        for (k = 1; k <= n; k++) if (sqrt(($1 - re[k]) ^ 2 + ($2 - im[k]) ^ 2) <= $3 + r[k]) found = 1
        if (!found) print " root " $1 "," $2 " of --zeta 0.01 not in the sweep;" }
    END { if (m != n || n == 0) print " " n " swept roots against " m ";" }' swept.csv "$OUT" || echo " (awk failed)")
report "locus --sweep zeta: the roots at each value are the model's at that zeta" "$p"
refused "locus --sweep zeta refuses a negative damping" ">= 0" /dev/null locus --modes pin2 --sweep zeta=-0.01:0.01

# ---- singular and plural -------------------------------------------------------------------------
run_fiv poly --modes pin2
p=""
grep -q "^# model: .*, 1 mode: pin2$" "$OUT" || p+=" '$(grep '^# model' "$OUT")';"
printf '1 0\n' >one_root.txt
printf '2\n-1\n' >linear.txt
run_fiv certify --poly linear.txt --roots one_root.txt
grep -q "1 given root against the 1 root of" "$ERR" || p+=" certify: '$(head -c 200 "$ERR")';"
run_fiv perturb --modes pin2,pin3 --function E1 --kn 2e6 --trials 1 --samples 1
grep -q "1 noise trial (" "$ERR" && grep -q "1 physical sample " "$ERR" || p+=" perturb: '$(head -c 300 "$ERR")';"
grep -Eq "[^0-9]1 (modes|roots|trials|samples|values|checks|digits)[^a-z]" "$ERR" && p+=" a plural after 1;"
report "singular and plural by count" "$p"

# ---- progress on a terminal, none elsewhere ------------------------------------------------------
if ! command -v script >/dev/null; then
    echo "skip progress: script(1) is not installed"
else
    # the program's stderr on a pseudo-terminal (stdout to a file), what it drew captured
    on_tty() { script -qec "$(printf '%q ' "$FIV" "$@") >/dev/null" /dev/null </dev/null >tty.txt 2>&1; }
    on_tty perturb --modes pin2,pin3 --function E1 --kn 2e6 --trials 30 --samples 3
    p=""
    grep -q $'\r.*fiv perturb: [0-9]* of 33 solves' tty.txt || p+=" perturb drew no count;"
    on_tty locus --modes pin2,pin3 --function E1 --kn 2e6 --sweep mu=0.4:0.6:9
    grep -q $'\r.*fiv locus: [0-9]* of 9 values' tty.txt || p+=" locus drew no count;"
    # past a second, a clock: 8000 digits take about 3 s in a plain build here (3000 took 0.7 s once the
    # engine got faster, and the case then passed only in the slower sanitized build)
    on_tty roots --function E1 --kn 2e6 --epsN0 10 --digits 8000
    grep -q $'\r.*fiv roots: solving, [0-9]* s' tty.txt || p+=" roots (past a second) drew no clock;"
    grep -q $'fiv roots: 65 roots' tty.txt || p+=" the summary is missing;"
    "$FIV" roots --function E1 --kn 2e6 --epsN0 10 >r65.csv 2>/dev/null
    on_tty certify --function E1 --kn 2e6 --epsN0 10 --roots r65.csv --digits 6000 # about 2.7 s here
    grep -q $'\r.*fiv certify: certifying, [0-9]* s' tty.txt || p+=" certify (past a second) drew no clock;"
    report "progress on stderr when it is a terminal" "$p"
    run_fiv perturb --modes pin2,pin3 --function E1 --kn 2e6 --trials 30 --samples 3
    p=""
    grep -q $'\r' "$ERR" && p+=" perturb drew progress into a file;"
    [ "$(wc -l <"$ERR")" -eq 1 ] || p+=" stderr has $(wc -l <"$ERR") lines;"
    report "no progress when stderr is not a terminal" "$p"
fi
finish
