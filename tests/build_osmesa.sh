#!/bin/sh
# A build without OSMesa stops at once with an error that names the Debian package.
set -u
out=$(PKG_CONFIG_LIBDIR=/nonexistent PKG_CONFIG_PATH= make -n -s all 2>&1) && {
    echo "FAIL: make without osmesa.pc succeeded"
    exit 1
}
echo "$out" | grep -q "libosmesa6-dev" || {
    echo "FAIL: the error does not name libosmesa6-dev: $out"
    exit 1
}
echo "build_osmesa.sh: ok"
