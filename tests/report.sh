#!/bin/sh
# capsule report: every figure it lists is written (a non-trivial PNG), report.md names each
# file with the command that makes it alone, and that command run alone gives the same image
# byte for byte. A bad --preset is one error and exit 2, before any figure is made.
set -u
CAPSULE=${CAPSULE:-build/capsule}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail=0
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
# a motion and its mirror image go at the same speed, and the report's emulation of the paper's
# method is core's euler-cromer with friction=sign
for pat in "The mirror pairs' speeds agree to \([0-9.e+-]*\) l" \
    "friction=sign to \([0-9.e+-]*\) l per period"; do
    v=$(sed -n "s/.*$pat.*/\1/p" "$r" | head -1)
    if [ -z "$v" ] || ! awk -v v="$v" 'BEGIN { exit !(v < 1e-8) }'; then
        echo "report: '$pat' gave '$v', not below 1e-8"
        fail=1
    fi
done
# the listed command of one figure, run alone, reproduces it
cmd=$(sed -n 's/^- Command: `capsule \(figure well .*\) -o fig12-well.png`$/\1/p' "$d/r/report.md")
# shellcheck disable=SC2086
"$CAPSULE" $cmd -o "$d/alone.png" || fail=1
cmp -s "$d/alone.png" "$d/r/fig12-well.png" || { echo "report: fig12 alone differs"; fail=1; }
# a bad preset: one line, exit 2, nothing written
"$CAPSULE" report --preset no-such-preset -o "$d/bad" 2>"$d/err2"
rc=$?
if [ "$rc" -ne 2 ] || [ "$(wc -l <"$d/err2")" -ne 1 ] || [ -e "$d/bad/report.md" ]; then
    echo "report: bad preset gave exit $rc: $(cat "$d/err2")"
    fail=1
fi
[ "$fail" = 0 ] && echo "report.sh: ok ($n figures)"
exit $fail
