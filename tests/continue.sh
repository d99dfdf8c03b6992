#!/bin/sh
# capsule continue and capsule figure continuation end to end:
#  - the JSON has the keys of issue 12 (branches, period, points with param, state, stable,
#    multipliers, avg_progression, stick_fraction; special with kind and param), the optimum
#    of Table 2 PS2's nu branch at 1.3900712 (to 1e-6 here; the unit test holds it to 1e-8),
#    every point's state at X = 0, and a text and CSV output that agree with it;
#  - the orbit at the branch's end is a fixed point of `capsule run` started there;
#  - a branch that reaches lift-off stops there and says so (kind liftoff, stop liftoff), at
#    h = 3.44301 (test_continue: the orbit exists just below and not just above);
#  - the period-doubling case switches to a period-2 branch;
#  - bad input: exit 2 with one line; the figure kind writes a PNG of some size;
#  - issue 22.5: a range to 1e10 is refused at once with a work estimate (exit 2; it ran for
#    over 400 s), and one to 1e20 starts under --no-work-limit (it failed with Delta <= 0);
#    issue 22.6: the optimum to 50 is the optimum to 5.1 (it moved by 4e-5 silently).
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "continue: $*"; fail=1; }

"$CAPSULE" continue --preset table2-ps2 --from 2 --to 1 --json >"$tmp/c.json" 2>"$tmp/c.err" ||
    no "continue failed: $(cat "$tmp/c.err")"
for k in '"branches": \[' '"period": 1' '"points": \[' '"param": ' '"state": \[' '"stable": true' \
    '"multipliers": \[{"re": ' '"avg_progression": ' '"stick_fraction": ' '"special": \[' \
    '"kind": "optimum"' '"reduced_state"'; do
    grep -q "$k" "$tmp/c.json" || no "no $k in the JSON"
done
opt=$(sed -n 's/.*"kind": "optimum", "param": \([0-9.e+-]*\).*/\1/p' "$tmp/c.json" | head -1)
awk -v v="$opt" 'BEGIN { d = v - 1.3900712; if (d < 0) d = -d; exit !(d < 1e-6) }' ||
    no "the optimum is at nu = '$opt', not 1.3900712"
# every state has X = 0 (its third component)
bad=$(grep -o '"state": \[[^]]*\]' "$tmp/c.json" | awk -F', ' '$3 != "0" { n++ } END { print n + 0 }')
[ "$bad" = 0 ] || no "$bad states with X != 0"
# the text and the CSV
"$CAPSULE" continue --preset table2-ps2 --from 2 --to 1 --csv "$tmp/c.csv" >"$tmp/c.txt" ||
    no "continue (text) failed"
grep -q "optimum .* nu = 1.39007" "$tmp/c.txt" || no "the text has no optimum line"
grep -q "reduced state (theta, theta', X')" "$tmp/c.txt" || no "the text does not name the reduced state"
head -1 "$tmp/c.csv" | grep -q '^branch,period,nu,theta,dtheta,X,dX,stable,mu1_re' ||
    no "CSV header: $(head -1 "$tmp/c.csv")"
rows=$(($(wc -l <"$tmp/c.csv") - 1))
npts=$(grep -c '{"param": ' "$tmp/c.json")
[ "$rows" = "$npts" ] || no "CSV has $rows rows, JSON $npts points"
# the end of the branch (nu = 1 exactly) is a fixed point of capsule run
set -- $(awk -F, '$3 == 1 { print $4, $5, $7; exit }' "$tmp/c.csv")
[ -n "${3:-}" ] || no "no point at nu = 1 in the CSV"
set -- $1 $2 $3 $("$CAPSULE" run --preset table2-ps2 --set nu=1 --set theta0="$1" --set dtheta0="$2" \
    --set dX0="$3" --transient 0 --periods 1 --json | sed -n '/"poincare"/,/]]/p' | sed -n 2p |
    tr -d '[]' | tr ',' ' ')
