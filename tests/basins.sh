#!/bin/sh
# capsule basins, and the attractor column of sweeps and maps, end to end:
#  - the CSV's header and one row per cell, every id of the CSV in the JSON's catalogue;
#  - the JSON keys (attractors with id, period, avg_progression, stick_fraction, share,
#    mirror_of, state), shares adding up to the cells that reached one;
#  - the same CSV and JSON on 1 and 3 threads;
#  - at nu = 1.3 the forward attractor P1+ (1.14 cm per period) and its mirror P1- (-1.14),
#    each the other's mirror_of; a cell of the CSV against capsule run from that start;
#  - rho = 1.2: one self-symmetric attractor with no drift;
#  - --png and figure basins write a PNG that is not tiny; bad axes are refused (exit 2)
#    (Ctrl-C and SIGTERM: tests/cancel.sh);
#  - the census (--starts): counts and kinds per cell in the CSV, the histogram in the JSON;
#  - sweep --csv and --json, and map --csv, have the attractor column; a sweep of nu across
#    0.27 (fresh starts) changes from P1- to P1+.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "basins: $*"; fail=1; }
grid="--x theta0:-3.1416:3.1416:7 --y dtheta0:-3:3:6 --transient 80 --periods 30"

"$CAPSULE" basins --set nu=1.3 $grid --threads 1 --csv "$tmp/a.csv" --json >"$tmp/a.json" \
    2>"$tmp/a.err" || no "basins failed: $(cat "$tmp/a.err")"
"$CAPSULE" basins --set nu=1.3 $grid --threads 3 --csv "$tmp/b.csv" --json >"$tmp/b.json" \
    2>"$tmp/b.err" || no "basins (3 threads) failed: $(cat "$tmp/b.err")"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || no "the CSV depends on the thread count"
cmp -s "$tmp/a.json" "$tmp/b.json" || no "the JSON depends on the thread count"
[ "$(head -1 "$tmp/a.csv")" = "theta0,dtheta0,attractor,status,period,avg_progression_l,avg_progression_cm" ] ||
    no "CSV header: $(head -1 "$tmp/a.csv")"
[ "$(grep -c . "$tmp/a.csv")" -eq 43 ] || no "not 42 rows in the CSV"
for k in '"attractors": \[' '"id": "P1+"' '"id": "P1-"' '"period": 1' '"avg_progression": ' \
    '"stick_fraction": ' '"share": ' '"mirror_of": "P1-"' '"mirror_of": "P1+"' '"state": \[' \
    '"forward_share": ' '"by_state": true'; do
    grep -q "$k" "$tmp/a.json" || no "no $k in the JSON"
done
# every id of the CSV is in the catalogue (nan: a cell with no attractor)
for id in $(sed 1d "$tmp/a.csv" | cut -d, -f3 | grep -vx nan | sort -u); do
    grep -q "\"id\": \"$id\"" "$tmp/a.json" || no "CSV id $id not in the JSON"
done
# speeds: P1+ 1.14 cm per period, P1- the same backwards
cm=$(sed -n 's/.*"id": "P1+".*"avg_progression_cm": \([-0-9.e]*\).*/\1/p' "$tmp/a.json")
cmb=$(sed -n 's/.*"id": "P1-".*"avg_progression_cm": \([-0-9.e]*\).*/\1/p' "$tmp/a.json")
awk -v a="$cm" -v b="$cmb" 'BEGIN { d = a + b; if (d < 0) d = -d;
    exit !(a > 1.13 && a < 1.14 && d < 1e-8) }' || no "P1+ $cm and P1- $cmb cm per period"
# shares: those of the attractors and of the other classes make up the grid
awk -F'"share": ' '{ for (i = 2; i <= NF; i++) { split($i, v, ","); s += v[1] } }
    END { exit !(s > 0.5 && s <= 1 + 1e-12) }' "$tmp/a.json" || no "shares do not add up"
# a cell against capsule run from that start: the same average progression
row=$(grep ',P1-,' "$tmp/a.csv" | head -1)
th=$(echo "$row" | cut -d, -f1) dth=$(echo "$row" | cut -d, -f2) avg=$(echo "$row" | cut -d, -f6)
# (at basins' tolerance: capsule run's own default is 5e-12)
run=$("$CAPSULE" run --set nu=1.3 --set theta0="$th" --set dtheta0="$dth" --transient 80 \
    --periods 30 --tol 1e-11 --json | sed -n 's/^ *"avg_progression": \([-0-9.e]*\),*$/\1/p')
awk -v a="$avg" -v b="$run" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-12 && a < 0) }' ||
    no "cell ($th, $dth): $avg, capsule run: $run"

