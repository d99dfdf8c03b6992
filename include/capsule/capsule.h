/*
 * libcapsule: the vibro-driven capsule robot of Liu, Yu & Cang (2018) as a C library, with the
 * exact stick-slip integrator of the `capsule` program and the same numbers, bit for bit.
 *
 * A capsule handle holds what a command line would: a preset, parameters set by name and the
 * run options (method, tol, transient, periods, ...), each checked when it is given. Every
 * computation then runs as the matching command does, with its defaults (capsule_run as
 * `capsule run`, capsule_sweep as `capsule sweep`, capsule_map as `capsule map`, ...).
 *
 * Functions that can fail return 0, or -1 with one sentence in capsule_error(c) naming the
 * input and what was wrong (the message the command would print). Arrays the library returns
 * are released with capsule_release. Units: tau is the dimensionless time, lengths in l (the
 * pendulum's length), one period T = 2 pi / omega (docs/MODEL.md). The handles are
 * independent, but calls are not thread-safe: one call at a time per process (the option
 * parser is getopt's); the engines themselves run on all cores.
 *
 * Build: cc prog.c $(pkg-config --cflags --libs capsule).
 */
#ifndef CAPSULE_CAPSULE_H
#define CAPSULE_CAPSULE_H

#include <stddef.h>

#if defined(__GNUC__)
#define CAPSULE_API __attribute__((visibility("default")))
#else
#define CAPSULE_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* A parameter set with its run options (opaque). */
typedef struct capsule capsule;

/* The energy per forcing period of a steady state (docs/MODEL.md 3.0); valid 0 when none. */
typedef struct capsule_energy {
    int valid;
    double W_in, W_damp, W_fric; /* work per period, units of m g l */
    double balance;              /* W_in - W_damp - W_fric (0 on a cycle) */
    double power_W;              /* average input power, W */
    double cost;                 /* cost of transport; +inf when the capsule does not travel */
    double speed_m_s;            /* average speed, m/s */
} capsule_energy;

/* A steady state (capsule run). */
typedef struct capsule_steady {
    int status;                /* 0, or what stopped the run (capsule_status_name) */
    double status_tau;         /* where it stopped */
    double avg_progression;    /* l per period */
    double avg_progression_cm; /* cm per period */
    double mean_velocity_cm_s;
    double theta_min, theta_max; /* rad, over the recorded periods */
    double stick_fraction;       /* share of the recorded time stuck */
    int period;                  /* 1..32, 0 when none is detected */
    int transient;               /* transient periods integrated */
    double tau_start, tau_end;   /* the recorded window */
    double final_state[4];       /* (theta, theta', X, X') at tau_end */
    long steps, rhs_evals, events;
    capsule_energy energy;
} capsule_steady;

/* One value of a sweep or one point of a map. */
typedef struct capsule_point {
    double x, y;   /* the parameter values (y: NAN in a sweep) */
    int direction; /* a sweep's pass: +1 up, -1 down; 0 in a map */
    int status;
    double avg_progression, avg_progression_cm; /* l and cm per period */
    double theta_min, theta_max, stick_fraction;
    int period;      /* 0: none detected */
    int transient;   /* transient periods used */
    int cycle;       /* the cycle the transient converged to, 0 none */
    double residual; /* the convergence residual reached (NAN: no estimate) */
    capsule_energy energy;
} capsule_point;

/* One cell of a basins grid: the attractor its run reached. */
typedef struct capsule_cell {
    double x, y;
    int status;
    int attractor;          /* its index in the grid's catalogue, -1 none */
    int period;             /* the attractor's least period, 0 none */
    double avg_progression; /* l per period */
    double lyapunov;        /* no period: the largest exponent when classed, else NAN */
} capsule_cell;

/* A trajectory sample and a phase switch (phase: -1 sliding back, 0 stuck, 1 forward). */
typedef struct capsule_sample {
    double tau, theta, dtheta, X, dX;
    int phase;
    double N, D, F; /* normal, holding and friction forces, units of m g */
} capsule_sample;
typedef struct capsule_event {
    double tau;
    int phase; /* the phase from tau on */
} capsule_event;

/* The periodic orbit of a steady state and its Floquet multipliers (capsule stability). */
typedef struct capsule_floquet {
    int status;                  /* 0; else Newton did not converge or the run stopped */
    int period;                  /* the orbit's least period */
    double orbit[4];             /* (theta, theta', X, X') at tau = 0 mod T */
    double residual;             /* max |P(y) - y| */
    double re[3], im[3], mod[3]; /* multipliers of (theta, theta', X'), largest first */
    int stable;                  /* every |multiplier| < 1 */
    double progression;          /* l per period along the orbit */
} capsule_floquet;

