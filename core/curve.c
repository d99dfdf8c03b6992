/*
 * The two-parameter continuation's driver (curve.h). The branch in P is followed at Q = start2
 * by cont_run; its special points, and the zeros of the progression on its asymmetric branches
 * (where it changes sign between two points), are the starts, in the order of the branches and
 * of their points. Each start is corrected onto its kind's extended system with Q held at start2,
 * which locates it on the branch again; a start that lies on a curve already followed (one of
 * the same kind crossing Q = start2 within 1e-6 sP of it) is skipped. Then the kinds the curves
 * met but no start began (a period-doubling curve that zero curves cross) are followed from the
 * first meeting with each. Each curve is then followed
 * both ways: predictor steps along the unit tangent in (z, P / sP, Q / sQ), corrections on the
 * plane normal to it, the step grown by 1.5 after an easy correction (3 Newton steps or fewer),
 * by 1.1 after 4 or 5, shrunk by 0.6 after 8 or more, halved after a failure or a turn of more
 * than 37 degrees (smooth kinds; the non-smooth ones have corners). A step that would leave the
 * box is cut to end on its edge, with that parameter held there. Where a correction fails at the
 * smallest step the curve ends: at lift-off or Delta <= 0 the last point that converges along the
 * tangent is found by bisection; where the condition could not be evaluated it degenerates. The
 * two halves are joined into one curve from one end to the other.
 */
#include "curve_impl.h"
#include "status.h"
#include "work.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void curve_config_default(curve_config *c)
{
    memset(c, 0, sizeof *c);
    cont_config_default(&c->cont);
    c->param2 = -1;
    c->from2 = c->to2 = c->start2 = NAN;
    c->locate = -1;
    c->ds0 = 0.01;
    c->ds_min = 1e-5;
    c->ds_max = 0.04;
    c->max_points = 2000;
    c->max_curves = 24;
    c->ftol = 1e-11;
}

const char *curve_kind_name(int kind)
{
    static const char *const names[CURVE_NKINDS] = {
        "fold",  "period-doubling", "pitchfork", "torus", "stick-onset",
        "graze", "reversal",        "lift-off",  "zero",  "optimum"};
    return kind >= 0 && kind < CURVE_NKINDS ? names[kind] : "?";
}

int curve_kind_find(const char *name)
{
    for (int k = 0; k < CURVE_NKINDS; k++)
        if (strcmp(name, curve_kind_name(k)) == 0)
            return k;
    return -1;
}

const char *curve_cd2_name(int kind)
{
    static const char *const names[CD2_NKINDS] = {
        "cusp",          "fold-flip",      "fold-torus",    "flip-torus", "resonance-1:1",
        "resonance-1:2", "resonance-1:3",  "resonance-1:4", "sym-fold",   "meets",
        "double-zero",   "double-optimum", "degenerate"};
    return kind >= 0 && kind < CD2_NKINDS ? names[kind] : "?";
}

const char *curve_cd2_text(int kind)
{
    static const char *const text[CD2_NKINDS] = {
        "a cusp: the fold curve turns back, two fold curves meet",
        "a fold-flip point: multipliers +1 and -1",
        "a fold-torus point: +1 and a complex pair on the unit circle",
        "a flip-torus point: -1 and a complex pair on the unit circle",
        "a 1:1 resonance: the complex pair reaches +1 and becomes real",
        "a 1:2 resonance: the complex pair reaches -1 and becomes real",
        "a 1:3 resonance: the complex pair's angle is 2 pi/3",
        "a 1:4 resonance: the complex pair's angle is pi/2",
        "the symmetric orbit folds where it breaks its symmetry",
        "meets another curve",
        "two zeros of the progression in P meet: the zero curve turns back",
        "a maximum and a minimum of the progression in P meet: the optimum curve turns back",
        "the defining condition degenerates"};
    return kind >= 0 && kind < CD2_NKINDS ? text[kind] : "?";
}

