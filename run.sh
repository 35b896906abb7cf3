#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job: the paper's whole study of the embedded Table 1 model with certified roots, written to
# out/ (out/report.md with its charts and the CSV they were drawn from). Installs what is missing first.
set -euo pipefail
cd "$(dirname "$0")"
source tools/deps.sh
fiv_install_deps
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=OFF -DFIV_SANITIZE=OFF >/dev/null
cmake --build build -j"$(nproc)" --target fiv fiv_python >/dev/null # the program, and the Python module into build/python
mkdir -p out
build/fiv study --out out
echo "fiv: wrote out/report.md (the study), its charts (out/*.png, out/*.svg) and their data (out/*.csv)"
