#!/bin/sh
# The research of issue 23 in the explorer, end to end, as a user types it: the real binary in
# a detached tmux at 120x36 (then 80x24, LANG=C and TERM=dumb), keys and mouse clicks sent,
# the screen read with capture-pane. Table 2 PS2; a both-ways sweep of nu from 0.01 to 5.1
# whose attractor per value is capsule sweep's (its legend, and its CSV export byte for byte
# against capsule sweep --csv); Esc keeps it, 8 shows it again; the branch followed from
# nu = 1.3 with its optimum (capsule continue: 1.3900711664); the basins, and a start clicked
# in the mirror's basin that runs to P1-; the Poincare section; a Table 2 PS1 rho branch with
# its pitchfork near 1.006, and V: its special points as curves in (rho, nu), the near-vertical
# pitchfork curve drawn over many rows (not flat), labelled, the parameters now marked, and q
# quitting while the curves run; then speeds below 1x and the one-period step, log steps, /, the
# settings, the exports, nu = 1e6 refused with capsule run's sentence, a saved preset with its
# [sweep]. With CAPTURES=DIR every step's screen is saved there (capture-pane -p).
set -u
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$(pwd)/$CAPSULE" ;; esac
CAPTURES=${CAPTURES:-}
if ! command -v tmux >/dev/null 2>&1; then
    echo "tui_research: tmux is not installed" >&2
    exit 1
fi
SOCK="capsule-research-$$"
T="tmux -L $SOCK -f /dev/null"
PANE=r
. "$(dirname "$0")/lib/tmux.sh"
TMPD=$(mktemp -d)
cleanup() {
    $T kill-server 2>/dev/null
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$SOCK"
    rm -rf "$TMPD"
}
trap cleanup EXIT INT TERM
capture() { [ -n "$CAPTURES" ] && mkdir -p "$CAPTURES" && screen >"$CAPTURES/$1.txt"; }
# click COL ROW: a left click at a 0-based screen cell (X10 mouse encoding, as tmux passes it)
click() {
    c=$(printf '%x' $(($1 + 33)))
    r=$(printf '%x' $(($2 + 33)))
    $T send-keys -t r -H 1b 5b 4d 20 "$c" "$r" 1b 5b 4d 23 "$c" "$r"
}
# start W H LANG ARGS: the explorer in a fresh shell of that size and locale
start() {
    w=$1 h=$2 lang=$3
    shift 3
    $T kill-server 2>/dev/null
    sleep 0.2
    $T new-session -d -s r -x "$w" -y "$h" "env -i PATH=\"$PATH\" HOME=\"$TMPD\" TERM=tmux-256color LANG=$lang sh"
    sleep 0.3
    $T send-keys -t r "cd $TMPD && $CAPSULE tui $*; echo exit=\$?" Enter
    wait_for "PARAMETERS" 10 || fail "start: $*"
}

# 1. Table 2 PS2 at 120x36; b on nu takes the preset's [sweep] (0.01 to 5.1, 510 values);
# both directions; the legend lists capsule sweep's attractors value by value
"$CAPSULE" sweep --preset table2-ps2 --param nu --from 0.01 --to 5.1 --steps 510 --direction both \
    --csv "$TMPD/cli.csv" >/dev/null || fail "capsule sweep"
want=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "attractor") a = i }
    NR > 1 && $2 == "up" {
    v = $1 + 0; if ($a != id) { if (id != "") out = out (out != "" ? " · " : "") id " " lo (hi != lo ? "–" hi : ""); id = $a; lo = v }
    hi = v } END { print out " · " id " " lo (hi != lo ? "–" hi : "") }' "$TMPD/cli.csv")
start 120 36 C.UTF-8 --preset table2-ps2 --speed 64
$T send-keys -t r b
wait_for "live sweep" 10 || fail "b: no form"
$T send-keys -t r Down Down Down Down Right Right
if wait_for "both: up, then down" 10 && screen | grep -q "from  *0.01 " && screen | grep -q "steps  *510 "; then
    ok "the sweep form: the preset's nu 0.01 to 5.1, 510 values, both ways"
