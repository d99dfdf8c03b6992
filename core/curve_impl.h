/*
 * What the files of the two-parameter continuation share (curve.h): the work area, the probe
 * that watches each pass for the grazing functions, a solution of the extended system, and the
 * steps (pass, condition, corrector, tangent, codimension-two location). Not a public
 * interface: core/curve*.c only.
 */
#ifndef CAPSULE_CURVE_IMPL_H
#define CAPSULE_CURVE_IMPL_H

#include "continue_impl.h"
#include "curve.h"

#define CV_MINS 48 /* interior minima a pass keeps */
#define CV_EVS  48 /* switches a pass keeps */

/* The switching functions whose interior minima the probe finds (curve_probe.c). */
enum cv_fn {
    CVF_SLIP = 0, /* s X' in a slip of direction s */
    CVF_BAND = 1, /* the stick band's smaller margin while stuck */
    CVF_N = 2     /* the normal force */
};

/* An interior local minimum of function fn in a phase. */
typedef struct cv_min {
    int fn, phase;
    double tau, value;
} cv_min;

/* A switch: X' reaching 0 from a slip (to stuck or to the other direction), or stuck to slip. */
typedef struct cv_ev {
    int from, to;
    double tau;
    double margin; /* X' = 0 from a slip: the band's smaller margin there (> 0: it sticks) */
    double n_before, n_after; /* N there in the phase before and after */
    /* the minimum the function that ended the phase (s X' of the slip, the band's margin of
     * the stuck phase) would have reached without the switch, -q^2 / (2 a) from its rate q and
     * its curvature a there: what a graze born just before becomes on the other side */
    double born;
} cv_ev;

/* What the probe saw in the last pass. */
typedef struct cv_seen {
    int nmin, nev;
    cv_min mins[CV_MINS];
    cv_ev ev[CV_EVS];
    /* the step before: its phase and end, and per function its last two samples, whether it
     * fell at the end and the least value found on its last eighth */
    int have_prev, prev_phase;
    double prev_t1;
    int tail[3];
    double tail_tau[3], tail_val[3];
    /* the first step's head (a minimum at the pass's start) per function */
    int head[3], head_phase;
    double head_tau[3], head_val[3];
    double end_q[2], end_a[2]; /* at the last step's end: rate and curvature of s X' or of
                                * the band's margins (lo, hi) */
    const capsule_params *p;
} cv_seen;

/* The mechanisms of the non-smooth kinds: which candidate the condition follows. */
enum cv_mech {
    MECH_NONE = 0,
    MECH_XGRAZE, /* X' grazes 0 in a slip of direction phase: a min of s X', or (born) an X' = 0
                  * switch from that slip. Always a stick onset: at the minimum X'' = 0, so the
                  * holding force D is the friction force s mu N, at the band's edge, and turning
                  * into the band: where X' dips below 0 the capsule sticks */
    MECH_EVENT,  /* the band's margin at an X' = 0 switch from a slip of direction phase: > 0 it
                  * sticks, < 0 it reverses (stick onset or reversal, from either side) */
    MECH_BAND,   /* the band's margin grazes 0 while stuck, or (born) a stuck-to-slip switch */
    MECH_N       /* N reaches 0: at an interior minimum, or just before or after a switch */
};

/* The test functions along a curve (codimension two). */
enum cv_test {
    CVT_FOLD = 0, /* det(M - I); on pitchfork curves det(M_h + I) */
    CVT_PD,       /* det(M + I) */
    CVT_TORUS,    /* |pair| - 1, NAN without a complex pair */
    CVT_ZERO,     /* the progression (NAN on a symmetric orbit) */
    CVT_TQ,       /* the tangent's Q component (zero and optimum curves turn back) */
    CVT_CUSP,     /* the tangent's (P, Q) part along the previous point's (fold curves) */
    CVT_R3,       /* a torus curve's angle - 2 pi / 3 */
    CVT_R4,       /* ... - pi / 2 */
    CVT_N
};

/* The work area of one curve_run. */
typedef struct cvwork {
    cwork w; /* passes, P set through it (w.c->param) */
    cont_config cc;
    const curve_config *c;
    int qi;        /* Q's index */
    double qcur;   /* the Q the runs hold */
    double sp, sq; /* P and Q enter the arclength as P / sp, Q / sq */
    double prange, qrange;
    double plo, phi, qlo, qhi; /* the box */
    curve_result *res;
    int kind, K, half; /* half: the pitchfork's half-period map */
    int mech, mphase;  /* the non-smooth kinds' mechanism and its phase */
    double tstar;      /* its instant, tracked from point to point */
    double t_last;     /* the candidate's instant at the last condition */
    int side_last;     /* and its side (cv_candidate; 0 for the smooth kinds) */
    char why[120];     /* why the condition could not be evaluated (degenerate) */
    cv_seen seen;
    cprobe probe;
    int cancelled;
} cvwork;

