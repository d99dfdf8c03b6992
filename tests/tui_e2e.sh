#!/bin/sh
# End-to-end test of the explorer: run the real binary in a shell inside a detached tmux of a
# fixed size, send keys, read the screen with capture-pane. Checks that a parameter changes
# (keys and a typed value), the clock on the title line moves on, ? shows the help, q gives the
# shell back, SIGTERM restores the terminal, a small terminal gets a message instead of the
# layout, and that without a terminal the command fails with a message; w saves the run as a
# preset that replays bit for bit and plays back on screen.
set -u
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$(pwd)/$CAPSULE" ;; esac
if ! command -v tmux >/dev/null 2>&1; then
    echo "tui_e2e: tmux is not installed" >&2
    exit 1
fi
SOCK="capsule-e2e-$$"
T="tmux -L $SOCK -f /dev/null"
PROMPT='e2e-ready$ '
fails=0
TMPD=""
cleanup() {
    $T kill-server 2>/dev/null
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$SOCK"
    [ -n "$TMPD" ] && rm -rf "$TMPD"
}
trap cleanup EXIT INT TERM

fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }
screen() { $T capture-pane -p -t e2e; }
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
tau() { screen | head -1 | sed -n 's/.*τ *\([0-9][0-9.]*\).*/\1/p'; }
rho() { screen | grep -o 'ρ  *[0-9][0-9.]*' | head -1 | sed 's/ρ  *//'; }

# 0. without a terminal: an error and a non-zero exit
if "$CAPSULE" tui </dev/null >/dev/null 2>/tmp/e2e-notty.$$; then
    fail "tui without a terminal exited 0"
elif grep -q "terminal" /tmp/e2e-notty.$$; then
    ok "no terminal: $(cat /tmp/e2e-notty.$$)"
else
    fail "no terminal: no message"
fi
rm -f /tmp/e2e-notty.$$

# 0b. the headless benchmark keeps 30 frames per second or more at real-time speed
b=$("$CAPSULE" tui --bench 1 2>&1 | tail -1)
fps=$(echo "$b" | sed -n 's/.*: \([0-9.]*\) fps.*/\1/p')
if [ -n "$fps" ] && awk "BEGIN{exit !($fps >= 30)}"; then ok "bench: $b"; else fail "bench: '$b'"; fi
# ... and 1x is real time: tau advances at omega_n per second (within 10 %)
simx=$(echo "$b" | sed -n 's/.*simulated \([0-9.]*\)x.*/\1/p')
if [ -n "$simx" ] && awk "BEGIN{exit !($simx > 0.9 && $simx < 1.1)}"; then
    ok "1x runs at real time (${simx}x)"
else
    fail "1x is not real time: '$b'"
fi

# 0c. the explorer's options take --name=value as well as --name value
b2=$("$CAPSULE" tui --bench=0.3 --speed=2x --fps=30 2>&1 | tail -1)
case "$b2" in
*"at speed 2x"*) ok "--bench=0.3 --speed=2x --fps=30: $b2" ;;
*) fail "--name=value options: '$b2'" ;;
esac

$T new-session -d -s e2e -x 100 -y 30 "env -i PATH=\"$PATH\" HOME=\"$HOME\" TERM=tmux-256color LANG=C.UTF-8 PS1='$PROMPT' sh"
wait_for "e2e-ready" 5 || fail "shell prompt did not appear"
TMPD=$(mktemp -d)
$T send-keys -t e2e "cd $TMPD && $CAPSULE tui --speed 8; echo exit=\$?" Enter
if wait_for "PARAMETERS" 5; then ok "explorer started"; else
    fail "explorer did not start"
    screen
    exit 1
fi

# 1. the clock moves on
t1=$(tau)
sleep 1.5
t2=$(tau)
if [ -n "$t1" ] && [ -n "$t2" ] && awk "BEGIN{exit !($t2 > $t1)}"; then
    ok "tau moves on: $t1 -> $t2"
else
    fail "tau did not move on: '$t1' -> '$t2'"
fi

# 2. a parameter changes by its step, and by a typed value
r0=$(rho)
$T send-keys -t e2e "+" "+"
sleep 0.5
r1=$(rho)
if [ "$r0" = "0.9000" ] && [ "$r1" = "0.9200" ]; then ok "rho + + : $r0 -> $r1"; else
    fail "rho + + : '$r0' -> '$r1' (expected 0.9000 -> 0.9200)"
