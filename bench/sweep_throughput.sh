#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv sweep throughput (issue 19): samples per second on 1 and 2 MPI processes (one OpenMP thread each)
# and on 1 process with 2 threads, for the paper's E1 (Table 1, kn = 2e6, epsN0 = 10) and the synthetic
# 100-mode model of the benchmark (fivbench --gen-modal 100, p_E1 of degree 401). Every configuration runs
# RUNS times (default 3, the configurations in turn): medians with their min-max, the 1-minute load average
# at each start, wall times as fiv reports them and CPU times (getrusage, per rank: FIV_SWEEP_TIMING=1).
# Every run of a model must give the same bytes. Writes the section "## Sweep throughput (issue 19)" at the end of
# bench/RESULTS.md (replacing the one there; bench/run.sh calls this after fivbench, which rewrites the
# file). Usage: bench/sweep_throughput.sh [E1_SAMPLES [SYNTH_SAMPLES [RUNS]]]
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh
fiv_install_deps
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
b=build-bench-mpi
cmake -S . -B $b -DCMAKE_BUILD_TYPE=Release -DFIV_MPI=ON -DFIV_BENCH=ON -DFIV_SANITIZE=OFF >/dev/null
cmake --build $b -j2 --target fiv fivbench >/dev/null
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
$b/bench/fivbench --gen-modal 100 >"$w/synth100.csv"
ne=${1:-400}
ns=${2:-24}
runs=${3:-3}
V=(--vary mu=0.4:0.6 --vary zeta=0.004:0.006 --design sobol)
# processes, threads, mpirun's binding: each rank on a core of its own (OpenMPI's default for 2 ranks),
# or left to the kernel; 2 threads only unbound (bound, one process gets one core for both)
configs=("1 1 core" "2 1 core" "2 1 none" "1 2 none")

