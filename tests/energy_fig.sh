#!/bin/sh
# The energy figures (issue 25): capsule figure energy plots at each value the input power of
# a plain run there (its --data rows are the points it draws: the power at nu = 1 against
# capsule run --set nu=1 --json, and a cost left out where the run does not travel); capsule map
# --png --value cost refuses a bad value or a missing --png (exit 2 naming --value) and draws
# other pixels than the progression map of the same grid, with the no-data entry for cells
# that do not travel.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "energy_fig: $*"; fail=1; }

"$CAPSULE" figure energy --preset table2-ps2 --param nu --from 0.5 --to 1.5 --steps 3 \
    --data "$tmp/e.csv" -o "$tmp/e.png" 2>"$tmp/e.err" || no "figure energy failed: $(cat "$tmp/e.err")"
[ -s "$tmp/e.png" ] || no "figure energy wrote no PNG"
"$CAPSULE" run --preset table2-ps2 --set nu=1 --json >"$tmp/run.json" || no "run failed"
python3 - "$tmp" <<'PY' || fail=1
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(l for l in open(d + "/e.csv") if not l.startswith("#")))
at = [r for r in rows if abs(float(r["nu"]) - 1) < 1e-12]
run = json.load(open(d + "/run.json"))["energy"]["power_W"]
if len(at) != 1:
    sys.exit("energy_fig: the figure has no point at nu = 1 (%d rows)" % len(rows))
fig = float(at[0]["power_W"])
if not abs(fig - run) <= 1e-8 * abs(run):
    sys.exit("energy_fig: power at nu = 1: figure %r, run %r" % (fig, run))
PY

# a sweep across the no-drift value of rho (Table 2 PS2: rho above 1 does not travel) counts
# the points it leaves out of the cost panel
"$CAPSULE" figure energy --preset table2-ps2 --param rho --from 0.9 --to 1.2 --steps 4 \
    -o "$tmp/r.png" 2>"$tmp/r.err" || no "figure energy over rho failed: $(cat "$tmp/r.err")"

grid="--preset table2-ps2 --x rho:0.6:1.4:6 --y nu:0.5:2:5 --threads 2"
for bad in speed "" nan; do
    "$CAPSULE" map $grid --csv "$tmp/b.csv" --png "$tmp/b.png" --value "$bad" 2>"$tmp/b.err"
    rc=$?
    [ $rc -eq 2 ] || no "--value '$bad': exit $rc, not 2"
    grep -q -- "--value" "$tmp/b.err" || no "--value '$bad': the error does not name --value"
    [ -e "$tmp/b.png" ] && no "--value '$bad' wrote a PNG"
done
"$CAPSULE" map $grid --csv "$tmp/b.csv" --value cost 2>"$tmp/b.err"
rc=$?
[ $rc -eq 2 ] || no "--value without --png: exit $rc, not 2"
grep -q -- "--value" "$tmp/b.err" || no "--value without --png: the error does not name --value"
"$CAPSULE" map $grid --csv "$tmp/p.csv" --png "$tmp/p.png" 2>/dev/null || no "map --png failed"
"$CAPSULE" map $grid --csv "$tmp/q.csv" --png "$tmp/q.png" --value progression 2>/dev/null ||
    no "map --value progression failed"
"$CAPSULE" map $grid --csv "$tmp/c.csv" --png "$tmp/c.png" --value cost 2>/dev/null ||
    no "map --value cost failed"
"$CAPSULE" map $grid --csv "$tmp/w.csv" --png "$tmp/w.png" --value power 2>/dev/null ||
    no "map --value power failed"
cmp -s "$tmp/p.png" "$tmp/q.png" || no "--value progression differs from the default map"
python3 - "$tmp" <<'PY' || fail=1
import csv, sys, zlib, struct
d = sys.argv[1]
def pixels(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit("energy_fig: %s is not a PNG" % path)
    i, idat, w = 8, b"", 0
    while i < len(data):
        n, kind = struct.unpack(">I4s", data[i:i + 8])
        if kind == b"IHDR":
            w, h = struct.unpack(">II", data[i + 8:i + 16])
        if kind == b"IDAT":
            idat += data[i + 8:i + 8 + n]
        i += 12 + n
    return (w, h), zlib.decompress(idat)
sp, p = pixels(d + "/p.png")
sc, c = pixels(d + "/c.png")
sw, w = pixels(d + "/w.png")
if sp != sc or p == c or c == w:
    sys.exit("energy_fig: the cost map's pixels are those of another map")
rows = list(csv.DictReader(l for l in open(d + "/c.csv") if not l.startswith("#")))
if not any(r["cost_of_transport"] == "inf" for r in rows):
    sys.exit("energy_fig: no point of the grid fails to travel: the no-data colour is not tried")
PY
exit $fail
