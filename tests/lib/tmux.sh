# Shared by the explorer's tmux tests (tests/tui_e2e.sh, tests/tui_research.sh), sourced after
# they set T (the tmux command with its own socket) and PANE (the session to read): the checks'
# counters and the screen's reading.
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }
screen() { $T capture-pane -p -t "$PANE"; }
# wait_for PATTERN SECONDS: poll the screen until grep finds PATTERN.
wait_for() {
    i=0
    while [ "$i" -lt $(($2 * 10)) ]; do
        screen | grep -q -- "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
# until_true CONDITION SECONDS: poll until the shell condition (eval'd) holds, so that a loaded
# machine gets the time it needs and an idle one does not wait.
until_true() {
    i=0
    while [ "$i" -lt $(($2 * 10)) ]; do
        eval "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
