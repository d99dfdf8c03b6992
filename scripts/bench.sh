#!/bin/sh
# make bench: the speed figures of issues 7, 11 and 14, measured in one run, each against its
# target, with a closing table of those of issue 14.
#  (a) start-up of a text command (wall time and memory), and of a 3D figure for contrast;
#  (b) one run of Table 2 PS2 (nu = 1.3), timed inside the program (capsule bench repeats it):
#      200 fixed periods, and at the default settings (the transient ends once converged);
#      the accuracy rule: avg_progression at the default settings against tol 1e-13;
#  (c) a 1000-value nu sweep at the default settings, 1 and 2 threads, and over 2 MPI ranks;
#  (d) a 200 x 200 map of average progression (rho x nu) at the default settings;
#  (e) the same 200-period trajectory in XPPAUT and in SciPy's solve_ivp (DOP853 with events);
#  (f) the explorer's headless frame-rate benchmark;
#  (g) the variational flow (issue 11: capsule stability, lyapunov) against a plain run: the
#      same run with Phi carried along (target: at most about 3x), the state's bits unchanged;
#  (h) issue 24, whole analyses landing on their attractors by Newton's method: the sweep of
#      (c), the map of (d), 100 x 100 basins and capsule report against their targets, and the
#      accuracy rule on 300 random points of each engine (build/tests/test_landing).
# Usage: scripts/bench.sh [BUILD_DIR]   (BENCH_MAP_N=200 sets the map size)
set -u
B=${1:-build}
C=$B/capsule
M=$B/capsule-mpi
MAPN=${BENCH_MAP_N:-200}
[ -x "$C" ] || { echo "bench: $C not built (run make)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
key() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.1f", a / b; else print "n/a" }'; }
relerr() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; printf "%.2g", d / (b < 0 ? -b : b) }'; }
loadavg() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null; }
# timed COMMAND...: run it with its CPU time (user + system) in $tmp/cpu; cpu_s prints that time
# and idle_s that over the cores (an idle machine keeping them all busy: what a loaded one allows)
timed() { /usr/bin/time -f '%U %S' -o "$tmp/cpu" "$@"; }
cpu_s() { awk '{ printf "%.2f", $1 + $2 }' "$tmp/cpu"; }
idle_s() { awk -v c="$cores" '{ printf "%.2f", ($1 + $2) / c }' "$tmp/cpu"; }
# the closing table: one line per target
summary=$tmp/summary
: >"$summary"
# target NAME MEASURED UNIT LIMIT le|ge: "ok" when MEASURED <= LIMIT (le) or >= LIMIT (ge)
target() {
    awk -v n="$1" -v v="$2" -v u="$3" -v l="$4" -v op="$5" 'BEGIN {
        ok = (v == "" || v == "n/a") ? "not measured" : (op == "le" ? (v + 0 <= l + 0) : (v + 0 >= l + 0)) ? "met" : "MISSED"
        printf "   %-44s %12s %-6s (target %s %s %s)  %s\n", n, v, u, op == "le" ? "<=" : ">=", l, u, ok
    }' >>"$summary"
}
PS2="--preset table2-ps2 --set nu=1.3"
cores=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
root=""
[ "$(id -u)" = 0 ] && root=--allow-run-as-root
export OMPI_MCA_btl_vader_single_copy_mechanism=none

echo "== capsule bench on $(uname -m), $cores cores; $(date -u '+%Y-%m-%d %H:%M UTC'); load average $(loadavg)"
echo "   (times are wall clock; other work on the machine inflates them: the load average says how much)"
echo "   (default settings: dop853 at tol 5e-12 for a run, 1e-10 for sweeps and maps, and the"
echo "    transient ends once the Poincare map has converged to 10 x tol)"

echo
echo "== (a) start-up: capsule run --transient 0 --periods 1 (target: 10 ms and 12 MB)"
N=30
"$C" run --transient 0 --periods 1 >/dev/null || { echo "bench: capsule run failed" >&2; exit 1; }
# perf stat times the process alone; without perf, a shell loop (which adds the shell's fork)
if perf stat -r 3 /bin/true >/dev/null 2>&1; then
    how="perf stat, mean of $N"
    pstat() { perf stat -r $N "$@" 2>&1 >/dev/null | awk '/seconds time elapsed/ { printf "%.1f", 1000 * $1 }'; }
