#!/usr/bin/env bash
# fiv roots' count_by column: how each row's cluster_size was established, and that it agrees with
# the row's status: isolated for ok rows (one disc, one root), component / component_after_restart
# for cluster rows (the union of connected discs holds cluster_size roots), none for uncertified rows.
# Usage: cli_count_by.sh FIV SHARED_DIR
set -u
fiv=$1
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
# x^5 (x - 1) (x + 2) = x^7 + x^6 - 2 x^5, ascending: a 5-fold root at 0 beside two simple ones
printf '0\n0\n0\n0\n0\n-2\n1\n1\n' > "$work/z5.txt"
"$fiv" roots --poly "$work/z5.txt" --digits 20 > "$work/o1" 2> "$work/e1"
s=$(col "$work/o1" status) k=$(col "$work/o1" cluster_size) c=$(col "$work/o1" count_by)
check "the header has count_by" '[ -n "$c" ]'
bad=$(awk -F, -v s="$s" -v k="$k" -v c="$c" 'NR > 1 && !(($s == "ok" && $c == "isolated" && $k == 1) ||
    ($s == "cluster" && ($c == "component" || $c == "component_after_restart") && $k > 1) ||
    ($s == "uncertified" && $c == "none"))' "$work/o1" | wc -l)
check "x^5 (x-1)(x+2): count_by agrees with status and cluster_size on every row ($bad rows do not)" '[ $bad -eq 0 ]'
check "x^5 (x-1)(x+2): five rows counted by their component, two isolated" \
    '[ $(awk -F, -v c="$c" "NR > 1 && \$c ~ /^component/" "$work/o1" | wc -l) -eq 5 ] &&
     [ $(awk -F, -v c="$c" "NR > 1 && \$c == \"isolated\"" "$work/o1" | wc -l) -eq 2 ]'
# (x + 1)^5 (x^2 + 1): a 5-fold root that a cluster restart places (it is no exact zero), at 16 digits
printf '1\n5\n11\n15\n15\n11\n5\n1\n' > "$work/m5.txt"
"$fiv" roots --poly "$work/m5.txt" --digits 16 > "$work/o2" 2> "$work/e2"
c=$(col "$work/o2" count_by)
check "(x+1)^5 (x^2+1): the five rows of the 5-fold root say a restart placed them" \
    '[ $(awk -F, -v c="$c" "NR > 1 && \$c == \"component_after_restart\"" "$work/o2" | wc -l) -eq 5 ]'
# --prec double cannot certify a multiple root's neighbours to 16 digits: those rows say none
"$fiv" roots --poly "$work/m5.txt" --digits 16 --prec double > "$work/o3" 2> "$work/e3"
s=$(col "$work/o3" status) c=$(col "$work/o3" count_by)
bad=$(awk -F, -v s="$s" -v c="$c" 'NR > 1 && ($s == "uncertified") != ($c == "none")' "$work/o3" | wc -l)
check "--prec double: none exactly on the uncertified rows ($bad rows differ)" '[ $bad -eq 0 ]'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
