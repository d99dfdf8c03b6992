#!/bin/sh
# make bench: the speed figures of issue 7, measured in one run.
#  (a) one 200-period run of Table 2 PS2 (nu = 1.3) at the default accuracy, timed inside the
#      program (capsule bench repeats it): time per run, steps/s, rhs evaluations per period;
#  (b) a 1000-value sweep (100 transient + 100 recorded periods each), 1 and 2 threads;
#  (c) a 200 x 200 map of average progression (rho x nu), all threads;
#  (d) the same trajectory in XPPAUT and in SciPy's solve_ivp (DOP853 with events), with the
#      average progression each gives and the time ratios;
#  (e) the explorer's headless frame-rate benchmark;
#  (f) the variational flow (issue 11: capsule stability, lyapunov) against a plain run: the
#      same run with Phi carried along (target: at most about 3x), the state's bits unchanged.
# Usage: scripts/bench.sh [BUILD_DIR]   (BENCH_MAP_N=200 sets the map size)
set -u
B=${1:-build}
C=$B/capsule
MAPN=${BENCH_MAP_N:-200}
[ -x "$C" ] || { echo "bench: $C not built (run make)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
key() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.1f", a / b; else print "n/a" }'; }
relerr() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; printf "%.2g", d / (b < 0 ? -b : b) }'; }
PS2="--preset table2-ps2 --set nu=1.3 --method dop853 --tol 1e-11 --transient 100 --periods 100"
cores=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)

echo "== capsule bench on $(uname -m), $cores cores; $(date -u '+%Y-%m-%d %H:%M UTC'); load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
echo "   (times are wall clock; other work on the machine inflates them: the load average says how much)"
echo "   (runs ask for the program default, dop853 at tol 1e-11, explicitly)"

echo
echo "== (a) one run: Table 2 PS2, nu = 1.3, 100 + 100 periods (target: under 2 ms)"
"$C" bench $PS2 --min-time 1 >"$tmp/a" || { echo "bench: capsule bench failed" >&2; exit 1; }
"$C" bench --preset table2-ps2 --set nu=1.3 --method dopri5 --tol 1e-11 --min-time 0.5 >"$tmp/a5"
"$C" bench --preset table2-ps2 --set nu=1.3 --method dop853 --tol 1e-13 --repeat 3 >"$tmp/aref"
"$C" bench --preset table2-ps2 --set nu=1.3 --method dop853 --tol 1e-10 --min-time 0.5 >"$tmp/a10"
ours_ms=$(key time_ms_median "$tmp/a")
ours_avg=$(key avg_progression "$tmp/a")
ref_avg=$(key avg_progression "$tmp/aref")
printf "   dop853 tol 1e-11: %s ms per run (median of %s, best %s ms), %s steps (%s rejected)\n" \
    "$ours_ms" "$(key runs "$tmp/a")" "$(key time_ms_best "$tmp/a")" "$(key steps "$tmp/a")" \
    "$(key rejected "$tmp/a")"
printf "   %s steps/s, %s rhs evaluations (%s per period), %s ns per evaluation all-in\n" \
    "$(key steps_per_s "$tmp/a")" "$(key rhs_evals "$tmp/a")" "$(key evals_per_period "$tmp/a")" \
    "$(key ns_per_eval "$tmp/a")"
printf "   avg_progression %s (tol 1e-13: %s, relative difference %s)\n" "$ours_avg" "$ref_avg" \
    "$(relerr "$ours_avg" "$ref_avg")"
printf "   dop853 tol 1e-10 (still 8 digits, events only to ~7e-10): %s ms (best %s), %s rhs evaluations per period, avg %s (rel %s)\n" \
    "$(key time_ms_median "$tmp/a10")" "$(key time_ms_best "$tmp/a10")" "$(key evals_per_period "$tmp/a10")" \
    "$(key avg_progression "$tmp/a10")" "$(relerr "$(key avg_progression "$tmp/a10")" "$ref_avg")"
printf "   for comparison dopri5 tol 1e-11: %s ms (best %s), %s rhs evaluations per period, avg %s (rel %s)\n" \
    "$(key time_ms_median "$tmp/a5")" "$(key time_ms_best "$tmp/a5")" "$(key evals_per_period "$tmp/a5")" \
    "$(key avg_progression "$tmp/a5")" "$(relerr "$(key avg_progression "$tmp/a5")" "$ref_avg")"

