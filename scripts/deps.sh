#!/bin/sh
# Check the build dependencies through pkg-config; install the missing Debian packages with
# apt-get when running as root, otherwise print the exact command and fail.
# Usage: scripts/deps.sh [extra-debian-package ...]
set -u
need=""
unseen=""
# check_pc MODULE PACKAGE: the module must be visible to pkg-config
check_pc() {
    pkg-config --exists "$1" 2>/dev/null && return
    if dpkg -s "$2" >/dev/null 2>&1; then
        unseen="$unseen $2"   # installed, yet pkg-config does not see it
    else
        need="$need $2"
    fi
}
command -v pkg-config >/dev/null 2>&1 || need="$need pkg-config"
if command -v pkg-config >/dev/null 2>&1; then
    check_pc ncursesw libncurses-dev
    check_pc cairo libcairo2-dev
    check_pc libpng libpng-dev
    check_pc osmesa libosmesa6-dev
    check_pc cmocka libcmocka-dev
    check_pc inih libinih-dev
else
    need="$need libncurses-dev libcairo2-dev libpng-dev libosmesa6-dev libcmocka-dev libinih-dev"
fi
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || need="$need fonts-dejavu-core"
command -v tmux >/dev/null 2>&1 || need="$need tmux"
# build/capsule-mpi (make mpi) and its test: Debian's OpenMPI
command -v mpicc >/dev/null 2>&1 || need="$need libopenmpi-dev"
command -v mpirun >/dev/null 2>&1 || need="$need openmpi-bin"
# the tests read the man page with groff (warnings on) and man -l
command -v groff >/dev/null 2>&1 || need="$need groff-base"
command -v man >/dev/null 2>&1 || need="$need man-db"
# the Python module over libcapsule (python/capsule) and its test: Debian's python3 and numpy
for p in python3 python3-numpy; do
    dpkg -s "$p" >/dev/null 2>&1 || need="$need $p"
done
for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || need="$need $p"
done
status=0
if [ -n "$need" ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "deps: installing$need" >&2
        export DEBIAN_FRONTEND=noninteractive
        if ! { apt-get update -qq >/dev/null && apt-get install -y -qq $need >/dev/null; }; then
            echo "deps: apt-get install failed; run: sudo apt-get install$need" >&2
            status=1
        fi
    else
        echo "deps: missing packages; run: sudo apt-get install$need" >&2
        status=1
    fi
fi
if [ -n "$unseen" ]; then
    echo "deps: installed but not found by pkg-config (check PKG_CONFIG_PATH):$unseen" >&2
    status=1
fi
exit $status
