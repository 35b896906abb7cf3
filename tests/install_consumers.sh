#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# libfiv as other projects use it: fiv configured on its own (no sanitizers, no tests) and installed
# with `cmake --install` into a temporary prefix, which is then moved (the installed files must not
# name where they were built or installed); examples/solve_model.c (the README's example) built
# against the moved prefix with `pkg-config --cflags --libs fiv` and with find_package(fiv) in an
# outside CMake project, and run; a program using fiv_perturb_run (OpenMP) linked statically both
# ways; the umbrella header compiled as C++ (extern "C"); fiv built inside a parent project through
# add_subdirectory(), its tests not forced on the parent. The installed program and the pkg-config
# consumers run with LD_LIBRARY_PATH unset: the RPATHs (cmake/install.cmake, -Wl,-rpath in fiv.pc's Libs)
# find the moved prefix's libfiv.so.0.
#
# Usage (ctest): bash tests/install_consumers.sh FIV_SOURCE_DIR CMAKE C_COMPILER   (exit 77: skipped)
set -u
SRC=${1:-}
CMAKE=${2:-cmake}
CC=${3:-cc}
if [ -z "$SRC" ] || [ ! -f "$SRC/CMakeLists.txt" ]; then
    echo "install_consumers: fiv's source folder '$SRC' not given; skipping" >&2
    exit 77
fi
if ! command -v pkg-config >/dev/null; then
    echo "install_consumers: pkg-config not installed (tools/deps.sh installs it); skipping" >&2
    exit 77