/* How a curve ends (enum curve_end): its name and its sentence. */
static const struct {
    const char *name, *text;
} ends[] = {
    {"range", "the edge of the range"},
    {"lift-off", "the orbit lifts off (N = 0): outside the model"},
    {"delta", "Delta reaches 0 on the orbit: outside the model"},
    {"degenerate", "the defining condition degenerates"},
    {"noconv", "Newton's method failed at the smallest step"},
    {"points", "the largest number of points"},
    {"closed", "the curve closes on itself"},
    {"cancelled", "cancelled"},
};

const char *curve_end_name(int end)
{
    return end >= 0 && end <= CURVE_END_CANCELLED ? ends[end].name : "?";
}

const char *curve_end_text(int end)
{
    return end >= 0 && end <= CURVE_END_CANCELLED ? ends[end].text : "?";
}

int curve_kind_of(const cont_special *s)
{
    switch (s->kind) {
    case CONT_FOLD:
        return CURVE_FOLD;
    case CONT_PD:
        return CURVE_PD;
    case CONT_TORUS:
        return CURVE_TORUS;
    case CONT_PITCHFORK:
        return CURVE_PITCHFORK;
    case CONT_STICK:
        return CURVE_STICK;
    case CONT_GRAZE_BAND:
        return CURVE_GRAZE;
    case CONT_REVERSAL:
        return CURVE_REVERSAL;
    case CONT_LIFTOFF:
        return CURVE_LIFTOFF;
    case CONT_OPTIMUM:
        return s->nonsmooth ? -1 : CURVE_OPTIMUM;
    }
    return -1;
}

/* A place a curve starts: its kind, branch and point (for the order; -1 - k: a meeting on
 * curve k), the orbit there. */
typedef struct cv_start {
    int kind, branch, point;
    double u[5];
} cv_start;

static int add_start(cv_start **s, size_t *n, size_t *cap, int kind, int br, int point,
                     const cont_point *a, const cont_point *b, double f, double p, double q)
{
    cv_start *g = cont_grow(*s, cap, *n, sizeof **s);
    if (!g)
        return -1;
    *s = g;
    cv_start *x = &(*s)[(*n)++];
    x->kind = kind;
    x->branch = br;
    x->point = point;
    x->u[0] = a->state[0] + f * (b->state[0] - a->state[0]);
    x->u[1] = a->state[1] + f * (b->state[1] - a->state[1]);
    x->u[2] = a->state[3] + f * (b->state[3] - a->state[3]);
    x->u[3] = p;
    x->u[4] = q;
    return 0;
}

static int start_order(const void *a, const void *b)
{
    const cv_start *x = a, *y = b;
    if (x->branch != y->branch)
        return x->branch - y->branch;
    return x->point - y->point;
}

/* The starts on the branches of r (not the mirror images). */
static int collect_starts(const cont_result *r, double q, cv_start **s, size_t *n)
{
    size_t cap = 0;
    *s = NULL;
    *n = 0;
    for (size_t k = 0; k < r->nbr; k++) {
        const cont_branch *b = &r->br[k];
        if (b->mirror_of >= 0 || b->npts == 0)
            continue;
        for (size_t i = 0; i < b->nsp; i++) {
            const cont_special *sp = &b->sp[i];
            int kind = curve_kind_of(sp);
            const cont_point *pt = &b->pts[sp->point];
            /* from the orbit of its point (a lift-off's special lies past the last orbit) */
            if (kind >= 0 &&
                add_start(s, n, &cap, kind, (int)k, sp->point, pt, pt, 0.0, pt->param, q) != 0)
                return CAP_ENOMEM;
        }
        for (size_t i = 0; i + 1 < b->npts && !b->symmetric; i++) {
            const cont_point *a = &b->pts[i], *c = &b->pts[i + 1];
            double ga = a->progression, gc = c->progression;
            /* not at the tip of a pitchfork, nor where an orbit is its own mirror image: its
             * progression is zero to rounding there, of either sign */
            int tip = (a->special >= 0 && b->sp[a->special].kind == CONT_PITCHFORK) ||
                      (c->special >= 0 && b->sp[c->special].kind == CONT_PITCHFORK);
            double tiny = 1e-6 * (1.0 + fabs(a->state[0]) + fabs(a->state[1]));
            if (!(ga * gc < 0) || tip || !(a->asym > tiny) || !(c->asym > tiny))
                continue;
            double f = ga / (ga - gc);
            if (add_start(s, n, &cap, CURVE_ZERO, (int)k, (int)i, a, c, f,
                          a->param + f * (c->param - a->param), q) != 0)
                return CAP_ENOMEM;
        }
    }
    if (*n > 1)
        qsort(*s, *n, sizeof **s, start_order);
    return CAP_OK;
}

