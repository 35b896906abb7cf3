#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Output that cannot be written is never a silent success (CLI.md, "Exit status"): with standard output
# on /dev/full or closed, every subcommand that writes it exits 2 with exactly one line on stderr that
# names standard output and the OS error. On a full file system (simulated with RLIMIT_FSIZE, `ulimit
# -f`: writes past the limit fail with EFBIG; and, where a tmpfs can be mounted in a private mount
# namespace, a real ENOSPC) `fiv poly > f` and `fiv roots > f` leave f as it was, and perturb, locus,
# reduce and study --out leave no DIR half-written: the previous DIR intact, no temporary folder, no lock.
#
# Usage (ctest): bash tests/cli_write_errors.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u
source "$(dirname "$0")/util/output_lib.sh"
output_setup cli_write_errors "$@"
# one_line WHAT ERRNO_TEXT: stderr ($T/err) is one line naming WHAT and the error
one_line() {
    local p=""
    [ "$(wc -l <"$T/err")" -eq 1 ] || p+=" stderr has $(wc -l <"$T/err") lines;"
    grep -Fq -- "$1" "$T/err" || p+=" message does not name '$1';"
    grep -Fq -- "$2" "$T/err" || p+=" message does not say '$2';"
    printf '%s' "$p"
}

printf '2\n-3\n1\n' >p.txt
printf '1 0\n2 0\n' >roots.txt
M=(--modes pin2,pin3 --function E1 --kn 2e6)
declare -A cmds
cmds[help]="--help"
cmds[poly]="poly ${M[*]}"
cmds[roots]="roots ${M[*]}"
cmds[certify]="certify --poly p.txt --roots roots.txt"
cmds[perturb]="perturb ${M[*]} --trials 3"
cmds[locus]="locus ${M[*]} --sweep mu=0.4:0.6:3"
cmds[boundary]="boundary ${M[*]} --vary mu=0.4:0.6"
cmds[reduce]="reduce --modes pin2,pin3,disc4,disc5 --freq 3000"
cmds[reduce_scan]="reduce --modes pin2,pin3,disc4,disc5 --scan 0:5000"

