#!/bin/sh
# libcapsule installed (issue 28): `make install PREFIX=<tmp>` puts libcapsule.so.0.N.M with
# its SONAME and links, libcapsule.a, the header and capsule.pc there; the shared library
# exports the capsule_* functions alone; the README's example program, built with
# `cc $(pkg-config --cflags --libs capsule)` against that tree (and once statically from
# libcapsule.a), prints the avg_progression of `capsule run --preset table2-ps2 --set nu=1.3
# --json` to the last digit, run from elsewhere so that it finds the presets from the
# library's own place; and a bad value comes back as the command's message.
set -u
CAPSULE=${CAPSULE:-build/capsule}
BUILD=$(dirname "$CAPSULE")
SRC=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() {
    echo "lib.sh: $*"
    fail=1
}
ok() { echo "ok: $*"; }
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$SRC" BUILD="$BUILD" "$@"; }
unset CAPSULE_PRESET_DIR
P=$tmp/prefix
mk install PREFIX="$P" >"$tmp/make.out" 2>&1 || {
    no "make install PREFIX=$P failed"
    cat "$tmp/make.out"
    exit 1
}
v=$(tr -d ' \n' <"$SRC/VERSION")
major=${v%%.*}
[ -f "$P/lib/libcapsule.so.$v" ] || no "no lib/libcapsule.so.$v"
[ "$(readlink "$P/lib/libcapsule.so.$major")" = "libcapsule.so.$v" ] ||
    no "lib/libcapsule.so.$major does not point to libcapsule.so.$v"
[ "$(readlink "$P/lib/libcapsule.so")" = "libcapsule.so.$v" ] || no "no lib/libcapsule.so link"
soname=$(readelf -d "$P/lib/libcapsule.so.$v" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = "libcapsule.so.$major" ] || no "SONAME is '$soname', not libcapsule.so.$major"
for f in lib/libcapsule.a include/capsule/capsule.h lib/pkgconfig/capsule.pc \
    lib/python3/dist-packages/capsule/__init__.py; do
    [ -f "$P/$f" ] || no "make install did not install $f"
done
# the exported symbols: the header's functions, nothing else
nm -D --defined-only "$P/lib/libcapsule.so.$v" | awk '$2 == "T" {print $3}' | sort >"$tmp/syms"
sed -n 's/^CAPSULE_API [^(]*[ *]\(capsule_[a-z_]*\)(.*/\1/p' "$SRC/include/capsule/capsule.h" |
    sort >"$tmp/api"
if cmp -s "$tmp/syms" "$tmp/api" && [ -s "$tmp/api" ]; then
    ok "the library exports the header's $(wc -l <"$tmp/api") functions alone"
else
    no "exported symbols differ from the header's API:"
    diff "$tmp/api" "$tmp/syms" | head -20
fi
other=$(nm "$P/lib/libcapsule.a" | awk '$2 ~ /^[TDBR]$/ && $3 !~ /^capsule_/ {print $3}' | head -5)
[ -z "$other" ] || no "libcapsule.a has global symbols outside the API: $other"

# the README's example, built from the installed tree with pkg-config
sed -n '/^\/\* example.c: /,/^```$/p' "$SRC/README.md" | sed '$d' >"$tmp/example.c"
[ -s "$tmp/example.c" ] || no "no example.c in README.md"
PKG_CONFIG_PATH=$P/lib/pkgconfig
export PKG_CONFIG_PATH
mkdir -p "$tmp/elsewhere"
# shellcheck disable=SC2046
if cc -Wall -Wextra -Werror -o "$tmp/example" "$tmp/example.c" $(pkg-config --cflags --libs capsule) \
    2>"$tmp/cc.err"; then
    (cd "$tmp/elsewhere" && LD_LIBRARY_PATH=$P/lib "$tmp/example") >"$tmp/out" 2>&1 ||
        no "the example failed: $(cat "$tmp/out")"
    LD_LIBRARY_PATH=$P/lib ldd "$tmp/example" | grep -q "libcapsule.so.$major => $P/lib/" ||
        no "the example is not linked with the installed libcapsule.so.$major"