static double dot5(const double a[5], const double b[5])
{
    double s = 0.0;
    for (int i = 0; i < 5; i++)
        s += a[i] * b[i];
    return s;
}

/* Where the step from x to y crosses Q = start2: located with Q held there, kept in xs. */
static void crossing(cvwork *cw, const cvsol *x, const cvsol *y, cv_track *xs)
{
    double q0 = cw->c->start2, fx = x->u[4] - q0, fy = y->u[4] - q0;
    if (!(fx * fy < 0) || xs->n >= 32)
        return;
    cvsol z = *x;
    double f = fx / (fx - fy);
    for (int i = 0; i < 5; i++)
        z.u[i] = x->u[i] + f * (y->u[i] - x->u[i]);
    z.u[4] = q0;
    if (cv_correct(cw, NULL, 0.0, 4, q0, &z) == CAP_OK)
        xs->p[xs->n++] = z.u[3];
}

/* The end of a half after a failure at the smallest step from x (the last point of cv). */
static int end_at_failure(cvwork *cw, curve_curve *cv, const cvsol *x, int fail)
{
    if (fail == CAP_LIFTOFF || fail == CAP_DELTA) {
        /* the last sigma in (0, 4 ds_min) that converges from x along its tangent */
        double lo = 0.0, hi = 4 * cw->c->ds_min, sx[5], sc[5] = {1, 1, 1, cw->sp, cw->sq};
        cv_scaled(cw, x->u, sx);
        cvsol e = *x, y;
        int any = 0;
        for (int it = 0; it < 40 && hi - lo > 1e-10; it++) {
            double m = 0.5 * (lo + hi);
            y = e;
            for (int i = 0; i < 5; i++)
                y.u[i] = (sx[i] + m * x->t[i]) * sc[i];
            if (cv_correct(cw, x->t, dot5(x->t, sx) + m, 0, 0.0, &y) == CAP_OK) {
                lo = m;
                e = y;
                any = 1;
            } else {
                hi = m;
            }
        }
        curve_point pt;
        double t[CVT_N];
        if (any && cv_tangent(cw, &e, x->t) == CAP_OK && cv_fill(cw, &e, &pt, t) == CAP_OK)
            cv_add_point(cv, &pt);
        return fail == CAP_LIFTOFF ? CURVE_END_LIFTOFF : CURVE_END_DELTA;
    }
    if (!cw->why[0])
        return CURVE_END_NOCONV;
    curve_special s;
    memset(&s, 0, sizeof s);
    const curve_point *last = &cv->pts[cv->npts - 1];
    s.kind = CD2_DEGENERATE;
    s.other = -1;
    if (cw->kind == CURVE_TORUS) /* the pair leaves the circle at +1 or -1 */
        s.kind = (last->im[0] != 0 ? last->re[0] : last->re[1]) > 0 ? CD2_RESONANCE_1_1
                                                                    : CD2_RESONANCE_1_2;
    s.p = last->p;
    s.q = last->q;
    s.point = (int)cv->npts - 1;
    strcpy(s.before, last->seq);
    strcpy(s.after, last->seq);
    snprintf(s.why, sizeof s.why, "%s", cw->why);
    int si = cv_add_special(cv, &s);
    if (si >= 0)
        cv->pts[cv->npts - 1].special = si;
    return CURVE_END_DEGENERATE;
}

static int smooth_kind(int k)
{
    return k < CURVE_STICK || k > CURVE_LIFTOFF;
}