fi
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e BSpace BSpace BSpace BSpace BSpace BSpace "0.75" Enter
sleep 0.5
r2=$(rho)
if [ "$r2" = "0.7500" ]; then ok "typed rho = $r2"; else fail "typed rho: '$r2' (expected 0.7500)"; fi
# a value out of range is refused with a message and leaves rho as it was
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e BSpace BSpace BSpace BSpace BSpace BSpace "-3" Enter
if wait_for "out of range" 2 && [ "$(rho)" = "0.7500" ]; then ok "rho = -3 refused"; else
    fail "rho = -3 not refused: rho '$(rho)'"
fi

# 2b. the mouse (X10 encoding, as tmux passes it on): a click on the h row (screen row 4,
# column 3) selects it, the wheel raises it by its step 0.1
$T send-keys -t e2e -H 1b 5b 4d 20 24 25 1b 5b 4d 23 24 25
sleep 0.3
$T send-keys -t e2e -H 1b 5b 4d 60 24 25
sleep 0.5
hrow=$(screen | grep -o '▸h  *[0-9][0-9.]*' | head -1)
if [ "$hrow" = "▸h      1.1000" ]; then ok "mouse: click selects h, wheel raises it"; else
    fail "mouse: '$hrow' (expected ▸h      1.1000)"
fi

# 3. pause stops the clock, space resumes
$T send-keys -t e2e " "
sleep 0.3
p1=$(tau)
sleep 1
p2=$(tau)
if [ "$p1" = "$p2" ] && screen | head -1 | grep -q paused; then ok "paused at $p1"; else
    fail "pause: '$p1' -> '$p2'"
fi
$T send-keys -t e2e " "

# 4. help
$T send-keys -t e2e "?"
if wait_for "KEYS" 2 && screen | grep -q "live bifurcation sweep"; then ok "help shows"; else
    fail "help did not show"
fi
$T send-keys -t e2e Escape
sleep 0.5
if screen | grep -q "KEYS"; then fail "help did not close"; else ok "help closes"; fi

# 5. a small terminal: a message instead of the layout; back to normal when enlarged
$T resize-window -t e2e -x 60 -y 20
if wait_for "needs at least 80x24" 3; then ok "small terminal message"; else
    fail "no small-terminal message"
fi
$T resize-window -t e2e -x 100 -y 30
if wait_for "PARAMETERS" 3; then ok "layout back after enlarging"; else fail "layout not back"; fi

# 5b. b runs a live sweep of the selected parameter (h), drawn as it goes; Esc closes it
$T send-keys -t e2e b
if wait_for "sweep h: θ at τ=nT" 3; then ok "b starts a sweep"; else fail "b: no sweep on screen"; fi
if wait_for "done" 60; then ok "sweep finished: $(screen | grep -o 'sweep h[^│]*' | head -1)"; else
    fail "sweep did not finish"
fi
$T send-keys -t e2e Escape
sleep 0.5
if screen | grep -q "phase θ–θ′"; then ok "Esc closes the sweep"; else fail "Esc: no phase plot"; fi

