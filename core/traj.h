/*
 * A sampled trajectory: states on a time grid with their forces, and the phase switches.
 * Filled by the step observer (observe.h) and read by the CSV writer and the figures.
 */
#ifndef CAPSULE_TRAJ_H
#define CAPSULE_TRAJ_H

#include <stddef.h>

#include "params.h"

typedef struct traj_sample {
    double tau;
    double y[4];
    int phase;      /* enum phase */
    double N, D, F; /* normal, holding and friction forces (units of m g) */
    double thdd;    /* theta'' */
} traj_sample;

/* A streaming trajectory's consumer: gets each sample as it is made; non-zero stops the run
 * (traj_push returns CAP_CANCELLED; the sink knows why). */
typedef int (*traj_sink)(void *user, const traj_sample *s);

/* The most samples (and phase switches) a trajectory holds in memory: 2^24 samples, 1.4 GB;
 * a longer one is streamed (traj_stream) or refused before the run. */
#define TRAJ_MAX_HELD ((size_t)1 << 24)

typedef struct trajectory {
    traj_sample *s;
    size_t n, cap;
    /* phase switches: tau and new phase */
    double *ev_tau;
    int *ev_phase;
    size_t nev, evcap;
    /* streaming: samples go to sink(sink_user, ...) and nothing is held; n counts them */
    traj_sink sink;
    void *sink_user;
} trajectory;

/* An empty trajectory; traj_free releases its arrays and leaves it empty. */
void traj_init(trajectory *t);
void traj_free(trajectory *t);
/* Make t a stream: every sample goes to sink and is not kept, nor are the phase switches. */
void traj_stream(trajectory *t, traj_sink sink, void *user);
/* Append a sample at (tau, y) in `phase`, with its forces N, D, F and theta''; CAP_ENOMEM
 * (also past TRAJ_MAX_HELD samples), or CAP_CANCELLED when a stream's sink refused it. */
int traj_push(trajectory *t, const capsule_params *p, double tau, const double y[4], int phase);
/* Append a phase switch at tau to `phase` (a stream keeps none); CAP_ENOMEM. */
int traj_event(trajectory *t, double tau, int phase);

#endif
