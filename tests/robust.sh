#!/bin/sh
# Robustness of the command line (issue 15): each case of the issue as a hostile or careless
# user would try it, with the exit status and the error it must give. Output files: a device
# node, a FIFO and a symlink stay what they are; a full device is an error; a path that cannot
# be written is refused before the run; no temporary is left. Time and memory: what cannot
# finish is refused, a long run streams its CSV in bounded memory and stops on Ctrl-C with
# what it has; a FIFO as a preset does not hang. Numbers: a derived value that overflows is
# refused by name; any description survives save and load; a huge argument is echoed cut.
TEST=robust
LIMIT=20
. "$(dirname "$0")/lib/expect.sh"

# Output files:
mkdir dev
if mknod dev/null c 1 3 2>/dev/null; then # root: a device node of our own, not /dev/null
    ln -s dev/null devlink
    expect csv-device 0 "" run $short --csv dev/null
    expect csv-device-link 0 "" run $short --csv devlink
    expect preset-device 0 "" run $short --save-preset dev/null.ini --force
    [ -c dev/null ] && [ -L devlink ] && ok || bad "the device node was replaced: $(ls -l dev)"
    mknod dev/fig.png c 1 3
    expect figure-device 0 "" figure time $short -o dev/fig.png
    [ -c dev/fig.png ] && ok || bad "figure -o replaced the device node"
else
    echo "robust: not root, the device-node cases are skipped"
fi
mkfifo fifo
expect csv-fifo-no-reader 1 "the FIFO has no reader" run $short --csv fifo
[ -p fifo ] && ok || bad "the FIFO was replaced"
(cat fifo >fifo.out &)
sleep 0.2
expect csv-fifo 0 "" run $short --csv fifo
sleep 0.2
[ -p fifo ] && [ "$(head -c 3 fifo.out)" = "tau" ] && ok || bad "the FIFO reader got no CSV"
echo old >target.csv
ln -s target.csv link.csv
expect csv-symlink 0 "" run $short --csv link.csv
[ -L link.csv ] && head -1 target.csv | grep -q '^tau,' && ok || bad "the symlink's target not written"
# a full disk: our own /dev/full node for --csv (an old binary would rename over the real
# one as root), the real /dev/full only as standard output, which the shell opens
if [ -c dev/null ] && mknod dev/full c 1 7 2>/dev/null; then
    expect csv-full 1 "No space left on device" run $short --csv dev/full
    [ -c dev/full ] && ok || bad "the full device node was replaced"
fi
if [ -w /dev/full ]; then
    timeout 20 "$CAPSULE" run $short >/dev/full 2>full.err
    [ $? = 1 ] && grep -q "cannot write to standard output" full.err && ok ||
        bad "run >/dev/full: not exit 1 with the error"
    timeout 20 "$CAPSULE" run $short --json >/dev/full 2>full.err
    [ $? = 1 ] && ok || bad "run --json >/dev/full: not exit 1"
    timeout 20 "$CAPSULE" presets >/dev/full 2>full.err
    [ $? = 1 ] && grep -q "No space" full.err && ok || bad "presets >/dev/full: not exit 1"
    timeout 20 "$CAPSULE" --help >/dev/full 2>full.err
    [ $? = 1 ] && ok || bad "--help >/dev/full: not exit 1"
    timeout 20 "$CAPSULE" run --help >/dev/full 2>full.err
    [ $? = 1 ] && ok || bad "run --help >/dev/full: not exit 1"
