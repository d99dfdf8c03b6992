/*
 * Timeline storage and playback (timeline.h). Playback never stops the integration anywhere
 * the live run did not: between changes it advances by quanta of the sim's stop grid, and a
 * change is reached with sim_advance_to(its tau), the grid point where the explorer applied
 * it. sim_set_params re-anchors the grid there, in both runs alike.
 */
#include "timeline.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void timeline_init(timeline *t)
{
    t->entries = NULL;
    t->n = 0;
}

void timeline_free(timeline *t)
{
    free(t->entries);
    timeline_init(t);
}

int timeline_add(timeline *t, double tau, int param, double value)
{
    if (!isfinite(tau) || tau < 0 || param < 0 || !params_info((size_t)param))
        return CAP_EINVAL;
    timeline_entry *e = realloc(t->entries, (t->n + 1) * sizeof *e);
    if (!e)
        return CAP_ENOMEM;
    t->entries = e;
    size_t k = t->n;
    while (k > 0 && e[k - 1].tau > tau) { /* after any entries at the same tau */
        e[k] = e[k - 1];
        k--;
    }
    e[k].tau = tau;
    e[k].param = param;
    e[k].value = value;
    t->n++;
    return CAP_OK;
}

int timeline_copy(timeline *dst, const timeline *src)
{
    timeline_free(dst);
    if (src->n == 0)
        return CAP_OK;
    dst->entries = malloc(src->n * sizeof *dst->entries);
    if (!dst->entries)
        return CAP_ENOMEM;
    memcpy(dst->entries, src->entries, src->n * sizeof *dst->entries);
    dst->n = src->n;
    return CAP_OK;
}

double timeline_last_tau(const timeline *t, double tau_end)
{
    double last = 0.0;
    for (size_t k = 0; k < t->n && t->entries[k].tau <= tau_end; k++)
        last = t->entries[k].tau;
    return last;
}

void timeline_final_params(const timeline *t, const capsule_params *start, double tau_end,
                           capsule_params *out)
{
    *out = *start;
    for (size_t k = 0; k < t->n && t->entries[k].tau <= tau_end; k++)
        params_set(out, t->entries[k].param, t->entries[k].value);
}

int timeline_change(sim *s, int param, double value)
{
    capsule_params p = *sim_params(s);
    if (params_set(&p, param, value) != CAP_OK)
        return CAP_EINVAL;
    return sim_set_params(s, &p);
}

int timeline_play_step(const timeline *t, size_t *next, sim *s, const sim_observer *obs)
{
    if (*next < t->n && t->entries[*next].tau <= sim_next_stop(s)) {
        const timeline_entry *e = &t->entries[*next];
        int st = sim_tau(s) < e->tau ? sim_advance_to(s, e->tau, obs) : CAP_OK;
        if (st)
            return st;
        ++*next;
        return timeline_change(s, e->param, e->value);
    }
    return sim_advance_quantum(s, obs);
}

int timeline_play(const timeline *t, size_t *next, sim *s, double tau_end, const sim_observer *obs)
{
    for (;;) {
        int st;
        if (*next < t->n && t->entries[*next].tau <= tau_end &&
            t->entries[*next].tau <= sim_next_stop(s))
            st = timeline_play_step(t, next, s, obs);
        else if (sim_next_stop(s) <= tau_end)
            st = sim_advance_quantum(s, obs);
        else
            break;
        if (st)
            return st;
    }
    return sim_tau(s) < tau_end ? sim_advance_to(s, tau_end, obs) : CAP_OK;
}