/* One half of a curve from x0 (its tangent times dir) into cv; how it ended. */
static int follow_half(cvwork *cw, curve_curve *cv, const cvsol *x0, int dir, cv_track *xs)
{
    const curve_config *c = cw->c;
    cvsol x = *x0, y;
    for (int i = 0; i < 5; i++)
        x.t[i] *= dir;
    double tx[CVT_N], ty[CVT_N], ds = c->ds0;
    curve_point pt;
    if (cv_fill(cw, &x, &pt, tx) != CAP_OK || cv_add_point(cv, &pt) < 0)
        return CURVE_END_NOCONV;
    char seqx[CONT_SEQ_LEN + 1];
    strcpy(seqx, pt.seq);
    int fail = CAP_NOCONV;
    for (;;) {
        if ((int)cv->npts >= c->max_points)
            return CURVE_END_POINTS;
        cv_rescale(cw, x.u, x.t);
        double sx[5], sy[5], sc[5] = {1, 1, 1, cw->sp, cw->sq};
        cv_scaled(cw, x.u, sx);
        y = x;
        for (int i = 0; i < 5; i++)
            y.u[i] = (sx[i] + ds * x.t[i]) * sc[i];
        /* the box: the first edge the step would cross */
        int edge = -1;
        double f = 1.0, bound = 0.0;
        for (int j = 3; j < 5; j++) {
            double lo = j == 3 ? cw->plo : cw->qlo, hi = j == 3 ? cw->phi : cw->qhi;
            double b = y.u[j] > hi ? hi : y.u[j] < lo ? lo : NAN;
            double fj = isnan(b) ? 2.0 : (b - x.u[j]) / (y.u[j] - x.u[j]);
            if (fj < f) {
                f = fj;
                edge = j;
                bound = b;
            }
        }
        int st;
        if (edge >= 0) {
            if (f <= 1e-9)
                return CURVE_END_RANGE;
            for (int i = 0; i < 5; i++)
                y.u[i] = x.u[i] + f * (y.u[i] - x.u[i]);
            y.u[edge] = bound;
            st = cv_correct(cw, NULL, 0.0, edge, bound, &y);
        } else {
            cv_scaled(cw, y.u, sy);
            st = cv_correct(cw, x.t, dot5(x.t, sy), 0, 0.0, &y);
        }
        if (st == CAP_OK)
            st = cv_tangent(cw, &y, x.t);
        if (st == CAP_OK && edge < 0 && dot5(y.t, x.t) < 0.8 && ds > 8 * c->ds_min &&
            smooth_kind(cw->kind))
            st = CAP_NOCONV;
        if (st == CAP_OK)
            st = cv_fill(cw, &y, &pt, ty);
        if (st != CAP_OK) {
            if (cont_step_halve(st, &fail, &ds, c->ds_min))
                continue;
            return end_at_failure(cw, cv, &x, fail);
        }
        fail = CAP_NOCONV;
        cv_locate_cd2(cw, cv, &x, tx, seqx, &y, ty, pt.seq);
        crossing(cw, &x, &y, xs);
        if (cv_add_point(cv, &pt) < 0)
            return CURVE_END_NOCONV;
        cv_cond_accept(cw, &y);
        if (c->progress && c->progress(c->user, cw->res)) {
            cw->cancelled = 1;
            return CURVE_END_CANCELLED;
        }
        if (edge >= 0)
            return CURVE_END_RANGE;
        double s0[5], s1[5], dist = 0.0;
        cv_scaled(cw, x0->u, s0);
        cv_scaled(cw, y.u, s1);
        for (int i = 0; i < 5; i++)
            dist += (s1[i] - s0[i]) * (s1[i] - s0[i]);
        if (cv->npts > 20 && sqrt(dist) < 0.5 * ds && dir * dot5(y.t, x0->t) > 0.9)
            return CURVE_END_CLOSED;
        ds = cont_step_next(ds, y.iters, c->ds_min, c->ds_max);
        x = y;
        memcpy(tx, ty, sizeof tx);
        strcpy(seqx, pt.seq);
    }
}

