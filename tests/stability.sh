#!/bin/sh
# capsule stability and capsule lyapunov end to end, checked with other commands:
#  - the orbit stability prints is a fixed point of `capsule run` started there (one period);
#  - the trace of its monodromy matrix equals central differences of that one-period map (three
#    pairs of `capsule run`, tol 1e-13) and the sum of the multipliers' real parts;
#  - lyapunov's largest exponent equals ln|largest multiplier| / T;
#  - a sticking orbit: a multiplier 0, an exponent -inf (null in JSON, "annihilated");
#  - no convergence: exit 1, "orbit": null, a message; friction=sign: exit 2;
#  - every printed multiplier or exponent says it is of the reduced state (theta, theta', X');
#  - sweep/map --stability: the columns, chaotic at rho = 0.542857 (no multiplier: no period),
#    the period-2 orbit's multiplier as capsule stability gives it; the figure kinds lyapunov
#    and lyapunov-map draw (a PNG of some size) and count the chaotic values.
CAPSULE=${CAPSULE:-build/capsule}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "stability: $*"; fail=1; }
# the numbers of a one-line JSON list: key FILE
list() { sed -n "s/^ *\"$1\": \[\(.*\)\],*$/\1/p" "$2" | sed 's/"[a-z_]*": //g' | tr -d '[]{}" ' | tr ',' ' '; }
num() { sed -n "s/^ *\"$1\": \([^,]*\),*$/\1/p" "$2"; }

"$CAPSULE" stability --set nu=1.3 --json >"$tmp/s.json" 2>"$tmp/s.err" || no "stability failed: $(cat "$tmp/s.err")"
grep -q '"stable": true' "$tmp/s.json" || no "nu = 1.3 is not stable"
grep -q '"sequence": "slip+, slip-, slip+"' "$tmp/s.json" || no "unexpected sequence: $(grep sequence "$tmp/s.json")"
set -- $(list orbit "$tmp/s.json")
th=$1 dth=$2 dX=$4
[ -n "$dX" ] || no "no orbit in the JSON"
M=$(list monodromy "$tmp/s.json")
mult=$(list multipliers "$tmp/s.json")
T=$(sed -n 's/.*"period_tau": \([0-9.e+-]*\).*/\1/p' "$tmp/s.json")

set -- $("$CAPSULE" run --set nu=1.3 --set theta0="$th" --set dtheta0="$dth" --set dX0="$dX" \
    --transient 0 --periods 1 --tol 1e-13 --json | sed -n '/"poincare"/,/]]/p' | sed -n 2p |
    tr -d '[]' | tr ',' ' ')
awk -v a="$1" -v b="$2" -v c="$4" -v x="$th" -v y="$dth" -v z="$dX" 'BEGIN {
    d = a - x; if (d < 0) d = -d; e = b - y; if (e < 0) e = -e; f = c - z; if (f < 0) f = -f;
    if (d > 1e-9 || e > 1e-9 || f > 1e-9) { print "not a fixed point:", d, e, f; exit 1 } }' ||
    no "the orbit is not a fixed point of capsule run"
