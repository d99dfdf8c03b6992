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
    energy_init(&o->energy);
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
    energy_init(&o->energy);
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
    if (o->energy_on)
        energy_add(&o->energy, s, a, b);
    sim_dense(s, b, yb);
    observe_extend(o, ya[0]);
    observe_extend(o, yb[0]);
    if ((ya[1] > 0) != (yb[1] > 0)) { /* an extremum of theta inside: the root of theta' */
        double yt[4];
        sim_dense(s, sim_dense_turn(s, a, b, ya[1], yb[1]), yt);
        observe_extend(o, yt[0]);
    }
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
