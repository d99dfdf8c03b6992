#!/bin/sh
# Text commands do not load the 3D stack: the binary does not link OSMesa (nor, through it,
# libLLVM), a run never opens it, a 3D figure does, and a missing OSMesa gives one sentence
# naming the package, exit 1 and no file.
set -u
C=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
if ldd "$C" | grep -q -i -E 'osmesa|llvm'; then
    no "$C links OSMesa/LLVM: $(ldd "$C" | grep -i -E 'osmesa|llvm' | tr '\n' ' ')"
fi
LD_DEBUG=files "$C" run --preset table2-ps2 --transient 2 --periods 2 >/dev/null 2>"$tmp/run.dbg" ||
    no "capsule run failed"
grep -q -i 'libOSMesa' "$tmp/run.dbg" && no "capsule run opened libOSMesa"
LD_DEBUG=files "$C" figure mechanism --size 600x450 --transient 2 --periods 2 -o "$tmp/m.png" >/dev/null \
    2>"$tmp/fig.dbg" || no "figure mechanism failed: $(grep -v '^ *[0-9]*:' "$tmp/fig.dbg")"
grep -q 'libOSMesa' "$tmp/fig.dbg" || no "figure mechanism did not load libOSMesa"
[ -s "$tmp/m.png" ] || no "figure mechanism wrote no PNG"
CAPSULE_OSMESA=libcapsule-no-such-osmesa.so "$C" figure mechanism --size 600x450 --transient 2 --periods 2 -o "$tmp/x.png" 2>"$tmp/err"
rc=$?
[ $rc -eq 1 ] || no "missing OSMesa: exit $rc, not 1"
grep -q 'install libosmesa6' "$tmp/err" || no "missing OSMesa: message lacks the package: $(cat "$tmp/err")"
# one sentence (under make asan LeakSanitizer adds its statistics after it)
[ "$(grep -c '^capsule:' "$tmp/err")" -eq 1 ] || no "missing OSMesa: not one sentence: $(cat "$tmp/err")"
[ -e "$tmp/x.png" ] && no "missing OSMesa: a file was written"
[ $fail -eq 0 ] && echo "lazy3d.sh: ok"
exit $fail