med() { sort -g | awk '{v[NR] = $1} END {printf "%.3g", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
range() { sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3g-%.3g", lo, hi}'; }

# once NAME N P T BIND ARGS...: one run of a configuration, its numbers appended to $w/TAG.stats (TAG: the
# configuration's index), its timing lines kept in $w/TAG.timing, its bytes compared with the first run's
# of the same model
once() {
    local tag="$w/$1" name=$2 n=$3 p=$4 t=$5 bind=$6
    shift 6
    local load wall
    load=$(cut -d' ' -f1 /proc/loadavg)
    FIV_SWEEP_TIMING=1 OMP_NUM_THREADS=$t mpirun -n "$p" --bind-to "$bind" $b/fiv sweep "$@" "${V[@]}" \
        --samples "$n" >"$tag.csv" 2>"$tag.err"
    [ -f "$w/$name.ref" ] || cp "$tag.csv" "$w/$name.ref"
    cmp -s "$w/$name.ref" "$tag.csv" || echo NO >"$tag.differs"
    wall=$(sed -n 's/.* \([0-9.]*\) s wall.*/\1/p' "$tag.err") # as fiv reports it
    # each timing line ends "total WALL/CPU s": CPU summed and the busiest rank's; cores held, the CPU of
    # all ranks over the longest rank's own wall time (MPI's start-up included)
    sed -n 's|.*; total \([0-9.]*\)/\([0-9.]*\) s.*|\1 \2|p' "$tag.err" |
        awk -v wall="$wall" -v n="$n" -v load="$load" '{s += $2; if ($2 > m) m = $2; if ($1 > tw) tw = $1}
            END {print wall, n / wall, s, m, n / m, s / tw, load}' >>"$tag.stats"
    grep timing "$tag.err" | sed 's/^fiv sweep timing: //' >"$tag.timing"
}
# The control: CPU seconds of one busy loop alone for 3 s, and of two side by side; the second shows
# how much of a second core the machine gives this session at the time (bash's time: user + sys).
spin() { local TIMEFORMAT='%U %S'; { time { timeout 3 sh -c 'while :; do :; done' || :; }; } 2>&1 | awk '{print $1 + $2}'; }
control() {
    local one two a b
    one=$(spin)
    spin >"$w/spin2" &
    a=$(spin)
    wait
    b=$(cat "$w/spin2")
    two=$(awk -v a="$a" -v b="$b" 'BEGIN {print (a + b) / 3}')
    echo "$(awk -v x="$one" 'BEGIN {print x / 3}') $two" >>"$w/control"
}
# The configurations of both models, each run RUNS times in turn (run 1 of every configuration, then run
# 2, ...), so that the load of the shared machine, which drifts, weighs on them alike.
jobs=()
for cfg in "${configs[@]}"; do jobs+=("E1 (Table 1)|$ne|$cfg|--function E1 --kn 2e6 --epsN0 10"); done
for cfg in "${configs[@]}"; do jobs+=("synthetic 100 modes|$ns|$cfg|--model $w/synth100.csv --function E1 --kn 2e6 --epsN0 10"); done
for ((r = 0; r < runs; r++)); do
    control
    for j in "${!jobs[@]}"; do
        IFS='|' read -r name n cfg args <<<"${jobs[$j]}"
        # shellcheck disable=SC2086 # cfg and args are word lists
        once "$j" "$name" "$n" $cfg $args
    done
done
for j in "${!jobs[@]}"; do
    IFS='|' read -r name n cfg args <<<"${jobs[$j]}"
    read -r p t bind <<<"$cfg"
    tag="$w/$j"
    same=yes
    [ -f "$tag.differs" ] && same=NO
    cols=()
    for c in 1 2 3 4 5 6 7; do cols+=("$(cut -d' ' -f$c "$tag.stats" | med) ($(cut -d' ' -f$c "$tag.stats" | range))"); done
    echo "| $name | $n | $p x $t | $bind | ${cols[0]} | ${cols[1]} | ${cols[2]} | ${cols[3]} | ${cols[4]} | ${cols[5]} | ${cols[6]} | $same |" >>"$w/table"
    echo "$name|$p|$t|$bind|$(cut -d' ' -f2 "$tag.stats" | med)|$(cut -d' ' -f5 "$tag.stats" | med)|$(cut -d' ' -f6 "$tag.stats" | med)" >>"$w/rates"
    echo "$name, $p x $t, bound to $bind (last run):" >>"$w/timings"
    sed 's/^/    /' "$tag.timing" >>"$w/timings"
done
held=$(cut -d'|' -f7 "$w/rates" | range)
ctl1="$(cut -d' ' -f1 "$w/control" | med) ($(cut -d' ' -f1 "$w/control" | range))"
ctl2="$(cut -d' ' -f2 "$w/control" | med) ($(cut -d' ' -f2 "$w/control" | range))"

# the ratios of the medians against 1 x 1 of the same model
ratios=$(awk -F'|' '$2 == 1 && $3 == 1 {w[$1] = $5; c[$1] = $6; h[$1] = $7; next}
    {printf "- %s, %s x %s (bound to: %s): %.2f times the 1 x 1 rate by wall, %.2f by the busiest rank'"'"'s CPU; cores held %s against %s\n",
            $1, $2, $3, $4, $5 / w[$1], $6 / c[$1], $7, h[$1]}' "$w/rates")
autogroup=$(cat /proc/sys/kernel/sched_autogroup_enabled 2>/dev/null || echo "?")

sec="$w/section"
{
    echo "## Sweep throughput (issue 19)"
    echo
    echo "\`bench/sweep_throughput.sh $ne $ns $runs\` on $(nproc) cores, $(date -u +%Y-%m-%d): \`fiv sweep ${V[*]}\`,"
    echo "Release build with \`-DFIV_MPI=ON\`, every configuration under \`mpirun -n P --bind-to B\` with"
    echo "OMP_NUM_THREADS=T, $runs runs each: medians, min-max in brackets. *wall*: the sweep as fiv reports it (plan,"
    echo "samples, gather, files; not MPI's start-up); *CPU*: getrusage of every rank, summed, and of the busiest"
    echo "rank; *per busiest CPU s*: samples divided by the busiest rank's CPU seconds; *cores held*: the CPU of"
    echo "all ranks over the longest rank's wall time, MPI's start-up included; *load*: the 1-minute load"
    echo "average when the run started."
    echo
    echo "| model | samples | processes x threads | bound to | wall (s) | samples/s | CPU, all ranks (s) | CPU, busiest rank (s) | samples per busiest CPU s | cores held | load | same bytes |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
    cat "$w/table"
    echo
    echo "Ratios of the medians:"
    echo
    echo "$ratios"
    echo
    echo "How to read it. The machine is shared (the load column) and its kernel divides the CPU between"
    echo "sessions before it divides it between a session's processes (autogroup scheduling,"
    echo "/proc/sys/kernel/sched_autogroup_enabled = $autogroup): when other sessions keep both cores busy, a run"
    echo "gets the share of the 2 cores that they leave it (*cores held*: $held in the medians above),"
    echo "whether it runs 1 process or 2, and its wall time cannot show a speed-up that share does not allow:"
    echo "wall ratios here measure the share as much as fiv. The control, before each round of runs: one busy"
    echo "loop got $ctl1 cores for 3 s, two side by side $ctl2 cores together."
    echo
    echo "What 2 ranks change is the work each does: the samples are dealt in blocks and the plan's"
    echo "dz/dtheta (three modal forms at 256 bits per centre root and parameter) in blocks of roots, so the"
    echo "busiest rank's CPU falls, and the ratio by the busiest rank's CPU estimates the speed-up with a core"
    echo "per rank (an estimate: this machine had no idle core to measure it on). What is not divided keeps"
    echo "it under 2: MPI's start-up on every rank (*start*), the centre solve every rank repeats (*plan*, one"
    echo "sample's work), and rank 0 reading the other ranks' records and writing every row (*gather*,"
    echo "*write*), a larger part of E1's samples (milliseconds each) than of the synthetic model's. CPU"
    echo "seconds are not exact either at this load: two ranks' blocks of equal work have taken from 0.8 to"
    echo "1.4 CPU s (caches shared with the other sessions' processes), so a ratio near 2 is within that"
    echo "noise. The blocks are fixed, so a rank that gets less of its core waits for the other at the end"
    echo "(*wait*, asleep). Bound to a core each (OpenMPI's default for 2 ranks), a rank cannot move off a"
    echo "core that other work holds; unbound (\`--bind-to none\`) the kernel moves it. One process with 2"
    echo "threads is run unbound: bound (OpenMPI's default for 1 rank too), both threads share one core."
    echo
    echo "Until the change of issue 19's follow-up, every rank repeated the whole plan and a rank waiting for"
    echo "the others spun in MPI's busy wait: 2 ranks gave 92 samples/s against 162 for 1 on E1, and 1.6"
    echo "against 4.1 on the synthetic model (load ~12); per-phase times then showed each rank spending 2.3-3.8"
    echo "CPU s on the synthetic model's plan (more than its 12 samples) and the rank done first spinning"
    echo "8.4 s (1.9 CPU s) waiting."
    echo
    echo "Where each rank's time goes (FIV_SWEEP_TIMING=1; per phase wall/CPU seconds, the last run of each):"
    echo
    echo '```'
    cat "$w/timings"
    echo '```'
} >"$sec"
# the section replaces any earlier one and goes at the end of bench/RESULTS.md
res=bench/RESULTS.md
[ -f $res ] || : >$res
awk '/^## Sweep throughput \(issue 19\)$/ {skip = 1; next} /^## / {skip = 0} !skip' $res >"$w/rest"
sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' "$w/rest" >"$w/rest.trim" # no blank lines at the end
{
    cat "$w/rest.trim"
    [ -s "$w/rest.trim" ] && echo
    cat "$sec"
} >$res
cat "$sec"
