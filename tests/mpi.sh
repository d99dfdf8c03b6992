#!/bin/sh
# build/capsule-mpi under mpirun -np 2 writes what the threaded capsule writes, byte for byte:
# a map (CSV and PNG), basins and a census, sweeps fresh and following in both directions (JSON
# and CSV); so do 1 and 3 ranks and 1 thread (a map, basins, a following sweep both ways); a
# rank 0 that cannot write its output stops every rank (exit 2, no hang); the plain binary does
# not link MPI. The ranks that disagree or fail: tests/mpi_robust.sh.
set -u
C=${CAPSULE:-build/capsule}
M=$(dirname "$C")/capsule-mpi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
[ -x "$M" ] || { echo "FAIL: $M not built (make mpi)"; exit 1; }
command -v mpirun >/dev/null 2>&1 || { echo "FAIL: mpirun missing (apt-get install openmpi-bin)"; exit 1; }
if ldd "$C" | grep -q -i 'libmpi'; then no "$C links MPI"; fi
ldd "$M" | grep -q 'libmpi' || no "$M does not link MPI"
root=""
[ "$(id -u)" = 0 ] && root=--allow-run-as-root
# quiet OpenMPI in containers: no single-copy (ptrace) transfers between the ranks
export OMPI_MCA_btl_vader_single_copy_mechanism=none
# Under make asan: OpenMPI's components leak at MPI_Finalize from libraries it has already
# unloaded, which LeakSanitizer can neither name nor suppress; the sanitizers still check
# every access (and the engines' items are the threaded tests' own, core/runner.c)
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
mpi() { timeout 300 mpirun $root --oversubscribe -np 2 "$M" "$@"; }
map="--preset table2-ps2 --x rho:0.5:1.2:5 --y nu:0.01:5.1:6"
"$C" map $map --threads 2 --csv "$tmp/t.csv" --png "$tmp/t.png" 2>/dev/null || no "threaded map failed"
mpi map $map --csv "$tmp/m.csv" --png "$tmp/m.png" 2>"$tmp/m.err" || no "mpi map failed: $(cat "$tmp/m.err")"
cmp -s "$tmp/t.csv" "$tmp/m.csv" || no "map CSV differs: $(diff "$tmp/t.csv" "$tmp/m.csv" | head -4)"
cmp -s "$tmp/t.png" "$tmp/m.png" || no "map PNG differs"
# basins: a grid of starts (the catalogue by orbit) and a census, each run a unit
bs="--preset table2-ps2 --set nu=1.3 --transient 60 --periods 20 --x theta0:-3.14:3.14:5 --y dtheta0:-3:3:4"
"$C" basins $bs --threads 2 --csv "$tmp/tb.csv" --png "$tmp/tb.png" --json >"$tmp/tb.json" ||
    no "threaded basins failed"
mpi basins $bs --csv "$tmp/mb.csv" --png "$tmp/mb.png" --json >"$tmp/mb.json" 2>"$tmp/e" ||
    no "mpi basins failed: $(cat "$tmp/e")"
cmp -s "$tmp/tb.csv" "$tmp/mb.csv" && cmp -s "$tmp/tb.png" "$tmp/mb.png" &&
    cmp -s "$tmp/tb.json" "$tmp/mb.json" || no "basins CSV, PNG or JSON differ"
