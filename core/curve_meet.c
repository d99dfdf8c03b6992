/*
 * Where two curves meet (curve_impl.h). After every curve is followed, each pair of the same
 * period and map is searched for crossings of their polylines in the scaled plane (P / |to -
 * from|, Q / |to2 - from2|); a crossing where the two orbits are one (their interpolated
 * states within 1e-3) is a codimension-two point: both conditions hold there. It is refined
 * by Newton's method on the square system (G, phi_a, phi_b) in (z, P, Q), its Jacobian by
 * forward differences, from the crossing, and the point is inserted into both curves; where
 * Newton does not converge the crossing of the polylines is kept, saying so. A meeting a
 * curve found already on its own (a change of the event sequence, a test function) is not
 * added again.
 */
#include "curve_impl.h"
#include "linalg.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int smooth(int k)
{
    return k < CURVE_STICK || k > CURVE_LIFTOFF;
}

/* The work area set for curve t's condition, following its event near tau. */
static void use(cvwork *cw, const cv_track *t, double tau)
{
    cw->kind = t->kind;
    cw->K = t->K;
    cw->half = t->half;
    cw->mech = t->mech;
    cw->mphase = t->mphase;
    cw->tstar = tau;
}

/* (G, phi_a, phi_b) at u from one pass, the non-smooth conditions from its probe record and
 * an optimum last (its orbits are passes of their own). */
static int residual(cvwork *cw, const cv_track *t[2], const double tau[2], const double u[5],
                    double F[5])
{
    int var = cv_cond_variational(t[0]->kind) || cv_cond_variational(t[1]->kind);
    cw->w.probe = smooth(t[0]->kind) && smooth(t[1]->kind) ? NULL : &cw->probe;
    use(cw, t[0], tau[0]);
    floquet_pass b;
    int st = cv_pass(cw, var, u, &b, F);
    for (int n = 0; n < 2 && st == CAP_OK; n++) {
        int k = t[0]->kind == CURVE_OPTIMUM ? 1 - n : n;
        use(cw, t[k], tau[k]);
        st = cv_condition(cw, u, &b, &F[3 + k]);
    }
    return st;
}

/* Newton's method on (G, phi_a, phi_b) = 0 from u; CAP_OK with u the solution. */
static int solve(cvwork *cw, const cv_track *t[2], const double tau[2], double u[5])
{
    double tol[5], sc[5] = {1, 1, 1, cw->prange, cw->qrange};
    for (int i = 0; i < 3; i++)
        tol[i] = fmax(cv_cond_ftol(t[0]->kind, cw->c->ftol, cw->cc.opt.tol),
                      cv_cond_ftol(t[1]->kind, cw->c->ftol, cw->cc.opt.tol));
    for (int k = 0; k < 2; k++)
        tol[3 + k] = cv_cond_tol(t[k]->kind, cw->cc.opt.tol);
    for (int it = 0; it < 30; it++) {
        double F[5], J[25], d[5];
        int st = residual(cw, t, tau, u, F), done = 1;
        if (st != CAP_OK)
            return st;
        for (int i = 0; i < 5; i++)
            done = done && fabs(F[i]) <= tol[i];
        if (done)
            return CAP_OK;
        for (int j = 0; j < 5; j++) {
            double v[5], F1[5],
                h = j < 3 ? 1e-7 * fmax(1.0, fabs(u[j])) : 1e-6 * fmax(fabs(u[j]), 0.1 * sc[j]);
            memcpy(v, u, sizeof v);
            v[j] += h;
            if (residual(cw, t, tau, v, F1) != CAP_OK) {
                h = -h;
                v[j] = u[j] + h;
                if ((st = residual(cw, t, tau, v, F1)) != CAP_OK)
                    return st;
            }
            for (int i = 0; i < 5; i++)
                J[5 * i + j] = (F1[i] - F[i]) / h;
        }
        for (int i = 0; i < 5; i++)
            d[i] = -F[i];
        if ((st = linalg_solve(5, J, d, d)) != CAP_OK)
            return st;
        for (int i = 0; i < 5; i++)
            u[i] += d[i];
    }
    return CAP_NOCONV;
}

/* Insert pt at index at of cv, moving the later points' special indices. */
static int insert_point(curve_curve *cv, size_t at, const curve_point *pt)
{
    if (cv_add_point(cv, pt) < 0)
        return -1;
    memmove(&cv->pts[at + 1], &cv->pts[at], (cv->npts - 1 - at) * sizeof cv->pts[0]);
    cv->pts[at] = *pt;
    for (size_t k = 0; k < cv->nsp; k++)
        if (cv->sp[k].point >= (int)at)
            cv->sp[k].point++;
    if (cv->start >= (int)at)
        cv->start++;
    return 0;
}

/* Whether cv has a meeting with a curve of kind near (p, q) already. */
static int known(const cvwork *cw, const curve_curve *cv, int kind, double p, double q)
{
    for (size_t k = 0; k < cv->nsp; k++)
        if (cv->sp[k].kind == CD2_MEETS && cv->sp[k].other == kind &&
            hypot((cv->sp[k].p - p) / cw->prange, (cv->sp[k].q - q) / cw->qrange) < 1e-3)
            return 1;
    return 0;
}

/* A meeting found: on segment k of each curve, at u (refined or not), the events' instants. */
typedef struct meeting {
    size_t k[2];
    double u[5], tau[2], off;
    int refined;
} meeting;

/* Add meeting m to curve cv (side n of it, met by a curve of kind `other`): its point filled
 * for cv's condition and inserted after segment m->k[n] when it was refined, else point -1. */
