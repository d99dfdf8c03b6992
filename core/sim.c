/*
 * The driver (its events in sim_event.c). Each call of sim_advance_to() takes steps in the current
 * phase, clipped to the end time (so Poincare samples at tau = nT are exact). After each trial step
 * it evaluates the phase's event functions at the step end:
 *
 *   slip s:    g = s X'                         (X' reaches 0)
 *   stick:     g = D + mu_m N,  g = mu_p N - D  (D leaves the friction band)
 *   any phase: g = N                            (lift-off)
 *
 * When one turns negative the crossing is bracketed to event_tol, either on the stepper's
 * dense output (the state at the event is then the dense output's at the far side of the
 * bracket) or by bisecting the step itself (re-stepping, and the step is retaken to the far
 * side of the bracket). Every step is also looked at inside (dip_inside), since an event
 * function can cross zero and come back within one step (a short slip inside a long stuck step).
 * The new phase follows docs/MODEL.md 2.2. In friction = sign mode there are no stick events: the
 * right-hand side uses Sign(X') with Sign(0) = 0 as in the paper. The stepper (stepper.h) takes
 * each trial step and the step-size control (control.h) accepts or rejects it and picks the next
 * size; the driver keeps only the end times and the events.
 *
 * A variational run (options.variational) integrates the state with the three columns of Phi,
 * n = 13, with the same stepper; the error norm is the state's alone, so the steps, and the
 * state's bits, are those of a plain run. What is particular to it is in sim_tangent.c: the
 * tangents' right-hand side, the saltation matrices at the switches, the cut at theta' = 0.
 */
#include "sim.h"
#include "control.h"
#include "jacobian.h"
#include "sim_impl.h"
#include "status.h"
#include "trig.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void sim_options_default(sim_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = &stepper_dop853;
    o->tol = 1e-11;
    o->event_tol = 1e-12;
    o->locate = SIM_LOCATE_DENSE;
}

static void fill_options(sim *s, const sim_options *o)
{
    if (o)
        s->o = *o;
    else
        sim_options_default(&s->o);
    if (!s->o.method)
        s->o.method = &stepper_dop853;
    if (!(s->o.tol > 0))
        s->o.tol = 1e-11;
    if (!(s->o.event_tol > 0))
        s->o.event_tol = 1e-12;
    s->T = params_period(&s->p);
    if (!(s->o.dt > 0))
        s->o.dt = s->T / 1000.0;
    if (!(s->o.max_step > 0))
        s->o.max_step = s->T / 10.0;
    control_init(&s->ctl, s->o.tol, s->o.method->order, s->T);
}

static int eval_f(sim *s)
{
    if (s->n > STEPPER_DIM)
        s->fside = s->damp = sim_side_at(s, s->tau, s->y);
    sim_rhs_ctx c = sim_ctx(s);
    s->count.evals++;
    return sim_rhs_of(s)(&c, s->tau, s->y, s->f);
}

/* Phase to start in at rest (X' = 0), docs/MODEL.md 2.2. */
static int decide_rest_phase(const sim *s, double tau, const double y[4])
{
    if (s->p.friction == FRICTION_SIGN)
        return PHASE_STICK;
    int ph = model_rest_phase(&s->p, tau, y);
    if (ph != PHASE_STICK) {
        /* the slip must accelerate the way it goes; if not, stay stuck and let the band
         * events decide on the next step */
        model_eval e;
        if (model_eval_phase(&s->p, tau, y, ph, &e) == CAP_OK && ph * e.Xdd < 0)
            ph = PHASE_STICK;
    }
    return ph;
}

/* The rest rule's margin test and the slip's acceleration disagree only where the margin is
 * zero to rounding (X'' = margin / Delta, docs/MODEL.md 2.1): slip ended on the band's edge, a
 * corner of the flow map with no saltation matrix. */
static int rest_on_edge(const sim *s, double tau, const double y[4], int ph)
{
    return ph == PHASE_STICK && model_rest_phase(&s->p, tau, y) != PHASE_STICK;
}

