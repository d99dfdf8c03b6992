/*
 * What the motion costs (docs/MODEL.md 3.0): the work of the drive torque W_in, the energy the
 * pivot damping dissipates W_damp and the work of dry friction W_fric, integrated along a run
 * on the dense output of each accepted step, and what a designer reads from them per forcing
 * period: joules, average input power, the cost of transport and the speed per watt.
 *
 * The balance W_in = W_damp + W_fric + (E(end) - E(start)) holds over any span (docs/MODEL.md
 * 3: dE/dtau = theta' (h cos(omega tau) - nu theta') - F X'); on a converged cycle E returns to
 * itself and the input is spent on damping and friction alone.
 */
#ifndef CAPSULE_ENERGY_H
#define CAPSULE_ENERGY_H

#include "params.h"
#include "sim.h"
#include "trig.h"

/* |progression| at or below this (l per period) does not travel: the cost of transport is
 * infinite (the attractors' no-drift threshold, docs/MODEL.md 5.7). */
#define ENERGY_NO_TRAVEL 1e-9

/* The integrals over a span of a run, units of m g l. */
typedef struct energy_acc {
    double W_in, W_damp, W_fric; /* int h cos(omega tau) theta', nu theta'^2, F X' */
    double path;                 /* int |X'| (l): the distance slid either way */
    double N_min;                /* the smallest N at a node while slipping (+inf: none) */
    double tau0, tau1;           /* the span added so far (NAN: nothing yet) */
    double E0, E1, X0, X1;       /* E (docs/MODEL.md 3) and X at tau0 and tau1 */
    int status;                  /* CAP_OK, or the model's status at a node (CAP_DELTA) */
    trig_anchor th, wt;          /* sin and cos at the nodes (trig.h) */
} energy_acc;

/* Nothing added yet. */
void energy_init(energy_acc *a);
/* Add [t0, t1], inside the last step s reported to on_step, by 4-point Gauss-Legendre on the
 * dense output (split where theta' changes sign when nu_+ != nu_-). Spans must follow on. */
void energy_add(energy_acc *a, const sim *s, double t0, double t1);

/* Per forcing period of a span, and what follows from it. */
typedef struct energy_period {
    int valid;                   /* 1: a span was integrated without a failure */
    double periods;              /* forcing periods in the span */
    double W_in, W_damp, W_fric; /* per period, units of m g l */
    double dE;                   /* (E(end) - E(start)) per period */
    double balance;              /* W_in - W_damp - W_fric: dE, 0 on a cycle */
    double balance_rel;          /* balance / |W_in| */
    double closure_rel;          /* (balance - dE) / |W_in|: the quadrature's error alone */
    double progression;          /* Delta X per period (l) */
    int travels;                 /* |progression| > ENERGY_NO_TRAVEL */
    double mgl_J;                /* the unit m g l in joules */
    double power_W;              /* average input power, W_in m g l / (T / omega_n) */
    double cost;      /* cost of transport W_in / ((lambda + 1) |progression|); +inf: no travel */
    double speed_m_s; /* average speed, progression l omega_n / T */
    double speed_per_watt; /* speed_m_s / power_W, (m/s) per W; NAN without input */
    double path, N_min;    /* path per period; the smallest N while slipping */
} energy_period;

/* The per-period figures of a's span for parameters p (valid 0 when a is empty or failed). */
void energy_per_period(const capsule_params *p, const energy_acc *a, energy_period *e);
/* For a live run (the explorer): add the step [t0, t1] and, when t1 is a section tau = nT and
 * a whole period has been added since the last one, put that period's account in *last, start
 * the next and return 1; else 0. Reset a (energy_init) when the run is changed or restarted. */
int energy_period_step(energy_acc *a, const sim *s, double t0, double t1, energy_period *last);
/* Integrate K forcing periods from y at tau = 0 (a point of a periodic orbit at a section)
 * with plain steps of opt (variational off) and account them into e. CAP_OK or the run's
 * status (e then not valid). */
int energy_orbit(const capsule_params *p, const sim_options *opt, const double y[4], int K,
                 energy_period *e);

#endif
