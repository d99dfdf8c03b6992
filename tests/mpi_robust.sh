#!/bin/sh
# build/capsule-mpi when the ranks disagree or fail (issue 22.1, 22.2): ranks that read different
# presets (4 against 5 steps; the same steps and another nu) are refused with a message naming
# the rank; a rank that fails before the engine (a bad option, a missing preset, another
# command) ends the job with one message and a non-zero exit instead of a hang; --json into
# /dev/full is an error; SIGINT and SIGTERM to mpirun, or SIGTERM to one rank, during a sweep,
# a map or basins end with a message and what was done. Every run has a timeout: a hang fails.
set -u
C=${CAPSULE:-build/capsule}
M=$(cd "$(dirname "$C")" && pwd)/capsule-mpi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
[ -x "$M" ] || { echo "FAIL: $M not built (make mpi)"; exit 1; }
root=""
[ "$(id -u)" = 0 ] && root=--allow-run-as-root
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
presets=$(cd "$(dirname "$0")/../presets" && pwd)

# A wrapper that gives each rank its own preset directory and extra arguments:
# rank R reads $tmp/dirR and appends the words of $tmp/argsR (when present).
cat >"$tmp/rank.sh" <<EOF
#!/bin/sh
r=\${OMPI_COMM_WORLD_RANK:-0}
echo \$\$ >"$tmp/pid\$r"
[ -d "$tmp/dir\$r" ] && export CAPSULE_PRESET_DIR="$tmp/dir\$r"
if [ -f "$tmp/cmd\$r" ]; then set -- \$(cat "$tmp/cmd\$r"); fi
exec "$M" "\$@" \$(cat "$tmp/args\$r" 2>/dev/null)
EOF
chmod +x "$tmp/rank.sh"
reset() { rm -rf "$tmp"/dir* "$tmp"/args* "$tmp"/cmd* "$tmp"/pid*; }
mpi() { timeout -k 5 ${MPI_TIMEOUT:-60} mpirun $root --oversubscribe -np 2 "$tmp/rank.sh" "$@"; }
# a preset t.ini for rank R: table2-ps2 with [sweep] steps = $2 and [model] nu = $3
preset() {
    mkdir -p "$tmp/dir$1"
    sed -e "s/^steps = .*/steps = $2/" -e "s/^nu = .*/nu = $3 ;/" -e "s/^to = .*/to = 3/" \
        -e "s/^name = .*/name = t/" "$presets/table2-ps2.ini" >"$tmp/dir$1/t.ini"
}
# expect NAME RC-WANTED PATTERN: the last run's exit ($rc) and a line of $tmp/e matching
expect() {
    [ -n "${VERBOSE:-}" ] && echo "== $1: exit $rc" && grep "^capsule" "$tmp/e"
    if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then
        no "$1: hung (killed by the timeout)"
    elif [ "$2" = nonzero ] && [ "$rc" = 0 ]; then
        no "$1: exit 0"
    elif [ "$2" != nonzero ] && [ "$rc" != "$2" ]; then
        no "$1: exit $rc, expected $2: $(head -3 "$tmp/e")"
    elif [ -n "$3" ] && ! grep -q -e "$3" "$tmp/e"; then
        no "$1: no message '$3': $(head -3 "$tmp/e")"
    fi
}

# 22.1: the configurations differ (a preset's [sweep] or [model] read from per-rank homes)
reset
preset 0 4 0.8
preset 1 5 0.8
mpi sweep --preset t --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "4 against 5 steps" nonzero "rank 1.*differ"
reset
preset 0 4 0.8
preset 1 4 0.9
mpi sweep --preset t --csv "$tmp/nu.csv" 2>"$tmp/e"
rc=$?
expect "nu 0.8 against 0.9" nonzero "rank 1.*differ"
[ ! -e "$tmp/nu.csv" ] || no "nu 0.8 against 0.9: a CSV was written"
reset
preset 0 4 0.8
preset 1 4 0.8
mpi sweep --preset t --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "the same preset" 0 ""
grep -q '"steps": 4' "$tmp/o" || no "the same preset: no sweep of 4 steps"

