#!/bin/sh
# The Python module over libcapsule (issue 28), from the build tree (PYTHONPATH=python,
# CAPSULE_LIB=BUILD/libcapsule.so.0) with Debian's python3 and numpy: capsule.run equals
# `capsule run --json` key for key and number for number (avg_progression to the last digit),
# at a preset and with a parameter and an option set; a sweep equals `capsule sweep --csv`
# column for column, a map `capsule map --csv`, a continuation `capsule continue --csv`; a trajectory's phase switches are the
# sample phases' changes; stability's multipliers are `capsule stability --json`'s; bad input
# raises capsule.CapsuleError with the command's message. Skipped (exit 0, said so) only when
# python3-numpy is not installed.
set -u
CAPSULE=${CAPSULE:-build/capsule}
BUILD=$(dirname "$CAPSULE")
PY=python3
[ -x /usr/bin/python3 ] && PY=/usr/bin/python3 # Debian's, where python3-numpy is
if ! "$PY" -c 'import numpy' 2>/dev/null; then
    echo "python.sh: SKIPPED: $PY has no numpy (install python3-numpy: make deps)"
    exit 0
fi
[ -e "$BUILD/libcapsule.so.0" ] || {
    echo "python.sh: no $BUILD/libcapsule.so.0 (make lib)"
    exit 1
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
CAPSULE_LIB=$BUILD/libcapsule.so.0 PYTHONPATH=python CAPSULE=$CAPSULE TMP=$tmp "$PY" - <<'EOF'
import csv, json, math, os, subprocess, sys
import numpy as np
import capsule

CLI, TMP = os.environ['CAPSULE'], os.environ['TMP']
fails = []


def no(msg):
    print('python.sh: ' + msg)
    fails.append(msg)


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def same(a, b):
    """Equal to the bit (NaN equal to NaN, a JSON null to NaN)."""
    if a is None or b is None:
        return (a is None or (isinstance(a, float) and math.isnan(a))) and \
               (b is None or (isinstance(b, float) and math.isnan(b)))
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b


# 1. run: the JSON of capsule run, parsed
for kw, args in (({'preset': 'table2-ps2'}, ['--preset', 'table2-ps2']),
                 ({'preset': 'table2-ps2', 'nu': 1.3, 'tol': 1e-10},
                  ['--preset', 'table2-ps2', '--set', 'nu=1.3', '--tol', '1e-10'])):
    got = capsule.run(**kw)
    want = json.loads(cli('run', *args, '--json').stdout)
    if got != want:
        diff = [k for k in want if got.get(k) != want[k]] + [k for k in got if k not in want]
        no('run(%s) differs from capsule run --json in %s' % (kw, diff))
    elif repr(got['avg_progression']) != repr(want['avg_progression']):
        no('avg_progression %r != %r' % (got['avg_progression'], want['avg_progression']))
    else:
        print('ok: run(%s) == capsule run --json (%d keys, avg_progression %r)'
              % (kw, len(got), got['avg_progression']))

# 2. a sweep against capsule sweep --csv, every numeric column the two share
s = capsule.sweep('nu', 0.4, 1.6, 7, preset='table2-ps2', direction='both')
path = os.path.join(TMP, 'sweep.csv')
r = cli('sweep', '--preset', 'table2-ps2', '--param', 'nu', '--from', '0.4', '--to', '1.6',
        '--steps', '7', '--direction', 'both', '--csv', path)
with open(path, newline='') as f:
    rows = list(csv.DictReader(f))
pairs = {'nu': 'value', 'avg_progression_l': 'avg_progression',
         'avg_progression_cm': 'avg_progression_cm', 'theta_min': 'theta_min',
         'theta_max': 'theta_max', 'stick_fraction': 'stick_fraction', 'period': 'period',
         'transient': 'transient', 'power_W': 'power_W', 'W_in_mgl': 'W_in'}
bad = []
if len(rows) != len(s['value']) or len(rows) != 14:
    bad.append('%d rows, %d values' % (len(rows), len(s['value'])))
for i, row in enumerate(rows[:len(s['value'])]):
    for col, key in pairs.items():
        if col in row and not same(float(row[col]), float(s[key][i])):
            bad.append('%s row %d: %s != %r' % (col, i, row[col], s[key][i]))
    if row['status'] != s['status'][i] or (row['direction'] == 'up') != (s['direction'][i] > 0):
        bad.append('row %d status or direction' % i)
if bad:
    no('sweep differs from capsule sweep --csv: ' + '; '.join(bad[:5]))
else:
    print('ok: sweep == capsule sweep --csv (%d values up and down, %d columns)'
          % (len(rows), len(pairs)))

# 3. a map against capsule map --csv
m = capsule.map('nu:0.5:1.5:3', 'omega:1.5:2.5:2', preset='table2-ps2')
path = os.path.join(TMP, 'map.csv')
cli('map', '--preset', 'table2-ps2', '--x', 'nu:0.5:1.5:3', '--y', 'omega:1.5:2.5:2',
    '--csv', path)
with open(path, newline='') as f:
    lines = [l for l in f if not l.startswith('#')]
rows = list(csv.DictReader(lines))
bad = []
if m['avg_progression'].shape != (2, 3) or len(rows) != 6:
    bad.append('shape %s, %d rows' % (m['avg_progression'].shape, len(rows)))
for row in rows:
    i = int(np.argmin(abs(m['x'] - float(row['nu']))))
    j = int(np.argmin(abs(m['y'] - float(row['omega']))))
    if not same(float(row['avg_progression_l']), float(m['avg_progression'][j, i])):
        bad.append('(%s, %s): %s != %r' % (row['nu'], row['omega'], row['avg_progression_l'],
                                             m['avg_progression'][j, i]))
if bad:
    no('map differs from capsule map --csv: ' + '; '.join(bad[:4]))
else:
    print('ok: map == capsule map --csv (2 x 3, avg_progression to the bit)')

# 4. a trajectory: its events are where the sampled phase changes
t = capsule.trajectory(preset='table2-ps2', periods=3)
ph, tau = t['samples']['phase'], t['samples']['tau']
ev = t['events']
changes = 0
for k in range(1, len(ph)):
    if ph[k] != ph[k - 1]:
        changes += 1
        inside = (ev['tau'] > tau[k - 1]) & (ev['tau'] <= tau[k])
        if not inside.any() or ev['phase'][inside][-1] != ph[k]:
            no('trajectory: the phase changes to %d between tau %r and %r with no event'
               % (ph[k], tau[k - 1], tau[k]))
            break
if len(tau) != 301 or changes == 0 or len(ev['tau']) < changes:
    no('trajectory: %d samples, %d changes, %d events' % (len(tau), changes, len(ev['tau'])))
else:
    print('ok: trajectory: %d samples, %d events, every phase change an event'
          % (len(tau), len(ev['tau'])))

# 5. stability against capsule stability --json
st = capsule.stability(preset='table2-ps2')
want = json.loads(cli('stability', '--preset', 'table2-ps2', '--json').stdout)
mods = [mu['abs'] for mu in want['multipliers']]
if list(abs(st['multipliers'])) != mods and not np.allclose(abs(st['multipliers']), mods,
                                                             rtol=1e-15, atol=0):
    no('stability multipliers %s, capsule stability %s' % (abs(st['multipliers']), mods))
elif st['period'] != want['period']:
    no('stability period %r != %r' % (st['period'], want['period']))
else:
    print('ok: stability: |multipliers| %s, as capsule stability --json' % mods)

# 6. continuation against capsule continue --csv
c = capsule.continuation('nu', 1.0, 1.4, preset='table2-ps2')
path = os.path.join(TMP, 'cont.csv')
cli('continue', '--preset', 'table2-ps2', '--param', 'nu', '--from', '1.0', '--to', '1.4',
    '--csv', path)
with open(path, newline='') as f:
    rows = list(csv.DictReader(f))
pairs = {'branch': c['branch'], 'period': c['period'], 'nu': c['value'],
         'theta': c['state'][:, 0], 'dX': c['state'][:, 3], 'max_abs_mu': c['mod'][:, 0],
         'avg_progression_l': c['progression'], 'power_W': c['power_W']}
bad = [] if len(rows) == len(c['value']) and rows else ['%d rows, %d points'
                                                         % (len(rows), len(c['value']))]
for i, row in enumerate(rows[:len(c['value'])]):
    for col, v in pairs.items():
        if not same(float(row[col]), float(v[i])):
            bad.append('%s row %d: %s != %r' % (col, i, row[col], v[i]))
if bad:
    no('continuation differs from capsule continue --csv: ' + '; '.join(bad[:4]))
else:
    print('ok: continuation == capsule continue --csv (%d points, %d columns)'
          % (len(rows), len(pairs)))

# 7. errors: the command's message, as an exception
for kw, args in (({'nu': -1}, ['--set', 'nu=-1']), ({'tol': 'x'}, ['--tol', 'x']),
                 ({'preset': 'no-such'}, ['--preset', 'no-such']),
                 ({'bogus': 1}, ['--set', 'bogus=1'])):
    msg = cli('run', *args).stderr.strip()
    try:
        capsule.run(**kw)
        no('run(%s) raised nothing' % kw)
    except capsule.CapsuleError as e:
        if 'capsule: ' + str(e) != msg:
            no('run(%s) raised %r, the command says %r' % (kw, str(e), msg))
try:
    capsule.sweep('friction', 0, 1, 3)
    no('a sweep of a choice raised nothing')
except capsule.CapsuleError as e:
    print('ok: errors raise CapsuleError with the command\'s message (%s)' % e)
sys.exit(1 if fails else 0)
EOF
rc=$?
[ "$rc" = 0 ] && echo "python: all checks passed"
exit $rc
