/*
 * Closed forms and small root finders for docs/MODEL.md 4. The harmonic-balance equation is a
 * cubic in u = A^2: u^3/64 + a u^2/4 + (a^2 + b^2) u - h^2 = 0 with a = rho - 1 - omega^2,
 * b = nu omega; its real positive roots are found by bracketing between the cubic's turning
 * points and bisection, which is robust at the fold where two roots merge.
 */
#include "analytic.h"

#include <math.h>

double analytic_potential(double rho, double theta)
{
    return 0.5 * rho * theta * theta + cos(theta) - 1.0;
}

double analytic_potential_taylor(double rho, double theta)
{
    double t2 = theta * theta;
    return 0.5 * (rho - 1.0) * t2 + t2 * t2 / 24.0;
}

int analytic_equilibria(double rho, double eq[3])
{
    eq[0] = 0.0;
    if (!(rho < 1.0) || !(rho > 0.0))
        return 1;
    /* positive root of g(t) = sin t - rho t on (0, pi/rho]: g > 0 near 0+, g(pi/rho) < 0 */
    double a = 1e-9, b = M_PI / rho;
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (a + b);
        if (sin(m) - rho * m > 0)
            a = m;
        else
            b = m;
    }
    /* the first positive root is the one bracketed above; for very small rho there are more
     * roots further out, but the stable pair nearest the origin is the one of Eq. 32 */
    double r = 0.5 * (a + b);
    eq[0] = -r;
    eq[1] = 0.0;
    eq[2] = r;
    return 3;
}

int analytic_equilibria_approx(double rho, double eq[3])
{
    eq[0] = 0.0;
    if (!(rho < 1.0))
        return 1;
    double r = sqrt(6.0 * (1.0 - rho));
    eq[0] = -r;
    eq[1] = 0.0;
    eq[2] = r;
    return 3;
}

static double cubic(double a, double b2, double h2, double u)
{
    return ((u / 64.0 + a / 4.0) * u + (a * a + b2)) * u - h2;
}

static double bisect_cubic(double a, double b2, double h2, double lo, double hi)
{
    double flo = cubic(a, b2, h2, lo);
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi), fm = cubic(a, b2, h2, m);
        if ((fm > 0) == (flo > 0)) {
            lo = m;
            flo = fm;
        } else {
            hi = m;
        }
    }
    return 0.5 * (lo + hi);
}

int analytic_hb_amplitudes(double rho, double nu, double h, double omega, double A[3])
{
    double a = rho - 1.0 - omega * omega, b = nu * omega;
    double b2 = b * b, h2 = h * h;
    if (h == 0.0)
        return 0;
    /* turning points of the cubic: 3u^2/64 + a u/2 + (a^2 + b^2) = 0 */
    double qa = 3.0 / 64.0, qb = a / 2.0, qc = a * a + b2;
    double disc = qb * qb - 4 * qa * qc;
    double pts[4];
    int np = 0;
    pts[np++] = 0.0;
    if (disc > 0) {
        double r1 = (-qb - sqrt(disc)) / (2 * qa), r2 = (-qb + sqrt(disc)) / (2 * qa);
        if (r1 > 0)
            pts[np++] = r1;
        if (r2 > 0)
            pts[np++] = r2;
    }
    /* an upper bound where the cubic is surely positive */
    double big = fmax(1.0, pts[np - 1]);
    while (cubic(a, b2, h2, big) <= 0)
        big *= 2.0;
    pts[np++] = big;
    int n = 0;
    for (int i = 0; i + 1 < np; i++) {
        double f0 = cubic(a, b2, h2, pts[i]), f1 = cubic(a, b2, h2, pts[i + 1]);
        if (f0 == 0.0 && pts[i] > 0) {
            A[n++] = sqrt(pts[i]);
        } else if ((f0 < 0) != (f1 < 0) && f1 != 0.0) {
            A[n++] = sqrt(bisect_cubic(a, b2, h2, pts[i], pts[i + 1]));
        }
        if (n == 3)
            break;
    }
    return n;
}

double analytic_linear_amplitude(double rho, double nu, double h, double omega)
{
    double d = rho - 1.0 - omega * omega;
    return h / sqrt(d * d + nu * omega * nu * omega);
}

double analytic_eq36_margin(const capsule_params *p, const double y[4], double thdd)
{
    double th = y[0], w = y[1], s = sin(th), c = cos(th);
    double rhs = p->mu_p * ((p->lambda + 1.0) - s * thdd - c * w * w - p->rho * th * s);
    double lhs = fabs(c * thdd - s * w * w + p->rho * th * c);
    return rhs - lhs;
}

double analytic_lemma1_margin(const capsule_params *p, const double y[4], double thdd)
{
    double mu = p->mu_p, L = p->lambda + 1.0;
    double bound = (mu * L) * (mu * L) / (4.0 * p->rho * (mu * mu + 1.0));
    return bound - y[0] * (thdd + y[1] * y[1]);
}
