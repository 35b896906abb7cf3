#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv study --out S is complete or absent (issue 13): SIGINT mid-study leaves the previous complete S,
# no temporary folder, no lock, no gnuplot, status 130; SIGKILL leaves S as it was (its private folder
# may stay, and the next run removes it); two concurrent studies into C each end complete or one is
# refused, and C then equals a clean run's files byte for byte; GMP out of memory mid-study (in the
# sanitized build) leaves S as it was. The study runs twice in full, with coarse clouds (--samples 3:
# about 20 s each with ASan).
# Usage: cli_study_output.sh FIV SHARED_DIR
set -u
source "$(dirname "$0")/util/output_lib.sh"
output_setup cli_study_output "$@"
# the folder's files but report.md (it holds timings)
study_files() { snapshot "$1" ! -name report.md; }
# processes working in a temporary folder of $1 (gnuplot runs there), by their working directory
workers_in() { for p in /proc/[0-9]*; do readlink "$p/cwd" 2>/dev/null; done | grep -c "/\.$1\.fiv-"; }
# waits until a temporary folder of $1 holds at least $2 files (the study is well under way)
wait_files() {
    for _ in $(seq 600); do
        local n
        n=$(find . -maxdepth 2 -path "./.$1.fiv-*/*" -type f 2>/dev/null | wc -l)
        [ "$n" -ge "$2" ] && return 0
        sleep 0.1
    done
    return 1
}

# Two concurrent runs into C, the second started once the first holds the lock, and a clean run into S.
# (The clean run goes alongside, into its own folder, to halve the wall time.)
"$FIV" study --samples 3 --out C > /dev/null 2> errA &
a=$!
wait_files C 1
"$FIV" study --samples 3 --out S > /dev/null 2> err &
s=$!
"$FIV" study --samples 3 --out C > /dev/null 2> errB
rb=$?
wait $a
ra=$?
wait $s
rs=$?
cp errB err
check_that "concurrent studies: each ends complete (0) or is refused (2) with one line (got $ra, $rb)" \
    '[ $ra -eq 0 ] && { [ $rb -eq 0 ] || { [ $rb -eq 2 ] && [ $(wc -l < errB) -eq 1 ] && grep -q "another fiv run" errB; }; }'
check_that "a clean study: exit 0 (got $rs), report and CSVs there" '[ $rs -eq 0 ] && [ -s S/report.md ] && ls S/*.csv > /dev/null'
check_that "C equals the clean run file by file (every CSV, chart script and chart; report.md has timings)" \
    '[ "$(study_files C)" = "$(study_files S)" ] && [ -s C/report.md ]'
check_that "nothing left beside C or S" '[ -z "$(leftovers C)$(leftovers S)" ]'
study_files S > before
cp S/report.md report.before

# SIGINT mid-study
"$FIV" study --samples 3 --out S > out 2> err &
pid=$!
wait_files S 30
kill -INT $pid
wait $pid
rc=$?
check_that "SIGINT mid-study: exit 130 (got $rc)" '[ $rc -eq 130 ]'
check_that "SIGINT mid-study: the last line says no output was written" 'tail -n 1 err | grep -q "interrupted; no output was written (S unchanged)"'
check_that "SIGINT mid-study: S is the previous complete S" 'study_files S | cmp -s - before && cmp -s S/report.md report.before'
check_that "SIGINT mid-study: no temporary folder, no lock" '[ -z "$(leftovers S)" ]'
check_that "SIGINT mid-study: no gnuplot left working" '[ "$(workers_in S)" -eq 0 ]'

# SIGKILL mid-study: cannot be caught; S is untouched, the private folder stays until the next run
"$FIV" study --samples 3 --out S > out 2> err &
pid=$!
wait_files S 30
kill -KILL $pid
wait $pid 2> /dev/null
check_that "SIGKILL mid-study: S is the previous complete S" 'study_files S | cmp -s - before && cmp -s S/report.md report.before'
for _ in $(seq 100); do [ "$(workers_in S)" -eq 0 ] && break; sleep 0.1; done # an orphan chart ends
check_that "SIGKILL mid-study: an orphaned gnuplot writes only in the private folder, and ends" '[ "$(workers_in S)" -eq 0 ]'
check_that "SIGKILL mid-study: its private folder is there (or the test is void)" 'ls -A | grep -q "^\.S\.fiv-.\{6\}$"'
"$FIV" locus --modes pin2,pin3 --function E1 --kn 2e6 --sweep mu=0.4:0.6:3 --out S > /dev/null 2> err
rc=$?
check_that "the next run into S removes the dead run's folder (exit $rc)" \
    '[ $rc -eq 0 ] && grep -q "removed 1 temporary folder" err && [ -z "$(leftovers S)" ] && [ -s S/locus.csv ]'

# GMP out of memory mid-study (AddressSanitizer's soft RSS limit; the sanitized build only)
if ASAN_OPTIONS=help=1 "$FIV" --help 2>&1 | grep -q AddressSanitizer; then
    study_files S > before
    ASAN_OPTIONS=allocator_may_return_null=1:soft_rss_limit_mb=120 "$FIV" study --out S > /dev/null 2> err
    rc=$?
    check_that "out of memory mid-study: exit 2 (got $rc)" '[ $rc -eq 2 ]'
    # (GMP's allocator says out of memory; when OpenMP's runtime is the one refused it ends the run itself,
    # after its own "Out of memory" line, and fiv's last line says a library ended it)
    check_that "out of memory mid-study: the last line says so, and that nothing was written" \
        'tail -n 1 err | grep -Eq "out of memory.*no output was written \(S unchanged\)|S/.*Cannot allocate memory" ||
         { tail -n 1 err | grep -q "a library ended the run; no output was written (S unchanged)" && grep -q "Out of memory" err; }'
    check_that "out of memory mid-study: S as it was, no temporary folder, no lock" \
        'study_files S | cmp -s - before && [ -z "$(leftovers S)" ]'
else
    echo "skip out of memory: not the AddressSanitizer build"
fi
output_done