d=1e-5
tr=0
for k in 0 1 2; do
    set -- $th $dth $dX
    p="$1 $2 $3" m="$1 $2 $3"
    case $k in
    0) p="$(awk -v v=$1 -v d=$d 'BEGIN{printf "%.17g", v + d}') $2 $3"
       m="$(awk -v v=$1 -v d=$d 'BEGIN{printf "%.17g", v - d}') $2 $3" ;;
    1) p="$1 $(awk -v v=$2 -v d=$d 'BEGIN{printf "%.17g", v + d}') $3"
       m="$1 $(awk -v v=$2 -v d=$d 'BEGIN{printf "%.17g", v - d}') $3" ;;
    2) p="$1 $2 $(awk -v v=$3 -v d=$d 'BEGIN{printf "%.17g", v + d}')"
       m="$1 $2 $(awk -v v=$3 -v d=$d 'BEGIN{printf "%.17g", v - d}')" ;;
    esac
    fp=$("$CAPSULE" run --set nu=1.3 --set theta0=${p%% *} --set dtheta0=$(echo $p | cut -d' ' -f2) \
        --set dX0=${p##* } --transient 0 --periods 1 --tol 1e-13 --json | sed -n '/"poincare"/,/]]/p' |
        sed -n 2p | tr -d '[]' | tr ',' ' ')
    fm=$("$CAPSULE" run --set nu=1.3 --set theta0=${m%% *} --set dtheta0=$(echo $m | cut -d' ' -f2) \
        --set dX0=${m##* } --transient 0 --periods 1 --tol 1e-13 --json | sed -n '/"poincare"/,/]]/p' |
        sed -n 2p | tr -d '[]' | tr ',' ' ')
    col=$((k == 2 ? 4 : k + 1))
    tr=$(echo "$fp|$fm" | awk -F'|' -v c=$col -v d=$d -v t=$tr '{ split($1, a, " "); split($2, b, " ");
        printf "%.12g", t + (a[c] - b[c]) / (2 * d) }')
done
echo "$M $mult $tr" | awk '{ trM = $1 + $5 + $9; s = 0; for (i = 10; i <= 18; i += 3) s += $i;
    fd = $19; if (ENVIRON["VERBOSE"]) print "trace", trM, "FD", fd, "sum", s;
    if ((trM - fd)^2 > 1e-14 || (trM - s)^2 > 1e-18) { print "trace", trM, "FD", fd, "sum", s; exit 1 } }' ||
    no "the monodromy's trace disagrees with central differences of capsule run or the multipliers"

"$CAPSULE" lyapunov --set nu=1.3 --json >"$tmp/l.json" || no "lyapunov failed"
set -- $(list exponents "$tmp/l.json")
l1=$1
a1=$(echo "$mult" | awk '{ print $3 }')
awk -v l=$l1 -v a=$a1 -v T=$T 'BEGIN { d = l - log(a) / T; if (d < 0) d = -d; if (d > 2e-3) { print l, log(a) / T; exit 1 } }' ||
    no "lambda1 $l1 is not ln|mu1|/T"

"$CAPSULE" stability --set nu=1.3 --set mu=0.1 --json >"$tmp/k.json" || no "sticking stability failed"
set -- $(list multipliers "$tmp/k.json")
awk -v a="$9" 'BEGIN { if (a > 1e-12) exit 1 }' || no "a sticking orbit without a multiplier 0 ($9)"
"$CAPSULE" lyapunov --set nu=1.3 --set mu=0.1 --periods 200 --json >"$tmp/kl.json" || no "sticking lyapunov failed"
grep -q '"annihilated": \[false, false, true\]' "$tmp/kl.json" || no "no annihilated X' exponent"
grep -q '"exponents": \[[^]]*, null\]' "$tmp/kl.json" || no "the -inf exponent is not null in JSON"
"$CAPSULE" lyapunov --set nu=1.3 --set mu=0.1 --periods 200 >"$tmp/kl.txt"
grep -q 'lambda3 *-inf' "$tmp/kl.txt" || no "text: no -inf exponent"

"$CAPSULE" stability --set rho=0.6 --set nu=0.113877551020408 --period 1 --json >"$tmp/n.json" 2>"$tmp/n.err"
[ $? = 1 ] || no "no convergence should exit 1"
grep -q '"orbit": null' "$tmp/n.json" || no "an orbit printed that was not found"
grep -q 'did not converge' "$tmp/n.err" || no "no message: $(cat "$tmp/n.err")"
"$CAPSULE" stability --set rho=0.6 --set nu=0.113877551020408 --period 1 >"$tmp/n.txt" 2>/dev/null
grep -q 'multipliers' "$tmp/n.txt" && no "text prints multipliers of an orbit not found"
"$CAPSULE" stability --set rho=0.6 --set nu=0.113877551020408 --json >"$tmp/p2.json" ||
    no "the period-2 orbit (the run's period) was not found"
grep -q '"period": 2' "$tmp/p2.json" || no "not period 2"
"$CAPSULE" stability --set friction=sign 2>"$tmp/e"
[ $? = 2 ] || no "friction=sign should be refused (exit 2)"
grep -q 'friction=sign' "$tmp/e" || no "friction=sign message: $(cat "$tmp/e")"
"$CAPSULE" lyapunov --set friction=sign 2>/dev/null
[ $? = 2 ] || no "lyapunov friction=sign should be refused"

"$CAPSULE" stability --set nu=1.3 >"$tmp/t.txt"
"$CAPSULE" lyapunov --set nu=1.3 --periods 100 >"$tmp/lt.txt"
for f in "$tmp/t.txt" "$tmp/lt.txt" "$tmp/s.json" "$tmp/l.json"; do
    grep -q "reduced state (theta, theta', X')" "$f" || no "$(basename "$f") does not say reduced state"
done
NU=0.113877551020408
"$CAPSULE" sweep --set nu=$NU --param rho --from 0.542857142857143 --to 0.6 --steps 2 --stability \
    --json >"$tmp/sw.json" 2>/dev/null || no "sweep --stability failed"
awk '/"value"/ { n++; split($0, a, "\"lyapunov_max\": "); split(a[2], b, ","); l[n] = b[1];
    split($0, c, "\"max_multiplier\": "); split(c[2], d, ","); m[n] = d[1] }
    END { if (n != 2 || !(l[1] > 0.01) || m[1] != "null" || !(m[2] > 0.6 && m[2] < 0.65) || !(l[2] < -0.05)) {
        print n, l[1], m[1], l[2], m[2]; exit 1 } }' "$tmp/sw.json" ||
    no "sweep --stability: not chaotic at rho 0.542857 and period 2 at 0.6"
