#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv boundary: the CSV read back and checked against fiv roots at the printed lo and hi (the verdicts
# are certified at exactly those decimals: the root at the row's frequency has the row's stability at
# each end, and its growth is no smaller in size than the printed bound); brackets narrow enough and
# sorted; a marginal end narrowed, not reported; bad input exits 2 with one line and nothing on stdout.
# Usage (ctest): bash tests/cli_boundary.sh PATH_TO_FIV SHARED_DIR
set -u
FIV=${1:-}
[ -x "$FIV" ] || { echo "cli_boundary: fiv program '$FIV' not executable; skipping" >&2; exit 77; }
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/cli_lib.sh"
in_tempdir cli_boundary
HEADER=param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi

# the row of fiv roots ($1: its CSV) nearest frequency $2 (positive frequencies): "stability growth radius"
nearest_root() {
    awk -F, -v f="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["freq_hz"] > 0 { d = $c["freq_hz"] - f; if (d < 0) d = -d; if (best == "" || d < best) { best = d; row = $c["stability"] " " $c["growth"] " " $c["radius"] } }
        END { print row }' "$1"
}

# 1. each row read back: CSV shape, sorted, narrow; at lo and at hi fiv roots (an independent run at the
#    printed decimal) gives the root at freq_hz the row's stability, and |growth| >= |printed bound|
check_rows() { # check_rows NAME MODEL-OPTIONS... (the run's CSV in $OUT)
    local name=$1 p="" line param lo hi f glo ghi slo shi prev=-1e308
    shift
    [ "$(head -n 1 "$OUT")" = "$HEADER" ] || p+=" header '$(head -n 1 "$OUT")';"
    [ "$(wc -l <"$OUT")" -ge 2 ] || p+=" no crossing;"
    cp "$OUT" rows.csv
    while IFS=, read -r param lo hi f glo ghi slo shi; do
        awk -v a="$prev" -v b="$lo" 'BEGIN { exit !(a <= b) }' || p+=" not sorted at $lo;"
        prev=$lo
        awk -v a="$lo" -v b="$hi" 'BEGIN { w = b - a; m = (a < 0 ? -a : a); n = (b < 0 ? -b : b); if (n < m) m = n; exit !(w > 0 && w <= 1e-6 * m) }' ||
            p+=" bracket [$lo, $hi] wider than 1e-6;"
        for end in lo hi; do
            local at=$lo want=$slo g=$glo
            [ $end = hi ] && at=$hi want=$shi g=$ghi
            "$FIV" roots "$@" --"$param" "$at" >roots.csv 2>/dev/null
            read -r st gr rad <<<"$(nearest_root roots.csv "$f")"
            [ "$st" = "$want" ] || p+=" $param = $at: fiv roots says $st at $f Hz, the row $want;"
            awk -v g="$g" -v gr="$gr" -v r="$rad" 'BEGIN { if (g > 0) exit !(g <= gr + r); if (g < 0) exit !(g >= gr - r); exit 0 }' ||
                p+=" $param = $at: printed growth $g beyond fiv roots' $gr +- $rad;"
        done
    done < <(tail -n +2 rows.csv)
    report "$name" "$p"
}

run_fiv boundary --vary mu=-1:1
p=""
[ "$RC" -eq 0 ] || p+=" exit $RC;"
grep -Eq '^fiv boundary: [0-9]+ crossings? of 30 roots .*; [0-9]+ certified solves? at [0-9]+ values; [0-9.]+ s$' "$ERR" || p+=" no summary line;"
report "mu -1:1 on Table 1: exit 0 and a summary" "$p"
check_rows "mu -1:1 on Table 1 (D): rows read back against fiv roots"
cp "$OUT" mu.csv