else
    how="mean of $N, shell loop"
    pstat() {
        t0=$(now)
        i=0
        while [ $i -lt $N ]; do "$@" >/dev/null; i=$((i + 1)); done
        t1=$(now)
        awk -v a="$t0" -v b="$t1" -v n=$N 'BEGIN { printf "%.1f", 1000 * (b - a) / n }'
    }
fi
start_ms=$(pstat "$C" run --transient 0 --periods 1)
true_ms=$(pstat /bin/true)
rss_kb=$(/usr/bin/time -f '%M' "$C" run --transient 0 --periods 1 2>&1 >/dev/null | tail -1)
start_mb=$(awk -v k="$rss_kb" 'BEGIN { printf "%.1f", k / 1024 }')
printf "   %s ms per command (%s, process start to exit), %s MB maximum resident\n" \
    "$start_ms" "$how" "$start_mb"
printf "   (starting /bin/true takes %s ms here now: that much of it is the machine's process start-up)\n" \
    "$true_ms"
libs=$(ldd "$C" | grep -c -i -E 'osmesa|llvm')
printf "   OSMesa/LLVM linked into %s: %s (loaded with dlopen by the first 3D figure only)\n" "$C" \
    "$([ "$libs" -eq 0 ] && echo no || echo YES)"
t0=$(now)
f3=$(/usr/bin/time -f '%M' "$C" figure mechanism --size 600x450 --transient 2 --periods 1 \
    -o "$tmp/m.png" 2>&1 >/dev/null | tail -1)
t1=$(now)
printf "   for contrast, a 3D figure (mechanism, 600x450): %s s, %s MB (OSMesa and LLVM loaded)\n" \
    "$(elapsed "$t0" "$t1")" "$(awk -v k="$f3" 'BEGIN { printf "%.0f", k / 1024 }')"
target "text command start-up" "$start_ms" ms 10 le
target "text command memory" "$start_mb" MB 12 le

echo
echo "== (b) one run: Table 2 PS2, nu = 1.3 (target: a 200-period run under 2 ms)"
"$C" bench $PS2 --transient 100 --periods 100 --min-time 1 >"$tmp/a" ||
    { echo "bench: capsule bench failed" >&2; exit 1; }
"$C" bench $PS2 --min-time 1 >"$tmp/d"
"$C" bench $PS2 --tol 1e-11 --transient 100 --periods 100 --min-time 0.5 >"$tmp/a11"
"$C" bench $PS2 --method dopri5 --tol 1e-11 --transient 100 --min-time 0.5 >"$tmp/a5"
"$C" bench $PS2 --tol 1e-13 --transient 1000 --repeat 1 >"$tmp/aref"
"$C" bench --preset table2-ps1 --min-time 0.5 >"$tmp/p1"
"$C" bench --preset table2-ps1 --tol 1e-13 --transient 1000 --repeat 1 >"$tmp/p1ref"
run_ms=$(key time_ms_median "$tmp/a")
def_ms=$(key time_ms_median "$tmp/d")
ref_avg=$(key avg_progression "$tmp/aref")
printf "   200 fixed periods (--transient 100), tol 5e-12: %s ms per run (median of %s, best %s ms)\n" \
    "$run_ms" "$(key runs "$tmp/a")" "$(key time_ms_best "$tmp/a")"
printf "     %s steps (%s rejected), %s steps/s, %s rhs evaluations (%s per period), %s ns per evaluation all-in\n" \
    "$(key steps "$tmp/a")" "$(key rejected "$tmp/a")" "$(key steps_per_s "$tmp/a")" \
    "$(key rhs_evals "$tmp/a")" "$(key evals_per_period "$tmp/a")" "$(key ns_per_eval "$tmp/a")"
printf "   default settings: %s ms per run (best %s ms): %s transient periods (%s, residual %s) + 100 recorded\n" \
    "$def_ms" "$(key time_ms_best "$tmp/d")" "$(key transient "$tmp/d")" \
    "$(key transient_mode "$tmp/d")" "$(key residual "$tmp/d")"
printf "   200 fixed periods at the former default tol 1e-11: %s ms (best %s), %s rhs evaluations per period\n" \
    "$(key time_ms_median "$tmp/a11")" "$(key time_ms_best "$tmp/a11")" "$(key evals_per_period "$tmp/a11")"
printf "   for comparison dopri5 tol 1e-11: %s ms (best %s), %s rhs evaluations per period, avg rel %s\n" \
    "$(key time_ms_median "$tmp/a5")" "$(key time_ms_best "$tmp/a5")" "$(key evals_per_period "$tmp/a5")" \
    "$(relerr "$(key avg_progression "$tmp/a5")" "$ref_avg")"
