#!/bin/sh
# The one prologue of the commands (app/cli/cli_start.c) and its grid-axis parser, from the
# command line: every command that runs the model refuses bad input before any work with exit
# 2 and one line on stderr that names the input, the same way for each:
#  - a grid axis NAME:FROM:TO:N: too few or too many parts, no NAME, an unknown or choice
#    parameter, FROM or TO not a number or not finite, N = 0 or not whole, FROM = TO with
#    N > 1, a range the parameter does not allow; the same axis of two grids, one missing;
#  - an output: required and missing, an image name with no or an unknown extension or the
#    wrong one, a directory that does not exist;
#  - friction=sign for every command that linearises, and far too much work;
#  - --help exits 0 and prints the usage, whatever else is on the line.
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$PWD/$CAPSULE" ;; esac
export CAPSULE_PRESET_DIR="$PWD/presets"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "prologue: $*"; fail=1; }
cd "$tmp" || exit 1

# refused 'TEXT IN THE ONE LINE' ARGS...: exit 2 within 10 s, one line, naming TEXT
refused() {
    text=$1
    shift
    timeout 10 "$CAPSULE" "$@" >out 2>err </dev/null
    rc=$?
    if [ "$rc" != 2 ]; then
        no "'$*': exit $rc, not 2: $(head -c 300 err)"
    elif [ "$(wc -l <err)" != 1 ]; then
        no "'$*': not one line: $(cat err)"
    elif ! grep -qF -- "$text" err; then
        no "'$*': the error does not say '$text': $(cat err)"
    elif [ -s out ]; then
        no "'$*': printed on stdout: $(head -c 200 out)"
    fi
}

y="--y nu:0.5:1:2"
for c in map basins; do
    refused "'rho:0.5:1' is not NAME:FROM:TO:N (too few parts)" $c --x rho:0.5:1 $y --csv m.csv
    refused "'rho:0.5:1:3:4' is not NAME:FROM:TO:N (too many parts)" $c --x rho:0.5:1:3:4 $y --csv m.csv
    refused "':0:1:3' is not NAME:FROM:TO:N (no NAME)" $c --x :0:1:3 $y --csv m.csv
    refused "--x rho FROM: '' is not a number" $c --x rho::1:3 $y --csv m.csv
    refused "--x: 'bogus' is not a numeric parameter" $c --x bogus:0:1:3 $y --csv m.csv
    refused "--x: 'friction' is not a numeric parameter" $c --x friction:0:1:2 $y --csv m.csv
    refused "--x rho FROM: 'nan' is not a finite number" $c --x rho:nan:1:3 $y --csv m.csv
    refused "--x rho TO: 'inf' is not a finite number" $c --x rho:0.5:inf:3 $y --csv m.csv
    refused "--x rho TO: '1x' is not a number" $c --x rho:0.5:1x:3 $y --csv m.csv
    refused "--x rho N: 0 is out of range" $c --x rho:0.5:1:0 $y --csv m.csv
    refused "--x rho N: '2.5' is not a whole number" $c --x rho:0.5:1:2.5 $y --csv m.csv
    refused "--x: rho FROM and TO are both 0.5: its 3 values would be the same" \
        $c --x rho:0.5:0.5:3 $y --csv m.csv
    refused "--y: nu range -1 to 1 is outside what nu allows" $c --x rho:0.5:1:2 --y nu:-1:1:2 --csv m.csv
    refused "$c: --y NAME:FROM:TO:N is required" $c --x rho:0.5:1:2 --csv m.csv
    refused "$c: --x NAME:FROM:TO:N is required" $c $y --csv m.csv
    refused "$c: --x and --y are both 'nu'" $c --x nu:0.1:1:2 $y --csv m.csv
    refused "$c: --csv FILE is required" $c --x rho:0.5:1:2 $y
    refused "--csv nodir/m.csv: cannot write there" $c --x rho:0.5:1:2 $y --csv nodir/m.csv
    refused "--png m.gif: unknown image format '.gif'" $c --x rho:0.5:1:2 $y --csv m.csv --png m.gif
    refused "--png m: no image extension" $c --x rho:0.5:1:2 $y --csv m.csv --png m
    refused "--png nodir/m.png: cannot write there" $c --x rho:0.5:1:2 $y --csv m.csv --png nodir/m.png
    refused "far above the limit" $c --x rho:0.5:1:1000 --y nu:0.5:1:1000 --periods 100000 --csv m.csv
