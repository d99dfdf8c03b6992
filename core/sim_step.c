/*
 * What a step of the driver evaluates (sim_impl.h): the right-hand sides, the state's
 * (model_rhs_sc in the phase the driver holds, Sign(X') in friction = sign mode, cos(omega t)
 * remembered for the stages that share a time, sin/cos from the context's anchors) and the
 * variational one (the state's, then J v for every column v of Phi with jacobian.c's analytic
 * Jacobian), and the stepper's dense output on the last step. Shared by the driver (sim.c) and its
 * variational flow (sim_tangent.c), and depending on neither.
 */
#include "jacobian.h"
#include "model.h"
#include "sim_impl.h"
#include "status.h"

#include <math.h>

/* The state's right-hand side, leaving in tr the sin and cos it took (theta's from the
 * context's anchor, omega t's remembered for the stages that share a time). */
static int state_rhs(sim_rhs_ctx *c, double t, const double y[4], double dydt[4], jacobian_trig *tr)
{
    int ph = c->phase;
    if (c->p->friction == FRICTION_SIGN)
        ph = y[3] > 0 ? PHASE_FWD : y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    if (!c->have_ct || c->t_ct != t) {
        c->t_ct = t;
        trig_sincos(c->wt, c->p->omega * t, &c->st, &c->ct);
        c->have_ct = 1;
    }
    tr->sw = c->st;
    tr->cw = c->ct;
    trig_sincos(c->th, y[0], &tr->s, &tr->c);
    return model_rhs_sc(c->p, tr->s, tr->c, c->ct, y, ph, dydt);
}

int sim_rhs(void *vctx, double t, const double y[4], double dydt[4])
{
    jacobian_trig tr;
    return state_rhs(vctx, t, y, dydt, &tr);
}

/* The variational right-hand side: the state's (the same bits as rhs), then J v for each
 * column v of Phi, J the reduced field's Jacobian with the step's damping side, from the
 * state's own sin and cos. */
int sim_rhs_var(void *vctx, double t, const double *y, double *dydt)
{
    sim_rhs_ctx *c = vctx;
    double f[3], J[3][3];
    jacobian_trig tr;
    int st = state_rhs(c, t, y, dydt, &tr);
    if (st == CAP_OK)
        st = jacobian_field_trig(c->p, &tr, y, c->phase, c->damp, f, J, NULL);
    if (st != CAP_OK)
        return st;
    for (int j = 0; j < 3; j++) {
        const double *v = y + 4 + 3 * j;
        double *dv = dydt + 4 + 3 * j;
        for (int r = 0; r < 3; r++)
            dv[r] = J[r][0] * v[0] + J[r][1] * v[1] + J[r][2] * v[2];
    }
    return CAP_OK;
}

stepper_rhs sim_rhs_of(const sim *s)
{
    return s->n > STEPPER_DIM ? sim_rhs_var : sim_rhs;
}

sim_rhs_ctx sim_ctx(sim *s)
{
    sim_rhs_ctx c = {.p = &s->p, .phase = s->phase, .damp = s->damp, .th = &s->th, .wt = &s->wt};
    return c;
}

/*
 * Make the stepper's dense output usable on the last step. Methods with a dense_prep (DOP853)
 * spend their extra stages only here, so steps nobody looks inside cost nothing more. The
 * work is a cache of the last step: sim_dense() (const for its callers) fills it too.
 */
int sim_dense_ready(sim *s)
{
    const stepper_type *m = s->o.method;
    if (!m->dense_prep || m->dense_prepared(&s->w))
        return CAP_OK;
    sim_rhs_ctx c = sim_ctx(s);
    long before = s->w.evals;
    int st = m->dense_prep(&s->w, sim_rhs_of(s), &c);
    s->count.evals += s->w.evals - before;
    return st;
}

/* The state (and in a variational run Phi: y has n components) at fraction u of the step. */
void sim_dense_all(const sim *s, double u, double *y)
{
    const stepper_type *m = s->o.method;
    if (m->dense && (!m->dense_prep || m->dense_prepared(&s->w)))
        m->dense(&s->w, u, y);
    else
        stepper_hermite(&s->w, u, y);
}