/* The curve from the halves a (forward from the start) and b (backward): b reversed, then a. */
static int join(curve_curve *cv, const curve_curve *a, const curve_curve *b)
{
    size_t nb = b->npts > 0 ? b->npts - 1 : 0; /* b's first point is a's */
    for (size_t i = 0; i < nb; i++)
        if (cv_add_point(cv, &b->pts[b->npts - 1 - i]) < 0)
            return CAP_ENOMEM;
    for (size_t i = 0; i < a->npts; i++)
        if (cv_add_point(cv, &a->pts[i]) < 0)
            return CAP_ENOMEM;
    cv->start = (int)nb;
    for (size_t k = b->nsp; k-- > 0;) {
        curve_special s = b->sp[k];
        s.point = (int)(b->npts - 1) - s.point;
        int si = cv_add_special(cv, &s);
        if (si < 0)
            return CAP_ENOMEM;
        cv->pts[s.point].special = si;
    }
    for (size_t k = 0; k < a->nsp; k++) {
        curve_special s = a->sp[k];
        s.point += (int)nb;
        int si = cv_add_special(cv, &s);
        if (si < 0)
            return CAP_ENOMEM;
        cv->pts[s.point].special = si;
    }
    return CAP_OK;
}

static void free_curve(curve_curve *cv)
{
    free(cv->pts);
    free(cv->sp);
    memset(cv, 0, sizeof *cv);
}

/* Both runs at tolerance tol (<= 0: the configured one). */
static void set_tol(cvwork *cw, double tol)
{
    sim_options o = cw->cc.opt;
    if (tol > 0)
        o.tol = fmin(o.tol > 0 ? o.tol : 1e-11, tol);
    o.variational = 1;
    sim_set_options(cw->w.var, &o);
    o.variational = 0;
    sim_set_options(cw->w.plain, &o);
}

/* The start corrected onto the kind's system with Q held at fixq, with its tangent. */
static int start_point(cvwork *cw, const cv_start *s, int K, double fixq, cvsol *x)
{
    cw->kind = s->kind;
    cw->K = K;
    cw->half = s->kind == CURVE_PITCHFORK;
    if (cw->half && (!cw->w.sym || K % 2 == 0))
        return CAP_EINVAL;
    /* a non-smooth kind on an orbit that is its own mirror image: its event and the mirror
     * one happen at once, and on the half-period map (the symmetric orbits) they stay one */
    if (!smooth_kind(s->kind) && cw->w.sym && K % 2 == 1)
        cw->half = !(cv_asym(cw, s->u) > 1e-6 * (1.0 + fabs(s->u[0]) + fabs(s->u[1])));
    cw->w.probe = smooth_kind(s->kind) ? NULL : &cw->probe;
    cw->mech = MECH_NONE;
    cw->tstar = NAN;
    set_tol(cw, s->kind == CURVE_OPTIMUM ? 1e-12 : 0);
    memset(x, 0, sizeof *x);
    memcpy(x->u, s->u, sizeof x->u);
    double t[5] = {0, 0, 0, 0, 1};
    cv_rescale(cw, x->u, t);
    int st = cv_cond_start(cw, x->u);
    if (st == CAP_OK)
        st = cv_correct(cw, NULL, 0.0, 4, fixq, x);
    if (st == CAP_OK)
        st = cv_tangent(cw, x, NULL);
    if (st == CAP_OK)
        cv_cond_accept(cw, x);
    return st;
}

