/*
 * What a run will cost before it starts: an estimate of the right-hand-side evaluations an
 * integration over a span of tau needs, so that the command line can refuse work that would
 * run for hours (or never end) unless the user consents, and a check that each step of the
 * run can advance tau at all.
 */
#ifndef CAPSULE_WORK_H
#define CAPSULE_WORK_H

#include "params.h"
#include "sim.h"

/* The limit the command line holds runs to without consent: 5e9 rhs evaluations, a few
 * minutes at the ~1.5e7 per second of one core. */
#define WORK_LIMIT_EVALS 5e9

/*
 * Estimated rhs evaluations to integrate tau_span with options o (NULL: defaults). Fixed
 * step: span/dt steps of the method's stages. Adaptive: evaluations per unit of tau grow with
 * the fastest rate of the model, max(1, omega, nu/4) (accuracy at the forcing and the
 * pendulum, explicit stability of the damping), and as tol^(-1/order); calibrated on dop853
 * and dopri5 within a factor of about 3. Returns +inf when the span is not finite.
 */
double work_estimate(const capsule_params *p, const sim_options *o, double tau_span);
/* The rounding of tau at tau_end (the gap to the next double). */
double work_tau_rounding(double tau_end);
/* 1 when the run's steps still advance tau cleanly at tau_end: a fixed dt, or for adaptive
 * methods the 1e-3 the motion needs at least, is a thousand roundings of tau or more (a dt
 * below tau's rounding would never get there; omega = 1e-300 puts tau_end at 1e303). */
int work_step_advances(const capsule_params *p, const sim_options *o, double tau_end);

#endif