# 22.2: a rank fails before the engine, or runs something else
reset
echo "--bogus" >"$tmp/args1"
mpi sweep --preset table2-ps2 --param nu --from 0.1 --to 3 --steps 4 --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "rank 1 bad option" 2 "rank 1.*bogus"
[ "$(grep -c "^capsule" "$tmp/e")" = 1 ] || no "rank 1 bad option: more than one message: $(cat "$tmp/e")"
reset
preset 0 4 0.8
mkdir -p "$tmp/dir1"
mpi sweep --preset t --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "rank 1 without the preset" 2 "rank 1.*no preset named 't'"
reset
echo "map --x rho:0.5:1.2:2 --y nu:0.1:3:2 --csv $tmp/m1.csv" >"$tmp/cmd1"
mpi sweep --preset table2-ps2 --param nu --from 0.1 --to 3 --steps 4 --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "rank 1 runs map" nonzero "rank 1.*map"
reset
echo "run --periods 3" >"$tmp/cmd1"
mpi sweep --preset table2-ps2 --param nu --from 0.1 --to 3 --steps 4 --json >"$tmp/o" 2>"$tmp/e"
rc=$?
expect "rank 1 runs run" 2 "rank 1"
reset
mpi map --x rho:0.5:1.2:3 --y nu:0.1:3:4 --csv "$tmp/no/such/dir/x.csv" >/dev/null 2>"$tmp/e"
rc=$?
expect "rank 0 cannot write" 2 "cannot write there"
mpi sweep --param nu --from 0.1 --to 3 --steps 3 --json >/dev/full 2>"$tmp/e"
rc=$?
expect "--json to /dev/full" 1 "cannot write to standard output"

# Signals during the engine: a message, what was done, exit 128 + the signal
long="--preset table2-ps2 --transient 20000 --periods 50"
# signal SIG WHO NAME COMMAND...: run in the background, signal mpirun (WHO = mpirun) or
# rank 1 (WHO = rank1) after 2 s
signal() {
    sig=$1 who=$2 name=$3
    shift 3
    reset
    env --default-signal=INT timeout -k 5 ${MPI_TIMEOUT:-60} mpirun $root --oversubscribe -np 2 "$tmp/rank.sh" \
        "$@" >"$tmp/o" 2>"$tmp/e" &
    pid=$!
    sleep 3
    # mpirun itself (timeout's child): timeout would also signal its process group, and a
    # second signal makes mpirun kill the ranks at once
    if [ "$who" = mpirun ]; then kill -"$sig" "$(pgrep -P $pid)"; else kill -"$sig" "$(cat "$tmp/pid1")"; fi
    wait $pid
    rc=$?
    expect "$name" nonzero "interrupted"
}
signal INT mpirun "SIGINT to mpirun, sweep" sweep $long --param nu --from 0.1 --to 3 --steps 400 \
    --csv "$tmp/s.csv"
[ -s "$tmp/s.csv" ] && [ "$(wc -l <"$tmp/s.csv")" -lt 401 ] ||
    no "SIGINT sweep: the values done were not written"
signal TERM mpirun "SIGTERM to mpirun, map" map --preset table2-ps2 --transient 600 --periods 50 \
    --x rho:0.5:1.2:45 --y nu:0.1:3:45 --csv "$tmp/m.csv"
grep -q ',ok,' "$tmp/m.csv" && grep -q ',cancelled,' "$tmp/m.csv" ||
    no "SIGTERM map: not the finished and the cancelled cells: $(head -3 "$tmp/m.csv")"
[ "$(grep -c . "$tmp/m.csv")" = 2026 ] || no "SIGTERM map: not a row per cell"
signal TERM rank1 "SIGTERM to rank 1, basins" basins $long --x theta0:-3:3:20 --y dtheta0:-3:3:20 \
    --csv "$tmp/b.csv"
[ "$rc" = 143 ] || no "SIGTERM to rank 1: exit $rc, not 143"
grep -q 'cancelled' "$tmp/b.csv" || no "SIGTERM basins: no cancelled cells"
[ $fail -eq 0 ] && echo "mpi_robust.sh: ok"
exit $fail
