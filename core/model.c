/*
 * docs/MODEL.md 2 in code. The slip accelerations are the closed form of docs/MODEL.md 2.1 (derived
 * from Eqs. 14-15, not the misprinted Eq. 18), or with equations = eq18 the paper's Eq. 18 term
 * by term as printed, for reproducing its numbers; the stuck pendulum is Eq. 20. Friction never
 * smooths Sign: the phase is passed in and the driver (sim.c) decides it from events.
 */
#include "model.h"
#include "status.h"

#include <math.h>

double model_nu(const capsule_params *p, double dtheta)
{
    return dtheta >= 0 ? p->nu_p : p->nu_m;
}

double model_P(const capsule_params *p, double tau, const double y[4])
{
    return sin(y[0]) - p->rho * y[0] - model_nu(p, y[1]) * y[1] + p->h * cos(p->omega * tau);
}

static double normal_sc(const capsule_params *p, const double y[4], double thdd, double s,
                        double c);

double model_normal(const capsule_params *p, const double y[4], double thdd)
{
    return normal_sc(p, y, thdd, sin(y[0]), cos(y[0]));
}

/* Normal force with sin/cos of theta already known (docs/MODEL.md 2, 2.3). */
static double normal_sc(const capsule_params *p, const double y[4], double thdd, double s, double c)
{
    double N = (p->lambda + 1.0) - s * thdd - c * y[1] * y[1];
    if (p->normal_force == NORMAL_PAPER)
        N -= (p->rho * y[0] + model_nu(p, y[1]) * y[1]) * s;
    return N;
}

/*
 * The paper's Eq. 18 term by term (model_eq18): S = Sign(y4), the phase's slip direction, and
 * mS = mu S with mu = mu_p forward, mu_m backward; the damping nu of theta''s sign.
 */
static int eq18_accel(const capsule_params *p, const double y[4], int phase, double s1, double c1,
                      double ct, int a42, double *thdd, double *Xdd, double *Delta)
{
    double S = phase > 0 ? 1.0 : phase < 0 ? -1.0 : 0.0;
    double mS = S * (phase > 0 ? p->mu_p : p->mu_m);
    double nu = model_nu(p, y[1]), rho = p->rho, L1 = p->lambda + 1.0;
    double hc = p->h * ct, a = c1 + mS * s1;
    double D = L1 - c1 * a;
    if (!(D > 0.0))
        return CAP_DELTA;
    double A21 = -rho * L1 + mS * rho * s1 * c1;
    double A22 = -nu * L1 + (mS * c1 - s1) * y[1] * c1 + mS * nu * s1 * c1;
    double A41 = -rho * a + mS * rho * s1;
    double A42 =
        (mS * c1 - s1) * y[1] - nu * a + (a42 == MODEL_A42_PRINTED ? -nu * s1 * S : mS * nu * s1);
    double B2 = -mS * L1 * c1 + L1 * s1 + L1 * hc;
    double B4 = -mS * L1 + a * s1 + a * hc;
    *thdd = (A21 * y[0] + A22 * y[1] + B2) / D;
    *Xdd = (A41 * y[0] + A42 * y[1] + B4) / D;
    *Delta = D;
    return CAP_OK;
}

/*
 * The accelerations of a phase from sin/cos of theta and cos(omega tau), the one place the
 * right-hand side and the force evaluation share, so both give the same bits.
 */
static int accel(const capsule_params *p, const double y[4], int phase, double s, double c,
                 double ct, double *thdd, double *Xdd, double *Delta)
{
    double th = y[0], w = y[1];
    double P = s - p->rho * th - model_nu(p, w) * w + p->h * ct;
    if (phase == PHASE_STICK && p->friction == FRICTION_EXACT) {
        *thdd = P;
        *Xdd = 0.0;
        *Delta = 1.0;
        return CAP_OK;
    }
    if (p->equations == EQUATIONS_EQ18)
        return eq18_accel(p, y, phase, s, c, ct, MODEL_A42_PRINTED, thdd, Xdd, Delta);
    /* slip in direction sg (sign mode: sg = 0 is frictionless) */
    double sg = phase > 0 ? 1.0 : phase < 0 ? -1.0 : 0.0;
    double mus = sg * (phase > 0 ? p->mu_p : p->mu_m);
    double L1 = p->lambda + 1.0;
    double a = c + mus * s;
    double D = L1 - c * a;
    if (!(D > 0.0))
        return CAP_DELTA;
    double num;
    if (p->normal_force == NORMAL_PAPER) {
        double tq = p->rho * th + model_nu(p, w) * w;
        num = a * (s + p->h * ct) - tq * c - (s - mus * c) * w * w - mus * L1;
    } else {
        num = a * P - (s - mus * c) * w * w - mus * L1;
    }
    *Xdd = num / D;
    *thdd = c * *Xdd + P;
    *Delta = D;
    return CAP_OK;
}

