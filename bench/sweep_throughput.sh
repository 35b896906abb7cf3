#!/usr/bin/env bash
# fiv sweep throughput (issue 19): samples per second on 1 and 2 MPI processes (one OpenMP thread each),
# and on 1 process with 2 threads for comparison, for the paper's E1 (Table 1, kn = 2e6, epsN0 = 10) and
# for the synthetic 100-mode model of the benchmark (fivbench --gen-modal 100, p_E1 of degree 401).
# Every run of a model must give the same bytes. Writes bench/RESULTS_sweep.md (a section for
# bench/RESULTS.md). Usage: bench/sweep_throughput.sh [E1_SAMPLES [SYNTH_SAMPLES]]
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
V=(--vary mu=0.4:0.6 --vary zeta=0.004:0.006 --design sobol)
out=bench/RESULTS_sweep.md
{
    echo "## fiv sweep throughput (issue 19)"
    echo
    echo "\`bench/sweep_throughput.sh $ne $ns\` on $(nproc) cores, $(date -u +%Y-%m-%d): \`fiv sweep ${V[*]}\`,"
    echo "Release build with \`-DFIV_MPI=ON\`; wall time of the whole run as fiv reports it (plan, samples,"
    echo "gather, files; no charts, rows to a file). The machine is shared: ratios between rows of one model"
    echo "are the comparison, not the absolute rates."
    echo
    echo "| model | samples | processes x threads | wall (s) | samples/s | same bytes as 1 x 1 |"
    echo "|---|---|---|---|---|---|"
} >"$out"
run() { # run NAME SAMPLES P T ARGS...
    local name=$1 n=$2 p=$3 t=$4
    shift 4
    OMP_NUM_THREADS=$t mpirun -n "$p" --oversubscribe $b/fiv sweep "$@" "${V[@]}" --samples "$n" >"$w/$name.$p.$t.csv" \
        2>"$w/err"
    local wall rate same=yes
    wall=$(sed -n 's/.* \([0-9.]*\) s wall.*/\1/p' "$w/err")
    rate=$(sed -n 's/.* \([0-9.e+]*\) samples\/s.*/\1/p' "$w/err")
    [ -f "$w/$name.1.1.csv" ] && ! cmp -s "$w/$name.1.1.csv" "$w/$name.$p.$t.csv" && same=NO
    echo "| $name | $n | $p x $t | $wall | $rate | $same |" >>"$out"
}
for cfg in "1 1" "2 1" "1 2"; do run "E1 (Table 1)" "$ne" $cfg --function E1 --kn 2e6 --epsN0 10; done
for cfg in "1 1" "2 1" "1 2"; do run "synthetic 100 modes" "$ns" $cfg --model "$w/synth100.csv" --function E1 --kn 2e6 --epsN0 10; done
cat "$out"
