#!/bin/sh
# Bash completion (app/cmd/capsule.bash over the hidden `capsule complete`): first the oracle's
# answers for each kind of word (subcommands, options, --set NAME=, a choice parameter's
# values, presets, figure kinds, choice values, files), then the real thing: bash --norc in a
# detached tmux, the completion file sourced, keys typed, the line read with capture-pane.
set -u
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$(pwd)/$CAPSULE" ;; esac
SRC=$(pwd)
tmp=$(mktemp -d)
SOCK="capsule-cmpl-$$"
T="tmux -L $SOCK -f /dev/null"
cleanup() {
    $T kill-server 2>/dev/null
    rm -rf "$tmp"
}
trap cleanup EXIT INT TERM
fail=0
no() {
    echo "FAIL: $*"
    fail=1
}
ok() { echo "ok: $*"; }
unset CAPSULE_PRESET_DIR
XDG_DATA_HOME=$tmp/xdg
export XDG_DATA_HOME

# 1. the oracle: expect "mode word word ..." for the words after capsule
expect() {
    want=$1
    shift
    got=$("$CAPSULE" complete "$@" | tr '\n' ' ' | sed 's/ $//')
    if [ "$got" = "$want" ]; then ok "complete $*: $got"; else
        no "complete $*: '$got', expected '$want'"
    fi
}
expect "words figure" fig
expect "words --help --version" --
expect "words --set" run --se
expect "words rho=" run --set rh
expect "words normal_force=paper normal_force=rigid" run --set normal_force=
expect "words table2-ps1 table2-ps2 table2-ps3" run --preset table2
expect "words table2-ps1 table2-ps2 table2-ps3" replay table2
expect "words dense bisect" run --locate ""
expect "words --locate=bisect" sweep --locate=b
expect "words dop853 dopri5" run --method dop
expect "words fresh follow" sweep --ic ""
expect "words up down both" sweep --direction ""
expect "words phase phase3d" figure ph
expect "words --output" figure time --out
expect "files" run --csv ""
expect "files" figure time -o ""
expect "words omega:" map --x om
expect "words Omega:" map --y Om
expect "words time phase" replay table1-ps1 --figure ""
expect "words nu= nu_p= nu_m=" replay table1-ps1 --change 10 nu
# an option's value is not taken for the command's positional argument
expect "words table1-ps1 table1-ps2" replay --tau-end 5 table1
# every option of run's --help is offered after --
want=$("$CAPSULE" run --help | grep -o -- '^  --[a-z][a-z0-9-]*' | sed 's/^  //' | sort | tr '\n' ' ')
got=$("$CAPSULE" complete run -- | sed 1d | grep -v '^--help$' | sort | tr '\n' ' ')
[ "$want" = "$got" ] && ok "run --<TAB> offers every option --help shows" ||
    no "run --: '$got', --help has '$want'"

# 2. bash under tmux
if ! command -v tmux >/dev/null 2>&1; then
    no "tmux is not installed"
    exit 1
fi
mkdir -p "$tmp/bin" "$tmp/work"
ln -s "$CAPSULE" "$tmp/bin/capsule"
: >"$tmp/work/traj-out.csv"
PROMPT='cmpl$ '
$T new-session -d -s c -x 160 -y 40 "cd $tmp/work && env -i PATH=$tmp/bin:/usr/bin:/bin HOME=$tmp \
XDG_DATA_HOME=$tmp/xdg TERM=tmux-256color LANG=C.UTF-8 PS1='$PROMPT' bash --norc --noprofile"
screen() { $T capture-pane -p -t c; }
# the command line being edited: the last prompt line
cmdline() { screen | grep '^cmpl\$ ' | tail -1 | sed 's/^cmpl\$ //'; }
# wait_line TEXT: poll until the command line is TEXT (trailing blanks aside)
wait_line() {
    i=0
    while [ "$i" -lt 50 ]; do
        [ "$(cmdline | sed 's/ *$//')" = "$1" ] && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
wait_screen() {
    i=0
    while [ "$i" -lt 50 ]; do
        screen | grep -q -- "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
# tab TYPED WANT: type TYPED and Tab on a fresh line; the line must become WANT
tab() {
    $T send-keys -t c C-u
    $T send-keys -t c -l "$1"
    $T send-keys -t c Tab
    if wait_line "$2"; then ok "'$1<TAB>' gives '$2'"; else
        no "'$1<TAB>' gives '$(cmdline)', expected '$2'"
    fi
}
wait_screen 'cmpl\$' || no "bash did not start"
$T send-keys -t c "source $SRC/app/cmd/capsule.bash; clear" Enter
wait_line "" || no "sourcing the completion failed: $(screen)"

tab "capsule fig" "capsule figure"
tab "capsule run --se" "capsule run --set"
tab "capsule run --set rh" "capsule run --set rho="
# no space after rho=: the value goes right on
$T send-keys -t c -l "1"
wait_line "capsule run --set rho=1" && ok "no space after rho=" || no "after rho=: '$(cmdline)'"
tab "capsule run --csv traj" "capsule run --csv traj-out.csv"
tab "capsule run --locate=bi" "capsule run --locate=bisect"
# table2<TAB> completes what the three have in common; <TAB><TAB> lists them
tab "capsule run --preset table2" "capsule run --preset table2-ps"
$T send-keys -t c Tab Tab
if wait_screen 'table2-ps1  *table2-ps2  *table2-ps3'; then ok "<TAB><TAB> lists table2-ps1..3"; else
    no "<TAB><TAB> after table2-ps lists nothing:"
    screen
fi
$T send-keys -t c C-u "clear" Enter
wait_line "" || true
tab "capsule figure bif" "capsule figure bifurcation"
tab "capsule sweep --direction bo" "capsule sweep --direction both"

[ "$fail" = 0 ] && echo "completion: all checks passed"
exit $fail
