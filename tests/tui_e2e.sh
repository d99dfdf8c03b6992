#!/bin/sh
# End-to-end test of the explorer: run the real binary in a shell inside a detached tmux of a
# fixed size, send keys, read the screen with capture-pane. Checks that a parameter changes
# (keys and a typed value: it replaces the old one, line editing), the clock on the title line
# moves on, ? shows the help and any key only closes it, errors go at the next key, q gives the
# shell back, SIGTERM restores the terminal, a small terminal gets a message instead of the
# layout, and that without a terminal the command fails with a message; the sweep form and its
# preset defaults; w saves the run as a preset that replays bit for bit, to the average the
# screen showed, and plays back on screen; a shipped name is refused; omega = 1e-9 does not
# freeze it (issue 16) and is refused without --no-work-limit as capsule run refuses it (issue
# 23); the status line names the attractor and its multiplier, or the exponent of a chaotic
# run (issue 13).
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
PANE=e2e
. "$(dirname "$0")/lib/tmux.sh"
TMPD=""
cleanup() {
    $T kill-server 2>/dev/null
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$SOCK"
    [ -n "$TMPD" ] && rm -rf "$TMPD"
}
trap cleanup EXIT INT TERM

tau() { screen | head -1 | sed -n 's/.*τ *\([0-9][0-9.]*\).*/\1/p'; }
rho() { screen | grep -o 'ρ  *[0-9][0-9.]*' | head -1 | sed 's/ρ  *//'; }
nu() { screen | grep -o 'ν  *[0-9][0-9.]*' | head -1 | sed 's/ν  *//'; }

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
wait_for "e2e-ready" 10 || fail "shell prompt did not appear"
TMPD=$(mktemp -d)
$T send-keys -t e2e "cd $TMPD && $CAPSULE tui --speed 8; echo exit=\$?" Enter
if wait_for "PARAMETERS" 10; then ok "explorer started"; else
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
until_true '[ "$(rho)" = "0.9200" ]' 10
r1=$(rho)
if [ "$r0" = "0.9000" ] && [ "$r1" = "0.9200" ]; then ok "rho + + : $r0 -> $r1"; else
    fail "rho + + : '$r0' -> '$r1' (expected 0.9000 -> 0.9200)"
fi
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e BSpace BSpace BSpace BSpace BSpace BSpace "0.75" Enter
until_true '[ "$(rho)" = "0.7500" ]' 10
r2=$(rho)
if [ "$r2" = "0.7500" ]; then ok "typed rho = $r2"; else fail "typed rho: '$r2' (expected 0.7500)"; fi
# the field opens with the old value selected: typing replaces it (nu 0.8, Enter, 5 gives 5,
# not 0.85)
$T send-keys -t e2e j Enter
sleep 0.3
$T send-keys -t e2e "5" Enter
until_true '[ "$(nu)" = "5.0000" ]' 10
if [ "$(nu)" = "5.0000" ]; then ok "typing replaces the old value: nu = 5"; else
    fail "typing over 0.8: nu '$(nu)' (expected 5.0000, not 0.85)"
fi
# ... and edits like a line: Home, Delete, End, Ctrl-U (5 -> 0.8 by keys)
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e Home Delete "0.7" End C-u "0.8" Enter
until_true '[ "$(nu)" = "0.8000" ]' 10
if [ "$(nu)" = "0.8000" ]; then ok "line editing: nu = 0.8"; else fail "line editing: nu '$(nu)'"; fi
$T send-keys -t e2e k
# a value out of range is refused with a message and leaves rho as it was
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e BSpace BSpace BSpace BSpace BSpace BSpace "-3" Enter
if wait_for "out of range" 10 && [ "$(rho)" = "0.7500" ]; then ok "rho = -3 refused"; else
    fail "rho = -3 not refused: rho '$(rho)'"
fi
# the error goes at the next key, and the numbers are back
$T send-keys -t e2e C-l
sleep 0.4
if ! screen | grep -q "out of range" && screen | grep -q "avg "; then ok "the error goes at the next key"; else
    fail "the error stayed after a key"
fi
# an empty Enter leaves no error behind
$T send-keys -t e2e Enter
sleep 0.2
$T send-keys -t e2e C-u Enter
sleep 0.4
if screen | grep -q "avg " && [ "$(rho)" = "0.7500" ]; then ok "an empty Enter changes nothing, says nothing"; else
    fail "empty Enter: rho '$(rho)'"
fi

# 2b. the mouse (X10 encoding, as tmux passes it on): a click on the h row (screen row 4,
# column 3) selects it, the wheel raises it by its step 0.1
$T send-keys -t e2e -H 1b 5b 4d 20 24 25 1b 5b 4d 23 24 25
sleep 0.3
$T send-keys -t e2e -H 1b 5b 4d 60 24 25
until_true 'screen | grep -q "▸h      1.1000"' 10
hrow=$(screen | grep -o '▸h  *[0-9][0-9.]*' | head -1)
if [ "$hrow" = "▸h      1.1000" ]; then ok "mouse: click selects h, wheel raises it"; else
    fail "mouse: '$hrow' (expected ▸h      1.1000)"
