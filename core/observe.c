/*
 * The step observer (observe.h). Each accepted step [t0, t1] is one phase throughout, so the
 * stuck time is a matter of adding step lengths, split at the Poincare times and at tau_w.
 * Samples and points inside a step come from the dense output; the grid points are computed
 * as origin + k dts, never accumulated, so they do not drift. A sample that falls within
 * 1e-12 dts after the step end is taken at the step end, not lost to rounding.
 */
#include "observe.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

void observe_init(observe *o)
{
    memset(o, 0, sizeof *o);
    o->tau_w = HUGE_VAL;
    o->theta_min = HUGE_VAL;
    o->theta_max = -HUGE_VAL;
}

void observe_samples(observe *o, trajectory *traj, double origin, double dts, long next)
{
    o->traj = traj;
    o->origin = origin;
    o->dts = dts;
    o->next = next;
}

void observe_points(observe *o, double T, long next_pc)
{
    o->T = T;
    o->next_pc = next_pc;
    o->pc_stuck = 0;
}

void observe_window(observe *o, double tau_w)
{
    o->tau_w = tau_w;
    o->have_start = 0;
}

void observe_extend(observe *o, double theta)
{
    if (theta < o->theta_min)
        o->theta_min = theta;
    if (theta > o->theta_max)
        o->theta_max = theta;
}

static int stopped(observe *o, int err)
{
    o->err = err;
    return err;
}

static int take_samples(observe *o, const sim *s, double t0, double t1)
{
    if (!(o->dts > 0) || (!o->traj && !o->on_sample))
        return 0;
    for (;;) {
        double t = o->origin + (double)o->next * o->dts, y[4];
        if (!(t <= t1 + 1e-12 * o->dts))
            return 0;
        t = fmin(fmax(t, t0), t1);
        sim_dense(s, t, y);
        int pst = o->traj ? traj_push(o->traj, sim_params(s), t, y, sim_phase(s)) : CAP_OK;
        if (pst)
            return stopped(o, pst);
        if (o->on_sample) {
            int st = o->on_sample(o->user, t, y, sim_phase(s));
            if (st)
                return stopped(o, st);
        }
        o->next++;
    }
}

static int take_points(observe *o, const sim *s, int stuck, double t0, double t1)
{
    if (!(o->T > 0))
        return 0;
    double a = t0;
    while ((double)o->next_pc * o->T <= t1) {
        double tp = (double)o->next_pc * o->T, y[4];
        if (stuck && tp > a)
            o->pc_stuck += tp - a;
        a = tp > a ? tp : a;
        sim_dense(s, tp, y);
        if (o->on_point) {
            int st = o->on_point(o->user, tp, y, o->pc_stuck);
            if (st)
                return stopped(o, st);
        }
        o->pc_stuck = 0;
        o->next_pc++;
    }
    if (stuck && t1 > a)
        o->pc_stuck += t1 - a;
    return 0;
}

static double extremum(const sim *s, double a, double b, double ga, double gb);

static void watch_window(observe *o, const sim *s, int stuck, double t0, double t1)
{
    if (t1 < o->tau_w)
        return;
    double a = fmax(t0, o->tau_w), b = t1, ya[4], yb[4];
    sim_dense(s, a, ya);
    if (!o->have_start) {
        o->X_start = ya[2];
        o->have_start = 1;
    }
    if (stuck)
        o->stuck += b - a;
    sim_dense(s, b, yb);
    observe_extend(o, ya[0]);
    observe_extend(o, yb[0]);
    if ((ya[1] > 0) != (yb[1] > 0)) /* an extremum of theta inside: the root of theta' */
        observe_extend(o, extremum(s, a, b, ya[1], yb[1]));
}

/*
 * theta at the root of theta' in [a, b] (theta'(a), theta'(b) of opposite signs), on the dense
 * output. theta is flat there, so an instant off by dt changes it by |theta''| dt^2 / 2:
 * locating the root to 1e-9 in tau leaves theta exact to rounding. Illinois regula falsi
 * (halving the weight of an end kept twice) gets there in a handful of evaluations, where
 * bisection to 1e-13 took 60.
 */
static double extremum(const sim *s, double a, double b, double ga, double gb)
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
    sim_dense(s, t, y);
    return y[0];
}

int observe_on_step(void *user, const sim *s, double t0, double t1)
{
    observe *o = user;
    int stuck = sim_phase(s) == PHASE_STICK && sim_params(s)->friction == FRICTION_EXACT;
    if (take_samples(o, s, t0, t1) || take_points(o, s, stuck, t0, t1))
        return o->err;
    watch_window(o, s, stuck, t0, t1);
    if (o->on_progress && o->on_progress(o->progress_user, t1))
        return stopped(o, CAP_CANCELLED);
    return 0;
}

int observe_on_event(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)from;
    observe *o = user;
    if (o->traj && o->dts > 0 && tau >= o->origin && traj_event(o->traj, tau, to))
        return stopped(o, CAP_ENOMEM);
    return 0;
}

sim_observer observe_sim(observe *o)
{
    sim_observer obs = {o, observe_on_step, observe_on_event};
    return obs;
}
