/*
 * The linearisation of the capsule's vector field (docs/MODEL.md 5.1): for each phase, the
 * derivative of the reduced field f = (theta', theta'', X'') with respect to the reduced
 * state y = (theta, theta', X') and to tau, and the gradients of the switching functions of
 * docs/MODEL.md 2.2. X never enters the right-hand side (translation invariance), so it has no
 * row or column here. Matrices are row-major: J[i][j] = d f_i / d y_j.
 */
#ifndef CAPSULE_JACOBIAN_H
#define CAPSULE_JACOBIAN_H

#include "params.h"

#define JACOBIAN_DIM 3 /* the reduced state (theta, theta', X') */

/* Indices into the reduced state; the full state (theta, theta', X, X') holds X' at 3. */
enum jacobian_index { JAC_THETA = 0, JAC_DTHETA = 1, JAC_DX = 2 };

/*
 * The pivot damping's side. With nu_p != nu_m the field is continuous where theta' = 0 but its
 * derivative jumps there (by nu_p - nu_m), so theta' = 0 is a switching surface of the
 * variational flow though not of the state (its saltation matrix is I). JACOBIAN_DAMP_SIGN
 * takes nu from the sign of theta' as model_nu does; the other two fix it, so that every stage
 * of a step uses the Jacobian of the side the step is on (a stage that lands on the other side
 * by rounding would otherwise bring in the other side's derivative, an O(h) error).
 */
enum jacobian_damping { JACOBIAN_DAMP_SIGN = 0, JACOBIAN_DAMP_P = 1, JACOBIAN_DAMP_M = -1 };

/* The side the motion is on at (tau, state): the sign of theta', or where theta' = 0 the sign
 * of theta'' in the phase (JACOBIAN_DAMP_P if both vanish). */
int jacobian_damping_side(const capsule_params *p, double tau, const double state[4], int phase);

/*
 * The reduced field f, J = df/dy and ft = df/dtau at (tau, state) in a phase, as
 * model_eval_phase reads the phase (stuck: X'' = 0, theta'' = P; in friction = sign mode phase
 * 0 is frictionless sliding), with the damping of `damp` (enum jacobian_damping). state is the
 * full (theta, theta', X, X'). Either normal-force variant, anisotropic friction and damping.
 * Returns CAP_OK or CAP_DELTA (Delta <= 0); ft may be NULL.
 */
int jacobian_field(const capsule_params *p, double tau, const double state[4], int phase, int damp,
                   double f[3], double J[3][3], double ft[3]);
/* The same from sin and cos of theta and of omega tau, computed by the caller (the
 * variational flow has them from its anchors, trig.h). */
typedef struct jacobian_trig {
    double s, c, sw, cw; /* sin theta, cos theta, sin omega tau, cos omega tau */
} jacobian_trig;
int jacobian_field_trig(const capsule_params *p, const jacobian_trig *tr, const double state[4],
                        int phase, int damp, double f[3], double J[3][3], double ft[3]);

/* The switching functions of docs/MODEL.md 2.2. */
enum jacobian_switch {
    JACOBIAN_SW_DX = 0, /* g = X': slip ends (to stick or to the other direction) */
    JACOBIAN_SW_LO = 1, /* g = D + mu_m N with the stuck field: stick ends backward */
    JACOBIAN_SW_HI = 2  /* g = mu_p N - D with the stuck field: stick ends forward */
};

/*
 * Switching function `kind` at (tau, state), its gradient with respect to the reduced state
 * and dg/dtau. The band margins use the stuck pendulum's theta'' = P, as the driver does
 * (model_stick_margins gives the same g). Returns CAP_OK or CAP_EINVAL for an unknown kind;
 * gt may be NULL.
 */
int jacobian_switch_grad(const capsule_params *p, double tau, const double state[4], int kind,
                         double *g, double grad[3], double *gt);

/*
 * The right-hand side of the variational flow in the layout of stepper.h: y[0..3] the state,
 * then m tangent vectors of the reduced state, y[4 + 3 j + r] = row r of vector j (m <= 3).
 * dydt[0..3] is model_rhs's, bit for bit; the tangent rows are J (with damping `damp`) times
 * each vector. Returns CAP_OK, CAP_DELTA or CAP_EINVAL (m out of range).
 */
int jacobian_flow_rhs(const capsule_params *p, double tau, const double *y, int phase, int damp,
                      int m, double *dydt);

#endif
