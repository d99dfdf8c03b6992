/*
 * Fixed-step methods kept for comparison with the paper: classical RK4 (paper Sect. 4.3)
 * and Euler-Cromer (semi-implicit Euler, paper Sect. 3): velocities are advanced with the
 * accelerations at the start of the step, positions with the new velocities.
 * Neither has an error estimate; dense output is cubic Hermite. RK4 takes any dimension n;
 * Euler-Cromer must know which components are positions, so it takes the layout of stepper.h,
 * n = 4 + 3 m: the state, then m tangent vectors (dtheta, dtheta', dX'), each advanced by the
 * linearisation of the same map (velocity rows first, then dtheta with the new dtheta').
 */
#include "stepper.h"
#include "status.h"

#define N STEPPER_MAX_DIM

/* One RK4 step of n components; expanded twice in rk4_step, once with n = 4 known. */
STEPPER_FLATTEN int rk4_n(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                          const double *f0, double h, double *y1, double *err, const int n)
{
    double k2[N], k3[N], k4[N], yt[N];
    int st, i = 0;
    do /* n >= 1: the form tells the compiler that yt is written before f reads it */
        yt[i] = y[i] + 0.5 * h * f0[i];
    while (++i < n);
    if ((st = f(ctx, t + 0.5 * h, yt, k2)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + 0.5 * h * k2[i];
    if ((st = f(ctx, t + 0.5 * h, yt, k3)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + h * k3[i];
    if ((st = f(ctx, t + h, yt, k4)))
        return st;
    w->evals += 3;
    for (i = 0; i < n; i++) {
        y1[i] = y[i] + h / 6.0 * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        err[i] = 0.0;
    }
    stepper_keep(w, t, y, f0, h, y1, n);
    return 0;
}

static int rk4_step(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                    const double *f0, double h, double *y1, double *err)
{
    const int n = stepper_dim(w);
    return n ? STEPPER_BY_DIM(n, rk4_n, w, f, ctx, t, y, f0, h, y1, err) : CAP_EINVAL;
}

/* One Euler-Cromer step of n = 4 + 3 m components (expanded twice in ec_step). */
STEPPER_FLATTEN void ec_n(stepper_work *w, double t, const double *y, const double *f0, double h,
                          double *y1, double *err, const int n)
{
    /* y = (theta, theta', X, X'): indices 1, 3 are velocities, 0, 2 positions */
    y1[1] = y[1] + h * f0[1];
    y1[3] = y[3] + h * f0[3];
    y1[0] = y[0] + h * y1[1];
    y1[2] = y[2] + h * y1[3]; /* stuck: X'' = 0 and X' = 0, so X stays */
    /* tangent vectors (dtheta, dtheta', dX'): d(theta_1) = dtheta + h d(theta'_1) */
    for (int b = STEPPER_DIM; b < n; b += STEPPER_TANGENT) {
        y1[b + 1] = y[b + 1] + h * f0[b + 1];
        y1[b + 2] = y[b + 2] + h * f0[b + 2];
        y1[b] = y[b] + h * y1[b + 1];
    }
    for (int i = 0; i < n; i++)
        err[i] = 0.0;
    stepper_keep(w, t, y, f0, h, y1, n);
}

static int ec_step(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                   const double *f0, double h, double *y1, double *err)
{
    (void)f;
    (void)ctx;
    const int n = stepper_dim(w);
    if (n == STEPPER_DIM)
        ec_n(w, t, y, f0, h, y1, err, STEPPER_DIM);
    else if (n > STEPPER_DIM && (n - STEPPER_DIM) % STEPPER_TANGENT == 0)
        ec_n(w, t, y, f0, h, y1, err, n);
    else
        return CAP_EINVAL;
    return 0;
}

const stepper_type stepper_rk4 = {
    .name = "rk4",
    .help = "classical Runge-Kutta 4, fixed step (paper Sect. 4.3)",
    .order = 4,
    .step = rk4_step,
};
const stepper_type stepper_euler_cromer = {
    .name = "euler-cromer",
    .help = "semi-implicit Euler, fixed step, 1st order (paper Sect. 3)",
    .order = 1,
    .step = ec_step,
};
