/*
 * Dormand-Prince 5(4) with the FSAL property and Shampine's 4th-order continuous extension
 * (Hairer, Norsett, Wanner, Solving ODEs I, DOPRI5). Seven stages, six new evaluations a step.
 * Any dimension n of the work area (stepper.h).
 */
#include "stepper.h"
#include "status.h"

#define N STEPPER_MAX_DIM

static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                    a65 = -5103.0 / 18656;
static const double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                    a76 = 11.0 / 84;
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                    e6 = 22.0 / 525, e7 = -1.0 / 40;
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

/* One step of n components; expanded twice below, once with n = 4 known to the compiler. */
STEPPER_FLATTEN int step_n(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                           const double *f0, double h, double *y1, double *err, const int n)
{
    double yt[N], *k0 = w->k, *k1 = k0 + n, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n, *k5 = k4 + n,
                  *k6 = k5 + n;
    int st, i = 0;
    do { /* n >= 1: the form tells the compiler that yt is written before f reads it */
        k0[i] = f0[i];
        yt[i] = y[i] + h * a21 * f0[i];
    } while (++i < n);
    if ((st = f(ctx, t + c2 * h, yt, k1)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + h * (a31 * k0[i] + a32 * k1[i]);
    if ((st = f(ctx, t + c3 * h, yt, k2)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + h * (a41 * k0[i] + a42 * k1[i] + a43 * k2[i]);
    if ((st = f(ctx, t + c4 * h, yt, k3)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + h * (a51 * k0[i] + a52 * k1[i] + a53 * k2[i] + a54 * k3[i]);
    if ((st = f(ctx, t + c5 * h, yt, k4)))
        return st;
    for (i = 0; i < n; i++)
        yt[i] = y[i] + h * (a61 * k0[i] + a62 * k1[i] + a63 * k2[i] + a64 * k3[i] + a65 * k4[i]);
    if ((st = f(ctx, t + h, yt, k5)))
        return st;
    for (i = 0; i < n; i++)
        y1[i] = y[i] + h * (a71 * k0[i] + a73 * k2[i] + a74 * k3[i] + a75 * k4[i] + a76 * k5[i]);
    if ((st = f(ctx, t + h, y1, k6)))
        return st;
    w->evals += 6;
    for (i = 0; i < n; i++) {
        err[i] = h * (e1 * k0[i] + e3 * k2[i] + e4 * k3[i] + e5 * k4[i] + e6 * k5[i] + e7 * k6[i]);
        w->f1[i] = k6[i];
    }
    stepper_keep(w, t, y, f0, h, y1, n);
    w->f1_valid = 1; /* FSAL: the last stage is the slope at the end */
    return 0;
}

static int step(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                const double *f0, double h, double *y1, double *err)
{
    const int n = stepper_dim(w);
    return n ? STEPPER_BY_DIM(n, step_n, w, f, ctx, t, y, f0, h, y1, err) : CAP_EINVAL;
}

STEPPER_FLATTEN void dense_n(const stepper_work *w, double u, double *y, const int n)
{
    double h = w->dt;
    const double *k0 = w->k, *k2 = k0 + 2 * n, *k3 = k2 + n, *k4 = k3 + n, *k5 = k4 + n,
                 *k6 = k5 + n;
    for (int i = 0; i < n; i++) {
        double r5 =
            h * (d1 * k0[i] + d3 * k2[i] + d4 * k3[i] + d5 * k4[i] + d6 * k5[i] + d7 * k6[i]);
        y[i] = stepper_dense_dp(w, i, u, r5);
    }
}

static void dense(const stepper_work *w, double u, double *y)
{
    const int n = stepper_dim(w);
    STEPPER_BY_DIM(n, dense_n, w, u, y);
}

const stepper_type stepper_dopri5 = {
    .name = "dopri5",
    .help = "Dormand-Prince 5(4), adaptive, 4th-order dense output",
    .order = 5,
    .adaptive = 1,
    .step = step,
    .dense = dense,
};
