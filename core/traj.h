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

typedef struct trajectory {
    traj_sample *s;
    size_t n, cap;
    /* phase switches: tau and new phase */
    double *ev_tau;
    int *ev_phase;
    size_t nev, evcap;
} trajectory;

/* An empty trajectory; traj_free releases its arrays and leaves it empty. */
void traj_init(trajectory *t);
void traj_free(trajectory *t);
/* Append a sample at (tau, y) in `phase`, with its forces N, D, F and theta''; CAP_ENOMEM. */
int traj_push(trajectory *t, const capsule_params *p, double tau, const double y[4], int phase);
/* Append a phase switch at tau to `phase`; CAP_ENOMEM. */
int traj_event(trajectory *t, double tau, int phase);

#endif
