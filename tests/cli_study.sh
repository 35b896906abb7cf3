#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fiv study (issue 16): the report has every figure of the paper the model can produce, each chart it
# links exists, the claims table's verdict counts add up, the central question has one row per physical
# root sorted by frequency, the joint cloud's anticlockwise instability near 3.2 kHz is found and the
# undamped clockwise three-mode roots are marginal, not unstable; --model runs the generic parts and says
# which checks do not apply; bad study options are refused with one line. Coarse clouds (--samples 3)
# keep it quick. Also: fiv poly --function E1 --epsN0 0 says it writes p_D.
# Usage (ctest): bash tests/cli_study.sh PATH_TO_FIV SHARED_DIR
set -u
FIV=${1:-}
if [ -z "$FIV" ] || [ ! -x "$FIV" ]; then echo "cli_study: no fiv; skipping" >&2; exit 77; fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_study.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
pass=0 fail=0
check() { if eval "$2"; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1"; fi; }

"$FIV" study --samples 3 --out S > out 2> err
rc=$?
R=S/report.md
check "study exits 0 (got $rc), nothing on stdout" '[ $rc -eq 0 ] && [ ! -s out ] && [ -s $R ]'
# progress lines are for a terminal; redirected, stderr keeps the one summary line
check "no progress lines on a redirected stderr ($(wc -l < err) lines)" '[ "$(wc -l < err)" -le 1 ] && ! grep -q "nominal roots" err'
missing=""
for f in 2a 2b 3a 3b 4a 4b 5a 5b 6a 6b 7a 7b 8a 8b 9a 9b 10a 10b 11a 11b 12a 12b 13a 13b 14a 14b 15a 15b 16a 16b \
    17 18a 18b 19 20a 20b 21a 21b; do
    grep -q "Fig\. $f[:( ]" $R || missing="$missing $f"
done
check "every figure 2-21 has its section or caption (missing:${missing:- none})" '[ -z "$missing" ]'
# every image and data file the report links is in the folder
absent=$(grep -o '](\([A-Za-z0-9_.]*\))' $R | sed 's/^](//; s/)$//' | sort -u | while read -r f; do [ -s "S/$f" ] || echo "$f"; done)
check "every linked chart and CSV exists (absent: ${absent:-none})" '[ -z "$absent" ]'
check "every chart caption names a paper figure or section" \
    '! grep "^!\[" $R | grep -v "^!\[\(Fig\. [0-9]\|3 kHz\|Section [0-9]\)" | grep -q .'
check "no NaN or infinite number printed" '! grep -qiE "(^|[^a-z])nan([^a-z]|$)|[+-]inf " $R'
# claims: the counts line adds up to the rows, and each row has a verdict
rows=$(sed -n '/^## The paper.s claims/,/^## Time/p' $R | sed 's/\\|//g' | grep -c '^| [^c-][^|]* |.*| \(reproduced\|\*\*partly reproduced\*\*\|\*\*not reproduced\*\*\|not applicable\) |$')
counts=$(grep -o '[0-9]* claims: [0-9]* reproduced, [0-9]* partly, [0-9]* not reproduced, [0-9]* not applicable' $R)
sum=$(echo "$counts" | awk '{ print $3 + $5 + $7 + $10 }')
total=$(echo "$counts" | awk '{ print $1 }')
check "claims table: $rows rows with a verdict, counts '$counts'" '[ -n "$counts" ] && [ "$rows" -eq "$total" ] && [ "$sum" -eq "$total" ] && [ "$total" -ge 40 ]'
# a cell's own bars are escaped: every row of the claims table has exactly four cells
bad_rows=$(sed -n '/^## The paper.s claims/,/^## Time/p' $R | grep '^| ' | sed 's/\\|//g' | awk -F'|' 'NF != 6' | wc -l)
check "claims table: every row has four cells ($bad_rows rows do not)" '[ "$bad_rows" -eq 0 ]'
for claim in "Fig. 6b" "Fig. 8b" "Section 4.2: single-mode" "Fig. 12b" "Fig. 13a" "Fig. 14:" "Fig. 15b" "Section 5: consecutive" \
    "Fig. 16:" "larger coefficient noise" "first-order analysis" "Section 6" "Fig. 19: pin 3 is essential" "Fig. 20a" \
    "Fig. 20b" "Fig. 21b: the 11.5 kHz" "two-mode models are unreliable" "Single-mode models"; do
    check "claims row: $claim" 'grep -q "^| $claim" $R || grep -q "^| [^|]*$claim" $R'
done
# the joint cloud finds the anticlockwise instability near 3.2 kHz (proven unstable grid points)
check "the joint cloud's anticlockwise instability near 3 kHz is found" \
    'grep "^| Global p_D anticlockwise: instability near 3 kHz" $R | grep -q "proven unstable at [1-9][0-9]* of 9 grid points in 2.5-4 kHz.*| reproduced |$"'
# undamped, symmetric: the clockwise three-mode roots are proven on the axis, marginal, never unstable
check "three modes undamped clockwise: 0 unstable, marginal" \
    'grep "^- Fig. 8a.s three modes" $R | grep -q "(fiv.s own check, not a statement of the paper).*clockwise 0 unstable, 2 marginal"'
# the central question: one row per physical root (33 for p_E1 of 16 modes), sorted by frequency
cq=$(sed -n '/^| frequency (Hz) | growth/,/^$/p' $R | tail -n +3 | grep '^|')
check "central question: 33 rows (got $(echo "$cq" | grep -c .))" '[ "$(echo "$cq" | grep -c .)" -eq 33 ]'
check "central question: sorted by frequency" \
    'echo "$cq" | awk -F"|" "{ f = \$2 + 0; if (NR > 1 && f < last) bad++; last = f } END { exit bad > 0 }"'
C=S/central_question.csv
check "central_question.csv: the columns asked" \
    '[ "$(head -1 $C)" = "freq_hz,growth,radius,digits,cond_monomial,cond_modal,pole_factor,nearest_pole,numerical_spread,double_pipeline_error,physical_spread,stability,flips_under_rounding,zeta_boundary,verdict" ]'
check "central_question.csv: 33 rows sorted by frequency, each a certified root (a finite radius)" \
    '[ "$(tail -n +2 $C | wc -l)" -eq 33 ] && tail -n +2 $C | awk -F, "{ if (NR > 1 && \$1 + 0 < last) bad++; last = \$1 + 0; if (!(\$3 + 0 < 1e-3)) bad++ } END { exit bad > 0 }"'
check "central_question.csv: disc 9's pole (8697.89 Hz) is the one pole factor" \
    '[ "$(tail -n +2 $C | awk -F, "\$7 == \"yes\"" | wc -l)" -eq 1 ] && tail -n +2 $C | awk -F, "\$7 == \"yes\"" | grep -q "^8\.69789[0-9]*e+03,.*,disc9,.*,pole factor$"'
# the rule, read back from the printed numbers: robust means neither spread nor error reaches a tenth of the margin
check "central_question.csv: every verdict one of the five words; robust rows small against their margin" \
    'tail -n +2 $C | awk -F, "{ v = \$15; g = \$2 < 0 ? -\$2 : \$2; if (v != \"robust\" && v != \"pole factor\" && v != \"blurred by double precision\" && v != \"physically sensitive\" && v != \"stability changes under rounding\") bad++; if (v == \"robust\" && (\$9 >= 0.1 * g || \$10 >= 0.1 * g || \$11 >= 0.1 * g)) bad++ } END { exit bad > 0 }"'
check "central_question.csv: blurred rows have a 2^-53 spread or pipeline error above their robust neighbours; 11571 Hz blurred" \
    'tail -n +2 $C | grep "^1\.15708[0-9]*e+04" | grep -q ",blurred by double precision$" && ! tail -n +2 $C | grep "^5\.3799[0-9]*e+03" | grep -q ",blurred"'
check "central_question.csv: no stability flips under 2^-53 at zeta 0.005; stability read from growth and radius" \
    'tail -n +2 $C | awk -F, "{ if (\$13 != \"no\") bad++; if ((\$2 + \$3 < 0) != (\$12 == \"stable\")) bad++ } END { exit bad > 0 }"'
check "central question table: says every row is a root of the exact model" \
    'grep -q "^Every row is a certified root of the exact model" $R'
# "The answer": first, at most 15 lines, each linking a section that exists; its claim counts are the table's
ans=$(sed -n '/^## The answer/,/^<a id/p' $R | grep '^- ')
check "the answer: before section 1, 1 to 15 lines" \
    '[ "$(grep -n "^## The answer" $R | cut -d: -f1)" -lt "$(grep -n "^## 1\." $R | cut -d: -f1)" ] && [ "$(echo "$ans" | grep -c .)" -ge 5 ] && [ "$(echo "$ans" | grep -c .)" -le 15 ]'
check "the answer: every line links to an anchor of the report" \
    '! echo "$ans" | while read -r line; do a=$(echo "$line" | grep -o "(#[a-z]*)" | tr -d "(#)" | head -1); [ -n "$a" ] && grep -q "<a id=\"$a\"></a>" $R || echo bad; done | grep -q bad'
tc=$(grep -o '[0-9]* claims: [0-9]* reproduced, [0-9]* partly, [0-9]* not reproduced' $R | head -1 | awk '{print $1, $3, $5, $7}')
ac=$(echo "$ans" | grep -o 'of [0-9]* claims, [0-9]* reproduced, [0-9]* partly, [0-9]* not reproduced' | awk '{print $2, $4, $6, $8}')
check "the answer: the claims counts are the table's ($ac against $tc)" '[ -n "$tc" ] && [ "$tc" = "$ac" ]'
check "the answer: each damping-dependent line states its zeta" \
    'echo "$ans" | grep "11.5 kHz" | grep -q "zeta" && echo "$ans" | grep "3 kHz" | grep -q "zeta in \[\|zeta <" && echo "$ans" | grep -q "^- p_D .* zeta"'
# section 5b: the rebuilt double pipeline, three runs; a row "the wrong stability" has growths of opposite signs
pl=$(sed -n '/^## 5b\./,/^<a id="reduction"/p' $R)
check "5b: three runs judged, the undamped one with a false instability in 11-12 kHz and the exact +1.37 1/s at 11154.07 Hz" \
    '[ "$(echo "$pl" | grep -c "wrong by the rule of section 5")" -eq 3 ] && echo "$pl" | grep "wrong by the rule" | tail -1 | grep -q "reports 1 unstable roots in 11-12 kHz (1 of them stable in the exact model); the exact model.s least damped root in 11-12 kHz: +1.37[0-9]* 1/s at 11154.07 Hz"'
check "5b: every 'the wrong stability' row has certified and pipeline growths of opposite signs" \
    '[ "$(echo "$pl" | grep -c "| the wrong stability |$")" -ge 1 ] && echo "$pl" | grep "| the wrong stability |$" | awk -F"|" "{ if ((\$3 > 0) == (\$4 > 0)) bad++ } END { exit bad > 0 }"'
# the 11 kHz local model is unstable at the nominal point where the global model is stable: not "reproduced"
check "Fig. 19: the nominal local instability at 11.5 kHz, absent from the global model, is counted" \
    'grep "^| Fig. 19: local pin3,pin4" $R | grep -q "at the nominal point the two differ: global .*(stable), local +58[0-9.]* 1/s at 1152[0-9] Hz (unstable); over the damping: .* | \*\*partly reproduced\*\* |$"'
check "Fig. 21b: the certified global roots near 11.5 kHz are stable at zeta 0.005, the 11154 Hz root unstable below zeta 1.96e-5" \
    'grep "^| Fig. 21b: the 11.5 kHz" $R | grep -q "11561.7 Hz -366 1/s (stable) 11570.9 Hz -364 1/s (stable); over the damping: .* at 11153.9[0-9] Hz, unstable for zeta < 1.95[0-9]*e-05, stable above .* | reproduced |"'

# Fig. 5's crosses are the paper's: the roots of p_D at the same modes and contact (epsN0 -> 0), each one
# an independent fiv roots root of D (modes below 5 kHz, kn = kt = 2e6) within 1e-8 relative, and drawn
for d in "a cw 0.5" "b acw -0.5"; do
    read -r ab dn dmu <<< "$d" # check() has its own $1 and $2
    P=S/fig05${ab}_locus_eps_E1_${dn}_points.csv
    "$FIV" roots --function D --fmax 5000 --mu $dmu --kn 2e6 --zeta 0.005 --positive 2> /dev/null | tail -n +2 | cut -d, -f5,6 > D$ab.csv
    far=$(grep '^D,' $P | cut -d, -f2,3 | awk -F, '$1 > 0' | while IFS=, read -r f g; do
        awk -F, -v f="$f" -v g="$g" 'BEGIN { b = 1e300 } { d = sqrt(($1 - f)^2 + ($2 - g)^2) / sqrt($1^2 + $2^2); if (d < b) b = d } END { if (b > 1e-8) print f }' D$ab.csv; done)
    check "Fig. 5$ab: $(grep -c '^D,' $P) crosses, each a root of p_D (far: ${far:-none}), as many as fiv roots gives" \
        '[ -z "$far" ] && [ "$(grep "^D," $P | awk -F, "\$2 > 0" | wc -l)" -eq "$(wc -l < D$ab.csv)" ] && [ -s D$ab.csv ] &&
         grep -q "strcol(1) eq .D. ? \$2 : 1/0):3 with points pt 2 .*title .roots of p_D (epsN0 -> 0)." S/fig05${ab}_locus_eps_E1_${dn}.gp &&
         grep "^!\[Fig. 5$ab" $R | grep -q "crosses: the roots of p_D at the same modes and contact"'
done

# local-model claims state the damping their nominal stability holds over: every claims row of a local
# model says "holds for zeta in [a, b]" or "at zeta = 0.005 only"; where an end is a crossing (a > 1e-5,
# b < 0.02) fiv roots agrees: the number of unstable roots of the global and the local model at a and b
# is the one at 0.005, and just outside the end (0.5 %) one of them differs
lrows=$(sed -n '/^## The paper.s claims/,/^## Time/p' $R | grep '^| [^|]*: local ')
check "every local-model claims row states its zeta interval ($(echo "$lrows" | grep -c .) rows)" \
    '[ "$(echo "$lrows" | grep -c .)" -ge 20 ] && ! echo "$lrows" | grep -v "holds for zeta in \[[0-9.e+-]*, [0-9.e+-]*\]\|at zeta = 0.005 only" | grep -q .'
nunst() { # FUNCTION MU KN EPS ZETA [MODES]: the number of roots fiv roots proves unstable
    "$FIV" roots --function "$1" --mu "$2" --kn "$3" --epsN0 "$4" --zeta "$5" ${6:+--modes "$6"} --digits 10 --positive 2> /dev/null |
        awk -F, 'NR > 1 && $12 == "unstable"' | wc -l
}
bad_ends=""
ends=0
while IFS= read -r row; do
    name=$(echo "$row" | cut -d'|' -f2)
    modes=$(echo "$name" | sed 's/.*: local \([^ ]*\), .*/\1/')
    fn=$(echo "$name" | sed 's/.*(p_\([A-Z0-9]*\),.*/\1/')
    mu=0.5; echo "$name" | grep -q anticlockwise && mu=-0.5
    kn=inf; echo "$name" | grep -q "kn = kt = " && kn=$(echo "$name" | sed 's/.*kn = kt = \([0-9e.+-]*\) N\/m.*/\1/')
    eps=0; echo "$name" | grep -q "epsN0 = " && eps=$(echo "$name" | sed 's/.*epsN0 = \([0-9e.+-]*\) N s\/m.*/\1/')
    iv=$(echo "$row" | grep -o "holds for zeta in \[[^]]*\]" | head -1 | tr -d '[],' | awk '{ print $5, $6 }')
    [ -n "$iv" ] || continue
    read -r a b <<< "$iv"
    g0=$(nunst "$fn" $mu $kn $eps 0.005); l0=$(nunst "$fn" $mu $kn $eps 0.005 "$modes")
    for end in "$a lo" "$b hi"; do
        read -r z side <<< "$end"
        if [ "$side" = lo ]; then awk -v z="$z" 'BEGIN { exit !(z > 1e-5) }' || continue; out=$(awk -v z="$z" 'BEGIN { printf "%.6g", z * 0.995 }')
        else awk -v z="$z" 'BEGIN { exit !(z < 0.02) }' || continue; out=$(awk -v z="$z" 'BEGIN { printf "%.6g", z * 1.005 }'); fi
        ends=$((ends + 1))
        gi=$(nunst "$fn" $mu $kn $eps "$z"); li=$(nunst "$fn" $mu $kn $eps "$z" "$modes")
        go=$(nunst "$fn" $mu $kn $eps "$out"); lo_=$(nunst "$fn" $mu $kn $eps "$out" "$modes")
        if [ "$gi $li" != "$g0 $l0" ] || [ "$go $lo_" = "$g0 $l0" ]; then bad_ends="$bad_ends ${name%%:*}@$z($g0 $l0/$gi $li/$go $lo_)"; fi
    done
done <<< "$lrows"
check "the intervals' crossing ends ($ends) agree with fiv roots just inside and just outside (bad:${bad_ends:- none})" \
    '[ "$ends" -ge 5 ] && [ -z "$bad_ends" ]'

# every locus chart draws its proven-unstable roots (red filled points from its own CSV's unstable rows:
# growth > radius); Figs. 3b, 4b and 5a have some below 5 kHz
nogp=""; for gp in S/fig0[345]*_locus_*.gp S/e2_locus_*.gp S/wide_locus_*.gp; do
    b=$(basename "$gp" .gp)
    [ "$(grep -c "'\./$b\.csv' skip 1 using (strcol(9) eq 'unstable' ? \$7 : 1/0):8 with points pt 7 .*title 'proven unstable" "$gp")" -ge 2 ] || nogp="$nogp $b"
done
check "every locus chart marks its proven-unstable roots (missing:${nogp:- none})" '[ -z "$nogp" ]'
check "Figs. 3b, 4b, 5a: unstable rows below 5 kHz to mark, each with growth > radius" \
    '! for b in fig03b_locus_kn_acw fig04b_locus_kn_E1_acw fig05a_locus_eps_E1_cw; do awk -F, "NR > 1 && \$9 == \"unstable\" && \$7 > 0 && \$7 < 5000 { n++; if (!(\$8 > \$5)) bad++ } END { exit !(n > 0 && !bad) }" S/$b.csv || echo bad; done | grep -q bad'

# Fig. 15b's row: the global p_D (rigid, anticlockwise) keeps its number of unstable roots at its interval's ends
iv15=$(grep "^| Fig. 15b: consecutive" $R | grep -o "global model.s stability at the nominal mu holds for zeta in \[[^]]*\]" | grep -o "\[.*\]" | tr -d '[],')
read -r a15 b15 <<< "$iv15"
check "Fig. 15b: the global model's zeta interval [$a15, $b15] keeps its unstable count (fiv roots at both ends and 0.005)" \
    '[ -n "$b15" ] && [ "$(nunst D -0.5 inf 0 "$a15")" = "$(nunst D -0.5 inf 0 0.005)" ] && [ "$(nunst D -0.5 inf 0 "$b15")" = "$(nunst D -0.5 inf 0 0.005)" ]'

# every claims row with a verdict states the damping it holds over: its own zeta interval or bracket,
# "at zeta = 0.005 only", or (read from the table alone) "does not depend on the damping"
undated=$(sed -n '/^## The paper.s claims/,/^## Time/p' $R | grep '^| ' | tail -n +3 | grep -v '| not applicable |$' | grep -v 'zeta\|does not depend on the damping' | cut -d'|' -f2)
check "every claims row states its damping (without: ${undated:-none})" '[ -z "$undated" ]'
check "eq. 17's premise, read from the table, does not depend on the damping" \
    'grep "^| Eq. 17: its premise" $R | grep -q "does not depend on the damping" && ! grep "^| Eq. 17: its premise" $R | grep -q "at zeta = 0.005 only"'

# --model: the generic parts run, the paper's mode-by-mode checks are marked not applicable
grep -v '^#' "$(dirname "$FIV")/../data/butlin_woodhouse_table1.csv" 2>/dev/null |
    awk -F, 'NR == 1 || ($1 == "disc" && $2 >= 3 && $2 <= 6) || ($1 == "pin" && $2 == 3)' > mini.csv
[ -s mini.csv ] && [ "$(wc -l < mini.csv)" -eq 6 ] || printf 'subsystem,mode,freq_hz,a11,a12,a22\ndisc,3,1002,2.17,0,0.01\ndisc,4,2083,2.20,0,0.14\npin,3,2656,5.72,16.89,49.85\ndisc,5,3573,2.21,0,0.25\ndisc,6,5380,2.14,0,0.37\n' > mini.csv
"$FIV" study --model mini.csv --samples 3 --out M > out 2> err
rc=$?
check "--model: exit 0 (got $rc)" '[ $rc -eq 0 ] && [ -s M/report.md ]'
check "--model: the report says it is not Table 1 and which checks do not apply" \
    'grep -q "^\*\*Not Table 1.\*\*" M/report.md && grep -q "| not applicable |$" M/report.md'
check "--model: the generic parts ran (Fig. 2, the loci, Fig. 17, Fig. 20)" \
    'grep -q "Fig. 2a" M/report.md && grep -q "Fig. 3b" M/report.md && grep -q "^| Fig. 17: coefficient noise" M/report.md && grep -q "Fig. 20a" M/report.md'

# bad study options: one line, exit 2, no folder
for bad in "--kt 1e6" "--function E1" "--samples 1" "--samples x" "--mu 0" "--kn inf" "--epsN0 0" "--bogus"; do
    # shellcheck disable=SC2086
    "$FIV" study $bad --out B > out 2> err
    rc=$?
    check "study $bad: exit 2 with one line, no folder (got $rc)" '[ $rc -eq 2 ] && [ "$(wc -l < err)" -eq 1 ] && [ ! -e B ]'
done

# fiv poly --function E1 --epsN0 0 writes p_D and says so (degree 2N - 2 with rigid contact)
"$FIV" poly --function E1 --epsN0 0 > p.coef 2> err
check "poly E1 with epsN0 = 0: the header says p_D is written, degree 30" \
    'head -1 p.coef | grep -q "^# fiv poly: p_D(s) = D(s) P(s),.*--function E1 with epsN0 = 0: E1 = D, so p_D is written" && grep -q "^# degree: 30 " p.coef'
"$FIV" poly --function E1 --epsN0 10 --kn 2e6 --modes pin3 > p.coef 2> err
check "poly E1 with epsN0 > 0: the header says E1 P^2" 'head -1 p.coef | grep -q "^# fiv poly: p_E1(s) = E1(s) P(s)^2, "'

# a table with its own zeta column: the header and the damping section say so; a locus swept in mu is
# not titled with the model's own mu
printf 'subsystem,mode,freq_hz,a11,a12,a22,zeta\npin,3,2656,5.72,16.89,49.85,0.001\ndisc,4,2083,2.20,0,0.14,0.002\n' > Z.csv
"$FIV" study --model Z.csv --samples 3 --out ZS > /dev/null 2> err
check "--model with a zeta column: the header names it, the damping section says every row is the same model" \
    'grep -q "the table.s own zeta column for 2 of its 2 modes" ZS/report.md && grep -q "Every mode has its own, so every row is the same model" ZS/report.md'
"$FIV" locus --model Z.csv --sweep mu=-1:1:41 --out ZL > /dev/null 2> err
check "locus over mu: the title names the sweep's directions, not the model's mu" \
    'grep -q "set title \"Root loci of D as mu goes -1 to 1, anticlockwise (mu < 0) to clockwise (mu > 0)\"" ZL/locus.gp && grep -q "ambiguous steps (where a root could not be followed" err'
# the chart clips the real roots' growth (+2e6 1/s): it says so on the chart, with the paths' largest growth
gmax=$(tail -n +2 ZL/locus_paths.csv | awk -F, 'BEGIN { m = 0 } $2 + 0 > m { m = $2 + 0 } END { printf "%.4g", m }')
check "locus chart: the unstable points above its range are counted on it, up to the paths' largest growth ($gmax)" \
    'grep -q "set label 1 \"[0-9]* unstable points above the chart, up to +$gmax 1/s" ZL/locus.gp'

# every quotation of the paper is the paper's own words (the paper's text in the shared folder)
PAPER=$(ls "${2:-/nonexistent}"/seed/*.txt 2>/dev/null | head -1)
if [ -n "$PAPER" ] && command -v python3 > /dev/null; then
    check "every quotation is in the paper ($(python3 "$(dirname "$0")/util/quotes_in_paper.py" $R "$PAPER" | tail -1))" \
        'python3 "$(dirname "$0")/util/quotes_in_paper.py" $R "$PAPER" > /dev/null'
fi

# The answer's damping lines come from certified crossings: for p_E1 with the finite contact (Table 1,
# kn = kt = 2e6, epsN0 = 10), each direction's "none for zeta in [X, 0.02]" holds at X and at 0.02 by an
# independent fiv roots, and some root is unstable a little below X (the last change is bracketed below X)
line=$(grep -m1 '^- p_E1 (finite contact)' $R)
ans_ok=1
for dir in clockwise anticlockwise; do
    mu=0.5
    [ $dir = anticlockwise ] && mu=-0.5
    x=$(echo "$line" | sed -E "s/.* $dir unstable at zeta 0 \([^)]*\), none for zeta in \[([0-9.e-]+), 0\.02\].*/\1/")
    case $x in [0-9]*) ;; *) ans_ok=0; echo "  the answer's $dir line has no certified interval"; continue ;; esac
    below=$(awk -v x="$x" 'BEGIN { printf "%.6g", x * 0.98 }')
    for z in "$x" 0.02 "$below"; do
        n=$("$FIV" roots --function E1 --kn 2e6 --epsN0 10 --mu $mu --zeta "$z" 2>/dev/null | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "stability") c = i } NR > 1 && $c == "unstable" { n++ } END { print n + 0 }')
        if [ "$z" = "$below" ]; then [ "$n" -gt 0 ] || { ans_ok=0; echo "  $dir: no unstable root at zeta $z, below the printed $x"; }
        else [ "$n" -eq 0 ] || { ans_ok=0; echo "  $dir: $n unstable roots at zeta $z, inside the printed [$x, 0.02]"; }; fi
    done
done
check "the answer's damping intervals (p_E1, finite contact) hold at their ends and fail just below" '[ $ans_ok -eq 1 ]'

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