# Standard output on /dev/full, then closed. A positive control first: each writes something.
for c in "${!cmds[@]}"; do
    # shellcheck disable=SC2086
    "$FIV" ${cmds[$c]} >out 2>err
    rc=$?
    p=""
    [ $rc -le 1 ] || p+=" exit $rc on a good run;"
    [ -s out ] || p+=" nothing on stdout (the checks below would have no teeth);"
    check "control: $c writes standard output" "$p"
    # shellcheck disable=SC2086
    "$FIV" ${cmds[$c]} >/dev/full 2>err
    rc=$?
    p=""
    [ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
    check "$c > /dev/full" "$p$(one_line 'standard output' 'No space left on device')"
    # shellcheck disable=SC2086
    "$FIV" ${cmds[$c]} >&- 2>err
    rc=$?
    p=""
    [ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
    check "$c >&- (closed stdout)" "$p$(one_line 'standard output' 'Bad file descriptor')"
done
# With stdout closed, the first file fiv opens would take descriptor 1 and receive standard output:
# locus --out D opens its lock and files before it writes stdout.
rm -rf D
"$FIV" ${cmds[locus]} --out D >&- 2>err
rc=$?
p=""
[ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
[ -e D ] && p+=" D was written;"
[ -z "$(ls -A | grep -E '^\.D\.fiv-')" ] || p+=" left $(ls -A | grep -E '^\.D\.fiv-' | tr '\n' ' ');"
check "locus --out D >&- (closed stdout)" "$p$(one_line 'standard output' 'Bad file descriptor')"
# fiv study writes nothing on standard output (its output is the --out folder): a full or closed
# stdout is not its failure. What it writes is checked under the file size limit below.

# ---- a file size limit: writes past 2 KB fail with EFBIG (SIGXFSZ ignored, as fiv also does) ----
limited() { (trap '' XFSZ; ulimit -f "${LIMIT_KB:-2}"; "$@"); }
# a run that writes more than 2 KB: poly at 2000 bits, roots at 300 digits
declare -A big
big[poly]="poly ${M[*]} --prec 2000"
big[roots]="roots ${M[*]} --digits 300"
for c in poly roots; do
    # shellcheck disable=SC2086
    "$FIV" ${big[$c]} >full.txt 2>/dev/null
    size=$(wc -c <full.txt)
    : >f
    # shellcheck disable=SC2086
    limited "$FIV" ${big[$c]} >f 2>err
    rc=$?
    p=""
    [ "$size" -gt 2048 ] || p+=" the unlimited output is only $size bytes (no teeth);"
    [ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
    [ -s f ] && p+=" f holds $(wc -c <f) bytes: a partial file;"
    check "$c > f past the file size limit ($size-byte output)" "$p$(one_line 'standard output' 'File too large')"
    # appending: what f held before is kept, nothing of fiv's is left
    printf 'kept\n' >f
    # shellcheck disable=SC2086
    limited "$FIV" ${big[$c]} >>f 2>err
    rc=$?
    p=""
    [ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
    [ "$(cat f)" = kept ] || p+=" f is not as it was ($(wc -c <f) bytes);"
    check "$c >> f past the file size limit" "$p$(one_line 'standard output' 'File too large')"
done

# --out DIR past the limit: a previous complete DIR (written without the limit) is left as it was.
# Each limit is below the size of one of the command's data files (locus's are under 2 KB).
declare -A outs lim
outs[perturb]="perturb ${M[*]} --trials 20"
outs[locus]="locus ${M[*]} --sweep mu=0.4:0.6:3"
outs[reduce]="reduce --modes pin2,pin3,disc4,disc5 --scan 0:5000"
lim[perturb]=2 lim[locus]=1 lim[reduce]=2
for c in "${!outs[@]}"; do
    rm -rf D
    # shellcheck disable=SC2086
    "$FIV" ${outs[$c]} --out D >/dev/null 2>err
    rc=$?
    p=""
    [ $rc -le 1 ] && [ -s D/.fiv-output ] || p+=" the unlimited run failed (exit $rc) or left no complete D;"
    check "control: $c --out D" "$p"
    snapshot D >before
    export LIMIT_KB=${lim[$c]}
    # shellcheck disable=SC2086
    limited "$FIV" ${outs[$c]} --out D >/dev/null 2>err
    rc=$?
    p=""
    [ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
    snapshot D | cmp -s - before || p+=" D changed;"
    [ -z "$(leftovers D)" ] || p+=" left $(leftovers D);"
    check "$c --out D past the file size limit" "$p$(one_line 'D/' 'File too large')"
    rm -rf D
    # shellcheck disable=SC2086
    limited "$FIV" ${outs[$c]} --out D >/dev/null 2>err
    p=""
    [ -e D ] && p+=" D exists;"
    [ -z "$(leftovers D)" ] || p+=" left $(leftovers D);"
    check "$c --out D (new) past the file size limit" "$p$(one_line 'D/' 'File too large')"
    unset LIMIT_KB
done
# The data fit, the charts do not (gnuplot's writes fail): the charts are skipped, and none is left
# half drawn; the data are complete.
rm -rf D E
"$FIV" ${outs[locus]} --out E >/dev/null 2>err
# shellcheck disable=SC2086
LIMIT_KB=2 limited "$FIV" ${outs[locus]} --out D >/dev/null 2>err
rc=$?
p=""
[ $rc -le 1 ] || p+=" exit $rc;"
grep -q "charts skipped" err || p+=" no note that the charts were skipped;"
for f in E/*.csv E/*.gp; do cmp -s "$f" "D/${f#E/}" || p+=" D/${f#E/} differs from a run without the limit;"; done
ls E/*.png >/dev/null 2>&1 || p+=" the run without the limit drew no chart (no teeth);"
[ -z "$(ls D | grep -E 'png|svg')" ] || p+=" a half-drawn chart was left: $(ls D | grep -E 'png|svg' | tr '\n' ' ');"
check "locus --out D: charts past the file size limit are skipped, none half drawn" "$p"
# The study: its report grows past 16 KB; stderr holds its progress lines, then the one error line.
limited_study() { (trap '' XFSZ; ulimit -f 16; "$FIV" study --samples 3 --out S >/dev/null 2>err); }
limited_study
rc=$?
p=""
[ $rc -eq 2 ] || p+=" exit $rc, expected 2;"
[ -e S ] && p+=" S exists;"
[ -z "$(leftovers S)" ] || p+=" left $(leftovers S);"
grep -q "wrote" err && p+=" claims it wrote;"
[ "$(grep -c 'File too large' err)" -eq 1 ] && tail -n 1 err | grep -q 'S/.*File too large' ||
    p+=" the last line does not name the file and the error;"
check "study --out S past the file size limit" "$p"

# ---- a real full disk: a 64 KB tmpfs in a private mount namespace, when this machine allows it ----
mkdir mnt
if command -v unshare >/dev/null && unshare -m sh -c 'mount -t tmpfs -o size=64k none "$1"' _ "$T/mnt" 2>/dev/null; then
    unshare -m bash -c '
        mount -t tmpfs -o size=64k none "$1" || exit 3
        cd "$1" || exit 3
        "$2" poly --modes pin2,pin3 --function E1 --kn 2e6 --prec 100000 >f 2>err; rc=$?
        size=$(wc -c <f); line=$(wc -l <err); msg=$(cat err)
        "$2" perturb --modes pin2,pin3 --function E1 --kn 2e6 --trials 2000 --out P >/dev/null 2>err2; rc2=$?
        left=$(ls -A | grep -v "^f$\|^err$\|^err2$" | tr "\n" " "); msg2=$(cat err2)
        echo "$rc|$size|$line|$msg|$rc2|$left|$msg2"' _ "$T/mnt" "$FIV" >tmpfs.txt 2>&1 </dev/null
    IFS='|' read -r rc size line msg rc2 left msg2 <tmpfs.txt
    p=""
    [ "$rc" = 2 ] || p+=" poly exit $rc, expected 2;"
    [ "$size" = 0 ] || p+=" f holds $size bytes;"
    [ "$line" = 1 ] && [[ $msg == *"standard output: No space left on device"* ]] || p+=" message: $msg;"
    [ "$rc2" = 2 ] || p+=" perturb exit $rc2, expected 2;"
    [ -z "$left" ] || p+=" left $left;"
    [[ $msg2 == *"P/"*"No space left on device"* ]] || p+=" perturb message: $msg2;"
    echo "$msg" >err
    check "a full tmpfs: poly > f and perturb --out P (ENOSPC)" "$p"
else
    echo "skip a full tmpfs: cannot mount one in a private namespace here (the file size limit above stands in)"
fi

output_done
