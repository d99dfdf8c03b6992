/*
 * Landing on the attractor by Newton's method instead of waiting for the stroboscopic map to
 * contract (docs/MODEL.md 5). A run whose convergence detector (converge.h) sees its Poincare
 * points approach a K-cycle hands the last points it integrated to landing_try. Newton's method
 * on the K-period map (floquet.h), from the newest point, evaluates the map and its monodromy
 * M at the run's own tolerance while its steps are long, then once at a finer tolerance (the
 * one the caller records the cycle at); that last step gives the orbit's point y*. The orbit
 * is the one the run is going to only if
 *
 *   - Newton's steps shrank as they do near a regular fixed point (each under LANDING_SHRINK
 *     of the one before, the last under `near`), and y* is stable (every |multiplier| < 1);
 *   - the run's own points follow the linearisation about y*: with delta_j = P_{n-jK} - y*
 *     over the reduced state, every delta_{j-1} is M delta_j to eta |delta_j| plus the
 *     integration's noise, with eta = min(LANDING_LINEAR, (1 - |mu_1|)/2) (LANDING_LINEAR alone
 *     over a history along which M pulls by |mu_1|^J <= 1/2), and delta_0 is M^J delta_J over
 *     the whole history to min(LANDING_LINEAR, (1 - |mu_1|^J)/2): a run heading anywhere else
 *     does not shrink its distance to y* by the factors M predicts, and within that margin
 *     the map contracts at every step;
 *   - the newest point is no farther from y* than LANDING_FAR times the detector's own
 *     estimate of its distance to the cycle it approaches.
 *
 * The caller then checks that one plain pass of K periods from y* returns to it (analysis.c).
 * Pure computation; the only allocation is Newton's sim.
 */
#ifndef CAPSULE_LANDING_H
#define CAPSULE_LANDING_H

#include "params.h"
#include "sim.h"

/* the longest cycle, and the points of the run's history looked at (two cycles of it and more) */
#define LANDING_MAX_K   32
#define LANDING_HISTORY 72
#define LANDING_LINEAR  0.2
/* points farther than this from y* (max norm over the reduced state) are not compared */
#define LANDING_NEAR        5e-2
#define LANDING_FAR         8.0
#define LANDING_SHRINK      0.5
#define LANDING_TOL_FLOOR   1e-14
#define LANDING_EXACT       1e-9
#define LANDING_EXACT_STEPS 3

/* Why an orbit was declined (or LANDING_OK). */
enum landing_verdict {
    LANDING_OK = 0,
    LANDING_NEWTON,   /* Newton's method did not converge in its steps */
    LANDING_UNSTABLE, /* the orbit found is not stable */
    LANDING_AWAY,     /* the run's points do not follow the linearisation about it */
    LANDING_FARAWAY,  /* the run's point is farther from it than the detector's estimate */
    LANDING_STOPPED   /* the caller's cancel hook stopped Newton's runs */
};

typedef struct landing_config {
    int K;               /* the cycle the detector sees, 1..32 */
    double tau0;         /* the section of the newest point (nT): Newton's runs start there, at
                          * its X, so that the caller's plain pass from y* at fine_tol takes the
                          * steps of Newton's last evaluation and y* is that pass's fixed point */
    double residual;     /* the detector's distance of the newest point to that cycle (HUGE_VAL:
                          * none, a warm start's) */
    const double *guess; /* Newton's start (theta, theta', X') in guess[0, 1, 3], or NULL: the
                          * newest point (a warm start: the point its orbit is predicted at) */
    double near;         /* Newton's step (max norm) from which one more evaluation lands */
    double fine_tol;     /* the tolerance of that last evaluation (and of the caller's pass), */
    double drift_tol;    /* or smaller: the drift measured times drift_tol, floored at drift_abs */
    double drift_abs;    /* (and at LANDING_TOL_FLOOR), where a small drift needs it; where the
                          * floor rules, events are located to that tolerance too and a fine
                          * step above LANDING_EXACT is followed by another chord step (up to
                          * LANDING_EXACT_STEPS fine evaluations) */
    double noise;        /* distances below this are the integration's noise (absolute) */
    int max_iter;        /* Newton's map evaluations, the last one included */
    double shrink;       /* each Newton step under this times the one before (0: LANDING_SHRINK;
                          * a slow approach's near-singular I - M shrinks them by about 2/3) */
    sim_options opt;     /* Newton's integration, at the run's tolerance but for the last */
    int (*cancel)(void *user); /* asked after every step (NULL: never) */
    void *cancel_user;
} landing_config;

typedef struct landing_result {
    int verdict;                 /* enum landing_verdict */
    int status;                  /* Newton's status: CAP_OK, CAP_NOCONV or CAP_CANCELLED */
    int period;                  /* K (the caller's pass finds a shorter least period) */
    double y[4];                 /* its point (theta, theta', X, X'), X the run's */
    double residual;             /* max |P(z) - z| at the last point z evaluated */
    double drift;                /* X gained per period over that evaluation (l per period) */
    double tol, event_tol;       /* the tolerances of that evaluation (sim_options) */
    double re[3], im[3], mod[3]; /* multipliers of the K-period map, largest |mu| first, */
    double m_off;                /* of its monodromy taken this far (max norm) from y* */
    int stable;
    int iterations, evaluations; /* Newton's steps at the run's tolerance, map evaluations */
    long evals;                  /* their right-hand-side evaluations */
    double distance;             /* max-norm distance of the run's newest point to y* */
    double linear;               /* worst error of the linear prediction, relative */
} landing_result;

/* The distance of y to ys over the reduced state (theta, theta', X'), max norm: the one
 * LANDING_NEAR bounds. */
double landing_distance(const double y[4], const double ys[4]);

/* The name of a verdict ("ok", "newton", "unstable", "away", "faraway", "stopped"). */
const char *landing_verdict_name(int verdict);

/*
 * Try to land: hist[0..n-1] are the run's Poincare points at consecutive tau = mT, the newest
 * last (n >= 2K + 1 needed; only the last LANDING_HISTORY are read). Fills out; returns its
 * verdict.
 */
int landing_try(const capsule_params *p, const landing_config *c, const double (*hist)[4], int n,
                landing_result *out);

#endif
