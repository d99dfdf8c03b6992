# The frame of the robustness scripts (tests/robust.sh, tests/robust2.sh), sourced before they
# start: the binary as an absolute path, the shipped presets, a scratch directory (removed at
# the end) as the current one and as the user's data directory, the counts and expect().
# Set TEST (the name messages start with) and LIMIT (seconds a case may take) first.
CAPSULE=${CAPSULE:-build/capsule}
case "$CAPSULE" in /*) ;; *) CAPSULE="$PWD/$CAPSULE" ;; esac
export CAPSULE_PRESET_DIR="$PWD/presets"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_DATA_HOME="$tmp/xdg"
cd "$tmp" || exit 1
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "$TEST: $*"; fail=$((fail + 1)); }
short="--transient 1 --periods 2"

# expect NAME STATUS 'TEXT IN STDERR' ARGS...: run with a LIMIT s limit (a hang fails)
expect() {
    name=$1
    want=$2
    text=$3
    shift 3
    timeout "$LIMIT" "$CAPSULE" "$@" >"$name.out" 2>"$name.err" </dev/null
    got=$?
    if [ "$got" != "$want" ]; then
        bad "$name: exit $got, expected $want: $(head -c 300 "$name.err")"
    elif [ -n "$text" ] && ! grep -qF -- "$text" "$name.err"; then
        bad "$name: stderr lacks '$text': $(head -c 300 "$name.err")"
    else
        ok
    fi
}
