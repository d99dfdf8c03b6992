/*
 * Runs and what is measured on them (docs/MODEL.md 5): a trajectory sampled on a uniform grid,
 * and the steady state after a transient: Poincare points at tau = nT, theta range, average
 * progression per period, stick fraction and the detected period.
 */
#ifndef CAPSULE_ANALYSIS_H
#define CAPSULE_ANALYSIS_H

#include <stddef.h>

#include "energy.h"
#include "landing.h"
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
    /* < opt.tol (adaptive methods): the one cycle integrated for from_cycle is at this
     * tolerance (one cycle's drift at opt.tol carries the error of every step of it, which a
     * long window would average out) */
    double cycle_tol;
    /* with converge, when nothing samples the trajectory: once the detector's residual to a
     * contracting cycle is below land_from (<= 0: ANALYSIS_LAND_FROM), land on the orbit by
     * Newton's method (landing.h) at opt.tol instead of waiting; an orbit that fails the
     * checks, or whose first plain pass does not return to it within conv_tol, is declined
     * and the run goes on from its own point */
    int land;
    double land_from;
    sim_options opt;
    /* called after every step with its end tau (may be NULL); non-zero stops the run with
     * CAP_CANCELLED and the summary of what was done (observe.h on_progress) */
    int (*progress)(void *user, double tau);
    void *progress_user;
} run_config;

#define ANALYSIS_CONV_TOL      1e-10
#define ANALYSIS_TRANSIENT_MAX 1000
/* Landing (run_config.land, landing.h), measured on Table 2 PS1 and PS2 (scripts/bench.sh):
 * tried once the detector's residual to a cycle is below ANALYSIS_LAND_FROM (the first
 * estimate, 12 periods in, mostly is), with ANALYSIS_LAND_ITER map evaluations; a declined
 * try is tried again once the residual has fallen ANALYSIS_LAND_BACKOFF times, up to
 * ANALYSIS_LAND_TRIES tries; Newton's last evaluation (at cycle_tol) is made once its step is
 * below ANALYSIS_LAND_NEAR; the run's points are compared with the orbit down to
 * ANALYSIS_LAND_NOISE times the tolerance they were integrated at. */
#define ANALYSIS_LAND_FROM    0.01
#define ANALYSIS_LAND_ITER    4
#define ANALYSIS_LAND_BACKOFF 0.1
#define ANALYSIS_LAND_TRIES   6
#define ANALYSIS_LAND_NEAR    1e-5
#define ANALYSIS_LAND_NOISE   1e3
/* A slow approach (contraction per cycle ANALYSIS_LAND_SLOW_Q or slower, its residual staying
 * above ANALYSIS_LAND_FROM for long) is tried once its residual is below ANALYSIS_LAND_SLOW_FROM,
 * with Newton's steps shrinking by ANALYSIS_LAND_SLOW_SHRINK (near a pitchfork, where I - M is
 * nearly singular, they shrink by about 2/3) over up to ANALYSIS_LAND_SLOW_ITER evaluations;
 * a stable orbit found that the run is not yet near is tried again, from it, once 3 of the
 * run's cycles back are within LANDING_NEAR of it (then 6, 12, ...). */
#define ANALYSIS_LAND_SLOW_FROM   5e-2
#define ANALYSIS_LAND_SLOW_Q      0.9
#define ANALYSIS_LAND_SLOW_SHRINK 0.8
#define ANALYSIS_LAND_SLOW_ITER   12
/* Newton's map evaluations at most this times the run's tolerance (a coarse_tol transient
 * hands its points over at its own, coarser one) */
#define ANALYSIS_LAND_TOL 100.0
/* a run still contracting past its fixed count waits on (up to transient_max) while this
 * residual, from which a slowly contracting run lands, is in reach */
#define ANALYSIS_LAND_REACH 1e-4
/* A landed orbit and its recorded cycle are integrated at a tolerance that keeps the cycle's
 * drift (l per period) within 1e-9 of it, or 1e-12 absolute near zero (landing.h drift_tol,
 * drift_abs): measured on Table 2 PS1 and PS2, its error is about ANALYSIS_DRIFT_REL times
 * the tolerance, and near zero ANALYSIS_DRIFT_ABS times it (events located to it too). */
#define ANALYSIS_DRIFT_REL 30.0
#define ANALYSIS_DRIFT_ABS 100.0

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
    /* land: the transient ended on Newton's orbit (its point, least period and multipliers
     * in land; cycle is its period, residual the distance its first pass came back to);
     * tries and declines of landing; Newton's map evaluations in periods (variational runs,
     * not part of transient_used; their rhs evaluations are in evals) */
    int landed, land_tries, land_declined, newton_periods;
    landing_result land;
} steady_summary;

/* What a point of an engine (sweep, map) keeps of its run's summary. */
typedef struct steady_brief {
    int status; /* the run's; CAP_CANCELLED: not run (a stopped engine), every value NAN */
    double avg_progression, stick_fraction, theta_min, theta_max;
    int period;
    /* the transient: periods used, converged cycle (0: none or not converging), residual
     * reached (NaN: no estimate); the work */
    int transient_used, cycle;
    double residual;
    long evals;
    energy_period energy; /* per period of the recorded window (docs/MODEL.md 3.0) */
} steady_brief;

/* The brief of a summary (every byte of b written, its padding zero). */
void analysis_brief(const steady_summary *s, steady_brief *b);
/* A brief from another process: 1 when its status is a run's and its period in range. */
int analysis_brief_valid(const steady_brief *b);

/*
 * Run from the parameters' initial state (or from y0 when not NULL) for transient + periods
 * forcing periods; fill out (free with analysis_summary_free) and, when traj is not NULL and
 * rc->samples > 0, the sampled trajectory. Returns out->status.
 */
int analysis_run(const capsule_params *p, const run_config *rc, const double *y0,
                 steady_summary *out, trajectory *traj);
/* A warm start: where the run's orbit is expected, from the orbits of the points before it (a
 * follow sweep). With rc->land, once the run has integrated 2 period periods from its own
 * start, Newton's method on the period-period map starts from y (theta, theta', X') and its
 * orbit is taken as a landing's is (landing.h: the run's own points must follow it). */
typedef struct analysis_hint {
    int period;
    double y[4];
} analysis_hint;
/* analysis_run with a warm start (hint may be NULL). */
int analysis_run_hint(const capsule_params *p, const run_config *rc, const double *y0,
                      const analysis_hint *hint, steady_summary *out, trajectory *traj);
void analysis_summary_free(steady_summary *s);

/* Smallest p in 1..32 for which the points repeat after p periods (within a relative 1e-6
 * in theta, theta', X'); 0 when none. */
int analysis_detect_period(const double (*pts)[4], int n);

/* Average progression in cm per period and mean velocity in cm/s (docs/MODEL.md 5). */
double analysis_cm_per_period(const capsule_params *p, double avg_l);
double analysis_velocity_cm_s(const capsule_params *p, double avg_l);

#endif
