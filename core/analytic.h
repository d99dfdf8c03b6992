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
 * Harmonic balance of the cubic stuck pendulum theta'' + (rho-1) theta + theta^3/6 + nu theta'
 * = h cos(omega tau) (docs/MODEL.md 4) with theta = c + A cos(omega tau + phi), one harmonic and
 * an offset c, in one of two families:
 *   ANALYTIC_HB_ZERO  about theta = 0 (c = 0): K(A) = rho - 1 + A^2/8; for rho < 1 its own
 *                     branch is the motion across both wells, A >= 2 sqrt(1 - rho);
 *   ANALYTIC_HB_WELL  in one well of rho < 1: (rho - 1) c + c^3/6 + c A^2/4 = 0 gives
 *                     c^2 = 6 (1 - rho) - 3 A^2/2 and K(A) = 2 (1 - rho) - 5 A^2/8, while
 *                     c^2 > 0, A < 2 sqrt(1 - rho) (there it joins the other family);
 * the amplitudes A > 0 solve [(K(A) - omega^2) A]^2 + (nu omega A)^2 = h^2, a cubic in A^2.
 */
enum analytic_hb_family { ANALYTIC_HB_ZERO = 0, ANALYTIC_HB_WELL = 1 };

/* K(A) of the family: the stiffness the harmonic sees at amplitude A. */
double analytic_hb_stiffness(int family, double rho, double A);
/* 1 if amplitude A lies on the family's own branch (above), else 0. */
int analytic_hb_on_branch(int family, double rho, double A);
/* Every real amplitude A > 0 of the family's equation, on its branch or not, ascending;
 * returns how many (0..3; 0 for h = 0). Exact roots of the cubic in A^2, bracketed between its
 * turning points and bisected, so the two that merge at a fold are both found. */
int analytic_hb_roots(int family, double rho, double nu, double h, double omega, double A[3]);
/* The roots on the family's own branch (analytic_hb_on_branch), ascending; how many. */
int analytic_hb_branch(int family, double rho, double nu, double h, double omega, double A[3]);
/* The amplitudes about theta = 0 (analytic_hb_roots of ANALYTIC_HB_ZERO): the roots of
 * [(rho - 1 - omega^2) A + A^3/8]^2 + (nu omega A)^2 = h^2, ascending; how many (0..3). */
int analytic_hb_amplitudes(double rho, double nu, double h, double omega, double A[3]);
/* The forcing frequency at which A is an amplitude of the family on its branch: the root
 * (side 0 the smaller, 1 the larger) of s^2 + (nu^2 - 2K) s + K^2 - h^2/A^2 = 0 in s = omega^2;
 * NaN where there is none. */
double analytic_hb_omega(int family, double rho, double nu, double h, double A, int side);
/* The stiffness rho at which A is an amplitude of the family on its branch, with
 * K(A) - omega^2 = -sqrt(h^2/A^2 - nu^2 omega^2) (side 0) or + (side 1); NaN where none. */
double analytic_hb_rho(int family, double nu, double h, double omega, double A, int side);
/* The small-amplitude limit of the family: h / sqrt((K(0) - omega^2)^2 + (nu omega)^2). */
double analytic_hb_linear(int family, double rho, double nu, double h, double omega);

/* Small-amplitude stuck pendulum about theta = 0 (analytic_hb_linear of ANALYTIC_HB_ZERO):
 * h / sqrt((rho - 1 - omega^2)^2 + (nu omega)^2). */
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
