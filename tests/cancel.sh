#!/bin/sh
# Ctrl-C (SIGINT) and SIGTERM on the engines (issue 22.10): map and basins write the cells
# finished, the others marked (status cancelled, values nan), and exit 130 or 143, as a sweep
# keeps its finished values; a finished cell is the one a run of that cell alone gives, to the
# byte; a stop reaches inside a long point (a sweep of points of 10^6 periods, some 15 s each,
# ends within 2 s of the signal).
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "cancel: $*"; fail=1; }
long="--preset table2-ps2 --transient 20000 --periods 50"
# cells of a few ms each (a second under the sanitizers on a loaded machine), 2025 of them
mid="--preset table2-ps2 --transient 600 --periods 50"
# stop SIG NAME COMMAND...: run in the background (SIGINT back to its default: a background job
# of sh ignores it), signal after 2 s, exit code in $rc, stderr in $tmp/NAME.err
stop() {
    sig=$1 name=$2
    shift 2
    env --default-signal=INT "$CAPSULE" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err" &
    pid=$!
    sleep 2
    kill -"$sig" $pid
    wait $pid
    rc=$?
}

stop INT map map $mid --x rho:0.5:1.2:45 --y nu:0.1:3:45 --threads 2 --csv "$tmp/m.csv"
[ $rc -eq 130 ] || no "map SIGINT: exit $rc, not 130"
grep -q "map interrupted: [0-9]* of 2025 points done" "$tmp/map.err" ||
    no "map SIGINT: no message: $(cat "$tmp/map.err")"
[ "$(grep -c . "$tmp/m.csv")" = 2026 ] || no "map SIGINT: not a row per point"
grep -q ',ok,' "$tmp/m.csv" || no "map SIGINT: no finished point"
grep -qE '^[^,]*,[^,]*,nan,nan,nan,nan,nan,0,cancelled,nan,0,nan(,nan)*$' "$tmp/m.csv" ||
    no "map SIGINT: the points not finished are not marked: $(grep cancelled "$tmp/m.csv" | head -1)"
# a finished point is the point itself
row=$(grep ',ok,' "$tmp/m.csv" | head -1)
x=${row%%,*}
y=$(echo "$row" | cut -d, -f2)
"$CAPSULE" map $mid --x rho:$x:$x:1 --y nu:$y:$y:1 --csv "$tmp/one.csv" 2>/dev/null ||
    no "map of one point failed"
[ "$(sed -n 2p "$tmp/one.csv")" = "$row" ] ||
    no "map SIGINT: a finished point differs from its own run: $row / $(sed -n 2p "$tmp/one.csv")"

stop TERM basins basins $mid --x theta0:-3:3:45 --y dtheta0:-3:3:45 --threads 2 \
    --csv "$tmp/b.csv" --json
[ $rc -eq 143 ] || no "basins SIGTERM: exit $rc, not 143"
grep -q "basins interrupted: [0-9]* of 2025 cells done" "$tmp/basins.err" ||
    no "basins SIGTERM: no message: $(cat "$tmp/basins.err")"
[ "$(grep -c . "$tmp/b.csv")" = 2026 ] || no "basins SIGTERM: not a row per cell"
grep -q -E ',(P[0-9]+[-+sz](#[0-9]+)?,periodic,[0-9]+|,(liftoff|no_period|chaotic),0),' \
    "$tmp/b.csv" || no "basins SIGTERM: no finished cell"
grep -q '^[^,]*,[^,]*,nan,cancelled,0,nan,nan$' "$tmp/b.csv" ||
    no "basins SIGTERM: the cells not finished are not marked: $(sed -n 2p "$tmp/b.csv")"
grep -q '"cells": 2025' "$tmp/basins.out" || no "basins SIGTERM: no catalogue"

stop INT census basins $long --x rho:0.6:1.2:6 --y nu:0.5:1.3:6 --starts 4 --threads 2 \
    --csv "$tmp/c.csv"
[ $rc -eq 130 ] || no "census SIGINT: exit $rc, not 130"
grep -q '^[^,]*,[^,]*,nan,cancelled,nan,nan,nan$' "$tmp/c.csv" ||
    no "census SIGINT: the cells not finished are not marked: $(sed -n 2p "$tmp/c.csv")"

# a stop inside a point: each point runs 10^6 periods (about 15 s), the sweep ends at once
start=$(date +%s.%N)
stop INT sweep sweep --transient 1000000 --periods 10 --param nu --from 0.5 --to 1 --steps 2 \
    --threads 2 --json
end=$(date +%s.%N)
[ $rc -eq 130 ] || no "sweep SIGINT: exit $rc, not 130"
awk -v s="$start" -v e="$end" 'BEGIN { exit !(e - s < 4) }' ||
    no "sweep SIGINT inside a point: it took $(awk -v s="$start" -v e="$end" 'BEGIN { print e - s }') s"
grep -q '"points": \[\]$' "$tmp/sweep.out" || no "sweep SIGINT: no JSON: $(head -c 200 "$tmp/sweep.out")"
[ $fail -eq 0 ] && echo "cancel.sh: ok"
exit $fail
