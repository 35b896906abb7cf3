#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv study's parts beyond the paper's figures, their CSVs parsed back and checked against independent
# runs of the other subcommands:
#  - the doublet split: each split table's halves sum to Table 1's rows (a11 of the normal half, a22 of
#    the tangential one numbered 100 + n, each rank one); the table split at the rows' own frequency has
#    the same p_E1 roots as Table 1 (every disc of one meets a disc of the other), solved by the expanded
#    coefficients (--method aberth), not the modal form the study uses; a single-mode p_E1 (kn, epsN0)
#    of a disc row as printed has 5 roots and of each half 3 (the report's "0 of 11", "11 of 11");
#  - E2's reduced models: the scan's eq. 15 selection at 1 kHz is fiv reduce's, and its median distance
#    is what fiv roots on the local and global E2 give (recomputed here from their printed roots);
#  - eq. 16: at a frequency where the scan says the damped selection differs, fiv reduce --measure damped
#    and --measure D select differently, and where it says they agree, the same.
# Usage (ctest): bash tests/cli_study_parts.sh PATH_TO_FIV
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_study_parts: no fiv; skipping" >&2; exit 77; fi
command -v python3 >/dev/null || { echo "cli_study_parts: no python3; skipping" >&2; exit 77; }
. "$(dirname "$0")/util/cli_lib.sh"
in_tempdir study_parts

"$FIV" study --samples 3 --out S >/dev/null 2>err
rc=$?
report "study exits 0" "$([ $rc -eq 0 ] || echo " exit $rc: $(head -3 err)")"
R=S/report.md

# ---- the split tables -------------------------------------------------------------------------------
TABLE=$(dirname "$FIV")/../data/butlin_woodhouse_table1.csv
[ -s "$TABLE" ] || TABLE=$(dirname "$0")/../data/butlin_woodhouse_table1.csv
p=$(python3 - "$TABLE" S/doublets_split_exact.csv S/doublets_split_1e-3.csv <<'EOF'
import csv, sys
def rows(path):
    with open(path) as f:
        return {(r["subsystem"], int(r["mode"])): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}
t1 = rows(sys.argv[1])
bad = []
for path, delta in ((sys.argv[2], 0.0), (sys.argv[3], 1e-3)):
    sp = rows(path)
    for (sub, n), r in t1.items():
        a11, a12, a22, f = (float(r[k]) for k in ("a11", "a12", "a22", "freq_hz"))
        if sub == "disc" and a12 == 0 and a11 > 0 and a22 > 0:
            c, s = sp.get(("disc", n)), sp.get(("disc", 100 + n))
            if not c or not s:
                bad.append(f"{path}: disc {n} not split"); continue
            if float(c["a11"]) != a11 or float(s["a22"]) != a22 or float(c["a22"]) or float(s["a11"]) or float(c["a12"]) or float(s["a12"]):
                bad.append(f"{path}: disc {n}'s halves do not sum to the row or are not rank one")
            if abs(float(c["freq_hz"]) - f * (1 - delta)) > 1e-9 * f or abs(float(s["freq_hz"]) - f * (1 + delta)) > 1e-9 * f:
                bad.append(f"{path}: disc {n}'s halves not at f (1 -+ {delta})")
        elif sp.get((sub, n), {}).get("a11") != r["a11"]:
            bad.append(f"{path}: {sub} {n} changed")
print(" ".join(bad))
EOF
)
report "the split tables: halves sum to the rows, rank one, at f (1 -+ delta)" "$p"

# the table split at the rows' frequency: the same p_E1, solved from the expanded coefficients
E1=(--function E1 --kn 2e6 --epsN0 10 --reduced-poles)
"$FIV" roots "${E1[@]}" --method aberth > printed.csv 2>/dev/null
"$FIV" roots --model S/doublets_split_exact.csv "${E1[@]}" --method aberth > split.csv 2>/dev/null
p=$(python3 - printed.csv split.csv <<'EOF'
import csv, sys
def discs(path):
    return [(complex(float(r["re"]), float(r["im"])), float(r["radius"])) for r in csv.DictReader(open(path))]
a, b = discs(sys.argv[1]), discs(sys.argv[2])
bad = [] if len(a) == len(b) and a else [f"{len(a)} roots against {len(b)}"]
for z, r in a:
    if not any(abs(z - w) <= r + q for w, q in b):
        bad.append(f"{z} of Table 1 in no disc of the split table")
print(" ".join(bad[:3]))
EOF
)
report "split at the rows' frequency: p_E1's roots are Table 1's (expanded coefficients)" "$p"

