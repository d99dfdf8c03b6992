#!/bin/sh
# capsule report: every figure it lists is written (a non-trivial PNG), report.md names each
# file with the command that makes it alone, and that command run alone gives the same image
# byte for byte. Every number of its sections comes with the command that prints it
# (tests/report_nocmd.awk lists the paragraphs and table rows that give a number without one),
# and the commands of the text (run, stability, lyapunov, info, continue, sweep, basins,
# optimize), run alone, print every number the text gives just before them
# (tests/report_pairs.awk pairs them, tests/report_has.awk compares to the precision written;
# tests/report_refs.awk is what both strip before they read numbers).
# capsule run --eq36's shares agree with the CSV's own eq36_margin and phase columns. A bad
# --preset is one error and exit 2, before any figure is made. A report from a preset whose
# path has spaces in it (made beside the first, into a directory with a space and a quote in
# its name) works, and its commands quote the path so that a shell runs them as they are; the
# report is under 5,000 words.
set -u
CAPSULE=${CAPSULE:-build/capsule}
CAPSULE=$(cd "$(dirname "$CAPSULE")" && pwd)/$(basename "$CAPSULE")
t=$(cd "$(dirname "$0")" && pwd)
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail=0
mkdir -p "$d/my presets"
cp presets/table1-ps1.ini "$d/my presets/ps 1.ini"
"$CAPSULE" report --preset "$d/my presets/ps 1.ini" -o "$d/it's a dir" >/dev/null \
    2>"$d/err-space" &
space=$!
if ! "$CAPSULE" report -o "$d/r" >/dev/null 2>"$d/err"; then
    echo "report failed:"
    cat "$d/err"
    exit 1
fi
r="$d/r/report.md"
n=0
for f in $(sed -n 's/^##* .*: \([a-z0-9-]*\.png\)$/\1/p' "$r"); do
    n=$((n + 1))
    if [ ! -s "$d/r/$f" ] || [ "$(wc -c <"$d/r/$f")" -lt 20000 ]; then
        echo "report: $f missing or too small"
        fail=1
    fi
    grep -q "^- Command: \`capsule figure .* -o $f\`" "$r" || {
        echo "report: no command for $f"
        fail=1
    }
done
[ "$n" -ge 20 ] || { echo "report: only $n figures listed"; fail=1; }
[ "$(ls "$d/r"/*.png | wc -l)" -eq "$n" ] || { echo "report: files and index disagree"; fail=1; }
# the model stated, one section per paper claim (docs/MODEL.md 7), and the evidence sections
for h in "## The model" "## The mirror symmetry" "### Grazing at ρ = 0.25" \
    "### The extrema of the progression" "### No net progress at ρ = 0.5 and 0.7" \
    "### Progression for ρ > 1" "### Period one throughout" \
    "### The angular displacement decreases monotonically" "### The optimum at ν = 1.3" \
    "## Mainly periodic?" "## Table 2 PS3 (Fig. 14)" "## The paper's numerics" \
    "## Optimal viscoelastic parameters"; do
    grep -qF "$h" "$r" || { echo "report: no section \"$h\""; fail=1; }
done
grep -q "θ'' − cos θ X'' − sin θ + ρ θ + ν θ' = h cos ωτ" "$r" ||
    { echo "report: Eq. 14 not stated"; fail=1; }
grep -q "^| claim | the paper | ours | why | figure | command |" "$r" ||
    { echo "report: no summary table"; fail=1; }
rows=$(sed -n '/^## Summary/,/^## /p' "$r" | grep -c '^| .* | `capsule [^`]*` |$')
[ "$rows" -ge 9 ] || { echo "report: $rows summary rows with a command"; fail=1; }
# every row of the summary has its six cells (a "|" in a cell would split it)
sed -n '/^## Summary/,/^## /p' "$r" | awk -F'|' '/^\|/ && NF != 8 { print "report: summary row of " NF - 2 " cells: " substr($0, 1, 80) }' >"$d/cells"
[ -s "$d/cells" ] && { cat "$d/cells"; fail=1; }
grep -q "incomplete" "$r" && { echo "report: still marked incomplete"; fail=1; }
# short enough to be read (issue 27: under 5,000 words, the figure index included)
words=$(wc -w <"$r")
[ "$words" -lt 5000 ] || { echo "report: $words words"; fail=1; }
grep -q "failed" "$r" && { echo "report: a computation failed: $(grep failed "$r" | head -1)"; fail=1; }
# every number with its command
awk -f "$t/report_refs.awk" -f "$t/report_nocmd.awk" "$r" >"$d/nocmd"
[ -s "$d/nocmd" ] && { echo "report: numbers without a command:"; cat "$d/nocmd"; fail=1; }
# the creep table: each row's command run alone prints its drift
sed -n '/^| method | step | drift/,/^$/p' "$r" | sed '1,2d;/^$/d' >"$d/creep"
[ "$(wc -l <"$d/creep")" -ge 6 ] || { echo "report: no creep table"; fail=1; }
while IFS='|' read -r _ _ _ drift _ cmd _; do
    cmd=$(echo "$cmd" | sed 's/^ *`capsule //; s/` *$//')
    drift=$(echo "$drift" | sed 's/ //g; s/−/-/')
    # shellcheck disable=SC2086
    miss=$("$CAPSULE" $cmd 2>&1 | awk -v want="$drift" -f "$t/report_has.awk")
    [ -z "$miss" ] || { echo "report: capsule $cmd does not print $drift"; fail=1; }
