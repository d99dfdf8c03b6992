/*
 * Runs and what is measured on them (docs/MODEL.md 5): a trajectory sampled on a uniform grid,
 * and the steady state after a transient: Poincare points at tau = nT, theta range, average
 * progression per period, stick fraction and the detected period.
 */
#ifndef CAPSULE_ANALYSIS_H
#define CAPSULE_ANALYSIS_H

#include <stddef.h>

#include "energy.h"
#include "params.h"
#include "sim.h"
#include "traj.h"

#define ANALYSIS_MAX_PERIOD 32

typedef struct run_config {
    int transient;        /* periods discarded (docs/MODEL.md 5: 100); with converge, the count
                           * after which a run that nothing contracts stops waiting */
    int periods;          /* periods recorded (100) */
    int samples;          /* trajectory samples per period (0: record no trajectory) */
    int record_transient; /* the trajectory starts at tau = 0 instead of after the transient */
    /*
     * Convergence-aware transient (converge.h). With converge set the transient ends at the
     * first period where the Poincare map has converged onto a K-cycle (K <= 32) to conv_tol;
     * where it contracts but has not yet, it goes on (up to transient_max periods, while the
     * contraction says that is enough); where nothing contracts it stops after `transient`
     * periods, as a fixed count would. With from_cycle, a converged run that records no
     * trajectory integrates one cycle and takes the summary from it: average progression =
     * X gained over the cycle / K, theta range and stuck share over the cycle, and the
     * Poincare points are the cycle's repeated (X advanced by a cycle's progression each time).
     */
    int converge;
    double conv_tol;   /* <= 0: ANALYSIS_CONV_TOL */
    int transient_max; /* <= 0: ANALYSIS_TRANSIENT_MAX */
    int from_cycle;
    /* > opt.tol (adaptive methods): the converging transient starts at this tolerance until
     * the map has converged to 10 x coarse_tol, then goes on at opt.tol until converged to
     * conv_tol; the way to the attractor needs no more accuracy than that (sweeps, maps) */
    double coarse_tol;
    sim_options opt;
    /* called after every step with its end tau (may be NULL); non-zero stops the run with
     * CAP_CANCELLED and the summary of what was done (observe.h on_progress) */
    int (*progress)(void *user, double tau);
    void *progress_user;
} run_config;

#define ANALYSIS_CONV_TOL      1e-10
#define ANALYSIS_TRANSIENT_MAX 1000

/* Defaults: 100 + 100 periods (fixed: converge off), 100 samples per period, default sim
 * options; conv_tol and transient_max at their defaults for when converge is turned on. */
void analysis_config_default(run_config *rc);

typedef struct steady_summary {
    int status;        /* 0, or what stopped the run (status.h) */
    double status_tau; /* where it stopped */
    double tau_start, tau_end;
    double X_start, X_end;
    double avg_progression; /* (X_end - X_start)/periods, units of l per period */
    double theta_min, theta_max;
    double stick_fraction; /* share of recorded time spent stuck */
    int period;            /* 1..32, or 0 when none is detected */
    int npoincare;         /* recorded periods */
    double (*poincare)[4]; /* state at tau = nT for n = transient+1 .. transient+periods */
    double final_state[4];
    long steps, rejected, evals, events;
    int transient_used;   /* transient periods integrated (rc->transient unless converging) */
    int cycle;            /* converge: the K-cycle the transient converged to, 0 if it did not */
    double residual;      /* converge: the residual reached (converge.h; NaN: no estimate) */
    int from_cycle;       /* the summary was computed from one integrated cycle */
    energy_period energy; /* per period of the window integrated (the cycle when from_cycle);
                           * not valid when the run stopped (docs/MODEL.md 3.0) */
} steady_summary;

/*
 * Run from the parameters' initial state (or from y0 when not NULL) for transient + periods
 * forcing periods; fill out (free with analysis_summary_free) and, when traj is not NULL and
 * rc->samples > 0, the sampled trajectory. Returns out->status.
 */
int analysis_run(const capsule_params *p, const run_config *rc, const double *y0,
                 steady_summary *out, trajectory *traj);
void analysis_summary_free(steady_summary *s);

/* Smallest p in 1..32 for which the points repeat after p periods (within a relative 1e-6
 * in theta, theta', X'); 0 when none. */
int analysis_detect_period(const double (*pts)[4], int n);

/* Average progression in cm per period and mean velocity in cm/s (docs/MODEL.md 5). */
double analysis_cm_per_period(const capsule_params *p, double avg_l);
double analysis_velocity_cm_s(const capsule_params *p, double avg_l);

#endif