static int fail(sim *s, int status, double tau)
{
    s->status = status;
    s->status_tau = tau;
    return status;
}

static int finite4(const double y[4]);

/* The method's dense output was prepared on the last step (DOP853's extra stages). */
static int dense_prepared(const sim *s)
{
    const stepper_type *m = s->o.method;
    return m->dense_prepared && m->dense_prepared(&s->w);
}

static int start(sim *s)
{
    s->g_valid = 0;
    s->status = CAP_OK;
    s->status_tau = 0;
    if (s->p.friction == FRICTION_SIGN)
        s->phase = s->y[3] > 0 ? PHASE_FWD : s->y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    else if (s->y[3] == 0.0)
        s->phase = decide_rest_phase(s, s->tau, s->y);
    else
        s->phase = s->y[3] > 0 ? PHASE_FWD : PHASE_BWD;
    s->vstatus = CAP_OK;
    s->vtau = 0;
    sim_tangent_project(s);
    int st = eval_f(s);
    if (st)
        return fail(s, st, s->tau);
    model_eval e;
    model_eval_phase(&s->p, s->tau, s->y, s->phase, &e);
    if (!finite4(s->y) || !isfinite(e.N) || !finite4(s->f))
        return fail(s, CAP_NONFINITE, s->tau);
    if (!(e.N > 0))
        return fail(s, CAP_LIFTOFF, s->tau);
    return CAP_OK;
}

void sim_reset(sim *s)
{
    double y[4] = {s->p.theta0, s->p.dtheta0, s->p.X0, s->p.dX0};
    memset(&s->count, 0, sizeof s->count);
    s->w.evals = 0;
    sim_set_state(s, 0.0, y);
}

void sim_set_state(sim *s, double tau, const double y[4])
{
    s->tau = tau;
    s->anchor = tau;
    memcpy(s->y, y, 4 * sizeof s->y[0]);
    sim_tangent_identity(s);
    s->h = s->o.method->adaptive ? fmin(s->o.max_step, 1e-3 * s->T) : s->o.dt;
    start(s);
}

sim *sim_new(const capsule_params *p, const sim_options *o)
{
    char err[160];
    if (params_validate(p, err, sizeof err) != CAP_OK)
        return NULL;
    sim *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->p = *p;
    fill_options(s, o);
    if (s->o.variational && p->friction == FRICTION_SIGN) {
        free(s);
        return NULL;
    }
    s->n = s->o.variational ? STEPPER_MAX_DIM : STEPPER_DIM;
    stepper_work_init(&s->w, s->n);
    sim_reset(s);
    return s;
}

void sim_free(sim *s)
{
    free(s);
}

int sim_set_params(sim *s, const capsule_params *p)
{
    s->anchor = s->tau;
    char err[160];
    if (params_validate(p, err, sizeof err) != CAP_OK)
        return CAP_EINVAL;
    if (s->n > STEPPER_DIM && p->friction == FRICTION_SIGN)
        return CAP_EINVAL;
    s->p = *p;
    double dt = s->o.dt;
    fill_options(s, &s->o);
    s->o.dt = dt;
    if (s->phase == PHASE_STICK && s->p.friction == FRICTION_EXACT)
        s->phase = decide_rest_phase(s, s->tau, s->y);
    else if (s->p.friction == FRICTION_SIGN)
        s->phase = s->y[3] > 0 ? PHASE_FWD : s->y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    else if (s->y[3] == 0.0)
        s->phase = decide_rest_phase(s, s->tau, s->y);
    s->status = CAP_OK;
    s->g_valid = 0;
    s->vstatus = CAP_OK;
    sim_tangent_identity(s);
    sim_tangent_project(s);
    int st = eval_f(s);
    return st ? fail(s, st, s->tau) : CAP_OK;
}

