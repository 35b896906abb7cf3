#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv sweep on one process (issue 19): the output does not depend on the number of threads; a sweep
# killed mid-way and resumed gives the same bytes as one that ran through (also after a torn record);
# each sample's rows are the certified roots of the model with that sample's parameters; a grid has
# its corners exactly; bad input exits 2 with one line and no output.
# Usage (ctest): bash tests/cli_sweep.sh PATH_TO_FIV SHARED_DIR
set -u
FIV=${1:-}
[ -x "$FIV" ] || { echo "cli_sweep: fiv program '$FIV' not executable; skipping" >&2; exit 77; }
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/sweep_lib.sh"
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_cli_sweep.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1

# 1. threads: the same bytes from 1 and 2 OpenMP threads (a small Sobol sweep of E1, two parameters)
A=(--function E1 --kn 2e6 --epsN0 10 --vary mu=0.3:0.7 --vary f.pin3=0.9:1.1 --samples 12)
OMP_NUM_THREADS=1 "$FIV" sweep "${A[@]}" >t1.csv 2>t1.err
rc1=$?
OMP_NUM_THREADS=2 "$FIV" sweep "${A[@]}" --threads 2 >t2.csv 2>t2.err
check "sweep exits 0 (got $rc1: $(cat t1.err))" [ $rc1 -eq 0 ]
check "one row per (sample, root): 12 x 65 + header" [ "$(wc -l <t1.csv)" -eq $((12 * 65 + 1)) ]
check "1 and 2 threads give the same bytes" cmp -s t1.csv t2.csv
check "--opt=value is the same as --opt value" \
    bash -c "OMP_NUM_THREADS=2 '$FIV' sweep --function=E1 --kn=2e6 --epsN0=10 --vary=mu=0.3:0.7 --vary f.pin3=0.9:1.1 --samples=12 2>/dev/null | cmp -s - t1.csv"

# 2. every row of sample 5 is a certified root of the model with sample 5's mu and zeta: its printed disc
#    meets a disc of fiv roots on that model (which certifies its own roots independently); awk reads the
#    decimals into doubles, so the distance is known to a few units of 1e-16 |z| only
B=(--function D --vary mu=0.3:0.7 --vary zeta=0:0.01 --samples 16)
"$FIV" sweep "${B[@]}" >d.csv 2>/dev/null
mu=$(awk -F, '$1 == 5 {print $2; exit}' d.csv)
zeta=$(awk -F, '$1 == 5 {print $3; exit}' d.csv)
"$FIV" roots --function D --mu "$mu" --zeta "$zeta" >r.csv 2>/dev/null
check "sample 5 has rows and fiv roots of its model has as many" \
    [ "$(awk -F, '$1 == 5' d.csv | wc -l)" -eq $(($(wc -l <r.csv) - 1)) -a "$(wc -l <r.csv)" -gt 1 ]