# single-mode p_E1 of a disc row: 5 roots as printed, 3 for each half
p=""
for n in 3 5 12; do
    k=$("$FIV" roots --modes disc$n "${E1[@]}" 2>/dev/null | tail -n +2 | wc -l)
    [ "$k" -eq 5 ] || p+=" disc$n as printed: $k roots;"
    for h in $n $((100 + n)); do
        k=$("$FIV" roots --model S/doublets_split_exact.csv --modes disc$h "${E1[@]}" 2>/dev/null | tail -n +2 | wc -l)
        [ "$k" -eq 3 ] || p+=" half disc$h: $k roots;"
    done
done
grep -q "has 3 roots for 0 of 11 disc doublet rows as printed, and for both halves of 11 of them" $R || p+=" the report's counts;"
report "single-mode p_E1: 5 roots for a disc row, 3 for each half, as the report says" "$p"

# ---- E2's reduced models -------------------------------------------------------------------------------
sel=$(awk -F, '$1 == 1000 && $2 == "D" { gsub(";", ",", $3); print $3 }' S/e2_reduced_scan.csv)
"$FIV" reduce --freq 1000 --function E2 --epsN0 10 --no-roots >/dev/null 2>red.err
p=""
got=$(sed -n 's/^fiv reduce: selected: \([^ ]*\).*/\1/p' red.err)
[ -n "$sel" ] && [ "$got" = "$sel" ] || p+=" scan '$sel', fiv reduce '$got';"
"$FIV" roots --function E2 --epsN0 10 > g.csv 2>/dev/null
"$FIV" roots --modes "$sel" --function E2 --epsN0 10 > l.csv 2>/dev/null
p+=$(python3 - g.csv l.csv S/e2_reduced_scan.csv <<'EOF'
import csv, sys, statistics
g = [complex(float(r["re"]), float(r["im"])) for r in csv.DictReader(open(sys.argv[1]))]
l = [complex(float(r["re"]), float(r["im"])) for r in csv.DictReader(open(sys.argv[2]))]
row = [r for r in csv.DictReader(open(sys.argv[3])) if r["freq_hz"] == "1000" and r["measure"] == "D"][0]
lo, hi = float(row["band_lo_hz"]), float(row["band_hi_hz"])
import math
d = []
for z in l:
    f = z.imag / (2 * math.pi)
    if z.imag < 0 or f < lo or f > hi: continue
    w = min((w for w in g if w.imag >= 0), key=lambda w: abs(z - w))
    d.append(abs(z - w) / abs(w))
med = statistics.median(d) if d else float("nan")
want = float(row["local_median"])
ok = len(d) == int(row["local_roots"]) and abs(med - want) <= 1e-6 * max(abs(want), 1e-12) + 1e-12
print("" if ok else f" median {med:.6g} over {len(d)} roots, the scan says {want:.6g} over {row['local_roots']}")
EOF
)
report "E2 at 1 kHz: the scan's selection and median distance are fiv reduce's and fiv roots'" "$p"

# ---- eq. 16 against eq. 15 -----------------------------------------------------------------------------
fd=$(awk -F, '$2 == "0.005" && $3 == "clockwise" && $4 > 0 { print $1; exit }' S/eq16_differences.csv)
fs=$(awk -F, '$2 == "0.005" && $3 == "clockwise" && $4 == 0 && $1 > 1000 { print $1; exit }' S/eq16_differences.csv)
p=""
if [ -z "$fd" ] || [ -z "$fs" ]; then p=" no frequency with (or without) a difference in the CSV"; else
    for f in $fd $fs; do
        a=$("$FIV" reduce --freq "$f" --measure D --no-roots 2>&1 >/dev/null | sed -n 's/^fiv reduce: selected: \([^ ]*\).*/\1/p')
        b=$("$FIV" reduce --freq "$f" --measure damped --no-roots 2>&1 >/dev/null | sed -n 's/^fiv reduce: selected: \([^ ]*\).*/\1/p')
        if [ "$f" = "$fd" ] && [ "$a" = "$b" ]; then p+=" at $f Hz the CSV says they differ, fiv reduce: $a;"; fi
        if [ "$f" = "$fs" ] && [ "$a" != "$b" ]; then p+=" at $f Hz the CSV says they agree, fiv reduce: $a / $b;"; fi
    done
fi
report "eq. 16: the scan's differences are fiv reduce's (at $fd Hz and $fs Hz)" "$p"

# ---- the report: every new part is there, with a claims row ----------------------------------------------
p=""
for h in "## E2: root loci" "## The damped significance" "## Mode sets the paper" "## Contact stiffness and velocity" \
    "## Table 1's disc rows as doublets"; do grep -q "^$h" $R || p+=" no '$h';"; done
for c in "Reduced E2 models at every" "Eq. 16: the damped" "Single-mode models for every mode" "Section 4.1: adding disc 5" \
    "Section 7: with kn and epsN0" "Section 3: the wider-band" "Eq. 17: its premise" "Section 4.3: single-mode p_E1"; do grep -q "^| $c" $R || p+=" no claims row '$c';"; done
report "the parts and their claims rows are in the report" "$p"
finish