fi

# 2c. the mouse on the phase plot: the wheel zooms (the title says so), 0 fits again; a drag
# (press, moves with the button down, release) pans
$T send-keys -t e2e -H 1b 5b 4d 60 53 2b
if wait_for "zoomed, 0 fits" 10; then ok "the wheel zooms the phase plot"; else fail "wheel on the plot"; fi
$T send-keys -t e2e 0
if until_true '! screen | grep -q "zoomed"' 10; then ok "0 fits the plot again"; else fail "0 did not fit"; fi
$T send-keys -t e2e -H 1b 5b 4d 20 53 2b
$T send-keys -t e2e -H 1b 5b 4d 40 4f 2b 1b 5b 4d 40 4b 2b
$T send-keys -t e2e -H 1b 5b 4d 23 4b 2b
if wait_for "zoomed, 0 fits" 10; then ok "a drag pans the phase plot"; else fail "drag on the plot"; fi
$T send-keys -t e2e 0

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
if wait_for "KEYS" 10 && screen | grep -q "live sweep set-up"; then ok "help shows"; else
    fail "help did not show"
fi
$T send-keys -t e2e Escape
if until_true '! screen | grep -q "KEYS"' 10; then ok "help closes"; else fail "help did not close"; fi
# any key closes the help and does nothing else: q does not quit, Enter opens no editor
$T send-keys -t e2e "?"
wait_for "KEYS" 10
$T send-keys -t e2e q
until_true '! screen | grep -q "KEYS"' 10
sleep 0.3
if ! screen | grep -q "KEYS" && screen | grep -q "PARAMETERS"; then ok "q closes the help, does not quit"; else
    fail "q in the help"
fi
$T send-keys -t e2e "?"
wait_for "KEYS" 10
$T send-keys -t e2e Enter
sleep 0.5
if ! screen | grep -q "KEYS" && ! screen | grep -q "⏎ sets"; then ok "Enter closes the help, opens no editor"; else
    fail "Enter in the help"
    $T send-keys -t e2e Escape
fi

# 5. a small terminal: a message instead of the layout; back to normal when enlarged
$T resize-window -t e2e -x 60 -y 20
if wait_for "needs at least 80x24" 10; then ok "small terminal message"; else
    fail "no small-terminal message"
fi
$T resize-window -t e2e -x 100 -y 30
if wait_for "PARAMETERS" 10; then ok "layout back after enlarging"; else fail "layout not back"; fi

# 5b. b opens the sweep form on the selected parameter (h); Enter runs it, drawn as it goes;
# Esc closes it
$T send-keys -t e2e b
if wait_for "live sweep" 10 && screen | grep -q "parameter .*h"; then ok "b opens the sweep form"; else
    fail "b: no form"
fi
$T send-keys -t e2e Enter
if wait_for "sweep h" 10; then ok "Enter starts the sweep"; else fail "b Enter: no sweep on screen"; fi
if wait_for "sweep h.* done" 60; then ok "sweep finished: $(screen | grep -o 'sweep h[^│]*' | head -1)"; else
    fail "sweep did not finish"
fi
$T send-keys -t e2e Escape
if wait_for "phase: θ′" 10; then ok "Esc closes the sweep"; else fail "Esc: no phase plot"; fi

# 5c. e offers a file name for the view; Enter exports a PNG and names it on the status line
$T send-keys -t e2e e
wait_for "export as: capsule-table1-ps1-phase-tau" 10 || fail "e: no name offered"
$T send-keys -t e2e Enter
if wait_for "exported" 10; then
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
if wait_for "saved $TMPD/rec.ini" 10 && [ -f "$TMPD/rec.ini" ] &&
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
if wait_for "exists: overwrite it" 10; then ok "saving again asks before overwriting"; else
    fail "no overwrite question"
fi
$T send-keys -t e2e n
if wait_for "not saved" 10 && [ "$(cksum <"$TMPD/rec.ini")" = "$sum1" ]; then
    ok "n keeps the file as it was"
else
    fail "n: file changed or no message"
fi
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e Enter
wait_for "exists: overwrite it" 10
$T send-keys -t e2e y
if wait_for "saved $TMPD/rec.ini" 10 && [ "$(cksum <"$TMPD/rec.ini")" != "$sum1" ]; then
    ok "y overwrites"
else
    fail "y did not overwrite"
fi

