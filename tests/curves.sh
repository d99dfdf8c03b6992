#!/bin/sh
# capsule continue --param2 and capsule figure curves end to end:
#  - the JSON has the keys of issue 26 (curves: [{kind, points: [{rho: v, nu: v, stable,
#    multipliers, ...}], special: [{kind, rho: v, nu: v}]}]), parses, and has the pitchfork
#    curve of Table 2 PS1 through rho = 1.0057 at nu = 0.8 with both ends at the box's edge;
#    its CSV has a row per point of the JSON and the text names the curve and its ends;
#  - --curve KIND follows that one curve only;
#  - bad input: exit 2 with one line (the same parameter twice, a missing or empty range, an
#    unknown kind, --curve without --param2, a parameter that is not one, a range out of
#    bounds, a box whose work is far above the limit);
#  - the figure kind writes a PNG of some size.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "curves: $*"; fail=1; }

args="--preset table2-ps1 --param rho --from 0.95 --to 1.1 --param2 nu --from2 0.6 --to2 1.0"
# shellcheck disable=SC2086
"$CAPSULE" continue $args --json >"$tmp/c.json" 2>"$tmp/e" || no "continue --json failed: $(cat "$tmp/e")"
for k in '"curves": \[' '"kind": "pitchfork"' '"points": \[' '{"rho": ' '"nu": ' '"stable": ' \
    '"multipliers": \[{"re": ' '"special": \[' '"ends": \[' '"param2": "nu"'; do
    grep -q "$k" "$tmp/c.json" || no "no $k in the JSON"
done
if command -v python3 >/dev/null 2>&1; then
    python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))
c = [x for x in d["curves"] if x["kind"] == "pitchfork"][0]
s = c["start"]
assert abs(s["rho"] - 1.0057319) < 1e-6 and s["nu"] == 0.8, s
assert [e["stop"] for e in c["ends"]] == ["range", "range"], c["ends"]
assert sorted(e["nu"] for e in c["ends"]) == [0.6, 1.0], c["ends"]
assert all(abs(p["rho"] - 1.005) < 0.002 for p in c["points"])' "$tmp/c.json" 2>"$tmp/e" ||
        no "the JSON does not hold the pitchfork curve: $(tail -1 "$tmp/e")"
fi
# shellcheck disable=SC2086
"$CAPSULE" continue $args --csv "$tmp/c.csv" >"$tmp/c.txt" || no "continue (text) failed"
head -1 "$tmp/c.csv" | grep -q '^curve,kind,period,rho,nu,theta,dtheta,X,dX,stable,' ||
    no "CSV header: $(head -1 "$tmp/c.csv")"
rows=$(($(wc -l <"$tmp/c.csv") - 1))
npts=$(grep -c '{"rho": .*"state"' "$tmp/c.json")
[ "$rows" = "$npts" ] || no "CSV has $rows rows, JSON $npts points"
grep -q "^curve 0 .*pitchfork" "$tmp/c.txt" || grep -q "pitchfork (period 1)" "$tmp/c.txt" ||
    no "the text has no pitchfork curve"
grep -q "ends at rho = " "$tmp/c.txt" || no "the text does not give the curves' ends"
# one curve only
# shellcheck disable=SC2086
n=$("$CAPSULE" continue $args --curve pitchfork --summary | grep -c "^curve ")
[ "$n" = 1 ] || no "--curve pitchfork followed $n curves"
# bad input
for bad in "--param rho --from 0.9 --to 1.1 --param2 rho --from2 0.6 --to2 1" \
    "--param rho --from 0.9 --to 1.1 --param2 nu --from2 0.6" \
    "--param rho --from 0.9 --to 1.1 --param2 nu --from2 0.6 --to2 0.6" \
    "--param rho --from 0.9 --to 1.1 --param2 nu --from2 0.6 --to2 1 --curve nonsense" \
    "--param rho --from 0.9 --to 1.1 --curve pitchfork" \
    "--param rho --from 0.9 --to 1.1 --param2 theta0 --from2 0 --to2 1" \
    "--param rho --from 0.9 --to 1.1 --param2 nu --from2 -1 --to2 1" \
    "--param rho --from 0.9 --to 1.1 --param2 nu --from2 0.6 --to2 1e6"; do
    # shellcheck disable=SC2086
    "$CAPSULE" continue --preset table2-ps1 $bad >/dev/null 2>"$tmp/e"
    rc=$?
    [ "$rc" = 2 ] && [ "$(wc -l <"$tmp/e")" = 1 ] || no "'$bad': exit $rc, $(cat "$tmp/e")"
done
# the figure
"$CAPSULE" figure curves --preset table2-ps1 --x rho:0.95:1.1:7 --y nu:0.6:1.0:5 \
    -o "$tmp/f.png" 2>"$tmp/f.err" || no "figure curves failed: $(cat "$tmp/f.err")"
[ "$(wc -c <"$tmp/f.png" 2>/dev/null || echo 0)" -gt 30000 ] || no "the figure is missing or small"
grep -q "curves, .* codimension-two points" "$tmp/f.err" || no "the figure's note: $(cat "$tmp/f.err")"
"$CAPSULE" figure curves --preset table2-ps1 --x rho:0.95:1.1:3 --y nu:0.6:1.0:3 --curve nonsense \
    -o "$tmp/g.png" 2>"$tmp/e"
rc=$?
[ "$rc" = 2 ] && [ "$(wc -l <"$tmp/e")" = 1 ] || no "figure --curve nonsense: exit $rc, $(cat "$tmp/e")"
[ "$fail" = 0 ] && echo "curves.sh: ok"
exit $fail
