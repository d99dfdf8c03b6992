#!/bin/sh
# No function outside tests is over 150 lines (issue 21): a function's body is the lines from
# its opening brace in column 0 to the closing one, as the committed .clang-format lays them
# out. A planted 151-line function is caught, so that the check itself is checked.
cd "$(dirname "$0")/.."
limit=150
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
long() {
    awk -v limit=$limit '
        /^\{/ { start = FNR; name = prev }
        /^\}/ && start { n = FNR - start + 1; if (n > limit) { print FILENAME ":" start ": " n " lines: " name; bad = 1 } start = 0 }
        { if ($0 !~ /^[ \t]*$/) prev = $0 }
        END { exit bad }' "$@"
}
fail=0
files=$(git ls-files '*.c' | grep -v '^tests/')
long $files >"$tmp/out" || {
    cat "$tmp/out"
    fail=1
}
{
    echo "static int planted(void)"
    echo "{"
    i=0
    while [ $i -lt 149 ]; do
        echo "    (void)0;"
        i=$((i + 1))
    done
    echo "}"
} >"$tmp/planted.c"
if long "$tmp/planted.c" >/dev/null; then
    echo "funclen: a planted 151-line function is not caught"
    fail=1
fi
[ $fail -eq 0 ] && echo "funclen: no function over $limit lines in $(echo $files | wc -w) files"
exit $fail