fi
expect csv-dir 2 "it is a directory" run $short --csv "$tmp"
expect csv-empty 2 "the file name is empty" run $short --csv ""
expect csv-missing-dir 2 "No such file or directory" run $short --csv nodir/x.csv
expect sweep-csv-dir 2 "it is a directory" sweep --param rho --from 0.5 --to 1 --steps 2 --csv .
expect replay-csv-dir 2 "it is a directory" replay table1-ps1 --csv .
expect map-csv-missing 2 "No such file" map --x rho:0.5:1:2 --y nu:1:2:2 --csv no/m.csv
expect save-preset-dir 2 "it is a directory" run $short --save-preset "$tmp/" --force
expect figure-missing-dir 2 "" figure time -o nodir/f.png
ls -a | grep -q capsule-tmp && bad "a temporary was left: $(ls -a)" || ok
# a temporary of a killed process is removed by the next write in that directory
touch .x.csv.capsule-tmp.4194305
expect stale 0 "" run $short --csv x.csv
[ -e .x.csv.capsule-tmp.4194305 ] && bad "a stale temporary was not removed" || ok
# report: killed midway, report.md says it is incomplete
timeout -s KILL 2 "$CAPSULE" report -o rep >/dev/null 2>&1
grep -q "Incomplete" rep/report.md && ok || bad "a killed report left no incomplete index"
# and its commands do not run on: a command started with CAPSULE_PARENT (as report starts them)
# is sent SIGTERM when that parent dies, even by SIGKILL (app/cli/cli_out.c,
# cli_die_with_parent). Here a 9 s map whose parent is killed 0.5 s in must end within 2 s.
if [ -d /proc/self ]; then
    sh -c 'CAPSULE_PARENT=$$ "$0" map --preset table2-ps1 --x rho:0.5:1.2:200 \
        --y nu:0.01:5.1:200 --csv /dev/null >/dev/null 2>&1 & echo $! >kid.pid; wait' "$CAPSULE" &
    parent=$!
    sleep 0.5
    kill -KILL "$parent"
    wait "$parent" 2>/dev/null
    kid=$(cat kid.pid)
    i=0
    while [ -n "$(tr -d '\0' 2>/dev/null <"/proc/$kid/cmdline")" ] && [ $i -lt 20 ]; do
        sleep 0.1
        i=$((i + 1))
    done
    if [ -n "$(tr -d '\0' 2>/dev/null <"/proc/$kid/cmdline")" ]; then
        bad "a command whose report was killed ran on"
        kill "$kid" 2>/dev/null
    else
        ok
    fi
fi

# Time and memory:
expect dt-no-advance 2 "is too small for tau up to" run --method rk4 --dt 1e-300
expect dt-tiny 2 "far above the limit" run --method rk4 --dt 1e-9
expect omega-tiny 2 "far above the limit" run --set omega=1e-6
expect nu-huge 2 "far above the limit" run --set nu=1e6
expect omega-1e-300 2 "too coarse for the motion" run --set omega=1e-300 --no-work-limit
expect sweep-huge 2 "far above the limit" sweep --param rho --from 0.5 --to 1 --steps 10000000
grep -v '^\[run\]\|^transient\|^periods' "$CAPSULE_PRESET_DIR/table1-ps1.ini" >long.ini
printf '\n[run]\ntau_end = 1e12\n' >>long.ini
expect replay-long 2 "far above the limit" replay ./long.ini
mkfifo preset.ini
expect preset-fifo 2 "not a regular file" run --preset ./preset.ini
mkdir -p xdg/capsule/presets && mkfifo xdg/capsule/presets/fifo.ini
expect presets-fifo 0 "" presets
tr -s " \n" " " <presets-fifo.out | grep -q "fifo.*not a regular file" && ok || bad "presets: the FIFO not reported"
expect preset-dev 2 "not a regular file" run --preset /dev/zero
# 100000 samples per period streamed: the memory stays bounded; Ctrl-C keeps what was done
"$CAPSULE" run --samples 100000 --periods 40 --csv big.csv >big.out 2>big.err &
pid=$!
sleep 3
rss=$(ps -o rss= -p $pid 2>/dev/null | tr -d ' ')
kill -TERM $pid # as Ctrl-C (SIGINT), which a shell's background job ignores
wait $pid
st=$?
[ "$st" = 143 ] && ok || bad "SIGTERM: exit $st, expected 143"
[ -n "$rss" ] && [ "$rss" -lt 200000 ] && ok || bad "streaming run holds $rss kB"
grep -q "interrupted" big.err && grep -q "^average" big.out && ok || bad "Ctrl-C: no summary"
[ "$(head -c 4 big.csv)" = "tau," ] && [ "$(wc -l <big.csv)" -gt 100000 ] && ok ||
    bad "Ctrl-C: the CSV was not kept"
