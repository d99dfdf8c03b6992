/*
 * The step observer: the one thing that watches a run step by step (sim_observer) and records
 * what the analyses, the replay and the explorer want from it, each part switched on alone:
 *
 *   samples   the state on a uniform grid tau = origin + k dts, by dense output, into a
 *             trajectory (with the phase switches) and/or a callback;
 *   points    the Poincare points at tau = n T, each with the time stuck since the last one;
 *   window    from tau_w on: the time stuck, the theta range (an extremum inside a step is
 *             found on the dense output where theta' changes sign) and X at tau_w;
 *   energy    with energy_on, the window's work and dissipation (energy.h).
 *
 * The observer only reads the sim (sim_dense), so it never changes the run it watches.
 */
#ifndef CAPSULE_OBSERVE_H
#define CAPSULE_OBSERVE_H

#include "energy.h"
#include "sim.h"
#include "traj.h"

/* A sample at tau in `phase`, or a Poincare point at tau = nT with the time stuck since the
 * previous one; non-zero stops the run (the observer's err takes the value). */
typedef int (*observe_sample_fn)(void *user, double tau, const double y[4], int phase);
typedef int (*observe_point_fn)(void *user, double tau, const double y[4], double stuck);

typedef struct observe {
    /* samples at origin + k dts for k = next, next + 1, ... (dts <= 0: none) */
    double origin, dts;
    long next;
    trajectory *traj;            /* gets the samples and the phase switches, or NULL */
    observe_sample_fn on_sample; /* gets the samples, or NULL */
    /* Poincare points at n T for n = next_pc, ... (T <= 0: none) */
    double T;
    long next_pc;
    double pc_stuck; /* time stuck since the last point */
    observe_point_fn on_point;
    void *user; /* for on_sample and on_point */
    /* the window [tau_w, ...) (tau_w = +inf: none) */
    double tau_w;
    int have_start;              /* X_start is known (the window has begun) */
    double X_start;              /* X at tau_w */
    double stuck;                /* time stuck in the window (friction = exact) */
    double theta_min, theta_max; /* theta range in the window */
    int energy_on;               /* integrate the window's energy into `energy` */
    energy_acc energy;           /* from tau_w on (observe_window starts it afresh) */
    int err; /* what stopped the run: CAP_ENOMEM, a callback's value or CAP_CANCELLED */
    /* after every step, with its end tau (NULL: none); non-zero stops the run (CAP_CANCELLED):
     * progress display and Ctrl-C for long work */
    int (*on_progress)(void *user, double tau);
    void *progress_user;
} observe;

/* Nothing recorded, empty theta range. */
void observe_init(observe *o);
/* Samples into traj (may be NULL) at origin + k dts from k = next on. */
void observe_samples(observe *o, trajectory *traj, double origin, double dts, long next);
/* Poincare points at n T from n = next_pc on; the stuck time starts at 0. */
void observe_points(observe *o, double T, long next_pc);
/* The window starts at tau_w (and its energy account, when energy_on). */
void observe_window(observe *o, double tau_w);
/* Widen the window's theta range to include theta. */
void observe_extend(observe *o, double theta);

/* The sim_observer callbacks (user = the observe) and the pair of them. */
int observe_on_step(void *user, const sim *s, double t0, double t1);
int observe_on_event(void *user, const sim *s, double tau, int from, int to);
sim_observer observe_sim(observe *o);

#endif