# the replay's average is the one the screen shows (whole periods, one definition): pause,
# save, read the status line once the message has gone
$T send-keys -t e2e " "
sleep 0.3
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e C-u "$TMPD/avg.ini" Enter
wait_for "saved $TMPD/avg.ini" 10
$T send-keys -t e2e C-l
sleep 0.4
shown=$(screen | grep -o 'avg  *-\{0,1\}[0-9][0-9.]*' | head -1 | sed 's/avg  *//')
ravg=$("$CAPSULE" replay "$TMPD/avg.ini" --json 2>&1 | sed -n 's/.*"avg_progression": \([-0-9.e]*\).*/\1/p')
rshown=$(awk "BEGIN{printf \"%.5f\", $ravg}" 2>/dev/null)
if [ -n "$shown" ] && [ "$shown" = "$rshown" ]; then ok "replay average $ravg = the screen's $shown"; else
    fail "replay average '$ravg' ($rshown) against the screen's '$shown'"
    screen | tail -4
fi
$T send-keys -t e2e " "

# 5e. w with a shipped preset's name says why it cannot and asks for another name
$T send-keys -t e2e w
sleep 0.3
$T send-keys -t e2e C-u "table1-ps1" Enter
if wait_for "shipped preset" 10 && screen | grep -q "save preset as"; then
    ok "a shipped preset's name is refused, the prompt stays"
else
    fail "shipped name: $(screen | tail -3 | head -1)"
fi
$T send-keys -t e2e Escape
sleep 0.3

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

# 6a. at 80x24 on Table 2 PS2: the sweep form takes the preset's [sweep] (nu 0.01 to 5.1, 510
# values); after a change the title keeps both joints of the border; the capsule's numbers
# name their units (N/(m g), rad/τ)
$T resize-window -t e2e -x 80 -y 24
$T send-keys -t e2e "clear; $CAPSULE tui --preset table2-ps2; echo exit=\$?" Enter
wait_for "PARAMETERS" 10 || fail "start on table2-ps2"
$T send-keys -t e2e b
if wait_for "live sweep" 10 && screen | grep -q "from  *0.01 " && screen | grep -q "to  *5.1 " &&
    screen | grep -q "steps  *510 " && screen | grep -q "parameter .*ν"; then
    ok "the sweep form takes the preset's [sweep]: nu 0.01 to 5.1, 510 values"
else
    fail "sweep form defaults"
    screen | sed -n 3,12p
fi
$T send-keys -t e2e Escape
sleep 0.3
$T send-keys -t e2e "+"
wait_for "changed" 10
joints=$(screen | head -1 | grep -o "┬" | wc -l)
if [ "$joints" -eq 2 ] && screen | grep -q "changed"; then ok "the title keeps its joints after a change"; else
    fail "title joints: $joints ($(screen | head -1))"
fi
if screen | grep -q "rad/τ" && screen | grep -q "θ (rad)"; then ok "units on the capsule and the axes"; else
    fail "units: $(screen | sed -n 2,4p)"
fi
$T send-keys -t e2e q
wait_for "exit=0" 10 || fail "q on table2-ps2"
$T resize-window -t e2e -x 100 -y 30

# 6b. omega = 1e-9: refused as capsule run refuses it (its work estimate, its sentence; issue
# 23.5); with --no-work-limit (a quantum of 1e9 steps) it does not freeze the screen: the clock
# stays real time, help opens at once, q quits (issue 16)
$T send-keys -t e2e "clear; $CAPSULE tui --speed 1; echo exit=\$?" Enter
wait_for "PARAMETERS" 10 || fail "start for omega = 1e-9"
$T send-keys -t e2e j j j Enter
sleep 0.3
$T send-keys -t e2e "1e-9" Enter
if wait_for "far above the limit of 5e+09" 10 && screen | grep -q "ω  *1.7000"; then
    ok "omega = 1e-9 refused: $(screen | grep -o 'this needs about [^(]*' | head -1)"
else
    fail "omega = 1e-9 not refused: $(screen | tail -3 | head -1)"
fi
$T send-keys -t e2e q
wait_for "exit=0" 10 || fail "q after the refusal"
$T send-keys -t e2e "clear; $CAPSULE tui --speed 1 --no-work-limit; echo exit=\$?" Enter
wait_for "PARAMETERS" 10 || fail "start for omega = 1e-9"
$T send-keys -t e2e j j j Enter
sleep 0.3
$T send-keys -t e2e "1e-9" Enter
sleep 1
ta=$(tau)
sleep 1
tb=$(tau)
if [ -n "$ta" ] && [ -n "$tb" ] && awk "BEGIN{d = $tb - $ta; exit !(d > 2 && d < 12)}"; then
    ok "omega = 1e-9 runs at real time: tau $ta -> $tb in a second"
else
    fail "omega = 1e-9: tau '$ta' -> '$tb'"
