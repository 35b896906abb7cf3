#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The bench's process runner (bench/tools/runproc.c), which bench/cli_runs.sh and bench/goals.sh time every
# whole process with: its one line (wall, CPU, peak kB, status, exit code) and its exit status for a
# command that succeeds, one that fails (exit status, signal), one that passes its limit (reported as a
# timeout within about a second, and nothing it started left running), a command that leaves a child
# behind, and runproc's own errors. A property of the runner, not a timed test of fiv: the only times
# checked are a sleep's lower bound and the limit's.
#
# Usage (ctest): bash tests/runproc.sh PATH_TO_RUNPROC   (exit 77: skipped)
set -u
RUNPROC=${1:-}
if [ -z "$RUNPROC" ] || [ ! -x "$RUNPROC" ]; then
    echo "runproc: runner '${RUNPROC}' not given or not executable; skipping" >&2
    exit 77
fi
case $RUNPROC in /*) ;; *) RUNPROC=$PWD/$RUNPROC ;; esac
source "$(dirname "$0")/util/cli_lib.sh"
in_tempdir runproc

# run ARGS...: runproc ARGS, its line in LINE, its exit status in RC, its stderr in runproc.err
run() {
    LINE=$("$RUNPROC" "$@" 2>runproc.err)
    RC=$?
}
# fields: the line's shape, then its fields as WALL CPU PEAK STATUS CODE; the problems in P
fields() {
    if ! [[ $LINE =~ ^[0-9]+\.[0-9]{6}\ [0-9]+\.[0-9]{6}\ [0-9]+\ (ok|failed|timeout)\ (exit|signal)=[0-9]+$ ]]; then
        P+=" line '$LINE' is not 'WALL CPU PEAK_KB STATUS exit|signal=N';"
    fi
    read -r WALL CPU PEAK STATUS CODE <<<"$LINE"
}
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 >= b + 0) }'; }
# gone PID...: each process has ended within a second (a zombie has ended: an orphan is its new parent's
# to reap, and a container's first process may never do it)
gone() {
    local pid i state
    for pid in "$@"; do
        for ((i = 0; i < 20; i++)); do
            state=$(sed 's/.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f1)
            [ -z "$state" ] || [ "$state" = Z ] || [ "$state" = X ] && continue 2
            sleep 0.05
        done
        P+=" process $pid still running;"
    done
}

P=""
run -o out -e err sh -c 'echo to-stdout; echo to-stderr >&2'
fields
[ "$RC" -eq 0 ] || P+=" exit $RC, expected 0;"
[ "$STATUS $CODE" = "ok exit=0" ] || P+=" status '$STATUS $CODE';"
at_least "${PEAK:-0}" 1 || P+=" peak ${PEAK:-?} kB;"
[ "$(cat out)" = to-stdout ] || P+=" stdout file holds '$(cat out)';"
[ "$(cat err)" = to-stderr ] || P+=" stderr file holds '$(cat err)';"
[ -s runproc.err ] && P+=" runproc wrote on stderr: $(head -1 runproc.err);"
report "a command that succeeds: ok exit=0, its output in the files given, exit status 0" "$P"

P=""
run sleep 0.3
fields
at_least "${WALL:-0}" 0.3 || P+=" wall $WALL s for a 0.3 s sleep;"
report "the wall time covers the whole command" "$P"

P=""
# 20 MB held in the shell's memory; then a loop that spends CPU time in one process, the shell itself
run sh -c 'x=$(head -c 20000000 /dev/zero | tr "\0" a)'
fields
at_least "${PEAK:-0}" 20000 || P+=" peak $PEAK kB for a 20 MB string;"
# (the shell's own count, from its times builtin: "XmY.YYs XmY.YYs", user and system, on its first line)
run -o times.out sh -c 'i=0; while [ $i -lt 100000 ]; do i=$((i + 1)); done; times'
fields
own=$(head -1 times.out | awk '{ s = 0; for (i = 1; i <= 2; i++) { split($i, a, "m"); s += a[1] * 60 + a[2] } print s }')
at_least "${CPU:-0}" 0.01 || P+=" CPU $CPU s for a busy loop;"
awk -v c="${CPU:-0}" -v o="${own:-0}" 'BEGIN { d = c - o; exit !(d <= 0.02 + 0.1 * o && -d <= 0.02 + 0.1 * o) }' ||
    P+=" CPU $CPU s where the shell counts ${own:-?} s itself;"
report "peak memory and CPU time from the command's rusage" "$P"

P=""
run sh -c 'exit 3'
fields
[ "$RC" -eq 1 ] || P+=" exit $RC, expected 1;"
[ "$STATUS $CODE" = "failed exit=3" ] || P+=" status '$STATUS $CODE';"
run sh -c 'kill -TERM $$'
fields
[ "$RC" -eq 1 ] || P+=" exit $RC after a signal, expected 1;"
[ "$STATUS $CODE" = "failed signal=15" ] || P+=" status '$STATUS $CODE' after SIGTERM;"
report "a command that fails: failed with its exit status or signal, exit status 1" "$P"

P=""
t0=$(date +%s%N)
run -t 0.2 sh -c 'echo $$ >pids; sleep 5 & echo $! >>pids; sleep 5'
t1=$(date +%s%N)
fields
[ "$RC" -eq 124 ] || P+=" exit $RC, expected 124;"
[ "$STATUS" = timeout ] || P+=" status '$STATUS';"
at_least "${WALL:-0}" 0.2 || P+=" wall $WALL s before a 0.2 s limit;"
at_least 1 "${WALL:-9}" || P+=" wall $WALL s for a 0.2 s limit;"
at_least 1000000000 $((t1 - t0)) || P+=" runproc took $(((t1 - t0) / 1000000)) ms;"
[ "$(wc -l <pids 2>/dev/null)" = 2 ] || P+=" the command did not start its two processes;"
# shellcheck disable=SC2046
gone $(cat pids 2>/dev/null)
report "a command past its limit: timeout within a second, its process group killed, exit status 124" "$P"

P=""
run sh -c 'sleep 5 & echo $! >bg'
fields
[ "$STATUS" = ok ] || P+=" status '$STATUS';"
# shellcheck disable=SC2046
gone $(cat bg 2>/dev/null)
report "nothing a finished command started outlives the run" "$P"

P=""
run -t 5 cat
fields
[ "$STATUS" = ok ] || P+=" status '$STATUS': standard input is not /dev/null;"
report "standard input is /dev/null" "$P"

P=""
run no-such-command-here
[ "$RC" -eq 125 ] || P+=" exit $RC for a missing command, expected 125;"
[ -z "$LINE" ] || P+=" a measurement line '$LINE' for a command never run;"
grep -q no-such-command-here runproc.err || P+=" stderr does not name the command;"
run -o /no/such/dir/out true
[ "$RC" -eq 125 ] || P+=" exit $RC for an output file it cannot open, expected 125;"
grep -q /no/such/dir/out runproc.err || P+=" stderr does not name the file;"
run -t -1 true
[ "$RC" -eq 125 ] || P+=" exit $RC for a negative limit, expected 125;"
run
[ "$RC" -eq 125 ] || P+=" exit $RC without a command, expected 125;"
report "runproc's own errors: exit status 125, one line naming what, no measurement line" "$P"

finish