else
    fail "sweep form"
fi
capture 01-sweep-form
$T send-keys -t r Enter
if wait_for "sweep ν 0.01–5.1 ↑↓ 1020/1020 done" 300; then ok "the both-ways sweep: 1020 values done"; else
    fail "sweep did not finish: $(screen | sed -n 2p)"
fi
capture 02-sweep-done
legend=$(screen | grep -o "↑↓ P1+ [^│]*" | head -1 | sed 's/ *$//')
if [ "$legend" = "↑↓ $want" ]; then ok "its attractors, as capsule sweep's: $legend"; else
    fail "legend '$legend' against capsule sweep's '↑↓ $want'"
fi
# e on the sweep: its CSV is capsule sweep's, byte for byte
$T send-keys -t r e
wait_for "export as:" 10 || fail "e: no prompt"
$T send-keys -t r C-u "sweep.csv" Enter
if wait_for "exported .*sweep.csv" 10 && cmp -s "$TMPD/sweep.csv" "$TMPD/cli.csv"; then
    ok "e sweep.csv: the same bytes as capsule sweep --csv ($(wc -l <"$TMPD/sweep.csv") lines)"
else
    fail "the exported CSV differs from capsule sweep's: $(cmp "$TMPD/sweep.csv" "$TMPD/cli.csv" 2>&1)"
fi
# and as a figure (capsule figure bifurcation's builder): a PDF
$T send-keys -t r e
wait_for "export as:" 10
$T send-keys -t r C-u "sweep.pdf" Enter
if wait_for "exported .*sweep.pdf" 10 && head -c 4 "$TMPD/sweep.pdf" | grep -q "%PDF"; then
    ok "e sweep.pdf: the bifurcation figure ($(wc -c <"$TMPD/sweep.pdf") bytes)"
else
    fail "sweep.pdf"
fi
# the cursor goes from value to value and reads the point out
$T send-keys -t r c
sleep 0.3
$T send-keys -t r Right
if wait_for "ν 0.81 ↑ P1+ |μ₁|0.7[0-9]* +0.03[0-9]* stuck 0%" 10; then
    ok "the cursor on a value: $(screen | sed -n 2p | cut -c33-88)"
else
    fail "cursor: $(screen | sed -n 2p)"
fi
capture 03-sweep-cursor
$T send-keys -t r Escape Escape
if wait_for "phase: θ′" 10; then ok "Esc Esc: cursor off, back to the phase plot"; else fail "Esc on the sweep"; fi
$T send-keys -t r 8
if wait_for "sweep ν 0.01–5.1 ↑↓ 1020/1020 done" 10; then ok "8 shows the kept sweep again"; else
    fail "8: $(screen | sed -n 2p)"
fi

# 2. nu = 1.3 (typed); once settled on P1+, C follows its branch up and down the sweep's range
# and marks the optimum where capsule continue finds it
copt=$("$CAPSULE" continue --preset table2-ps2 --param nu --from 1.3 --to 5.1 --summary |
    sed -n 's/.*optimum *nu = \([0-9.]*\).*/\1/p')
$T send-keys -t r 1 Enter
sleep 0.3
$T send-keys -t r "1.3" Enter
if wait_for "P1+ → · period-1 · |μ₁| 0.7212 stable" 300; then ok "nu = 1.3: $(screen | grep -o 'P1+ → [^│]*' | head -1)"; else
    fail "nu = 1.3 did not settle: $(screen | sed -n 34p)"
fi
capture 04-settled-1.3
$T send-keys -t r C
if wait_for "branch done: .*optimum nu = 1.39007" 300; then
    ok "C: $(screen | grep -o 'branch done[^│]*' | sed 's/ *$//') (capsule continue: $copt)"
else
    fail "no optimum: $(screen | sed -n 34p)"
fi
case "$copt" in 1.39007*) ;; *) fail "capsule continue's optimum: '$copt'" ;; esac
if screen | sed -n 3,20p | grep -q "O" && screen | grep -q "branch ─ stable ┄ unstable"; then
    ok "the branch drawn over the sweep, its optimum marked O"
