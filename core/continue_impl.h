/*
 * What the three files of the continuation share (continue.h): the work area, a converged
 * solution with its map evaluation, and the corrector, tangent and location steps. Not a
 * public interface: core/continue*.c only.
 */
#ifndef CAPSULE_CONTINUE_IMPL_H
#define CAPSULE_CONTINUE_IMPL_H

#include "continue.h"
#include "floquet.h"

/* An observer of every pass besides the continuation's own (the two-parameter continuation's
 * grazing functions, core/curve_probe.c): told when a run starts, after each step and at each
 * switch, as sim.h's observer is. */
typedef struct cprobe {
    void *user;
    void (*start)(void *user, const sim *s);
    void (*step)(void *user, const sim *s, double t0, double t1);
    void (*event)(void *user, const sim *s, double tau, int from, int to);
} cprobe;

/* The work area of one cont_run. */
typedef struct cwork {
    capsule_params p; /* the parameters of the last pass (base with param set) */
    double cur;       /* the param value p holds */
    const cont_config *c;
    sim *var, *plain; /* a variational and a plain run of the same options */
    double scale;     /* p enters the arclength as p / scale (cont_pscale, set per step) */
    double range;     /* |to - from| */
    double lo, hi;    /* the range */
    int sym;          /* the symmetry of docs/MODEL.md 3.1 holds (mu_p = mu_m, nu_p = nu_m) */
    cont_result *res;
    int cancelled;
    int polish;          /* Newton takes one more step after reaching ftol (for the optimum) */
    const cprobe *probe; /* told of every pass, or NULL */
} cwork;

/* A pass (floquet_pass) keeps every switch of a sequence. */
_Static_assert(FLOQUET_PASS_EVENTS == CONT_SEQ_LEN, "a pass holds a sequence's switches");

/* A solution u = (theta, theta', X', p) with the map evaluated there. */
typedef struct csol {
    double u[4];
    int K;
    floquet_pass pass; /* of the variational run at u */
    double Gp[3];      /* dP/dp at u (central differences) */
    double t[4];       /* unit tangent in scaled coordinates */
    int iters;
} csol;

/* Scaled coordinates: (z, p / scale). */
void cont_scaled(const cwork *w, const double u[4], double s[4]);
/* The scale of p at p: min(|to - from|, max(|p|, 1)). The range when it is moderate; over a
 * range of decades the parameter's own size, so that a step moves p by at most ds_max times
 * its size and what happens near p = 1 is resolved the same whatever the range's far end. */
double cont_pscale(const cwork *w, double p);
/* The unit tangent t of scale s_from (p component dp/ds / s_from) in scale s_to. */
void cont_tangent_convert(const double t[4], double s_from, double s_to, double out[4]);
/* Set w->scale to cont_pscale(p), converting the tangent t (of the old scale) with it. */
void cont_rescale(cwork *w, double p, double t[4]);
/* Set the parameter on both runs; CAP_EINVAL when out of range. */
int cont_param(cwork *w, double p);
/* One pass of the K-period map from u with run s (w->var or w->plain), with the switches
 * the driver's end-of-step test misses found and taken (continue_orbit.c). */
int cont_pass(cwork *w, sim *s, int K, const double u[4], floquet_pass *b);
/* The same over any number of periods (half a period: the symmetric orbits' map). */
int cont_pass_span(cwork *w, sim *s, double periods, const double u[4], floquet_pass *b);
/* The next step after a point that took iters Newton iterations: 1.5 ds within 3, 1.1 ds
 * within 5, 0.6 ds from 8, ds otherwise, kept in [ds_min, ds_max]. */
double cont_step_next(double ds, int iters, double ds_min, double ds_max);
/* After a failed step of status st (a lift-off or Delta kept in *fail): 1 with *ds halved,
 * not below ds_min, when a smaller step is left to try; 0 when *ds is ds_min already. */