/* A solution u = (theta, theta', X', P, Q) of the extended system with what was computed there. */
typedef struct cvsol {
    double u[5];
    floquet_pass pass; /* the variational pass (the half-period one for the pitchfork) at u */
    double G[3];       /* the orbit equations */
    double phi;        /* the condition */
    double J[20];      /* rows G and phi over (z, P, Q), unscaled */
    double t[5];       /* unit tangent in (z, P / sp, Q / sq) */
    double tg;         /* the non-smooth kinds: the candidate's instant at u */
    int side;          /* ... and its side */
    int iters;
} cvsol;

/* curve_probe.c: the probe's callbacks (user = &cvwork.seen), the wrap-up after a pass (a
 * minimum across the section) and the candidate of mechanism mech, phase ph nearest tau within
 * window (cyclic over span; tau NAN: the one nearest zero); 0 with its value, instant and side
 * (which piece of the piecewise-smooth condition it is), or -1. */
void cv_probe_init(cvwork *cw);
void cv_probe_finish(cv_seen *s, double span);
int cv_candidate(const cv_seen *s, int mech, int ph, double tau, double span, double window,
                 double *value, double *at, int *side);

/* curve_pass.c */
int cv_work_init(cvwork *cw, const capsule_params *base, const curve_config *c, curve_result *r);
void cv_work_free(cvwork *cw);
/* Set Q on both runs (P is set by each pass). */
int cv_setq(cvwork *cw, double q);
/* Scaled coordinates and the tangent of old scales in new ones; set sp, sq at u. */
void cv_scaled(const cvwork *cw, const double u[5], double s[5]);
void cv_rescale(cvwork *cw, const double u[5], double t[5]);
/* A pass at u (variational or plain; the half-period map for the pitchfork) and its G. */
int cv_pass(cvwork *cw, int var, const double u[5], floquet_pass *b, double G[3]);
/* curve_sys.c: Newton's method on (G, phi) bordered by row . s(u) = rhs (row NULL: u[fix] =
 * fixval). CAP_OK with x->J at the solution, CAP_NOCONV, or a pass's status. */
int cv_correct(cvwork *cw, const double *row, double rhs, int fix, double fixval, cvsol *x);
/* The unit tangent at x from x->J, bordered by ref (scaled; oriented along it) or, when ref is
 * NULL, by the Q axis, else the P axis. */
int cv_tangent(const cvwork *cw, cvsol *x, const double *ref);
/* The public point of x (a full pass for the multipliers, the sequence, the stick share). */
int cv_fill(cvwork *cw, const cvsol *x, curve_point *pt, double tests[CVT_N]);

/* curve_cond.c */
/* The kind's condition at u from the pass b just made there (the probe's record of it). */
int cv_condition(cvwork *cw, const double u[5], const floquet_pass *b, double *phi);
/* Whether the condition needs the monodromy (its differences in z are variational passes),
 * whether it depends on z at all, and the tolerance it is solved to with runs at tol. */
int cv_cond_variational(int kind);
int cv_cond_zfree(int kind);
double cv_cond_tol(int kind, double tol);
/* The step of the condition's differences in z (relative). */
double cv_cond_zstep(int kind);
/* The orbit equations' tolerance on a curve of kind, of ftol with runs at tol. */
double cv_cond_ftol(int kind, double ftol, double tol);
/* Choose the non-smooth kinds' mechanism at the start u (a pass made there); CAP_OK or
 * CAP_EINVAL when nothing grazes. */
int cv_cond_start(cvwork *cw, const double u[5]);
/* After a point is accepted: the tracked instant moves to the candidate's. */
void cv_cond_accept(cvwork *cw, const cvsol *x);
/* The distance from the orbit through u to its mirror image (docs/MODEL.md 3.1), NAN without
 * the symmetry. */
double cv_asym(cvwork *cw, const double u[5]);
/* The test functions at x (its full-period pass, its distance to its mirror image). */
void cv_tests(cvwork *cw, const cvsol *x, const floquet_pass *full, double asym,
              double tests[CVT_N]);

/* What the driver keeps of a curve: its condition (kind, period, map, mechanism) and where it
 * crosses Q = start2 (to skip starts that lie on it). */
typedef struct cv_track {
    int kind, K, half, mech, mphase;
    double p[32];
    int n;
} cv_track;

/* curve_meet.c: where two curves of r of one orbit cross (their polylines, then the point
 * where both conditions hold by Newton's method), added to both as CD2_MEETS. */
void cv_meetings(cvwork *cw, curve_result *r, const cv_track *tr);

/* curve_cd2.c: the codimension-two points between consecutive points a and b of curve cv
 * (with their tests), located on a's plane and added (the point too); returns 1 when the curve
 * must end there (a degenerate condition). */
int cv_locate_cd2(cvwork *cw, curve_curve *cv, const cvsol *a, const double ta[CVT_N],
                  const char *seqa, const cvsol *b, const double tb[CVT_N], const char *seqb);
/* Append a point / a special point to a curve; its index or -1. */
int cv_add_point(curve_curve *cv, const curve_point *pt);
int cv_add_special(curve_curve *cv, const curve_special *s);

#endif
