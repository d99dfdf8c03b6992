# For each group of quoted commands in report.md's prose (`capsule ...`, several joined by
# ", " or "; "), the numbers of the text before it (since the paragraph's start or the group
# before) and the commands: "N1 N2 ...<TAB>CMD1<TAB>CMD2".
function strip(t) {
    t = strip_refs(t, "[A-Za-zθνρμλωτπΔ′_|]+[0-9]+")
    gsub(/−/, "-", t)
    return t
}
function numbers(t,   out, m) {
    t = strip(t)
    out = ""
    while (match(t, /-?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?/)) {
        m = substr(t, RSTART, RLENGTH)
        if (substr(t, RSTART + RLENGTH, 1) != "%" && substr(t, RSTART - 1, 1) != "[" &&
            substr(t, RSTART - 1, 1) != "x")
            out = out " " m
        t = substr(t, RSTART + RLENGTH)
    }
    return out
}
BEGIN { RS = "" }
/^## / { on = on || /^## Summary/; if (/^## The figures/) on = 0 }
{
    if (!on || /^#/ || /^The paper/ || /^\|/)
        next
    t = $0
    gsub(/\n/, " ", t)
    while (match(t, /`capsule [^`]*`/)) {
        pre = substr(t, 1, RSTART - 1)
        cmds = ""
        while (match(t, /^[^`]*`capsule [^`]*`/) && (cmds == "" || RSTART == 1)) {
            seg = substr(t, 1, RLENGTH)
            if (cmds != "" && seg !~ /^[,;] (and )?`/ && seg !~ /^ and `/)
                break
            c = seg
            sub(/^[^`]*`capsule /, "", c)
            sub(/`$/, "", c)
            cmds = cmds "\t" c
            t = substr(t, RLENGTH + 1)
        }
        n = numbers(pre)
        if (n != "")
            print substr(n, 2) cmds
    }
}