int sim_set_options(sim *s, const sim_options *o)
{
    s->anchor = s->tau;
    if (!o || !o->method || (o->variational && s->p.friction == FRICTION_SIGN))
        return CAP_EINVAL;
    int n = o->variational ? STEPPER_MAX_DIM : STEPPER_DIM;
    fill_options(s, o);
    s->g_valid = 0;
    s->h = s->o.method->adaptive ? fmin(s->o.max_step, 1e-3 * s->T) : s->o.dt;
    if (n == s->n)
        return CAP_OK;
    s->n = n;
    stepper_work_init(&s->w, n);
    sim_tangent_reset(s);
    int st = eval_f(s);
    return st ? fail(s, st, s->tau) : CAP_OK;
}

static int finite4(const double y[4])
{
    return isfinite(y[0]) && isfinite(y[1]) && isfinite(y[2]) && isfinite(y[3]);
}

/* Switch phase after an event of kind j at the current state. */
static int switch_phase(sim *s, int j, const sim_observer *obs)
{
    int from = s->phase, to;
    if (j == EV_N)
        return fail(s, CAP_LIFTOFF, s->tau);
    if (from == PHASE_STICK) {
        to = j == EV_HI ? PHASE_FWD : PHASE_BWD;
    } else {
        s->y[3] = 0.0;
        to = decide_rest_phase(s, s->tau, s->y);
    }
    if (s->n > STEPPER_DIM) {
        if (rest_on_edge(s, s->tau, s->y, to))
            sim_tangent_fail(s, CAP_GRAZING);
        sim_tangent_switch(s, from, to);
    }
    s->phase = to;
    s->count.events++;
    int st = eval_f(s);
    if (st)
        return fail(s, st, s->tau);
    if (obs && obs->on_event && obs->on_event(obs->user, s, s->tau, from, to))
        return fail(s, CAP_CANCELLED, s->tau);
    return CAP_OK;
}

/* A trial step that was rejected: take it again with the new s->h. */
enum { STEP_RETRY = -1 };

/*
 * One trial step from s->tau toward tau_end (clipped to it): y1 and err, the step *dt and
 * whether it was clipped. CAP_OK when the step is accepted, STEP_RETRY when the control
 * rejected it (or a Delta = 0 or non-finite trial it can shorten), else the failure.
 */
static int trial_step(sim *s, sim_rhs_ctx *c, stepper_rhs fn, double tau_end, double *dtp,
                      int *clipped, double *y1, double *err)
{
    const stepper_type *m = s->o.method;
    double rem = tau_end - s->tau;
    double dt = m->adaptive ? fmin(s->h, s->o.max_step) : s->o.dt;
    c->phase = s->phase;
    if (s->n > STEPPER_DIM) {
        c->damp = s->damp = sim_side_at(s, s->tau, s->y);
        if (s->damp != s->fside) {
            if (sim_tangent_f(s, s->tau, s->y, s->damp, s->f) != CAP_OK)
                return fail(s, CAP_DELTA, s->tau);
            s->fside = s->damp;
        }
        if (m->adaptive) /* the tangents' stability, which the control does not see */
            dt = fmin(dt, sim_tangent_max_step(s));
    }
    *clipped = 0;
    if (dt >= rem * (1.0 - 1e-12) || rem - dt < 1e-9 * dt) {
        dt = rem;
        *clipped = 1;
    }
    *dtp = dt;
    if (!(s->tau + dt > s->tau)) /* a step below tau's rounding: tau would never advance */
        return fail(s, CAP_STEPSIZE, s->tau);
    long before = s->w.evals;
    int st = m->step(&s->w, fn, c, s->tau, s->y, s->f, dt, y1, err);
    s->count.evals += s->w.evals - before;
    if (st == CAP_DELTA && m->adaptive && control_retry(&s->ctl, dt, &s->h)) {
        s->count.rejected++;
        return STEP_RETRY;
    }
    if (st)
        return fail(s, st, s->tau);
    if (!finite4(y1)) {
        if (m->adaptive && control_retry(&s->ctl, dt, &s->h)) {
            s->count.rejected++;
            return STEP_RETRY;
        }
        return fail(s, CAP_NONFINITE, s->tau + dt);
    }
    if (m->adaptive) {
        double en = control_norm(&s->ctl, 4, s->y, y1, err, m->err_low ? m->err_low(&s->w) : NULL);
        int verdict = control_adjust(&s->ctl, en, dt, s->h, *clipped, &s->h);
        if (verdict != CONTROL_ACCEPT)
            s->count.rejected++;
        if (verdict == CONTROL_REJECT)
            return STEP_RETRY;
        /* below the smallest step: give up, except in the paper's Sign mode, whose
         * chattering at X' = 0 has no small enough step; there the step is taken */
        if (verdict == CONTROL_TOO_SMALL && s->p.friction != FRICTION_SIGN)
            return fail(s, CAP_STEPSIZE, s->tau);
    }
    return CAP_OK;
}