fi
$T send-keys -t e2e "?"
if wait_for "KEYS" 10; then ok "omega = 1e-9: keys answer at once"; else fail "omega = 1e-9: no help within 1 s"; fi
$T send-keys -t e2e Escape
$T send-keys -t e2e q
if wait_for "exit=0" 10; then ok "omega = 1e-9: q quits"; else
    fail "omega = 1e-9: q did not quit"
    shpid=$($T display-message -p -t e2e '#{pane_pid}')
    pkill -KILL -P "$shpid" 2>/dev/null
fi

# 7. SIGTERM: the terminal is restored and the exit status says so
$T send-keys -t e2e "clear; $CAPSULE tui; echo exit=\$?" Enter
wait_for "PARAMETERS" 10 || fail "second start"
shpid=$($T display-message -p -t e2e '#{pane_pid}')
child=$(pgrep -P "$shpid" | head -1)
if [ -n "$child" ]; then
    kill -TERM "$child"
    if wait_for "exit=143" 10 && ! screen | grep -q "PARAMETERS"; then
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
if wait_for "PARAMETERS" 10 && ! screen | grep -q "│"; then ok "ASCII mode draws no box characters"; else
    fail "ASCII mode"
fi
$T send-keys -t e2e C-c
if wait_for "exit=130" 10 && ! screen | grep -q "PARAMETERS"; then ok "Ctrl-C restores the terminal"; else
    fail "Ctrl-C"
    screen
fi

# 9. the numbers on the status line agree with `capsule run` once the run has settled:
# Table 2 PS3 (stick-slip) at full speed for a few seconds, against 1000 transient periods
want=$("$CAPSULE" run --preset table2-ps3 --transient 1000 | sed -n 's/^stuck *\([0-9.]*\) of the time.*/\1/p')
$T resize-window -t e2e -x 130 -y 36
$T send-keys -t e2e "clear; $CAPSULE tui --preset table2-ps3 --speed max; echo exit=\$?" Enter
wait_for "PARAMETERS" 10
# until it has settled on its period-1 orbit and the share is within reach (at most 60 s)
until_true 'l=$(screen | grep "stuck" | tail -1); g=$(echo "$l" | sed -n "s/.*stuck *\([0-9.]*\)%.*/\1/p");
    [ -n "$g" ] && [ -n "$want" ] && echo "$l" | grep -q "period-1" &&
    awk "BEGIN{d = $g - 100 * $want; exit !(d < 0.2 && d > -0.2)}"' 60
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
if wait_for "playing back\|playback [0-9]" 10; then ok "the recording plays back on screen"; else
    fail "no playback on screen"
    screen | tail -4
fi
if wait_for "ρ  *0.7500" 10; then ok "playback applied the recorded rho = 0.75"; else
    fail "playback: rho not 0.75"
fi
$T send-keys -t e2e q

sleep 0.5

# 11. live stability (issues 13, 16): Table 2 PS2 at nu = 1.3 settles on the forward attractor
# P1+ with |mu_1| = 0.7212 (capsule stability: 0.7212380381); nu typed as 0.1 and a reset
# (the start pi/3 falls into the mirror's basin) give P1-; the chaotic case of issue 11 gets an
# exponent; q quits at once while a job may run
$T send-keys -t e2e "clear; $CAPSULE tui --preset table2-ps2 --set nu=1.3 --speed max; echo exit=\$?" Enter
if wait_for "P1+ *→" 15 && screen | grep -q "|μ₁| 0.721"; then
    ok "live stability: $(screen | grep -o '|μ₁| [^│]*' | head -1)"
else
    fail "live stability at nu = 1.3: $(screen | grep stuck | tail -1)"
fi
$T send-keys -t e2e Enter
sleep 0.3
$T send-keys -t e2e "0.1" Enter
sleep 0.3
$T send-keys -t e2e r
if wait_for "P1- ← · period-1 · |μ₁| 0.80[0-9]*" 15; then ok "nu = 0.1 from the start: the mirror image P1-"; else
    fail "nu = 0.1 reset: $(screen | grep stuck | tail -1)"
fi
$T send-keys -t e2e q
if wait_for "exit=0" 10; then ok "q with the stability job: exit 0"; else fail "q did not quit"; fi
$T send-keys -t e2e "clear; $CAPSULE tui --set rho=0.542857 --set nu=0.113878 --speed max; echo exit=\$?" Enter
if wait_for "λ₁ +0.0[0-9]* chaotic" 25; then ok "chaotic: $(screen | grep -o 'λ₁ [^│]*' | head -1)"; else
    fail "no exponent for the chaotic case: $(screen | grep stuck | tail -1)"
fi
$T send-keys -t e2e q
wait_for "exit=0" 10 || fail "q after the chaotic case"

if [ "$fails" -gt 0 ]; then
    echo "tui_e2e: $fails check(s) failed"
    exit 1
fi
echo "tui_e2e: all checks passed"