done
# N = 1 with FROM = TO is one value, not an error
"$CAPSULE" map --x rho:0.9:0.9:1 --y nu:0.8:0.8:1 --transient 2 --periods 2 --csv m.csv 2>err ||
    no "a 1 x 1 map was refused: $(cat err)"
[ "$(grep -c '^0.9' m.csv)" = 1 ] || no "a 1 x 1 map has not one row: $(cat m.csv)"
refused "--png m.svg: the file name must end in .png" map --x rho:0.5:1:2 $y --csv m.csv --png m.svg
refused "figure surface: give at least 2 values on each axis" figure surface --x rho:0.5:1:1 -o f.png
refused "figure surface: --x and --y are both 'rho'" figure surface --x rho:0.5:1:3 --y rho:0.5:1:3 -o f.png
refused "--x: 'rho:0.5:1' is not NAME:FROM:TO:N (too few parts)" figure surface --x rho:0.5:1 -o f.png
refused "--y rho N: 0 is out of range" figure basins --y rho:0.5:1:0 -o f.png

# outputs of the other commands
refused "--csv nodir/x.csv: cannot write there" run --csv nodir/x.csv
refused "--csv nodir/x.csv: cannot write there" sweep --param rho --from 0.5 --to 1 --steps 2 --csv nodir/x.csv
refused "--csv nodir/x.csv: cannot write there" continue --param rho --from 0.5 --to 1 --csv nodir/x.csv
refused "--csv nodir/x.csv: cannot write there" replay table1-ps1 --csv nodir/x.csv
refused "figure time: -o FILE is required" figure time
refused "-o f.bmp: unknown image format '.bmp' (use .png, .svg or .pdf)" figure time -o f.bmp
refused "-o f: no image extension" figure time -o f
refused "-o nodir/f.png: cannot write there" figure time -o nodir/f.png
refused "--data nodir/d.csv: cannot write there" figure bifurcation --data nodir/d.csv -o f.png
refused "-o r.bmp: unknown image format" replay table1-ps1 --figure time -o r.bmp
refused "--figure needs -o FILE" replay table1-ps1 --figure time
refused "replay: which preset?" replay

# the commands that linearise refuse friction=sign, by name
for c in stability lyapunov; do
    refused "$c: friction=sign (the paper's Sign(0) = 0) has no stick events" $c --set friction=sign
done
refused "continue: friction=sign" continue --param rho --from 0.5 --to 1 --set friction=sign
refused "sweep --stability: friction=sign" sweep --param rho --from 0.5 --to 1 --steps 2 --stability --set friction=sign
refused "map --stability: friction=sign" map --x rho:0.5:1:2 $y --csv m.csv --stability --set friction=sign
refused "bench --variational: friction=sign" bench --variational --set friction=sign
# far too much work, refused before it starts
for c in run stability lyapunov bench; do
    refused "far above the limit" $c --periods 100000000
done
refused "far above the limit" sweep --param rho --from 0.5 --to 1 --steps 10000000
refused "parameter 'nu'" info --set nu=-1

# --help: exit 0 and the usage, before any check
for c in run sweep map basins continue stability lyapunov replay info bench tui; do
    "$CAPSULE" $c --set friction=sign --help >out 2>err || no "$c --help: exit $?"
    grep -q "^usage: capsule $c" out || no "$c --help: no usage line"
done
"$CAPSULE" figure time --help >out 2>err || no "figure time --help: exit $?"
[ "$fail" = 0 ] && echo "prologue: ok"
exit $fail
