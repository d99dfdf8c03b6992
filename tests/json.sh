#!/bin/sh
# Every command's --json is one valid JSON document (RFC 8259, read by python's json module with
# NaN and Infinity refused and the bytes decoded as strict UTF-8), whatever the run did: a
# steady state, a lift-off or failed Newton run (their status objects), a sweep through
# lift-off, a census, a continuation to lift-off, a preset whose name is not UTF-8 and holds a
# quote, a backslash and a control character. Each document has the keys its command's readers
# rely on. Every command whose --help offers --json must appear below.
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$PWD/$CAPSULE" ;; esac
export CAPSULE_PRESET_DIR="$PWD/presets"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "json: $*"; fail=1; }
short="--transient 3 --periods 3"

# a preset named with an invalid UTF-8 byte, a quote, a backslash and a control character
sed "s/^name = table1-ps1/name = bad$(printf '\377')\"q\\\\$(printf '\001')x/" \
    presets/table1-ps1.ini >"$tmp/bad.ini"

# check NAME EXIT KEYS ARGS...: the command exits EXIT, its stdout is one JSON object with KEYS
check() {
    name=$1 want=$2 keys=$3
    shift 3
    "$CAPSULE" "$@" >"$tmp/$name.json" 2>"$tmp/$name.err"
    got=$?
    [ "$got" = "$want" ] || no "$name: exit $got, expected $want: $(head -c 300 "$tmp/$name.err")"
    python3 - "$tmp/$name.json" "$keys" <<'EOF' || no "$name: $*"
import json, sys
def refuse(c):
    raise ValueError("not JSON: " + c)
try:
    data = open(sys.argv[1], "rb").read()
    doc = json.loads(data.decode("utf-8", "strict"), parse_constant=refuse)
except Exception as e:
    print("json: %s: %s" % (sys.argv[1].rsplit("/", 1)[-1], e))
    sys.exit(1)
missing = [k for k in sys.argv[2].split() if k not in doc]
if not isinstance(doc, dict) or missing or not data.endswith(b"}\n"):
    print("json: %s: keys %s missing, or not one object ending in a newline" % (sys.argv[1], missing))
    sys.exit(1)
EOF
    echo "$name" >>"$tmp/done"
    echo "$1" >>"$tmp/commands"
}

check run 0 "status status_message avg_progression poincare params" run --json $short
check run-converged 0 "transient transient_converge" run --json --periods 3
check run-liftoff 1 "status status_tau final_state" run --json --set h=3.5
check run-badname 0 "preset" run --preset "$tmp/bad.ini" --json $short
grep -q '"preset": "bad\\ufffd\\"q\\\\\\u0001x"' "$tmp/run-badname.json" ||
    no "the preset name is not escaped: $(grep preset "$tmp/run-badname.json")"
check sweep 0 "param points params" sweep --json --param h --from 2.5 --to 3.6 --steps 3 \
    --direction both --ic follow $short
check sweep-stability 0 "points" sweep --json --param nu --from 0.5 --to 1.3 --steps 2 --stability $short
check basins 0 "x y attractors cells" basins --json --x theta0:-3:3:3 --y dtheta0:-2:2:3 \
    --csv "$tmp/b.csv" --transient 10 --periods 6
check basins-census 0 "coexistence combinations" basins --json --x rho:0.5:1.2:2 --y nu:0.5:1.5:2 \
    --starts 2 --csv "$tmp/c.csv" --transient 10 --periods 6
check continue 0 "branches param" continue --json --param h --from 1 --to 4 --max-points 100
check curves 0 "curves param param2 start2" continue --json --preset table2-ps1 --param rho --from 0.95 \
    --to 1.1 --param2 nu --from2 0.6 --to2 1.0
check stability 0 "status orbit multipliers monodromy" stability --json
check stability-noconv 1 "status orbit" stability --json --set rho=0.6 --set nu=0.113877551020408 --period 1
check stability-liftoff 1 "status status_message orbit" stability --json --set h=3.5
grep -q '"status": "liftoff"' "$tmp/stability-liftoff.json" || no "stability-liftoff: no liftoff status"
grep -q '"orbit": null' "$tmp/stability-noconv.json" || no "stability-noconv: an orbit that was not found"
check lyapunov 0 "exponents annihilated" lyapunov --json --periods 30 --transient 10
check lyapunov-liftoff 1 "status exponents" lyapunov --json --set h=3.5 --periods 30
check replay 0 "final_state changes" replay table1-ps1 --json --change 10 rho=0.8 --tau-end 40 $short
check replay-liftoff 1 "status status_message status_tau" replay table1-ps1 --json --change 10 h=3.5 --tau-end 40 $short
grep -q '"status": "liftoff"' "$tmp/replay-liftoff.json" || no "replay-liftoff: status is not the name liftoff"
check info 0 "params equilibria hb_amplitudes" info --json
check optimize 0 "optimum unconstrained ranges constraints search pareto" optimize --json \
    --param nu:1:2 --grid 4 --starts 1 --pareto speed,cost
check optimize-none 0 "optimum unconstrained" optimize --json --param nu:1:2 --grid 3 --starts 1 \
    --theta-range 0:0.1
grep -q '"optimum": null' "$tmp/optimize-none.json" || no "optimize-none: an optimum that meets no bound"

# every command with a --json option was checked above
for c in $("$CAPSULE" --help | awk '/^  [a-z]/ { print $1 }'); do
    "$CAPSULE" "$c" --help 2>/dev/null | grep -q -- '--json' || continue
    grep -qx "$c" "$tmp/commands" || no "capsule $c has --json but no check here"
done
[ "$(wc -l <"$tmp/done")" -ge 17 ] || no "not every check ran"
[ "$fail" = 0 ] && echo "json: every command's --json is valid JSON"
exit $fail
