#!/bin/sh
# The layering of the tree, checked on every build (make runs this before it calls the build
# done): each layer may use only itself and the layers below it.
#
#     scripts/layers.sh BUILD CC LDFLAGS LIBS LAYER:DIR:BELOW ...
#
# (LAYER a name, DIR its folder, BELOW the layers under it joined by '+'.)
# 1. Includes: a quoted include names a header by its file name alone (no "../render/plot.h",
#    which the compiler would resolve beside the file whatever the include path), and that
#    header lies in the layer's folder or a folder below it. Angle includes of the libraries
#    belong to one layer each: <curses.h> to app/tui, <mpi.h> to app/mpi, <ini.h> to
#    app/preset, cairo and GL to render (and the explorer's export); core includes only the C
#    standard library.
# 2. Links: each layer's archive is linked whole into a program with only the archives below it
#    (and the system libraries), so a call from a lower layer to a higher one is an undefined
#    reference and fails the build.
set -u
BUILD=$1 CC=$2 LDF=$3 LIBS=$4
shift 4
fail=0
bad() {
    echo "layers: $*" >&2
    fail=1
}
std_c="assert complex ctype errno fenv float inttypes iso646 limits locale math setjmp signal
stdalign stdarg stdatomic stdbool stddef stdint stdio stdlib stdnoreturn string tgmath threads
time uchar wchar wctype"

dir_of() { # the folder of layer $1 among the arguments
    for spec in $ALL; do
        case $spec in "$1":*) spec=${spec#*:} && echo "${spec%%:*}" && return ;; esac
    done
}
ALL="$*"
for spec in "$@"; do
    layer=${spec%%:*}
    rest=${spec#*:}
    dir=${rest%%:*}
    below=$(echo "${rest#*:}" | tr '+' ' ')
    dirs=$dir
    for b in $below; do dirs="$dirs $(dir_of "$b")"; done
    for f in "$dir"/*.c "$dir"/*.h; do
        [ -f "$f" ] || continue
        # quoted includes: a bare file name found in an allowed folder
        grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" | while IFS= read -r line; do
            h=$(echo "$line" | sed 's/.*include[[:space:]]*"\([^"]*\)".*/\1/')
            n=${line%%:*}
            case $h in
            */*) echo "layers: $f:$n: #include \"$h\": name the header alone, the include path finds it" >&2
                echo x >>"$BUILD/layers.bad" ;;
            *)
                found=0
                for d in $dirs; do [ -f "$d/$h" ] && found=1; done
                # the build's own generated headers (build/version.h)
                [ -f "$BUILD/$h" ] && found=1
                if [ $found = 0 ]; then
                    echo "layers: $f:$n: #include \"$h\" is not in $layer's folder or a layer below it ($dirs)" >&2
                    echo x >>"$BUILD/layers.bad"
                fi ;;
            esac
        done
        # angle includes of the libraries, each in its own layer
        for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*<\([^>]*\)>.*/\1/p' "$f"); do
            base=${h%.h}
            case $layer in
            core)
                case " $(echo $std_c) " in *" $base "*) ;; *) bad "$f: core includes <$h>: core uses the C standard library only" ;; esac ;;
            *)
                case $h in
                curses.h | ncurses*.h | ncursesw/* | term.h) [ "$layer" = tui ] || bad "$f: <$h> belongs to app/tui alone" ;;
                mpi.h) bad "$f: <mpi.h> belongs to app/mpi alone" ;;
                ini.h) [ "$layer" = preset ] || bad "$f: <ini.h> belongs to app/preset alone" ;;
                cairo*.h | GL/*) [ "$layer" = render ] || [ "$layer" = tui ] || bad "$f: <$h> belongs to render (draw through render's headers)" ;;
                esac ;;
            esac
        done
    done
done
if [ -f "$BUILD/layers.bad" ]; then
    rm -f "$BUILD/layers.bad"
    fail=1
fi

# links: each archive whole, over the archives below it only
mkdir -p "$BUILD/layers"
printf 'int main(void) { return 0; }\n' >"$BUILD/layers/stub.c"
"$CC" -c -o "$BUILD/layers/stub.o" "$BUILD/layers/stub.c" || exit 1
for spec in "$@"; do
    layer=${spec%%:*}
    below=$(echo "${spec#*:*:}" | tr '+' ' ')
    libs=""
    for b in $below; do libs="$libs $BUILD/lib$b.a"; done
    # shellcheck disable=SC2086
    if ! out=$("$CC" $LDF -o "$BUILD/layers/$layer" "$BUILD/layers/stub.o" -Wl,--whole-archive \
        "$BUILD/lib$layer.a" -Wl,--no-whole-archive $libs $LIBS 2>&1); then
        echo "$out" | grep -E 'undefined reference' | sed 's/^[^:]*: //' | sort -u | head -20 >&2
        bad "lib$layer.a calls outside itself and the layers below it (${below:-none}): a lower layer may not call a higher one"
    fi
    rm -f "$BUILD/layers/$layer"
done
exit $fail
