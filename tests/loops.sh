#!/bin/sh
# The layers hold (issue 21): no file calls a function of a layer above its own (core, render,
# app/preset, app/cli, app/fig, app/report or app/tui, app/cmd); and no two source files
# depend on each other in a loop (issue 10): file A depends on file B when
# A's object uses a symbol B's object defines (nm on the archives the build makes afresh, so no
# stale object counts). Prints every pair of files that reach each other and fails if any do.
CAPSULE=${CAPSULE:-build/capsule}
BUILD=${BUILD:-$(dirname "$CAPSULE")}
LAYERS="core:core render:render preset:app/preset cli:app/cli fig:app/fig report:app/report tui:app/tui cmd:app/cmd"
for spec in $LAYERS; do
    if [ ! -f "$BUILD/lib${spec%%:*}.a" ]; then
        echo "loops: $BUILD/lib${spec%%:*}.a not built"
        exit 1
    fi
done
if [ ! -f "$BUILD/app/cmd/main.o" ]; then
    echo "loops: $BUILD/app/cmd/main.o not built"
    exit 1
fi
{
    for spec in $LAYERS; do
        nm -A "$BUILD/lib${spec%%:*}.a" | sed "s|^[^:]*lib${spec%%:*}\.a:|${spec#*:}/|"
    done
    nm -A "$BUILD/app/cmd/main.o" | sed 's|^[^:]*main\.o:|app/cmd/main.o:|'
} | awk -F: '
{
    file = $1; sub(/\.o$/, ".c", file)
    n = split($2, f, " ")
    if (n < 2) next
    type = f[n - 1]; sym = f[n]
    files[file] = 1
    if (type == "U") uses[file, sym] = 1
    else if (type ~ /^[TDBRC]$/) def[sym] = file
}
END {
    # the layers (Makefile LAYERS): what each may call besides itself
    below["core"] = ""
    below["render"] = " core "
    below["app/preset"] = " render core "
    below["app/cli"] = " app/preset render core "
    below["app/fig"] = " app/cli app/preset render core "
    below["app/report"] = " app/fig app/cli app/preset render core "
    below["app/tui"] = " app/fig app/cli app/preset render core "
    below["app/cmd"] = " app/tui app/report app/fig app/cli app/preset render core "
    up = 0
    for (k in uses) {
        split(k, p, SUBSEP)
        if ((p[2] in def) && def[p[2]] != p[1]) {
            reach[p[1], def[p[2]]] = 1
            la = p[1]; sub(/\/[^\/]*$/, "", la)
            lb = def[p[2]]; sub(/\/[^\/]*$/, "", lb)
            if (la != lb && index(below[la], " " lb " ") == 0) {
                print "upward: " p[1] " calls " p[2] " of " def[p[2]] " (" la " may not use " lb ")"
                up++
            }
        }
    }
    if (up) { print "loops: " up " call(s) from a lower layer to a higher one"; exit 1 }
    nf = 0
    for (a in files) name[++nf] = a
    for (k = 1; k <= nf; k++)
        for (i = 1; i <= nf; i++)
            if ((name[i], name[k]) in reach)
                for (j = 1; j <= nf; j++)
                    if ((name[k], name[j]) in reach) reach[name[i], name[j]] = 1
    loops = 0
    for (i = 1; i <= nf; i++)
        for (j = i + 1; j <= nf; j++)
            if (((name[i], name[j]) in reach) && ((name[j], name[i]) in reach)) {
                print "loop: " name[i] " <-> " name[j]
                loops++
            }
    if (loops) { print "loops: " loops " pair(s) of files depend on each other"; exit 1 }
    print "loops: none among " nf " files"
}'
rc=$?
[ $rc -eq 0 ] || exit $rc

# The build's own check (scripts/layers.sh, run by make) fails on a wrong-layer call and on a
# relative include: a core file that includes "../render/fileio.h" and calls fileio_strerror.
SRC=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core" "$tmp/render"
cp "$BUILD/libcore.a" "$BUILD/librender.a" "$tmp/"
printf '#include "../render/fileio.h"\nconst char *loops_bad(int e) { return fileio_strerror(e); }\n' >"$tmp/core/zz_bad.c"
cc -c -I"$SRC/render" -o "$tmp/zz_bad.o" "$tmp/core/zz_bad.c" && ar rs "$tmp/libcore.a" "$tmp/zz_bad.o" 2>/dev/null
# archives built with the sanitizers (make asan) link with them
san=""
if nm "$BUILD/libcore.a" 2>/dev/null | grep -q " U __asan_"; then
    san="-fsanitize=address,undefined"
fi
if (cd "$tmp" && "$SRC/scripts/layers.sh" . cc "$san" "$(pkg-config --libs cairo) -ldl -lpthread -lm" core:core: render:render:core) >"$tmp/out" 2>&1; then
    echo "loops: scripts/layers.sh let core call render"
    cat "$tmp/out"
    exit 1
fi
for want in "name the header alone" "undefined reference to .fileio_strerror" "libcore.a calls outside itself"; do
    if ! grep -q "$want" "$tmp/out"; then
        echo "loops: scripts/layers.sh did not say '$want':"
        cat "$tmp/out"
        exit 1
    fi
done
echo "loops: a core file calling render fails the build's layer check"
