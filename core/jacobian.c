/*
 * Analytic derivatives of docs/MODEL.md 2 with respect to the reduced state (theta, theta', X')
 * and tau. Every quantity of the closed form is carried with its partials in theta, theta'
 * and tau (the slip field does not depend on X', the stuck one has X'' = 0), following the
 * same expressions as model.c: P, the slip determinant Delta, the numerator of X'' for the
 * paper's and the rigid normal force, then theta'' = cos(theta) X'' + P. The band margins of
 * the stick phase are D + mu_m N and mu_p N - D with theta'' = P.
 */
#include "jacobian.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* A value and its partials in theta, theta' and tau. */
typedef struct dual {
    double v, th, w, t;
} dual;

/* The damping in effect: by the sign of theta' (model_nu) or fixed to one side. */
static double damping(const capsule_params *p, int damp, double w)
{
    return damp == JACOBIAN_DAMP_P ? p->nu_p : damp == JACOBIAN_DAMP_M ? p->nu_m : model_nu(p, w);
}

/* P = sin th - rho th - nu th' + h cos(omega tau) (Eq. 20) with its partials. */
static dual stuck_P(const capsule_params *p, const jacobian_trig *tr, double th, double w,
                    double nu)
{
    dual P;
    P.v = tr->s - p->rho * th - nu * w + p->h * tr->cw;
    P.th = tr->c - p->rho;
    P.w = -nu;
    P.t = -p->h * p->omega * tr->sw;
    return P;
}

static jacobian_trig trig_of(const capsule_params *p, double tau, double th)
{
    jacobian_trig tr = {sin(th), cos(th), sin(p->omega * tau), cos(p->omega * tau)};
    return tr;
}

static int is_stuck(const capsule_params *p, int phase)
{
    return phase == PHASE_STICK && p->friction == FRICTION_EXACT;
}

int jacobian_damping_side(const capsule_params *p, double tau, const double state[4], int phase)
{
    if (state[1] != 0.0)
        return state[1] > 0 ? JACOBIAN_DAMP_P : JACOBIAN_DAMP_M;
    double d[4];
    if (model_rhs(p, tau, state, phase, d) != CAP_OK || d[1] >= 0.0)
        return JACOBIAN_DAMP_P;
    return JACOBIAN_DAMP_M;
}

int jacobian_field(const capsule_params *p, double tau, const double state[4], int phase, int damp,
                   double f[3], double J[3][3], double ft[3])
{
    jacobian_trig tr = trig_of(p, tau, state[0]);
    return jacobian_field_trig(p, &tr, state, phase, damp, f, J, ft);
}

int jacobian_field_trig(const capsule_params *p, const jacobian_trig *tr, const double state[4],
                        int phase, int damp, double f[3], double J[3][3], double ft[3])
{
    double th = state[0], w = state[1], s = tr->s, c = tr->c, nu = damping(p, damp, w);
    dual P = stuck_P(p, tr, th, w, nu);
    double tmp[3];
    if (!ft)
        ft = tmp;
    memset(J, 0, 9 * sizeof J[0][0]);
    f[0] = w;
    J[0][1] = 1.0;
    ft[0] = 0.0;
    if (is_stuck(p, phase)) {
        f[1] = P.v;
        J[1][0] = P.th;
        J[1][1] = P.w;
        ft[1] = P.t;
        f[2] = 0.0;
        ft[2] = 0.0;
        return CAP_OK;
    }
    /* slip in direction sg (sign mode: sg = 0 is frictionless), docs/MODEL.md 2.1 */
    double sg = phase > 0 ? 1.0 : phase < 0 ? -1.0 : 0.0;
    double mus = sg * (phase > 0 ? p->mu_p : p->mu_m);
    double L1 = p->lambda + 1.0;
    double a = c + mus * s, a_th = -s + mus * c;
    double b = s - mus * c; /* d b / d theta = a */
    double D = L1 - c * a, D_th = s * a - c * a_th;
    if (!(D > 0.0))
        return CAP_DELTA;
    dual num;
    if (p->normal_force == NORMAL_PAPER) {
        double tq = p->rho * th + nu * w;
        double q = s + p->h * tr->cw, q_t = P.t;
        num.v = a * q - tq * c - b * w * w - mus * L1;
        num.th = a_th * q + a * c - p->rho * c + tq * s - a * w * w;
        num.w = -nu * c - 2.0 * b * w;
        num.t = a * q_t;
    } else {
        num.v = a * P.v - b * w * w - mus * L1;
        num.th = a_th * P.v + a * P.th - a * w * w;
        num.w = a * P.w - 2.0 * b * w;
        num.t = a * P.t;
    }
    double X = num.v / D;
    double X_th = (num.th - X * D_th) / D, X_w = num.w / D, X_t = num.t / D;
    f[1] = c * X + P.v;
    J[1][0] = -s * X + c * X_th + P.th;
    J[1][1] = c * X_w + P.w;
    ft[1] = c * X_t + P.t;
    f[2] = X;
    J[2][0] = X_th;
    J[2][1] = X_w;
    ft[2] = X_t;
    return CAP_OK;
}