done <"$d/creep"
# the numbers the prose gives before the cheap commands, printed by those commands run alone
awk -f "$t/report_refs.awk" -f "$t/report_pairs.awk" "$r" >"$d/pairs"
checked=0
tab=$(printf '\t')
while IFS="$tab" read -r nums c1 c2 c3; do
    case "$c1" in run* | stability* | lyapunov* | info* | continue* | sweep* | basins* | optimize*) ;;
    *) continue ;;
    esac
    checked=$((checked + 1))
    # shellcheck disable=SC2086
    miss=$(cd "$d" && {
        echo "$c1 $c2 $c3"
        "$CAPSULE" $c1 2>&1
        [ -z "$c2" ] || "$CAPSULE" $c2 2>&1
        [ -z "$c3" ] || "$CAPSULE" $c3 2>&1
    } | awk -v want="$nums" -f "$t/report_has.awk")
    [ -z "$miss" ] || { echo "report: '$miss' not printed by capsule $c1 ${c2:+/ $c2}"; fail=1; }
done <"$d/pairs"
[ "$checked" -ge 20 ] || { echo "report: only $checked commands checked"; fail=1; }
# --eq36 against the trajectory's own columns (phase 0 stuck; eq36_margin >= 0)
"$CAPSULE" run --preset table2-ps3 --transient 100 --periods 10 --samples 400 --eq36 \
    --csv "$d/eq36.csv" >"$d/eq36.txt" || fail=1
got=$(sed -n 's/^eq36 *margin >= 0 (no slide predicted) in \([0-9.]*\) of the stuck samples and \([0-9.]*\) of.*/\1 \2/p' "$d/eq36.txt")
want=$(awk -F, 'NR > 1 { s = ($6 == 0); n[s]++; if ($11 >= 0) k[s]++ }
    END { printf "%.4f %.4f", k[1] / n[1], k[0] / n[0] }' "$d/eq36.csv")
[ -n "$got" ] && [ "$got" = "$want" ] || { echo "report: --eq36 gives '$got', the CSV '$want'"; fail=1; }
"$CAPSULE" run --eq36 --json >/dev/null 2>"$d/err-eq36"
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <"$d/err-eq36")" -eq 1 ] ||
    { echo "report: run --eq36 --json gave exit $rc: $(cat "$d/err-eq36")"; fail=1; }
# the listed command of one figure, run alone, reproduces it
cmd=$(sed -n 's/^- Command: `capsule \(figure well .*\) -o fig12-well.png`$/\1/p' "$r")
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
rs="$d/it's a dir/report.md"
grep -q "incomplete" "$rs" && { echo "report (space): still marked incomplete"; fail=1; }
[ "$(ls "$d/it's a dir"/*.png | wc -l)" -eq "$n" ] || { echo "report (space): figures missing"; fail=1; }
np=$(grep -c "^- Command: .* --preset '$d/my presets/ps 1.ini' " "$rs")
[ "$np" -eq "$(grep -c '^- Command: .* --preset ' "$r")" ] && [ "$np" -ge 15 ] ||
    { echo "report (space): $np commands quote the preset"; fail=1; }
cmd=$(sed -n 's/^- Command: `capsule \(figure time .*\) -o fig02-time.png`$/\1/p' "$rs")
eval "\"\$CAPSULE\" $cmd -o \"\$d/alone-space.png\"" || fail=1
cmp -s "$d/alone-space.png" "$d/it's a dir/fig02-time.png" ||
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
[ "$fail" = 0 ] && echo "report.sh: ok ($n figures, $checked commands re-run)"
exit $fail
