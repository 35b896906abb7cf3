#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# --out DIR appears complete or not at all (src/output/cli_outdir.h): built in a private folder beside
# DIR and renamed into place, replacing a previous fiv DIR as a whole (nothing of it mixed in), never a
# folder of the user's; refused while another run holds its lock; stale temporary folders of dead runs
# removed, and nothing else. fiv locus is the cheap command that writes a folder.
#
# Usage (ctest): bash tests/cli_outdir.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u
source "$(dirname "$0")/util/output_lib.sh"
output_setup cli_outdir "$@"
LOCUS=(locus --modes pin2,pin3 --function E1 --kn 2e6 --sweep mu=0.4:0.6:3)
run() { "$FIV" "${LOCUS[@]}" --out "$1" >/dev/null 2>"$T/err"; }
refused() { # refused NAME KEY: exit 2 with one line matching KEY (case-insensitive)
    local p=""
    [ "$RC" -eq 2 ] || p+=" exit $RC, expected 2;"
    [ "$(wc -l <"$T/err")" -eq 1 ] || p+=" stderr has $(wc -l <"$T/err") lines;"
    grep -Eiq -- "$2" "$T/err" || p+=" message does not match /$2/;"
    printf '%s' "$p"
}

run D
RC=$?
p=""
[ $RC -eq 0 ] || p+=" exit $RC;"
[ -s D/locus.csv ] && [ -s D/locus.gp ] && [ -s D/.fiv-output ] || p+=" D lacks locus.csv, locus.gp or its marker;"
[ -z "$(leftovers D)" ] || p+=" left $(leftovers D);"
[ "$(stat -c %a D)" = "$(printf '%o' $((0777 & ~$(umask))))" ] || p+=" D has mode $(stat -c %a D), not the umask's;"
grep -q "fiv-" D/locus.gp && p+=" the script names the temporary folder;"
check "a new D: complete, marked, nothing left beside it" "$p"

# a fiv D is replaced as a whole: a file only the old one had is gone, the new files are all there
touch D/from_the_old_run.csv
ino=$(stat -c %i D)
run D
RC=$?
p=""
[ $RC -eq 0 ] || p+=" exit $RC;"
[ -e D/from_the_old_run.csv ] && p+=" a file of the old D is mixed into the new one;"
[ -s D/locus.csv ] || p+=" D/locus.csv missing;"
[ "$(stat -c %i D)" != "$ino" ] || p+=" D is the same folder (written in place);"
[ -z "$(leftovers D)" ] || p+=" left $(leftovers D);"
check "a previous fiv D is replaced as a whole" "$p"

mkdir Empty
run Empty
RC=$?
p=""
[ $RC -eq 0 ] && [ -s Empty/locus.csv ] || p+=" exit $RC or no locus.csv;"
check "an empty existing folder is used" "$p"

mkdir U && echo mine >U/notes.txt
run U
RC=$?
p=$(refused x "did not write|fiv-output")
[ "$(cat U/notes.txt 2>/dev/null)" = mine ] && [ "$(ls -A U)" = notes.txt ] || p+=" U was changed;"
[ -z "$(leftovers U)" ] || p+=" left $(leftovers U);"
check "a folder of the user's is refused, untouched" "$p"

echo text >Afile
run Afile
RC=$?
p=$(refused x "not a folder")
[ "$(cat Afile)" = text ] || p+=" Afile changed;"
check "a file named as --out is refused" "$p"

mkdir Clean && cd Clean || exit 1
for bad in "" . .. ./ "../"; do # (not "/": a regression would write there)
    run "$bad"
    RC=$?
    p=$(refused x "out")
    [ -z "$(ls -A)" ] || p+=" left $(ls -A | tr '\n' ' ');"
    check "--out '$bad' is refused, nothing created" "$p"
done
cd .. || exit 1

run no/such/parent/D
RC=$?
p=$(refused x "no such")
[ -e no ] && p+=" created no/;"
check "--out in a missing folder is refused" "$p"

# a link to a fiv folder: the folder it names is replaced, the link stays
mkdir real && run real && ln -s real Link
touch real/from_the_old_run.csv
run Link
RC=$?
p=""
[ $RC -eq 0 ] || p+=" exit $RC;"
[ -L Link ] || p+=" the link was replaced;"
[ -s real/locus.csv ] && [ ! -e real/from_the_old_run.csv ] || p+=" real was not replaced;"
check "--out through a symbolic link replaces the folder it names" "$p"

# stale temporary folders: a dead run's (its exact pattern, a folder of ours) is removed; lookalikes stay
mkdir -p .D.fiv-Ab12Cd/sub && touch .D.fiv-Ab12Cd/half.csv .D.fiv-Ab12Cd/sub/x
mkdir .D.fiv-short .D.other .Dx.fiv-Ab12Cd
echo keep >.D.fiv-Zz99Zz # a file, not a folder
run D
RC=$?
p=""
[ $RC -eq 0 ] || p+=" exit $RC;"
[ -e .D.fiv-Ab12Cd ] && p+=" the stale folder is still there;"
grep -q "removed 1 temporary folder" "$T/err" || p+=" no note of the removal;"
for keep in .D.fiv-short .D.other .Dx.fiv-Ab12Cd .D.fiv-Zz99Zz; do [ -e "$keep" ] || p+=" removed $keep;"; done
check "a stale temporary folder of D is removed, nothing else" "$p"
rm -rf .D.fiv-short .D.other .Dx.fiv-Ab12Cd .D.fiv-Zz99Zz

# another run holding D's lock: refused at once with one line, D as it was
if command -v flock >/dev/null; then
    (cd D && find . -type f -exec md5sum {} + | sort) >before
    # -o: the lock is flock's own, not its child's, and ends with it
    flock -n -o .D.fiv-lock sleep 30 >/dev/null 2>&1 &
    holder=$!
    for _ in $(seq 50); do [ -e .D.fiv-lock ] && break; sleep 0.1; done
    sleep 0.2
    run D
    RC=$?
    p=$(refused x "another fiv run")
    (cd D && find . -type f -exec md5sum {} + | sort) | cmp -s - before || p+=" D changed;"
    [ -z "$(ls -A | grep -E '^\.D\.fiv-[^l]')" ] || p+=" left a temporary folder;"
    check "a run into a locked D is refused" "$p"
    pkill -P $holder sleep 2>/dev/null
    kill $holder 2>/dev/null
    wait $holder 2>/dev/null
    run D
    RC=$?
    p=""
    [ $RC -eq 0 ] || p+=" exit $RC after the holder ended;"
    [ -z "$(leftovers D)" ] || p+=" left $(leftovers D);"
    check "the lock is free once its holder ends" "$p"
else
    echo "skip the lock: no flock(1) here"
fi

output_done