else
    fail "branch view"
fi
capture 05-branch-1.3
# the cursor on the branch reads its points
$T send-keys -t r c
sleep 0.3
$T send-keys -t r Up
if wait_for "branch [0-9] P1 stable |μ₁|0.7" 10; then ok "the cursor on the branch: $(screen | sed -n 2p | cut -c33-88)"; else
    fail "branch cursor: $(screen | sed -n 2p)"
fi
$T send-keys -t r Escape

# 3. the basins of nu = 1.3 (view 7), coarse then refined; a click in the mirror's basin
# (theta0 -2.98, theta0' 0: the second cell of the row of theta0' = 0) starts there and the
# run settles on P1-
$T send-keys -t r 7
if wait_for "basins θ₀–θ′₀ 48x17  P1+ [0-9]*% P1- [0-9]*%" 300; then
    ok "the basins: $(screen | sed -n 2p | grep -o 'basins[^│]*' | sed 's/ *$//')"
else
    fail "basins: $(screen | sed -n 2p)"
fi
capture 06-basins
click 40 10
if wait_for "started at θ₀ = -2.9762, θ′₀ = 0.0000" 10; then ok "a click starts there"; else
    fail "click: $(screen | sed -n 34p)"
fi
$T send-keys -t r c
sleep 0.2
click 40 10
if wait_for "cursor θ₀ -2.9762 θ′₀ 0.0000 → P1-" 10; then ok "the cursor names the basin: P1-"; else
    fail "basin cursor: $(screen | sed -n 2p)"
fi
$T send-keys -t r Escape
if wait_for "P1- ← · period-1 · |μ₁| 0.7212 stable" 300; then ok "the start runs to the mirror image P1-"; else
    fail "the clicked start: $(screen | sed -n 34p)"
fi
capture 07-basin-start
# the Poincare section has both runs: P1+ and P1-
$T send-keys -t r 6
if wait_for "Poincaré θ–θ′ at τ = nT: [0-9]* points, [0-9] runs P1+ P1-" 10; then
    ok "the section: $(screen | sed -n 2p | grep -o 'Poincaré[^│]*' | sed 's/ *$//')"
else
    fail "section: $(screen | sed -n 2p)"
fi
capture 08-section
$T send-keys -t r e
wait_for "export as:" 10
$T send-keys -t r C-u "section.svg" Enter
if wait_for "exported .*section.svg" 10 && grep -q "<svg" "$TMPD/section.svg"; then ok "e section.svg"; else
    fail "section.svg"
fi
$T send-keys -t r q
wait_for "exit=0" 10 || fail "q"

# 4. Table 2 PS1: C on rho (the preset's swept parameter) follows P1+ to the pitchfork
start 120 36 C.UTF-8 --preset table2-ps1 --speed 64
if wait_for "P1+ → · period-1" 300; then ok "PS1 settles on P1+"; else fail "PS1: $(screen | sed -n 34p)"; fi
$T send-keys -t r C
if wait_for "branch done: .*pitchfork rho = 1.0057" 300; then
    ok "PS1 in rho: $(screen | grep -o 'branch done[^│]*' | sed 's/ *$//')"
else
    fail "no pitchfork: $(screen | sed -n 34p)"
fi
if screen | sed -n 3,20p | grep -q "P"; then ok "the pitchfork marked P"; else fail "no P on the branch"; fi
capture 09-ps1-pitchfork
# V: the curves' form names nu (rho is swept); nu from 0.6 to 1.0 typed; the branch's special
# points followed in nu, drawn in the plane (rho across, nu up): the pitchfork curve is
# near-vertical (rho 1.0053 to 1.0061), so its braille dots fill many rows of the plot, not one
$T send-keys -t r V
if wait_for "curves: the 2nd parameter" 10 && screen | grep -q "parameter *‹ ν ›"; then
    ok "V opens the curves' form on nu"
else
    fail "V: no form: $(screen | sed -n 34p)"
fi
$T send-keys -t r Down "0.6" Down "1.0" Enter
if wait_for "curves done: " 300; then ok "V: $(screen | grep -o 'curves done[^│]*' | sed 's/ *$//')"; else
    fail "V: the curves did not finish: $(screen | sed -n 34p)"
