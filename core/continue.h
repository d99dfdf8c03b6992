/*
 * Path-following of the periodic motions (issue 12): pseudo-arclength continuation of a fixed
 * point of the K-period stroboscopic map P(z; p) of the reduced state z = (theta, theta', X')
 * (X never enters the dynamics: docs/MODEL.md 5.1) in one parameter p of the table. Each point is
 * corrected by Newton's method on G(z, p) = P(z; p) - z bordered by the arclength condition,
 * with the monodromy M = dP/dz from the variational flow and dP/dp by central differences; its
 * multipliers give its stability. Along the way the bifurcations are detected by test functions
 * and located by secant and bisection on the arclength: folds (a multiplier through +1 where
 * the branch turns), branch points (through +1 where it goes on; pitchforks when the orbit is
 * its own mirror image, docs/MODEL.md 3.1), period doublings (through -1), tori (a complex pair
 * through the unit circle); so are the changes of the event sequence of one period (where the
 * smooth theory does not apply), the extrema of the average progression and the end of the
 * model (lift-off N = 0, Delta <= 0). At period doublings and symmetry-breaking pitchforks the
 * new branch is followed too. Exact friction only.
 */
#ifndef CAPSULE_CONTINUE_H
#define CAPSULE_CONTINUE_H

#include <stddef.h>

#include "params.h"
#include "sim.h"

#define CONT_MAX_PERIOD 16  /* no branch of a longer period is started */
#define CONT_SEQ_LEN    160 /* phases of one pass kept in a point's sequence */

/* The kinds of special points. */
enum cont_kind {
    CONT_FOLD = 0,     /* a multiplier through +1 where the branch turns back in p */
    CONT_PD,           /* a multiplier through -1: period doubling, the 2K branch starts */
    CONT_TORUS,        /* a complex pair through the unit circle (Neimark-Sacker) */
    CONT_PITCHFORK,    /* symmetry breaking: +1 on an orbit that is its own mirror image */
    CONT_BRANCH_POINT, /* another branch point: +1 without a turn, no symmetry */
    CONT_STICK,        /* a stuck interval appears or vanishes */
    CONT_GRAZE_BAND,   /* the stick band is grazed: a stuck interval splits or two join */
    CONT_REVERSAL,     /* a pair of reversals appears or vanishes: X' grazes zero in a slip */
    CONT_SEQUENCE,     /* another change of the event sequence */
    CONT_OPTIMUM,      /* an extremum of the average progression over p */
    CONT_LIFTOFF,      /* the branch ends: N reaches 0 on the orbit */
    CONT_DELTA,        /* the branch ends: Delta reaches 0 on the orbit */
    CONT_NKINDS
};

/* Why a branch ended. */
enum cont_stop {
    CONT_STOP_RANGE = 0, /* reached an end of [from, to] */
    CONT_STOP_LIFTOFF,   /* lift-off (N = 0) on the orbit: outside the model */
    CONT_STOP_DELTA,     /* Delta <= 0 on the orbit */
    CONT_STOP_NOCONV,    /* Newton failed at the smallest step */
    CONT_STOP_POINTS,    /* max_points reached */
    CONT_STOP_CLOSED,    /* the branch came back to its first point (a closed loop) */
    CONT_STOP_MIRROR,    /* at a pitchfork: it would go on as its own mirror image */
    CONT_STOP_CANCELLED  /* the progress callback asked to stop */
};

/* One point of a branch. */
typedef struct cont_point {
    double param;
    double state[4];                   /* (theta, theta', X = 0, X') at tau = nT on the orbit */
    double theta_sec[CONT_MAX_PERIOD]; /* theta at tau = nT + jT, j < period */
    double re[3], im[3], mod[3];       /* multipliers of the K-period map, largest first */
    int stable;                        /* every |multiplier| < 1 */
    double progression;                /* average progression, l per period */
    double stick_fraction;             /* stuck share of one pass */
    double residual;                   /* max |P(z) - z| at the point */
    double asym;       /* distance from the orbit to its mirror image (NAN without the symmetry) */
    double tangent[4]; /* unit tangent in (theta, theta', X', p / |to - from|) */
    double test[4];    /* tangent p, det(M - I), det(M + I), |complex pair| - 1 (NAN: none) */
    char seq[CONT_SEQ_LEN + 1]; /* the phases of one pass, cyclic: 'S' stuck, '+', '-' */
    int grazing;                /* M is one-sided: an event met its surface tangentially */
    int special;                /* index of the special point it is, or -1 */
} cont_point;

