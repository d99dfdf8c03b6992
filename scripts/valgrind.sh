#!/bin/sh
# make valgrind: a few commands of the built binary under valgrind's memcheck. An invalid
# read or write, a use of uninitialised memory or a definite leak fails the command (exit 99).
# Cairo and fontconfig keep process-wide caches, so the figure command is checked for errors
# only, not for leaks.
BUILD=${1:-build}
C=$BUILD/capsule
command -v valgrind >/dev/null 2>&1 || { echo "valgrind: not installed (apt-get install valgrind)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export CAPSULE_PRESET_DIR="$PWD/presets" XDG_DATA_HOME="$tmp"
pass=0
fail=0
vg() { # leak-kinds name args...
    kinds=$1
    name=$2
    shift 2
    valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds="$kinds" \
        --show-leak-kinds="$kinds" "$C" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
    st=$?
    if [ "$st" = 99 ]; then
        echo "valgrind $name: memcheck errors"
        head -40 "$tmp/$name.err"
        fail=$((fail + 1))
    else
        echo "valgrind $name: clean (exit $st)"
        pass=$((pass + 1))
    fi
}
vg definite run run --transient 5 --periods 5 --csv "$tmp/run.csv" --save-preset "$tmp/p.ini"
vg definite replay replay "$tmp/p.ini" --csv "$tmp/replay.csv"
vg definite sweep sweep --param rho --from 0.6 --to 1.2 --steps 4 --threads 2 --transient 5 \
    --periods 5 --csv "$tmp/sweep.csv"
vg definite converging-sweep sweep --preset table2-ps2 --param nu --from 0.8 --to 1.4 --steps 3 \
    --threads 2 --csv "$tmp/sweep2.csv"
vg definite info info --json
vg definite presets presets
vg definite bad-set run --set g=1e300 --set m=1e10
vg definite bad-preset run --preset "$tmp"
vg none figure figure time --transient 2 --periods 2 -o "$tmp/f.png"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
