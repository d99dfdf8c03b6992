/*
 * The analytic companions of paper Sect. 4 (docs/MODEL.md 4): the potential well of the stuck
 * pendulum, its equilibria (exact and the paper's Taylor approximation), harmonic-balance
 * amplitudes of the cubic oscillator, the linear stuck amplitude, and the paper's no-slide
 * criteria Eq. 36 and Lemma 1 (Eq. 43) as margins along a trajectory.
 */
#ifndef CAPSULE_ANALYTIC_H
#define CAPSULE_ANALYTIC_H

#include "params.h"

/* U(theta) = rho theta^2/2 + cos theta - 1, and its Taylor form (rho-1) theta^2/2 + theta^4/24. */
double analytic_potential(double rho, double theta);
double analytic_potential_taylor(double rho, double theta);

/* Roots of sin(theta) = rho theta in ascending order (1 or 3 for rho > 0); returns the count. */
int analytic_equilibria(double rho, double eq[3]);
/* The paper's Eq. 32: 0 and, for rho < 1, +-sqrt(6 (1 - rho)); returns the count. */
int analytic_equilibria_approx(double rho, double eq[3]);

/*
 * Harmonic balance of theta'' + (rho-1) theta + theta^3/6 + nu theta' = h cos(omega tau):
 * the real amplitudes A > 0 of [(rho - 1 - omega^2) A + A^3/8]^2 + (nu omega A)^2 = h^2,
 * ascending; returns how many (0..3).
 */
int analytic_hb_amplitudes(double rho, double nu, double h, double omega, double A[3]);

/* Small-amplitude stuck pendulum: h / sqrt((rho - 1 - omega^2)^2 + (nu omega)^2). */
double analytic_linear_amplitude(double rho, double nu, double h, double omega);

/*
 * The paper's Eq. 36 margin: mu[(lambda+1) - sin th th'' - cos th th'^2 - rho th sin th]
 * - |cos th th'' - sin th th'^2 + rho th cos th|; >= 0 means Eq. 36 predicts no sliding.
 * mu is the symmetric coefficient (mu_p).
 */
double analytic_eq36_margin(const capsule_params *p, const double y[4], double thdd);
/* Lemma 1 (Eq. 43) margin: [mu (lambda+1)]^2 / (4 rho (mu^2+1)) - theta (theta'' + theta'^2). */
double analytic_lemma1_margin(const capsule_params *p, const double y[4], double thdd);

#endif
