/*
 * One-step integrators, as const tables chosen by name (GSL odeiv2 style: the stepper takes
 * one step and estimates its error; step-size control and events live in the driver, sim.c).
 * The dimension n is a run-time property of the work area, 1..STEPPER_MAX_DIM: n = 4 is the
 * capsule state (theta, theta', X, X'); the variational flow integrates the state together
 * with tangent vectors of the reduced state (theta, theta', X') (docs/MODEL.md 5.1), laid out as
 * y[4 + 3 j + r] = row r of vector j, so n = 4 + 3 m with m <= 3 (13: the whole fundamental
 * matrix). X never enters the right-hand side, so no tangent row for X is carried.
 */
#ifndef CAPSULE_STEPPER_H
#define CAPSULE_STEPPER_H

#include <stddef.h>

#define STEPPER_DIM        4           /* the capsule state */
#define STEPPER_TANGENT    3           /* rows of one tangent vector (reduced state) */
#define STEPPER_MAX_DIM    (4 + 3 * 3) /* the state and its 3x3 fundamental matrix */
#define STEPPER_MAX_STAGES 16

/* dy/dt = f(t, y) for the work's n components; returns 0 or a status (CAP_DELTA). */
typedef int (*stepper_rhs)(void *ctx, double t, const double *y, double *dydt);

/* DOP853's own state between step(), dense_prep() and dense() (stepper_dop853.c alone reads
 * it): the 3rd-order error estimate of the last step, which the driver combines with the 5th-
 * order one as Hairer's DOP853 does (stepper_type.err_low), and the dense-output coefficients
 * dense_prep() builds on demand from 3 more stages. */
typedef struct stepper_dop853_state {
    double err3[STEPPER_MAX_DIM];
    double dc[4 * STEPPER_MAX_DIM]; /* row d at dc + d n, packed as k */
    int dense_ready;                /* dc holds the last step's coefficients */
} stepper_dop853_state;

/* Scratch a stepper keeps between step() and dense(): stage derivatives and end points. */
typedef struct stepper_work {
    /* stage derivatives, packed by the dimension: stage s is k[s n .. s n + n - 1], so the
     * 4-state's stages lie together as they did before n existed */
    double k[STEPPER_MAX_STAGES * STEPPER_MAX_DIM];
    double y0[STEPPER_MAX_DIM], y1[STEPPER_MAX_DIM];
    double f0[STEPPER_MAX_DIM], f1[STEPPER_MAX_DIM];
    double t0, dt;
    int f1_valid; /* f1 = f(t0 + dt, y1) is known (step() computed it: FSAL) */
    long evals;   /* right-hand-side evaluations, accumulated */
    /* what one method alone keeps */
    union {
        stepper_dop853_state dop853;
    } own;
    /* dimension, 1..STEPPER_MAX_DIM; 0 (a zeroed work) reads as STEPPER_DIM. Last, so that k
     * starts the struct and the 4-state's stage rows are aligned as they were before n. */
    int n;
} stepper_work;

typedef struct stepper_type {
    const char *name;
    const char *help;
    int order;    /* order of the solution */
    int adaptive; /* 1: step() returns an error estimate for step-size control */
    /*
     * One step of the work's n components from (t, y) with derivative f0 = f(t, y) to
     * y1 = y(t + dt). Adaptive methods write the local error estimate into err. Returns 0,
     * the rhs's status, or CAP_EINVAL for a dimension the method cannot take; w keeps what
     * dense() needs.
     */
    int (*step)(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                const double *f0, double dt, double *y1, double *err);
    /* State at t0 + u dt, u in [0, 1], from the last step; NULL: cubic Hermite is used. */
    void (*dense)(const stepper_work *w, double u, double *y);
    /*
     * Optional: make dense() usable on the last step (needs f1 valid); methods whose
     * continuous extension costs extra evaluations do them here, only when asked.
     * NULL: dense() needs no preparation. Returns 0 or the rhs's status.
     */
    int (*dense_prep)(stepper_work *w, stepper_rhs f, void *ctx);
    /* With dense_prep: 1 when it has run on the last step (NULL: never). */
    int (*dense_prepared)(const stepper_work *w);
    /* Optional: a second, lower-order error estimate of the last step, which the step-size
     * control combines with err (control_norm; DOP853's 3rd-order one); NULL: none. */
    const double *(*err_low)(const stepper_work *w);
} stepper_type;

extern const stepper_type stepper_dopri5;
extern const stepper_type stepper_dop853;
extern const stepper_type stepper_rk4;
extern const stepper_type stepper_euler_cromer;

/* The registry: number of methods, method i, look-up by name (NULL if unknown). */
size_t stepper_count(void);
const stepper_type *stepper_at(size_t i);
const stepper_type *stepper_find(const char *name);

/* Zero w and set its dimension n; CAP_EINVAL (w zeroed, n = STEPPER_DIM) if n is not in
 * 1..STEPPER_MAX_DIM. */
int stepper_work_init(stepper_work *w, int n);
/* The dimension w integrates: STEPPER_DIM for a zeroed work, 0 if n is out of range. */
static inline int stepper_dim(const stepper_work *w)
{
    int n = w->n;
    return (unsigned)(n - 1) < STEPPER_MAX_DIM ? n : n == 0 ? STEPPER_DIM : 0;
}

/*
 * For the steppers' own files: a static function body to be expanded at each call, so that
 * the call with n = STEPPER_DIM is compiled with the dimension known (the hot path keeps the
 * loops the compiler unrolls). Falls back to a plain inline hint where the attribute is not
 * understood.
 */
#if defined(__GNUC__)
#define STEPPER_FLATTEN static inline __attribute__((always_inline))
#else
#define STEPPER_FLATTEN static inline
#endif

/*
 * FN(..., n) with the dimension n of a step function's work: the call with n = STEPPER_DIM
 * passes the constant, so that STEPPER_FLATTEN expands it with the dimension known; any other
 * n is passed as it is. Both calls have FN's type (void included).
 */
#define STEPPER_BY_DIM(n, FN, ...)                                                                 \
    ((n) == STEPPER_DIM ? FN(__VA_ARGS__, STEPPER_DIM) : FN(__VA_ARGS__, (n)))

/*
 * Component i at u = (t - t0)/dt of the Dormand-Prince dense output on the last step: the
 * Hermite part from y0, y1, f0, f1 with the method's own highest-order term tail (docs of
 * Hairer, Norsett & Wanner's DOPRI5 and DOP853 contd5/contd8).
 */
STEPPER_FLATTEN double stepper_dense_dp(const stepper_work *w, int i, double u, double tail)
{
    double h = w->dt, u1 = 1.0 - u;
    double ydiff = w->y1[i] - w->y0[i];
    double bspl = h * w->f0[i] - ydiff;
    double r4 = ydiff - h * w->f1[i] - bspl;
    return w->y0[i] + u * (ydiff + u1 * (bspl + u * (r4 + u1 * tail)));
}

/* The step from (t, y) with slope f0 over h to y1 as w's last step (f1 not yet known). */
STEPPER_FLATTEN void stepper_keep(stepper_work *w, double t, const double *y, const double *f0,
                                  double h, const double *y1, int n)
{
    for (int i = 0; i < n; i++) {
        w->y0[i] = y[i];
        w->y1[i] = y1[i];
        w->f0[i] = f0[i];
    }
    w->t0 = t;
    w->dt = h;
    w->f1_valid = 0;
}

/* Cubic Hermite interpolation on the last step (needs y0, y1, f0, f1 of w). */
void stepper_hermite(const stepper_work *w, double u, double *y);

#endif
