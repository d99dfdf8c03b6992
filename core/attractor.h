/*
 * Attractors: which motion a run has settled on, and the catalogue of those a set of runs
 * reaches (docs/MODEL.md 3.1, 5.1).
 *
 * A run's steady state is identified by converging to its periodic orbit: Newton's method on the
 * stroboscopic map of the period the run detected (floquet.h) gives the orbit's point, its least
 * period and its multipliers; one plain pass along the orbit gives its points at tau = nT and at
 * tau = nT + T/2, its drift, its stick share and its switches. Two orbits are the same attractor
 * when their points at tau = nT agree up to a cyclic shift, to a tolerance relative to the
 * orbit's size. The mirror image of an orbit (theta -> -theta, theta' -> -theta', X' -> -X',
 * tau -> tau + T/2) has the points -y(nT + T/2) at tau = nT: an orbit that contains them is its
 * own image (self-symmetric, no net progression), otherwise its mirror partner travels the other
 * way at the same speed. The symmetry needs mu_p = mu_m and nu_p = nu_m.
 *
 * Kinds and ids: the kind of a periodic attractor is "P<period><direction>", direction '+'
 * forward, '-' backward, 's' self-symmetric, 'z' no drift but not self-symmetric ("P1+",
 * "P2s"). A catalogue of runs with the same parameters tells attractors apart by their orbits and
 * numbers the ones of one kind "P1+", "P1+#2", ... in a canonical order (period, then direction,
 * then the orbit's canonical point); a catalogue over varying parameters (a map, a sweep) can
 * only group by kind. Either way the catalogue depends only on the runs' results in their index
 * order, never on which thread finished first.
 */
#ifndef CAPSULE_ATTRACTOR_H
#define CAPSULE_ATTRACTOR_H

#include <stddef.h>

#include "analysis.h"
#include "params.h"
#include "sim.h"

#define ATTRACTOR_MAX_PERIOD ANALYSIS_MAX_PERIOD
#define ATTRACTOR_ID_LEN     16
/* A run without a period is chaotic when its largest exponent (per unit tau) is above this. */
#define ATTRACTOR_CHAOS 0.005
/* |drift| below this (l per period) is no net progression. */
#define ATTRACTOR_NO_DRIFT ENERGY_NO_TRAVEL /* 1e-9, energy.h */

/* What a run settled on. */
enum attractor_class {
    ATTR_PERIODIC = 0, /* a periodic orbit, found by Newton's method */
    ATTR_NOPERIOD,     /* no period found; not chaotic (or not classed) */
    ATTR_CHAOTIC,      /* no period, largest Lyapunov exponent > ATTRACTOR_CHAOS */
    ATTR_STOPPED       /* the run stopped (lift-off, divergence, ...): see status */
};

typedef struct attractor_config {
    double tol;        /* points agree within tol x (orbit's size + 1e-3) (default 1e-5) */
    int chaos_periods; /* no period: periods of Benettin's method to class the run chaotic or
                        * not (default 0: not classed) */
    sim_options opt;   /* the integration (Newton's, the pass along the orbit, Benettin's) */
    /* a run that landed on its orbit (landing.h) gives its point; its multipliers too when
     * rough_multipliers is set (their monodromy was taken up to 1e-5 off the orbit: enough
     * for stable and the kind), else they are computed at the point (default 0) */
    int rough_multipliers;
    /* asked after every step: non-zero stops with CAP_CANCELLED (NULL: never) */
    int (*cancel)(void *user);
    void *cancel_user;
} attractor_config;

/* Defaults as above, default sim options. */
void attractor_config_default(attractor_config *c);

