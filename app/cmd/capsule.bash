# bash completion for capsule(1). Installed as share/bash-completion/completions/capsule.
#
# The candidates come from the binary itself (the hidden `capsule complete WORD...`, which reads
# the command and option tables), so they follow the program and cannot drift: subcommands,
# each command's options, parameter names after --set, preset names after --preset, figure
# kinds, choice values; files and directories where an option takes a FILE or a DIR.
#
# capsule complete prints a first line "words", "files" or "dirs", then whole words
# ("--locate=dense", "rho="); readline replaces only the part after the last '=' or ':' of the
# word, so that part is cut from each candidate here.

_capsule()
{
    local line=${COMP_LINE:0:COMP_POINT}
    local -a words
    read -r -a words <<<"$line"
    # the word being completed: empty after a blank
    [[ -z $line || $line == *[[:space:]] ]] && words+=("")
    ((${#words[@]} >= 2)) || return 0
    local cur=${words[${#words[@]} - 1]}

    # the capsule that is being typed (build/capsule, ~/bin/capsule), else the one on PATH
    local exe=${words[0]/#\~/$HOME}
    [[ $exe == */* && -x $exe ]] || exe=capsule
    local out
    out=$(command "$exe" complete "${words[@]:1}" 2>/dev/null) || return 0

    local -a lines
    mapfile -t lines <<<"$out"
    local mode=${lines[0]}

    # what readline replaces: the word after its last '=' or ':' (when those break words)
    local breaks=${COMP_WORDBREAKS//[^=:]/} pre=""
    [[ -n $breaks && $cur == *[$breaks]* ]] && pre=${cur%"${cur##*[$breaks]}"}

    COMPREPLY=()
    local c nospace=""
    for c in "${lines[@]:1}"; do
        [[ -n $c ]] || continue
        COMPREPLY+=("${c#"$pre"}")
        [[ $c == *[=:] ]] && nospace=1
    done
    if [[ $mode == files || $mode == dirs ]]; then
        local -a names
        local opt=-f
        [[ $mode == dirs ]] && opt=-d
        mapfile -t names < <(compgen "$opt" -- "${cur#"$pre"}")
        COMPREPLY+=("${names[@]}")
        compopt -o filenames 2>/dev/null
    fi
    [[ -n $nospace ]] && compopt -o nospace 2>/dev/null
    return 0
}
complete -F _capsule capsule