"$CAPSULE" basins --set rho=1.2 --x theta0:-1:1:3 --y dtheta0:-1:1:3 --csv "$tmp/s.csv" --json \
    >"$tmp/s.json" || no "basins rho = 1.2 failed"
grep -q '"id": "P1s".*"mirror_of": "P1s", "self_symmetric": true' "$tmp/s.json" ||
    no "rho = 1.2 is not self-symmetric"
d=$(sed -n 's/.*"id": "P1s".*"avg_progression": \([-0-9.e]*\),.*/\1/p' "$tmp/s.json")
awk -v d="$d" 'BEGIN { if (d < 0) d = -d; exit !(d < 1e-11) }' || no "self-symmetric drift $d"

"$CAPSULE" basins --set nu=1.3 --x theta0:-3:3:8 --y dtheta0:-3:3:8 --transient 50 --periods 20 \
    --csv "$tmp/p.csv" --png "$tmp/p.png" >/dev/null || no "basins --png failed"
[ "$(wc -c <"$tmp/p.png")" -gt 20000 ] || no "basins PNG too small"
"$CAPSULE" figure basins --set nu=1.3 --x theta0:-3:3:6 --y dtheta0:-3:3:6 --transient 50 \
    --periods 20 -o "$tmp/f.png" 2>"$tmp/f.err" || no "figure basins failed: $(cat "$tmp/f.err")"
[ "$(wc -c <"$tmp/f.png")" -gt 20000 ] || no "figure basins PNG too small"
grep -q 'go forward' "$tmp/f.err" || no "figure basins note: $(cat "$tmp/f.err")"
"$CAPSULE" basins --x theta0:0:1:2 --y theta0:0:1:2 --csv "$tmp/x.csv" 2>/dev/null
[ $? -eq 2 ] || no "the same axis twice is not refused"
"$CAPSULE" basins --x theta0:0:1:2 --csv "$tmp/x.csv" 2>/dev/null
[ $? -eq 2 ] || no "a missing --y is not refused"

# the census: a cell per parameter pair, counting the attractors of its starts
"$CAPSULE" basins --x rho:0.9:1.2:2 --y nu:1.3:1.3:1 --starts 3 --transient 80 --periods 20 \
    --csv "$tmp/c.csv" --json >"$tmp/c.json" || no "basins --starts failed"
[ "$(head -1 "$tmp/c.csv")" = "rho,nu,attractors,kinds,forward_share,no_period_share,stopped_share" ] ||
    no "census CSV header: $(head -1 "$tmp/c.csv")"
grep -q '^0.9[0-9]*,1.3[0-9]*,2,P1+ P1-,' "$tmp/c.csv" || no "census rho 0.9: $(sed -n 2p "$tmp/c.csv")"
grep -q '^1.2[0-9]*,1.3[0-9]*,1,P1s,0,' "$tmp/c.csv" || no "census rho 1.2: $(sed -n 3p "$tmp/c.csv")"
grep -q '"coexistence": \[{"attractors": 1, "cells": 1}, {"attractors": 2, "cells": 1}\]' "$tmp/c.json" ||
    no "census JSON: $(grep coexistence "$tmp/c.json")"
"$CAPSULE" basins --x theta0:0:1:2 --y nu:1:2:2 --starts 3 --csv "$tmp/x.csv" 2>/dev/null
[ $? -eq 2 ] || no "--starts over theta0 is not refused"

"$CAPSULE" sweep --param nu --from 0.2 --to 0.4 --steps 5 --transient 80 --periods 20 \
    --csv "$tmp/w.csv" || no "sweep failed"
head -1 "$tmp/w.csv" | grep -q ',period,attractor,' || no "sweep CSV has no attractor column"
ids=$(sed 1d "$tmp/w.csv" | cut -d, -f10 | tr '\n' ' ')
[ "$ids" = "P1- P1- P1+ P1+ P1+ " ] || no "nu 0.2..0.4 attractors: $ids"
"$CAPSULE" sweep --param nu --from 0.2 --to 0.4 --steps 2 --transient 80 --periods 20 --json |
    grep -q '"attractor": "P1-"' || no "sweep JSON has no attractor"
"$CAPSULE" map --x rho:0.8:1.2:2 --y nu:1:1.3:2 --transient 50 --periods 20 --csv "$tmp/m.csv" ||
    no "map failed"
head -1 "$tmp/m.csv" | grep -q ',status,attractor' || no "map CSV has no attractor column"
grep -q ',P1s,' "$tmp/m.csv" || no "map: rho = 1.2 is not P1s"
exit $fail
