#!/bin/sh
# Check the build dependencies through pkg-config; install the missing Debian packages with
# apt-get when running as root, otherwise print the exact command and fail.
# Usage: scripts/deps.sh [extra-debian-package ...]
set -u
need=""
check_pc() { pkg-config --exists "$1" 2>/dev/null || need="$need $2"; }
command -v pkg-config >/dev/null 2>&1 || need="$need pkg-config"
if command -v pkg-config >/dev/null 2>&1; then
    check_pc ncursesw libncurses-dev
    check_pc cairo libcairo2-dev
    check_pc osmesa libosmesa6-dev
    check_pc cmocka libcmocka-dev
    check_pc inih libinih-dev
else
    need="$need libncurses-dev libcairo2-dev libosmesa6-dev libcmocka-dev libinih-dev"
fi
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || need="$need fonts-dejavu-core"
command -v tmux >/dev/null 2>&1 || need="$need tmux"
for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || need="$need $p"
done
[ -z "$need" ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "deps: installing$need" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null && apt-get install -y -qq $need >/dev/null || {
        echo "deps: apt-get install failed; run: sudo apt-get install$need" >&2
        exit 1
    }
    exit 0
fi
echo "deps: missing packages; run: sudo apt-get install$need" >&2
exit 1
