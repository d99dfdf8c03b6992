/*
 * The event-driven driver: integrates the capsule through stick and slip phases, switching
 * exactly at the events of MODEL.md 2.2 (X' reaching 0; the holding force leaving the
 * friction band), each located to event_tol in tau on the step, never by smoothing Sign.
 * It also stops on lift-off (N <= 0), a vanishing Delta and non-finite states.
 */
#ifndef CAPSULE_SIM_H
#define CAPSULE_SIM_H

#include "model.h"
#include "params.h"
#include "stepper.h"

enum sim_locate { SIM_LOCATE_DENSE = 0, SIM_LOCATE_BISECT = 1 };

typedef struct sim_options {
    const stepper_type *method; /* NULL: dop853 */
    double tol;                 /* adaptive: relative and absolute tolerance; <= 0: SIM_TOL */
    double dt;                  /* fixed-step methods: step in tau; <= 0: T/1000 */
    double max_step;            /* adaptive: largest step; <= 0: T/10 */
    double event_tol;           /* width of the bracket an event is located to; <= 0: 1e-12 */
    int locate;                 /* enum sim_locate: root on the dense output, or re-stepping */
} sim_options;

/* The default tolerance: avg_progression of Table 2 PS1 and PS2 within 1e-9 relative of tol 1e-13
 * (1.4e-10 and 5.2e-11 at nu = 0.8 and 1.3; 1e-11 gives 1.2e-9 and 5.9e-10). */
#define SIM_TOL 5e-12

/* Default options: dop853, tol SIM_TOL, events on the dense output to 1e-12. */
void sim_options_default(sim_options *o);

typedef struct sim sim;

/*
 * Called after every accepted step [t0, t1] (one phase throughout); sim_dense() gives the
 * state inside it. Return non-zero to stop the run with CAP_CANCELLED.
 */
typedef int (*sim_step_fn)(void *user, const sim *s, double t0, double t1);
/* Called at each phase switch at tau, from phase `from` to phase `to`. */
typedef int (*sim_event_fn)(void *user, const sim *s, double tau, int from, int to);

typedef struct sim_observer {
    void *user;
    sim_step_fn on_step;
    sim_event_fn on_event;
} sim_observer;

/* A simulation from the parameters' initial state at tau = 0; NULL on bad options/memory. */
sim *sim_new(const capsule_params *p, const sim_options *o);
void sim_free(sim *s);
/* Back to the initial state of the current parameters at tau = 0. */
void sim_reset(sim *s);
/* Start from state y at time tau instead (the phase is decided by MODEL.md 2.2). */
void sim_set_state(sim *s, double tau, const double y[4]);
/* Change parameters and carry on from the current state (re-deciding a stuck phase). */
int sim_set_params(sim *s, const capsule_params *p);
/* Change method/tolerance and carry on. */
int sim_set_options(sim *s, const sim_options *o);
/* Integrate until tau_end exactly; obs may be NULL. Returns 0 or the status that stopped it. */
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
/* The next grid point after the current tau. */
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
/* Counters since creation or reset. */
long sim_steps(const sim *s);
long sim_rejected(const sim *s);
long sim_evals(const sim *s);
long sim_events(const sim *s);

#endif
