#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The command line people can adopt (issue 17): fiv --version, fiv --help and every subcommand's --help
# exit 0 on stdout; each help lists every option the subcommand takes (every --NAME of the help is
# accepted, and every option the README documents for it is in the help); --opt=value is --opt value;
# one message shape for an unknown option, a missing value, an option given twice and a flag given a
# value; the man page fiv(1), made from the same tables, shown by man -l; and the README's layout section
# naming every file of include/fiv/, src/ and src/cli/.
#
# Usage (ctest): bash tests/cli_options.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_options: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
SRC=$(cd "$(dirname "$0")/.." && pwd)
source "$SRC/tests/util/cli_lib.sh"
in_tempdir cli_options

COMMANDS="poly roots certify perturb reduce locus study sweep"
MODEL_COMMANDS="poly roots certify perturb reduce locus study sweep"

# ---- version and the program's help ------------------------------------------------------------
VERSION=$(sed -n 's/^project(fiv VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")
run_fiv --version
p=""
[ "$RC" -eq 0 ] || p+=" exit $RC;"
head -n 1 "$OUT" | grep -qx "fiv $VERSION (libfiv $VERSION)" || p+=" first line '$(head -n 1 "$OUT")', expected fiv $VERSION;"
[ -s "$ERR" ] && p+=" stderr not empty;"
report version "$p"
# the optional parts it lists are those the program was linked with: OpenMP with libgomp (shared, or
# its GOMP_parallel inside a static program), MPI with libmpi;
# the Python module when the build made one (build/python/fiv*: the extension or its package, beside the program)
p=""
parts=$(grep '^optional parts: ' "$OUT")
part() { # part NAME: yes or no, as --version says
    sed -n "s/.*[:,] $1 \(yes\|no\).*/\1/p" <<<"$parts"
}
linked() { readelf -d "$FIV" 2>/dev/null | grep -q "NEEDED.*\[$1"; }
# a static program (FIV_STATIC_PROGRAM) holds libgomp itself: its entry point for parallel regions is defined
has_symbol() { readelf -Ws "$FIV" 2>/dev/null | awk -v s="$1" '$NF == s && $7 != "UND" { f = 1 } END { exit !f }'; }
for name in OpenMP MPI "Python module"; do
    case $name in
    OpenMP) { linked libgomp || has_symbol GOMP_parallel; } && want=yes || want=no ;;
    MPI) linked libmpi && want=yes || want=no ;;
    *) compgen -G "$(dirname "$FIV")/python/fiv*" >/dev/null && want=yes || want=no ;;
    esac
    [ "$(part "$name")" = "$want" ] || p+=" $name: --version says '$(part "$name")', the build says $want;"
done
[ -n "$parts" ] || p+=" no 'optional parts:' line;"
report "--version lists the optional parts built in" "$p"

for h in --help -h help; do
    run_fiv $h
    p=""
    [ "$RC" -eq 0 ] || p+=" exit $RC;"
    for c in $COMMANDS; do grep -Eq "^  $c " "$OUT" || p+=" command $c not listed;"; done
    grep -q -- "--version" "$OUT" || p+=" --version not listed;"
    [ -s "$ERR" ] && p+=" stderr not empty;"
    report "program help ($h)" "$p"
done
run_fiv
p=""
[ "$RC" -eq 2 ] && [ ! -s "$OUT" ] && [ "$(wc -l <"$ERR")" -eq 1 ] && grep -q -- "--help" "$ERR" || p+=" plain fiv: exit $RC, stderr '$(head -c 200 "$ERR")';"
report "no command: one line pointing to --help" "$p"

