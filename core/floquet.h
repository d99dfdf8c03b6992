/*
 * Periodic orbits and their Floquet multipliers (docs/MODEL.md 5.1). The K-period stroboscopic map
 * P: y(0) -> y(K T) of the reduced state y = (theta, theta', X') (X never enters the dynamics:
 * translation invariance) is solved for a fixed point by Newton's method, the monodromy matrix
 * M = dP/dy from the variational flow (sim.h) being the Jacobian; M's eigenvalues are the
 * multipliers. Exact friction only.
 */
#ifndef CAPSULE_FLOQUET_H
#define CAPSULE_FLOQUET_H

#include "params.h"
#include "sim.h"

#define FLOQUET_MAX_EVENTS 64

/* What the leading multiplier (largest modulus) is, and what its crossing of the unit circle
 * would bring: a fold or symmetry breaking (real positive), a period doubling (real
 * negative), a torus, Neimark-Sacker (complex pair). */
enum floquet_kind { FLOQUET_REAL_POS = 0, FLOQUET_REAL_NEG = 1, FLOQUET_COMPLEX = 2 };

typedef struct floquet_config {
    int period;      /* K >= 1: a fixed point of the K-period map */
    int transient;   /* periods run from the initial state before Newton (when no y0) */
    int max_iter;    /* Newton iterations per attempt (default 20) */
    double ftol;     /* converged when max |P(y) - y| <= ftol (default 1e-10) */
    int restarts;    /* when Newton stalls: iterate the map 20 K periods and try again (3) */
    sim_options opt; /* the integration (the variational flow is switched on) */
    /* asked after every step: non-zero stops the solve with CAP_CANCELLED (NULL: never) */
    int (*cancel)(void *user);
    void *cancel_user;
} floquet_config;

/* Defaults: K = 1, 100 transient periods, 20 iterations, ftol 1e-10, 3 restarts, default
 * sim options. */
void floquet_config_default(floquet_config *c);

/* A switch during one pass along the orbit: tau from the section, from and to phases. */
typedef struct floquet_event {
    double tau;
    int from, to;
} floquet_event;

typedef struct floquet_result {
    int status;      /* CAP_OK, CAP_NOCONV, CAP_EINVAL (friction = sign) or a run's status */
    int period;      /* the orbit's least period, a divisor of c->period (M, the multipliers and
                      * the events are those of this many periods) */
    int iterations;  /* Newton steps taken, all attempts */
    int restarts;    /* fallbacks used */
    double orbit[4]; /* (theta, theta', X, X') at tau = 0 mod T on the orbit */
    double residual; /* max |P(y) - y| over the reduced state at the last point tried */
    double M[9];     /* monodromy matrix, row-major over (theta, theta', X') */
    double re[3], im[3], mod[3];          /* multipliers, largest modulus first */
    int stable;                           /* every |multiplier| < 1 */
    int kind;                             /* enum floquet_kind of the leading multiplier */
    int start_phase;                      /* phase at the section */
    int nevents;                          /* switches in one pass of K periods ... */
    floquet_event ev[FLOQUET_MAX_EVENTS]; /* ... the first FLOQUET_MAX_EVENTS of them */
    int tangent_status; /* CAP_GRAZING when the orbit meets a switching surface tangentially or
                         * ends a slip on the band's edge: M is one-sided there */
    double tangent_tau;
    double progression; /* (X(K T) - X(0)) / K, l per period */
} floquet_result;

/*
 * Find the K-periodic orbit from y0 (the state at a section tau = nT), or when y0 is NULL from
 * the state after c->transient periods from the parameters' initial state, and its
 * multipliers. A fixed point of the K-period map may have a smaller period d | K (the map over
 * d periods returns to it within 10 ftol): then out->period = d and M is the d-period one.
 * Returns out->status; with CAP_NOCONV, out->orbit is the last point tried and holds no orbit
 * (nor do the multipliers).
 */
int floquet_solve(const capsule_params *p, const floquet_config *c, const double *y0,
                  floquet_result *out);

/* The parts of Newton's method, for a solver of its own (landing.h). One evaluation of the
 * c->period-period map from y at the section tau0 = nT (the variational sim s starts there:
 * a plain run from the same tau0, y and tolerance takes the same steps): y1 = P(y) and M =
 * dP/dy over the reduced state (c gives its cancel hook). CAP_OK, CAP_NONFINITE or the run's
 * status. */
int floquet_map(sim *s, const floquet_config *c, double tau0, const double y[4], double y1[4],
                double M[9]);

/* The switches one pass keeps: as many as a continuation's sequence (CONT_SEQ_LEN). */
#define FLOQUET_PASS_EVENTS 160

/* One evaluation of the K-period map from a section, a pass along the orbit: where it went,
 * the residual, the monodromy (the identity for a plain run) and the switches on the way. */
typedef struct floquet_pass {
    double y[4];  /* the start (theta, theta', X, X') */
    double y1[4]; /* the state after K periods */
    double F[3];  /* P(y) - y over the reduced state */
    double r;     /* max |F| */
    double M[9];
    int start_phase, nev, vstatus; /* nev counts every switch; ev holds the first ones */
    double vtau;
    floquet_event ev[FLOQUET_PASS_EVENTS];
} floquet_pass;

/* A switch at tau from phase `from` to `to` on the pass: counted, and kept while there is room. */
void floquet_pass_event(floquet_pass *b, double tau, int from, int to);
/* The end of a pass run from b->y with s: y1, M and the tangent status from s, F = P(y) - y and
 * r = max |F|. CAP_OK, or CAP_NONFINITE when r is not finite. */
int floquet_pass_end(const sim *s, floquet_pass *b);
/* The Newton step over (theta, theta', X') from y: (M - I) dz = -(P(y) - y), X' kept for a point
 * stuck at the section that is still stuck after the pass. CAP_OK or CAP_SINGULAR. */
int floquet_newton_dir(const double y[4], const double y1[4], const double M[9], double dz[3]);

/* The monodromy M and multipliers (into out: M, re, im, mod, stable, kind, period, orbit,
 * residual) of the c->period-period map at y, taken as the orbit's point as it is (no Newton
 * step): one variational pass. Returns out->status. */
int floquet_monodromy(const capsule_params *p, const floquet_config *c, const double y[4],
                      floquet_result *out);

/* Multipliers of a 3x3 monodromy matrix into out (re, im, mod, stable, kind); CAP_OK or
 * linalg_eig's status. */
int floquet_multipliers(const double M[9], floquet_result *out);

/* "stick", "slip+", "slip-" for a phase. */
const char *floquet_phase_name(int phase);

#endif
