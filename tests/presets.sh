#!/bin/sh
# The presets from the command line: `capsule presets` lists the five shipped ones; --preset
# with --set on top; --save-preset refuses to overwrite without --force and what it saves
# runs the same; replay prints the same final state twice, and a saved recording replays to
# the run that recorded it; a bad preset stops everything with file:line.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# keep the user's own presets out of it
XDG_DATA_HOME=$tmp/xdg
export XDG_DATA_HOME
unset CAPSULE_PRESET_DIR
fail=0
no() {
    echo "presets.sh: $*"
    fail=1
}

# find: five shipped presets, each with a description
"$CAPSULE" presets >"$tmp/list" 2>&1 || no "capsule presets failed"
n=$(grep -c '^table[12]-ps[123] ' "$tmp/list")
[ "$n" = 5 ] || no "capsule presets lists $n shipped presets, not 5"
for p in table1-ps1 table1-ps2 table2-ps1 table2-ps2 table2-ps3; do
    grep -q "^$p  *Table [12] PS[123]" "$tmp/list" || no "$p missing or without description"
done

# run: a preset with --set on top
"$CAPSULE" run --preset table2-ps2 --set nu=1.3 --transient 5 --periods 2 >"$tmp/run" 2>&1 ||
    no "run --preset table2-ps2 --set nu=1.3 failed"
grep -q '^preset  *table2-ps2' "$tmp/run" || no "run does not name the preset"
grep -q 'nu 1.3 ' "$tmp/run" || no "--set nu=1.3 not applied on top of the preset"
"$CAPSULE" run --preset table2-ps2 --transient 5 --periods 2 | grep -q 'nu 0.8 ' ||
    no "table2-ps2 does not start at nu = 0.8"

# a preset's transient = 0 (table2-ps3: the first ten cycles from rest) is honoured and said:
# the run records from tau = 0, as --transient 0 does, and every output says 0
"$CAPSULE" run --preset table2-ps3 --json >"$tmp/ps3" || no "run --preset table2-ps3 failed"
"$CAPSULE" run --preset table2-ps3 --transient 0 --json >"$tmp/ps3-0" || no "--transient 0 failed"
cmp -s "$tmp/ps3" "$tmp/ps3-0" || no "table2-ps3's transient = 0 is not --transient 0"
grep -q '"tau_start": 0,' "$tmp/ps3" || no "table2-ps3 does not record from tau = 0"
grep -q '"transient": 0,' "$tmp/ps3" || no "table2-ps3's JSON does not say transient 0"
grep -q 'transient_converge' "$tmp/ps3" && no "table2-ps3 still converges its transient"
"$CAPSULE" run --preset table2-ps3 | grep -q '; 0 transient + 10 recorded periods' ||
    no "table2-ps3's text does not say 0 transient + 10 periods"
# the converging transient says the periods it integrated, in the text and the JSON alike
used=$("$CAPSULE" run --preset table2-ps2 --json | sed -n 's/^  "transient": \([0-9]*\),/\1/p')
"$CAPSULE" run --preset table2-ps2 | grep -q "; $used transient (converged" ||
    no "table2-ps2's text and JSON disagree on the transient ($used)"

# save: refuses to overwrite without --force, keeps the old file
f=$tmp/mine.ini
"$CAPSULE" run --preset table2-ps2 --set nu=1.3 --transient 5 --periods 2 --save-preset "$f" \
    >"$tmp/a" 2>&1 || no "--save-preset failed"
[ -f "$f" ] || no "--save-preset wrote nothing"
cp "$f" "$tmp/copy"
if "$CAPSULE" run --set nu=2 --transient 5 --periods 2 --save-preset "$f" >"$tmp/b" 2>&1; then
    no "--save-preset overwrote an existing file without --force"
fi
grep -q 'exists' "$tmp/b" || no "refusal does not say the file exists"
cmp -s "$f" "$tmp/copy" || no "refused save changed the file"
grep -q '^average' "$tmp/b" && no "a refused save still ran"
"$CAPSULE" run --set nu=2 --transient 5 --periods 2 --save-preset "$f" --force >/dev/null 2>&1 ||
    no "--save-preset --force failed"
