#!/bin/sh
# Run every test: the cmocka unit-test binaries in BUILD/tests, then every tests/*.sh script
# (golden CLI tests, the terminal end-to-end test). Prints "N passed, N failed" and fails if any did.
BUILD=${1:-build}
pass=0
fail=0
failed=""
for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    case "$t" in *.o|*.d) continue ;; esac
    echo "== $t"
    if "$t"; then pass=$((pass + 1)); else fail=$((fail + 1)); failed="$failed $t"; fi
done
for s in tests/*.sh; do
    [ -f "$s" ] || continue
    echo "== $s"
    if CAPSULE="$BUILD/capsule" sh "$s"; then pass=$((pass + 1)); else fail=$((fail + 1)); failed="$failed $s"; fi
done
echo
[ -n "$failed" ] && echo "failed:$failed"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
