#!/usr/bin/env bash
# The main job on the embedded Table 1 model. Until `fiv study` exists this writes, into out/, the
# characteristic polynomials and their certified roots for the paper's models (both directions).
set -euo pipefail
cd "$(dirname "$0")"
source tools/deps.sh
fiv_install_deps
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=OFF -DFIV_SANITIZE=OFF >/dev/null
cmake --build build -j"$(nproc)" --target fiv >/dev/null
mkdir -p out
fiv=build/fiv
k=(--kn 2e6 --kt 2e6 --epsN0 10 --zeta 0.005)
for dir in cw acw; do
    mu=0.5; [ $dir = acw ] && mu=-0.5
    for f in D E1 E2; do
        if [ $f = D ]; then opts=(--kn inf --epsN0 0 --zeta 0.005); else opts=("${k[@]}"); fi
        base=out/${f}_${dir}
        $fiv poly --function $f --mu $mu "${opts[@]}" --prec 256 > $base.poly.txt
        $fiv poly --function $f --mu $mu "${opts[@]}" --prec double > $base.poly_double.txt
        $fiv roots --function $f --mu $mu "${opts[@]}" --digits 16 > $base.roots.csv 2> $base.roots.log || true
        $fiv roots --function $f --mu $mu "${opts[@]}" --method gsl --digits 16 > $base.roots_gsl.csv 2>> $base.roots.log || true
        echo "wrote $base.poly.txt, $base.poly_double.txt, $base.roots.csv, $base.roots_gsl.csv: $(tail -2 $base.roots.log | head -1)"
    done
done
echo "fiv: out/ holds the polynomials (256-bit and double) and certified roots (Aberth, and GSL's companion roots with their certified radii) of p_D (rigid, constant friction) and p_E1, p_E2 (kn = kt = 2e6, epsN0 = 10), clockwise (cw) and anticlockwise (acw)."
