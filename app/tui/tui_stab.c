/*
 * The explorer's live stability (tui_stab.h). tui_stab_compute hands core's attractor_identify
 * a one-point steady state (the Poincare point and the period the explorer detected): Newton's
 * method converges to the orbit and one pass along it gives the direction, or, without a period
 * (or when Newton does not converge), Benettin's method gives the largest exponent. The thread
 * is started per job and joined when it reports, so at most one is alive; its cancel flag is
 * asked after every integration step.
 */
#include "tui_stab.h"
#include "status.h"
#include "tui_clock.h"

#include <math.h>
#include <string.h>

static void unknown(tui_stability *out)
{
    memset(out, 0, sizeof *out);
    out->multiplier = out->lyapunov = NAN;
}

void tui_stab_init(tui_stab *w)
{
    memset(w, 0, sizeof *w);
    tui_job_init(&w->job);
    unknown(&w->res);
    unknown(&w->kept);
    w->asked_gen = w->res_gen = -1;
}

void tui_stab_compute(const capsule_params *p, const sim_options *opt, const double y0[4],
                      int period, int (*cancel)(void *), void *user, tui_stability *out)
{
    unknown(out);
    if (p->friction == FRICTION_SIGN) {
        out->known = 1; /* nothing to know: no stick events to linearise */
        return;
    }
    attractor_config c;
    attractor_config_default(&c);
    c.opt = *opt;
    c.opt.variational = 0;
    c.chaos_periods = TUI_STAB_LYAP_PERIODS;
    c.cancel = cancel;
    c.cancel_user = user;
    steady_summary s;
    memset(&s, 0, sizeof s);
    s.status = CAP_OK;
    s.period = period;
    s.npoincare = 1;
    memcpy(s.final_state, y0, sizeof s.final_state);
    attractor_orbit o;
    if (attractor_identify(p, &c, &s, &o) != CAP_OK)
        return;
    out->known = 1;
    if (o.cls == ATTR_PERIODIC) {
        out->multiplier = o.mod[0];
        attractor_kind(&o, out->attractor, sizeof out->attractor);
        out->direction = o.direction;
        out->period = o.period;
    } else if (o.cls != ATTR_STOPPED) {
        out->lyapunov = o.lyapunov;
        out->chaotic = o.cls == ATTR_CHAOTIC;
    }
}

static int cancelled(void *user)
{
    return atomic_load(&((tui_stab *)user)->job.cancel);
}

static void *job_thread(void *arg)
{
    tui_stab *w = arg;
    tui_stab_compute(&w->p, &w->opt, w->y0, w->period, cancelled, w, &w->res);
    tui_job_finish(&w->job);
    return NULL;
}

int tui_stab_start(tui_stab *w, const capsule_params *p, const sim_options *opt, const double y0[4],
                   int period, long gen)
{
    if (w->job.started)
        return -1;
    w->p = *p;
    w->opt = *opt;
    memcpy(w->y0, y0, sizeof w->y0);
    w->period = period;
    w->gen = gen;
    unknown(&w->res);
    return tui_job_start(&w->job, job_thread, w);
}

void tui_stab_frame(tui_stab *w, const capsule_params *p, const sim_options *opt,
                    const tui_record *rec, const tui_stats *st, int stopped, tui_stability *shown)
{
    if (memcmp(p, &w->seen_p, sizeof *p) != 0 || rec->pc_since < w->seen_pc) {
        w->cur_gen++;
        w->seen_p = *p;
        if (w->job.started)
            atomic_store(&w->job.cancel, 1); /* its answer would be of the old run */
    }
    w->seen_pc = rec->pc_since;
    if (tui_job_reap(&w->job) && w->gen == w->cur_gen && !atomic_load(&w->job.cancel)) {
        w->kept = w->res;
        w->res_gen = w->gen;
        w->res_period = w->period;
    }
    int want = st->period >= 0 && rec->pcn > 0 && rec->pc_since > 0 && !stopped;
    if (want && !w->job.started && (w->asked_gen != w->cur_gen || w->asked_period != st->period) &&
        tui_stab_start(w, p, opt, tui_record_pc(rec, 0), st->period, w->cur_gen) == 0) {
        w->asked_gen = w->cur_gen;
        w->asked_period = st->period;
    }
    if (w->res_gen == w->cur_gen && w->res_period == st->period)
        *shown = w->kept;
    else
        unknown(shown);
}
