#!/bin/sh
# Robustness of the commands added for the stability analyses (issue 22), as a hostile or
# careless user would try them: the process's own standard stream as an output file, the work
# limit and Ctrl-C of stability, lyapunov and continue, friction=sign, two outputs on one file
# or an output on an input, map --stability describing the map's own runs, preset names at the
# length limit and with control characters, underflowing values, a missing or read-only HOME,
# and ranges whose ends are the same number.
TEST=robust2
LIMIT=${ROBUST2_TIMEOUT:-60}
. "$(dirname "$0")/lib/expect.sh"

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
    mm=$(awk -F, -v r="$rho" -v n="$nu" 'NR > 1 && ($1 - r) ^ 2 + ($2 - n) ^ 2 < 1e-18 { print $11 }' m1.csv)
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
mm=$(awk -F, 'NR == 2 { print $8 " " $11 }' m2.csv)
timeout 60 "$CAPSULE" stability --set rho=1.06 --set nu=0.01 --transient 1000 --tol 1e-11 \
    --json >cell.json 2>/dev/null
mu=$(tr -d ' \n' <cell.json | sed -n 's/.*"multipliers":\[{[^}]*"abs":\([^,}]*\)}.*/\1/p')
awk -v a="${mm#* }" -v b="$mu" 'BEGIN { d = a - b; exit !(b != "" && d * d < 1e-22) }' &&
    [ "${mm% *}" = 3 ] && ok || bad "map --stability --transient 1000: '$mm', stability '$mu'"

# 22.4 the work limit of stability, lyapunov and continue is run's; continue's run at --from too
for c in stability lyapunov "continue --param rho --from 0.8 --to 0.9"; do
    n=$(echo "$c" | cut -d' ' -f1)
    expect "$n-transient" 2 "far above the limit" $c --transient 100000000
    expect "$n-dt" 2 "far above the limit" $c --method rk4 --dt 1e-9
    expect "$n-dt-300" 2 "is too small for tau up to" $c --method rk4 --dt 1e-300
    expect "$n-omega" 2 "far above the limit" $c --set omega=1e-6
    expect "$n-nu" 2 "far above the limit" $c --set nu=1e6
done
expect lyapunov-periods 2 "far above the limit" lyapunov --periods 100000000

# 22.4 SIGTERM and SIGINT (Ctrl-C; a background job of sh ignores it, so it is set back to its
# default) stop them with what was done, exit 143 or 130
# stopped NAME 'TEXT IN STDERR' ARGS...: TERM after 3 s (each would run a minute or more); INT
# instead when NAME ends in -int
stopped() {
    name=$1
    text=$2
    shift 2
    sig=TERM want=143
    case $name in *-int) sig=INT want=130 ;; esac
    env --default-signal=INT "$CAPSULE" "$@" >"$name.out" 2>"$name.err" </dev/null &
    pid=$!
    sleep 3
    kill -$sig $pid
    wait $pid
    got=$?
    [ "$got" = $want ] && grep -qF -- "$text" "$name.err" && ok ||
        bad "$name: exit $got, expected $want and '$text': $(head -c 300 "$name.err")"
}
stopped stability-term "stability interrupted at tau = " stability --transient 2000000 --json
grep -q '"status": "cancelled"' stability-term.out && ok || bad "stability-term: no status object"
stopped lyapunov-term "measured periods: the exponents are those of these periods" \
    lyapunov --periods 1000000 --transient 10
grep -q "^interrupted  after [0-9]* of the 1000000 measured periods" lyapunov-term.out &&
    grep -q "^  lambda1    -0.0798" lyapunov-term.out && ok || bad "lyapunov-term: $(cat lyapunov-term.out)"
stopped lyapunov-term-json "lyapunov interrupted" lyapunov --periods 1000000 --transient 10 --json
grep -q '"status": "cancelled"' lyapunov-term-json.out && grep -q '"exponents": \[-0.0798' \
    lyapunov-term-json.out && ok || bad "lyapunov-term-json: $(head -c 300 lyapunov-term-json.out)"