static void add_meeting(cvwork *cw, curve_curve *cv, const cv_track *t, const meeting *m, int n,
                        int other)
{
    curve_special s;
    memset(&s, 0, sizeof s);
    s.kind = CD2_MEETS;
    s.other = other;
    s.p = m->u[3];
    s.q = m->u[4];
    s.point = -1;
    if (!m->refined)
        snprintf(s.why, sizeof s.why,
                 "where the two curves' polylines cross, to about %.1g in the plane (scaled)",
                 m->off);
    cvsol x;
    memset(&x, 0, sizeof x);
    memcpy(x.u, m->u, sizeof x.u);
    curve_point pt;
    double tests[CVT_N];
    use(cw, t, m->tau[n]);
    cw->w.probe = smooth(t->kind) ? NULL : &cw->probe;
    if (m->refined && cv_pass(cw, 1, x.u, &x.pass, x.G) == CAP_OK &&
        cv_condition(cw, x.u, &x.pass, &x.phi) == CAP_OK) {
        x.tg = cw->t_last;
        if (cv_fill(cw, &x, &pt, tests) == CAP_OK && insert_point(cv, m->k[n] + 1, &pt) == 0)
            s.point = (int)m->k[n] + 1;
    }
    int si = cv_add_special(cv, &s);
    if (si >= 0 && s.point >= 0)
        cv->pts[s.point].special = si;
}

/* Where segment a0-a1 crosses b0-b1 in the scaled plane: 0 with the fractions, or -1. */
static int cross(const cvwork *cw, const curve_point *a0, const curve_point *a1,
                 const curve_point *b0, const curve_point *b1, double *fa, double *fb)
{
    double x1 = a0->p / cw->prange, y1 = a0->q / cw->qrange, x2 = a1->p / cw->prange,
           y2 = a1->q / cw->qrange, x3 = b0->p / cw->prange, y3 = b0->q / cw->qrange,
           x4 = b1->p / cw->prange, y4 = b1->q / cw->qrange;
    double den = (x1 - x2) * (y3 - y4) - (y1 - y2) * (x3 - x4);
    if (den == 0)
        return -1;
    *fa = ((x1 - x3) * (y3 - y4) - (y1 - y3) * (x3 - x4)) / den;
    *fb = -((x1 - x2) * (y1 - y3) - (y1 - y2) * (x1 - x3)) / den;
    return *fa >= 0 && *fa < 1 && *fb >= 0 && *fb < 1 ? 0 : -1;
}

static double lerp(double a, double b, double f)
{
    return a + f * (b - a);
}

/* The meetings of curves i and j (one period, one map), added to both. */
static void pair(cvwork *cw, curve_result *r, const cv_track *tr, size_t i, size_t j)
{
    meeting m[16];
    int nm = 0;
    const curve_curve *A = &r->cv[i], *B = &r->cv[j];
    for (size_t ka = 0; ka + 1 < A->npts; ka++)
        for (size_t kb = 0; kb + 1 < B->npts && nm < 16; kb++) {
            const curve_point *a0 = &A->pts[ka], *a1 = &A->pts[ka + 1], *b0 = &B->pts[kb],
                              *b1 = &B->pts[kb + 1];
            double fa, fb, dz = 0.0;
            if (cross(cw, a0, a1, b0, b1, &fa, &fb) != 0)
                continue;
            meeting *g = &m[nm];
            for (int n = 0; n < 4; n++) {
                if (n == 2)
                    continue;
                double za = lerp(a0->state[n], a1->state[n], fa);
                double zb = lerp(b0->state[n], b1->state[n], fb);
                dz = fmax(dz, fabs(za - zb) / (1.0 + fabs(za)));
                g->u[n == 3 ? 2 : n] = 0.5 * (za + zb);
            }
            g->u[3] = lerp(a0->p, a1->p, fa);
            g->u[4] = lerp(a0->q, a1->q, fa);
            if (dz > 1e-3 || known(cw, A, B->kind, g->u[3], g->u[4]) ||
                known(cw, B, A->kind, g->u[3], g->u[4]))
                continue;
            g->k[0] = ka;
            g->k[1] = kb;
            g->tau[0] = lerp(a0->tau_event, a1->tau_event, fa);
            g->tau[1] = lerp(b0->tau_event, b1->tau_event, fb);
            g->off = fmax(hypot((a1->p - a0->p) / cw->prange, (a1->q - a0->q) / cw->qrange),
                          hypot((b1->p - b0->p) / cw->prange, (b1->q - b0->q) / cw->qrange));
            const cv_track *t[2] = {&tr[i], &tr[j]};
            double v[5];
            memcpy(v, g->u, sizeof v);
            g->refined = solve(cw, t, g->tau, v) == CAP_OK;
            if (g->refined)
                memcpy(g->u, v, sizeof v);
            nm++;
        }
    /* inserted from the last segment back, so that the earlier indices hold */
    for (int side = 0; side < 2; side++) {
        curve_curve *cv = &r->cv[side ? j : i];
        int other = r->cv[side ? i : j].kind;
        for (int n = 0; n < nm; n++) {
            int last = -1;
            for (int q = 0; q < nm; q++)
                if (m[q].k[side] != (size_t)-1 && (last < 0 || m[q].k[side] > m[last].k[side]))
                    last = q;
            add_meeting(cw, cv, &tr[side ? j : i], &m[last], side, other);
            m[last].k[side] = (size_t)-1;
        }
    }
}

void cv_meetings(cvwork *cw, curve_result *r, const cv_track *tr)
{
    for (size_t i = 0; i < r->ncv; i++)
        for (size_t j = i + 1; j < r->ncv; j++)
            if (tr[i].K == tr[j].K && tr[i].half == tr[j].half)
                pair(cw, r, tr, i, j);
}