/*
 * f at the step end (s->w.f1, unless the method has it), and with exact friction the event
 * values there from the same force evaluation into g1 (*have_g1 = 1; the rhs in sign mode uses
 * sign(X')'s phase: kept apart). CAP_OK or the failure.
 */
static int step_end_values(sim *s, sim_rhs_ctx *c, double dt, const double *y1, double g1[3],
                           int *have_g1)
{
    *have_g1 = 0;
    if (s->w.f1_valid)
        return CAP_OK;
    s->count.evals++;
    int st;
    if (s->p.friction == FRICTION_EXACT) {
        model_eval e;
        st = sim_eval_at(s, s->tau + dt, y1, s->phase, &e);
        if (!st) {
            model_rhs_from(&s->p, y1, s->phase, &e, s->w.f1);
            sim_events_from(s, s->phase, y1, &e, g1);
            *have_g1 = 1;
            if (s->n > STEPPER_DIM)
                st = sim_tangent_f(s, s->tau + dt, y1, s->damp, s->w.f1);
        }
    } else {
        st = sim_rhs(c, s->tau + dt, y1, s->w.f1);
    }
    if (st)
        return fail(s, st, s->tau + dt);
    s->w.f1_valid = 1;
    return CAP_OK;
}

/*
 * The first event inside the step: *first its index (-1: none), *ufirst its place as a
 * fraction of dt. g at the step start is the previous step's end value (same phase, same
 * state), so each step evaluates the forces once. CAP_OK or the failure.
 */
static int first_event(sim *s, double dt, const double *y1, double g1[3], int have_g1, int *first,
                       double *ufirst)
{
    double *g0 = s->g;
    if (!s->g_valid) {
        s->ng = sim_events_eval(s, s->phase, s->tau, s->y, s->g);
        s->g_valid = 1;
    }
    int ne = s->ng, st;
    if (!have_g1)
        sim_events_eval(s, s->phase, s->tau + dt, y1, g1);
    *first = -1;
    *ufirst = 2.0;
    for (int j = 0; j < ne; j++) {
        if (!sim_triggered(j, g0[j], g1[j]))
            continue;
        double ub;
        st = sim_locate(s, j, dt, g0[j], g1[j], 1.0, &ub);
        if (st)
            return fail(s, st, s->tau);
        if (ub < *ufirst) {
            *ufirst = ub;
            *first = j;
        }
    }
    if (s->p.friction == FRICTION_EXACT) {
        st = sim_dip_inside(s, dt, g0, g1, ne, first, ufirst);
        if (st)
            return fail(s, st, s->tau);
    }
    return CAP_OK;
}

/*
 * Go to event `first` at ufirst dt into the step, tell the observer and switch the phase.
 * CAP_OK to go on, CAP_PAUSED when the observer asked for a pause, else the failure.
 */