acc2=$(relerr "$(key avg_progression "$tmp/d")" "$ref_avg")
acc1=$(relerr "$(key avg_progression "$tmp/p1")" "$(key avg_progression "$tmp/p1ref")")
echo "   the accuracy rule: avg_progression at the default settings against tol 1e-13 (1000-period transient):"
printf "     Table 2 PS2 nu = 1.3: %s vs %s, relative %s\n" "$(key avg_progression "$tmp/d")" "$ref_avg" "$acc2"
printf "     Table 2 PS1 rho = 0.9: %s vs %s, relative %s\n" "$(key avg_progression "$tmp/p1")" \
    "$(key avg_progression "$tmp/p1ref")" "$acc1"
printf "     (the former default, tol 1e-11 and 100 fixed periods: relative %s on PS2)\n" \
    "$(relerr "$(key avg_progression "$tmp/a11")" "$ref_avg")"
target "200-period run (PS2 nu = 1.3)" "$run_ms" ms 2 le
target "run at the default settings" "$def_ms" ms 2 le
target "accuracy, PS2 (relative)" "$acc2" "" 1e-9 le
target "accuracy, PS1 (relative)" "$acc1" "" 1e-9 le

echo
echo "== (c) sweep: nu from 0.01 to 5.1, 1000 values, default settings (target: under 1.2 s on 2 cores)"
SW="--preset table2-ps2 --param nu --from 0.01 --to 5.1 --steps 1000 --ic fresh"
for th in 1 2; do
    t0=$(now)
    timed "$C" sweep $SW --threads $th --csv "$tmp/sweep$th.csv" 2>/dev/null || echo "   sweep with $th threads failed"
    t1=$(now)
    s=$(elapsed "$t0" "$t1")
    eval "sweep$th=$s"
    printf "   %d thread(s): %s s wall, %s runs/s; %s CPU s\n" $th "$s" \
        "$(awk -v s="$s" 'BEGIN { printf "%.0f", 1000 / s }')" "$(cpu_s)"
    [ $th = 2 ] && sweep2_idle=$(idle_s)
done
if cmp -s "$tmp/sweep1.csv" "$tmp/sweep2.csv"; then same=identical; else same=DIFFERENT; fi
thr_up=$(ratio "$sweep1" "$sweep2")
printf "   speed-up 2 vs 1 thread: %s; the two CSVs are %s\n" "$thr_up" "$same"
# the transient and residual columns found by name in the header (other columns come and go)
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "transient") ct = i; if ($i == "residual") cr = i }; next }
    { n++; t += $ct; if ($ct > m) m = $ct; if ($cr == "nan" || $cr + 0 > 1e-9) u++ }
    END { printf "   transient periods: mean %.0f, largest %d; %d of %d values did not converge to 1e-9\n", t / n, m, u, n }' \
    "$tmp/sweep2.csv"
t0=$(now)
"$C" sweep $SW --threads 2 --tol 1e-11 --transient 100 --csv "$tmp/sweep_old.csv" 2>/dev/null
t1=$(now)
printf "   for comparison, the former settings (tol 1e-11, 100 + 100 periods) on 2 threads: %s s\n" \
    "$(elapsed "$t0" "$t1")"
mpi_up=""
if [ -x "$M" ] && command -v mpirun >/dev/null 2>&1; then
    t0=$(now)
    CAPSULE_MPI_TIMING=1 mpirun $root --oversubscribe -np 2 "$M" sweep $SW --csv "$tmp/sweep_mpi.csv" \
        2>"$tmp/mpi.err" || echo "   mpirun failed: $(head -3 "$tmp/mpi.err")"
    t1=$(now)
    sm=$(elapsed "$t0" "$t1")
    si=$(awk '/^capsule-mpi:/ { print $4 }' "$tmp/mpi.err")
    if cmp -s "$tmp/sweep1.csv" "$tmp/sweep_mpi.csv"; then same=identical; else same=DIFFERENT; fi
    mpi_up=$(ratio "$sweep1" "$si")
    mpi_gap=$(awk -v a="$mpi_up" -v b="$thr_up" 'BEGIN { printf "%.1f", 100 * (b - a) / b }')
    printf "   MPI, mpirun -np 2 capsule-mpi: %s s from MPI_Init to the end (%s s with mpirun's start-up),\n" \
        "$si" "$sm"
    printf "     speed-up %s vs 1 thread (threads: %s; %s%% short of it); CSV %s to the threaded one\n" \
        "$mpi_up" "$thr_up" "$mpi_gap" "$same"
