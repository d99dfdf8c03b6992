# Part of tests/report.sh, read before report_nocmd.awk and report_pairs.awk.
# t without what is not a number of ours: section names, pi/N, figure files, docs/MODEL.md
# sections, the paper's Fig./Eq./Sect./Table numbers, attractor ids, names with a digit
# (ident, the caller's class of such names followed by digits) and N-cycle / N-period.
function strip_refs(t, ident) {
    gsub(/section "[^"]*"/, " ", t)
    gsub(/π\/[0-9]+/, " ", t)
    gsub(/fig[a-z0-9-]*\.(png|svg|pdf)/, " ", t)
    gsub(/docs\/MODEL\.md [0-9.]+(-[0-9.]+)?(, [0-9.]+(-[0-9.]+)?)*/, " ", t)
    gsub(/(Figs?|Eqs?|Sects?|Tables?)\.? [0-9]+(\.[0-9]+)*[a-z]?((-| and |, )[0-9]+[a-z]?)*/, " ", t)
    gsub(/(PS|P)[0-9]+[+s−-]?/, " ", t)
    gsub(ident, " ", t)
    gsub(/[0-9]+-(cycle|period)/, " ", t)
    return t
}