# ---- each subcommand's help lists every option it takes -------------------------------------------
# the options the README documents for COMMAND: the --NAME tokens of its bullet ("- `fiv COMMAND ..."),
# mpirun's own options (`mpirun --bind-to none`) left out
readme_options() {
    awk -v c="$1" '
        /^- `fiv / { on = index($0, "- `fiv " c " ") == 1 }
        /^[^ -]/ { on = 0 }
        on' "$SRC/README.md" | sed 's/`mpirun [^`]*`//g' | grep -o -- '--[a-zA-Z][a-zA-Z0-9-]*' | sort -u
}
# the model options of the README's "Model options" paragraph
MODEL_OPTS=$(awk '/^Model options \(all subcommands/ { on = 1 } on && /^$/ { exit } on' "$SRC/README.md" | grep -o -- '--[a-zA-Z][a-zA-Z0-9-]*' | sort -u)
for c in $COMMANDS; do
    for h in --help -h; do
        run_fiv "$c" $h
        p=""
        [ "$RC" -eq 0 ] || p+=" exit $RC;"
        [ -s "$ERR" ] && p+=" stderr not empty;"
        head -n 1 "$OUT" | grep -q "^Usage: fiv $c " || p+=" no usage line;"
        report "$c $h" "$p"
    done
    cp "$OUT" "$c.help"
    # every option of the help is one the parser knows (given without its value: never 'unknown option')
    p=""
    for o in $(grep -Eo -- '^  (-h, |    )--[a-zA-Z][a-zA-Z0-9-]*' "$c.help" | grep -o -- '--.*' | sort -u); do
        [ "$o" = --help ] && continue
        run_fiv "$c" "$o"
        grep -q "unknown option" "$ERR" && p+=" $o listed but unknown;"
    done
    report "$c: every option of its help is accepted" "$p"
    # every option the README documents for it is in its help, with a description
    p=""
    expected=$(readme_options "$c")
    case " $MODEL_COMMANDS " in *" $c "*) expected+=$'\n'$MODEL_OPTS ;; esac
    # (or, for a model option the subcommand does not take, named on the help's "Not taken:" line and
    # refused by the parser as not one of its options)
    for o in $(sort -u <<<"$expected"); do
        grep -Eq -- "^ +$o(=[^ ]+)?( |$)" "$c.help" && continue
        if grep -Eq -- "^ +Not taken:.* $o(,| )" "$c.help"; then
            run_fiv "$c" "$o" 1
            grep -q "^fiv $c: $o: not a fiv $c option" "$ERR" || p+=" $o said not taken but not refused;"
        else p+=" $o not in the help;"; fi
    done
    [ -n "$expected" ] || p+=" the README documents no option for $c (the awk above found none);"
    report "$c: every option the README documents is in its help" "$p"
done
# the options issue 17 found undocumented
p=""
for co in "locus --no-checks" "locus --max-splits" "locus --plot-fmax" "reduce --no-roots" "reduce --validity" \
    "roots --goal" "roots --positive" "perturb --positive"; do
    set -- $co
    grep -q -- "$2" "$1.help" || p+=" $co not in the help;"
done
grep -q "digits or isolate" roots.help || p+=" roots --goal's values not given;"
report "the options once undocumented are in the help" "$p"
# a default and a domain given for an option with a value
p=""
grep -q -- "--digits=N .*1\.\.100000; default 16" <(tr -s ' \n' ' ' <roots.help | sed 's/ --/\n--/g') || p+=" roots --digits: no domain or default;"
grep -q -- "--kn=X .*> 0, or inf for rigid; default inf" <(tr -s ' \n' ' ' <roots.help | sed 's/ --/\n--/g') || p+=" --kn: no domain or default;"
report "help gives each option's domain and default" "$p"

# ---- the README's layout section names every file of the tree -------------------------------------
# every header of include/fiv/ and file of src/'s layer folders is named in it (as itself, as NAME.[ch], by a
# pattern such as `sweep_*.c` or `cmd_NAME.c`, or, in the library's folders, as the NAME.c or src/NAME_*.c of a header
# it names)
LAYOUT=$(awk '/^## Layout/ { on = 1; next } on && /^## / { exit } on' "$SRC/README.md" | tr '\n' ' ' | grep -o '`[^`]*`' | tr -d '`' |
    sed -E 's|.*/||; s/NAME/*/g; s/^(.*)\.\[ch\]$/\1.c \1.h/' | tr ' ' '\n' | grep -v '^$' | grep -v '^\*' | sort -u) # not the intro's src/NAME.c (any file)
named() { # named FILE: the layout names it
    local f=$1 t
    for t in $LAYOUT; do
        # shellcheck disable=SC2053
        [[ $f == $t ]] && return 0
    done
    return 1
}
p=""
for path in "$SRC"/include/fiv/*.h "$SRC"/src/*/*.[ch]; do
    f=${path##*/}
    named "$f" && continue
    case $path in "$SRC"/src/cli/* | "$SRC"/src/output/* | "$SRC"/src/study/*) ;; "$SRC"/src/*.c)
        stem=${f%.c}
        named "$stem.h" && continue
        named "${stem%%_*}.h" && continue ;;
    esac
    p+=" ${path#"$SRC"/} not in the README's layout section;"
done
[ -n "$LAYOUT" ] || p+=" no layout section found;"
report "the README's layout section names every file of the tree" "$p"

# ---- --opt=value, and the message shape -----------------------------------------------------------
M=(--modes pin2,pin3,disc5 --function E1)
run_fiv roots "${M[@]}" --kn 2e6 --digits 20
cp "$OUT" spaced.csv
run_fiv roots --modes=pin2,pin3,disc5 --function=E1 --kn=2e6 --digits=20
p=""
[ "$RC" -eq 0 ] || p+=" exit $RC;"
cmp -s spaced.csv "$OUT" || p+=" --opt=value gives other output than --opt value;"
[ "$(wc -l <"$OUT")" -eq 7 ] || p+=" $(wc -l <"$OUT") lines, expected a header and 6 roots;"
report "--opt=value is --opt value" "$p"

for c in poly roots certify perturb reduce locus sweep; do
    refused "$c: unknown option" "fiv $c: --bogus: unknown option (fiv $c --help lists the options)" /dev/null "$c" --bogus 1
    refused "$c: unknown option, = form" "fiv $c: --bogus: unknown option" /dev/null "$c" --bogus=1
    refused "$c: missing value" "fiv $c: --mu: missing value (expected X)" /dev/null "$c" --mu
    refused "$c: given twice" "fiv $c: --mu: given twice (give each option once)" /dev/null "$c" --mu 0.3 --mu=0.4
done
refused "roots: missing value of its own option" "fiv roots: --digits: missing value (expected N)" /dev/null roots --digits
refused "roots: a flag given a value" "fiv roots: --positive: takes no value" /dev/null roots --positive=yes
refused "perturb: --vary repeats, others not" "fiv perturb: --trials: given twice" /dev/null perturb --vary mu=0.4:0.6 \
    --vary kn=1e6:2e6 --trials 3 --trials 4
refused "an argument that is not an option" "fiv roots: 'pin2': not an option" /dev/null roots pin2
refused "an unknown option of the program" "fiv: --bogus: unknown option" /dev/null --bogus

# ---- the man page --------------------------------------------------------------------------------
MAN=$(dirname "$FIV")/doc/fiv.1
if [ ! -f "$MAN" ] && ! command -v help2man >/dev/null; then
    echo "skip man page: help2man is not installed (tools/deps.sh installs it)"
else
    p=""
    [ -f "$MAN" ] || p+=" $MAN not built;"
    if [ -f "$MAN" ]; then
        MANWIDTH=100 man -l "$MAN" >man.txt 2>man.err || p+=" man -l failed: $(head -c 200 man.err);"
        grep -q "^NAME" man.txt || p+=" no NAME section;"
        for sec in SYNOPSIS DESCRIPTION OPTIONS "EXIT STATUS" ENVIRONMENT FILES EXAMPLES "SEE ALSO"; do
            grep -qx "$sec" man.txt || p+=" no $sec section;"
        done
        awk '/^EXIT STATUS$/ { on = 1; next } /^[A-Z]/ { on = 0 } on' man.txt | grep -Eq '^ +2 +bad +input' ||
            p+=" EXIT STATUS does not give status 2;"
        for c in $COMMANDS; do grep -Eq "Command +fiv +$c " man.txt || p+=" no section for $c;"; done
        for o in --positive --sweep --no-checks --validity --kn --reduced-poles; do
            grep -q -- "$o" man.txt || p+=" $o not in the page;"
        done
    fi
    report "man -l shows fiv(1) with every command and option" "$p"
    # no troff warnings ("cannot adjust line" and the like) at the usual widths, nor from groff -ww
    p=""
    for w in 80 100; do
        MANWIDTH=$w man --warnings -l "$MAN" >/dev/null 2>man.err
        [ -s man.err ] && p+=" MANWIDTH=$w: $(head -n 2 man.err | tr '\n' ' ');"
    done
    if command -v groff >/dev/null; then
        groff -man -Tutf8 -ww -z "$MAN" 2>man.err
        [ -s man.err ] && p+=" groff -ww: $(head -n 2 man.err | tr '\n' ' ');"
    fi
    report "the man page has no troff warnings" "$p"
    # every example of EXAMPLES runs, in order, in one empty folder (fiv study's excepted: the whole study;
    # mpirun's and mpsolve's when they are not installed): exit 0 or 1, no error message
    p=""
    mkdir -p examples/bin && ln -sf "$FIV" examples/bin/fiv
    awk '/^EXAMPLES$/ { on = 1; next } /^[A-Z]/ { on = 0 } on && /^ +(fiv|mpsolve|mpirun) /' man.txt | sed 's/^ *//' >examples.txt
    [ "$(grep -c '^fiv ' examples.txt)" -ge 8 ] || p+=" only $(grep -c '^fiv ' examples.txt) fiv examples found;"
    while IFS= read -r cmd; do
        case $cmd in "fiv study"*) continue ;; esac
        tool=${cmd%% *}
        if ! command -v "$tool" >/dev/null && [ "$tool" != fiv ]; then
            echo "note example not run ($tool not installed): $cmd"
            continue
        fi
        case $cmd in mpirun*) continue ;; esac # the MPI build's own test runs mpirun (tests/mpi_sweep.sh)
        (cd examples && PATH=$PWD/bin:$PATH bash -c "$cmd" >example.out 2>example.err)
        rc=$?
        [ $rc -le 1 ] || p+=" '$cmd': exit $rc ($(head -c 200 examples/example.err));"
    done <examples.txt
    report "the man page's examples run" "$p"
fi
finish
