#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A run stopped before it completes (SIGINT, SIGTERM, SIGHUP; GMP out of memory) ends with one true line
# on stderr, status 128 + signal (2 out of memory), its child process (gnuplot) killed and reaped, its
# temporary folder and lock removed, and the previous --out folder as it was.
# Usage: cli_interrupt.sh FIV SHARED_DIR
set -u
source "$(dirname "$0")/util/output_lib.sh"
output_setup cli_interrupt "$@"

# SIGINT while perturb computes (its OpenMP workers may take the signal: it is passed to the main thread)
"$FIV" perturb --function E1 --kn 2e6 --epsN0 10 --trials 100000 --out o > out 2> err &
pid=$!
sleep 2
kill -INT $pid
wait $pid
rc=$?
check_that "perturb: exit status 130 after SIGINT (got $rc)" '[ $rc -eq 130 ]'
check_that "perturb: one line on stderr, saying nothing was written" \
    '[ $(wc -l < err) -eq 1 ] && grep -q "interrupted; no output was written" err'
check_that "perturb: nothing on stdout" '[ ! -s out ]'
check_that "perturb: no o, no temporary folder, no lock" '[ ! -e o ] && [ -z "$(leftovers o)" ]'

# A signal while gnuplot runs: a stand-in gnuplot that records its pid and waits; fiv must kill and
# reap it and end at once (system() would have fiv wait it out, SIGINT ignored meanwhile).
mkdir bin
printf '#!/bin/sh\necho $$ > "%s/gnuplot.pid"\nexec sleep 60\n' "$T" > bin/gnuplot
chmod +x bin/gnuplot
LOCUS=(locus --modes pin2,pin3 --function E1 --kn 2e6 --sweep mu=0.4:0.6:3)
"$FIV" "${LOCUS[@]}" --out D > /dev/null 2> err # the previous D, complete
snapshot D > before
for sig in INT TERM HUP; do
    rm -f gnuplot.pid
    PATH="$T/bin:$PATH" "$FIV" "${LOCUS[@]}" --out D > out 2> err &
    pid=$!
    for _ in $(seq 100); do [ -s gnuplot.pid ] && break; sleep 0.1; done
    gp=$(cat gnuplot.pid 2>/dev/null)
    t0=$SECONDS
    kill -$sig $pid
    wait $pid
    rc=$?
    want=$((128 + $(kill -l $sig)))
    check_that "gnuplot stand-in started (pid '$gp')" '[ -n "$gp" ]'
    check_that "SIG$sig during gnuplot: exit $want (got $rc) within 5 s" '[ $rc -eq $want ] && [ $((SECONDS - t0)) -le 5 ]'
    check_that "SIG$sig during gnuplot: the child is gone" '[ -n "$gp" ] && ! kill -0 "$gp" 2>/dev/null'
    check_that "SIG$sig during gnuplot: one line, D unchanged" \
        '[ $(wc -l < err) -eq 1 ] && grep -q "no output was written (D unchanged)" err'
    check_that "SIG$sig during gnuplot: D as it was, no temporary folder, no lock" \
        'snapshot D | cmp -s - before && [ -z "$(leftovers D)" ]'
    [ -n "$gp" ] && kill "$gp" 2>/dev/null
done

# SIGINT while standard output is being written (a reader that does not read): the line says so
mkfifo pipe
sleep 30 < pipe &
reader=$!
"$FIV" poly --function E1 --kn 2e6 --prec 20000 > pipe 2> err &
pid=$!
sleep 3 # the pipe fills and fiv blocks in its write
kill -INT $pid
wait $pid
rc=$?
kill $reader 2>/dev/null
check_that "SIGINT while writing stdout: exit 130 (got $rc)" '[ $rc -eq 130 ]'
check_that "SIGINT while writing stdout: the line says standard output is incomplete" \
    '[ $(wc -l < err) -eq 1 ] && grep -q "interrupted; standard output is incomplete" err'

# GMP's allocations failing (AddressSanitizer's soft RSS limit, in the sanitized build only): one line of
# fiv's (AddressSanitizer adds its own), exit 2, nothing on stdout
if ASAN_OPTIONS=help=1 "$FIV" --help 2>&1 | grep -q AddressSanitizer; then
    ASAN_OPTIONS=allocator_may_return_null=1:soft_rss_limit_mb=60 \
        "$FIV" poly --prec 1048576 --function E1 > out 2> err
    rc=$?
    check_that "out of memory in GMP: exit 2 (got $rc)" '[ $rc -eq 2 ]'
    check_that "out of memory in GMP: one line of fiv's, true" \
        '[ $(grep -vc "^==" err) -eq 1 ] && grep -q "^fiv: out of memory; no output was written" err'
    check_that "out of memory in GMP: nothing on stdout" '[ ! -s out ]'
else
    echo "skip out of memory: not the AddressSanitizer build"
fi
output_done
