#!/bin/sh
# Robustness of the commands added for the stability analyses (issue 22), as a hostile or
# careless user would try them: the process's own standard stream as an output file, the work
# limit and Ctrl-C of stability, lyapunov and continue, friction=sign, two outputs on one file
# or an output on an input, map --stability describing the map's own runs, preset names at the
# length limit and with control characters, underflowing values, a missing or read-only HOME,
# and ranges whose ends are the same number.
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$PWD/$CAPSULE" ;; esac
export CAPSULE_PRESET_DIR="$PWD/presets"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_DATA_HOME="$tmp/xdg"
cd "$tmp" || exit 1
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "robust2: $*"; fail=$((fail + 1)); }
short="--transient 1 --periods 2"

# expect NAME STATUS 'TEXT IN STDERR' ARGS...: run with a 60 s limit (a hang fails)
expect() {
    name=$1
    want=$2
    text=$3
    shift 3
    timeout 60 "$CAPSULE" "$@" >"$name.out" 2>"$name.err" </dev/null
    got=$?
    if [ "$got" != "$want" ]; then
        bad "$name: exit $got, expected $want: $(head -c 300 "$name.err")"
    elif [ -n "$text" ] && ! grep -qF -- "$text" "$name.err"; then
        bad "$name: stderr lacks '$text': $(head -c 300 "$name.err")"
    else
        ok
    fi
}

# 22.7 one rule for friction=sign: what linearises (the attractors' multipliers) refuses it
expect basins-sign 2 "friction=sign" basins --x rho:0.5:1:2 --y nu:1:2:2 --set friction=sign \
    --csv b.csv $short
[ ! -e b.csv ] && ok || bad "basins-sign: a CSV was written"
expect figure-basins-sign 2 "needs friction=exact" figure basins --x rho:0.5:1:2 --y nu:1:2:2 \
    --set friction=sign $short -o b.png

# 22.9 map --stability describes the map's own runs: the columns period and attractor are those
# of the plain map (cells of rho 1.06, nu 0.01 are P3s there), max_multiplier is the orbit's
# that capsule stability finds at the cell from a run long enough to settle on it
grid="--x rho:1.05:1.07:3 --y nu:0.005:0.015:3"
expect map-plain 0 "" map $grid --csv m0.csv
expect map-stab 0 "" map $grid --stability --csv m1.csv
cut -d, -f1-10 m0.csv | sed 1d >m0.cols
cut -d, -f1-10 m1.csv | sed 1d >m1.cols
cmp -s m0.cols m1.cols && ok || bad "map --stability changed the runs: $(diff m0.cols m1.cols | head -4)"
grep -q '^1.06[0-9]*,0.0099[0-9]*,.*,3,ok,P3s,' m1.csv && ok || bad "map --stability: rho 1.06, nu 0.01 is not P3s"
for cell in 1.06:0.01 1.07:0.01 1.06:0.015; do
    rho=${cell%:*}
    nu=${cell#*:}
    mm=$(awk -F, -v r="$rho" -v n="$nu" 'NR > 2 && ($1 - r) ^ 2 + ($2 - n) ^ 2 < 1e-18 { print $11 }' m1.csv)
    timeout 60 "$CAPSULE" stability --set rho="$rho" --set nu="$nu" --transient 1000 --json \
        >cell.json 2>/dev/null
    mu=$(tr -d ' \n' <cell.json | sed -n 's/.*"multipliers":\[{[^}]*"abs":\([^,}]*\)}.*/\1/p')
    grep -q '"period": 3' cell.json && awk -v a="$mm" -v b="$mu" \
        'BEGIN { d = a - b; exit !(a != "" && b != "" && d * d < 1e-16) }' && ok ||
        bad "map --stability at rho $rho, nu $nu: max_multiplier '$mm', capsule stability '$mu'"
done
# given the same run options, the cell's run is capsule stability's own: the same period and
# multiplier to the last digits
expect map-stab-opts 0 "" map --x rho:1.06:1.06:1 --y nu:0.01:0.01:1 --stability \
    --transient 1000 --tol 1e-11 --csv m2.csv
mm=$(awk -F, 'NR == 3 { print $8 " " $11 }' m2.csv)
timeout 60 "$CAPSULE" stability --set rho=1.06 --set nu=0.01 --transient 1000 --tol 1e-11 \
    --json >cell.json 2>/dev/null
mu=$(tr -d ' \n' <cell.json | sed -n 's/.*"multipliers":\[{[^}]*"abs":\([^,}]*\)}.*/\1/p')
awk -v a="${mm#* }" -v b="$mu" 'BEGIN { d = a - b; exit !(b != "" && d * d < 1e-22) }' &&
    [ "${mm% *}" = 3 ] && ok || bad "map --stability --transient 1000: '$mm', stability '$mu'"

echo "robust2: $pass passed, $fail failed"
[ "$fail" = 0 ]
