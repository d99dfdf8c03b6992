/*
 * The Lyapunov spectrum of the reduced state (theta, theta', X') (X excluded: translation
 * invariance) by Benettin's method on the variational flow (sim.h): Phi is re-orthonormalised
 * by Gram-Schmidt at every section tau = nT and the logarithms of R's diagonal are summed.
 * While stuck, X' = 0 is imposed and perturbations of X' are annihilated: every slip-to-stick
 * switch has a saltation matrix of determinant 0, so a sticking orbit has one exponent -inf.
 * Exact friction only.
 */
#ifndef CAPSULE_LYAPUNOV_H
#define CAPSULE_LYAPUNOV_H

#include "params.h"
#include "sim.h"

typedef struct lyapunov_config {
    int transient;   /* periods discarded first (plain run, as analysis_run; default 100) */
    int align;       /* then periods of the method not counted, while the vectors turn to the
                      * growth directions (default 20): without them an estimate over t is
                      * biased by ln(cos angle)/t, 1e-2 over 100 periods */
    int periods;     /* periods measured (default 1000) */
    int batches;     /* the measured periods are split into this many batches (default 10) */
    sim_options opt; /* the integration (the variational flow is switched on) */
    /* asked after every step: non-zero stops the run with CAP_CANCELLED (NULL: never) */
    int (*cancel)(void *user);
    void *cancel_user;
} lyapunov_config;

/* Defaults: 100 transient, 20 alignment and 1000 measured periods, 10 batches, default sim
 * options. */
void lyapunov_config_default(lyapunov_config *c);
/* The defaults for a state already on its attractor (the end of a run's transient): no
 * transient, `periods` measured, integration opt and the cancel hook (may be NULL). */
void lyapunov_config_on(lyapunov_config *c, int periods, const sim_options *opt,
                        int (*cancel)(void *user), void *cancel_user);

typedef struct lyapunov_result {
    int status;         /* CAP_OK, CAP_EINVAL (friction = sign, bad config) or a run's status */
    double exponent[3]; /* per unit tau, largest first; -INFINITY for the annihilated X' */
    double error[3];    /* standard error from the batch means (NAN: not known, -inf) */
    double T;           /* the forcing period: exponent * T is per period */
    int periods;        /* periods measured */
    long sticks;        /* slip-to-stick switches while measuring */
    int tangent_status; /* CAP_GRAZING when a switch had no saltation matrix on the way */
    double tangent_tau;
    double final_state[4];
} lyapunov_result;

/*
 * Run c->transient periods from y0 (the state at tau = 0, or the parameters' initial state
 * when NULL), then c->align + c->periods periods of Benettin's method, the last c->periods
 * counted. Returns out->status. Cancelled (CAP_CANCELLED) after out->periods >= 1 measured
 * periods, the exponents are those of these periods and the errors those of the batches
 * complete by then (NAN with fewer than two).
 */
int lyapunov_run(const capsule_params *p, const lyapunov_config *c, const double *y0,
                 lyapunov_result *out);

#endif