grep -q 'P1-' "$tmp/mb.csv" && grep -q 'P1+' "$tmp/mb.csv" || no "basins: not both mirror attractors"
cs="--preset table2-ps2 --x rho:0.6:1.2:2 --y nu:0.5:1.3:2 --starts 2 --transient 40 --periods 20"
"$C" basins $cs --threads 2 --csv "$tmp/tc.csv" >/dev/null || no "threaded census failed"
mpi basins $cs --csv "$tmp/mc.csv" >/dev/null 2>"$tmp/e" || no "mpi census failed: $(cat "$tmp/e")"
cmp -s "$tmp/tc.csv" "$tmp/mc.csv" || no "census CSV differs"
# the stability columns travel with the points
st="--set nu=1.3 --x rho:0.85:0.9:2 --y mu:0.01:0.1:2 --stability"
"$C" map $st --threads 2 --csv "$tmp/ts.csv" 2>/dev/null || no "threaded map --stability failed"
mpi map $st --csv "$tmp/ms.csv" 2>"$tmp/e" || no "mpi map --stability failed: $(cat "$tmp/e")"
cmp -s "$tmp/ts.csv" "$tmp/ms.csv" || no "map --stability CSV differs"
for ic in "fresh --direction up" "follow --direction both" "fresh --direction both" "follow --direction down"; do
    sw="--preset table2-ps2 --param nu --from 0.1 --to 3 --steps 7 --ic $ic"
    "$C" sweep $sw --json >"$tmp/t.json" || no "threaded sweep $ic failed"
    mpi sweep $sw --json >"$tmp/m.json" 2>"$tmp/e" || no "mpi sweep $ic failed: $(cat "$tmp/e")"
    cmp -s "$tmp/t.json" "$tmp/m.json" || no "sweep --ic $ic JSON differs"
    "$C" sweep $sw --csv "$tmp/t2.csv" || no "threaded sweep $ic csv failed"
    mpi sweep $sw --csv "$tmp/m2.csv" 2>"$tmp/e" || no "mpi sweep $ic csv failed: $(cat "$tmp/e")"
    cmp -s "$tmp/t2.csv" "$tmp/m2.csv" || no "sweep --ic $ic CSV differs"
    grep -q '"avg_progression": 0.0' "$tmp/m.json" || no "sweep --ic $ic: no progression in the output"
done
# 1 and 3 ranks, 1 thread: the same bytes as 2 threads
for np in 1 3; do
    mpin() { timeout 300 mpirun $root --oversubscribe -np $np "$M" "$@"; }
    mpin map $map --csv "$tmp/n.csv" --png "$tmp/n.png" 2>/dev/null &&
        cmp -s "$tmp/t.csv" "$tmp/n.csv" && cmp -s "$tmp/t.png" "$tmp/n.png" ||
        no "map on $np ranks differs"
    mpin basins $bs --csv "$tmp/nb.csv" --json >"$tmp/nb.json" 2>/dev/null &&
        cmp -s "$tmp/tb.csv" "$tmp/nb.csv" && cmp -s "$tmp/tb.json" "$tmp/nb.json" ||
        no "basins on $np ranks differ"
    mpin basins $cs --csv "$tmp/nc.csv" >/dev/null 2>&1 && cmp -s "$tmp/tc.csv" "$tmp/nc.csv" ||
        no "census on $np ranks differs"
done
"$C" map $map --threads 1 --csv "$tmp/t1.csv" 2>/dev/null && cmp -s "$tmp/t.csv" "$tmp/t1.csv" ||
    no "map on 1 thread differs from 2"
sw="--preset table2-ps2 --param nu --from 0.1 --to 3 --steps 7 --ic follow --direction both --json"
"$C" sweep $sw --threads 2 >"$tmp/f2.json" && "$C" sweep $sw --threads 1 >"$tmp/f1.json" &&
    cmp -s "$tmp/f1.json" "$tmp/f2.json" || no "follow sweep on 1 thread differs from 2"
for np in 1 3; do
    timeout 300 mpirun $root --oversubscribe -np $np "$M" sweep $sw >"$tmp/fn.json" 2>/dev/null &&
        cmp -s "$tmp/f2.json" "$tmp/fn.json" || no "follow sweep on $np ranks differs"
done
mpi map --x rho:0.5:1.2:3 --y nu:0.1:3:4 --csv "$tmp/no/such/dir/x.csv" >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || no "unwritable --csv: exit $rc, not 2: $(head -3 "$tmp/e")"
grep -q 'cannot write there' "$tmp/e" || no "unwritable --csv: no message"
mpi run >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || no "capsule-mpi run: not refused"
[ $fail -eq 0 ] && echo "mpi.sh: ok"
exit $fail
