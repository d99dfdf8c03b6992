/*
 * The two stability columns of a sweep or map point (stability.h): Newton's method on the
 * run's own period from its final state (a few variational periods when the run has settled),
 * then Benettin's method over as many periods as the run recorded (about 2.6 times their cost),
 * or (STABILITY_FLOQUET, for a run with a period) the exponent its largest multiplier gives.
 * X is set to 0: it never enters the dynamics.
 */
#include "stability.h"
#include "floquet.h"
#include "lyapunov.h"
#include "status.h"

#include <math.h>
#include <string.h>

int stability_columns(const capsule_params *p, const run_config *rc, const steady_summary *s,
                      int mode, int (*cancel)(void *user), void *cancel_user,
                      double *max_multiplier, double *lyapunov_max)
{
    *max_multiplier = *lyapunov_max = NAN;
    if (s->status != CAP_OK || p->friction == FRICTION_SIGN)
        return CAP_OK;
    double y0[4];
    memcpy(y0, s->final_state, sizeof y0);
    y0[2] = 0.0;
    if (s->landed && s->land.period == s->period && s->land.m_off <= 1e-9) {
        *max_multiplier = s->land.mod[0]; /* the orbit the run landed on (landing.h) */
    } else if (s->period > 0) {
        floquet_config fc;
        floquet_config_default(&fc);
        fc.period = s->period;
        fc.opt = rc->opt;
        fc.cancel = cancel;
        fc.cancel_user = cancel_user;
        floquet_result f;
        /* of the s->period-period map, also when the orbit's least period divides it */
        int st = floquet_solve(p, &fc, y0, &f);
        if (st == CAP_CANCELLED)
            return st;
        if (st == CAP_OK)
            *max_multiplier = pow(f.mod[0], (double)s->period / f.period);
    }
    if (mode == STABILITY_FLOQUET && s->period > 0 && *max_multiplier > 0) {
        *lyapunov_max = log(*max_multiplier) / (s->period * params_period(p));
        return CAP_OK;
    }
    lyapunov_config lc;
    lyapunov_config_on(&lc, rc->periods, &rc->opt, cancel, cancel_user);
    lyapunov_result l;
    int st = lyapunov_run(p, &lc, y0, &l);
    if (st == CAP_CANCELLED) {
        *max_multiplier = NAN;
        return st;
    }
    if (st == CAP_OK)
        *lyapunov_max = l.exponent[0];
    return CAP_OK;
}

int stability_point(const capsule_params *p, const run_config *rc, const steady_summary *s,
                    int stability, int attractors, int (*cancel)(void *user), void *cancel_user,
                    double *max_multiplier, double *lyapunov_max, attractor_brief *b)
{
    int st = CAP_OK;
    if (stability)
        st = stability_columns(p, rc, s, stability, cancel, cancel_user, max_multiplier,
                               lyapunov_max);
    if (st == CAP_OK && attractors) {
        attractor_config ac;
        attractor_config_default(&ac);
        ac.opt = rc->opt;
        ac.cancel = cancel;
        ac.cancel_user = cancel_user;
        ac.rough_multipliers = 1; /* a brief's max_multiplier: within about 1e-5 is enough */
        st = attractor_brief_run(p, &ac, s, b);
    }
    return st;
}
