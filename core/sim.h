/*
 * The event-driven driver: integrates the capsule through stick and slip phases, switching
 * exactly at the events of docs/MODEL.md 2.2 (X' reaching 0; the holding force leaving the
 * friction band), each located to event_tol in tau on the step, never by smoothing Sign.
 * It also stops on lift-off (N <= 0), a vanishing Delta and non-finite states.
 *
 * With options.variational the driver also carries the fundamental matrix Phi of the reduced
 * state (theta, theta', X') (docs/MODEL.md 5.1): the same stepper and the same steps (the error
 * norm is the state's, so the state keeps the bits of a plain run), the saltation matrix of each
 * switch applied at the event. X never enters the dynamics, so it has no row or column.
 */
#ifndef CAPSULE_SIM_H
#define CAPSULE_SIM_H

#include "model.h"
#include "params.h"
#include "stepper.h"

enum sim_locate { SIM_LOCATE_DENSE = 0, SIM_LOCATE_BISECT = 1 };

typedef struct sim_options {
    const stepper_type *method; /* NULL: dop853 */
    double tol;                 /* adaptive: relative and absolute tolerance; <= 0: 1e-11 */
    double dt;                  /* fixed-step methods: step in tau; <= 0: T/1000 */
    double max_step;            /* adaptive: largest step; <= 0: T/10 */
    double event_tol;           /* width of the bracket an event is located to; <= 0: 1e-12 */
    int locate;                 /* enum sim_locate: root on the dense output, or re-stepping */
    int variational; /* 1: carry Phi with the state (exact friction only); 0: a plain run */
} sim_options;

/* Default options: dop853, tol 1e-11 (average progression to 8 digits), events on the dense output
 * to 1e-12. */
void sim_options_default(sim_options *o);

typedef struct sim sim;

/*
 * Called after every accepted step [t0, t1] (one phase throughout); sim_dense() gives the
 * state inside it. Return non-zero to stop the run with CAP_CANCELLED (sticky), or
 * SIM_STEP_PAUSE to return from sim_advance_to at once with CAP_PAUSED, the run intact: the
 * next call goes on exactly as if it had not returned (an interactive caller's deadline).
 */
#define SIM_STEP_PAUSE (-1)
typedef int (*sim_step_fn)(void *user, const sim *s, double t0, double t1);
/* Called at each phase switch at tau, from phase `from` to phase `to`. */
typedef int (*sim_event_fn)(void *user, const sim *s, double tau, int from, int to);

typedef struct sim_observer {
    void *user;
    sim_step_fn on_step;
    sim_event_fn on_event;
} sim_observer;

/* A simulation from the parameters' initial state at tau = 0; NULL on bad options/memory, and
 * for options.variational with friction = sign (that mode has no stick events to linearise). */
sim *sim_new(const capsule_params *p, const sim_options *o);
void sim_free(sim *s);
/* Back to the initial state of the current parameters at tau = 0. */
void sim_reset(sim *s);
/* Start from state y at time tau instead (the phase is decided by docs/MODEL.md 2.2). */
void sim_set_state(sim *s, double tau, const double y[4]);
/* Change parameters and carry on from the current state (re-deciding a stuck phase); Phi is
 * reset. CAP_EINVAL for friction = sign in a variational run. */
int sim_set_params(sim *s, const capsule_params *p);
/* Change method/tolerance and carry on (switching variational on or off resets Phi). */
int sim_set_options(sim *s, const sim_options *o);
/* Integrate until tau_end exactly; obs may be NULL. Returns 0, CAP_PAUSED (the observer
 * asked, before tau_end; not sticky) or the status that stopped it. */
int sim_advance_to(sim *s, double tau_end, const sim_observer *obs);

/*
 * A stop grid for interactive runs. Where an integration stops changes its steps (steps are
 * clipped to the stop), so a run that is paused and resumed at frame times would not repeat
 * bit for bit. sim_advance_quantum() advances to the next point of a grid that depends only on
 * the run itself: tau = anchor + k T/SIM_QUANTA_PER_PERIOD, anchored at the last reset,
 * set_state, set_params or set_options. The explorer integrates only by quanta and applies
 * changes only at grid points, so an off-screen replay that does the same (timeline_play) ends
 * in the same state to the last bit.
 */
#define SIM_QUANTA_PER_PERIOD 16
double sim_quantum(const sim *s);
/* The next grid point after the current tau (the same one again after a CAP_PAUSED). */
double sim_next_stop(const sim *s);
int sim_advance_quantum(sim *s, const sim_observer *obs);

double sim_tau(const sim *s);
void sim_state(const sim *s, double y[4]);
int sim_phase(const sim *s);
/* The status that stopped the run (0 while running) and the tau where it happened. */
int sim_status(const sim *s);
double sim_status_tau(const sim *s);
const capsule_params *sim_params(const sim *s);
const sim_options *sim_opts(const sim *s);
/* Dense output inside the last step reported through on_step. */
void sim_dense(const sim *s, double t, double y[4]);
/* The tau in [a, b] inside that step where theta' (ga at a, gb at b, opposite signs) is 0, to
 * 1e-9: an extremum of theta, where the damping nu_+/nu_- changes side. */
double sim_dense_turn(const sim *s, double a, double b, double ga, double gb);
/* Counters since creation or reset: accepted and rejected steps, right-hand-side evaluations
 * (of the tangent flow too) and phase switches. */
typedef struct sim_counts {
    long steps, rejected, evals, events;
} sim_counts;
sim_counts sim_count(const sim *s);

/*
 * The variational flow (options.variational). Phi is row-major, Phi[3 r + j] = d y_r / d y0_j
 * over the reduced state y = (theta, theta', X'), from the last reset, set_state, set_params or
 * sim_tangent_set. While the capsule is stuck a perturbation of X' is annihilated at once: a
 * start in the stuck phase takes Phi = S I with S the slip-to-stick saltation matrix, whose X'
 * row is zero (the same from either sliding direction), and so does sim_tangent_set.
 */
/* 1 if the run carries Phi. */
int sim_is_variational(const sim *s);
/* Phi = I (projected as above when stuck); clears sim_tangent_status. */
void sim_tangent_reset(sim *s);
/* Phi = P (row-major 3x3), projected as above when stuck; clears sim_tangent_status. */
void sim_tangent_set(sim *s, const double P[9]);
/* Phi since the last reset, row-major; the identity for a plain run. */
void sim_tangent(const sim *s, double P[9]);
/*
 * CAP_OK, or why Phi is not the derivative of the flow since its last reset: CAP_GRAZING (an
 * event met its surface tangentially, or slip ended exactly on the edge of the friction band:
 * the flow map has a corner there) or CAP_DELTA; *tau (may be NULL) where it first happened.
 */
int sim_tangent_status(const sim *s, double *tau);

#endif