stopped continue-term "continue interrupted: the 1 branch" continue --param nu --from 0.5 --to 5 \
    --step-max 1e-5 --max-points 1000000 --summary --csv cont.csv
grep -q "^branch 0 .*: cancelled" continue-term.out && [ "$(wc -l <cont.csv)" -gt 10 ] && ok ||
    bad "continue-term: $(cat continue-term.out)"
stopped continue-term-run "continue interrupted in the run at nu = 0.5" continue --param nu \
    --from 0.5 --to 1 --transient 2000000
stopped stability-int "stability interrupted at tau = " stability --transient 2000000
stopped lyapunov-int "lyapunov interrupted after" lyapunov --periods 1000000 --transient 10
grep -q "^interrupted  after [0-9]* of the 1000000 measured periods" lyapunov-int.out && ok ||
    bad "lyapunov-int: $(cat lyapunov-int.out)"
stopped continue-int "continue interrupted: the 1 branch" continue --param nu --from 0.5 --to 5 \
    --step-max 1e-5 --max-points 1000000 --summary

# 22.10 continue --json on lift-off prints its status object, as stability and lyapunov do
expect continue-liftoff 1 "lift off" continue --param nu --from 0.5 --to 1 --set h=3.5 --json
grep -q '"status": "liftoff"' continue-liftoff.out && grep -q '"branches": null' continue-liftoff.out &&
    ok || bad "continue-liftoff: $(head -c 200 continue-liftoff.out)"
# 22.10 a range whose ends are (numerically) the same: one clear message, exit 2 before any work
expect continue-same 2 "are numerically the same value" continue --param nu --from 1.3 \
    --to 1.2999999999999999
expect continue-equal 2 "--from 1 and --to 1 are the same value" continue --param nu --from 1 --to 1
expect figure-cont-same 2 "--from 1 and --to 1 are the same value" figure continuation \
    --param nu --from 1 --to 1 -o c.png

# 22.3 the process's own standard stream as an output: written through, never renamed over
echo "old line" >log.txt
timeout 60 "$CAPSULE" run $short --csv /dev/stdout >>log.txt 2>stdout.err
st=$?
[ $st = 0 ] && [ "$(head -1 log.txt)" = "old line" ] && sed -n 2p log.txt | grep -q '^tau,theta,' &&
    grep -q '^average ' log.txt && ok || bad "--csv /dev/stdout >>log: exit $st: $(head -3 log.txt)"
{ timeout 60 "$CAPSULE" run $short --csv /dev/stdout 2>pipe.err; echo $? >pipe.st; } | cat >pipe.out
[ "$(cat pipe.st)" = 0 ] && head -1 pipe.out | grep -q '^tau,theta,' && grep -q '^average ' pipe.out &&
    ok || bad "--csv /dev/stdout into a pipe: exit $(cat pipe.st): $(cat pipe.err)"
{ timeout 60 "$CAPSULE" sweep --param rho --from 0.8 --to 0.9 --steps 2 $short \
    --csv /proc/self/fd/1 2>/dev/null; echo $? >pipe.st; } | cat >sweep-pipe.out
[ "$(cat pipe.st)" = 0 ] && [ "$(grep -c '^0\.[89][0-9]*,up,ok,' sweep-pipe.out)" = 2 ] && ok ||
    bad "sweep --csv /proc/self/fd/1 into a pipe: $(head -3 sweep-pipe.out)"
echo "err line" >err.log
timeout 60 "$CAPSULE" run $short --csv /dev/stderr >/dev/null 2>>err.log
[ "$(head -1 err.log)" = "err line" ] && sed -n 2p err.log | grep -q '^tau,' && ok ||
    bad "--csv /dev/stderr 2>>log: $(head -2 err.log)"
