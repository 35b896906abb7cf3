#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv roots' count_by column: how each row's cluster_size was established, and that it agrees with
# the row's status: isolated for ok rows (one disc, one root), component / component_after_restart
# for cluster rows (the union of connected discs holds cluster_size roots), none for uncertified rows.
# Usage: cli_count_by.sh FIV SHARED_DIR
set -u
FIV=$1
source "$(dirname "$0")/util/cli_lib.sh"
in_tempdir count_by
# status, cluster_size and count_by of every row of $OUT, one row per line
rows() { paste -d, <(col status) <(col cluster_size) <(col count_by); }
disagree() { rows | awk -F, '!(($1 == "ok" && $3 == "isolated" && $2 == 1) ||
    ($1 == "cluster" && ($3 == "component" || $3 == "component_after_restart") && $2 > 1) ||
    ($1 == "uncertified" && $3 == "none"))' | wc -l; }
# x^5 (x - 1) (x + 2) = x^7 + x^6 - 2 x^5, ascending: a 5-fold root at 0 beside two simple ones
printf '0\n0\n0\n0\n0\n-2\n1\n1\n' > z5.txt
run_fiv roots --poly z5.txt --digits 20
p=""
head -1 "$OUT" | tr ',' '\n' | grep -qx count_by || p+=" no count_by column;"
[ "$(disagree)" -eq 0 ] || p+=" $(disagree) rows where count_by disagrees with status and cluster_size;"
[ "$(col count_by | grep -c '^component')" -eq 5 ] || p+=" not five rows counted by their component;"
[ "$(col count_by | grep -cx isolated)" -eq 2 ] || p+=" not two isolated rows;"
report "x^5 (x-1)(x+2): count_by agrees with status and cluster_size" "$p"
# (x + 1)^5 (x^2 + 1): a 5-fold root that a cluster restart places (it is no exact zero), at 16 digits
printf '1\n5\n11\n15\n15\n11\n5\n1\n' > m5.txt
run_fiv roots --poly m5.txt --digits 16
p=""
[ "$(col count_by | grep -cx component_after_restart)" -eq 5 ] || p+=" the 5-fold root's rows do not say a restart placed them;"
report "(x+1)^5 (x^2+1): the five rows of the 5-fold root counted after a restart" "$p"
# --prec double cannot certify the paper's E1 to 16 digits: the uncertified rows, and only they, say none
run_fiv roots --function E1 --kn 2e6 --epsN0 10 --prec double
p=""
[ "$(disagree)" -eq 0 ] || p+=" $(disagree) rows where count_by disagrees with status;"
[ "$(col count_by | grep -cx none)" -gt 0 ] || p+=" no uncertified row;"
report "E1 --prec double: none exactly on the uncertified rows" "$p"
# A doublet split into two rank-one pin modes of one frequency and damping: p_E1 holds their pole factor
# twice, an exact double root the modal form knows in closed form from each mode. Its two rows print one
# disc; each must count the two roots in it (cluster, 2), and no two ok rows may print the same disc
# (before: both rows said ok, isolated, cluster_size 1).
printf 'subsystem,mode,freq_hz,a11,a12,a22,zeta\npin,1,400,4,2,1,0.01\npin,2,400,1,-3,9,0.01\ndisc,1,900,1.5,0,0.3,0.01\npin,3,1500,9,-3,1,0.01\ndisc,2,2600,2,0,0.2,0.01\n' > doublet.csv
run_fiv roots --model doublet.csv --function E1 --kn 2e6 --epsN0 10 --digits 16
p=""
[ "$(disagree)" -eq 0 ] || p+=" $(disagree) rows where count_by disagrees with status and cluster_size;"
shared=$(paste -d, <(col re) <(col im) <(col radius) <(col status) | awk -F, '$4 == "ok" { n[$1 "," $2 "," $3]++ } END { for (k in n) if (n[k] > 1) c++; print c + 0 }')
[ "$shared" -eq 0 ] || p+=" $shared discs printed by more than one ok row;"
pole=$(paste -d, <(col freq_hz) <(col status) <(col cluster_size) | awk -F, '$1 > 399 && $1 < 401 && $2 == "cluster" && $3 == 2' | wc -l)
[ "$pole" -ge 2 ] || p+=" the double root at 400 Hz is not one cluster of 2 ($pole rows);"
report "a doublet's exact double root: its rows count the two roots of their one disc" "$p"
finish