else
    echo "   MPI: $M or mpirun missing (make mpi; apt-get install openmpi-bin)"
    mpi_gap=""
fi
target "1000-value sweep, 2 threads" "$sweep2" s 1.2 le
target "MPI speed-up short of the threads' one" "$mpi_gap" % 10 le

echo
echo "== (c') accuracy of the sweep defaults: 100 values, against tol 1e-13 and a 1000-period transient"
SW1="--preset table2-ps2 --param nu --from 0.01 --to 5.1 --steps 100"
"$C" sweep $SW1 --csv "$tmp/s_def.csv" 2>/dev/null
"$C" sweep $SW1 --tol 1e-13 --transient 1000 --csv "$tmp/s_ref.csv" 2>/dev/null
paste -d, "$tmp/s_def.csv" "$tmp/s_ref.csv" | awk -F, -v nf="$(head -1 "$tmp/s_def.csv" | awk -F, '{ print NF }')" '
    NR > 1 { a = $4; b = $(nf + 4); d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b
             if (d > da) da = d; if (s > 0 && d / s > dr) { dr = d / s; at = $1 } }
    END { printf "   largest difference of avg_progression: %.2g relative (nu = %.4g), %.2g absolute (l per period)\n", dr, at, da }'
drel=$(paste -d, "$tmp/s_def.csv" "$tmp/s_ref.csv" | awk -F, -v nf="$(head -1 "$tmp/s_def.csv" | awk -F, '{ print NF }')" '
    NR > 1 { a = $4; b = $(nf + 4); d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; if (s > 0 && d / s > dr) dr = d / s }
    END { printf "%.2g", dr }')
target "sweep defaults, 6 significant digits" "$drel" "" 5e-7 le

echo
echo "== (d) map: Table 2 PS1, rho 0.5..1.2 x nu 0.01..5.1, $MAPN x $MAPN, default settings (target: under 45 s)"
t0=$(now)
timed "$C" map --preset table2-ps1 --x rho:0.5:1.2:$MAPN --y nu:0.01:5.1:$MAPN --threads "$cores" \
    --csv "$tmp/map.csv" --png "$tmp/map.png" 2>"$tmp/map.err" || echo "   map failed: $(cat "$tmp/map.err")"
t1=$(now)
map_s=$(elapsed "$t0" "$t1")
pts=$((MAPN * MAPN))
map_idle=$(idle_s)
printf "   %s s wall on %s threads, %s points/s; %s CPU s (%s s on %s idle cores); %s\n" "$map_s" \
    "$cores" "$(awk -v s="$map_s" -v n=$pts 'BEGIN { printf "%.0f", n / s }')" "$(cpu_s)" "$map_idle" \
    "$cores" "$(head -c 200 "$tmp/map.err")"
awk -F, 'NR == 2 { for (i = 1; i <= NF; i++) { if ($i == "transient") ct = i; if ($i == "residual") cr = i }; next }
    NR > 2 { n++; t += $ct; if ($cr == "nan" || $cr + 0 > 1e-9) u++ }
    END { printf "   transient periods: mean %.0f; %d of %d points did not converge to 1e-9\n", t / n, u, n }' "$tmp/map.csv"
mkdir -p "$B/bench"
cp "$tmp/map.csv" "$tmp/map.png" "$B/bench/" 2>/dev/null && echo "   written: $B/bench/map.csv, $B/bench/map.png"
[ "$MAPN" = 200 ] && target "200 x 200 map, 2 threads" "$map_s" s 45 le

echo
echo "== (e) the same trajectory elsewhere (Table 2 PS2, nu = 1.3, 100 + 100 periods, tol 1e-11)"
"$C" bench $PS2 --tol 1e-11 --transient 100 --periods 100 --min-time 1 >"$tmp/e"
ours_ms=$(key time_ms_median "$tmp/e")
ours_avg=$(key avg_progression "$tmp/e")
printf "   ours: %s ms per run (median), avg_progression %s\n" "$ours_ms" "$ours_avg"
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
xr=""
sr=""
xd=""
sd=""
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
        echo "   XPPAUT $(dpkg-query -W -f '${Version}' xppaut 2>/dev/null) (tests/bench/capsule.ode): Dormand-Prince 8(3) ('83dp'), tol 1e-11,"
        echo "     friction through sign(X') in the right-hand side (no stick-slip events; this"
        echo "     trajectory never sticks, so sign(X') is the same model here); its output file"
        echo "     keeps 8 digits, so its average is good to about 1e-9 absolute"
        printf "     avg_progression %s (ours %s, relative difference %s)\n" "$xavg" "$ours_avg" \
            "$(relerr "$xavg" "$ours_avg")"
        xi=$(awk -v a="$xs" -v b="$x0" 'BEGIN { d = a - b; if (d < 0) d = 0; printf "%.3f", d }')
        xr=$(ratio "$(awk -v s="$xi" 'BEGIN { print s * 1000 }')" "$ours_ms")
        printf "     %s s wall for the xppaut process, %s s of it start-up (a one-step run):\n" "$xs" "$x0"
        xd=$(ratio "$(awk -v s="$xi" 'BEGIN { print s * 1000 }')" "$def_ms")
        printf "     about %s s integrating: %s x our run (whole process: %s x); %s x our run at the\n" \
            "$xi" "$xr" "$(ratio "$(awk -v s="$xs" 'BEGIN { print s * 1000 }')" "$ours_ms")" "$xd"
        echo "     default settings (converged transient, tol 5e-12; see (b) for its accuracy)"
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
        sr=$(ratio "$(awk -v s="$ss" 'BEGIN { print s * 1000 }')" "$ours_ms")
        echo "   SciPy $("$PY" -c 'import scipy; print(scipy.__version__)') solve_ivp (tests/bench/scipy_bench.py): DOP853, rtol = atol = 1e-11,"
        echo "     terminal events for X' = 0 and the stick band, phases switched as in docs/MODEL.md 2.2"
        printf "     avg_progression %s (relative difference to ours %s)\n" "$savg" \
            "$(relerr "$savg" "$ours_avg")"
        sd=$(ratio "$(awk -v s="$ss" 'BEGIN { print s * 1000 }')" "$def_ms")
        printf "     %s s integration, %s rhs evaluations, %s events: %s x our run, %s x at our defaults\n" \
            "$ss" "$(key rhs_evals "$tmp/sp")" "$(key events "$tmp/sp")" "$sr" "$sd"
    else
        echo "   SciPy run failed: $(tail -2 "$tmp/sp")"
    fi
else
    echo "   SciPy: not available, comparison skipped"
fi
target "SciPy DOP853 / ours, same trajectory" "$sr" x 200 ge
target "SciPy DOP853 / ours at our defaults" "$sd" x 200 ge
target "XPPAUT / ours, same trajectory" "$xr" x 50 ge
target "XPPAUT / ours at our defaults" "$xd" x 50 ge

echo
echo "== (f) explorer frame rate"
if "$C" tui --help 2>&1 | grep -q -- '--bench'; then
    "$C" tui --bench 3 --preset table2-ps2 2>&1 | tail -1 | sed 's/^/   /'
else
    echo "   capsule tui --bench is not available in this build"
fi

echo
echo "== (g) variational flow: the 200-period run of (b) with its 3x3 Phi carried along (target: at most about 3x)"
"$C" bench $PS2 --transient 100 --periods 100 --variational --min-time 1 >"$tmp/v" ||
    echo "   capsule bench --variational failed"
"$C" bench $PS2 --transient 100 --periods 100 --set nu_m=0.9 --min-time 0.5 >"$tmp/p9"
"$C" bench $PS2 --transient 100 --periods 100 --set nu_m=0.9 --variational --min-time 0.5 >"$tmp/v9"
printf "   plain %s ms (best %s), variational %s ms (best %s): %s x (best %s x)\n" \
    "$run_ms" "$(key time_ms_best "$tmp/a")" "$(key time_ms_median "$tmp/v")" \
    "$(key time_ms_best "$tmp/v")" "$(ratio "$(key time_ms_median "$tmp/v")" "$run_ms")" \
    "$(ratio "$(key time_ms_best "$tmp/v")" "$(key time_ms_best "$tmp/a")")"
if [ "$(key avg_progression "$tmp/v")" = "$(key avg_progression "$tmp/a")" ] &&
    [ "$(key steps "$tmp/v")" = "$(key steps "$tmp/a")" ]; then
    echo "   same steps and the same avg_progression to the last digit: the state is a plain run's"
else
    echo "   DIFFERENT from the plain run: avg $(key avg_progression "$tmp/v") vs $(key avg_progression "$tmp/a")"
fi
printf "   nu- = 0.9 (tangents cut at theta' = 0): plain %s ms, variational %s ms: %s x (best %s x)\n" \
    "$(key time_ms_median "$tmp/p9")" "$(key time_ms_median "$tmp/v9")" \
    "$(ratio "$(key time_ms_median "$tmp/v9")" "$(key time_ms_median "$tmp/p9")")" \
    "$(ratio "$(key time_ms_best "$tmp/v9")" "$(key time_ms_best "$tmp/p9")")"

echo
echo "== (h) issue 24: sweeps, maps, basins and the report landing on the attractor by Newton's method"
echo "   load average $(loadavg) (other work inflates the times)"
t0=$(now)
timed "$C" basins $PS2 --x theta0:-3.14159265:3.14159265:100 --y dtheta0:-3:3:100 --threads "$cores" \
    --csv "$tmp/basins.csv" >/dev/null 2>"$tmp/basins.err" || echo "   basins failed: $(cat "$tmp/basins.err")"
t1=$(now)
basins_s=$(elapsed "$t0" "$t1")
basins_idle=$(idle_s)
printf "   100 x 100 basins, Table 2 PS2 nu = 1.3, theta0 x dtheta0: %s s wall on %s threads, %s CPU s\n" \
    "$basins_s" "$cores" "$(cpu_s)"
t0=$(now)
timed "$C" report -o "$tmp/report" >"$tmp/report.log" 2>&1 || echo "   report failed: $(tail -3 "$tmp/report.log")"
t1=$(now)
report_s=$(elapsed "$t0" "$t1")
report_idle=$(idle_s)
printf "   capsule report: %s s wall, %s CPU s\n" "$report_s" "$(cpu_s)"
for f in sweep2 map; do
    csv="$tmp/$f.csv"
    [ -f "$csv" ] || continue
    awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == "transient") ct = i; h = 1; next }
        { n++; t += $ct } END { if (n) printf "   %s: %.1f transient periods a point on average (Newton evaluations not counted)\n", FILENAME, t / n }' \
        "$csv" | sed "s|$tmp/||"
