#!/bin/sh
# The energy per period on the command line (docs/MODEL.md 3.0): run's JSON member and its
# balance; a motion that does not travel has an infinite cost (JSON null and "travels":
# false); continue's points carry the same numbers as a run at the same parameters (an orbit's
# pass against a run's window); optimize's map CSV has a row per point with the energy columns,
# and its optimum is not slower than the map's best design; the basins' catalogue gives a
# mirror pair (P1+, P1-) the same energy (docs/MODEL.md 3.1), the run's.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "energy: $*"; fail=1; }

"$CAPSULE" run --json --preset table2-ps2 --set nu=1.3 >"$tmp/run.json" || no "run failed"
"$CAPSULE" run --json --preset table2-ps3 --transient 40 >"$tmp/ps3.json" || no "ps3 run failed"
"$CAPSULE" continue --preset table2-ps2 --param nu --from 1.3 --to 1.32 --csv "$tmp/c.csv" \
    >/dev/null || no "continue failed"
"$CAPSULE" optimize --preset table2-ps2 --param nu:0.5:2.5 --grid 6 --starts 1 --csv "$tmp/o.csv" \
    --json >"$tmp/o.json" || no "optimize failed"
"$CAPSULE" basins --preset table2-ps2 --set nu=1.3 --x theta0:-3:3:3 --y dtheta0:-2:2:3 \
    --csv "$tmp/b.csv" --json >"$tmp/b.json" || no "basins failed"
python3 - "$tmp" <<'PY' || fail=1
import csv, json, math, sys
d = sys.argv[1]
bad = []
run = json.load(open(d + "/run.json"))
e = run["energy"]
for k in ("W_in_mgl", "W_damp_mgl", "W_fric_mgl", "W_in_J", "power_W", "cost_of_transport",
          "speed_per_watt_m_s_W", "balance_rel", "travels"):
    if k not in e:
        bad.append("run: no energy key " + k)
if not abs(e["balance_rel"]) < 1e-9:
    bad.append("run: balance %g of the input" % e["balance_rel"])
if not abs(e["W_in_mgl"] - e["W_damp_mgl"] - e["W_fric_mgl"]) < 1e-9 * e["W_in_mgl"]:
    bad.append("run: input is not damping + friction")
p = run["params"]
mgl = p["m"] * p["g"] * p["l"]
if not abs(e["W_in_J"] - e["W_in_mgl"] * mgl) < 1e-12:
    bad.append("run: W_in_J is not W_in m g l")
if not abs(e["power_W"] - e["W_in_J"] * p["omega_n"] / p["period_tau"]) < 1e-12:
    bad.append("run: power is not W_in_J per period in seconds")
cot = e["W_in_mgl"] / ((p["lambda"] + 1) * run["avg_progression"])
if not (e["travels"] and abs(e["cost_of_transport"] - cot) < 1e-9 * cot):
    bad.append("run: cost of transport %r, expected %r" % (e["cost_of_transport"], cot))
ps3 = json.load(open(d + "/ps3.json"))["energy"]
if ps3["travels"] is not False or ps3["cost_of_transport"] is not None:
    bad.append("ps3: a motion that does not travel: travels %r cost %r" % (ps3["travels"],
               ps3["cost_of_transport"]))
rows = list(csv.DictReader(open(d + "/c.csv")))
first = rows[0]
if float(first["nu"]) != 1.3:
    bad.append("continue: first point at nu = %s" % first["nu"])
for k in ("W_in_mgl", "power_W", "cost_of_transport"):
    if not abs(float(first[k]) - {"W_in_mgl": e["W_in_mgl"], "power_W": e["power_W"],
                                  "cost_of_transport": e["cost_of_transport"]}[k]) < 1e-7 * float(first[k]):
        bad.append("continue: %s %s differs from run's" % (k, first[k]))
orows = list(csv.DictReader(open(d + "/o.csv")))
if len(orows) != 6 or "cost_of_transport" not in orows[0]:
    bad.append("optimize: %d map rows, columns %s" % (len(orows), list(orows[0])))
o = json.load(open(d + "/o.json"))
best = max(float(r["speed_m_s"]) for r in orows if r["verdict"] == "ok")
if not o["optimum"]["speed_m_s"] >= best:
    bad.append("optimize: optimum %g slower than the map's %g" % (o["optimum"]["speed_m_s"], best))
if not abs(o["optimum"]["params"]["nu"] - 1.39007) < 1e-4:
    bad.append("optimize: optimum at nu = %g" % o["optimum"]["params"]["nu"])
cat = {a["id"]: a["energy"] for a in json.load(open(d + "/b.json"))["attractors"]}
if set(cat) != {"P1+", "P1-"}:
    bad.append("basins: attractors %s" % sorted(cat))
else:
    for k in ("W_in_mgl", "W_damp_mgl", "W_fric_mgl", "power_W", "cost_of_transport"):
        a, b, r = cat["P1+"][k], cat["P1-"][k], e[k]
        if not (abs(a - b) < 1e-8 * abs(a) and abs(a - r) < 1e-7 * abs(a)):
            bad.append("basins: %s of P1+ %r, P1- %r, run %r" % (k, a, b, r))
for b in bad:
    print("energy: " + b)
sys.exit(1 if bad else 0)
PY
[ "$fail" = 0 ] && echo "energy: ok"
exit $fail