fi
# the plot pane's rows (between the panel and the capsule: the fields from the third to the
# one before the last; the plot's own axis line │ splits them too), braille dots counted
screen | sed -n 3,20p | awk -F'│' '{ s = ""; for (i = 3; i < NF - 1; i++) s = s $i; print s }' >"$TMPD/plane.txt"
dots=$(printf '\342[\240-\243]')
rows=$(LC_ALL=C grep -c "$dots" "$TMPD/plane.txt")
if [ "$rows" -gt 10 ]; then ok "the curves' plane: dots on $rows of 18 rows"; else fail "the curves drawn on $rows rows"; fi
if screen | sed -n 2p | grep -q "curves in (ρ, ν): .* P pitchfork" && grep -q "P" "$TMPD/plane.txt" &&
    grep -q "◆" "$TMPD/plane.txt"; then
    ok "the pitchfork curve labelled P, the parameters now marked ◆"
else
    fail "the curves' plane: no P label or no ◆: $(screen | sed -n 2p)"
fi
capture 09b-ps1-curves
# V again on the wide default range, q at once while it runs: the explorer quits promptly
$T send-keys -t r 8
$T send-keys -t r V
wait_for "curves: the 2nd parameter" 10
$T send-keys -t r Enter
sleep 1
$T send-keys -t r q
if wait_for "exit=0" 5; then ok "q quits while the curves run"; else fail "q while the curves run"; fi

# 5. at 80x24: speeds below 1x, the one-period step, log steps, /, the settings
start 80 24 C.UTF-8 --preset table2-ps2
for k in 1 2 3 4 5; do $T send-keys -t r s; done
if wait_for "▶ 1/8x" 10; then ok "s below 1x: 1/8x"; else fail "speed: $(screen | head -1)"; fi
# n pauses at the next tau = nT; n again goes exactly one period T = 2 pi/1.7 on
tau() { screen | head -1 | sed -n 's/.*τ *\([0-9.]*\).*/\1/p'; }
# until_moved T0 SECONDS: poll until the run is paused at a tau other than T0 (a loaded machine
# takes its time to get there)
until_moved() {
    i=0
    while [ "$i" -lt $(($2 * 10)) ]; do
        if screen | head -1 | grep -q paused && [ "$(tau)" != "$1" ]; then return 0; fi
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
t0=$(tau)
$T send-keys -t r n
until_moved "$t0" 20
t1=$(tau)
$T send-keys -t r n
until_moved "$t1" 20
t2=$(tau)
if screen | head -1 | grep -q paused && awk "BEGIN{T = 2 * 3.14159265358979 / 1.7; k = $t1 / T;
    exit !(k - int(k + 0.5) < 0.01 && int(k + 0.5) - k < 0.01 && $t2 - $t1 > T - 0.01 && $t2 - $t1 < T + 0.01)}"; then
    ok "n: paused at τ = $t1, n again: τ = $t2 (one period on)"
else
    fail "n: '$t1' then '$t2': $(screen | head -1)"
fi
capture 10-step-80x24
$T send-keys -t r "*" "+"
if wait_for "▸ν      1.0100" 10 && screen | grep -q "step ×10^0.1"; then ok "* log steps: nu 0.8 -> 1.01"; else
    fail "log step: $(screen | grep '▸')"
fi
$T send-keys -t r "/"
$T send-keys -t r "freq"
if wait_for "→ ω omega" 10; then ok "/ freq finds omega"; else fail "/: $(screen | tail -3 | head -1)"; fi
$T send-keys -t r Enter
if wait_for "▸ω" 10; then ok "Enter selects it"; else fail "find Enter"; fi
$T send-keys -t r m
wait_for "settings" 10 || fail "m: no form"
$T send-keys -t r Down "1e-30" Enter
if wait_for "--tol: 1e-30 is out of range" 10; then ok "settings refuse --tol 1e-30 as the command line does"; else
    fail "settings tol: $(screen | tail -3 | head -1)"
