#!/bin/sh
# Golden tests of the CLI: `capsule run --json` (and the error messages of bad input) against
# committed files in tests/golden/. Regenerate deliberately with UPDATE=1 sh tests/golden.sh
# and review the diff before committing.
CAPSULE=${CAPSULE:-build/capsule}
dir=tests/golden
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

check() { # name expected-exit args...
    name=$1
    want=$2
    shift 2
    "$CAPSULE" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
    got=$?
    if [ "$got" != "$want" ]; then
        echo "golden $name: exit $got, expected $want"
        cat "$tmp/$name.err"
        fail=1
    fi
    cat "$tmp/$name.out" "$tmp/$name.err" >"$tmp/$name.txt"
    if [ -n "$UPDATE" ]; then
        cp "$tmp/$name.txt" "$dir/$name.txt"
    elif ! diff -u "$dir/$name.txt" "$tmp/$name.txt" >"$tmp/$name.diff"; then
        echo "golden $name: output differs from $dir/$name.txt"
        head -40 "$tmp/$name.diff"
        fail=1
    fi
}

check ps1 0 run --json --transient 20 --periods 5
check ps2-nu13 0 run --json --set nu=1.3 --transient 20 --periods 5
check stickslip-rigid 0 run --json --set mu=0.1 --set normal_force=rigid --transient 10 --periods 4
check rk4 0 run --json --method rk4 --dt 0.01 --transient 5 --periods 3
check paper-sign 0 run --json --set friction=sign --method euler-cromer --dt 0.001 --transient 5 --periods 3
check paper-eq18 0 run --json --set equations=eq18 --set friction=sign --method euler-cromer --dt 0.001 --transient 5 --periods 3
check err-eq18-exact 2 run --set equations=eq18
check liftoff 1 run --json --set h=3.5
check dimensional 0 run --json --set k=0.3 --set c=0.05 --set A=0.4 --set Omega=9 --transient 5 --periods 3
check info-ps1 0 info --json
check err-unknown-param 2 run --set bogus=1
check err-malformed 2 run --set rho=0.9.1
check err-nonfinite 2 run --set nu=inf
check err-range 2 run --set lambda=-1
check err-count 2 run --periods -5
check err-method 2 run --method rk45
check err-option 2 run --frobnicate
check err-sweep-param 2 sweep --param friction --from 0 --to 1 --steps 3
check err-sweep-missing 2 sweep --param rho --from 0.5 --steps 3
check err-command 2 frobnicate
check err-map-axis 2 map --x rho:0.5:1.2 --y nu:0.1:3:4 --csv /tmp/capsule-golden-map.csv
check err-map-param 2 map --x friction:0:1:3 --y nu:0.1:3:4 --csv /tmp/capsule-golden-map.csv
check err-map-csv 2 map --x rho:0.5:1.2:3 --y nu:0.1:3:4
check err-bench-repeat 2 bench --repeat 0
[ "$fail" = 0 ] && echo "golden: all outputs match"
exit $fail
