#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv sweep on MPI (issue 19), run by ./test.sh on a build with -DFIV_MPI=ON (no sanitizers: OpenMPI and
# ASan do not mix): `mpirun -n 2` gives the same bytes as one process, and a run with one rank killed
# mid-way, then --resume, gives them too; each rank's OpenMP threads are its share of the cores.
# Usage: bash tests/mpi_sweep.sh PATH_TO_MPI_FIV
set -u
FIV=$1
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
source "$(dirname "$0")/util/sweep_lib.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
MPI=(mpirun -n 2 --oversubscribe)
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_mpi_sweep.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1

check "fiv --version of the MPI build says MPI yes" grep -q '^optional parts: .*MPI yes' <("$FIV" --version)
A=(--function E1 --kn 2e6 --epsN0 10 --vary mu=0.3:0.7 --vary f.pin3=0.9:1.1 --samples 30 --trials 2)
OMP_NUM_THREADS=1 "$FIV" sweep "${A[@]}" --out one >/dev/null 2>one.err
check "one process: exit 0 ($(cat one.err))" [ $? -eq 0 ]
OMP_NUM_THREADS=1 "${MPI[@]}" "$FIV" sweep "${A[@]}" --out two >/dev/null 2>two.err
check "mpirun -n 2: exit 0 ($(tail -3 two.err))" [ $? -eq 0 ]
check "mpirun -n 2: one checkpoint file per rank" [ -s two/checkpoints/rank-0.ckpt -a -s two/checkpoints/rank-1.ckpt ]
for f in sweep.csv samples.csv families.csv; do
    check "mpirun -n 2: $f the same bytes as one process" cmp -s one/$f two/$f
done
OMP_NUM_THREADS=2 "${MPI[@]}" "$FIV" sweep "${A[@]}" >stdout2.csv 2>/dev/null
check "mpirun -n 2 with 2 threads each, rows on stdout: the same bytes" cmp -s one/sweep.csv stdout2.csv

# threads per rank: without OMP_NUM_THREADS or --threads, each of 2 unbound ranks takes its share of the
# cores (1 on a 2-core machine; OpenMP's own default would give each rank all of them); --threads wins.
# The per-rank timing (FIV_SWEEP_TIMING=1) says the threads and times every phase; it is off by default.
B=(--function E1 --kn 2e6 --epsN0 10 --vary mu=0.3:0.7 --samples 4)
share=$(($(nproc) / 2))
[ $share -ge 1 ] || share=1
env -u OMP_NUM_THREADS FIV_SWEEP_TIMING=1 "${MPI[@]}" --bind-to none "$FIV" sweep "${B[@]}" >/dev/null 2>thr.err
check "2 unbound ranks, no OMP_NUM_THREADS: $share thread(s) each ($(grep timing thr.err))" \
    [ "$(grep -c "rank [01] of 2 ($share thread.*plan [0-9.]*/[0-9.]* dz .* samples .* gather .* write" thr.err)" -eq 2 ]
env -u OMP_NUM_THREADS FIV_SWEEP_TIMING=1 "${MPI[@]}" --bind-to none "$FIV" sweep "${B[@]}" --threads 2 >/dev/null 2>thr.err
check "2 ranks with --threads 2: 2 threads each" [ "$(grep -c "rank [01] of 2 (2 threads)" thr.err)" -eq 2 ]
check "no timing lines unless FIV_SWEEP_TIMING is set" [ -z "$(grep timing two.err)" ]

# rank 1 killed once it has checkpointed a few samples: mpirun stops the job, nothing final is written
OMP_NUM_THREADS=1 "${MPI[@]}" "$FIV" sweep "${A[@]}" --out part >/dev/null 2>part.err &
job=$!
if wait_records part/checkpoints/rank-1.ckpt 3 120; then
    kill -KILL "$(ckpt_pid part/checkpoints/rank-1.ckpt)"
fi
wait $job
rc=$?
n0=$(records part/checkpoints/rank-0.ckpt)
n1=$(records part/checkpoints/rank-1.ckpt)
check "killed rank: the job fails (exit $rc)" [ $rc -ne 0 ]
check "killed rank: rank 1 had checkpointed some of its 15 samples ($n1), not all" [ "$n1" -ge 3 -a "$n1" -lt 15 ]
check "killed rank: no sweep.csv" [ ! -e part/sweep.csv ]
tear part/checkpoints/rank-1.ckpt
OMP_NUM_THREADS=1 "${MPI[@]}" "$FIV" sweep "${A[@]}" --out part --resume >/dev/null 2>resume.err
check "--resume on 2 ranks: exit 0 ($(tail -3 resume.err))" [ $? -eq 0 ]
for f in sweep.csv samples.csv families.csv; do
    check "killed and resumed: $f the same bytes as one process" cmp -s one/$f part/$f
done
check "resumed: the samples done before the kill were not done again ($n0 + $n1 kept)" \
    [ $(($(records part/checkpoints/rank-0.ckpt) + $(records part/checkpoints/rank-1.ckpt))) -eq 30 ]

echo "mpi_sweep: $pass passed, $fail failed"
[ $fail -eq 0 ]
