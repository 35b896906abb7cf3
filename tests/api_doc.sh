#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The C API reference (doc/Doxyfile, the README's `doxygen doc/Doxyfile`): built into a temporary folder,
# it must document every public function of include/fiv.h and include/fiv/*.h (doxygen's
# WARN_IF_UNDOCUMENTED names each function without a comment: one such warning fails), give no other
# warning than "is not documented" (a broken comment, an unbalanced group of doc/doxygen_filter.awk), and
# hold every function the headers declare (so that a declaration doxygen could not parse, and therefore
# does not warn about, still fails) with the comment above it as its text.
#
# Usage (ctest): bash tests/api_doc.sh FIV_SOURCE_DIR   (exit 77: skipped)
set -u
SRC=${1:-}
if [ -z "$SRC" ] || [ ! -f "$SRC/doc/Doxyfile" ]; then
    echo "api_doc: fiv's source folder '$SRC' not given; skipping" >&2
    exit 77
fi
if ! command -v doxygen >/dev/null; then
    echo "api_doc: doxygen not installed (tools/deps.sh installs it); skipping" >&2
    exit 77
fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_api_doc.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
source "$SRC/tests/util/cli_lib.sh"

(cd "$SRC" && { cat doc/Doxyfile; echo "OUTPUT_DIRECTORY = $T/api"; } | doxygen - >"$T/doxygen.out" 2>"$T/warnings")
rc=$?
p=""
[ $rc -eq 0 ] || p+=" doxygen exit $rc: $(head -c 300 "$T/warnings");"
[ -f "$T/api/html/index.html" ] || p+=" no html/index.html;"
report "doxygen doc/Doxyfile builds the reference" "$p"

p=""
while IFS= read -r w; do
    p+=" ${w#"$SRC"/};"
done < <(grep 'warning: Member .*(function) .*is not documented' "$T/warnings")
report "every public function is documented" "$p"

p=""
while IFS= read -r w; do
    p+=" ${w#"$SRC"/};"
done < <(grep 'warning:' "$T/warnings" | grep -v 'is not documented\.$')
report "no doxygen warning but undocumented types and fields" "$p"

# every function declared at the start of a line of a header (its name followed by "(") is in the
# reference, and a documented one carries its comment: fiv_table_parse's is checked word for word
p=""
names=$(cat "$SRC"/include/fiv.h "$SRC"/include/fiv/*.h |
    grep -oE '^[a-z][a-z_0-9 ]*[ *]+\**(fiv_[a-z0-9_]+)\(' | grep -oE 'fiv_[a-z0-9_]+\($' | tr -d '(' | sort -u)
n=0
for f in $names; do
    n=$((n + 1))
    grep -q "$f" "$T"/api/html/*_8h.html 2>/dev/null || p+=" $f not in the reference;"
done
[ "$n" -ge 100 ] || p+=" only $n functions found in the headers;"
grep -q 'Parses a modal CSV held in memory' "$T/api/html/model_8h.html" 2>/dev/null ||
    p+=" fiv_table_parse's comment is not its documentation (doc/doxygen_filter.awk not applied?);"
report "the reference holds every declared function ($n) with its comment" "$p"
finish
