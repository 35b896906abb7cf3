# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by tests/cli_sweep.sh and tests/mpi_sweep.sh (sourced): checks, and the kill-then-resume steps.
pass=0
fail=0
check() { # check DESCRIPTION COMMAND...: counts and reports
    local what=$1
    shift
    if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $what"; fi
}
# Records (lines after the header) in a checkpoint file; 0 when it does not exist.
records() { if [ -f "$1" ]; then echo $(($(wc -l <"$1") - 1)); else echo 0; fi; }
# wait_records FILE N SECONDS: waits until FILE holds at least N records; 1 on time out.
wait_records() {
    local t=0
    while [ "$(records "$1")" -lt "$2" ]; do
        sleep 0.05
        t=$((t + 1))
        [ $t -gt $(($3 * 20)) ] && return 1
    done
    return 0
}
# The pid a checkpoint file's header names (the process that created it).
ckpt_pid() { head -1 "$1" | awk '{for (i = 1; i < NF; i++) if ($i == "pid") print $(i + 1)}'; }
# A torn record at the end of FILE, as a process killed in the middle of write() would leave.
tear() { printf '3 0 65 0 2 0 0 0x1.8p+1 0x' >>"$1"; }
