/*
 * The driver's variational flow (sim.h, docs/MODEL.md 5.1). A variational run integrates 13
 * components, the state and the three columns of Phi in stepper.h's layout, with the run's own
 * stepper and steps (the error norm is the state's: sim.c). Between events Phi' = J Phi with J
 * the analytic Jacobian of jacobian.c; at a switch Phi <- S Phi with the saltation matrix of
 * saltation.c. While stuck X' = 0 is imposed: the slip-to-stick S has a zero X' row, so Phi's X'
 * row vanishes and a sticking orbit has a zero multiplier by the algebra, not by decree.
 *
 * With nu_p != nu_m the field is continuous where theta' = 0 but its Jacobian jumps (S = I
 * there). Each step's tangents use the damping of the side the step starts on, and a step that
 * crosses theta' = 0 has its tangent rows taken again in two pieces cut at the crossing, each
 * with its own side's damping; the state keeps the step's values, so its bits do not change.
 * Steps are capped where the Jacobian is stiff (sim_tangent_max_step): the control sees only the
 * state, and a state at rest would let them grow past what the tangents take stably.
 */
#include "jacobian.h"
#include "model.h"
#include "saltation.h"
#include "sim_impl.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* The damping side of a step from (tau, y) in the current phase: fixed for equal nu. */
int sim_side_at(const sim *s, double tau, const double *y)
{
    if (s->p.nu_p == s->p.nu_m)
        return JACOBIAN_DAMP_P;
    return jacobian_damping_side(&s->p, tau, y, s->phase);
}

/* The first reason Phi stopped being the flow's derivative. */
void sim_tangent_fail(sim *s, int status)
{
    if (s->vstatus == CAP_OK && status != CAP_OK) {
        s->vstatus = status;
        s->vtau = s->tau;
    }
}

/* Phi <- S Phi for the switch from -> to at the current state. */
void sim_tangent_switch(sim *s, int from, int to)
{
    double S[3][3], *v = s->y + 4;
    sim_tangent_fail(s, saltation_switch(&s->p, s->tau, s->y, from, to, S));
    for (int j = 0; j < 3; j++, v += 3) {
        double a = v[0], b = v[1], c = v[2];
        for (int r = 0; r < 3; r++)
            v[r] = S[r][0] * a + S[r][1] * b + S[r][2] * c;
    }
}

/* At rest a perturbation of X' starts a slip that ends at once: the slip-to-stick saltation
 * matrix (from either direction: both give X' row 0 and X' column (0, -cos theta, 0)); from
 * the side farther from its band edge, where the slip's X'' = -margin / Delta is not small. */
void sim_tangent_project(sim *s)
{
    if (s->n == STEPPER_DIM || s->phase != PHASE_STICK)
        return;
    double lo, hi;
    model_stick_margins(&s->p, s->tau, s->y, &lo, &hi);
    sim_tangent_switch(s, hi >= lo ? PHASE_FWD : PHASE_BWD, PHASE_STICK);
}

void sim_tangent_identity(sim *s)
{
    for (int k = 4; k < s->n; k++)
        s->y[k] = (k - 4) % 4 == 0 ? 1.0 : 0.0;
}

/*
 * A variational step of dt from the current state to y1 that crossed theta' = 0 with
 * nu_p != nu_m: its tangent rows are taken again from the start in two pieces, to the
 * crossing (bisected on the dense output) with this side's damping and on with the other's.
 * y1's state and the step kept for dense output are left as they were.
 */
static int tangent_cut(sim *s, double dt, double *y1)
{
    int far = sim_side_at(s, s->tau + dt, y1);
    if (s->n == STEPPER_DIM || far == s->damp)
        return CAP_OK;
    int st = sim_dense_ready(s);
    if (st)
        return st;
    double a = 0.0, b = 1.0, y[STEPPER_MAX_DIM];
    for (int it = 0; it < 200 && (b - a) * dt > 1e-14; it++) {
        double m = 0.5 * (a + b);
        sim_dense_all(s, m, y);
        if ((s->damp == JACOBIAN_DAMP_P ? y[1] >= 0 : y[1] <= 0))
            a = m;
        else
            b = m;
    }
    stepper_work w2;
    stepper_work_init(&w2, s->n);
    sim_rhs_ctx c = sim_ctx(s);
    double ya[STEPPER_MAX_DIM], fa[STEPPER_MAX_DIM], yb[STEPPER_MAX_DIM], err[STEPPER_MAX_DIM];
    st = s->o.method->step(&w2, sim_rhs_var, &c, s->tau, s->y, s->f, b * dt, ya, err);
    c.damp = far;
    c.have_ct = 0;
    if (st == CAP_OK)
        st = sim_rhs_var(&c, s->tau + b * dt, ya, fa);
    if (st == CAP_OK && b < 1.0)
        st = s->o.method->step(&w2, sim_rhs_var, &c, s->tau + b * dt, ya, fa, (1.0 - b) * dt, yb,
                               err);
    else
        memcpy(yb, ya, sizeof yb);
    s->count.evals += w2.evals + 1;
    if (st == CAP_OK)
        memcpy(y1 + 4, yb + 4, (size_t)(s->n - 4) * sizeof y1[0]);
    return st;
}

