#!/bin/sh
# Every citation in the repository resolves: each "docs/MODEL.md N" (also "docs/MODEL.md
# section N" and lists "docs/MODEL.md 2, 2.3") names a section heading of docs/MODEL.md, no
# file cites the model document without its path ("MODEL.md 5"), and every file path a
# comment, document, preset or message cites (core/x.c, app/cli/y.h, tests/z.sh, docs/...,
# presets/..., scripts/..., render/..., fuzz/...: a name with an extension, not a glob such as
# core/continue*.c) exists in the tree. The files read are git's (tracked and new), else
# every file under the tree but build output. Prints each bad citation with its file and fails.
# Then checks that the checks fail on a planted bad citation of each kind.
cd "$(dirname "$0")/.." || exit 1
ROOT=$(pwd)
DOC=docs/MODEL.md
[ -f "$DOC" ] || { echo "citations: $DOC missing"; exit 1; }

files() {
    if git -C "$ROOT" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git -C "$ROOT" ls-files --cached --others --exclude-standard
    else
        find . -type f ! -path './.git/*' ! -path './build*' | sed 's|^\./||'
    fi | grep -v '^tests/citations\.sh$'
}

# The section numbers of a model document: "## 5. Conventions" gives 5, "### 5.1 ..." 5.1.
sections() {
    grep -E '^#{2,4} [0-9]+(\.[0-9]+)*\.? ' "$1" | sed -E 's/^#+ ([0-9.]*[0-9]).*/\1/'
}

# "file:match" for pattern $1 in the files named on stdin (binary files skipped).
matches() {
    tr '\n' '\0' | xargs -0 grep -HIoE "$1" 2>/dev/null
}

# "file:number" for every section cited in the files on stdin.
cited_sections() {
    matches 'docs/MODEL\.md (section )?[0-9]+(\.[0-9]+)*(, [0-9]+(\.[0-9]+)*)*' | awk '{
        i = index($0, ":"); f = substr($0, 1, i - 1); t = substr($0, i + 1)
        sub(/^docs\/MODEL\.md (section )?/, "", t)
        n = split(t, a, ", ")
        for (k = 1; k <= n; k++) print f ":" a[k]
    }'
}

# "file:text" for every citation of MODEL.md without its directory.
bare_citations() {
    matches '(^|[^A-Za-z0-9_./-])MODEL\.md'
}

# "file:path" for every path of the tree's folders cited in the files on stdin.
cited_paths() {
    matches '(^|[^A-Za-z0-9_./$~-])(app|core|render|tests|docs|presets|scripts|fuzz)/[A-Za-z0-9_./-]*\.(c|h|sh|md|ini|py|ode|supp|bash|txt|json|csv)([^A-Za-z0-9_*<]|$)' |
        awk '{
            i = index($0, ":"); f = substr($0, 1, i - 1); t = substr($0, i + 1)
            sub(/^[^a-z]/, "", t); sub(/[^A-Za-z0-9]$/, "", t)
            print f ":" t
        }'
}

# Check the files on stdin against the document $1 and the tree in $2; prints what is wrong.
check() {
    doc=$1
    tree=$2
    list=$(cat)
    secs=" $(sections "$doc" | tr '\n' ' ') "
    printf '%s\n' "$list" | cited_sections | while IFS= read -r c; do
        n=${c##*:}
        case "$secs" in
        *" $n "*) ;;
        *) echo "citations: ${c%:*} cites docs/MODEL.md $n, which has no section $n" ;;
        esac
    done
    printf '%s\n' "$list" | bare_citations | while IFS= read -r c; do
        echo "citations: ${c%%:*} cites the model document without its path: '${c#*:}'"
    done
    printf '%s\n' "$list" | cited_paths | while IFS= read -r c; do
        p=${c#*:}
        [ -e "$tree/$p" ] || echo "citations: ${c%%:*} cites $p, which is not in the tree"
    done
}

bad=$(files | check "$DOC" "$ROOT")
if [ -n "$bad" ]; then
    printf '%s\n' "$bad"
    exit 1
fi
n=$(files | cited_sections | wc -l)
m=$(files | cited_paths | wc -l)
echo "citations: $n section citations and $m path citations resolve"

# The checks can fail: a planted file with one bad citation of each kind, in a copy of the tree
# that has only the document.
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/docs" "$tmp/core"
cp "$DOC" "$tmp/docs/MODEL.md"
cat >"$tmp/core/planted.c" <<'EOF'
/* the slip (docs/MODEL.md 2.1), a lost section (docs/MODEL.md 9.9), listed (docs/MODEL.md 2, 99),
 * a bare one (see MODEL.md 5), a file that exists (core/planted.c), one that does not
 * (tests/test_nowhere.c), and a glob, which is not a file (core/continue*.c). */
EOF
got=$(cd "$tmp" && echo core/planted.c | check docs/MODEL.md "$tmp")
want="citations: core/planted.c cites docs/MODEL.md 9.9, which has no section 9.9
citations: core/planted.c cites docs/MODEL.md 99, which has no section 99
citations: core/planted.c cites the model document without its path: ' MODEL.md'
citations: core/planted.c cites tests/test_nowhere.c, which is not in the tree"
if [ "$got" != "$want" ]; then
    echo "citations: the checks did not catch the planted citations as expected; got:"
    printf '%s\n' "$got"
    exit 1
fi
echo "citations: the planted bad citations are caught"