"$CAPSULE" stability --set nu=$NU --set rho=0.6 --json >"$tmp/p6.json"
m2=$(sed -n 's/.*"value": 0.59999999999999998.*"max_multiplier": \([^,]*\),.*/\1/p' "$tmp/sw.json")
set -- $(list multipliers "$tmp/p6.json")
# the sweep's own runs (converged transient, tol 1e-10) reach the same orbit; with stability's
# run options (100 fixed transient periods, tol 1e-11) they are stability's run
awk -v a="$m2" -v b="$3" 'BEGIN { d = a - b; exit !(a != "" && d * d < 1e-18) }' ||
    no "sweep's max_multiplier $m2 is not stability's |mu1| $3"
"$CAPSULE" sweep --set nu=$NU --param rho --from 0.542857142857143 --to 0.6 --steps 2 --stability \
    --transient 100 --tol 1e-11 --json >"$tmp/sw11.json" 2>/dev/null || no "sweep --stability failed"
m2=$(sed -n 's/.*"value": 0.59999999999999998.*"max_multiplier": \([^,]*\),.*/\1/p' "$tmp/sw11.json")
[ -n "$m2" ] && [ "$m2" = "$3" ] || no "with its run options, sweep's max_multiplier $m2 is not stability's |mu1| $3"
"$CAPSULE" sweep --set nu=1.3 --param rho --from 0.9 --to 0.9 --steps 1 --stability --csv "$tmp/sw.csv" ||
    no "sweep --stability --csv failed"
head -1 "$tmp/sw.csv" | grep -q ',period,attractor,max_multiplier,lyapunov_max,transient,residual,W_in_mgl,.*,speed_per_watt_m_s_W$' || no "sweep CSV header: $(head -1 "$tmp/sw.csv")"
"$CAPSULE" sweep --set nu=1.3 --param rho --from 0.9 --to 0.9 --steps 1 --csv "$tmp/sw0.csv"
grep -q max_multiplier "$tmp/sw0.csv" && no "the columns without --stability"
"$CAPSULE" map --set nu=1.3 --x rho:0.85:0.9:2 --y mu:0.01:0.1:2 --stability --csv "$tmp/m.csv" 2>/dev/null ||
    no "map --stability failed"
head -1 "$tmp/m.csv" | grep -q ',status,attractor,max_multiplier,lyapunov_max,transient,residual,W_in_mgl,' || no "map CSV header: $(head -1 "$tmp/m.csv")"
awk -F, 'NR > 1 { if (!($11 > 0 && $11 < 1) || !($12 < 0) || $10 != "P1+") bad++ } END { exit bad > 0 || NR != 5 }' "$tmp/m.csv" ||
    no "map --stability values: $(cat "$tmp/m.csv")"
"$CAPSULE" map --set friction=sign --x rho:0.85:0.9:2 --y mu:0.01:0.1:2 --stability --csv "$tmp/m2.csv" 2>/dev/null
[ $? = 2 ] || no "map --stability with friction=sign should be refused"

"$CAPSULE" figure lyapunov --set nu=$NU --param rho --from 0.542857142857143 --to 0.6 --steps 2 \
    --size 600x500 -o "$tmp/ly.png" 2>"$tmp/ly.err" || no "figure lyapunov failed: $(cat "$tmp/ly.err")"
grep -q '1 value with lambda_max > 0.005' "$tmp/ly.err" || no "figure lyapunov note: $(cat "$tmp/ly.err")"
"$CAPSULE" figure lyapunov-map --set nu=1.3 --x rho:0.85:0.9:3 --y mu:0.01:0.1:3 --size 700x500 \
    -o "$tmp/lm.png" 2>"$tmp/lm.err" || no "figure lyapunov-map failed: $(cat "$tmp/lm.err")"
grep -q '0 chaotic, 0 near zero, .* (of 9)' "$tmp/lm.err" || no "figure lyapunov-map note: $(cat "$tmp/lm.err")"
for f in ly lm; do
    [ "$(od -An -c -j1 -N3 "$tmp/$f.png" | tr -d ' ')" = "PNG" ] || no "$f.png is not a PNG"
    [ "$(wc -c <"$tmp/$f.png")" -gt 15000 ] || no "$f.png is suspiciously small (blank?)"
done
[ "$fail" = 0 ] && echo "stability: ok"
exit $fail