grep -q '^nu_p = 2 ' "$f" || no "--force did not replace the file"
# what was saved runs the same as the run that saved it
"$CAPSULE" run --preset table2-ps2 --set nu=1.3 --transient 5 --periods 2 --json |
    grep -v '"preset"' >"$tmp/j1"
"$CAPSULE" run --preset table2-ps2 --set nu=1.3 --transient 5 --periods 2 \
    --save-preset saved >/dev/null 2>&1 || no "--save-preset NAME failed"
[ -f "$XDG_DATA_HOME/capsule/presets/saved.ini" ] || no "a bare name is not saved in the user dir"
"$CAPSULE" presets | grep -q '^saved ' || no "capsule presets does not list the user's preset"
"$CAPSULE" run --preset saved --json | grep -v '"preset"' >"$tmp/j2"
cmp -s "$tmp/j1" "$tmp/j2" || no "the saved preset does not run the same"

# replay: same final state twice; a recording saved and replayed gives the same again
"$CAPSULE" replay table1-ps1 --change 10.5 h=1.2 --change 20 rho=0.7 --transient 5 --periods 5 \
    --save-preset "$tmp/rec.ini" >"$tmp/r0" 2>&1 || no "replay --change --save-preset failed"
"$CAPSULE" replay "$tmp/rec.ini" >"$tmp/r1" 2>&1 || no "replay failed"
"$CAPSULE" replay "$tmp/rec.ini" >"$tmp/r2" 2>&1 || no "replay failed (second time)"
grep '^final state' "$tmp/r1" >"$tmp/s1"
grep '^final state' "$tmp/r2" >"$tmp/s2"
grep '^final state' "$tmp/r0" >"$tmp/s0"
[ -s "$tmp/s1" ] || no "replay prints no final state"
cmp -s "$tmp/s1" "$tmp/s2" || no "replay gives different final states"
cmp -s "$tmp/s0" "$tmp/s1" || no "the saved recording does not replay to the recorded run"
grep -q '2 changes, 2 applied' "$tmp/r1" || no "replay did not apply the timeline"
# the changes matter
"$CAPSULE" replay table1-ps1 --tau-end 56.959913571644627 | grep '^final state' >"$tmp/s3"
cmp -s "$tmp/s1" "$tmp/s3" && no "the timeline changed nothing"
"$CAPSULE" replay "$tmp/rec.ini" --json | grep -q '"changes_applied": 2' || no "replay --json"
"$CAPSULE" replay "$tmp/rec.ini" --csv "$tmp/r.csv" >/dev/null 2>&1 || no "replay --csv failed"
[ "$(wc -l <"$tmp/r.csv")" -gt 100 ] || no "replay --csv wrote too little"

"$CAPSULE" replay "$tmp/rec.ini" --figure time -o "$tmp/r.png" >/dev/null 2>&1 ||
    no "replay --figure time failed"
[ "$(wc -c <"$tmp/r.png" 2>/dev/null || echo 0)" -gt 5000 ] || no "replay --figure wrote no image"

# a bad preset: file, line and text; nothing runs
printf '[model]\nrho = 0.9\nrho = 0.8\n' >"$tmp/bad.ini"
if "$CAPSULE" run --preset "$tmp/bad.ini" >"$tmp/bad" 2>&1; then
    no "a bad preset ran"
fi
grep -q "bad.ini:3: duplicate key 'rho'.*'rho = 0.8'" "$tmp/bad" || no "bad preset message: $(cat "$tmp/bad")"
grep -q '^average' "$tmp/bad" && no "output from a bad preset"
if "$CAPSULE" run --preset no-such-preset >"$tmp/none" 2>&1; then
    no "an unknown preset ran"
fi
grep -q "no preset named 'no-such-preset'" "$tmp/none" || no "unknown preset message"

[ "$fail" = 0 ] && echo "presets.sh: ok"
exit "$fail"
