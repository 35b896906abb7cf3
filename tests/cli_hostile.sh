#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every option of every subcommand given hostile values (empty, nan, inf, 1e999, 1e-400, -1, words,
# hex, blanks, a newline, 5000 digits, "-" for standard input, here empty): fiv must exit 0, 1 or 2,
# never crash or hang, and on exit 2 write exactly one line on stderr, nothing on stdout, and no file
# in its working folder. The values
# are not all wrong for every option (a folder may be called "nan"): the property is the contract of
# doc/output.md's exit statuses, whatever the value. tests/cli_errors.sh checks the messages themselves.
#
# Usage (ctest): bash tests/cli_hostile.sh PATH_TO_FIV SHARED_DIR   (exit 77: skipped)
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then
    echo "cli_hostile: fiv program '${FIV}' not given or not executable; skipping" >&2
    exit 77
fi
case $FIV in /*) ;; *) FIV=$PWD/$FIV ;; esac
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_cli_hostile.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
if command -v timeout >/dev/null 2>&1; then TIMEOUT=(timeout 120); else TIMEOUT=(); fi
printf '1 0\n2 0\n' >"$T/roots.txt"
printf '2\n-3\n1\n' >"$T/p.txt"

long=$(head -c 5000 /dev/zero | tr '\0' '9')
vals=("" "nan" "inf" "1e999" "1e-400" "-1" "abc" "0x10" " 5" $'1\n2' "$long" "-")
# option lists per subcommand, and the arguments that make the rest of the command valid
declare -A opts base
opts[poly]="--model --modes --fmin --fmax --mu --kn --kt --epsN0 --zeta --function --prec --format"
base[poly]="--modes pin2,pin3"
opts[roots]="--poly --digits --method --prec --goal --mu --kn --epsN0"
base[roots]="--modes pin2,pin3 --function E1"
opts[certify]="--roots --digits --ok-digits"
base[certify]="--poly $T/p.txt"
opts[perturb]="--noise --trials --seed --vary --samples --threads --digits --out"
base[perturb]="--modes pin2,pin3 --function E1 --kn 2e6 --trials 3"
opts[locus]="--sweep --digits --max-splits --out"
base[locus]="--modes pin2,pin3 --function E1 --kn 2e6"
opts[reduce]="--freq --scan --band --top --samples --measure --step --validity --out"
base[reduce]="--modes pin2,pin3,disc4,disc5"

pass=0 fail=0
for cmd in poly roots certify perturb locus reduce; do
    for o in ${opts[$cmd]}; do
        for v in "${vals[@]}"; do
            # shellcheck disable=SC2206
            args=($cmd ${base[$cmd]})
            case $cmd:$o in
            certify:--roots) ;; certify:*) args+=(--roots "$T/roots.txt") ;;
            locus:--sweep) ;; locus:*) args+=(--sweep mu=0.4:0.6:3) ;;
            reduce:--freq | reduce:--scan) ;; reduce:*) args+=(--freq 3000) ;;
            roots:--poly) args=(roots) ;;
            esac
            args+=("$o" "$v")
            rm -rf "$T/run" && mkdir "$T/run"
            (cd "$T/run" && "${TIMEOUT[@]}" "$FIV" "${args[@]}" >"$T/out" 2>"$T/err" </dev/null)
            rc=$?
            p=""
            [ $rc -le 2 ] || p+=" exit $rc (crash, hang or a status doc/output.md does not have);"
            if [ $rc -eq 2 ]; then
                [ "$(wc -l <"$T/err")" -eq 1 ] || p+=" stderr has $(wc -l <"$T/err") lines;"
                [ -s "$T/out" ] && p+=" stdout not empty;"
                [ -n "$(ls -A "$T/run")" ] && p+=" left $(ls -A "$T/run" | head -2 | tr '\n' ' ');"
            fi
            if [ -z "$p" ]; then pass=$((pass + 1))
            else
                fail=$((fail + 1))
                echo "FAIL fiv ${args[*]:0:$((${#args[@]} - 1))} '${v:0:30}':$p"
                head -c 300 "$T/err" | sed 's/^/     | /'
            fi
        done
    done
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