int jacobian_switch_grad(const capsule_params *p, double tau, const double state[4], int kind,
                         double *g, double grad[3], double *gt)
{
    double tmp;
    if (!gt)
        gt = &tmp;
    grad[0] = grad[1] = grad[2] = 0.0;
    if (kind == JACOBIAN_SW_DX) {
        *g = state[3];
        grad[JAC_DX] = 1.0;
        *gt = 0.0;
        return CAP_OK;
    }
    if (kind != JACOBIAN_SW_LO && kind != JACOBIAN_SW_HI)
        return CAP_EINVAL;
    jacobian_trig tr = trig_of(p, tau, state[0]);
    double th = state[0], w = state[1], s = tr.s, c = tr.c, nu = model_nu(p, w);
    dual P = stuck_P(p, &tr, th, w, nu);
    /* D = cos th P - sin th th'^2 */
    dual D = {c * P.v - s * w * w, -s * P.v + c * P.th - c * w * w, c * P.w - 2.0 * s * w, c * P.t};
    /* N = (lambda+1) - sin th P - cos th th'^2 [- (rho th + nu th') sin th] (docs/MODEL.md 2, 2.3)
     */
    dual N = {(p->lambda + 1.0) - s * P.v - c * w * w, -c * P.v - s * P.th + s * w * w,
              -s * P.w - 2.0 * c * w, -s * P.t};
    if (p->normal_force == NORMAL_PAPER) {
        double tq = p->rho * th + nu * w;
        N.v -= tq * s;
        N.th -= p->rho * s + tq * c;
        N.w -= nu * s;
    }
    double sd = kind == JACOBIAN_SW_LO ? 1.0 : -1.0;
    double mu = kind == JACOBIAN_SW_LO ? p->mu_m : p->mu_p;
    *g = sd * D.v + mu * N.v;
    grad[JAC_THETA] = sd * D.th + mu * N.th;
    grad[JAC_DTHETA] = sd * D.w + mu * N.w;
    *gt = sd * D.t + mu * N.t;
    return CAP_OK;
}

int jacobian_flow_rhs(const capsule_params *p, double tau, const double *y, int phase, int damp,
                      int m, double *dydt)
{
    double f[3], J[3][3];
    if (m < 0 || m > JACOBIAN_DIM)
        return CAP_EINVAL;
    int st = model_rhs(p, tau, y, phase, dydt);
    if (st != CAP_OK || m == 0)
        return st;
    st = jacobian_field(p, tau, y, phase, damp, f, J, NULL);
    if (st != CAP_OK)
        return st;
    for (int j = 0; j < m; j++) {
        const double *v = y + 4 + JACOBIAN_DIM * j;
        double *dv = dydt + 4 + JACOBIAN_DIM * j;
        for (int r = 0; r < JACOBIAN_DIM; r++)
            dv[r] = J[r][0] * v[0] + J[r][1] * v[1] + J[r][2] * v[2];
    }
    return CAP_OK;
}