run_fiv boundary --function E1 --epsN0 10 --mu -0.5 --vary zeta=0:0.02
check_rows "the issue's zeta 0:0.02 (E1, epsN0 10, anticlockwise): rows against fiv roots" --function E1 --epsN0 10 --mu -0.5
p=""
awk -F, 'NR > 1 && $4 > 11154.0 && $4 < 11154.1 && $3 < 0.0005 && $7 == "unstable" { found = 1 } END { exit !found }' "$OUT" ||
    p+=" the 11154.07 Hz root's stabilising zeta not bracketed below 0.0005;"
grep -q "narrowed" "$ERR" || p+=" the marginal end at zeta = 0 (disc 9's pole on the axis) not said;"
report "the 11154.07 Hz root stabilised by zeta < 0.0005; zeta = 0 narrowed" "$p"

# 2. the same bytes from --opt=value, and from 1 and 2 threads
run_fiv boundary --vary=mu=-1:1 --threads 1
p=""
cmp -s "$OUT" mu.csv || p+=" --vary=VALUE --threads 1 differs;"
run_fiv boundary --vary mu=-1:1 --threads 2
cmp -s "$OUT" mu.csv || p+=" --threads 2 differs;"
report "--opt=value and thread counts give the same CSV" "$p"

# 3. a marginal end: every root of the undamped model is on the axis at zeta = 0: narrowed, not reported
run_fiv boundary --modes pin2,pin3,disc5 --vary zeta=0:0.02
p=""
[ "$RC" -eq 0 ] || p+=" exit $RC;"
[ "$(cat "$OUT")" = "$HEADER" ] || p+=" rows reported: $(tail -n +2 "$OUT" | head -n 2 | tr '\n' ' ');"
grep -q "narrowed where a root is marginal.*: 4 roots at 0 " "$ERR" || p+=" the narrowed end not said;"
report "zeta = 0 with every root on the axis: narrowed, no row" "$p"

# 4. bad input: one line, exit 2, nothing on stdout
refused "zero width" "zero width" /dev/null boundary --vary zeta=0:0
refused "LO > HI" "LO > HI" /dev/null boundary --vary mu=0.6:0.3
refused "outside the domain" "kn" /dev/null boundary --vary kn=-1:3
refused "negative zeta" "zeta" /dev/null boundary --vary zeta=-0.01:0.02
refused "unknown parameter" "--vary" /dev/null boundary --vary nu=0:1
refused "unknown mode" "pin9" /dev/null boundary --vary f.pin9=0.9:1.1
refused "not a number" "--vary" /dev/null boundary --vary mu=a:b
refused "no --vary" "--vary" /dev/null boundary
refused "--tol 0" "--tol" /dev/null boundary --vary mu=0:1 --tol 0
refused "--tol 1" "--tol" /dev/null boundary --vary mu=0:1 --tol 1
refused "--digits 0" "--digits" /dev/null boundary --vary mu=0:1 --digits 0
refused "--scan 1" "--scan" /dev/null boundary --vary mu=0:1 --scan 1

# 5. help
run_fiv boundary --help
p=""
[ "$RC" -eq 0 ] || p+=" exit $RC;"
for o in --vary --tol --digits --scan --threads --conjugates; do grep -q -e "$o" "$OUT" || p+=" $o not in the help;"; done
run_fiv --help
grep -q "^  boundary" "$OUT" || p+=" fiv --help does not list boundary;"
report "help" "$p"

# 6. the summary echoes the range as given (shortest decimals, issue 30), not with binary noise
run_fiv boundary --vary mu=0.1:0.2
p=""
grep -q '^fiv boundary: mu = 0\.1\.\.0\.2, ' "$ERR" || p+=" range echoed as: $(head -n 1 "$ERR");"
grep -q '0\.1000000000000000' "$ERR" && p+=" binary noise in the summary;"
grep -q 'the search varies it over 0\.1\.\.0\.2' "$ERR" || p+=" the model line's mu not said to be the options' value;"
report "the summary echoes mu=0.1:0.2 as given" "$p"
finish
