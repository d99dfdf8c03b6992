#!/bin/sh
# capsule report: every figure it lists is written (a non-trivial PNG), report.md names each
# file with the command that makes it alone, and that command run alone gives the same image
# byte for byte. A bad --preset is one error and exit 2, before any figure is made. A report
# from a preset whose path has spaces in it (made beside the first) works, and its commands
# quote the path so that a shell runs them as they are.
set -u
CAPSULE=${CAPSULE:-build/capsule}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail=0
mkdir -p "$d/my presets"
cp presets/table1-ps1.ini "$d/my presets/ps 1.ini"
"$CAPSULE" report --preset "$d/my presets/ps 1.ini" -o "$d/with space" >/dev/null \
    2>"$d/err-space" &
space=$!
if ! "$CAPSULE" report -o "$d/r" >/dev/null 2>"$d/err"; then
    echo "report failed:"
    cat "$d/err"
    exit 1
fi
n=0
for f in $(sed -n 's/^##* .*: \([a-z0-9-]*\.png\)$/\1/p' "$d/r/report.md"); do
    n=$((n + 1))
    if [ ! -s "$d/r/$f" ] || [ "$(wc -c <"$d/r/$f")" -lt 20000 ]; then
        echo "report: $f missing or too small"
        fail=1
    fi
    grep -q "^- Command: \`capsule figure .* -o $f\`" "$d/r/report.md" || {
        echo "report: no command for $f"
        fail=1
    }
done
[ "$n" -ge 17 ] || { echo "report: only $n figures listed"; fail=1; }
[ "$(ls "$d/r"/*.png | wc -l)" -eq "$n" ] || { echo "report: files and index disagree"; fail=1; }
# one section per paper claim (docs/MODEL.md 7), and the evidence sections
r="$d/r/report.md"
for h in "## The symmetry theta -> -theta" "### Grazing of the angular displacement at rho = 0.25" \
    "### The extrema of the average progression" "### No net progress at rho = 0.5 and 0.7" \
    "## Progression for rho > 1" "### Period-1 throughout" \
    "### The angular amplitude falls monotonically" "### Optimum at nu = 1.3" \
    "## Table 2 PS3 (Fig. 14)" "## What the integrator, Sign() and the misprinted Eq. 18 explain" \
    "## Optimal viscoelastic parameters: speed, energy and cost"; do
    grep -qF "$h" "$r" || { echo "report: no section \"$h\""; fail=1; }
done
grep -q "^| claim | the paper | ours | why |" "$r" || { echo "report: no summary table"; fail=1; }
grep -q "incomplete" "$r" && { echo "report: still marked incomplete"; fail=1; }
grep -q "failed" "$r" && { echo "report: a computation failed: $(grep failed "$r" | head -1)"; fail=1; }
# the numbers are the report run's own: the optimum it states is the one capsule continue finds
rep=$(sed -n 's/.*the maximum is at nu = \([0-9.]*\) .*/\1/p' "$r")
cont=$("$CAPSULE" continue --preset table2-ps2 --from 5.1 --to 0.01 |
    sed -n 's/^ *optimum *nu = \([0-9.]*\) .*/\1/p' | head -1)
if [ -z "$rep" ] || [ -z "$cont" ] ||
    ! awk -v a="$rep" -v b="$cont" 'BEGIN { exit !(a - b < 1e-6 && b - a < 1e-6) }'; then
    echo "report: optimum nu '$rep' against capsule continue's '$cont'"
    fail=1
fi
# a motion and its mirror image go at the same speed
pat="The mirror pairs' speeds agree to \([0-9.e+-]*\) l"
v=$(sed -n "s/.*$pat.*/\1/p" "$r" | head -1)
if [ -z "$v" ] || ! awk -v v="$v" 'BEGIN { exit !(v < 1e-8) }'; then
    echo "report: '$pat' gave '$v', not below 1e-8"
    fail=1
