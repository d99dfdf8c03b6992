#!/bin/sh
# Options: both spellings (--name value, --name=value) for options of every command, and
# --help for every command exits 0 and names its options.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "options: $*"; fail=1; }

"$CAPSULE" run --csv="$tmp/a.csv" --periods=1 --transient=1 --set=nu=1.3 >"$tmp/a" 2>&1 ||
    no "run --csv=FILE failed: $(cat "$tmp/a")"
"$CAPSULE" run --csv "$tmp/b.csv" --periods 1 --transient 1 --set nu=1.3 >"$tmp/b" 2>&1 ||
    no "run --csv FILE failed"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || no "the two spellings wrote different CSVs"
"$CAPSULE" sweep --param=nu --from=0.5 --to=1 --steps=2 --transient=2 --periods=2 --json >"$tmp/s1" ||
    no "sweep with = failed"
"$CAPSULE" sweep --param nu --from 0.5 --to 1 --steps 2 --transient 2 --periods 2 --json >"$tmp/s2"
cmp -s "$tmp/s1" "$tmp/s2" || no "sweep: the two spellings differ"
"$CAPSULE" map --x=rho:0.8:0.9:2 --y=nu:1:1.3:2 --transient=2 --periods=2 --csv="$tmp/m.csv" \
    2>/dev/null || no "map with = failed"
[ -s "$tmp/m.csv" ] || no "map --csv=FILE wrote nothing"
for c in run sweep presets replay info map bench figure report tui; do
    "$CAPSULE" $c --help >"$tmp/h" 2>&1 || no "$c --help exits non-zero"
    grep -q "^usage: capsule $c" "$tmp/h" || no "$c --help has no usage line"
done
"$CAPSULE" run --json=1 2>"$tmp/e" && no "a flag with a value was accepted"
grep -q -- "--json takes no value" "$tmp/e" || no "flag error: $(cat "$tmp/e")"
[ "$fail" = 0 ] && echo "options: ok"
exit $fail