/* A point of a branch of periodic orbits (capsule continue). */
typedef struct capsule_orbit_point {
    int branch;                  /* its branch, in the order they were found */
    int period;                  /* the branch's period K */
    double value;                /* the parameter */
    double state[4];             /* (theta, theta', X = 0, X') at tau = nT on the orbit */
    double re[3], im[3], mod[3]; /* multipliers of the K-period map, largest modulus first */
    int stable;
    double progression;    /* l per period */
    double stick_fraction; /* over one pass */
    capsule_energy energy;
} capsule_orbit_point;

/* The library's version ("0.1.0"). */
CAPSULE_API const char *capsule_version(void);
/* The short name of a status ("ok", "liftoff", ...). */
CAPSULE_API const char *capsule_status_name(int status);

/* A new handle at the program's defaults (Table 1 PS1); NULL when out of memory. */
CAPSULE_API capsule *capsule_new(void);
CAPSULE_API void capsule_free(capsule *c);
/* The last error on c (empty after a call that succeeded). */
CAPSULE_API const char *capsule_error(const capsule *c);

/* Load a preset by name ("table2-ps2") or file, as --preset. */
CAPSULE_API int capsule_preset(capsule *c, const char *name);
/* Set a parameter by name, as --set NAME=VALUE (choices by name: "friction", "exact"). */
CAPSULE_API int capsule_set(capsule *c, const char *name, const char *value);
/* capsule_set of a number (written with 17 digits, so it is the same double). */
CAPSULE_API int capsule_set_num(capsule *c, const char *name, double value);
/* A run option by its long name without dashes, as on the command line ("tol", "1e-10";
 * "method", "rk4"; "transient", "50"; "samples", "200"; the sweep's "ic", "direction",
 * "threads"; a flag such as "no-work-limit" with value NULL). */
CAPSULE_API int capsule_option(capsule *c, const char *name, const char *value);
/* The value of parameter NAME after the preset and everything set (a choice: its index). */
CAPSULE_API int capsule_get(capsule *c, const char *name, double *value);

/* The steady state, as capsule run. */
CAPSULE_API int capsule_run(capsule *c, capsule_steady *out);
/* capsule run --json's text (release it); NULL on error. */
CAPSULE_API char *capsule_run_json(capsule *c);
/* capsule run's trajectory (the CSV of --csv): samples ("samples" per period, 100 unless
 * set, over the recorded periods) and the phase switches among them (release both). */
CAPSULE_API int capsule_trajectory(capsule *c, capsule_sample **samples, size_t *n,
                                   capsule_event **events, size_t *nevents);
/* capsule sweep --param PARAM --from FROM --to TO --steps STEPS (with the options "ic",
 * "direction", "threads"): *n points, upward values first. */
CAPSULE_API int capsule_sweep(capsule *c, const char *param, double from, double to, int steps,
                              capsule_point **pts, size_t *n);
/* capsule map --x X --y Y, each axis "NAME:FROM:TO:N": nx * ny points, row-major (x fastest). */
CAPSULE_API int capsule_map(capsule *c, const char *x, const char *y, capsule_point **pts,
                            size_t *n);
/* capsule basins --x X --y Y (initial-state values or parameters): cells row-major, and
 * *nattractors, the size of the catalogue the cells' attractor indices point into. */
CAPSULE_API int capsule_basins(capsule *c, const char *x, const char *y, capsule_cell **cells,
                               size_t *n, int *nattractors);
/* capsule stability: the orbit of the steady state and its multipliers (period 0: the one
 * the run detected). -1 also when Newton's method does not converge (out->status says so). */
CAPSULE_API int capsule_stability(capsule *c, int period, capsule_floquet *out);

/* capsule continue --param PARAM --from FROM --to TO: the periodic orbits from the steady
 * state at FROM through the range, every branch met (period doublings, pitchforks) after the
 * first; *n points in branch order. */
CAPSULE_API int capsule_continue(capsule *c, const char *param, double from, double to,
                                 capsule_orbit_point **pts, size_t *n);

/* Release an array or text the library returned (NULL is fine). */
CAPSULE_API void capsule_release(void *p);

#ifdef __cplusplus
}
#endif

#endif
