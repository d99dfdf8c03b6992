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
for f in $(sed -n 's/^## .*: \([a-z0-9-]*\.png\)$/\1/p' "$d/r/report.md"); do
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
