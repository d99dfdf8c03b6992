/*
 * Inside the driver: the sim struct and what its files share: core/sim.c (the event
 * driver) uses core/sim_event.c (events), core/sim_step.c (the right-hand sides, the dense output)
 * and core/sim_tangent.c (the variational flow), which uses sim_step.c; nothing calls back. Not for
 * other modules: they use sim.h.
 */
#ifndef CAPSULE_SIM_IMPL_H
#define CAPSULE_SIM_IMPL_H

#include "control.h"
#include "model.h"
#include "sim.h"
#include "stepper.h"
#include "trig.h"

struct sim {
    capsule_params p;
    sim_options o;
    double T;
    double tau, y[STEPPER_MAX_DIM], f[STEPPER_MAX_DIM]; /* state (then Phi's columns) */
    int phase;
    int n;     /* components integrated: 4, or 13 in a variational run */
    int damp;  /* variational: the damping side of the current step (jacobian.h) */
    int fside; /* the side f's tangent rows were computed with */
    int vstatus;
    double vtau; /* sim_tangent_status */
    double g[3]; /* event functions at (tau, y) in this phase, when g_valid */
    int ng, g_valid;
    double h;      /* next adaptive step */
    control ctl;   /* its step-size control (control.h) */
    double anchor; /* tau of the last reset, set_state, set_params or set_options: the origin
                    * of the stop grid of sim_advance_quantum */
    stepper_work w;
    trig_anchor th, wt; /* the force evaluations' sin/cos of theta and omega tau (trig.h) */
    int status;
    double status_tau;
    sim_counts count;
};

/* What the right-hand side needs besides the state; it remembers cos(omega t) of the last
 * time asked for, since DOP853's last stage and the step-end derivative share t0 + h, and
 * takes sin/cos of theta and of omega t from anchors near the last ones (trig.h): a few
 * multiply-adds instead of two libm calls per evaluation. */
typedef struct sim_rhs_ctx {
    const capsule_params *p;
    int phase;
    int have_ct;
    double t_ct, ct;
    int damp; /* variational: the damping side of the tangents */
    trig_anchor th, wt;
} sim_rhs_ctx;

/* The state's right-hand side in the context's phase (friction = sign: the phase of X'). */
int sim_rhs(void *vctx, double t, const double y[4], double dydt[4]);
/* The variational right-hand side: the state's (the same bits as sim_rhs), then J v for each
 * column v of Phi, J the reduced field's Jacobian with the context's damping side. */
int sim_rhs_var(void *vctx, double t, const double *y, double *dydt);
/* The right-hand side a run integrates, and its context for the current phase and step. */
stepper_rhs sim_rhs_of(const sim *s);
sim_rhs_ctx sim_ctx(const sim *s);
/* Make the stepper's dense output usable on the last step; the n components at fraction u. */
int sim_dense_ready(sim *s);
void sim_dense_all(const sim *s, double u, double *y);

/* The damping side of a step from (tau, y) in the current phase (fixed when nu_p = nu_m). */
int sim_side_at(const sim *s, double tau, const double *y);
/* Phi = I; note the first reason Phi stops being the flow's derivative. */
void sim_tangent_identity(sim *s);
void sim_tangent_fail(sim *s, int status);
/* Phi <- S Phi for the switch from -> to at the current state. */
void sim_tangent_switch(sim *s, int from, int to);
/* When stuck: Phi <- S Phi with S the slip-to-stick saltation matrix (X' annihilated). */
void sim_tangent_project(sim *s);
/* The tangent rows of f = J v at (t, y) in the current phase with damping side damp. */
int sim_tangent_f(sim *s, double t, const double *y, int damp, double *f);
/* The longest step the tangents take stably from the current state (HUGE_VAL: no bound). */
double sim_tangent_max_step(const sim *s);
/* After a variational step of dt to y1 (f1 valid in the work): the tangents cut at theta' = 0
 * when the step crossed it, f1's tangent rows of the side it ends on (*fside). */
int sim_tangent_step_end(sim *s, double dt, double *y1, int *fside);

/* The event functions: g[EV_N] = N in every phase; slip: g[EV_SLIP] = s X'; stuck:
 * g[EV_LO] = D + mu_m N, g[EV_HI] = mu_p N - D (sim_event.c). */
enum { EV_N = 0, EV_SLIP = 1, EV_LO = 1, EV_HI = 2 };
/* The event functions of a phase from an evaluation at y; returns how many. */
int sim_events_from(const sim *s, int phase, const double y[4], const model_eval *e, double g[3]);
/* The forces at (t, y) in a phase, sin/cos from the sim's anchors; the same with the events. */
int sim_eval_at(sim *s, double t, const double y[4], int phase, model_eval *e);
int sim_events_eval(sim *s, int phase, double t, const double y[4], double g[3]);
/* Has event j crossed from g0 to g1 (g1 < 0, or g1 = 0 from above)? */
int sim_triggered(int j, double g0, double g1);
/* Retake the step from the current state with length dt into y1 (the work keeps it). */
int sim_restep(sim *s, double dt, double *y1);
/* The state (4 components) at fraction u of the last step on the dense output. */
void sim_dense4(const sim *s, double u, double y[4]);
/* Bracket the first crossing of event j in (0, b1] of the step dt (g0, g1 its values at 0 and
 * b1) to event_tol; *ub the far end. */
int sim_locate(sim *s, int j, double dt, double g0, double g1, double b1, double *ub);
/* The look inside the step for an event function that dips below zero and comes back; lowers
 * *ufirst (and sets *first) to the earliest such crossing it brackets. */
int sim_dip_inside(sim *s, double dt, const double g0[3], const double g1[3], int ne, int *first,
                   double *ufirst);

#endif