static int event_step(sim *s, sim_rhs_ctx *c, stepper_rhs fn, int first, double ufirst, double dt,
                      double tau_end, const sim_observer *obs, int *fside, int *stalls)
{
    const int n = s->n;
    double dte = ufirst * dt;
    double ye[STEPPER_MAX_DIM], ys[4];
    int st;
    /* located on the dense output: the state at the event is the dense output's, no step
     * retaken to it (a variational run retakes it for Phi and keeps the same state). Not with
     * nu_p != nu_m: the field has a kink at theta' = 0, and the interpolant across one is less
     * accurate than a step to the event. */
    int dense = s->o.locate == SIM_LOCATE_DENSE && dense_prepared(s) && s->p.nu_p == s->p.nu_m;
    if (dense)
        sim_dense4(s, ufirst, ys);
    if (!dense || n > STEPPER_DIM) {
        st = sim_restep(s, dte, ye);
        if (st)
            return fail(s, st, s->tau);
        if (!s->w.f1_valid) {
            s->count.evals++;
            fn(c, s->tau + dte, ye, s->w.f1);
            s->w.f1_valid = 1;
        }
    }
    if (dense)
        memcpy(ye, ys, sizeof ys);
    if ((st = sim_tangent_step_end(s, dte, ye, fside)))
        return fail(s, st, s->tau);
    double t0 = s->tau;
    s->tau = t0 + dte;
    memcpy(s->y, ye, (size_t)n * sizeof ye[0]);
    s->count.steps++;
    int ob = obs && obs->on_step ? obs->on_step(obs->user, s, t0, s->tau) : 0;
    if (ob && ob != SIM_STEP_PAUSE)
        return fail(s, CAP_CANCELLED, s->tau);
    s->g_valid = 0;
    st = switch_phase(s, first, obs);
    if (st)
        return st;
    if (ob == SIM_STEP_PAUSE && s->tau < tau_end)
        return CAP_PAUSED;
    if (dte < 1e-9) {
        if (++*stalls > 64)
            return fail(s, CAP_STEPSIZE, s->tau);
    } else {
        *stalls = 0;
    }
    return CAP_OK;
}

/* Take the whole step: the state, f and g at its end, the phase of sign mode; then the
 * observer. CAP_OK to go on, CAP_PAUSED, or CAP_CANCELLED when the observer stops the run. */
static int accept_step(sim *s, double dt, int clipped, double tau_end, const double *y1,
                       const double g1[3], int fside, const sim_observer *obs)
{
    double t0 = s->tau;
    s->tau = clipped ? tau_end : t0 + dt;
    memcpy(s->y, y1, (size_t)s->n * sizeof y1[0]);
    memcpy(s->f, s->w.f1, (size_t)s->n * sizeof y1[0]);
    s->fside = fside;
    memcpy(s->g, g1, 3 * sizeof g1[0]);
    if (s->p.friction == FRICTION_SIGN) {
        int ph = s->y[3] > 0 ? PHASE_FWD : s->y[3] < 0 ? PHASE_BWD : PHASE_STICK;
        if (ph != s->phase)
            s->g_valid = 0;
        s->phase = ph;
    }
    s->count.steps++;
    int ob = obs && obs->on_step ? obs->on_step(obs->user, s, t0, s->tau) : 0;
    if (ob == SIM_STEP_PAUSE && s->tau < tau_end)
        return CAP_PAUSED;
    if (ob && ob != SIM_STEP_PAUSE)
        return fail(s, CAP_CANCELLED, s->tau);
    return CAP_OK;
}

