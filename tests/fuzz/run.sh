#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets of tests/fuzz with clang (-fsanitize=fuzzer,address,undefined) and
# runs each for SECONDS, printing its executions and coverage.
#
#   tests/fuzz/run.sh SECONDS [TARGET...]     targets: table poly res num modes roots vary sweep plain (default: all)
#   FUZZ_JOBS=2 tests/fuzz/run.sh 600         run two targets at a time (default 1)
#   FUZZ_BUILD_ONLY=1 tests/fuzz/run.sh 0     only build
#   tests/fuzz/run.sh 0                       no fuzzing: the line coverage of the corpora only
#   FUZZ_NO_LINES=1 ...                       skip the line coverage report
#
# Each target is compiled directly from the reader sources of src/ and a generated C file holding
# Table 1 (cmake/embed.cmake, as the CMake build does), into tests/fuzz/build/ (ignored by git).
# New inputs go to tests/fuzz/build/corpus/TARGET; the seeds in tests/fuzz/corpus/TARGET are only
# read. A crash leaves its input in tests/fuzz/build/artifacts/TARGET/ and this script exits 1:
# fix the reader, then copy the input into tests/fuzz/regress/TARGET/ so that ctest's
# test_fuzz_regress replays it. Needs Debian's clang and libclang-rt-14-dev (installed when missing).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$here/build

if [ $# -lt 1 ] || ! [[ $1 =~ ^[0-9]+$ ]]; then
    echo "usage: $0 SECONDS [table|poly|res|num|modes|roots|vary|sweep|plain ...]" >&2
    exit 2
fi
seconds=$1
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(table poly res num modes roots vary sweep plain)
jobs=${FUZZ_JOBS:-1}

cc=${CC_FUZZ:-clang}
if ! command -v "$cc" >/dev/null || ! "$cc" -print-file-name=libclang_rt.fuzzer-x86_64.a | grep -q /; then
    echo "installing clang and libclang-rt-14-dev" >&2
    if [ "$(id -u)" = 0 ]; then apt-get install -y clang libclang-rt-14-dev >/dev/null
    else sudo apt-get install -y clang libclang-rt-14-dev >/dev/null; fi
fi

mkdir -p "$build"
cmake -DIN="$root/data/butlin_woodhouse_table1.csv" -DOUT="$build/table1_data.c" \
      -P "$root/cmake/embed.cmake"

# The readers and what they use (not src/*.c as a whole: the solver is not fuzzed here, and its
# instrumentation would only dilute the coverage figures).
lib=(model/model.c core/num.c core/error.c poly/polyio.c poly/qpoly.c certify/rootsfile.c model/params.c core/textfile.c
     plain/plain_poly.c)
cflags=(-std=c11 -D_POSIX_C_SOURCE=200809L -g -O1 -fno-omit-frame-pointer
        -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
        -Wall -Wextra -I"$root/include" -I"$root/src/core" -I"$root/src/plain" -I"$here")
libs=(-lmpc -lmpfr -lgmp -lm)
for t in "${targets[@]}"; do
    [ -d "$here/corpus/$t" ] || { echo "$0: unknown target '$t'" >&2; exit 2; }
    srcs=("$here/fuzz_target.c" "$here/checks.c" "$build/table1_data.c")
    for f in "${lib[@]}"; do srcs+=("$root/src/$f"); done
    echo "building $build/fuzz_$t"
    "$cc" "${cflags[@]}" -DFIV_FUZZ_TARGET="\"$t\"" "${srcs[@]}" "${libs[@]}" -o "$build/fuzz_$t"
done
[ -z "${FUZZ_BUILD_ONLY:-}" ] || exit 0

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run_one() {
    local t=$1 log=$build/fuzz_$t.log
    local dict=()
    [ -f "$here/$t.dict" ] && dict=(-dict="$here/$t.dict")
    mkdir -p "$build/corpus/$t" "$build/artifacts/$t"
    # fuzz_res writes each input to a file: in memory (/dev/shm) when TMPDIR is not set.
    local tmp=${TMPDIR:-}
    [ -n "$tmp" ] || { [ -d /dev/shm ] && [ -w /dev/shm ] && tmp=/dev/shm; } || tmp=/tmp
    set +e
    TMPDIR=$tmp "$build/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$build/artifacts/$t/" "${dict[@]}" \
        "$build/corpus/$t" "$here/corpus/$t" >"$log" 2>&1
    local rc=$?
    set -e
    # libFuzzer's last status line ("#N DONE cov: C ft: F corp: ... exec/s: E rss: ...") and
    # its final stats.
    local done_line execs eps
    done_line=$(grep -E '^#[0-9]+' "$log" | tail -1)
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    printf '%-6s %s s: execs %s, exec/s %s, cov %s, ft %s, corpus %s, exit %d (log %s)\n' "$t" "$seconds" \
        "${execs:-?}" "${eps:-?}" \
        "$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done_line")" \
        "$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done_line")" \
        "$(sed -n 's/.* corp: \([^ ]*\).*/\1/p' <<<"$done_line")" "$rc" "$log"
    if [ $rc -ne 0 ]; then
        grep -E 'ERROR|invariant broken|SUMMARY|Test unit written' "$log" | head -5 | sed 's/^/    /'
    fi
    return $rc
}