fi
capture 11-settings
$T send-keys -t r C-u "1e-9" Enter
if wait_for "settings: dop853 1e-09 (the run starts again)" 10; then ok "tol 1e-9 applied"; else
    fail "settings: $(screen | tail -3 | head -1)"
fi
# nu = 1e6: refused with the command line's own sentence (its work estimate with these run
# options: capsule tui refuses the same parameters at its start)
cli=$("$CAPSULE" tui --preset table2-ps2 --tol 1e-9 --set nu=1e6 2>&1 </dev/null | sed 's/^capsule: //')
$T send-keys -t r "/" "nu" Enter Enter "1e6" Enter
wait_for "this needs about" 10
shown=$(screen | tail -3 | head -1 | sed 's/^│ //; s/ *│$//')
case "$cli" in "$shown"*) ok "nu = 1e6 refused: $shown" ;; *) fail "nu = 1e6: '$shown' against '$cli'" ;; esac
capture 12-nu-1e6
# w keeps the preset's [sweep]
$T send-keys -t r w C-u "$TMPD/mine.ini" Enter
if wait_for "saved $TMPD/mine.ini" 10 && grep -q "^\[sweep\]" "$TMPD/mine.ini" && grep -q "^to = 5.1" "$TMPD/mine.ini"; then
    ok "w saves the [sweep] section"
else
    fail "saved preset: $(sed -n '/sweep/,$p' "$TMPD/mine.ini" 2>&1 | head -3)"
fi
$T send-keys -t r q
wait_for "exit=0" 10

# 5b. at 80x24 the sweep's legend takes two rows (capsule sweep's attractors, none cut), and
# the cursor's read-out the progress pane's title row
start 80 24 C.UTF-8 --preset table2-ps2 --speed 64
$T send-keys -t r b
wait_for "live sweep" 10 || fail "80x24 b: no form"
$T send-keys -t r Down Down Down Down Right Right
wait_for "both: up, then down" 10 || fail "80x24 sweep form"
$T send-keys -t r Enter
wait_for "1020/1020" 300 || fail "80x24 sweep: $(screen | sed -n 2p)"
legend=$(screen | sed -n 15,16p | sed 's/^[^│]*│[^│]*│ //; s/ *│$//' | tr '\n' '@' |
    sed 's/ *@$//; s/ *@/ · /')
if [ "$legend" = "↑↓ $want" ]; then ok "80x24: the legend in two rows, as capsule sweep's"; else
    fail "80x24 legend '$legend' against '↑↓ $want'"
fi
capture 12b-sweep-80x24
$T send-keys -t r c
sleep 0.3
$T send-keys -t r Right
if wait_for "ν 0.81 ↑ P1+ |μ₁|0.744 +0.03[0-9]* stuck 0%" 10; then
    ok "80x24: the cursor's read-out whole: $(screen | sed -n 15p | cut -c27-70)"
else
    fail "80x24 cursor: $(screen | sed -n 15p)"
fi
$T send-keys -t r q
wait_for "exit=0" 10

# 6. LANG=C: ASCII throughout; TERM=dumb: refused, naming capsule run
start 80 24 C --preset table2-ps2 --set nu=1.3 --speed 64
if wait_for "P1+> |mu1| 0.721" 300 && ! screen | grep -q "│"; then ok "LANG=C: $(screen | tail -3 | head -1 | cut -c1-78)"; else
    fail "LANG=C: $(screen | tail -3 | head -1)"
fi
capture 13-lang-c
$T send-keys -t r q
wait_for "exit=0" 10
$T send-keys -t r "clear; TERM=dumb $CAPSULE tui; echo exit=\$?" Enter
if wait_for "exit=1" 10 && screen | grep -q "cannot move the cursor" && screen | grep -q "capsule run"; then
    ok "TERM=dumb refused: $(screen | grep -o 'the terminal (TERM=dumb)[^.]*' | head -1)"
else
    fail "TERM=dumb: $(screen | head -4)"
fi

if [ "$fails" -gt 0 ]; then
    echo "tui_research: $fails check(s) failed"
    exit 1
fi
echo "tui_research: all checks passed"