rm -f big.csv
# a CSV that would fill the disk is refused before the run, naming its size
expect csv-too-big 2 "above the limit of 4 GB" run --samples 100000 --periods 1000 --csv big.csv
[ ! -e big.csv ] && ok || bad "csv-too-big: a file was made"
expect csv-too-big-replay 2 "above the limit of 4 GB" replay table2-ps2 --samples 100000 \
    --periods 1000 --csv big.csv
expect csv-dev-null 0 "" run --samples 100000 --periods 2 --transient 1 --csv /dev/null
if [ "$(id -u)" = 0 ] && mkdir small && mount -t tmpfs -o size=1m tmpfs small 2>/dev/null; then
    expect csv-no-space 2 "GB free there" run --periods 100 --csv small/x.csv
    umount small
fi
expect figure-held 2 "more than the 16777216 a figure holds" figure time --samples 100000 \
    --periods 1000 -o held.png

# Numbers:
expect overflow-m 2 "parameter 'm': 1e10 is refused" run --set g=1e300 --set m=1e10 --set A=1
expect overflow-l 2 "parameter 'l': 1e200 is refused" run --set l=1e200 --set k=5
expect underflow-l 2 "parameter 'l': 1e-200 is refused" run --set l=1e-200
expect underflow-l2 2 "parameter 'l'" run --set l=1e-310
printf '[model]\ng = 1e300\nm = 1e10\n' >over.ini
expect preset-overflow 2 "m g l = inf" run --preset ./over.ini
# a description with a 300-character word (rho=0.8000...) and one starting with ';'
expect save-long-word 0 "" run $short --save-preset ./long-word.ini --force \
    --set "rho=0.8$(printf '%0290d' 0)"
expect load-long-word 0 "" run $short --preset ./long-word.ini --save-preset ./long-word2.ini
grep -v '^name' long-word.ini >lw1
grep -v '^name' long-word2.ini >lw2
cmp -s lw1 lw2 && ok || bad "a saved long word does not load back: $(diff lw1 lw2 | head -5)"
tr -d '\\\n ' <long-word.ini | grep -q "withrho=0.8$(printf '%0290d' 0)" && ok ||
    bad "the long word is not in the preset"
# written escaped, a description starting with ';' (or '#') survives saving and loading
printf '[preset]\ndescription = \\;starts with a semicolon \\# \\\\ ok\n[model]\nrho = 1\n' >semi.ini
expect load-semicolon 0 "" run $short --preset ./semi.ini --save-preset ./semi2.ini --force
expect reload-semicolon 0 "" run $short --preset ./semi2.ini --save-preset ./semi3.ini --force
grep -qF 'description = \;starts with a semicolon \# \\ ok' semi3.ini && ok ||
    bad "the ; description was lost: $(grep -n desc semi3.ini)"
big=$(printf '%0120000d' 0 | tr 0 x)
expect long-arg 2 "is not a number" run --set "rho=$big"
[ "$(wc -c <long-arg.err)" -lt 300 ] && ok || bad "a 120 KB argument echoed in $(wc -c <long-arg.err) bytes"
expect long-option 2 "unknown option" run "--$big"
[ "$(wc -c <long-option.err)" -lt 300 ] && ok || bad "a 120 KB option echoed in full"
expect long-csv 2 "" run --csv "nodir/$big"
[ "$(wc -c <long-csv.err)" -lt 300 ] && ok || bad "a 120 KB path echoed in full"

echo "robust: $pass passed, $fail failed"
[ "$fail" = 0 ]
