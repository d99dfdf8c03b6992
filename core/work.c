/*
 * Work estimates (work.h). The adaptive formula was fitted to measured runs of Table 1 PS1
 * (dop853 at 1e-11: about 60 evaluations per unit tau per unit rate; dopri5 about 113) and to
 * the damping and frequency extremes (nu = 100, 1000; omega = 0.01): within a factor of about
 * 3, which is all a limit in orders of magnitude needs.
 */
#include "work.h"

#include <math.h>

static const stepper_type *method_of(const sim_options *o)
{
    return o && o->method ? o->method : &stepper_dop853;
}

/* The fixed step the driver will use (sim.c: dt <= 0 means T/1000). */
static double fixed_dt(const capsule_params *p, const sim_options *o)
{
    return o && o->dt > 0 ? o->dt : params_period(p) / 1000.0;
}

double work_estimate(const capsule_params *p, const sim_options *o, double tau_span)
{
    if (!isfinite(tau_span))
        return HUGE_VAL;
    if (tau_span <= 0)
        return 0;
    const stepper_type *m = method_of(o);
    if (!m->adaptive) {
        double stages = m->order >= 4 ? 4 : 1;
        return tau_span / fixed_dt(p, o) * stages;
    }
    double tol = o && o->tol > 0 ? o->tol : 1e-11;
    double base = m->order >= 8 ? 60 : 113;
    double per = base * pow(1e-11 / tol, 1.0 / (m->order > 0 ? m->order : 1));
    double nu = fmax(p->nu_p, p->nu_m);
    double rate = fmax(1.0, fmax(p->omega, nu / 4));
    return tau_span * rate * per;
}

double work_tau_rounding(double tau_end)
{
    double t = fabs(tau_end);
    return isfinite(t) ? nextafter(t, HUGE_VAL) - t : HUGE_VAL;
}

int work_step_advances(const capsule_params *p, const sim_options *o, double tau_end)
{
    const stepper_type *m = method_of(o);
    /* a step must be a thousand roundings of tau or more: fixed ones dt, adaptive ones at
     * least of the motion's own scale, 1e-3 in tau */
    double step = m->adaptive ? 1.0 : fixed_dt(p, o);
    return work_tau_rounding(tau_end) <= 1e-3 * step;
}