/* Follow the curve of start s into out; CAP_OK, or why it could not start. */
static int follow_curve(cvwork *cw, const cv_start *s, const cvsol *x, curve_curve *out,
                        cv_track *xs)
{
    curve_curve a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    memset(out, 0, sizeof *out);
    a.kind = b.kind = s->kind;
    double sp = cw->sp, sq = cw->sq, t0 = cw->tstar;
    xs->kind = s->kind;
    xs->K = cw->K;
    xs->half = cw->half;
    xs->mech = cw->mech;
    xs->mphase = cw->mphase;
    xs->n = 0;
    xs->p[xs->n++] = x->u[3];
    int ea = follow_half(cw, &a, x, 1, xs), eb = CURVE_END_CLOSED;
    if (ea != CURVE_END_CLOSED && !cw->cancelled) {
        cw->sp = cw->w.scale = sp;
        cw->sq = sq;
        cw->tstar = t0;
        eb = follow_half(cw, &b, x, -1, xs);
    }
    out->kind = s->kind;
    out->period = cw->K;
    out->branch = s->branch;
    out->from = s->point < 0 ? -s->point - 1 : -1;
    out->p0 = x->u[3];
    out->q0 = x->u[4];
    out->end[0] = eb;
    out->end[1] = ea;
    int st = join(out, &a, &b);
    free_curve(&a);
    free_curve(&b);
    set_tol(cw, 0);
    return st;
}

static int check(const curve_config *c, const capsule_params *base)
{
    double lo = fmin(c->from2, c->to2), hi = fmax(c->from2, c->to2);
    if (c->param2 < 0 || c->param2 == c->cont.param || !isfinite(c->from2) || !isfinite(c->to2) ||
        c->from2 == c->to2 || !(c->start2 >= lo && c->start2 <= hi) ||
        (params_writes(c->param2) & params_writes(c->cont.param)) != 0 ||
        base->friction == FRICTION_SIGN || !(c->ds_min > 0) || !(c->ds0 >= c->ds_min) ||
        !(c->ds_max >= c->ds0) || c->max_points < 2 || !(c->ftol > 0))
        return CAP_EINVAL;
    capsule_params q = *base;
    if (params_set(&q, c->param2, c->from2) != CAP_OK ||
        params_set(&q, c->param2, c->to2) != CAP_OK)
        return CAP_EINVAL;
    return CAP_OK;
}

/* Whether start x lies on a curve already followed (one of its kind crossing Q = start2
 * there). */
static int on_curve(const cvwork *cw, const cv_track *xs, size_t n, int kind, double p)
{
    for (size_t k = 0; k < n; k++)
        for (int i = 0; xs[k].kind == kind && i < xs[k].n; i++)
            if (fabs(xs[k].p[i] - p) < 1e-6 * cw->sp)
                return 1;
    return 0;
}

/* Whether a curve of kind passes within 1e-4 (scaled) of (p, q). */
static int near_curve(const cvwork *cw, const curve_result *r, int kind, double p, double q)
{
    for (size_t k = 0; k < r->ncv; k++)
        for (size_t i = 0; r->cv[k].kind == kind && i + 1 < r->cv[k].npts; i++) {
            const curve_point *a = &r->cv[k].pts[i], *b = &r->cv[k].pts[i + 1];
            double ax = a->p / cw->prange, ay = a->q / cw->qrange, dx = b->p / cw->prange - ax,
                   dy = b->q / cw->qrange - ay, x = p / cw->prange - ax, y = q / cw->qrange - ay;
            double l2 = dx * dx + dy * dy, t = l2 > 0 ? (x * dx + y * dy) / l2 : 0.0;
            t = fmax(0.0, fmin(1.0, t));
            if (hypot(x - t * dx, y - t * dy) < 1e-4)
                return 1;
        }
    return 0;
}

/* Follow the curve of start s (Q held at fixq to put it on its curve) unless it lies on one
 * followed already: 1 when added, 0 when not, -1 when out of memory. */
static int add_curve(cvwork *cw, curve_result *out, cv_track *xs, const cv_start *s, int K,
                     double fixq)
{
    cvsol x;
    if (start_point(cw, s, K, fixq, &x) != CAP_OK ||
        (fixq == cw->c->start2 ? on_curve(cw, xs, out->ncv, s->kind, x.u[3])
                               : near_curve(cw, out, s->kind, x.u[3], x.u[4])))
        return 0;
    curve_curve *g = realloc(out->cv, (out->ncv + 1) * sizeof *g);
    if (!g)
        return -1;
    out->cv = g;
    if (follow_curve(cw, s, &x, &out->cv[out->ncv], &xs[out->ncv]) != CAP_OK) {
        free_curve(&out->cv[out->ncv]);
        return -1;
    }
    out->ncv++;
    return 1;
}

