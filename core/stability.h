/*
 * The stability columns of one steady-state run, for the sweeps and maps that ask for them
 * (capsule sweep --stability, capsule map --stability): the largest |Floquet multiplier| of the
 * orbit the run settled on and its largest Lyapunov exponent, both of the reduced state
 * (theta, theta', X') (docs/MODEL.md 5.1). Exact friction only.
 */
#ifndef CAPSULE_STABILITY_H
#define CAPSULE_STABILITY_H

#include "analysis.h"
#include "attractor.h"
#include "params.h"

/* How the largest exponent is measured (sweep_config.stability, map_config.stability). */
enum stability_mode {
    STABILITY_OFF = 0,
    STABILITY_BENETTIN = 1, /* Benettin's method over rc->periods periods, for every run */
    STABILITY_FLOQUET = 2   /* a run that found its period K: ln(max_multiplier) / (K T), the
                             * exponent of a periodic orbit exactly (Benettin's over a finite
                             * window approaches it); Benettin's for the others */
};

/*
 * From the run's final state s->final_state (a section tau = nT): *max_multiplier, the largest
 * modulus of the multipliers of the s->period-period map at the orbit found by Newton's method
 * (floquet.h; NAN when the run found no period or Newton does not converge), and
 * *lyapunov_max, the largest exponent per unit tau as mode says (enum stability_mode; NAN
 * when Benettin's run stops). Both NAN for a run that stopped or friction = sign. cancel (may
 * be NULL) is asked after every step: non-zero stops with CAP_CANCELLED (both NAN); else CAP_OK.
 */
int stability_columns(const capsule_params *p, const run_config *rc, const steady_summary *s,
                      int mode, int (*cancel)(void *user), void *cancel_user,
                      double *max_multiplier, double *lyapunov_max);

/* The columns a sweep or map point asks for after its run s: with `stability` (a mode) the two
 * above, with `attractors` its attractor (attractor_brief_run with rc's integration, a landed
 * run's rough multipliers as attractor_brief_of); cancel as above. CAP_OK or CAP_CANCELLED. */
int stability_point(const capsule_params *p, const run_config *rc, const steady_summary *s,
                    int stability, int attractors, int (*cancel)(void *user), void *cancel_user,
                    double *max_multiplier, double *lyapunov_max, attractor_brief *b);

#endif