echo
echo "== (b) sweep: nu from 0.01 to 5.1, 1000 values, 100 + 100 periods each (target: under 1.5 s on 2 cores)"
for th in 1 2; do
    t0=$(now)
    "$C" sweep --preset table2-ps2 --method dop853 --tol 1e-11 --param nu --from 0.01 --to 5.1 \
        --steps 1000 --ic fresh --threads $th --csv "$tmp/sweep$th.csv" 2>/dev/null ||
        echo "   sweep with $th threads failed"
    t1=$(now)
    s=$(elapsed "$t0" "$t1")
    eval "sweep$th=$s"
    printf "   %d thread(s): %s s wall, %s runs/s\n" $th "$s" \
        "$(awk -v s="$s" 'BEGIN { printf "%.0f", 1000 / s }')"
done
if cmp -s "$tmp/sweep1.csv" "$tmp/sweep2.csv"; then same=identical; else same=DIFFERENT; fi
printf "   speed-up 2 vs 1 thread: %s; the two CSVs are %s\n" "$(ratio "$sweep1" "$sweep2")" "$same"

echo
echo "== (c) map: rho 0.5..1.2 x nu 0.01..5.1, $MAPN x $MAPN, 100 + 100 periods (target: under 2 minutes)"
t0=$(now)
"$C" map --preset table2-ps2 --method dop853 --tol 1e-11 --x rho:0.5:1.2:$MAPN \
    --y nu:0.01:5.1:$MAPN --threads "$cores" --csv "$tmp/map.csv" --png "$tmp/map.png" \
    2>"$tmp/map.err" || echo "   map failed: $(cat "$tmp/map.err")"
t1=$(now)
s=$(elapsed "$t0" "$t1")
pts=$((MAPN * MAPN))
printf "   %s s wall on %s threads, %s points/s; %s\n" "$s" "$cores" \
    "$(awk -v s="$s" -v n=$pts 'BEGIN { printf "%.0f", n / s }')" "$(head -c 200 "$tmp/map.err")"
mkdir -p "$B/bench"
cp "$tmp/map.csv" "$tmp/map.png" "$B/bench/" 2>/dev/null && echo "   written: $B/bench/map.csv, $B/bench/map.png"

