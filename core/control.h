/*
 * Step-size control for the adaptive steppers, the "control" of GSL odeiv2's step / control /
 * evolve split: the stepper (stepper.h) takes one step and estimates its error, this unit
 * turns the estimate into a norm, accepts or rejects the step and proposes the next step
 * size, and the driver (sim.c) keeps the end times and the events.
 */
#ifndef CAPSULE_CONTROL_H
#define CAPSULE_CONTROL_H

#include <stddef.h>

typedef struct control {
    double tol;   /* relative and absolute tolerance */
    int order;    /* the method's order: the step scales with err^(-1/order) */
    double hmin;  /* a rejected step that would shrink below this gives up (1e-14 T) */
    double hfail; /* a failed step (no solution, non-finite) is retried at dt/4 while dt > hfail */
} control;

/* What control_adjust decided. */
enum { CONTROL_ACCEPT = 0, CONTROL_REJECT, CONTROL_TOO_SMALL };

/* Control for tolerance tol, a method of the given order and forcing period T. */
void control_init(control *c, double tol, int order, double T);
/*
 * The error norm of a step from y0 to y1 of n components with error estimate err: the RMS of
 * err_i / (tol + tol max(|y0_i|, |y1_i|)). With a second estimate err3 (DOP853's 3rd-order
 * one; NULL otherwise) it is Hairer's combination |e5|^2 / sqrt(n (|e5|^2 + 0.01 |e3|^2)),
 * which behaves like the 8th-order method's own error.
 */
double control_norm(const control *c, size_t n, const double *y0, const double *y1,
                    const double *err, const double *err3);
/*
 * After a trial step dt with error norm en: CONTROL_ACCEPT (en <= 1) with *h the next step,
 * dt times a factor 0.9 en^(-1/order) kept in [0.2, 5] (a step clipped to an end time keeps
 * the larger of that and the step it was clipped from, h_prev); CONTROL_REJECT with *h the
 * step to retry; CONTROL_TOO_SMALL when that retry would be below hmin (*h set all the same).
 */
int control_adjust(const control *c, double en, double dt, double h_prev, int clipped, double *h);
/* After a step that failed (no solution or non-finite): 1 and *h = dt/4 to retry, or 0 when
 * dt is already at or below hfail. */
int control_retry(const control *c, double dt, double *h);

#endif