awk -v a="$1" -v b="$2" -v c="$3" -v x="$4" -v y="$5" -v z="$7" 'BEGIN {
    d = a - x; if (d < 0) d = -d; e = b - y; if (e < 0) e = -e; f = c - z; if (f < 0) f = -f;
    if (d > 1e-9 || e > 1e-9 || f > 1e-9) { print "residual", d, e, f; exit 1 } }' ||
    no "the branch's end is not a fixed point of capsule run"
# lift-off: Table 1 PS1 over h, on the symmetric branch past the pitchfork
"$CAPSULE" continue --param h --from 1 --to 6 --json >"$tmp/h.json" || no "the h branch failed"
grep -q '"stop": "liftoff"' "$tmp/h.json" || no "no branch stops at lift-off"
grep -q '"kind": "liftoff", "param": 3.44301' "$tmp/h.json" || no "no lift-off at h = 3.44301"
grep -q '"kind": "pitchfork", "param": 3.20607' "$tmp/h.json" || no "no pitchfork at h = 3.20607"
"$CAPSULE" continue --param h --from 1 --to 6 --summary | grep -q "lift-off" ||
    no "the text does not say lift-off"
# period doubling: Table 2 PS1 at rho 0.6 over nu
"$CAPSULE" continue --preset table2-ps1 --set rho=0.6 --param nu --from 0.8 --to 0.2 --summary \
    >"$tmp/pd.txt" || no "the PD branch failed"
grep -q "period-doubling  nu = 0.25749" "$tmp/pd.txt" || no "no period doubling at nu = 0.25749"
grep -q "^branch 1 .*period 2" "$tmp/pd.txt" || no "no period-2 branch"
# bad input
for args in "--from 1 --to 2" "--param rho --from 1 --to 1" "--param rho --from -1 --to 1" \
    "--param rho --from 0.5 --to 1 --set friction=sign" "--param theta0 --from 0 --to 1" \
    "--param rho --from 0.5 --to 1 --period 0"; do
    # shellcheck disable=SC2086
    "$CAPSULE" continue $args >/dev/null 2>"$tmp/e"
    rc=$?
    [ "$rc" = 2 ] && [ "$(wc -l <"$tmp/e")" = 1 ] || no "'$args': exit $rc, $(cat "$tmp/e")"
done
# issue 22.5: huge ranges
timeout 20 "$CAPSULE" continue --preset table2-ps2 --from 0.5 --to 1e10 >/dev/null 2>"$tmp/e"
rc=$?
[ "$rc" = 2 ] && grep -q "rhs evaluations" "$tmp/e" || no "--to 1e10: exit $rc, $(cat "$tmp/e")"
timeout 60 "$CAPSULE" continue --preset table2-ps2 --from 0.5 --to 1e20 --no-work-limit \
    --max-points 40 --summary >"$tmp/big.txt" 2>"$tmp/e" || no "--to 1e20 failed: $(cat "$tmp/e")"
grep -q "largest number of points" "$tmp/big.txt" || no "--to 1e20 did not follow the branch"
# issue 22.6: the same optimum whatever the range
o1=$("$CAPSULE" continue --preset table2-ps2 --from 0.5 --to 5.1 --summary | grep optimum)
o2=$("$CAPSULE" continue --preset table2-ps2 --from 0.5 --to 50 --summary | grep optimum)
[ "$o1" = "$o2" ] || no "the optimum to 5.1 and to 50 differ: $o1 / $o2"
# the figure
"$CAPSULE" figure continuation --preset table2-ps2 --param nu --from 2 --to 1 --steps 11 --mirror \
    -o "$tmp/f.png" 2>"$tmp/f.err" || no "figure continuation failed: $(cat "$tmp/f.err")"
[ "$(wc -c <"$tmp/f.png" 2>/dev/null || echo 0)" -gt 30000 ] || no "the figure is missing or small"
[ "$fail" = 0 ] && echo "continue.sh: ok"
exit $fail
