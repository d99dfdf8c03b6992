/*
 * Timelines: parameter changes at given tau, as the explorer records them and a replay plays
 * them back. Playback integrates through the sim's stop grid (sim_advance_quantum, sim.h), as
 * the explorer does, and applies each change at its tau exactly, so a timeline recorded live
 * replays off-screen to the same state to the last bit.
 */
#ifndef CAPSULE_TIMELINE_H
#define CAPSULE_TIMELINE_H

#include <stddef.h>

#include "params.h"
#include "sim.h"

/* One change: at tau, set parameter `param` (table index) to value. */
typedef struct timeline_entry {
    double tau;
    int param;
    double value;
} timeline_entry;

/* The changes, sorted by tau (entries with the same tau in the order they were added). */
typedef struct timeline {
    timeline_entry *entries;
    size_t n;
} timeline;

/* An empty timeline; timeline_free releases the entries and leaves it empty. */
void timeline_init(timeline *t);
void timeline_free(timeline *t);
/* Add a change, keeping the order (after entries with the same tau); CAP_EINVAL for a tau
 * that is negative or not finite or an unknown parameter, CAP_ENOMEM. */
int timeline_add(timeline *t, double tau, int param, double value);
/* dst (initialised) becomes a copy of src; CAP_ENOMEM leaves dst empty. */
int timeline_copy(timeline *dst, const timeline *src);
/* tau of the last change with tau <= tau_end, or 0 when there is none. */
double timeline_last_tau(const timeline *t, double tau_end);
/* The parameters after every change with tau <= tau_end has been applied to start. */
void timeline_final_params(const timeline *t, const capsule_params *start, double tau_end,
                           capsule_params *out);

/*
 * Set one parameter of a running simulation and carry on from the current state: the explorer
 * calls it for a live change (and records it with timeline_add(t, sim_tau(s), param, value)),
 * playback for each entry. CAP_EINVAL when the value is out of range.
 */
int timeline_change(sim *s, int param, double value);
/*
 * Integrate s to tau_end, first advancing to each change's tau (tau <= tau_end) exactly and
 * applying it, through the sim's stop grid; *next is the index of the next change (start at
 * 0), so repeated calls play a timeline piece by piece. Changes before the current tau are
 * applied at once. Returns 0 or the status that stopped the run.
 */
int timeline_play(const timeline *t, size_t *next, sim *s, double tau_end, const sim_observer *obs);
/* One piece of playback for the explorer's frame loop: the next change if it falls before
 * the next grid stop (applied there), else one quantum (sim_advance_quantum). */
int timeline_play_step(const timeline *t, size_t *next, sim *s, const sim_observer *obs);

#endif
