#!/bin/sh
# Installed like a Debian tool (issue 18): `make install PREFIX=<tmp>` puts the binary, the
# presets, capsule(1) and the bash completion there, and the installed binary lists the five
# paper presets from its own share directory when run from elsewhere with CAPSULE_PRESET_DIR
# unset; a DESTDIR staging works the same; `make uninstall` removes every file install put
# there. The man page renders with no groff warnings, through man -l too, and names every
# command, every option each command's --help shows and every parameter. --version and
# `capsule version` exit 0 and print the same.
set -u
CAPSULE=${CAPSULE:-build/capsule}
BUILD=$(dirname "$CAPSULE")
SRC=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() {
    echo "install.sh: $*"
    fail=1
}
ok() { echo "ok: $*"; }
# make from inside make test: not the parent's job server or flags
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$SRC" BUILD="$BUILD" "$@"; }
unset CAPSULE_PRESET_DIR
XDG_DATA_HOME=$tmp/xdg
export XDG_DATA_HOME
mkdir -p "$tmp/elsewhere"

# presets_from BIN DIR: BIN, run from elsewhere, lists the five paper sets, each from DIR
presets_from() {
    (cd "$tmp/elsewhere" && "$1" presets --paths) >"$tmp/list" 2>&1 || {
        no "$1 presets failed: $(cat "$tmp/list")"
        return
    }
    n=0
    for p in table1-ps1 table1-ps2 table2-ps1 table2-ps2 table2-ps3; do
        grep -q "^$p " "$tmp/list" && grep -q "^ *$2/$p.ini\$" "$tmp/list" && n=$((n + 1))
    done
    if [ "$n" = 5 ]; then ok "$1 finds the five presets in $2"; else
        no "$1 lists $n of the five presets from $2:"
        cat "$tmp/list"
    fi
}

# 1. make install PREFIX=<tmp>
P=$tmp/prefix
mk install PREFIX="$P" >"$tmp/make.out" 2>&1 || {
    no "make install PREFIX=$P failed"
    cat "$tmp/make.out"
}
for f in bin/capsule share/man/man1/capsule.1 share/bash-completion/completions/capsule; do
    [ -f "$P/$f" ] || no "make install did not install $f"
done
[ -x "$P/bin/capsule" ] || no "bin/capsule is not executable"
cmp -s "$SRC/app/cmd/capsule.bash" "$P/share/bash-completion/completions/capsule" ||
    no "the installed completion is not app/cmd/capsule.bash"
presets_from "$P/bin/capsule" "$P/share/capsule/presets"
(cd "$tmp/elsewhere" && "$P/bin/capsule" run --preset table2-ps2 --transient 2 --periods 1) \
    >/dev/null 2>&1 || no "the installed capsule cannot run --preset table2-ps2"

# 2. --version and capsule version: exit 0, the same line, the build's version
v1=$("$P/bin/capsule" --version) || no "--version exited $?"
v2=$("$P/bin/capsule" version) || no "capsule version exited $?"
want=$(sed -n 's/^#define CAPSULE_VERSION "\(.*\)"$/\1/p' "$BUILD/version.h")
[ "$v1" = "$v2" ] || no "--version '$v1' and version '$v2' differ"
[ "$v1" = "capsule $want" ] || no "--version prints '$v1', not 'capsule $want'"
[ -n "$want" ] && ok "--version and version: $v1"
"$P/bin/capsule" --version --bogus >/dev/null 2>&1 && no "--version --bogus exited 0"

# 3. the man page: no groff warnings; man -l renders it; it names every command, every option
#    that a command's --help shows, and every parameter
man1=$P/share/man/man1/capsule.1
w=$(groff -man -Tutf8 -ww -z "$man1" 2>&1)
if [ -z "$w" ]; then ok "groff -ww: no warnings"; else no "groff warnings: $w"; fi
MANWIDTH=80 man -l "$man1" >"$tmp/man.txt" 2>"$tmp/man.err" || no "man -l failed"
[ -s "$tmp/man.err" ] && no "man -l: $(cat "$tmp/man.err")"
col -b <"$tmp/man.txt" >"$tmp/man.plain"
for s in NAME SYNOPSIS DESCRIPTION COMMANDS 'RUN OPTIONS' METHODS PARAMETERS FILES ENVIRONMENT \
    'EXIT STATUS' EXAMPLES; do
    grep -q "^$s\$" "$tmp/man.plain" || no "the man page has no $s section"
done
cmds=$("$P/bin/capsule" --help | sed -n 's/^  \([a-z][a-z0-9]*\)  .*/\1/p')
[ "$(echo "$cmds" | wc -l)" -ge 10 ] || no "capsule --help lists too few commands: $cmds"
missing=""
nopt=0
for c in $cmds; do
    grep -q "^   $c\$" "$tmp/man.plain" || missing="$missing $c"
    for o in $("$P/bin/capsule" "$c" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
        nopt=$((nopt + 1))
        grep -q -- "$o\\b" "$tmp/man.plain" || missing="$missing $c:$o"
    done
done
for p in $("$P/bin/capsule" run --help | sed -n '/^Parameters/,$s/^  \([A-Za-z_0-9]*\) .*/\1/p'); do
    grep -q "^       $p\\b" "$tmp/man.plain" || missing="$missing param:$p"
done
if [ -z "$missing" ]; then ok "the man page names every command and $nopt options"; else
    no "the man page does not name:$missing"
fi
grep -q "$P" "$man1" && no "the man page names the temporary prefix"
grep -q "$HOME" "$man1" 2>/dev/null && [ "$HOME" != / ] && no "the man page names \$HOME ($HOME)"

# 4. make uninstall removes every file install put there
mk uninstall PREFIX="$P" >"$tmp/make.out" 2>&1 || {
    no "make uninstall failed"
    cat "$tmp/make.out"
}
left=$(find "$P" -type f)
[ -z "$left" ] || no "make uninstall left: $left"
[ -e "$P/share/capsule" ] && no "make uninstall left share/capsule"
[ -z "$left" ] && ok "make uninstall removed every file"

# 5. DESTDIR staging: files under DESTDIR/PREFIX; the staged binary finds its presets there
D=$tmp/stage
mk install DESTDIR="$D" PREFIX=/usr >"$tmp/make.out" 2>&1 || {
    no "make install DESTDIR=$D PREFIX=/usr failed"
    cat "$tmp/make.out"
}
for f in usr/bin/capsule usr/share/man/man1/capsule.1 usr/share/bash-completion/completions/capsule \
    usr/share/capsule/presets/table1-ps1.ini usr/share/doc/capsule/MODEL.md; do
    [ -f "$D/$f" ] || no "DESTDIR: $f not installed"
done
[ "$(find "$D" -type f | grep -cv "^$D/usr/")" = 0 ] || no "DESTDIR: files outside DESTDIR/usr"
presets_from "$D/usr/bin/capsule" "$D/usr/share/capsule/presets"
mk uninstall DESTDIR="$D" PREFIX=/usr >/dev/null 2>&1 || no "make uninstall DESTDIR failed"
left=$(find "$D" -type f)
if [ -z "$left" ]; then ok "DESTDIR: uninstall removed every file"; else
    no "DESTDIR: uninstall left $left"
fi

[ "$fail" = 0 ] && echo "install: all checks passed"
exit $fail
