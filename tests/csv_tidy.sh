#!/bin/sh
# Every CSV the program writes is tidy (issue 28): run --csv, replay --csv, sweep --csv (and
# with --stability), sweep --poincare, map --csv (and with --stability), basins --csv (and the
# census), continue --csv, continue --param2 --csv and optimize --csv, each read with Python's
# csv module: the first line is the header (no comment line), of unique identifiers; every row
# has a field per column and no empty field (not computed: nan); a column is of one type, and
# the integer and text columns are the ones expected (the rest parse as floats, nan and inf
# included); the names say their units (avg_progression_l and _cm, never a bare
# avg_progression). The Poincare table has one row per distinct cycle point: K rows for a
# K-cycle (2 for the period-2 orbit at rho 0.6, nu 0.1139), the JSON's theta_poincare values. map's and basins' settings are in FILE.json beside the CSV (the command line, the
# method, tol, transient, the parameters, every header column with a unit), none beside a
# FIFO. The sweep's --csv values are those of --json.
set -u
CAPSULE=${CAPSULE:-build/capsule}
PY=python3
[ -x /usr/bin/python3 ] && PY=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() {
    echo "csv_tidy.sh: $*"
    fail=1
}
c() { # c NAME ARGS...: run capsule ARGS, which must succeed
    name=$1
    shift
    "$CAPSULE" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err" ||
        no "capsule $* failed: $(head -3 "$tmp/$name.err")"
}
P2="--preset table2-ps2"
c run run $P2 --periods 3 --csv "$tmp/run.csv"
c replay replay table2-ps2 --periods 3 --csv "$tmp/replay.csv"
c sweep sweep $P2 --param nu --from 0.5 --to 1.5 --steps 4 --direction both --csv "$tmp/sweep.csv" \
    --poincare "$tmp/poincare.csv"
c sweepj sweep $P2 --param nu --from 0.5 --to 1.5 --steps 4 --direction both --json
c sweeps sweep --set nu=1.3 --param rho --from 0.85 --to 0.9 --steps 2 --stability \
    --csv "$tmp/sweep_stab.csv"
c sweepk sweep --set rho=0.6 --param nu --from 0.1139 --to 0.1139 --steps 1 --poincare "$tmp/p2.csv"
c map map $P2 --x nu:0.5:1.5:3 --y omega:1.5:2.5:2 --csv "$tmp/map.csv"
c maps map --set nu=1.3 --x rho:0.85:0.9:2 --y mu:0.01:0.1:2 --stability --csv "$tmp/map_stab.csv"
c basins basins $P2 --x theta0:-2:2:3 --y dtheta0:-1:1:2 --csv "$tmp/basins.csv"
c census basins --x rho:0.9:1.2:2 --y nu:1.3:1.3:1 --starts 2 --transient 40 --periods 10 \
    --csv "$tmp/census.csv"
c cont continue $P2 --param nu --from 1.3 --to 1.32 --csv "$tmp/continue.csv"
c curves continue --preset table2-ps1 --param rho --from 0.95 --to 1.1 --param2 nu --from2 0.6 \
    --to2 1.0 --csv "$tmp/curves.csv"
c opt optimize $P2 --param nu:0.5:2.5 --grid 4 --starts 1 --csv "$tmp/optimize.csv"
mkfifo "$tmp/fifo.csv"
cat "$tmp/fifo.csv" >"$tmp/fifo.out" &
c fifo map $P2 --x nu:0.5:1.5:2 --y omega:1.5:2.5:1 --csv "$tmp/fifo.csv"
wait
[ -e "$tmp/fifo.json" ] && no "a sidecar beside a FIFO"
head -1 "$tmp/fifo.out" | grep -q '^nu,omega,' || no "the FIFO's CSV: $(head -1 "$tmp/fifo.out")"

"$PY" - "$tmp" <<'EOF' || fail=1
import csv, json, math, os, re, sys
d = sys.argv[1]
bad = []
# the columns that hold integers and text; every other column holds floats
INT = {'phase', 'period', 'transient', 'k', 'branch', 'stable', 'pareto', 'curve', 'attractors'}
TEXT = {'direction', 'status', 'attractor', 'verdict', 'sequence', 'special', 'kinds', 'kind'}


def number(v):
    try:
        float(v)
        return True
    except ValueError:
        return False