done
acc=""
if [ -x "$B/tests/test_landing" ]; then
    echo "   the accuracy rule (300 random points of each engine against a brute-force run of 1000"
    echo "   periods at tol 1e-14: same attractor and period, average within 1e-9 relative, 1e-12 absolute):"
    CAPSULE_ACCURACY_POINTS=300 "$B/tests/test_landing" >"$tmp/acc" 2>&1
    grep '^accuracy rule' "$tmp/acc" | sed 's/^accuracy rule, /     /'
    acc=$(awk '/^accuracy rule, .*: [0-9]+ points, [0-9]+ agree/ { for (i = 1; i <= NF; i++) { if ($(i + 1) == "points,") p += $i; if ($(i + 1) == "agree") a += $i } }
        END { if (p) print p - a }' "$tmp/acc")
    fell=$(awk '/^accuracy rule, .*: [0-9]+ points, [0-9]+ agree/ { for (i = 1; i <= NF; i++) { if ($(i + 1) == "points,") p += $i; if ($(i + 1) == "fell") f += $i } }
        END { if (p) printf "%d of %d", f, p }' "$tmp/acc")
else
    echo "   $B/tests/test_landing not built (make test): the accuracy rule not checked"
fi
target "issue 24: 1000-value sweep, 2 threads" "$sweep2" s 0.25 le
[ "$MAPN" = 200 ] && target "issue 24: 200 x 200 map (PS1)" "$map_s" s 10 le
target "issue 24: 100 x 100 basins (PS2 nu = 1.3)" "$basins_s" s 4 le
target "issue 24: capsule report" "$report_s" s 10 le
echo "   (CPU time over the $cores cores, the wall time of an idle machine that keeps every core busy:" >>"$summary"
echo "    sweep ${sweep2_idle:-?} s, map ${map_idle:-?} s, basins ${basins_idle:-?} s, report ${report_idle:-?} s)" >>"$summary"
target "issue 24: accuracy rule, points disagreeing" "$acc" "" 0 le
[ -n "${fell:-}" ] && printf "   %-44s %12s (counted, no target)\n" "issue 24: accuracy rule, points fell back" \
    "$fell" >>"$summary"

echo
echo "== summary (issues 14 and 24); load average now $(loadavg)"
cat "$summary"
