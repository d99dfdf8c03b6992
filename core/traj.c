/*
 * Trajectories (traj.h): growable arrays of samples and phase switches. Each sample keeps the
 * forces of docs/MODEL.md 2 evaluated in its phase (in friction = sign mode, the phase of
 * sign(X')), so a CSV or a figure needs no second pass through the model. A trajectory either holds
 * its samples (at most TRAJ_MAX_HELD) or streams them to a sink (a CSV writer) and holds nothing.
 */
#include "traj.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void traj_init(trajectory *t)
{
    memset(t, 0, sizeof *t);
}

void traj_free(trajectory *t)
{
    free(t->s);
    free(t->ev_tau);
    free(t->ev_phase);
    traj_init(t);
}

void traj_stream(trajectory *t, traj_sink sink, void *user)
{
    t->sink = sink;
    t->sink_user = user;
}

int traj_push(trajectory *t, const capsule_params *p, double tau, const double y[4], int phase)
{
    traj_sample one;
    traj_sample *s = &one;
    if (!t->sink) {
        if (t->n == t->cap) {
            if (t->cap >= TRAJ_MAX_HELD)
                return CAP_ENOMEM;
            size_t nc = t->cap ? 2 * t->cap : 1024;
            traj_sample *ns = realloc(t->s, nc * sizeof *ns);
            if (!ns)
                return CAP_ENOMEM;
            t->s = ns;
            t->cap = nc;
        }
        s = &t->s[t->n];
    }
    t->n++;
    s->tau = tau;
    memcpy(s->y, y, sizeof s->y);
    s->phase = phase;
    model_eval e;
    int ph = phase;
    if (p->friction == FRICTION_SIGN)
        ph = y[3] > 0 ? PHASE_FWD : y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    if (model_eval_phase(p, tau, y, ph, &e) != CAP_OK)
        e.N = e.D = e.F = e.thdd = NAN;
    s->N = e.N;
    s->D = e.D;
    s->F = e.F;
    s->thdd = e.thdd;
    if (t->sink && t->sink(t->sink_user, s))
        return CAP_CANCELLED;
    return CAP_OK;
}

int traj_event(trajectory *t, double tau, int phase)
{
    if (t->sink)
        return CAP_OK;
    if (t->nev == t->evcap) {
        if (t->evcap >= TRAJ_MAX_HELD)
            return CAP_ENOMEM;
        size_t nc = t->evcap ? 2 * t->evcap : 256;
        double *nt = realloc(t->ev_tau, nc * sizeof *nt);
        if (!nt)
            return CAP_ENOMEM;
        t->ev_tau = nt;
        int *np = realloc(t->ev_phase, nc * sizeof *np);
        if (!np)
            return CAP_ENOMEM;
        t->ev_phase = np;
        t->evcap = nc;
    }
    t->ev_tau[t->nev] = tau;
    t->ev_phase[t->nev] = phase;
    t->nev++;
    return CAP_OK;
}
