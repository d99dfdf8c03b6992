#!/bin/sh
# No two source files depend on each other in a loop (issue 10): file A depends on file B when
# A's object uses a symbol B's object defines (nm on the archives the build makes afresh, so no
# stale object counts). Prints every pair of files that reach each other and fails if any do.
CAPSULE=${CAPSULE:-build/capsule}
BUILD=${BUILD:-$(dirname "$CAPSULE")}
for f in libcore.a librender.a libapp.a app/main.o; do
    if [ ! -f "$BUILD/$f" ]; then
        echo "loops: $BUILD/$f not built"
        exit 1
    fi
done
{
    nm -A "$BUILD/libcore.a" | sed 's|^[^:]*libcore\.a:|core/|'
    nm -A "$BUILD/librender.a" | sed 's|^[^:]*librender\.a:|render/|'
    nm -A "$BUILD/libapp.a" | sed 's|^[^:]*libapp\.a:|app/|'
    nm -A "$BUILD/app/main.o" | sed 's|^[^:]*main\.o:|app/main.o:|'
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
    for (k in uses) {
        split(k, p, SUBSEP)
        if ((p[2] in def) && def[p[2]] != p[1]) reach[p[1], def[p[2]]] = 1
    }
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
