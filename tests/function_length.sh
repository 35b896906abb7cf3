#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# No library function over 120 lines: every function body in the library's layer folders (src/core ...
# src/sweep, src/plain), from the line that opens it at column 0 to its closing brace at column 0, counted with
# its signature. Prints each one over the limit (file:line name length) and fails when there is one.
#     tests/function_length.sh [SRC_DIR [LIMIT]]
set -u
src=${1:-"$(cd "$(dirname "$0")/.." && pwd)"}
limit=${2:-120}
layers="core model poly eval engine certify solve experiments sweep plain"
files=()
for l in $layers; do
    for f in "$src"/src/"$l"/*.c "$src"/src/"$l"/*.h; do [ -e "$f" ] && files+=("$f"); done
done
[ ${#files[@]} -gt 0 ] || { echo "function_length.sh: no library sources under $src/src" >&2; exit 2; }
# a function: a line at column 0 that is not a comment, preprocessor line or declaration ending in ';',
# whose signature (up to the opening '{' at column 0 or at a line's end) precedes a body closed by '}' at
# column 0; its length runs from its first signature line to that brace
over=$(awk -v limit="$limit" '
    FNR == 1 { start = 0; sig = 0 }
    /^[A-Za-z_]/ && !/;[ \t]*$/ && !/^(typedef|struct|enum|union)[^(]*$/ && start == 0 { sig = FNR; name = $0 }
    /^[^ \t#\/].*;[ \t]*$/ && start == 0 { sig = 0 }
    sig && start == 0 && (/^\{/ || /\)[ \t]*\{[ \t]*$/) { start = sig; sig = 0 }
    start && /^\}/ {
        len = FNR - start + 1
        if (len > limit) {
            n = name; sub(/\(.*/, "", n); gsub(/.*[ *]/, "", n)
            printf "%s:%d %s %d lines\n", FILENAME, start, n, len
        }
        start = 0
    }
' "${files[@]}")
if [ -n "$over" ]; then
    echo "library functions over $limit lines:"
    echo "$over"
    exit 1
fi
echo "no library function over $limit lines (${#files[@]} files)"