int sim_advance_to(sim *s, double tau_end, const sim_observer *obs)
{
    const stepper_rhs fn = sim_rhs_of(s);
    sim_rhs_ctx c = sim_ctx(s);
    int stalls = 0;
    if (s->status)
        return s->status;
    while (s->tau < tau_end) {
        double dt, y1[STEPPER_MAX_DIM], err[STEPPER_MAX_DIM], g1[3], ufirst;
        int clipped, have_g1, fside, first;
        int st = trial_step(s, &c, fn, tau_end, &dt, &clipped, y1, err);
        if (st == STEP_RETRY)
            continue;
        if (st)
            return st;
        if ((st = step_end_values(s, &c, dt, y1, g1, &have_g1)))
            return st;
        if ((st = sim_tangent_step_end(s, dt, y1, &fside)))
            return fail(s, st, s->tau);
        if ((st = first_event(s, dt, y1, g1, have_g1, &first, &ufirst)))
            return st;
        if (first >= 0) {
            if ((st = event_step(s, &c, fn, first, ufirst, dt, tau_end, obs, &fside, &stalls)))
                return st;
            continue;
        }
        stalls = 0;
        if ((st = accept_step(s, dt, clipped, tau_end, y1, g1, fside, obs)))
            return st;
    }
    return CAP_OK;
}

double sim_quantum(const sim *s)
{
    return s->T / SIM_QUANTA_PER_PERIOD;
}

double sim_next_stop(const sim *s)
{
    double q = sim_quantum(s);
    double k = floor((s->tau - s->anchor) / q) + 1.0;
    /* the smallest grid point above tau, also when a pause left tau a rounding error below
     * one (the division may round up to it) */
    while (k > 1.0 && s->anchor + (k - 1.0) * q > s->tau)
        k -= 1.0;
    double next = s->anchor + k * q;
    if (next <= s->tau)
        next = s->anchor + (k + 1.0) * q;
    return next;
}

int sim_advance_quantum(sim *s, const sim_observer *obs)
{
    return sim_advance_to(s, sim_next_stop(s), obs);
}

double sim_tau(const sim *s)
{
    return s->tau;
}
void sim_state(const sim *s, double y[4])
{
    memcpy(y, s->y, 4 * sizeof y[0]);
}
int sim_phase(const sim *s)
{
    return s->phase;
}
int sim_status(const sim *s)
{
    return s->status;
}
double sim_status_tau(const sim *s)
{
    return s->status_tau;
}
const capsule_params *sim_params(const sim *s)
{
    return &s->p;
}
const sim_options *sim_opts(const sim *s)
{
    return &s->o;
}
void sim_dense(const sim *s, double t, double y[4])
{
    double u = s->w.dt > 0 ? (t - s->w.t0) / s->w.dt : 0.0;
    if (u <= 0.0) {
        memcpy(y, s->w.y0, 4 * sizeof y[0]);
        return;
    }
    if (u >= 1.0) {
        memcpy(y, s->w.y1, 4 * sizeof y[0]);
        return;
    }
    sim_dense_ready((sim *)s);
    sim_dense4(s, u, y);
}
/*
 * The root of theta' in [a, b] on the dense output (theta'(a), theta'(b) of opposite signs).
 * theta is flat there, so an instant off by dt changes it by |theta''| dt^2 / 2: locating the
 * root to 1e-9 in tau leaves theta exact to rounding, and so does an integral split there.
 * Illinois regula falsi (halving the weight of an end kept twice) gets there in a handful of
 * evaluations, where bisection to 1e-13 took 60.
 */
double sim_dense_turn(const sim *s, double a, double b, double ga, double gb)
{
    double y[4], t = 0.5 * (a + b);
    int side = 0;
    for (int i = 0; i < 40 && b - a > 1e-9; i++) {
        t = (ga - gb) != 0 ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
        if (!(t > a && t < b))
            t = 0.5 * (a + b);
        sim_dense(s, t, y);
        if ((y[1] > 0) == (ga > 0)) {
            a = t;
            ga = y[1];
            if (side == 1)
                gb *= 0.5;
            side = 1;
        } else {
            b = t;
            gb = y[1];
            if (side == -1)
                ga *= 0.5;
            side = -1;
        }
        if (fabs(y[1]) < 1e-14) /* theta is then off by theta'^2 / (2 theta''): nothing */
            break;
    }
    return t;
}

sim_counts sim_count(const sim *s)
{
    return s->count;
}