# Line coverage of the readers reached by a target's corpus (seeds, found inputs, regressions),
# from a build with clang's source-based coverage: "src/poly/polyio.c 93.1% of 512 lines" and so on.
line_coverage() {
    local t=$1 cov=$build/cov
    command -v llvm-profdata >/dev/null && command -v llvm-cov >/dev/null || return 0
    mkdir -p "$cov"
    local srcs=("$here/fuzz_target.c" "$here/checks.c" "$build/table1_data.c")
    for f in "${lib[@]}"; do srcs+=("$root/src/$f"); done
    "$cc" -std=c11 -D_POSIX_C_SOURCE=200809L -DFIV_FUZZ_TARGET="\"$t\"" -O0 -fsanitize=fuzzer -fprofile-instr-generate \
        -fcoverage-mapping -I"$root/include" -I"$root/src/core" -I"$root/src/plain" -I"$here" "${srcs[@]}" "${libs[@]}" -o "$cov/fuzz_$t"
    local dirs=("$build/corpus/$t" "$here/corpus/$t")
    [ -d "$here/regress/$t" ] && dirs+=("$here/regress/$t")
    LLVM_PROFILE_FILE="$cov/$t.profraw" TMPDIR=/tmp "$cov/fuzz_$t" -runs=0 "${dirs[@]}" \
        >"$cov/$t.log" 2>&1 || true
    llvm-profdata merge -o "$cov/$t.profdata" "$cov/$t.profraw"
    local read=(model/model.c core/num.c) # the sources each target reads through
    case $t in
    poly | res) read=(poly/polyio.c poly/qpoly.c) ;; num) read=(core/num.c) ;; modes) read=(model/model.c) ;;
    roots) read=(certify/rootsfile.c core/textfile.c) ;; vary | sweep) read=(model/params.c) ;;
    plain) read=(plain/plain_poly.c poly/qpoly.c) ;;
    esac
    llvm-cov report "$cov/fuzz_$t" -instr-profile="$cov/$t.profdata" \
        "${read[@]/#/$root/src/}" 2>/dev/null | cov_lines "$t"
}

# llvm-cov report's table as "LABEL line coverage FILE P% of N lines, Q% of M branches".
cov_lines() {
    awk -v t="$1" '$1 ~ /\.c$/ && $8 > 0 { sub(".*/", "", $1);
        printf "%-6s line coverage %-10s %7s of %4d lines, %7s of %3d branches\n", t, $1, $10, $8, $13, $11 }'
}

# All targets' profiles together, over the reader sources.
all_coverage() {
    local cov=$build/cov objs=() raws=()
    command -v llvm-profdata >/dev/null && command -v llvm-cov >/dev/null || return 0
    for t in "${targets[@]}"; do
        [ -f "$cov/$t.profraw" ] || continue
        raws+=("$cov/$t.profraw")
        if [ ${#objs[@]} -eq 0 ]; then objs=("$cov/fuzz_$t"); else objs+=(-object "$cov/fuzz_$t"); fi
    done
    [ ${#raws[@]} -gt 1 ] || return 0
    llvm-profdata merge -o "$cov/all.profdata" "${raws[@]}"
    llvm-cov report "${objs[@]}" -instr-profile="$cov/all.profdata" "${lib[@]/#/$root/src/}" \
        2>/dev/null | cov_lines all
}

status=0
pids=()
for t in "${targets[@]}"; do
    [ "$seconds" -gt 0 ] || break # 0: no fuzzing (libFuzzer would take 0 for no time limit)
    run_one "$t" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$jobs" ]; then
        wait "${pids[0]}" || status=1
        pids=("${pids[@]:1}")
    fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
if [ -z "${FUZZ_NO_LINES:-}" ]; then
    for t in "${targets[@]}"; do line_coverage "$t"; done
    all_coverage
fi
exit $status
