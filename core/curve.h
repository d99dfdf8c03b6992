/*
 * Two-parameter continuation (issue 26): the curves in a plane of two parameters (P, Q) on
 * which a special point of the one-parameter continuation (continue.h) persists. From a
 * special point of a branch followed in P at Q = start2, each curve is followed both ways by
 * pseudo-arclength in (z, P, Q), z = (theta, theta', X') at the section, on an extended
 * system: the periodic-orbit equations P^K(z) - z = 0 of core/continue_orbit.c with the kind's
 * defining condition appended (docs/MODEL.md 5.8):
 *
 *   fold             det(M - I) = 0
 *   period-doubling  det(M + I) = 0
 *   torus            |mu| - 1 = 0 for the complex pair of M (Neimark-Sacker)
 *   pitchfork        on the orbit that is its own mirror image, a fixed point of the
 *                    half-period map H = R Phi(T/2) (docs/MODEL.md 3.1), det(M_h - I) = 0:
 *                    H has the multiplier -1 where the asymmetric pair meets it
 *   stick-onset,     the interior minimum of a switching function along the orbit reaches 0:
 *   reversal, graze, X' in a slip (a stuck interval or a pair of reversals is born there), the
 *   lift-off         stick band's margin while stuck (graze), N (lift-off); or the band's
 *                    margin at an instant X' reaches 0 (stick-onset at a reversal)
 *   zero             the average progression (X after K periods) / K = 0
 *   optimum          its derivative in P along the branch = 0
 *
 * The points are corrected by Newton's method on the extended system, its Jacobian's condition
 * row and the P and Q columns by differences; the curve ends at the edge of the box [from,
 * to] x [from2, to2], where the orbit leaves the model (lift-off, Delta <= 0), where the
 * condition degenerates, or where Newton fails at the smallest step, and says which. On the way
 * the codimension-two points are located: cusps of fold curves, the points where a curve meets
 * another kind (a multiplier of another kind reaching the circle, the event sequence changing,
 * the progression changing sign), strong resonances on torus curves, and the points where
 * two zeros or two optima of the branch in P meet. Exact friction only.
 */
#ifndef CAPSULE_CURVE_H
#define CAPSULE_CURVE_H

#include <stddef.h>

#include "continue.h"

/* The kinds of curves. */
enum curve_kind {
    CURVE_FOLD = 0,
    CURVE_PD,
    CURVE_PITCHFORK,
    CURVE_TORUS,
    CURVE_STICK,    /* a stuck interval appears or vanishes */
    CURVE_GRAZE,    /* the stick band is grazed */
    CURVE_REVERSAL, /* a pair of reversals appears or vanishes */
    CURVE_LIFTOFF,  /* N reaches 0 on the orbit */
    CURVE_ZERO,     /* the average progression is zero */
    CURVE_OPTIMUM,  /* the average progression is optimal in P */
    CURVE_NKINDS
};

/* Why an end of a curve stopped. */
enum curve_end {
    CURVE_END_RANGE = 0,  /* the edge of the box */
    CURVE_END_LIFTOFF,    /* the orbit lifts off (N = 0): outside the model */
    CURVE_END_DELTA,      /* Delta reaches 0 on the orbit */
    CURVE_END_DEGENERATE, /* the defining condition degenerates (see the special point there) */
    CURVE_END_NOCONV,     /* Newton failed at the smallest step */
    CURVE_END_POINTS,     /* max_points reached */
    CURVE_END_CLOSED,     /* the curve came back to its start */
    CURVE_END_CANCELLED
};

/* The codimension-two points. */
enum curve_cd2 {
    CD2_CUSP = 0,       /* a fold curve turns back in the plane: two fold curves meet */
    CD2_FOLD_FLIP,      /* multipliers +1 and -1 */
    CD2_FOLD_TORUS,     /* +1 and a complex pair on the circle */
    CD2_FLIP_TORUS,     /* -1 and a complex pair on the circle */
    CD2_RESONANCE_1_1,  /* a torus curve's pair reaches +1: it becomes real */
    CD2_RESONANCE_1_2,  /* ... reaches -1 */
    CD2_RESONANCE_1_3,  /* the pair's angle passes 2 pi / 3 */
    CD2_RESONANCE_1_4,  /* ... pi / 2 */
    CD2_SYM_FOLD,       /* on a pitchfork curve: the symmetric orbit has a fold too */
    CD2_MEETS,          /* the curve meets one of kind `other` (a multiplier of that kind on
                         * the circle, the event sequence changing, the progression's sign) */
    CD2_DOUBLE_ZERO,    /* a zero curve turns back in Q: two zeros of the branch in P meet */
    CD2_DOUBLE_OPTIMUM, /* an optimum curve turns back in Q: a maximum and a minimum meet */
    CD2_DEGENERATE,     /* the defining condition cannot be evaluated past here (why) */
    CD2_NKINDS
};

