#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/tools/disc_check, the outside check of fiv's printed discs in Arb: it accepts what `fiv roots`
# prints on small polynomials (its own, and MPSolve's wilk20 and mig1_100 when ../shared has them),
# including an ok disc whose centre is moved by 0.9 of its radius from an exact root (still true), and
# rejects planted faults: a centre moved by 2 and by 1.1 radii, a radius halved below the centre's
# true error, a row deleted, a row replaced by a copy of its neighbour, a cluster_size changed. The
# 0.9 / 1.1 pair fails a containment test loose or strict by more than 10 %. Bad input: exit 2 with one line naming file and line.
#
# Usage (ctest): bash tests/disc_check.sh DISC_CHECK FIV [SHARED_DIR]   (exit 77: skipped)
set -u
CHECK=${1:-}
FIV=${2:-}
SHARED=${3:-}
if [ -z "$CHECK" ] || [ ! -x "$CHECK" ]; then
    echo "disc_check: checker '${CHECK}' not built (Arb not found); skipping" >&2
    exit 77
fi
if ! command -v python3 >/dev/null 2>&1; then
    echo "disc_check: python3 not found (it plants the faults); skipping" >&2
    exit 77
fi
case $CHECK in /*) ;; *) CHECK=$PWD/$CHECK ;; esac
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/cli_lib.sh"
in_tempdir disc_check

# check POLY CSV: the checker's exit status in RC, its output in check.out
check() {
    "${TIMEOUT[@]}" "$CHECK" "$1" "$2" >check.out 2>check.err
    RC=$?
}
# accepts NAME POLY: fiv roots --digits 16 on POLY, and the checker says every disc holds its roots
accepts() {
    local p=""
    "${TIMEOUT[@]}" "$FIV" roots --poly "$2" --digits 16 >"$1.csv" 2>/dev/null || p+=" fiv roots failed;"
    check "$2" "$1.csv"
    [ "$RC" -eq 0 ] || p+=" exit $RC, expected 0: $(tail -n 1 check.out)$(cat check.err);"
    grep -q "outside 0, wrong count 0, not decided 0" check.out || p+=" not every disc contained;"
    report "accepts fiv's discs on $1" "$p"
}
# plant CSV OUT LINE OP [ARG]: a copy of CSV with row LINE changed: move F (re += F radius, exactly),
# halve (radius / 2), delete, dup (the next row replaced by this one), cluster N (cluster_size N on
# every cluster row)
plant() {
    python3 - "$@" <<'EOF'
import sys
from decimal import Decimal, getcontext
getcontext().prec = 200
src, out, line, op = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
rows = open(src).read().splitlines()
head = rows[0].split(',')
col = {name: i for i, name in enumerate(head)}
f = rows[line - 1].split(',')
if op == 'move':
    f[col['re']] = str(Decimal(f[col['re']]) + Decimal(sys.argv[5]) * Decimal(f[col['radius']]))
elif op == 'halve':
    f[col['radius']] = str(Decimal(f[col['radius']]) / 2)
rows[line - 1] = ','.join(f)
if op == 'delete':
    del rows[line - 1]
if op == 'dup':
    rows[line] = rows[line - 1]
if op == 'cluster':
    for k in range(1, len(rows)):
        g = rows[k].split(',')
        if g[col['status']] == 'cluster':
            g[col['cluster_size']] = sys.argv[5]
            rows[k] = ','.join(g)
open(out, 'w').write('\n'.join(rows) + '\n')
EOF
}
# rejects NAME POLY CSV WHAT: the checker exits 1 and its output holds WHAT
rejects() {
    local p=""
    check "$2" "$3"
    [ "$RC" -eq 1 ] || p+=" exit $RC, expected 1: $(tail -n 1 check.out);"
    grep -q -e "$4" check.out || p+=" no '$4' in the output;"
    report "rejects $1" "$p"
}

# (x - 1)(x - 2)(x - 3)(x^2 + 1): exact roots 1, 2, 3 (printed exactly), +-i
printf '%s\n' -6 11 -12 12 -6 1 >roots5.coef
# s^2 (s - 3) (s^2 + 1)^2 ... a cluster of exact zeros and two double roots +-i
printf '%s\n' 0 0 -3 1 -6 2 -3 1 >clusters.coef
# (x - i)(x - 2), complex coefficients "re im"
printf '%s\n' '0 2' '-2 -1' '1 0' >complex.coef
# the newer .pol header: (x - 1/2)(x + 3) = x^2 + 5/2 x - 3/2
printf '%s\n' 'Degree = 2; Real; Rational;' '-3/2' '5/2' '1' >keys.pol
accepts roots5 roots5.coef
accepts clusters clusters.coef
accepts complex complex.coef
accepts keys keys.pol
for name in wilk20 mig1_100; do
    if [ -n "$SHARED" ] && [ -f "$SHARED/peer-tests/mpsolve/$name.pol" ]; then
        accepts "$name" "$SHARED/peer-tests/mpsolve/$name.pol"
    else
        echo "skip $name: MPSolve's suite not found beside the checkout"
    fi
done

# the row of the exact root 2 (its centre is exact, so its true error is 0)
row=$(awk -F, 'NR > 1 && $1 ~ /^2\.0*e\+00$/ && $2 == "0" { print NR; exit }' roots5.csv)
if [ -z "$row" ]; then
    report "the exact root 2 is printed" " no row 2.0...e+00,0 in roots5.csv"
else
    plant roots5.csv moved09.csv "$row" move 0.9
    check roots5.coef moved09.csv
    P=""
    [ "$RC" -eq 0 ] || P+=" exit $RC, expected 0: $(tail -n 1 check.out);"
    report "accepts a centre moved by 0.9 radius from the exact root (the disc still holds it)" "$P"
    plant roots5.csv moved2.csv "$row" move 2
    rejects "a centre moved by 2 radii" roots5.coef moved2.csv "OUTSIDE: moved2.csv:$row:"
    plant roots5.csv moved11.csv "$row" move 1.1
    rejects "a centre moved by 1.1 radii" roots5.coef moved11.csv "OUTSIDE: moved11.csv:$row:"
    plant moved09.csv halved.csv "$row" halve
    rejects "a radius halved below the centre's true error (0.9 of the old radius)" roots5.coef halved.csv "OUTSIDE: halved.csv:$row:"
    plant roots5.csv deleted.csv "$row" delete
    rejects "a row deleted" roots5.coef deleted.csv "lies in no printed disc"
    plant roots5.csv dup.csv "$row" dup
    rejects "two ok rows printing one disc" roots5.coef dup.csv "2 ok rows print the same disc"
fi
plant clusters.csv cluster2.csv 2 cluster 1
rejects "a cluster_size changed (2 to 1 on the double roots and the zeros)" clusters.coef cluster2.csv "cluster_size 1"
plant clusters.csv cluster3.csv 2 cluster 3
rejects "a cluster_size changed (to 3)" clusters.coef cluster3.csv "cluster_size 3"

# bad input: one line naming the file and line, exit 2
printf 're,im,radius,status,cluster_size\n1.0,0,1e-3,ok,1\nx,0,1e-3,ok,1\n' >bad.csv
check roots5.coef bad.csv
P=""
[ "$RC" -eq 2 ] || P+=" exit $RC, expected 2;"
[ "$(wc -l <check.err)" -eq 1 ] && grep -q "bad.csv:3:" check.err || P+=" stderr is not one line naming bad.csv:3: '$(cat check.err)';"
[ -s check.out ] && P+=" a partial output;"
report "a bad roots CSV is refused naming its line" "$P"
printf '%s\n' 1 2 three >bad.coef
check bad.coef roots5.csv
P=""
[ "$RC" -eq 2 ] || P+=" exit $RC, expected 2;"
grep -q "bad.coef:3:" check.err || P+=" stderr does not name bad.coef:3: '$(cat check.err)';"
report "a bad coefficient file is refused naming its line" "$P"
finish