int model_eval_phase(const capsule_params *p, double tau, const double y[4], int phase,
                     model_eval *o)
{
    return model_eval_sc(p, sin(y[0]), cos(y[0]), cos(p->omega * tau), y, phase, o);
}

int model_eval_sc(const capsule_params *p, double s, double c, double ct, const double y[4],
                  int phase, model_eval *o)
{
    int st = accel(p, y, phase, s, c, ct, &o->thdd, &o->Xdd, &o->Delta);
    if (st != CAP_OK)
        return st;
    o->N = normal_sc(p, y, o->thdd, s, c);
    o->D = c * o->thdd - s * y[1] * y[1];
    if (phase == PHASE_STICK && p->friction == FRICTION_EXACT) {
        o->F = o->D;
    } else {
        double sg = phase > 0 ? 1.0 : phase < 0 ? -1.0 : 0.0;
        o->F = sg * (phase > 0 ? p->mu_p : p->mu_m) * o->N;
    }
    return CAP_OK;
}

void model_rhs_from(const capsule_params *p, const double y[4], int phase, const model_eval *e,
                    double dydt[4])
{
    dydt[0] = y[1];
    dydt[1] = e->thdd;
    dydt[2] = (phase == PHASE_STICK && p->friction == FRICTION_EXACT) ? 0.0 : y[3];
    dydt[3] = e->Xdd;
}

int model_rhs_ct(const capsule_params *p, double ct, const double y[4], int phase, double dydt[4])
{
    /* the hot path: one sin/cos of theta, no forces */
    return model_rhs_sc(p, sin(y[0]), cos(y[0]), ct, y, phase, dydt);
}

int model_rhs_sc(const capsule_params *p, double s, double c, double ct, const double y[4],
                 int phase, double dydt[4])
{
    double Delta;
    int st = accel(p, y, phase, s, c, ct, &dydt[1], &dydt[3], &Delta);
    if (st != CAP_OK)
        return st;
    dydt[0] = y[1];
    dydt[2] = (phase == PHASE_STICK && p->friction == FRICTION_EXACT) ? 0.0 : y[3];
    return CAP_OK;
}

int model_rhs(const capsule_params *p, double tau, const double y[4], int phase, double dydt[4])
{
    return model_rhs_ct(p, cos(p->omega * tau), y, phase, dydt);
}

int model_eq18(const capsule_params *p, double tau, const double y[4], int phase, int a42,
               double dydt[4])
{
    double Delta;
    int st = eq18_accel(p, y, phase, sin(y[0]), cos(y[0]), cos(p->omega * tau), a42, &dydt[1],
                        &dydt[3], &Delta);
    if (st != CAP_OK)
        return st;
    dydt[0] = y[1];
    dydt[2] = y[3];
    return CAP_OK;
}

void model_stick_margins(const capsule_params *p, double tau, const double y[4], double *lo,
                         double *hi)
{
    double P = model_P(p, tau, y);
    double N = model_normal(p, y, P);
    double D = cos(y[0]) * P - sin(y[0]) * y[1] * y[1];
    *lo = D + p->mu_m * N;
    *hi = p->mu_p * N - D;
}

int model_rest_phase(const capsule_params *p, double tau, const double y[4])
{
    double lo, hi;
    model_stick_margins(p, tau, y, &lo, &hi);
    if (lo >= 0.0 && hi >= 0.0)
        return PHASE_STICK;
    return hi < 0.0 ? PHASE_FWD : PHASE_BWD;
}

double model_energy(const capsule_params *p, const double y[4])
{
    return 0.5 * (p->lambda + 1.0) * y[3] * y[3] - y[3] * y[1] * cos(y[0]) + 0.5 * y[1] * y[1] +
           0.5 * p->rho * y[0] * y[0] + cos(y[0]);
}

double model_momentum(const capsule_params *p, const double y[4])
{
    return (p->lambda + 1.0) * y[3] - y[1] * cos(y[0]);
}