/* The curves of the kinds met on the way that no start on the branch began (a period-doubling
 * curve the zero curves meet, ...), each from the first point it was met at. */
static int meeting_starts(cvwork *cw, curve_result *out, cv_track *xs)
{
    for (size_t k = 0; k < out->ncv && (int)out->ncv < cw->c->max_curves; k++)
        for (size_t i = 0; i < out->cv[k].nsp && !cw->cancelled; i++) {
            const curve_special *sp = &out->cv[k].sp[i];
            if (sp->kind != CD2_MEETS || sp->other < 0 || sp->point < 0 ||
                (int)out->ncv >= cw->c->max_curves || near_curve(cw, out, sp->other, sp->p, sp->q))
                continue;
            const curve_point *pt = &out->cv[k].pts[sp->point];
            cv_start s = {sp->other, out->cv[k].branch, -1 - (int)k, {0}};
            double u[5] = {pt->state[0], pt->state[1], pt->state[3], pt->p, pt->q};
            memcpy(s.u, u, sizeof u);
            if (add_curve(cw, out, xs, &s, out->cv[k].period, pt->q) < 0)
                return CAP_ENOMEM;
        }
    return CAP_OK;
}

int curve_run(const capsule_params *base, const curve_config *c, const double y0[4],
              curve_result *out)
{
    memset(out, 0, sizeof *out);
    if (check(c, base) != CAP_OK)
        return out->status = CAP_EINVAL;
    capsule_params b2 = *base;
    params_set(&b2, c->param2, c->start2);
    int st = cont_run(&b2, &c->cont, y0, &out->branch);
    if (st != CAP_OK)
        return out->status = st;
    cvwork cw;
    cv_start *starts = NULL;
    size_t ns = 0;
    cv_track *xs = NULL;
    st = cv_work_init(&cw, base, c, out);
    if (st == CAP_OK)
        st = collect_starts(&out->branch, c->start2, &starts, &ns);
    if (st == CAP_OK && !(xs = calloc((size_t)c->max_curves + 1, sizeof *xs)))
        st = CAP_ENOMEM;
    for (size_t i = 0; st == CAP_OK && i < ns && !cw.cancelled; i++) {
        if ((int)out->ncv >= c->max_curves)
            break;
        if (c->locate >= 0 && starts[i].kind != c->locate)
            continue;
        int K = out->branch.br[starts[i].branch].period, added;
        if ((added = add_curve(&cw, out, xs, &starts[i], K, c->start2)) < 0)
            st = CAP_ENOMEM;
        if (added > 0 && c->locate >= 0)
            break;
    }
    if (st == CAP_OK && c->locate < 0)
        st = meeting_starts(&cw, out, xs);
    if (st == CAP_OK && !cw.cancelled)
        cv_meetings(&cw, out, xs);
    free(starts);
    free(xs);
    cv_work_free(&cw);
    out->passes = out->branch.passes;
    return out->status = st;
}

void curve_result_free(curve_result *r)
{
    for (size_t k = 0; k < r->ncv; k++)
        free_curve(&r->cv[k]);
    free(r->cv);
    cont_result_free(&r->branch);
    memset(r, 0, sizeof *r);
}

double curve_work_estimate(const capsule_params *base, const curve_config *c)
{
    capsule_params q = *base;
    if (params_set(&q, c->param2, c->start2) != CAP_OK || !(c->ds_max > 0))
        return HUGE_VAL;
    double evals = cont_work_estimate(&q, &c->cont), worst = 0.0;
    for (int k = 0; k < 4; k++) {
        capsule_params v = *base;
        if (params_set(&v, c->cont.param, k & 1 ? c->cont.to : c->cont.from) != CAP_OK ||
            params_set(&v, c->param2, k & 2 ? c->to2 : c->from2) != CAP_OK)
            return HUGE_VAL;
        worst = fmax(worst, work_estimate(&v, &c->cont.opt, c->cont.period * params_period(&v)));
    }
    return evals + c->max_curves * (4.0 / c->ds_max) * 60.0 * worst;
}
