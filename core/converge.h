/*
 * When has a run settled? The stroboscopic (Poincare) points P_n = (theta, theta', X') at
 * tau = nT are pushed one by one; for each cycle length K = 1..kmax the detector keeps the
 * distances d_n(K) = |P_n - P_{n-K}| (each component scaled by 1 + |P_n|, the largest one
 * counts). Over the last three windows of W >= 4 periods (W a multiple of K) it estimates the
 * contraction per cycle q from the ratios of the windows' largest d (the larger of the two
 * ratios, to the power K/W: one sudden drop is not a geometric approach), and the
 * distance of P_n to the K-cycle it approaches as the geometric tail
 *
 *     residual = dmax q / (1 - q)          (docs/MODEL.md 5: the map contracts onto the cycle)
 *
 * The run has converged to a K-cycle once that residual is below the tolerance (the smallest
 * such K is reported). Pure computation, no allocation: the state lives in the struct.
 */
#ifndef CAPSULE_CONVERGE_H
#define CAPSULE_CONVERGE_H

#define CONVERGE_MAX_K 32
/* three windows of W = K ceil(4/K) <= max(K, 6) periods */
#define CONVERGE_RING (3 * CONVERGE_MAX_K)

typedef struct converge {
    double tol; /* residual to reach */
    int kmax;   /* longest cycle looked for, 1..CONVERGE_MAX_K */
    long n;     /* points pushed */
    double p[CONVERGE_MAX_K + 1][3];
    double d[CONVERGE_MAX_K + 1][CONVERGE_RING]; /* d_n(K) at n mod 3W */
    /* after each push: the best estimate so far */
    int cycle;       /* K of the converged cycle, 0 while not converged */
    int contracting; /* some K contracts (q < 1): waiting longer helps */
    double residual; /* estimated distance to the cycle (converged K, else the best K); NaN
                      * before any estimate */
    double q;        /* its contraction per cycle */
    int best_k;      /* the K those two describe */
    /* each K's own estimate after the last push (HUGE_VAL when it has none or does not
     * contract), as above */
    double res_k[CONVERGE_MAX_K + 1], q_k[CONVERGE_MAX_K + 1];
} converge;

/* A detector for cycles of length 1..kmax (clamped to CONVERGE_MAX_K) to residual tol. */
void converge_init(converge *c, double tol, int kmax);
/* Push the next Poincare point y = (theta, theta', X, X') (X is ignored: it drifts). Returns
 * the converged cycle length K, or 0. */
int converge_push(converge *c, const double y[4]);
/* The smallest K whose own residual is at most r, or (divisors) a divisor of it that
 * contracts with a residual up to CONVERGE_DIVISOR r (0: none). A cycle approached slowly is best_k
 * = a multiple of it (a longer cycle's residual is smaller); this is the cycle itself. The
 * 1-cycle's residual here is estimated from the CONVERGE_EARLY_N-th point on, before its
 * three windows, when under CONVERGE_EARLY (for landing, landing.h, alone). */
#define CONVERGE_DIVISOR 10.0
#define CONVERGE_EARLY   1e-2
#define CONVERGE_EARLY_N 5
int converge_smallest(const converge *c, double r, int divisors);
/* Periods still needed, by the estimate, to bring the residual to tol (0 when converged; a
 * huge value when nothing contracts). */
double converge_eta(const converge *c);
/* The same to bring the residual to r instead (0 when already below it). */
double converge_eta_to(const converge *c, double r);

#endif
