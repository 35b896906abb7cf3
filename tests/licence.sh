#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The licence is stated: LICENSE holds the GPL version 3, and every source and build file that git
# tracks (C, shell, CMake, Python, the templates) names GPL-3.0-or-later in an SPDX line near its top.
#
# Usage (ctest): bash tests/licence.sh SOURCE_DIR   (exit 77: skipped outside a git checkout)
set -u
src=$1
cd "$src" || exit 2
git rev-parse --git-dir >/dev/null 2>&1 || { echo "licence: not a git checkout, skipped"; exit 77; }
fail=0
grep -q 'GNU GENERAL PUBLIC LICENSE' LICENSE 2>/dev/null && grep -q 'Version 3, 29 June 2007' LICENSE ||
    { echo "FAIL: LICENSE is missing or is not the GPL version 3"; fail=1; }
n=0
while IFS= read -r f; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    head -n 3 "$f" | grep -q 'SPDX-License-Identifier: GPL-3.0-or-later' || { echo "FAIL: $f has no SPDX line"; fail=1; }
done < <(git ls-files --cached --others --exclude-standard |
    grep -E '\.(c|h|sh|cmake|in|py)$|(^|/)CMakeLists\.txt$|^\.ci/run$')
grep -q '^License: GPL-3.0-or-later' cmake/fiv.pc.in || { echo "FAIL: fiv.pc states no licence"; fail=1; }
[ $fail -eq 0 ] && echo "licence: LICENSE is the GPL 3 and all $n source files carry the SPDX line"
exit $fail
