/*
 * Closed forms and small root finders for docs/MODEL.md 4. The harmonic balance of either
 * family (about theta = 0, or in one well of rho < 1) is a cubic in u = A^2:
 * k^2 u^3 + 2 a k u^2 + (a^2 + b^2) u - h^2 = 0 with K(A) = K(0) + k A^2, a = K(0) - omega^2,
 * b = nu omega; its real positive roots are found by bracketing between the cubic's turning
 * points and bisection, which is robust at the fold where two roots merge. This is the one
 * harmonic-balance solver: capsule info and the response figure both call it.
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

/* K(A) = K(0) + slope A^2: the family's stiffness at A = 0 and its slope in A^2. */
static double hb_K0(int family, double rho)
{
    return family == ANALYTIC_HB_WELL ? 2 * (1 - rho) : rho - 1;
}

static double hb_slope(int family)
{
    return family == ANALYTIC_HB_WELL ? -5.0 / 8.0 : 1.0 / 8.0;
}

double analytic_hb_stiffness(int family, double rho, double A)
{
    return family == ANALYTIC_HB_WELL ? 2 * (1 - rho) - 5 * A * A / 8 : rho - 1 + A * A / 8;
}

int analytic_hb_on_branch(int family, double rho, double A)
{
    double Ac2 = 4 * (1 - rho); /* where the well's c^2 = 6 (1 - rho) - 3 A^2/2 vanishes */
    return family == ANALYTIC_HB_WELL ? A * A < Ac2 : A * A >= Ac2;
}

/* g(u) = [(a + k u)^2 + b2] u - h2 with u = A^2, a = K(0) - omega^2, k the slope, b2 =
 * (nu omega)^2: the harmonic-balance equation as a cubic. */
static double cubic(double k, double a, double b2, double h2, double u)
{
    return ((k * k * u + 2 * a * k) * u + (a * a + b2)) * u - h2;
}

static double bisect_cubic(double k, double a, double b2, double h2, double lo, double hi)
{
    double flo = cubic(k, a, b2, h2, lo);
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi), fm = cubic(k, a, b2, h2, m);
        if ((fm > 0) == (flo > 0)) {
            lo = m;
            flo = fm;
        } else {
            hi = m;
        }
    }
    return 0.5 * (lo + hi);
}

int analytic_hb_roots(int family, double rho, double nu, double h, double omega, double A[3])
{
    double k = hb_slope(family), a = hb_K0(family, rho) - omega * omega, b = nu * omega;
    double b2 = b * b, h2 = h * h;
    if (h == 0.0)
        return 0;
    /* turning points of the cubic: 3 k^2 u^2 + 4 a k u + (a^2 + b^2) = 0; g(0) = -h^2 < 0 and
     * g grows without bound, so every root lies in one interval between them */
    double qa = 3 * k * k, qb = 4 * a * k, qc = a * a + b2;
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
    while (cubic(k, a, b2, h2, big) <= 0)
        big *= 2.0;
    pts[np++] = big;
    int n = 0;
    for (int i = 0; i + 1 < np; i++) {
        double f0 = cubic(k, a, b2, h2, pts[i]), f1 = cubic(k, a, b2, h2, pts[i + 1]);
        if (f0 == 0.0 && pts[i] > 0) {
            A[n++] = sqrt(pts[i]);
        } else if ((f0 < 0) != (f1 < 0) && f1 != 0.0) {
            A[n++] = sqrt(bisect_cubic(k, a, b2, h2, pts[i], pts[i + 1]));
        }
        if (n == 3)
            break;
    }
    return n;
}

int analytic_hb_branch(int family, double rho, double nu, double h, double omega, double A[3])
{
    double r[3];
    int n = analytic_hb_roots(family, rho, nu, h, omega, r), m = 0;
    for (int i = 0; i < n; i++)
        if (analytic_hb_on_branch(family, rho, r[i]))
            A[m++] = r[i];
    return m;
}

int analytic_hb_amplitudes(double rho, double nu, double h, double omega, double A[3])
{
    return analytic_hb_roots(ANALYTIC_HB_ZERO, rho, nu, h, omega, A);
}

double analytic_hb_omega(int family, double rho, double nu, double h, double A, int side)
{
    double K = analytic_hb_stiffness(family, rho, A), B = nu * nu - 2 * K,
           C = K * K - h * h / (A * A);
    double disc = B * B - 4 * C;
    if (disc < 0 || !analytic_hb_on_branch(family, rho, A))
        return NAN;
    double s = (-B + (side ? 1 : -1) * sqrt(disc)) / 2;
    return s > 0 ? sqrt(s) : NAN;
}

double analytic_hb_rho(int family, double nu, double h, double omega, double A, int side)
{
    double w = h * h - nu * nu * omega * omega * A * A;
    if (w < 0)
        return NAN;
    double sq = (side ? 1 : -1) * sqrt(w) / A;
    /* K(rho, A) - omega^2 = sq, K linear in rho */
    double rho = family == ANALYTIC_HB_WELL ? 1 - (omega * omega + 5 * A * A / 8 + sq) / 2
                                            : 1 + omega * omega - A * A / 8 + sq;
    return rho > 0 && analytic_hb_on_branch(family, rho, A) ? rho : NAN;
}

double analytic_hb_linear(int family, double rho, double nu, double h, double omega)
{
    double d = hb_K0(family, rho) - omega * omega;
    return h / sqrt(d * d + nu * omega * nu * omega);
}

double analytic_linear_amplitude(double rho, double nu, double h, double omega)
{
    return analytic_hb_linear(ANALYTIC_HB_ZERO, rho, nu, h, omega);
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