unmatched=$(awk -F, 'NR == FNR { if (FNR > 1) { re[FNR] = $1; im[FNR] = $2; rad[FNR] = $3; n = FNR } next }
    $1 == 5 { ok = 0; for (j = 2; j <= n; j++) { d = sqrt(($6 - re[j])^2 + ($7 - im[j])^2);
              if (d <= $8 + rad[j] + 1e-15 * (sqrt($6^2 + $7^2))) ok = 1 } if (!ok) bad++ }
    END { print bad + 0 }' r.csv d.csv)
check "each of sample 5's discs holds a root fiv roots certifies ($unmatched do not)" [ "$unmatched" -eq 0 ]

# 3. a grid of 3 x 3 has both ends of each range exactly, the last parameter fastest
"$FIV" sweep --function D --vary mu=0.25:0.75 --vary zeta=0:0.01 --design grid --samples 9 --out g >/dev/null 2>&1
check "grid: sample 0 at (0.25, 0), 2 at (0.25, 0.01), 8 at (0.75, 0.01)" \
    [ "$(awk -F, '$1 == 0 || $1 == 2 || $1 == 8 {printf "%s %s;", $2, $3}' g/samples.csv)" = "0.25 0;0.25 0.01;0.75 0.01;" ]
check "--out holds sweep.csv, samples.csv, families.csv and one checkpoint" \
    [ -s g/sweep.csv -a -s g/samples.csv -a -s g/families.csv -a -s g/checkpoints/rank-0.ckpt ]
check "families.csv: one row per root of the centre model" [ "$(wc -l <g/families.csv)" -eq 31 ]

# 4. killed mid-way, then --resume: the same bytes as a run that went through
C=(--function E1 --kn 2e6 --epsN0 10 --vary mu=0.4:0.6 --samples 24 --trials 2)
"$FIV" sweep "${C[@]}" --out full >/dev/null 2>&1
"$FIV" sweep "${C[@]}" --out part >/dev/null 2>&1 &
pid=$!
wait_records part/checkpoints/rank-0.ckpt 3 120
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
done_before=$(records part/checkpoints/rank-0.ckpt)
check "killed mid-way: some samples checkpointed ($done_before), not all" [ "$done_before" -ge 3 -a "$done_before" -lt 24 ]
check "killed mid-way: no sweep.csv" [ ! -e part/sweep.csv ]
tear part/checkpoints/rank-0.ckpt
"$FIV" sweep "${C[@]}" --out part >/dev/null 2>part.err
check "without --resume a folder of checkpoints is refused, exit 2, one line saying --resume (the dead run's folder removed quietly)" \
    [ $? -eq 2 -a "$(wc -l <part.err)" -eq 1 -a -n "$(grep -e --resume part.err)" -a -z "$(ls -A | grep '^\.part\.fiv-.\{6\}$')" ]
"$FIV" sweep "${C[@]}" --seed 7 --out part --resume >/dev/null 2>part.err
check "--resume with other options is refused, exit 2, naming the checkpoint" \
    [ $? -eq 2 -a "$(wc -l <part.err)" -eq 1 -a -n "$(grep -l 'rank-0.ckpt' part.err)" ]
# every contact parameter of the table is in the checkpoints' fingerprint, those not varied too
for other in "--kt 3e6 --epsN0 10" "--epsN0 11" "--epsN0 10 --zeta 0.006"; do
    # shellcheck disable=SC2086
    "$FIV" sweep --function E1 --kn 2e6 $other --vary mu=0.4:0.6 --samples 24 --trials 2 --out part --resume \
        >/dev/null 2>part.err
    check "--resume with $other is refused, exit 2, naming the checkpoint" \
        [ $? -eq 2 -a "$(wc -l <part.err)" -eq 1 -a -n "$(grep -l 'rank-0.ckpt' part.err)" ]
done
"$FIV" sweep "${C[@]}" --out part --resume >/dev/null 2>part.err
check "--resume exits 0 ($(cat part.err))" [ $? -eq 0 ]
check "resumed: sweep.csv the same bytes as the uninterrupted run" cmp -s full/sweep.csv part/sweep.csv
check "resumed: families.csv the same bytes" cmp -s full/families.csv part/families.csv
check "resumed: samples.csv the same bytes" cmp -s full/samples.csv part/samples.csv
check "resumed: no sample computed twice (24 records after the torn one was cut), kept under DIR" \
    [ "$(grep -c ' #' part/checkpoints/rank-0.ckpt)" -eq 24 ]

# 5. bad input: exit 2, one line on stderr, nothing on stdout, no --out folder
bad() { # bad DESCRIPTION ARGS...
    local what=$1
    shift
    "$FIV" sweep "$@" --out badout >bad.out 2>bad.err
    local rc=$?
    check "$what: exit 2 (got $rc), one line, no output ($(head -c 200 bad.err))" \
        [ $rc -eq 2 -a "$(wc -l <bad.err)" -eq 1 -a ! -s bad.out -a ! -e badout ]
}
bad "no --vary" --samples 4
bad "unknown design" --vary mu=0.3:0.7 --design latin
bad "a grid of 10 over two parameters" --vary mu=0.3:0.7 --vary zeta=0:0.01 --design grid --samples 10
bad "a parameter twice" --vary mu=0.3:0.7 --vary mu=0.4:0.6
bad "no such mode" --vary f.pin9=0.9:1.1
bad "--samples 0" --vary mu=0.3:0.7 --samples 0
bad "unknown option" --vary mu=0.3:0.7 --bogus
bad "--samples given twice" --vary mu=0.3:0.7 --samples 4 --samples=5
"$FIV" sweep --vary mu=0.3:0.7 --resume >bad.out 2>bad.err
check "--resume without --out: exit 2, one line" [ $? -eq 2 -a "$(wc -l <bad.err)" -eq 1 ]
"$FIV" sweep --help >help.out 2>&1
check "--help exits 0 and lists every option" \
    [ $? -eq 0 -a "$(grep -c -e --vary -e --samples -e --design -e --seed -e --trials -e --noise -e --digits -e --threads -e --out -e --resume help.out)" -ge 10 ]

echo "cli_sweep: $pass passed, $fail failed"
[ $fail -eq 0 ]
