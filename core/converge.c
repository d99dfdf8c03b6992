/*
 * The convergence detector of converge.h. Each push costs O(kmax^2) comparisons at most (the
 * window maxima are recomputed from the rings), small against the period of integration that
 * produced the point. The window W is at least 4 periods so that a 1-cycle approached along a
 * spiral (complex multipliers, d oscillating) is judged over more than one turn.
 */
#include "converge.h"

#include <math.h>
#include <string.h>

/* W: K for K >= 4, else the multiple of K that reaches 4 (4, 4, 6): W/K is 1, 2 or 4 */
static int window(int k)
{
    return k * ((4 + k - 1) / k);
}

void converge_init(converge *c, double tol, int kmax)
{
    memset(c, 0, sizeof *c);
    c->tol = tol;
    c->kmax = kmax < 1 ? 1 : kmax > CONVERGE_MAX_K ? CONVERGE_MAX_K : kmax;
    c->residual = NAN;
    c->q = NAN;
}

static double dist(const double *a, const double *b)
{
    double m = 0;
    for (int i = 0; i < 3; i++) {
        double e = fabs(a[i] - b[i]) / (1.0 + fabs(a[i]));
        if (e > m || isnan(e))
            m = e;
    }
    return m;
}

/* Before its three windows, the 1-cycle's own estimate from its last three distances alone
 * (the slower of the two ratios), kept in res_k[1] and q_k[1] only when under CONVERGE_EARLY:
 * a landing may be tried on it (landing.h checks what it finds), nothing else reads it. */
static void early(converge *c, long n, int len)
{
    const double *d = c->d[1];
    double a = d[n % len], b = d[(n - 1) % len], e = d[(n - 2) % len];
    double q = fmax(b > 0 ? a / b : HUGE_VAL, e > 0 ? b / e : HUGE_VAL);
    if (q < 1 && a * q / (1 - q) <= CONVERGE_EARLY) {
        c->res_k[1] = a * q / (1 - q);
        c->q_k[1] = q;
    }
}

int converge_push(converge *c, const double y[4])
{
    const int ring = c->kmax + 1;
    double *pn = c->p[c->n % ring];
    pn[0] = y[0];
    pn[1] = y[1];
    pn[2] = y[3];
    long n = c->n++;
    c->cycle = 0;
    c->contracting = 0;
    c->best_k = 0;
    c->residual = NAN;
    c->q = NAN;
    double best = HUGE_VAL, rc = 0, qc = 0;
    for (int k = 1; k <= c->kmax; k++)
        c->res_k[k] = c->q_k[k] = HUGE_VAL;
    for (int k = 1; k <= c->kmax && k <= n; k++) {
        int w = window(k), len = 3 * w;
        double dk = dist(pn, c->p[(n - k) % ring]);
        c->d[k][n % len] = dk;
        if (n < k + len - 1) { /* d_n(K) exists from n = K on: three windows are needed */
            if (k == 1 && n >= CONVERGE_EARLY_N)
                early(c, n, len);
            continue;
        }
        double now = 0, before = 0, before2 = 0;
        const double *dk3 = c->d[k];
        /* the three windows end at n, n - W and n - 2W: walk the ring back without a modulo
         * per element */
        int i0 = (int)(n % len), i1 = i0 - w, i2 = i0 - 2 * w;
        i1 += i1 < 0 ? len : 0;
        i2 += i2 < 0 ? len : 0;
        for (int j = 0; j < w; j++) {
            double a = dk3[i0], b = dk3[i1], e = dk3[i2];
            now = a > now || isnan(a) ? a : now;
            before = b > before || isnan(b) ? b : before;
            before2 = e > before2 || isnan(e) ? e : before2;
            i0 = i0 ? i0 - 1 : len - 1;
            i1 = i1 ? i1 - 1 : len - 1;
            i2 = i2 ? i2 - 1 : len - 1;
        }
        /* the slower of the last two contractions: a sequence that only just fell near a
         * cycle (before2 large, before small) is not yet taken for a geometric approach */
        double q1 = before > 0 ? now / before : now > 0 ? HUGE_VAL : 0.0;
        double q2 = before2 > 0 ? before / before2 : before > 0 ? HUGE_VAL : 0.0;
        double q = q1 > q2 ? q1 : q2;
        /* per cycle: the K/W-th power, W/K = 1, 2 or 4 (window()) */
        if (w == 2 * k)
            q = sqrt(q);
        else if (w == 4 * k)
            q = sqrt(sqrt(q));
        double r = q < 1 ? now * q / (1 - q) : HUGE_VAL;
        if (now == 0)
            r = 0;
        if (q < 1)
            c->contracting = 1;
        c->res_k[k] = r;
        c->q_k[k] = q;
        if (r < best || c->best_k == 0) {
            best = r;
            c->best_k = k;
            c->q = q;
            c->residual = r;
        }
        if (!c->cycle && r <= c->tol) {
            c->cycle = k;
            rc = r;
            qc = q;
        }
    }
    if (c->cycle) { /* the converged cycle's own numbers, not a longer one's */
        c->best_k = c->cycle;
        c->residual = rc;
        c->q = qc;
    }
    return c->cycle;
}

int converge_smallest(const converge *c, double r, int divisors)
{
    for (int k = 1; k <= c->kmax; k++) {
        if (!(c->res_k[k] <= r && c->q_k[k] < 1))
            continue;
        /* a divisor of it that contracts too, if its residual is not far above: a longer
         * cycle's estimate is smaller by its contraction, and its cycle costs more */
        for (int d = 1; divisors && d < k; d++)
            if (k % d == 0 && c->q_k[d] < 1 && c->res_k[d] <= CONVERGE_DIVISOR * r)
                return d;
        return k;
    }
    return 0;
}

double converge_eta(const converge *c)
{
    if (c->cycle)
        return 0;
    return converge_eta_to(c, c->tol);
}

double converge_eta_to(const converge *c, double r)
{
    if (!(c->q < 1) || !(c->residual > 0) || !(c->residual < HUGE_VAL))
        return HUGE_VAL;
    if (c->residual <= r)
        return 0;
    if (c->q <= 0)
        return c->best_k;
    return c->best_k * log(r / c->residual) / log(c->q);
}
