# Part of tests/report.sh.
# The numbers of want (space-separated) that no number of the input gives to their precision
# (a number written with k decimals within half a unit of its last digit), printed.
function tol(w,   m, e, d) {
    e = 0
    if (match(w, /e[-+]?[0-9]+$/)) {
        e = substr(w, RSTART + 1) + 0
        w = substr(w, 1, RSTART - 1)
    }
    d = index(w, ".") ? length(w) - index(w, ".") : 0
    return 0.5 * 10 ^ (e - d) * (1 + 1e-9)
}
BEGIN { nw = split(want, W, " ") }
{
    t = $0
    gsub(/−/, "-", t)
    gsub(/[=:,;()\[\]]/, " ", t)
    n = split(t, F, /[ \t]+/)
    for (i = 1; i <= n; i++)
        if (F[i] ~ /^[-+]?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/)
            have[++nh] = F[i] + 0
}
END {
    for (k = 1; k <= nw; k++) {
        ok = 0
        tw = tol(W[k])
        for (i = 1; i <= nh && !ok; i++)
            ok = (have[i] - W[k] <= tw && W[k] - have[i] <= tw)
        if (!ok)
            printf "%s ", W[k]
    }
}
