#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages fiv needs that are missing (build, test, charts). Sourced by run.sh and
# test.sh; a no-op when everything is there.
fiv_install_deps() {
    local pkgs=(cmake make gcc g++ pkg-config libgmp-dev libmpfr-dev libmpc-dev libgsl-dev gnuplot-nox valgrind openmpi-bin libopenmpi-dev help2man man-db doxygen python3-dev python3-numpy python3-pytest "$@")
    local missing=()
    for p in "${pkgs[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "fiv: installing ${missing[*]}" >&2
        local sudo=""
        [ "$(id -u)" -ne 0 ] && sudo="sudo"
        $sudo apt-get update -qq >&2 && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2
    fi
}