echo
echo "== (d) the same trajectory elsewhere (Table 2 PS2, nu = 1.3, 200 periods)"
missing=""
command -v xppaut >/dev/null 2>&1 || missing="$missing xppaut"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=$(command -v python3)
"$PY" -c 'import scipy' >/dev/null 2>&1 || missing="$missing python3-scipy"
if [ -n "$missing" ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "   installing$missing"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >/dev/null 2>&1
        apt-get install -y -qq $missing >/dev/null 2>&1 || echo "   apt-get install$missing failed"
    else
        echo "   missing$missing: run  sudo apt-get install$missing"
    fi
fi
if command -v xppaut >/dev/null 2>&1; then
    cp tests/bench/capsule.ode "$tmp/"
    # the same file with a one-step run: xppaut's start-up and parsing, subtracted below
    sed 's/total=[0-9.e+-]*/total=0.36959913571644627/; s/output=capsule_xpp.dat/output=capsule_0.dat/' \
        tests/bench/capsule.ode >"$tmp/capsule0.ode"
    t0=$(now)
    (cd "$tmp" && xppaut -silent capsule0.ode >xpp0.log 2>&1)
    t1=$(now)
    x0=$(elapsed "$t0" "$t1")
    t0=$(now)
    (cd "$tmp" && xppaut -silent capsule.ode >xpp.log 2>&1)
    t1=$(now)
    if [ -s "$tmp/capsule_xpp.dat" ]; then
        xs=$(elapsed "$t0" "$t1")
        xavg=$(awk 'NR == 1001 { a = $4 } NR == 2001 { b = $4 } END { printf "%.10g", (b - a) / 100 }' \
            "$tmp/capsule_xpp.dat")
        echo "   XPPAUT 6.11 (tests/bench/capsule.ode): Dormand-Prince 8(3) ('83dp'), tol 1e-11,"
        echo "     friction through sign(X') in the right-hand side (no stick-slip events; this"
        echo "     trajectory never sticks, so sign(X') is the same model here); its output file"
        echo "     keeps 8 digits, so its average is good to about 1e-9 absolute"
        printf "     avg_progression %s (ours %s, relative difference %s)\n" "$xavg" "$ours_avg" \
            "$(relerr "$xavg" "$ref_avg")"
        xi=$(awk -v a="$xs" -v b="$x0" 'BEGIN { d = a - b; if (d < 0) d = 0; printf "%.3f", d }')
        printf "     %s s wall for the xppaut process, %s s of it start-up (a one-step run):\n" "$xs" "$x0"
        printf "     about %s s integrating: %s x our run (whole process: %s x)\n" "$xi" \
            "$(ratio "$(awk -v s="$xi" 'BEGIN { print s * 1000 }')" "$ours_ms")" \
            "$(ratio "$(awk -v s="$xs" 'BEGIN { print s * 1000 }')" "$ours_ms")"
    else
        echo "   XPPAUT ran but wrote no output: $(tail -2 "$tmp/xpp.log")"
    fi
else
    echo "   XPPAUT: not available, comparison skipped"
fi
if "$PY" -c 'import scipy' >/dev/null 2>&1; then
    "$PY" tests/bench/scipy_bench.py 1e-11 >"$tmp/sp" 2>&1
    if [ -n "$(key time_s "$tmp/sp")" ]; then
        ss=$(key time_s "$tmp/sp")
        savg=$(key avg_progression "$tmp/sp")
        echo "   SciPy $("$PY" -c 'import scipy; print(scipy.__version__)') solve_ivp (tests/bench/scipy_bench.py): DOP853, rtol = atol = 1e-11,"
        echo "     terminal events for X' = 0 and the stick band, phases switched as in MODEL.md 2.2"
        printf "     avg_progression %s (relative difference to our tol-1e-13 run %s)\n" "$savg" \
            "$(relerr "$savg" "$ref_avg")"
        printf "     %s s integration, %s rhs evaluations, %s events: %s x our run\n" "$ss" \
            "$(key rhs_evals "$tmp/sp")" "$(key events "$tmp/sp")" \
            "$(ratio "$(awk -v s="$ss" 'BEGIN { print s * 1000 }')" "$ours_ms")"
    else
        echo "   SciPy run failed: $(tail -2 "$tmp/sp")"
    fi
else
    echo "   SciPy: not available, comparison skipped"
fi

echo
echo "== (e) explorer frame rate"
if "$C" tui --help 2>&1 | grep -q -- '--bench'; then
    "$C" tui --bench 3 --preset table2-ps2 2>&1 | tail -1 | sed 's/^/   /'
else
    echo "   capsule tui --bench is not available in this build"
fi

echo
echo "== (f) variational flow: the run of (a) with its 3x3 Phi carried along (target: at most about 3x)"
"$C" bench $PS2 --variational --min-time 1 >"$tmp/v" || echo "   capsule bench --variational failed"
"$C" bench $PS2 --set nu_m=0.9 --min-time 0.5 >"$tmp/p9"
"$C" bench $PS2 --set nu_m=0.9 --variational --min-time 0.5 >"$tmp/v9"
printf "   plain %s ms (best %s), variational %s ms (best %s): %s x (best %s x)\n" \
    "$ours_ms" "$(key time_ms_best "$tmp/a")" "$(key time_ms_median "$tmp/v")" \
    "$(key time_ms_best "$tmp/v")" "$(ratio "$(key time_ms_median "$tmp/v")" "$ours_ms")" \
    "$(ratio "$(key time_ms_best "$tmp/v")" "$(key time_ms_best "$tmp/a")")"
if [ "$(key avg_progression "$tmp/v")" = "$ours_avg" ] && [ "$(key steps "$tmp/v")" = "$(key steps "$tmp/a")" ]; then
    echo "   same steps and the same avg_progression to the last digit: the state is a plain run's"
else
    echo "   DIFFERENT from the plain run: avg $(key avg_progression "$tmp/v") vs $ours_avg"
fi
printf "   nu- = 0.9 (tangents cut at theta' = 0): plain %s ms, variational %s ms: %s x (best %s x)\n" \
    "$(key time_ms_median "$tmp/p9")" "$(key time_ms_median "$tmp/v9")" \
    "$(ratio "$(key time_ms_median "$tmp/v9")" "$(key time_ms_median "$tmp/p9")")" \
    "$(ratio "$(key time_ms_best "$tmp/v9")" "$(key time_ms_best "$tmp/p9")")"