/* A special point of a branch. */
typedef struct cont_special {
    int kind;      /* enum cont_kind */
    double param;  /* located to cont_config.ptol */
    double width;  /* the width in p of the final bracket (0 for the end points) */
    double value;  /* optimum: the progression; torus: the pair's angle (rad); else NAN */
    int point;     /* its point in the branch */
    int nonsmooth; /* the test function jumped where the event sequence changes */
    int branch;    /* the branch started there, or -1 */
    char before[CONT_SEQ_LEN + 1], after[CONT_SEQ_LEN + 1]; /* the sequences on either side */
} cont_special;

typedef struct cont_branch {
    int period;      /* K of its map */
    int parent;      /* the branch it was switched from, or -1 */
    int mirror_of;   /* the branch it is the mirror image of, or -1 */
    int symmetric;   /* its orbits are their own mirror images (zero progression) */
    cont_point *pts; /* in the order followed */
    size_t npts, cap;
    cont_special *sp; /* in the order met */
    size_t nsp, spcap;
    int stop; /* enum cont_stop */
    double stop_param;
} cont_branch;

typedef struct cont_result {
    int status; /* CAP_OK, or why no branch could be started */
    cont_branch *br;
    size_t nbr;
    long passes; /* map evaluations (variational and plain) */
} cont_result;

/* Called after each point; return non-zero to stop (CONT_STOP_CANCELLED). */
typedef int (*cont_progress)(void *user, const cont_result *r, size_t branch);

typedef struct cont_config {
    int param;                  /* index in the parameter table */
    double from, to;            /* the range; the first branch starts at from */
    int period;                 /* K >= 1; the orbit's least period when that divides K */
    double ds0, ds_min, ds_max; /* arclength steps in (z, p / |to - from|) */
    int max_points;             /* per branch of period 1; max_points / K (at least 100) for K */
    int max_branches;           /* branches started at PD and pitchforks count */
    double ftol;                /* Newton: max |P(z) - z| (1e-11) */
    double ptol;                /* special points to this in p (1e-9) */
    int switching;              /* follow the branches born at PD and pitchforks (1) */
    int mirror;                 /* add the mirror image of every asymmetric branch */
    sim_options opt;
    cont_progress progress;
    void *user;
} cont_config;

/* Defaults: K = 1, ds 0.005 in [1e-6, 0.02], 3000 points, 12 branches, ftol 1e-11, ptol 1e-9,
 * switching on, no mirrors, default sim options; param -1, from = to = NAN (to be set). */
void cont_config_default(cont_config *c);

/*
 * Follow the K-periodic orbit through y0 (a state at a section, at p = from: e.g. a run's
 * steady state) from p = from to p = to, and the branches met on the way. base holds the other
 * parameters. Returns out->status: CAP_OK when the first orbit was found (each branch says how
 * it ended), CAP_EINVAL (bad configuration, friction = sign), CAP_NOCONV (no orbit at from) or
 * the first run's status.
 */
int cont_run(const capsule_params *base, const cont_config *c, const double y0[4],
             cont_result *out);
void cont_result_free(cont_result *r);

/*
 * The right-hand-side evaluations a continuation with c will take at the least (for the work
 * limit of the command line, work.h): points spaced by the largest step in p the step control
 * allows (ds_max times the scale of p, continue_impl.h), up to max_points, each about 10
 * passes of K periods (measured: 620 passes for the 62 points of Table 2 PS2 over nu in
 * [0.5, 5.1]) of work_estimate at its p. +inf when a value is out of the parameter's range.
 */
double cont_work_estimate(const capsule_params *base, const cont_config *c);

/* The point of branch b at p = value, by Newton's method at fixed p from the branch points on
 * either side of value (the first such pair); CAP_OK, CAP_EINVAL (value not on the branch) or
 * Newton's status. */
int cont_point_at(const capsule_params *base, const cont_config *c, const cont_branch *b,
                  double value, cont_point *out);

/* "fold", "period-doubling", "torus", "pitchfork", "branch-point", "stick", "graze-band",
 * "reversal", "sequence", "optimum", "liftoff", "delta". */
const char *cont_kind_name(int kind);
/* "range", "liftoff", "delta", "noconv", "points", "closed", "mirror", "cancelled". */
const char *cont_stop_name(int stop);
/* One sentence on why a branch stopped. */
const char *cont_stop_text(int stop);

#endif