fi
T=$(mktemp -d "${TMPDIR:-/tmp}/fiv_install.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
export ASAN_OPTIONS= UBSAN_OPTIONS= # nothing built here is sanitized
unset CFLAGS LDFLAGS
JOBS=(-j2)

source "$(dirname "$0")/util/cli_lib.sh"
# step NAME COMMAND...: runs COMMAND with its output in $T/NAME.log, shown when it fails
step() {
    local name=$1
    shift
    if "$@" >"$T/$name.log" 2>&1; then return 0; fi
    echo "---- $name failed: $*"
    tail -n 25 "$T/$name.log"
    return 1
}
# example_ok LOG: the example's output: 13 roots of p_E1, each within 1e-10 (relative) of `fiv roots`
example_ok() {
    local p="" n
    n=$(grep -c ' radius ' "$1")
    [ "$n" -eq 13 ] || p+=" $n roots printed, expected 13;"
    head -n 1 "$1" | grep -q "^fiv $VERSION: the 13 roots" || p+=" first line '$(head -n 1 "$1")';"
    awk -v ref="$T/reference.csv" '
        BEGIN { while ((getline l < ref) > 0) { if (l ~ /^re/) continue; split(l, f, ","); n++; rr[n] = f[1]; ri[n] = f[2] } }
        / radius / { sub(/i$/, "", $2); best = -1
            for (k = 1; k <= n; k++) {
                d = sqrt(($1 - rr[k]) ^ 2 + ($2 - ri[k]) ^ 2) / sqrt(rr[k] ^ 2 + ri[k] ^ 2)
                if (best < 0 || d < best) best = d
            }
            if (best > 1e-10) far++ }
        END { exit far > 0 }' "$1" || p+=" a printed root is not one of fiv roots';"
    printf '%s' "$p"
}

VERSION=$(sed -n 's/^project(fiv VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")

# the README quotes the example that is built here (the file after its opening comment)
diff <(awk '/^## Using libfiv/ { u = 1 } u && /^```c$/ { c = 1; next } c && /^```$/ { exit } c' "$SRC/README.md") \
    <(sed '1,/\*\//d' "$SRC/examples/solve_model.c") >"$T/readme.diff"
report readme_quotes_example "$([ -s "$T/readme.diff" ] && echo " README.md's example differs from examples/solve_model.c: $(head -c 300 "$T/readme.diff")")"

# ---- configure, build and install fiv alone -----------------------------------------------------
B=$T/build
step configure "$CMAKE" -S "$SRC" -B "$B" -DCMAKE_BUILD_TYPE=Release -DFIV_WERROR=ON -DFIV_BUILD_TESTS=OFF &&
    step build "$CMAKE" --build "$B" "${JOBS[@]}" &&
    step install "$CMAKE" --install "$B" --prefix "$T/first_prefix"
report build_and_install "$([ -x "$T/first_prefix/bin/fiv" ] || echo " not installed (see above)")"
[ -x "$T/first_prefix/bin/fiv" ] || { finish; exit 1; }
# a moved prefix still works: nothing installed names the build or the first prefix
mv "$T/first_prefix" "$T/prefix"
P=$T/prefix
LIB=$(cd "$P" && ls -d lib*/ | head -n 1)
LIB=$P/${LIB%/}
"$P/bin/fiv" roots --modes pin2,pin3,disc5 --function E1 --kn 2e6 --epsN0 10 --digits 30 >"$T/reference.csv" 2>/dev/null

# the Python module, when the build made one, under the prefix's site-packages, importable from there
PY=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$B/CMakeCache.txt")
if [ -f "$B/python/Makefile" ] && [ -n "$PY" ]; then
    p=""
    MOD=$(find "$P" -name 'fiv.cpython-*.so' | head -n 1)
    if [ -z "$MOD" ]; then
        p+=" the Python module is not installed;"
    else
        case ${MOD#"$P"/} in lib*/python3*/site-packages/*) ;; *) p+=" the Python module is at ${MOD#"$P"/}, not in site-packages;" ;; esac
        got=$(cd "$T" && PYTHONPATH=$(dirname "$MOD") "$PY" -c 'import fiv; print(fiv.__file__); r = fiv.roots([2, -3, 1]); print(r.re_text)' 2>&1)
        case $got in "$MOD"*"['1.0000000000000000e+00', '2.0000000000000000e+00']") ;; *) p+=" import fiv from the prefix: $got;" ;; esac
    fi
    report python_module_installed "$p"
fi

p=""
for h in "$SRC"/include/fiv/*.h; do
    [ -f "$P/include/fiv/$(basename "$h")" ] || p+=" $(basename "$h") not installed;"
    grep -q "^#include \"fiv/$(basename "$h")\"" "$SRC/include/fiv.h" || p+=" fiv.h does not include fiv/$(basename "$h");"
    grep -q 'extern "C"' "$h" || p+=" $(basename "$h") has no extern \"C\";"
done
for f in include/fiv.h include/fiv/version.h share/doc/fiv/README.md share/doc/fiv/model.md; do [ -f "$P/$f" ] || p+=" $f not installed;"; done
for h in "$SRC"/src/*/*.h; do [ -e "$P/include/fiv/$(basename "$h")" ] && p+=" internal $(basename "$h") installed;"; done
[ -f "$LIB/libfiv.a" ] || p+=" no libfiv.a;"
[ -L "$LIB/libfiv.so" ] && [ -L "$LIB/libfiv.so.0" ] || p+=" no libfiv.so -> libfiv.so.0 links;"
readelf -d "$LIB/libfiv.so.0" 2>/dev/null | grep -q 'SONAME.*\[libfiv\.so\.0\]' || p+=" libfiv.so.0 has no SONAME libfiv.so.0;"
for f in pkgconfig/fiv.pc cmake/fiv/fivConfig.cmake cmake/fiv/fivConfigVersion.cmake cmake/fiv/fivTargets.cmake \
    cmake/fiv/fivDependencies.cmake; do [ -f "$LIB/$f" ] || p+=" $f not installed;"; done
grep -rqs -e "$T/build" -e "$T/first_prefix" "$LIB/pkgconfig" "$LIB/cmake" && p+=" installed files name the build or the first prefix;"
report installed_files "$p"
grep -q '#define FIV_VERSION_STRING "'"$VERSION"'"' "$P/include/fiv/version.h"
report version_macros "$([ $? -eq 0 ] || echo " FIV_VERSION_STRING is not $VERSION")"

# ---- pkg-config -------------------------------------------------------------------------------
export PKG_CONFIG_PATH=$LIB/pkgconfig
p=""
step pc_build "$CC" -std=c11 -Wall -Wextra -Werror "$SRC/examples/solve_model.c" $(pkg-config --cflags --libs fiv) -lm \
    -o "$T/solve_model_pc" || p+=" does not build;"
readelf -d "$T/solve_model_pc" 2>/dev/null | grep -q 'NEEDED.*libfiv\.so\.0' || p+=" not linked with libfiv.so.0;"
rpath=$(pkg-config --libs fiv | tr ' ' '\n' | sed -n 's/^-Wl,-rpath,//p')
[ -n "$rpath" ] && [ "$(realpath "$rpath")" = "$(realpath "$LIB")" ] ||
    p+=" pkg-config --libs fiv gives no -Wl,-rpath to $LIB ($(pkg-config --libs fiv));"
env -u LD_LIBRARY_PATH "$T/solve_model_pc" >"$T/pc.out" 2>&1 || p+=" exit $? without LD_LIBRARY_PATH ($(head -c 200 "$T/pc.out"));"
p+=$(example_ok "$T/pc.out")
report pkg_config_example "$p"
# static: libfiv.a and what `pkg-config --static` adds, OpenMP's flag included
p=""
static_libs=$(pkg-config --static --libs fiv | sed 's/-lfiv\b/-l:libfiv.a/')
step pc_static "$CC" -std=c11 -Wall -Wextra -Werror "$SRC/tests/install/openmp_user.c" $(pkg-config --cflags fiv) \
    $static_libs -o "$T/openmp_user_pc" || p+=" does not link with pkg-config --static --libs fiv;"
readelf -d "$T/openmp_user_pc" 2>/dev/null | grep -q 'NEEDED.*libfiv' && p+=" linked with the shared libfiv;"
"$T/openmp_user_pc" >"$T/pcs.out" 2>&1 || p+=" exit $? ($(head -c 200 "$T/pcs.out"));"
report pkg_config_static_openmp "$p"

# ---- find_package(fiv) in an outside CMake project ---------------------------------------------
p=""
C=$T/consumer
step consumer_configure "$CMAKE" -S "$SRC/tests/install/consumer" -B "$C" -DCMAKE_PREFIX_PATH="$P" -DFIV_SOURCE="$SRC" \
    -DCMAKE_BUILD_TYPE=Release && step consumer_build "$CMAKE" --build "$C" "${JOBS[@]}" || p+=" does not build;"
"$C/solve_model" >"$T/cmake.out" 2>&1 || p+=" solve_model exit $? ($(head -c 200 "$T/cmake.out"));"
p+=$(example_ok "$T/cmake.out")
report find_package_example "$p"
p=""
readelf -d "$C/openmp_user_static" 2>/dev/null | grep -q 'NEEDED.*libfiv' && p+=" linked with the shared libfiv;"
"$C/openmp_user_static" >"$T/cms.out" 2>&1 || p+=" exit $? ($(head -c 200 "$T/cms.out"));"
report find_package_static_openmp "$p"

# ---- C++ ----------------------------------------------------------------------------------------
if command -v c++ >/dev/null; then
    printf '#include <fiv.h>\n#include <complex>\n#include <cstdio>\nint main() {\n    std::complex<double> z(1, 2);\n    fiv_err_t e;\n    fiv_table_t t;\n    int rc = fiv_table_default(&t, &e);\n    std::printf("%%s %%zu\\n", fiv_version(), t.n);\n    fiv_table_clear(&t);\n    return rc || z.imag() != 2;\n}\n' >"$T/cxx.cpp"
    p=""
    step cxx c++ -std=c++11 -Wall -Wextra -Werror "$T/cxx.cpp" $(pkg-config --cflags --libs fiv) -o "$T/cxx" ||
        p+=" fiv.h does not compile or link as C++;"
    [ "$(env -u LD_LIBRARY_PATH "$T/cxx" 2>&1)" = "$VERSION 16" ] || p+=" the C++ program does not read Table 1;"
    report cxx_umbrella_header "$p"
else
    echo "note cxx_umbrella_header not run: no C++ compiler (tools/deps.sh installs g++)"
fi

# ---- the installed program ----------------------------------------------------------------------
p=""
printf -- '-6\n11\n-6\n1\n' | env -u LD_LIBRARY_PATH "$P/bin/fiv" roots --poly - >"$T/prog.out" 2>&1 || p+=" exit $?;"
[ "$(grep -c ',ok,' "$T/prog.out")" -eq 3 ] || p+=" installed fiv does not find the 3 roots of (s-1)(s-2)(s-3);"
# RUNPATH $ORIGIN-relative (the moved prefix still works): the program's to lib/ (unless it is one static
# executable, FIV_STATIC_PROGRAM, which needs no shared library at all), the library's to itself
if readelf -d "$P/bin/fiv" | grep -q 'NEEDED'; then
    readelf -d "$P/bin/fiv" | grep -Eq 'R(UN)?PATH.*\[\$ORIGIN/\.\./lib' || p+=" bin/fiv has no RUNPATH \$ORIGIN/../lib;"
else
    readelf -h "$P/bin/fiv" | grep -q 'Type:.*EXEC' || p+=" bin/fiv needs no shared library but is not a static executable;"
fi
readelf -d "$LIB/libfiv.so.0" | grep -Eq 'R(UN)?PATH.*\[\$ORIGIN' || p+=" libfiv.so.0 has no RUNPATH \$ORIGIN;"
report installed_program "$p"

# ---- add_subdirectory() -------------------------------------------------------------------------
p=""
A=$T/parent
step parent_configure "$CMAKE" -S "$SRC/tests/install/parent" -B "$A" -DFIV_SOURCE="$SRC" -DCMAKE_BUILD_TYPE=Release &&
    step parent_build "$CMAKE" --build "$A" --target solve_model "${JOBS[@]}" || p+=" does not build;"
"$A/solve_model" >"$T/parent.out" 2>&1 || p+=" exit $? ($(head -c 200 "$T/parent.out"));"
p+=$(example_ok "$T/parent.out")
report add_subdirectory_example "$p"

finish