fi
# Eq. 18 as printed is core's model variant: the command the report gives for its row, run at
# rho = 0.5 and 0.7, prints the row's values there (cm per period, 4 digits)
row=$(grep '^| Eq. 18 as printed' "$r")
eqcmd=$(sed -n 's/.*Each value of its row is the cm per period of `capsule \(run [^`]*\)` at that rho.*/\1/p' "$r")
[ -n "$row" ] && [ -n "$eqcmd" ] || { echo "report: no Eq. 18 row or command"; fail=1; }
for k in 0.5:7 0.7:8; do
    rho=${k%:*}
    want=$(echo "$row" | awk -F'|' -v c="${k#*:}" '{ print $c }' | sed 's/^ *//; s/ cm *$//; s/−/-/')
    # shellcheck disable=SC2046
    got=$("$CAPSULE" $(echo "$eqcmd" | sed "s/rho=R/rho=$rho/") --json |
        sed -n 's/.*"avg_progression_cm": \([^,]*\),.*/\1/p')
    got=$(awk -v v="$got" 'BEGIN { printf "%.4g", v }')
    if [ -z "$want" ] || [ "$got" != "$want" ]; then
        echo "report: Eq. 18 at rho = $rho: the report says '$want' cm, capsule $eqcmd gives '$got'"
        fail=1
    fi
done
# the listed command of one figure, run alone, reproduces it
cmd=$(sed -n 's/^- Command: `capsule \(figure well .*\) -o fig12-well.png`$/\1/p' "$d/r/report.md")
# shellcheck disable=SC2086
"$CAPSULE" $cmd -o "$d/alone.png" || fail=1
cmp -s "$d/alone.png" "$d/r/fig12-well.png" || { echo "report: fig12 alone differs"; fail=1; }
# the report from a preset path with spaces: complete, the path quoted in every command that
# has a preset, and such a command run by a shell gives the report's image byte for byte
if ! wait "$space"; then
    echo "report --preset 'PATH WITH SPACES' failed:"
    cat "$d/err-space"
    fail=1
fi
rs="$d/with space/report.md"
grep -q "incomplete" "$rs" && { echo "report (space): still marked incomplete"; fail=1; }
[ "$(ls "$d/with space"/*.png | wc -l)" -eq "$n" ] || { echo "report (space): figures missing"; fail=1; }
np=$(grep -c "^- Command: .* --preset '$d/my presets/ps 1.ini' " "$rs")
[ "$np" -eq "$(grep -c '^- Command: .* --preset ' "$d/r/report.md")" ] && [ "$np" -ge 15 ] ||
    { echo "report (space): $np commands quote the preset"; fail=1; }
cmd=$(sed -n 's/^- Command: `capsule \(figure time .*\) -o fig02-time.png`$/\1/p' "$rs")
eval "\"\$CAPSULE\" $cmd -o \"\$d/alone-space.png\"" || fail=1
cmp -s "$d/alone-space.png" "$d/with space/fig02-time.png" ||
    { echo "report (space): fig02 alone differs: $cmd"; fail=1; }
# a bad preset: one line, exit 2, nothing written
"$CAPSULE" report --preset no-such-preset -o "$d/bad" 2>"$d/err2"
rc=$?
if [ "$rc" -ne 2 ] || [ "$(wc -l <"$d/err2")" -ne 1 ] || [ -e "$d/bad/report.md" ]; then
    echo "report: bad preset gave exit $rc: $(cat "$d/err2")"
    fail=1
fi
# --set that cannot go together (eq18 without friction=sign): one line, exit 2, nothing written
"$CAPSULE" report --set equations=eq18 -o "$d/bad2" 2>"$d/err3"
rc=$?
if [ "$rc" -ne 2 ] || [ "$(wc -l <"$d/err3")" -ne 1 ] || [ -e "$d/bad2/report.md" ]; then
    echo "report: --set equations=eq18 gave exit $rc: $(cat "$d/err3")"
    fail=1
fi
[ "$fail" = 0 ] && echo "report.sh: ok ($n figures)"
exit $fail