# another descriptor's file (fd 5 here) is written as that file, its free space checked on its
# own file system (the directory /proc/self/fd has none: it was refused)
echo "fd line" >fd5.csv
timeout 60 "$CAPSULE" run $short --csv /proc/self/fd/5 5>>fd5.csv >/dev/null 2>fd5.err
st=$?
[ $st = 0 ] && head -1 fd5.csv | grep -q '^tau,theta,' && ok ||
    bad "--csv /proc/self/fd/5: exit $st: $(cat fd5.err)"
ln -s /dev/stdout so.png
echo "x" >img.log
timeout 60 "$CAPSULE" figure time $short --size 400x300 -o so.png >>img.log 2>/dev/null
[ "$(head -1 img.log)" = x ] && [ "$(sed -n 2p img.log | head -c 4 | od -An -c | tr -d ' ')" = "211PNG" ] &&
    [ -L so.png ] && ok || bad "figure -o a link to /dev/stdout: $(file img.log)"
ls -a /tmp | grep -q "capsule-stream.capsule-tmp.$$" && bad "a stream's temporary was left" || ok

# the paper's Eq. 18 with an adaptive method: refused at once (it ground on for minutes at
# tau < 1); with the paper's fixed step it runs
expect eq18-adaptive 2 "needs a fixed-step method" run --set equations=eq18 --set friction=sign \
    --transient 0 --periods 1
expect eq18-fixed 0 "" run --set equations=eq18 --set friction=sign --method rk4 --transient 0 \
    --periods 1

# 22.8 two outputs on one file, an output on the preset being read: refused before the run
expect same-png 2 "are the same file" basins --x rho:0.5:1:2 --y nu:1:2:2 --csv same.png \
    --png same.png $short
[ ! -e same.png ] && ok || bad "same-png: a file was written"
expect same-png-dot 2 "are the same file" basins --x rho:0.5:1:2 --y nu:1:2:2 --csv same.png \
    --png ./same.png $short
expect same-ini 2 "are the same file" run $short --csv both.ini --save-preset ./both.ini --force
[ ! -e both.ini ] && ok || bad "same-ini: a file was written"
echo old >exists.png
ln -s exists.png alias.png
expect same-link 2 "are the same file" map --x rho:0.5:1:2 --y nu:1:2:2 --csv exists.png \
    --png alias.png $short
[ "$(cat exists.png)" = old ] && ok || bad "same-link: the file was replaced"
cp "$CAPSULE_PRESET_DIR/table1-ps1.ini" mine.ini
expect replay-on-input 2 "that is the preset being read" replay ./mine.ini --csv mine.ini
expect run-on-input 2 "that is the preset being read" run --preset ./mine.ini $short --csv ./mine.ini
cmp -s mine.ini "$CAPSULE_PRESET_DIR/table1-ps1.ini" && ok || bad "the input preset was changed"
expect save-on-input 2 "exists; not overwriting it" run --preset ./mine.ini $short --save-preset mine.ini
expect save-on-input-force 0 "saved preset" run --preset ./mine.ini $short --save-preset mine.ini --force
expect two-devnull 0 "" run $short --csv /dev/null --save-preset /dev/null --force
# an output on standard output while --json writes there would break the JSON (a file or pipe
# keeps both): refused before the run; into /dev/null or without --json it is written through
timeout 60 "$CAPSULE" run $short --csv /dev/stdout --json >json-csv.out 2>json-csv.err
st=$?
[ $st = 2 ] && grep -qF "is standard output, where --json writes" json-csv.err && [ ! -s json-csv.out ] &&
    ok || bad "--csv /dev/stdout --json >file: exit $st: $(head -c 200 json-csv.err)"
{ timeout 60 "$CAPSULE" sweep --param nu --from 0.5 --to 1 --steps 2 $short --csv /proc/self/fd/1 \
    --json 2>json-pipe.err; echo $? >pipe.st; } | cat >/dev/null
