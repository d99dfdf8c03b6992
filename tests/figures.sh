#!/bin/sh
# capsule figure through the binary: a figure is written, the same with --name=value; bad
# requests (an option of another kind among them) exit 2 with one line on stderr and leave no
# file (not even a temporary); each kind's --help names its own options.
set -u
C=${CAPSULE:-build/capsule}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$C" figure well --size 400x300 -o "$d/w.png" || fail "figure well"
[ "$(od -An -c -j1 -N3 "$d/w.png" | tr -d ' ')" = "PNG" ] || fail "w.png is not a PNG"

"$C" figure well --size=400x300 --values=1.5,0.5 --output="$d/w2.png" || fail "figure well with ="
"$C" figure well --size 400x300 --values 1.5,0.5 -o "$d/w3.png" || fail "figure well --values"
cmp -s "$d/w2.png" "$d/w3.png" || fail "the two spellings drew different images"
cmp -s "$d/w.png" "$d/w2.png" && fail "--values made no difference"
# every kind runs with only -o (short runs to keep the test quick): the sweeps, the values and
# the grid come from the paper when they are not given
for k in bifurcation response displacement surface; do
    "$C" figure "$k" --transient 2 --periods 3 --size 500x400 -o "$d/only-$k.png" 2>"$d/err" ||
        fail "figure $k with only -o: $(cat "$d/err")"
done
# --set rho is honoured by the analytic kinds, and changes the image
"$C" figure well --set rho=0.8 --size 400x300 -o "$d/w08.png" || fail "well --set rho"
cmp -s "$d/w.png" "$d/w08.png" && fail "well ignored --set rho=0.8"
"$C" figure portrait --size 600x300 -o "$d/p.png" || fail "portrait"
"$C" figure portrait --set rho=0.3 --size 600x300 -o "$d/p03.png" || fail "portrait --set rho"
cmp -s "$d/p.png" "$d/p03.png" && fail "portrait ignored --set rho=0.3"
"$C" figure well --set nu=3 --size 400x300 -o "$d/wnu.png" 2>"$d/err" || fail "well --set nu"
grep -q "rho only" "$d/err" || fail "well --set nu=3 said nothing about nu"
# stickslip without --preset starts from table2-ps3, where the capsule sticks (Table 1 PS1,
# the program's default, never does): its note gives the steady stuck share
"$C" figure stickslip --size 600x400 -o "$d/ss.png" 2>"$d/err" || fail "figure stickslip"
awk '/stuck/ { for (i = 1; i <= NF; i++) if ($i == "stuck") s = $(i + 1) + 0 }
    END { exit !(s > 20 && s < 80) }' "$d/err" || fail "stickslip's default does not stick: $(cat "$d/err")"
"$C" figure stickslip --preset table1-ps1 --size 600x400 -o "$d/ss1.png" 2>"$d/err" ||
    fail "figure stickslip --preset table1-ps1"
grep -q "stuck 0.0%" "$d/err" || fail "table1-ps1 sticks after all: $(cat "$d/err")"
# progression-map against capsule run: the signs of four points (two forward, two backward)
# and the fastest speed, run alone at each point
"$C" figure progression-map --preset table2-ps1 --x rho:0.3:0.45:2 --y nu:0.7:0.9:2 \
    --size 600x400 -o "$d/pm.png" 2>"$d/err" || fail "figure progression-map: $(cat "$d/err")"
fwd=0 back=0 fast=0
for r in 0.3 0.45; do
    for n in 0.7 0.9; do
        cm=$("$C" run --preset table2-ps1 --set rho=$r --set nu=$n |
            awk '/^average/ { sub("cm/period,", "", $5); print $5 }')
        case "$cm" in -*) back=$((back + 1)) ;; *) fwd=$((fwd + 1)) ;; esac
        fast=$(awk -v a="$fast" -v c="$cm" 'BEGIN { c = c < 0 ? -c : c; print (c > a ? c : a) }')
    done
done
grep -q "$fwd forward, $back backward, 0 still, 0 stopped (of 4)" "$d/err" ||
    fail "progression-map: not $fwd forward, $back backward: $(cat "$d/err")"
awk -v f="$fast" '{ for (i = 1; i <= NF; i++) if ($i == "fastest") s = $(i + 1) }
    END { d = s - f; exit !(d < 1e-3 && d > -1e-3) }' "$d/err" ||
    fail "progression-map: fastest not $fast cm per period: $(cat "$d/err")"
# its zero contour where it crosses nu = 0.8 against the zeros of the progression along the
# branch of capsule continue at nu = 0.8 (linear between its points): 0.4002 and 0.4938
"$C" figure progression-map --preset table2-ps1 --x rho:0.3:0.5:21 --y nu:0.79:0.81:2 \
    --size 600x400 -o "$d/pm.png" 2>"$d/err" || fail "figure progression-map: $(cat "$d/err")"
"$C" continue --preset table2-ps1 --param rho --from 0.05 --to 1.5 2>/dev/null |
    awk '/^branch 0/ { b = 1; next } /^branch/ { b = 0 }
        b && $1 + 0 == $1 && NF > 8 { r = $1; a = $7
            if (pa != "" && (pa < 0) != (a < 0) && r < 0.5) print pr + (r - pr) * (0 - pa) / (a - pa)
            pr = r; pa = a }' >"$d/zeros"
[ "$(wc -l <"$d/zeros")" -eq 2 ] || fail "continue: not two zeros below rho = 0.5: $(cat "$d/zeros")"
grep "zero contour crosses" "$d/err" | sed 's/.* at ρ = //; s/,/ /g' | awk -v z="$(tr '\n' ' ' <"$d/zeros")" '{
    split(z, w, " "); if (NF != 2) exit 1
    for (i = 1; i <= 2; i++) { e = $i - w[i]; if (e > 1e-3 || e < -1e-3) exit 1 } }' ||
    fail "progression-map's zero contour $(cat "$d/err") is not where the branch's zeros are: $(cat "$d/zeros")"
"$C" figure mechanism --help | grep -q -- "--frames N" || fail "mechanism --help lacks --frames"
"$C" figure well --help | grep -q -- "--frames" && fail "well --help lists --frames"

for args in "nosuch -o $d/a.png" "well -o $d/a.gif" "well -o $d/no/dir/a.png" "well" \
    "bifurcation --param friction -o $d/a.png" "well --size 3 -o $d/a.png" "well --frames 2 -o $d/a.png" \
    "time --azimuth 10 -o $d/a.png" "time --values 1,2 -o $d/a.png" \
    "mechanism --tau=-1 -o $d/a.png"; do
    # shellcheck disable=SC2086
    "$C" figure $args 2>"$d/err" && fail "figure $args succeeded"
    rc=$?
    [ "$rc" -eq 2 ] || fail "figure $args exited $rc, not 2"
    [ "$(wc -l <"$d/err")" -eq 1 ] || fail "figure $args: not one line of error: $(cat "$d/err")"
done
[ ! -e "$d/a.png" ] && [ ! -e "$d/a.gif" ] || fail "a failed figure left a file"
ls "$d" | grep -q tmp && fail "a temporary was left behind"
echo "figures.sh: ok"