else
    no "the README's example does not build with pkg-config: $(cat "$tmp/cc.err")"
fi
want=$("$CAPSULE" run --preset table2-ps2 --set nu=1.3 --json |
    sed -n 's/^  "avg_progression": \(.*\),$/\1/p')
got=$(sed -n 's/^\([^ ]*\) l per period.*/\1/p' "$tmp/out" 2>/dev/null)
if [ -n "$want" ] && [ "$got" = "$want" ]; then
    ok "the example prints capsule run --json's avg_progression $want"
else
    no "the example prints '$got', capsule run --json says '$want'"
fi
# the same from the static archive (the rest of --static's libraries dynamic); linked into a
# program, the library finds the presets from the program's place, as capsule does: here
# nowhere near them, so through CAPSULE_PRESET_DIR
# shellcheck disable=SC2046
if cc -o "$tmp/example-static" "$tmp/example.c" $(pkg-config --cflags capsule) \
    "$P/lib/libcapsule.a" $(pkg-config --static --libs-only-l capsule | sed 's/-lcapsule//') \
    2>"$tmp/cc.err"; then
    got=$( (cd "$tmp/elsewhere" && CAPSULE_PRESET_DIR=$P/share/capsule/presets \
        "$tmp/example-static") | sed -n 's/^\([^ ]*\) l per.*/\1/p')
    [ "$got" = "$want" ] && ok "libcapsule.a: the same $got" ||
        no "the static example prints '$got', not '$want'"
    ldd "$tmp/example-static" | grep -q libcapsule && no "the static example loads libcapsule.so"
else
    no "the example does not link with libcapsule.a: $(cat "$tmp/cc.err")"
fi

# an error comes back as the command's message, nothing on stderr
cat >"$tmp/bad.c" <<'EOF'
#include <capsule/capsule.h>
#include <stdio.h>
#include <string.h>
int main(void)
{
    capsule *c = capsule_new();
    double nu = 0;
    int bad = capsule_set(c, "nu", "-1");
    printf("%d %s\n", bad, capsule_error(c));
    bad = capsule_preset(c, "no-such-preset");
    printf("%d %s\n", bad, capsule_error(c));
    /* the refused values left nothing behind: the defaults' nu */
    if (capsule_get(c, "nu", &nu) != 0 || capsule_error(c)[0])
        return 2;
    printf("nu %.17g\n", nu);
    capsule_free(c);
    return 0;
}
EOF
# shellcheck disable=SC2046
cc -o "$tmp/bad" "$tmp/bad.c" $(pkg-config --cflags --libs capsule) 2>"$tmp/cc.err" ||
    no "bad.c does not build: $(cat "$tmp/cc.err")"
LD_LIBRARY_PATH=$P/lib "$tmp/bad" >"$tmp/bad.out" 2>"$tmp/bad.err" || no "bad.c exited $?"
cli=$("$CAPSULE" run --set nu=-1 2>&1 | sed 's/^capsule: //')
grep -qxF -- "-1 $cli" "$tmp/bad.out" || no "capsule_set nu=-1: '$(head -1 "$tmp/bad.out")', the CLI says '$cli'"
grep -q "^-1 --preset no-such-preset: no preset named" "$tmp/bad.out" ||
    no "an unknown preset: $(sed -n 2p "$tmp/bad.out")"
dnu=$("$CAPSULE" run --json | sed -n 's/.*"nu": \([^,]*\),.*/\1/p')
grep -qx "nu $dnu" "$tmp/bad.out" || no "after two refused calls nu is not the default $dnu: $(sed -n 3p "$tmp/bad.out")"
[ -s "$tmp/bad.err" ] && no "the library wrote to stderr: $(cat "$tmp/bad.err")"
[ "$fail" = 0 ] && ok "errors come back with the command's message, the handle unchanged"

mk uninstall PREFIX="$P" >/dev/null 2>&1 || no "make uninstall failed"
left=$(find "$P" -type f -o -type l)
[ -z "$left" ] || no "make uninstall left: $left"
[ "$fail" = 0 ] && echo "lib: all checks passed"
exit $fail