def check(name, want_rows=None):
    path = os.path.join(d, name + '.csv')
    with open(path, newline='') as f:
        first = f.readline()
        f.seek(0)
        rows = list(csv.reader(f))
    if first.startswith('#'):
        bad.append('%s: starts with a comment line %r' % (name, first[:40]))
        return None
    head, body = rows[0], rows[1:]
    if len(set(head)) != len(head):
        bad.append('%s: repeated columns %s' % (name, head))
    for col in head:
        if not re.match(r'^[A-Za-z_][A-Za-z0-9_]*$', col):
            bad.append('%s: column %r is not an identifier' % (name, col))
        if col == 'avg_progression':
            bad.append('%s: avg_progression without its unit' % name)
    if not body or (want_rows is not None and len(body) != want_rows):
        bad.append('%s: %d rows, expected %s' % (name, len(body), want_rows or 'some'))
    for i, row in enumerate(body):
        if len(row) != len(head):
            bad.append('%s row %d: %d fields, %d columns' % (name, i + 2, len(row), len(head)))
            return None
        for col, v in zip(head, row):
            if v == '':
                bad.append('%s row %d: %s is empty' % (name, i + 2, col))
            elif col in TEXT:
                if number(v) and v != 'nan':
                    bad.append('%s row %d: %s = %r is a number' % (name, i + 2, col, v))
            elif col in INT:
                if not re.match(r'^-?[0-9]+$', v) and v != 'nan':
                    bad.append('%s row %d: %s = %r is not an integer' % (name, i + 2, col, v))
            elif not number(v):
                bad.append('%s row %d: %s = %r is not a number' % (name, i + 2, col, v))
    print('ok: %s.csv: %d columns, %d rows' % (name, len(head), len(body)))
    return [dict(zip(head, r)) for r in body]


sides = {}
for name, n in (('run', 301), ('replay', None), ('sweep', 8), ('poincare', None),
                ('sweep_stab', 2), ('p2', 2), ('map', 6), ('map_stab', 4), ('basins', 6),
                ('census', 2), ('continue', None), ('curves', None), ('optimize', None)):
    rows = check(name, n)
    if name in ('map', 'map_stab', 'basins', 'census'):
        side = os.path.join(d, name + '.json')
        try:
            s = json.load(open(side))
        except (OSError, ValueError) as e:
            bad.append('%s: no sidecar JSON: %s' % (name, e))
            continue
        head = next(csv.reader(open(os.path.join(d, name + '.csv'))))
        if [c['name'] for c in s.get('columns', [])] != head:
            bad.append('%s.json: columns %s, the CSV %s' % (name, s.get('columns'), head))
        if any(c['unit'] is None for c in s.get('columns', [])):
            bad.append('%s.json: a column without a unit: %s' % (name, s['columns']))
        for k in ('command', 'version', 'method', 'tol', 'transient', 'periods', 'params',
                  'grid'):
            if k not in s:
                bad.append('%s.json: no %r' % (name, k))
        if s.get('command', [None, None])[:2] != ['capsule', 'basins' if name in (
                'basins', 'census') else 'map'] or s.get('csv') != name + '.csv':
            bad.append('%s.json: command %s, csv %s' % (name, s.get('command'), s.get('csv')))
    if name == 'sweep' and rows:
        pts = json.load(open(os.path.join(d, 'sweepj.out')))['points']
        for r, p in zip(rows, pts):
            if (float(r['avg_progression_l']) != p['avg_progression']
                    or float(r['avg_progression_cm']) != p['avg_progression_cm']
                    or int(r['period']) != p['period']):
                bad.append('sweep: CSV row %s differs from the JSON point %s' % (r, p))
                break
        sides['sweep'] = (rows, pts)
    if name in ('poincare', 'p2') and rows:
        # one row per distinct cycle point: K rows of k = 0..K-1 for a K-cycle
        by = {}
        for r in rows:
            by.setdefault((r[next(iter(r))], r['direction']), []).append(r)
        for key, rs in by.items():
            K = int(rs[0]['period'])
            ks = [int(r['k']) for r in rs]
            if K > 0 and ks != list(range(K)):
                bad.append('%s %s: k %s for a %d-cycle' % (name, key, ks, K))
        if name == 'poincare':
            pts = sides['sweep'][1]
            thetas = {(p['value'], p['direction']): p['theta_poincare'] for p in pts}
            for r in rows:
                key = (float(r['nu']), r['direction'])
                if float(r['theta']) != thetas[key][int(r['k'])]:
                    bad.append('poincare: %s is not the JSON\'s theta_poincare' % r)
                    break
            if len(rows) != sum(p['period'] or len(p['theta_poincare']) for p in pts):
                bad.append('poincare: %d rows for periods %s' % (len(rows),
                           [p['period'] for p in pts]))
        elif [(r['period'], r['k']) for r in rows] != [('2', '0'), ('2', '1')]:
            bad.append('p2: the 2-cycle at rho 0.6, nu 0.1139: %s' % rows)
for b in bad:
    print('csv_tidy.sh: ' + b)
sys.exit(1 if bad else 0)
EOF
[ "$fail" = 0 ] && echo "csv_tidy: all checks passed"
exit $fail