[ "$(cat pipe.st)" = 2 ] && grep -qF "where --json writes" json-pipe.err && ok ||
    bad "sweep --csv /proc/self/fd/1 --json | cat: exit $(cat pipe.st): $(cat json-pipe.err)"
timeout 60 "$CAPSULE" run $short --csv /dev/stdout --json >/dev/null 2>&1 && ok ||
    bad "--csv /dev/stdout --json >/dev/null was refused"

# 22.10 a preset name whose NAME.ini fits saves (its temporary is cut to fit; 240 and 251 bytes
# failed on 9f161eb whatever the PID's digits); one longer is refused before the run
for n in 240 251; do
    pn=$(printf "%0${n}d" 0 | tr 0 p)
    expect "name-$n" 0 "saved preset" run $short --save-preset "$pn"
    [ -f "xdg/capsule/presets/$pn.ini" ] && ok || bad "name-$n: no file"
    expect "load-$n" 0 "" run $short --preset "$pn"
done
expect name-252 2 "File name too long" run $short --save-preset "$(printf '%0252d' 0)"
ls -a xdg/capsule/presets | grep -q capsule-tmp && bad "a temporary was left" || ok
# capsule presets shows names and descriptions with their control characters escaped
evil=$(printf 'evil\033[31mred\nline\302\233x\377')
printf '[preset]\ndescription = d\033]0;title\007\n[model]\nrho = 1\n' >"xdg/capsule/presets/$evil.ini"
expect presets-escaped 0 "" presets --paths
grep -qF 'evil\x1b[31mred\nline\u009bx\xff' presets-escaped.out && grep -qF 'd\x1b]0;title\x07' \
    presets-escaped.out && ! tr -d '\n' <presets-escaped.out | grep -q "$(printf '\033')" && ok ||
    bad "presets: control characters reach the terminal: $(tail -3 presets-escaped.out | od -c | head -3)"
rm -f "xdg/capsule/presets/$evil.ini"
# a parameter written non-zero that would be read as 0 (or a subnormal) is refused
expect underflow-400 2 "parameter 'rho': 1e-400 is refused: too small to hold" run --set rho=1e-400
expect underflow-neg 2 "too small to hold" run --set nu=-1e-400
expect underflow-310 2 "parameter 'rho'" run --set rho=1e-310
expect underflow-from 2 "too small to hold" sweep --param rho --from 1e-400 --to 1 --steps 2
# HOME unset or empty: no presets under ./.local/share; a read-only HOME: exit 2, named
mkdir home-cwd && cd home-cwd || exit 1
for h in unset empty; do
    if [ $h = unset ]; then
        env -u HOME -u XDG_DATA_HOME "$CAPSULE" run $short --save-preset mine >../home.out 2>../home.err
    else
        HOME= env -u XDG_DATA_HOME "$CAPSULE" run $short --save-preset mine >../home.out 2>../home.err
    fi
    st=$?
    [ $st = 2 ] && grep -q "neither HOME nor XDG_DATA_HOME is set" ../home.err && [ ! -e .local ] &&
        ok || bad "HOME $h: exit $st, $(ls -A): $(cat ../home.err)"
done
cd .. || exit 1
mkdir rohome
if [ "$(id -u)" = 0 ]; then
    mount -t tmpfs -o ro,size=1m tmpfs rohome 2>/dev/null || rmdir rohome
else
    chmod 555 rohome
fi
if [ -d rohome ]; then
    HOME="$PWD/rohome" env -u XDG_DATA_HOME "$CAPSULE" run $short --save-preset mine >ro.out 2>ro.err
    st=$?
    [ $st = 2 ] && grep -q "rohome/.local/share/capsule/presets: cannot create or write" ro.err &&
        [ ! -s ro.out ] && ok || bad "read-only HOME: exit $st: $(cat ro.err)"
    umount rohome 2>/dev/null || chmod 755 rohome
fi

echo "robust2: $pass passed, $fail failed"
[ "$fail" = 0 ]