/* The tangent rows of f = J v at (t, y) in the current phase with damping side damp. */
int sim_tangent_f(sim *s, double t, const double *y, int damp, double *f)
{
    double fr[3], J[3][3];
    int st = jacobian_field(&s->p, t, y, s->phase, damp, fr, J, NULL);
    for (int j = 0; st == CAP_OK && j < 3; j++)
        for (int r = 0; r < 3; r++)
            f[4 + 3 * j + r] =
                J[r][0] * y[4 + 3 * j] + J[r][1] * y[5 + 3 * j] + J[r][2] * y[6 + 3 * j];
    return st;
}

/*
 * The longest step the tangents can take from the current state: 0.8 of the method's stability
 * interval (stepper.h stab_real) over the Jacobian's infinity norm, a bound on its spectral
 * radius. The step-size control looks at the state alone (so that the state keeps a plain run's
 * bits); with stiff damping (nu = 1e5: an eigenvalue near -nu) a state at rest on its slow
 * manifold lets the steps grow to the edge of the stability interval, where the explicit method
 * multiplies the fast tangent by |R| >= 1 each step instead of damping it (one period at
 * nu = 1e6 made the multiplier exp(-nu T) = 0 into -2014). Below that edge this cap never binds.
 */
double sim_tangent_max_step(const sim *s)
{
    double x = s->o.method->stab_real, f[3], J[3][3];
    if (s->n == STEPPER_DIM || !(x > 0) ||
        jacobian_field(&s->p, s->tau, s->y, s->phase, s->damp, f, J, NULL) != CAP_OK)
        return HUGE_VAL;
    double norm = 0;
    for (int r = 0; r < 3; r++)
        norm = fmax(norm, fabs(J[r][0]) + fabs(J[r][1]) + fabs(J[r][2]));
    return norm > 0 ? 0.8 * x / norm : HUGE_VAL;
}

/* After a variational step of dt to y1 (f1 valid in the work): cut its tangents at theta' = 0
 * if it crossed there, and then make f1's tangent rows those of the side it ends on. */
int sim_tangent_step_end(sim *s, double dt, double *y1, int *fside)
{
    *fside = s->damp;
    if (s->n == STEPPER_DIM || s->p.nu_p == s->p.nu_m)
        return CAP_OK;
    int far = sim_side_at(s, s->tau + dt, y1);
    if (far == s->damp)
        return CAP_OK;
    int st = tangent_cut(s, dt, y1);
    if (st == CAP_OK)
        st = sim_tangent_f(s, s->tau + dt, y1, far, s->w.f1);
    *fside = far;
    return st;
}

int sim_is_variational(const sim *s)
{
    return s->n > STEPPER_DIM;
}

void sim_tangent_reset(sim *s)
{
    sim_tangent_identity(s);
    s->vstatus = CAP_OK;
    sim_tangent_project(s);
    s->fside = 2; /* f's tangent rows are stale: the next step recomputes them */
}

void sim_tangent_set(sim *s, const double P[9])
{
    if (s->n == STEPPER_DIM)
        return;
    for (int j = 0; j < 3; j++)
        for (int r = 0; r < 3; r++)
            s->y[4 + 3 * j + r] = P[3 * r + j];
    s->vstatus = CAP_OK;
    sim_tangent_project(s);
    s->fside = 2;
}

void sim_tangent(const sim *s, double P[9])
{
    for (int r = 0; r < 3; r++)
        for (int j = 0; j < 3; j++)
            P[3 * r + j] = s->n > STEPPER_DIM ? s->y[4 + 3 * j + r] : (double)(r == j);
}

int sim_tangent_status(const sim *s, double *tau)
{
    if (tau)
        *tau = s->vtau;
    return s->vstatus;
}