int cont_step_halve(int st, int *fail, double *ds, double ds_min);
/* dP/dp at u by central differences (one-sided at the end of the parameter's range). */
int cont_gp(cwork *w, int K, const double u[4], double Gp[3]);
/*
 * Newton's method from x->u for G(z, p) = 0 with the bordering row . (scaled u) = rhs, or with
 * p fixed when row is NULL; x->pass is the evaluation at the converged point, x->Gp too when
 * with_gp. CAP_OK, CAP_NOCONV or the status of a pass (lift-off, Delta).
 */
int cont_correct(cwork *w, int K, const double *row, double rhs, int with_gp, csol *x);
/* The unit tangent at x from its M and Gp, bordered by row (scaled); oriented along ref when
 * ref is not NULL. CAP_OK or CAP_SINGULAR. */
int cont_tangent(const cwork *w, csol *x, const double row[4], const double *ref);
/* A branch point from a solution (multipliers, sequence, tests, sections, mirror distance). */
int cont_fill(cwork *w, const csol *x, cont_point *pt);
/* The mirror image (docs/MODEL.md 3.1) of the orbit through u at the section: R y(T/2). */
int cont_mirror_state(cwork *w, const double u[4], double m[4]);
/* Durations of the phases of the cyclic sequence of a pass (in seq's order); how many, or -1
 * when the pass had too many switches. */
int cont_sequence(const floquet_pass *b, double KT, char seq[CONT_SEQ_LEN + 1], double *dur);
/* The kind of a change of sequence from s1 (phase durations d1) to s2, from the phase born
 * there: the shortest of the side with more phases. A stuck one: CONT_STICK; a slip between
 * two stuck ones: CONT_GRAZE_BAND; a slip next to one of the other direction: CONT_REVERSAL;
 * else CONT_SEQUENCE. */
int cont_seq_change_kind(const char *s1, const double *d1, const char *s2, const double *d2);
/* A unit vector v with A v ~ 0 for a nearly singular 3x3 A (inverse iteration). */
void cont_null_vector(const double A[9], double v[3]);

/* p with room for n + 1 elements of size bytes (capacity *cap, doubled as needed), or NULL
 * (p still valid then) when out of memory. */
void *cont_grow(void *p, size_t *cap, size_t n, size_t size);
/* Append a point (copied) to a branch; its index or -1 when out of memory. */
int cont_branch_add_point(cont_branch *b, const cont_point *pt);
/* Insert a point at index i, shifting the specials' point indices; 0 or -1. */
int cont_branch_insert_point(cont_branch *b, size_t i, const cont_point *pt);
/* Append a special point; its index or -1. */
int cont_branch_add_special(cont_branch *b, const cont_special *sp);

/* Special points between two consecutive converged solutions a and b of branch br: located,
 * inserted before b's point (not yet added), acted on (switches queued by the caller from
 * *act). Returns what to do next (enum cont_action). */
enum cont_action { CONT_GO_ON = 0, CONT_END_MIRROR = 1 };
typedef struct cont_switch {
    int type; /* 0: a new branch from u, t; 1: PD; 2: symmetry-breaking pitchfork; 3: the
               * symmetric branch through a pitchfork tip, dir +1 / -1 in p */
    int K;
    int parent, special;
    int dir;
    csol at; /* the special point's solution */
    double v[3];
} cont_switch;
int cont_locate_between(cwork *w, int br, const csol *a, const cont_point *pa, const csol *b,
                        const cont_point *pb, cont_switch *sw, int *nsw, int maxsw);
/* The optimum of the progression around regular points i0 < i1 < i2 of branch br, if the
 * progression turns there: located and inserted; the index of the point inserted, or -1. */
int cont_locate_optimum(cwork *w, int br, int i0, int i1, int i2);
/* Where a branch ends with a failing pass (lift-off, Delta): the last sigma in (0, ds) that
 * converges from a along its tangent; its solution into *end. CAP_OK or not found. */
int cont_locate_boundary(cwork *w, const csol *a, double ds, csol *end);

#endif