/* One run's attractor. */
typedef struct attractor_orbit {
    int cls;        /* enum attractor_class */
    int status;     /* the run's status (CAP_OK unless ATTR_STOPPED) */
    int newton;     /* Newton's status; CAP_EINVAL for friction = sign (the run's points used) */
    int period;     /* least period (ATTR_PERIODIC), else 0 */
    int direction;  /* +1 forward, -1 backward, 0 no net progression */
    int symmetric;  /* its own mirror image */
    int has_mirror; /* the parameters have the symmetry (mu_p = mu_m, nu_p = nu_m) */
    double drift;   /* average progression along the orbit, l per period */
    double stick_fraction; /* share of the orbit's time stuck */
    double re[3], im[3];   /* Floquet multipliers of the reduced state, largest |mu| first */
    double mod[3];         /* (NAN when not known: friction = sign) */
    int stable;            /* every |mu| < 1 (0 when not known) */
    double lyapunov;       /* no period: the largest exponent per unit tau, NAN: not classed */
    double size;           /* the largest |theta|, |theta'|, |X'| along the orbit */
    double pts[ATTRACTOR_MAX_PERIOD][3]; /* (theta, theta', X') at tau = nT, pts[0] canonical */
    double mirror[3];     /* -(theta, theta', X') at T/2 after pts[0]: on the mirror orbit */
    char sequence[128];   /* the phases of one pass from pts[0]: "slip+, stick, slip+" */
    energy_period energy; /* per period of the pass along the orbit (docs/MODEL.md 3.0); the
                           * run's window for a run without an orbit (not valid: stopped) */
} attractor_orbit;

/*
 * Identify the attractor of a finished steady-state run s (analysis_run) of p: Newton's method
 * on the s->period-period map from s->final_state, then one pass along the orbit. A run that
 * stopped is ATTR_STOPPED; one without a period, or whose Newton's method does not converge, is
 * ATTR_NOPERIOD or ATTR_CHAOTIC (c->chaos_periods > 0). With friction = sign the run's own last
 * points stand for the orbit (no multipliers). Returns CAP_OK (o filled) or CAP_CANCELLED.
 */
int attractor_identify(const capsule_params *p, const attractor_config *c, const steady_summary *s,
                       attractor_orbit *o);

/* The kind "P1+" of a periodic orbit, "" for the other classes; returns buf. */
const char *attractor_kind(const attractor_orbit *o, char *buf, size_t len);
/* "periodic", "no_period", "chaotic", or the run's status name ("liftoff", ...). */
const char *attractor_class_name(const attractor_orbit *o);

/* An attractor of a catalogue. */
typedef struct attractor_entry {
    char id[ATTRACTOR_ID_LEN]; /* "P1+", "P1+#2" */
    attractor_orbit orbit;     /* the first run (in index order) that reached it */
    size_t first, count;       /* that run's index; the runs that reached it */
    int mirror; /* entry index of its mirror image (its own when self-symmetric); -1 none found
                 * or no symmetry */
} attractor_entry;

typedef struct attractor_catalogue {
    attractor_entry *e; /* canonical order: period, direction (+, -, none), canonical point */
    int n;
    int by_state;                            /* attractors told apart by orbit, not only by kind */
    size_t runs, noperiod, chaotic, stopped; /* runs in all, and of each other class */
} attractor_catalogue;

/*
 * The catalogue of runs orbits[0..n-1] (NULL entries are skipped): by_state for runs of the
 * same parameters (the orbits compared up to a cyclic shift, within each one's tolerance tol),
 * else grouped by kind. index (may be NULL) gets each run's entry, -1 for none. CAP_OK or
 * CAP_ENOMEM (cat empty).
 */
int attractor_catalogue_build(const attractor_orbit *const *orbits, size_t n, int by_state,
                              double tol, attractor_catalogue *cat, int *index);
void attractor_catalogue_free(attractor_catalogue *cat);

/* What a sweep or map point keeps of its attractor (the kind, no orbit). */
typedef struct attractor_brief {
    char id[ATTRACTOR_ID_LEN]; /* the kind, "" when none */
    int cls, period, direction, symmetric, stable;
    double drift, max_multiplier, lyapunov; /* NAN when not known */
} attractor_brief;

/* Identify s's attractor (attractor_identify, default tolerance, not classing runs without a
 * period, a landed run's rough multipliers: max_multiplier within about 1e-5) with the
 * integration opt into b. */
void attractor_brief_of(const capsule_params *p, const sim_options *opt, const steady_summary *s,
                        attractor_brief *b);
/* The same with the identification's configuration c (its opt, tolerance and cancel hook):
 * CAP_OK, or CAP_CANCELLED (b zeroed) when c's cancel stopped it. */
int attractor_brief_run(const capsule_params *p, const attractor_config *c, const steady_summary *s,
                        attractor_brief *b);
/* A brief from another process: 1 when its id is a string and its class and period in range. */
int attractor_brief_valid(const attractor_brief *b);

#endif
