/*
 * One-step integrators for the 4-state capsule system, as const tables chosen by name
 * (GSL odeiv2 style: the stepper takes one step and estimates its error; step-size control
 * and events live in the driver, sim.c).
 */
#ifndef CAPSULE_STEPPER_H
#define CAPSULE_STEPPER_H

#include <stddef.h>

#define STEPPER_DIM        4
#define STEPPER_MAX_STAGES 16

/* dy/dt = f(t, y); returns 0 or a status (CAP_DELTA). */
typedef int (*stepper_rhs)(void *ctx, double t, const double y[STEPPER_DIM],
                           double dydt[STEPPER_DIM]);

/* Scratch a stepper keeps between step() and dense(): stage derivatives and end points. */
typedef struct stepper_work {
    double k[STEPPER_MAX_STAGES][STEPPER_DIM];
    double y0[STEPPER_DIM], y1[STEPPER_DIM];
    double f0[STEPPER_DIM], f1[STEPPER_DIM];
    double t0, dt;
    int f1_valid; /* f1 = f(t0 + dt, y1) is known (step() computed it: FSAL) */
    long evals;   /* right-hand-side evaluations, accumulated */
    /*
     * Error pair (DOP853): err from step() is the 5th-order estimate and err3 the 3rd-order
     * one; the driver combines them as Hairer's DOP853 does (|e5|^2 / sqrt(|e5|^2 +
     * 0.01 |e3|^2), scaled norms) instead of taking the norm of err alone.
     */
    int err_pair;
    double err3[STEPPER_DIM];
    /* Dense-output coefficients built on demand by dense_prep() (DOP853: 3 more stages). */
    int dense_ready;
    double dc[4][STEPPER_DIM];
} stepper_work;

typedef struct stepper_type {
    const char *name;
    const char *help;
    int order;    /* order of the solution */
    int adaptive; /* 1: step() returns an error estimate for step-size control */
    /*
     * One step from (t, y) with derivative f0 = f(t, y) to y1 = y(t + dt). Adaptive
     * methods write the local error estimate into err. Returns 0 or the rhs's status;
     * w keeps what dense() needs.
     */
    int (*step)(stepper_work *w, stepper_rhs f, void *ctx, double t, const double y[STEPPER_DIM],
                const double f0[STEPPER_DIM], double dt, double y1[STEPPER_DIM],
                double err[STEPPER_DIM]);
    /* State at t0 + u dt, u in [0, 1], from the last step; NULL: cubic Hermite is used. */
    void (*dense)(const stepper_work *w, double u, double y[STEPPER_DIM]);
    /*
     * Optional: make dense() usable on the last step (needs f1 valid); methods whose
     * continuous extension costs extra evaluations do them here, only when asked.
     * NULL: dense() needs no preparation. Returns 0 or the rhs's status.
     */
    int (*dense_prep)(stepper_work *w, stepper_rhs f, void *ctx);
} stepper_type;

extern const stepper_type stepper_dopri5;
extern const stepper_type stepper_dop853;
extern const stepper_type stepper_rk4;
extern const stepper_type stepper_euler_cromer;

/* The registry: number of methods, method i, look-up by name (NULL if unknown). */
size_t stepper_count(void);
const stepper_type *stepper_at(size_t i);
const stepper_type *stepper_find(const char *name);

/* Cubic Hermite interpolation on the last step (needs y0, y1, f0, f1 of w). */
void stepper_hermite(const stepper_work *w, double u, double y[STEPPER_DIM]);

#endif
