#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# doc/output.md against the program it documents:
#  - every command `fiv --help` lists has its section "## fiv NAME";
#  - the header lines it gives for fiv roots (with and without a model's cond_modal), fiv certify and
#    fiv boundary are the header lines the program prints;
#  - every region `fiv roots --region` takes (the names its refusal lists, and box:) is described, and so
#    are --unstable and the summary's words for the rows left out.
#
# Usage (ctest): bash tests/cli_doc_output.sh FIV
set -u
FIV=$1
SRC=$(cd "$(dirname "$0")/.." && pwd)
DOC=$SRC/doc/output.md
source "$SRC/tests/util/cli_lib.sh"
in_tempdir doc_output

# the documented header of a command: the first indented line of output.md after "## fiv NAME"
doc_header() {
    awk -v cmd="## fiv $1" '$0 == cmd { on = 1; next } on && /^## / { exit } on && /^    [a-z]/ { sub(/^    /, ""); print; exit }' "$DOC"
}

run_fiv --help
p=""
for cmd in $(awk '/^Commands:/ { on = 1; next } on && /^  [a-z]+ / { print $1 } on && /^$/ { exit }' "$OUT"); do
    grep -qx "## fiv $cmd" "$DOC" || p+=" no section '## fiv $cmd';"
done
[ -n "$(awk '/^Commands:/ { on = 1; next } on && /^  boundary / { print }' "$OUT")" ] || p+=" fiv --help lists no boundary command;"
report "every command of fiv --help has its section in doc/output.md" "$p"

printf '6\n-5\n1\n' >q.txt
printf '2\n2\n3\n' >v.txt
check_header() { # NAME DOCUMENTED PRINTED
    local p=""
    [ -n "$2" ] || p+=" no header documented;"
    [ "$2" = "$3" ] || p+=" documented '$2', printed '$3';"
    report "doc/output.md gives $1's header as printed" "$p"
}
roots_doc=$(doc_header roots)
run_fiv roots --poly q.txt
check_header "fiv roots --poly" "$(echo "$roots_doc" | sed 's/\[,cond_modal\]//')" "$(head -n 1 "$OUT")"
run_fiv roots --modes pin2,pin3
check_header "fiv roots (a model)" "$(echo "$roots_doc" | sed 's/\[\(,cond_modal\)\]/\1/')" "$(head -n 1 "$OUT")"
run_fiv certify --poly q.txt --roots v.txt
check_header "fiv certify" "$(doc_header certify)" "$(head -n 1 "$OUT")"
run_fiv boundary --function D --modes pin2,pin3 --vary mu=0.1:0.2
check_header "fiv boundary" "$(doc_header boundary)" "$(head -n 1 "$OUT")"

# the regions: the names the refusal of an unknown one lists
run_fiv roots --poly q.txt --region nowhere
p=""
names=$(sed -n "s/.*unknown region 'nowhere' (\([^)]*\)).*/\1/p" "$ERR" | sed 's/ or /, /; s/, / /g')
[ -n "$names" ] || p+=" the refusal lists no region names;"
for r in $names; do
    case $r in box*) r=box: ;; esac
    grep -qF "\`$r" "$DOC" || p+=" region '$r' not described;"
done
for w in '`--unstable`' 'left out, their discs' 'proven outside it' 'proven stable: their discs lie in'; do
    grep -qF -- "$w" "$DOC" || p+=" '$w' not in doc/output.md;"
done
run_fiv roots --poly q.txt --region left
grep -qF -- '--region left: 2 left out, their discs proven outside it' "$ERR" || p+=" the summary's words changed;"
report "doc/output.md describes every region, --unstable and the summary's count of rows left out" "$p"
finish