# 5c. e exports a PNG and names it on the status line
$T send-keys -t e2e e
if wait_for "exported" 5; then
    f=$(ls "$TMPD"/*.png 2>/dev/null | head -1)
    if [ -n "$f" ] && [ "$(wc -c <"$f")" -gt 10000 ] && screen | grep -q "$(basename "$f")"; then
        ok "e exported $(basename "$f") ($(wc -c <"$f") bytes)"
    else
        fail "e: no PNG or not named: '$f'"
    fi
else
    fail "e: no 'exported' message"
    screen | tail -4
fi

# 5d. w saves the run as a preset (the changes made above are its timeline), a replay
# off-screen reaches the recorded final state bit for bit, and an existing file is never
# replaced without a y
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e "$TMPD/rec.ini" Enter
if wait_for "saved $TMPD/rec.ini" 3 && [ -f "$TMPD/rec.ini" ] &&
    grep -q "^change = .* rho 0.75" "$TMPD/rec.ini"; then
    ok "w saved $(grep -c '^change' "$TMPD/rec.ini") recorded changes"
else
    fail "w: not saved"
    screen | tail -4
fi
rs=$("$CAPSULE" replay "$TMPD/rec.ini" --json 2>&1 | sed -n 's/.*"recorded_state": "\([a-z]*\)".*/\1/p')
if [ "$rs" = "match" ]; then ok "capsule replay reaches the recorded state bit for bit"; else
    fail "replay of the recording: recorded_state '$rs'"
fi
sum1=$(cksum <"$TMPD/rec.ini")
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e Enter
if wait_for "exists: overwrite it" 3; then ok "saving again asks before overwriting"; else
    fail "no overwrite question"
fi
$T send-keys -t e2e n
if wait_for "not saved" 3 && [ "$(cksum <"$TMPD/rec.ini")" = "$sum1" ]; then
    ok "n keeps the file as it was"
else
    fail "n: file changed or no message"
fi
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e Enter
wait_for "exists: overwrite it" 3
$T send-keys -t e2e y
if wait_for "saved $TMPD/rec.ini" 3 && [ "$(cksum <"$TMPD/rec.ini")" != "$sum1" ]; then
    ok "y overwrites"
else
    fail "y did not overwrite"
fi

# 6. q gives the shell back
$T send-keys -t e2e q
sleep 1
if screen | grep -q "PARAMETERS"; then fail "q: the explorer is still on screen"; fi
cmd=$($T display-message -p -t e2e '#{pane_current_command}')
if [ "$cmd" = "sh" ] && screen | grep -q "exit=0" && screen | grep -q "e2e-ready"; then
    ok "q gives the shell back (exit 0)"
else
    fail "q: pane runs '$cmd'"
    screen
fi

# 7. SIGTERM: the terminal is restored and the exit status says so
$T send-keys -t e2e "clear; $CAPSULE tui; echo exit=\$?" Enter
wait_for "PARAMETERS" 5 || fail "second start"
shpid=$($T display-message -p -t e2e '#{pane_pid}')
child=$(pgrep -P "$shpid" | head -1)
if [ -n "$child" ]; then
    kill -TERM "$child"
    if wait_for "exit=143" 3 && ! screen | grep -q "PARAMETERS"; then
        ok "SIGTERM restores the terminal (exit 143)"
    else
        fail "SIGTERM"
        screen
    fi
else
    fail "no explorer process found under the shell"
fi

# 8. Ctrl-C likewise
$T send-keys -t e2e "clear; $CAPSULE tui --ascii; echo exit=\$?" Enter
if wait_for "PARAMETERS" 5 && ! screen | grep -q "│"; then ok "ASCII mode draws no box characters"; else
    fail "ASCII mode"
fi
$T send-keys -t e2e C-c
if wait_for "exit=130" 3 && ! screen | grep -q "PARAMETERS"; then ok "Ctrl-C restores the terminal"; else
    fail "Ctrl-C"
    screen
fi

# 9. the numbers on the status line agree with `capsule run` once the run has settled:
# Table 2 PS3 (stick-slip) at full speed for a few seconds, against 1000 transient periods
want=$("$CAPSULE" run --preset table2-ps3 --transient 1000 | sed -n 's/^stuck *\([0-9.]*\) of the time.*/\1/p')
$T resize-window -t e2e -x 130 -y 36
$T send-keys -t e2e "clear; $CAPSULE tui --preset table2-ps3 --speed max; echo exit=\$?" Enter
wait_for "PARAMETERS" 5
sleep 5
line=$(screen | grep "stuck" | tail -1)
got=$(echo "$line" | sed -n 's/.*stuck *\([0-9.]*\)%.*/\1/p')
if [ -n "$want" ] && [ -n "$got" ] && awk "BEGIN{d = $got - 100 * $want; exit !(d < 0.2 && d > -0.2)}" &&
    echo "$line" | grep -q "period-1"; then
    ok "PS3 status: stuck $got% (capsule run: $want), period-1"
else
    fail "PS3 status '$line' against capsule run stuck fraction '$want'"
fi
$T send-keys -t e2e q
sleep 1

# 10. a recorded preset plays back on screen
$T send-keys -t e2e "clear; $CAPSULE tui --preset $TMPD/rec.ini --speed max; echo exit=\$?" Enter
if wait_for "playing back\|playback [0-9]" 5; then ok "the recording plays back on screen"; else
    fail "no playback on screen"
    screen | tail -4
fi
if wait_for "ρ  *0.7500" 10; then ok "playback applied the recorded rho = 0.75"; else
    fail "playback: rho not 0.75"
fi
$T send-keys -t e2e q

if [ "$fails" -gt 0 ]; then
    echo "tui_e2e: $fails check(s) failed"
    exit 1
fi
echo "tui_e2e: all checks passed"
