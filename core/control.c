/*
 * Step-size control (control.h). The norm is the scaled RMS of the error estimate, or Hairer's
 * DOP853 combination of its two estimates; the new step follows the standard controller
 * h_new = dt * clamp(0.9 en^(-1/q), 0.2, 5) with q the method's order. Keeping the larger
 * step after a step clipped to an end time stops the clipping from shrinking the steps that
 * follow a Poincare stop.
 */
#include "control.h"

#include <math.h>

void control_init(control *c, double tol, int order, double T)
{
    c->tol = tol;
    c->order = order;
    c->hmin = 1e-14 * T;
    c->hfail = 1e-9 * T;
}

double control_norm(const control *c, size_t n, const double *y0, const double *y1,
                    const double *err, const double *err3)
{
    double sum = 0.0, sum3 = 0.0;
    for (size_t i = 0; i < n; i++) {
        double sc = c->tol + c->tol * fmax(fabs(y0[i]), fabs(y1[i]));
        double r = err[i] / sc;
        sum += r * r;
        if (err3) {
            double r3 = err3[i] / sc;
            sum3 += r3 * r3;
        }
    }
    if (err3) {
        double deno = sum + 0.01 * sum3;
        return deno > 0 ? sum / sqrt((double)n * deno) : 0.0;
    }
    return sqrt(sum / (double)n);
}

int control_adjust(const control *c, double en, double dt, double h_prev, int clipped, double *h)
{
    double fac = en > 0 ? 0.9 * pow(en, -1.0 / c->order) : 5.0;
    fac = fmin(5.0, fmax(0.2, fac));
    if (en > 1.0) {
        *h = dt * fmin(1.0, fac);
        return *h < c->hmin ? CONTROL_TOO_SMALL : CONTROL_REJECT;
    }
    double hn = dt * fac;
    *h = clipped ? fmax(hn, h_prev) : hn;
    return CONTROL_ACCEPT;
}

int control_retry(const control *c, double dt, double *h)
{
    if (!(dt > c->hfail))
        return 0;
    *h = 0.25 * dt;
    return 1;
}
