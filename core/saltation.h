/*
 * Saltation matrices (docs/MODEL.md 5.1): the jump of the fundamental matrix of the reduced state
 * (theta, theta', X') where the flow switches from the field f- to f+ on a surface
 * g(y, tau) = 0, S = I + (f+ - f-) grad(g)^T / (grad(g) . f- + dg/dtau). The events are those
 * of docs/MODEL.md 2.2: slip to stick and reversal of the sliding direction (g = X'), stick to slip
 * (g = D + mu_m N or mu_p N - D reaching zero). Matrices are row-major 3x3.
 */
#ifndef CAPSULE_SALTATION_H
#define CAPSULE_SALTATION_H

#include "params.h"

/*
 * S from the fields on both sides, the gradient of g and dg/dtau at the event. Returns CAP_OK
 * or CAP_GRAZING (the flow meets the surface tangentially, grad(g) . f- + dg/dtau = 0 to
 * rounding: no S exists); S is the identity then.
 */
int saltation_matrix(const double fm[3], const double fp[3], const double grad[3], double gt,
                     double S[3][3]);

/*
 * S for the driver's phase switch from phase `from` to phase `to` at (tau, state), state the
 * full (theta, theta', X, X') at the event (X' = 0). From a slip phase the surface is X' = 0
 * (to stick: the X' row of S is zero; to the other direction: a reversal); from stick it is
 * the band edge of the new direction (the fields agree there, so S = I up to the event's
 * location error). Returns CAP_OK, CAP_GRAZING, CAP_DELTA (a slip field does not exist) or
 * CAP_EINVAL (from == to, or friction = sign mode from or to phase 0).
 */
int saltation_switch(const capsule_params *p, double tau, const double state[4], int from, int to,
                     double S[3][3]);

#endif
