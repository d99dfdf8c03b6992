/*
 * Saltation matrices of the stick-slip switches. The general formula is one outer product;
 * saltation_switch picks the switching function and the two fields the driver (sim.c) uses
 * for a phase switch, evaluates them at the event with jacobian.c and forms S. In friction =
 * sign mode the reversals X' = 0 between the two slip fields are the only switches.
 */
#include "saltation.h"
#include "jacobian.h"
#include "model.h"
#include "status.h"

#include <math.h>

static void identity(double S[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            S[i][j] = i == j ? 1.0 : 0.0;
}

int saltation_matrix(const double fm[3], const double fp[3], const double grad[3], double gt,
                     double S[3][3])
{
    double den = grad[0] * fm[0] + grad[1] * fm[1] + grad[2] * fm[2] + gt;
    double scale = fabs(gt);
    for (int i = 0; i < 3; i++)
        scale += fabs(grad[i] * fm[i]);
    identity(S);
    if (!(fabs(den) > 1e-15 * scale) || !isfinite(den))
        return CAP_GRAZING;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            S[i][j] += (fp[i] - fm[i]) * grad[j] / den;
    return CAP_OK;
}

int saltation_switch(const capsule_params *p, double tau, const double state[4], int from, int to,
                     double S[3][3])
{
    double fm[3], fp[3], J[3][3], grad[3], g, gt;
    int kind;
    identity(S);
    if (from == to || from < PHASE_BWD || from > PHASE_FWD || to < PHASE_BWD || to > PHASE_FWD)
        return CAP_EINVAL;
    if (p->friction == FRICTION_SIGN && (from == PHASE_STICK || to == PHASE_STICK))
        return CAP_EINVAL;
    if (from != PHASE_STICK)
        kind = JACOBIAN_SW_DX;
    else
        kind = to == PHASE_FWD ? JACOBIAN_SW_HI : JACOBIAN_SW_LO;
    int st = jacobian_field(p, tau, state, from, JACOBIAN_DAMP_SIGN, fm, J, NULL);
    if (st == CAP_OK)
        st = jacobian_field(p, tau, state, to, JACOBIAN_DAMP_SIGN, fp, J, NULL);
    if (st == CAP_OK)
        st = jacobian_switch_grad(p, tau, state, kind, &g, grad, &gt);
    if (st != CAP_OK)
        return st;
    return saltation_matrix(fm, fp, grad, gt, S);
}
