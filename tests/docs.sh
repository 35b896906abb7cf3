#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation names only what the repository has:
#  - no tracked file names the design notes this repository does not ship (their names are assembled
#    below, so that this file does not name them either); doc/ holds what they said;
#  - every Markdown link of README.md and doc/*.md ([text](target), relative to the page) points at a
#    file that exists;
#  - every repository path that README.md, doc/, the public headers, src/, CMakeLists.txt and cmake/
#    name (src/..., include/..., doc/..., tests/..., cmake/..., data/..., tools/..., examples/...) exists,
#    but for placeholders (an upper-case NAME, a * pattern) and the files a build or an install makes.
#
# Usage (ctest): bash tests/docs.sh FIV_SOURCE_DIR   (exit 77: skipped)
set -u
SRC=${1:-}
if [ -z "$SRC" ] || [ ! -f "$SRC/README.md" ]; then
    echo "docs: fiv's source folder '$SRC' not given; skipping" >&2
    exit 77
fi
source "$SRC/tests/util/cli_lib.sh"
cd "$SRC" || exit 1
# the tracked files (a checkout without git: every file but the build folders)
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t FILES < <(git ls-files --cached --others --exclude-standard)
else
    mapfile -t FILES < <(find . -type f -not -path './build*' -not -path './.git/*' -not -path './out/*' | sed 's|^\./||')
fi
textfiles() { # the FILES matching the patterns given, that exist (a deletion not yet committed)
    local f pat
    for f in "${FILES[@]}"; do
        for pat in "$@"; do
            # shellcheck disable=SC2053
            if [[ $f == $pat ]] && [ -f "$f" ]; then echo "$f"; break; fi
        done
    done
}

p=""
for stem in DESIGN PHYSICS CLI; do
    name="$stem.md"
    [ -e "$name" ] && continue # shipped after all: naming it is fine
    while IFS= read -r hit; do
        p+=" $hit names $name;"
    done < <(textfiles '*' | xargs -d '\n' grep -lF -- "$name" 2>/dev/null)
done
report "no file names a document the repository does not have" "$p"

p=""
n=0
while IFS= read -r page; do
    dir=$(dirname "$page")
    while IFS= read -r target; do
        n=$((n + 1))
        target=${target%%#*}
        [ -z "$target" ] && continue
        case $target in http://* | https://* | mailto:*) continue ;; esac
        [ -e "$dir/$target" ] || p+=" $page links to $target, which does not exist;"
    done < <(grep -oE '\]\([^)]+\)' "$page" | sed -E 's/^\]\((.*)\)$/\1/')
done < <(textfiles README.md 'doc/*.md')
[ "$n" -ge 5 ] || p+=" only $n links found in README.md and doc/*.md;"
report "every link of README.md and doc/ points at a file that exists ($n links)" "$p"

# paths a build or an install makes, which the sources rightly name
generated='^(include/fiv/version\.h|doc/fiv\.1|cmake/fiv(/.*)?|tests/fuzz/build(/.*)?)$'
p=""
n=0
while IFS=: read -r file path; do
    n=$((n + 1))
    case $path in *'*'* | *NAME* | *TARGET* | *MODE*) continue ;; esac
    [[ $path =~ $generated ]] && continue
    [ -e "$path" ] || p+=" $file names $path, which does not exist;"
done < <(textfiles README.md 'doc/*' 'include/*' 'src/*' CMakeLists.txt 'cmake/*' |
    xargs -d '\n' grep -oHE '(^|[^A-Za-z0-9_./-])(src|include|doc|tests|cmake|data|tools|examples)/[A-Za-z0-9_./*-]*[A-Za-z0-9_*]' |
    sed -E 's/:[^a-z]?/:/' | sort -u)
[ "$n" -ge 50 ] || p+=" only $n paths found;"
report "every repository path the docs, headers and sources name exists ($n named)" "$p"
finish
