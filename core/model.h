/*
 * The equations of motion of docs/MODEL.md 2: accelerations in each phase, the normal force N,
 * the holding force D, the friction F, and the invariants of docs/MODEL.md 3; with
 * equations = eq18 the slip accelerations are the paper's Eq. 18 as printed instead.
 * State y = (theta, theta', X, X'); primes are d/dtau.
 */
#ifndef CAPSULE_MODEL_H
#define CAPSULE_MODEL_H

#include "params.h"

/* Phase of the capsule: stuck, or slipping forward (+1) / backward (-1). In friction = sign
 * mode the phase is sign(X') and 0 means "no friction" (the paper's Sign(0) = 0). */
enum phase { PHASE_BWD = -1, PHASE_STICK = 0, PHASE_FWD = 1 };

/* Forces and accelerations at one instant. */
typedef struct model_eval {
    double thdd, Xdd; /* theta'', X'' */
    double N;         /* normal force, units of m g */
    double D; /* horizontal force the pendulum puts on the base, D = cos th th'' - sin th th'^2 */
    double F; /* friction force acting in Eq. 15 */
    double Delta; /* slip determinant (docs/MODEL.md 2.1); 1 when stuck */
} model_eval;

/* Pivot damping in effect for this theta' (paper Eq. 6). */
double model_nu(const capsule_params *p, double dtheta);
/* P = sin th - rho th - nu th' + h cos(omega tau): theta'' of the stuck pendulum (Eq. 20). */
double model_P(const capsule_params *p, double tau, const double y[4]);
/* Normal force for given accelerations (docs/MODEL.md 2, 2.3). */
double model_normal(const capsule_params *p, const double y[4], double thdd);
/*
 * Evaluate accelerations and forces in a phase. For slip phases returns CAP_DELTA when
 * Delta <= 0. In friction = sign mode, phase 0 is frictionless sliding.
 */
int model_eval_phase(const capsule_params *p, double tau, const double y[4], int phase,
                     model_eval *out);
/* The same with s = sin(theta), c = cos(theta) and ct = cos(omega tau) given. */
int model_eval_sc(const capsule_params *p, double s, double c, double ct, const double y[4],
                  int phase, model_eval *out);
/* dy/dtau from an evaluation of model_eval_phase in the same phase (the same bits as
 * model_rhs). */
void model_rhs_from(const capsule_params *p, const double y[4], int phase, const model_eval *e,
                    double dydt[4]);
/* Right-hand side dy/dtau in a phase; CAP_DELTA as above. */
/* The same with ct = cos(omega tau) already computed by the caller (same bits). */
int model_rhs_ct(const capsule_params *p, double ct, const double y[4], int phase, double dydt[4]);
/* The same with s = sin(theta) and c = cos(theta) given too (the driver's anchored trig). */
int model_rhs_sc(const capsule_params *p, double s, double c, double ct, const double y[4],
                 int phase, double dydt[4]);
int model_rhs(const capsule_params *p, double tau, const double y[4], int phase, double dydt[4]);

/* The form of A42 in the paper's Eq. 18. */
enum model_a42 {
    MODEL_A42_PRINTED = 0,  /* as printed: - nu sin(y1) Sign(y4) */
    MODEL_A42_CORRECTED = 1 /* the one wrong term fixed: + mu nu sin(y1) Sign(y4) */
};
/*
 * The paper's Eq. 18 in a phase (equations = eq18 uses it with MODEL_A42_PRINTED): y' = A y + B
 * over Delta term by term as printed, Sign(y4) the slip direction of the phase (0: none, the
 * paper's Sign(0) = 0), mu Sign(y4) read as mu_p for y4 > 0 and -mu_m for y4 < 0 (the paper has
 * mu_p = mu_m), nu the damping of theta''s sign (paper Eq. 6), the paper's normal force. With
 * MODEL_A42_CORRECTED it is docs/MODEL.md 2.1 in another arrangement, equal to rounding; as
 * printed X'' gains -(1 + mu) nu Sign(y4) sin(y1) y2 / Delta. CAP_DELTA when Delta <= 0.
 */
int model_eq18(const capsule_params *p, double tau, const double y[4], int phase, int a42,
               double dydt[4]);

/* Stick band margins at X' = 0: lo = D + mu_m N, hi = mu_p N - D (both >= 0 while stuck). */
void model_stick_margins(const capsule_params *p, double tau, const double y[4], double *lo,
                         double *hi);
/* Phase chosen at rest (X' = 0) by the rules of docs/MODEL.md 2.2. */
int model_rest_phase(const capsule_params *p, double tau, const double y[4]);

/* Energy E and horizontal momentum p (docs/MODEL.md 3). */
double model_energy(const capsule_params *p, const double y[4]);
double model_momentum(const capsule_params *p, const double y[4]);

#endif
