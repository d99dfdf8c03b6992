# The paragraphs and table rows of report.md's sections that give a number without a command
# (a section closed by a "Commands:" paragraph has its commands there).
function strip(t) {
    gsub(/`[^`]*`/, " ", t)
    return strip_refs(t, "[A-Za-zθνρμλωτπΔ′_]+[0-9]+")
}
function flush(   i) {
    if (!covered)
        for (i = 1; i <= nb; i++)
            print "no command: " substr(bad[i], 1, 150)
    nb = 0
    covered = 0
}
BEGIN { RS = "" }
/^## / { flush(); on = on || /^## Summary/; if (/^## The figures/) on = 0; model = /^## The model/ }
{
    if (!on || model || /^#/ || /^The paper/ || /^Figure:/)
        next
    if (/^Commands:/)
        covered = 1
    if (/^\|/) {
        n = split($0, row, "\n")
        for (i = 3; i <= n; i++)
            if (row[i] !~ /`capsule / && strip(row[i]) ~ /[0-9]/)
                bad[++nb] = row[i]
    } else if (!/`capsule / && !/no single command prints/ && strip($0) ~ /[0-9]/)
        bad[++nb] = $0
}
END { flush() }