/* One point of a curve. */
typedef struct curve_point {
    double p, q;                 /* the two parameters */
    double state[4];             /* (theta, theta', X = 0, X') at the section */
    double re[3], im[3], mod[3]; /* multipliers of the K-period map, largest first */
    int stable;         /* every multiplier inside the unit circle but the kind's critical ones (the
                         * one at +1 of a fold or pitchfork, -1 of a period doubling, the pair of a
                         * torus), which are on it */
    double progression; /* average progression, l per period */
    double stick_fraction; /* stuck share of one pass */
    double test;           /* the defining condition at the point */
    double asym;           /* distance from the orbit to its mirror image (NAN: no symmetry) */
    double tau_event;      /* the non-smooth kinds: the instant of the event the condition
                            * follows, tau from the section (NAN for the smooth kinds) */
    double residual;       /* max |P(z) - z| */
    char seq[CONT_SEQ_LEN + 1];
    int special; /* index of the codimension-two point it is, or -1 */
} curve_point;

typedef struct curve_special {
    int kind;  /* enum curve_cd2 */
    int other; /* CD2_MEETS: the kind of curve met (enum curve_kind; -1: another change of
                * the event sequence) */
    double p, q;
    int point; /* its point on the curve (-1: located on the polylines only, see why) */
    char before[CONT_SEQ_LEN + 1], after[CONT_SEQ_LEN + 1]; /* the sequences on either side */
    char why[120];                                          /* CD2_DEGENERATE: what failed */
} curve_special;

typedef struct curve_curve {
    int kind;         /* enum curve_kind */
    int period;       /* K */
    int branch;       /* the one-parameter branch it started from */
    int from;         /* -1: it started on that branch at Q = start2; else the curve that met it
                       * where it started */
    double p0, q0;    /* where it started */
    int start;        /* the start's index in pts */
    curve_point *pts; /* from one end to the other */
    size_t npts, cap;
    curve_special *sp; /* in the order of the points */
    size_t nsp, spcap;
    int end[2]; /* why each end stopped: at pts[0] and at pts[npts - 1] (enum curve_end) */
} curve_curve;

typedef struct curve_result {
    int status;         /* CAP_OK, or why nothing could start */
    cont_result branch; /* the one-parameter continuation in P at Q = start2 */
    curve_curve *cv;
    size_t ncv;
    long passes;
} curve_result;

/* Called after each point; non-zero stops (CURVE_END_CANCELLED). */
typedef int (*curve_progress)(void *user, const curve_result *r);

typedef struct curve_config {
    cont_config cont;           /* the branch in P: param, from, to, period, options */
    int param2;                 /* Q, an index in the parameter table */
    double from2, to2;          /* Q's range */
    double start2;              /* the Q of the branch in P, inside [from2, to2] */
    int locate;                 /* -1: a curve from every special point; else only from the first
                                 * point of this enum curve_kind from P = from */
    double ds0, ds_min, ds_max; /* arclength steps in (z, P / sP, Q / sQ) */
    int max_points;             /* per curve */
    int max_curves;
    double ftol; /* Newton: max |P(z) - z| */
    curve_progress progress;
    void *user;
} curve_config;

/* Defaults: those of cont_config_default for the branch, param2 -1, no range, locate -1, ds
 * 0.01 in [1e-5, 0.04], 2000 points, 24 curves, ftol 1e-11. */
void curve_config_default(curve_config *c);

/*
 * Follow the branch through y0 (a state at a section at P = from, Q = start2) in P, then the
 * curves of its special points (and of the zeros of its progression) in the plane. Returns
 * out->status: CAP_OK when the branch started (out->ncv may be 0), CAP_EINVAL (a bad
 * configuration), or cont_run's status.
 */
int curve_run(const capsule_params *base, const curve_config *c, const double y0[4],
              curve_result *out);
void curve_result_free(curve_result *r);
/* The right-hand-side evaluations curve_run with c takes at the least: the branch's
 * (cont_work_estimate) and, for each of max_curves curves, 4 / ds_max points of about 60
 * passes each (the corrector's Newton steps with the differences of its Jacobian) of the
 * costliest corner of the box. +inf when a value is out of range. */
double curve_work_estimate(const capsule_params *base, const curve_config *c);

/* The curve kind a one-parameter special point starts, or -1 (branch points, "sequence",
 * Delta, a non-smooth optimum). */
int curve_kind_of(const cont_special *s);
/* "fold", "period-doubling", "pitchfork", "torus", "stick-onset", "graze", "reversal",
 * "lift-off", "zero", "optimum"; the kind of a name or -1. */
const char *curve_kind_name(int kind);
int curve_kind_find(const char *name);
/* "cusp", "fold-flip", "fold-torus", "flip-torus", "resonance-1:1", ... */
const char *curve_cd2_name(int kind);
/* One sentence on a codimension-two kind. */
const char *curve_cd2_text(int kind);
/* "range", "lift-off", "delta", "degenerate", "noconv", "points", "closed", "cancelled". */
const char *curve_end_name(int end);
const char *curve_end_text(int end);

#endif
