/*
 * The continuation driver (continue.h). The first orbit is found by floquet_solve from the
 * given state at p = from; a branch is then followed by predictor steps along the unit tangent
 * (scaled coordinates (z, p / |to - from|)) and Newton corrections on the plane through the
 * predicted point normal to the tangent. The step grows by 1.5 after an easy correction (at
 * most 3 Newton steps), by 1.1 after 4 or 5, and shrinks by 0.6 after a hard one (8 or more); a
 * failed correction or a tangent that turned by more than 37 degrees halves it (except across a
 * change of the event sequence, where the tangent has a corner). A step that would leave the range
 * is cut to end exactly on it. When a correction fails at the smallest step, the branch ends there:
 * with lift-off or Delta <= 0 the place is bisected to ptol.
 *
 * Between each pair of points continue_locate.c finds the special points; the new branches
 * they ask for (the 2K branch at a period doubling, the asymmetric one at a symmetry-breaking
 * pitchfork, the symmetric one through the tip of an asymmetric branch) are queued and
 * followed in turn, away from where they were born. With c->mirror every asymmetric branch
 * gets its mirror image (docs/MODEL.md 3.1: R y(tau + T/2), R = diag(-1, -1, -1) on the reduced
 * state), each point corrected by Newton at its p.
 */
#include "continue_impl.h"
#include "status.h"
#include "work.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void cont_config_default(cont_config *c)
{
    memset(c, 0, sizeof *c);
    c->param = -1;
    c->from = c->to = NAN;
    c->period = 1;
    c->ds0 = 0.005;
    c->ds_min = 1e-6;
    c->ds_max = 0.02;
    c->max_points = 3000;
    c->max_branches = 12;
    c->ftol = 1e-11;
    c->ptol = 1e-9;
    c->switching = 1;
    sim_options_default(&c->opt);
}

const char *cont_kind_name(int kind)
{
    static const char *const names[CONT_NKINDS] = {
        "fold",       "period-doubling", "torus",    "pitchfork", "branch-point", "stick",
        "graze-band", "reversal",        "sequence", "optimum",   "liftoff",      "delta"};
    return kind >= 0 && kind < CONT_NKINDS ? names[kind] : "?";
}

/* How a branch stops (enum cont_stop): its name and its sentence. */
static const struct {
    const char *name, *text;
} stops[] = {
    {"range", "reached the end of the range"},
    {"liftoff", "the normal force reaches 0 on the orbit (lift-off): outside the model"},
    {"delta", "the slip determinant Delta reaches 0 on the orbit: outside the model"},
    {"noconv", "Newton's method failed at the smallest step"},
    {"points", "the largest number of points was reached"},
    {"closed", "the branch came back to its first point (a closed loop)"},
    {"mirror", "at a pitchfork: it goes on as its own mirror image"},
    {"cancelled", "cancelled"},
};

const char *cont_stop_name(int stop)
{
    return stop >= 0 && stop <= CONT_STOP_CANCELLED ? stops[stop].name : "?";
}

const char *cont_stop_text(int stop)
{
    return stop >= 0 && stop <= CONT_STOP_CANCELLED ? stops[stop].text : "?";
}

static int new_branch(cwork *w, int K, int parent)
{
    cont_result *r = w->res;
    cont_branch *q = realloc(r->br, (r->nbr + 1) * sizeof *q);
    if (!q)
        return -1;
    r->br = q;
    cont_branch *b = &r->br[r->nbr];
    memset(b, 0, sizeof *b);
    b->period = K;
    b->parent = parent;
    b->mirror_of = -1;
    return (int)r->nbr++;
}

static int work_init(cwork *w, const capsule_params *base, const cont_config *c, cont_result *res)
{
    memset(w, 0, sizeof *w);
    w->c = c;
    w->res = res;
    w->p = *base;
    if (params_set(&w->p, c->param, c->from) != CAP_OK)
        return CAP_EINVAL;
    w->cur = c->from;
    w->range = fabs(c->to - c->from);
    w->scale = cont_pscale(w, c->from);
    w->lo = fmin(c->from, c->to);
    w->hi = fmax(c->from, c->to);
    w->sym = w->p.mu_p == w->p.mu_m && w->p.nu_p == w->p.nu_m;
    sim_options o = c->opt;
    o.variational = 1;
    w->var = sim_new(&w->p, &o);
    o.variational = 0;
    w->plain = sim_new(&w->p, &o);
    return w->var && w->plain ? CAP_OK : CAP_EINVAL;
}

static void work_free(cwork *w)
{
    sim_free(w->var);
    sim_free(w->plain);
}

double cont_step_next(double ds, int iters, double ds_min, double ds_max)
{
    if (iters <= 3)
        return fmin(1.5 * ds, ds_max);
    if (iters <= 5)
        return fmin(1.1 * ds, ds_max);
    if (iters >= 8)
        return fmax(0.6 * ds, ds_min);
    return ds;
}

int cont_step_halve(int st, int *fail, double *ds, double ds_min)
{
    if (st == CAP_LIFTOFF || st == CAP_DELTA)
        *fail = st;
    if (!(*ds > ds_min))
        return 0;
    *ds = fmax(0.5 * *ds, ds_min);
    return 1;
}

static double dot4(const double a[4], const double b[4])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

static const double E_P[4] = {0, 0, 0, 1};

/* Follow branch bi from x (converged, with its tangent); the points before it, if any, are in
 * the branch already. Queues the switches met into *q. */
static void follow(cwork *w, int bi, csol *x, cont_switch **q, size_t *nq, size_t *qcap)
{
    const cont_config *c = w->c;
    cont_point pt;
    if (cont_fill(w, x, &pt) != CAP_OK || cont_branch_add_point(&w->res->br[bi], &pt) < 0) {
        w->res->br[bi].stop = CONT_STOP_NOCONV;
        return;
    }
    int reg[3] = {-1, -1, (int)w->res->br[bi].npts - 1}, fail = CAP_NOCONV;
    double ds = c->ds0;
    csol y;
    for (;;) {
        cont_branch *b = &w->res->br[bi];
        b->stop_param = x->u[3];
        cont_rescale(w, x->u[3], x->t);
        /* a branch of period K costs K times as much a point: K times fewer points */
        if ((int)b->npts >= (c->max_points / x->K > 100 ? c->max_points / x->K : 100)) {
            b->stop = CONT_STOP_POINTS;
            return;
        }
        y = *x;
        for (int i = 0; i < 3; i++)
            y.u[i] = x->u[i] + ds * x->t[i];
        y.u[3] = x->u[3] + ds * x->t[3] * w->scale;
        int at_end = y.u[3] > w->hi || y.u[3] < w->lo, st;
        if (at_end) {
            double bound = y.u[3] > w->hi ? w->hi : w->lo;
            double f = (bound - x->u[3]) / (y.u[3] - x->u[3]);
            for (int i = 0; i < 3; i++)
                y.u[i] = x->u[i] + f * ds * x->t[i];
            y.u[3] = bound;
            st = cont_correct(w, x->K, NULL, 0.0, 1, &y);
        } else {
            double s[4];
            cont_scaled(w, y.u, s);
            st = cont_correct(w, x->K, x->t, dot4(x->t, s), 1, &y);
        }
        if (st == CAP_OK)
            st = cont_tangent(w, &y, x->t, x->t);
        if (st == CAP_OK && !at_end && dot4(y.t, x->t) < 0.8 && ds > 8 * c->ds_min &&
            strcmp(b->pts[b->npts - 1].seq, "?") != 0) {
            char s1[CONT_SEQ_LEN + 1];
            cont_param(w, y.u[3]);
            cont_sequence(&y.pass, y.K * params_period(&w->p), s1, NULL);
            if (strcmp(s1, b->pts[b->npts - 1].seq) == 0)
                st = CAP_NOCONV;
        }
        cont_point pb;
        if (st == CAP_OK)
            st = cont_fill(w, &y, &pb);
        if (st != CAP_OK) {
            if (cont_step_halve(st, &fail, &ds, c->ds_min))
                continue;
            if (fail == CAP_LIFTOFF || fail == CAP_DELTA) {
                csol e;
                b->stop = fail == CAP_LIFTOFF ? CONT_STOP_LIFTOFF : CONT_STOP_DELTA;
                if (cont_locate_boundary(w, x, 4 * c->ds_min, &e) == CAP_OK) {
                    cont_special s;
                    memset(&s, 0, sizeof s);
                    s.kind = fail == CAP_LIFTOFF ? CONT_LIFTOFF : CONT_DELTA;
                    s.param = e.u[3];
                    s.value = NAN;
                    s.branch = -1;
                    s.point = (int)b->npts - 1;
                    cont_branch_add_special(b, &s);
                    b->stop_param = e.u[3];
                }
            } else {
                b->stop = CONT_STOP_NOCONV;
            }
            return;
        }
        cont_switch sw[16];
        int nsw = 0;
        int act = cont_locate_between(w, bi, x, &b->pts[reg[2]], &y, &pb, sw, &nsw, 16);
        for (int k = 0; k < nsw; k++) {
            cont_switch *n = cont_grow(*q, qcap, *nq, sizeof **q);
            if (!n)
                break;
            *q = n;
            (*q)[(*nq)++] = sw[k];
        }
        b = &w->res->br[bi];
        if (act == CONT_END_MIRROR) {
            b->stop = CONT_STOP_MIRROR;
            b->stop_param = b->pts[b->npts - 1].param;
            return;
        }
        if (cont_branch_add_point(b, &pb) < 0) {
            b->stop = CONT_STOP_NOCONV;
            return;
        }
        reg[0] = reg[1];
        reg[1] = reg[2];
        reg[2] = (int)b->npts - 1;
        if (reg[0] >= 0) {
            int j = cont_locate_optimum(w, bi, reg[0], reg[1], reg[2]);
            b = &w->res->br[bi];
            for (int k = 1; j >= 0 && k < 3; k++) /* a point inserted before them */
                if (reg[k] >= j)
                    reg[k]++;
        }
        if (c->progress && c->progress(c->user, w->res, (size_t)bi)) {
            b->stop = CONT_STOP_CANCELLED;
            w->cancelled = 1;
            return;
        }
        if (at_end) {
            b->stop = CONT_STOP_RANGE;
            b->stop_param = y.u[3];
            return;
        }
        double s0[4], s1[4];
        cont_scaled(w, y.u, s1);
        double u0[4] = {b->pts[0].state[0], b->pts[0].state[1], b->pts[0].state[3],
                        b->pts[0].param};
        cont_scaled(w, u0, s0);
        double dist = 0.0;
        for (int i = 0; i < 4; i++)
            dist += (s1[i] - s0[i]) * (s1[i] - s0[i]);
        double t1[4];
        cont_tangent_convert(y.t, w->scale, w->range, t1);
        if (b->npts > 20 && sqrt(dist) < 0.5 * ds && dot4(t1, b->pts[0].tangent) > 0.9) {
            b->stop = CONT_STOP_CLOSED;
            return;
        }
        ds = cont_step_next(ds, y.iters, c->ds_min, c->ds_max);
        *x = y;
    }
}

/* Start a queued branch: find its first solution away from the special point. */
static int start_switch(cwork *w, const cont_switch *s, csol *x, cont_point *first)
{
    const csol *at = &s->at;
    w->scale = cont_pscale(w, at->u[3]);
    double zsz = fmax(0.1, fmax(fabs(at->u[0]), fmax(fabs(at->u[1]), fabs(at->u[2]))));
    if (s->type == 3) {
        /* the symmetric branch: at fixed p a little way off the tip, a symmetric orbit */
        for (double d = 1e-3; d > 1e-6; d *= 0.25) {
            *x = *at;
            x->u[3] = at->u[3] + s->dir * d * w->scale;
            if (x->u[3] < w->lo || x->u[3] > w->hi)
                return CAP_EINVAL;
            if (cont_correct(w, s->K, NULL, 0.0, 1, x) != CAP_OK)
                continue;
            double m[4];
            if (cont_mirror_state(w, x->u, m) != CAP_OK)
                continue;
            double as =
                fmax(fabs(m[0] - x->u[0]), fmax(fabs(m[1] - x->u[1]), fabs(m[2] - x->u[2])));
            if (as > 1e-6 * zsz)
                continue;
            if (cont_tangent(w, x, E_P, NULL) != CAP_OK)
                continue;
            if (x->t[3] * s->dir < 0)
                for (int i = 0; i < 4; i++)
                    x->t[i] = -x->t[i];
            csol b = *at;
            memcpy(b.t, x->t, sizeof b.t);
            return cont_fill(w, &b, first);
        }
        return CAP_NOCONV;
    }
    /* PD or a pitchfork on a symmetric branch: along the null vector, p free */
    static const double amp[] = {1e-2, 3e-3, 3e-2, 1e-3};
    double row[4] = {s->v[0], s->v[1], s->v[2], 0.0}, sa[4];
    cont_scaled(w, at->u, sa);
    for (int k = 0; k < 4; k++) {
        double a = amp[k] * zsz;
        *x = *at;
        for (int i = 0; i < 3; i++)
            x->u[i] = at->u[i] + a * s->v[i];
        if (cont_correct(w, s->K, row, dot4(row, sa) + a, 1, x) != CAP_OK)
            continue;
        if (s->type == 1) {
            floquet_pass b;
            if (cont_pass(w, w->plain, s->K / 2, x->u, &b) != CAP_OK || b.r < 1e3 * w->c->ftol)
                continue; /* that is the K-periodic orbit again */
        } else {
            double m[4];
            if (cont_mirror_state(w, x->u, m) != CAP_OK)
                continue;
            double as =
                fmax(fabs(m[0] - x->u[0]), fmax(fabs(m[1] - x->u[1]), fabs(m[2] - x->u[2])));
            if (as < 1e-6 * zsz)
                continue; /* the symmetric orbit again */
            if (x->pass.y1[2] < 0) {
                /* the forward one of the pair: its mirror image */
                x->u[0] = m[0];
                x->u[1] = m[1];
                x->u[2] = m[2];
                if (cont_correct(w, s->K, NULL, 0.0, 1, x) != CAP_OK)
                    continue;
            }
        }
        if (cont_tangent(w, x, row, NULL) != CAP_OK)
            continue;
        double su[4], away[4];
        cont_scaled(w, x->u, su);
        for (int i = 0; i < 4; i++)
            away[i] = su[i] - sa[i];
        if (dot4(x->t, away) < 0)
            for (int i = 0; i < 4; i++)
                x->t[i] = -x->t[i];
        /* the first point: the special point itself as an orbit of this map */
        csol b = *at;
        b.K = s->K;
        if (cont_pass(w, w->var, s->K, b.u, &b.pass) != CAP_OK)
            return CAP_NOCONV;
        memcpy(b.t, x->t, sizeof b.t);
        return cont_fill(w, &b, first);
    }
    return CAP_NOCONV;
}

/* The sequence of the mirror image: + and - exchanged, least rotation again. */
static void mirror_seq(char *seq)
{
    int m = (int)strlen(seq);
    char t[CONT_SEQ_LEN + 1];
    if (seq[0] == '?')
        return;
    for (int k = 0; k < m; k++)
        t[k] = seq[k] == '+' ? '-' : seq[k] == '-' ? '+' : seq[k];
    int best = 0;
    for (int r = 1; r < m; r++)
        for (int k = 0; k < m; k++) {
            char a = t[(r + k) % m], c = t[(best + k) % m];
            if (a != c) {
                if (a < c)
                    best = r;
                break;
            }
        }
    for (int k = 0; k < m; k++)
        seq[k] = t[(best + k) % m];
}

/* The mirror image of branch bi as a new branch. */
static void mirror_branch(cwork *w, int bi)
{
    int mi = new_branch(w, w->res->br[bi].period, w->res->br[bi].parent);
    if (mi < 0)
        return;
    cont_branch *b = &w->res->br[bi], *m = &w->res->br[mi];
    m->mirror_of = bi;
    m->stop = b->stop;
    m->stop_param = b->stop_param;
    for (size_t k = 0; k < b->npts; k++) {
        const cont_point *p = &b->pts[k];
        csol x;
        memset(&x, 0, sizeof x);
        double u[4] = {p->state[0], p->state[1], p->state[3], p->param};
        cont_point q;
        if (cont_mirror_state(w, u, x.u) != CAP_OK ||
            cont_correct(w, b->period, NULL, 0, 0, &x) != CAP_OK || cont_fill(w, &x, &q) != CAP_OK)
            continue;
        memcpy(q.tangent, p->tangent, sizeof q.tangent);
        q.tangent[0] = -q.tangent[0]; /* only its p component is meaningful */
        q.special = p->special;
        if (cont_branch_add_point(m, &q) < 0)
            return;
        b = &w->res->br[bi];
        m = &w->res->br[mi];
    }
    for (size_t k = 0; k < b->nsp; k++) {
        cont_special s = b->sp[k];
        s.branch = -1;
        if (s.kind == CONT_OPTIMUM)
            s.value = -s.value;
        mirror_seq(s.before);
        mirror_seq(s.after);
        if (cont_branch_add_special(m, &s) < 0)
            return;
    }
}

int cont_run(const capsule_params *base, const cont_config *c, const double y0[4], cont_result *out)
{
    memset(out, 0, sizeof *out);
    if (c->param < 0 || !isfinite(c->from) || !isfinite(c->to) || c->from == c->to ||
        c->period < 1 || c->period > CONT_MAX_PERIOD || base->friction == FRICTION_SIGN ||
        !(c->ds_min > 0) || !(c->ds0 >= c->ds_min) || !(c->ds_max >= c->ds0) || c->max_points < 2 ||
        !(c->ftol > 0) || !(c->ptol > 0))
        return out->status = CAP_EINVAL;
    cwork w;
    int st = work_init(&w, base, c, out);
    if (st != CAP_OK) {
        work_free(&w);
        return out->status = st;
    }
    floquet_config fc;
    floquet_config_default(&fc);
    fc.period = c->period;
    fc.opt = c->opt;
    floquet_result fr;
    double y[4] = {y0[0], y0[1], 0.0, y0[3]};
    st = floquet_solve(&w.p, &fc, y, &fr);
    csol x;
    memset(&x, 0, sizeof x);
    if (st == CAP_OK) {
        x.u[0] = fr.orbit[0];
        x.u[1] = fr.orbit[1];
        x.u[2] = fr.orbit[3];
        x.u[3] = c->from;
        st = cont_correct(&w, fr.period, NULL, 0.0, 1, &x);
    }
    if (st == CAP_OK)
        st = cont_tangent(&w, &x, E_P, NULL);
    if (st != CAP_OK) {
        work_free(&w);
        return out->status = st == CAP_SINGULAR ? CAP_NOCONV : st;
    }
    if (x.t[3] * (c->to - c->from) < 0)
        for (int i = 0; i < 4; i++)
            x.t[i] = -x.t[i];
    cont_switch *q = NULL;
    size_t nq = 0, qcap = 0, next = 0;
    int bi = new_branch(&w, x.K, -1);
    if (bi >= 0)
        follow(&w, bi, &x, &q, &nq, &qcap);
    while (next < nq && !w.cancelled && (int)out->nbr < c->max_branches && c->switching) {
        cont_switch s = q[next++];
        if (s.K > CONT_MAX_PERIOD)
            continue;
        cont_point first;
        if (start_switch(&w, &s, &x, &first) != CAP_OK)
            continue;
        bi = new_branch(&w, s.K, s.parent);
        if (bi < 0)
            break;
        out->br[s.parent].sp[s.special].branch = bi;
        if (cont_branch_add_point(&out->br[bi], &first) < 0)
            break;
        follow(&w, bi, &x, &q, &nq, &qcap);
    }
    free(q);
    size_t n = out->nbr;
    for (size_t k = 0; k < n; k++) {
        cont_branch *b = &out->br[k];
        double zmax = 0.0;
        int sym = w.sym && b->npts > 0;
        for (size_t i = 0; i < b->npts; i++)
            zmax = fmax(zmax, fmax(fabs(b->pts[i].state[0]), fabs(b->pts[i].state[1])));
        /* the located pitchforks are not tested: there the symmetric orbit meets the
         * asymmetric ones, its symmetry-breaking multiplier is 1 and the orbit found a ptol
         * away is asymmetric by about the square root of that (1e-5 at tol 1e-10); nor is the
         * first point of a branch started from another, that tip */
        for (size_t i = b->parent >= 0 && b->npts > 1; i < b->npts && sym; i++) {
            int sp = b->pts[i].special;
            if (sp >= 0 && (size_t)sp < b->nsp && b->sp[sp].kind == CONT_PITCHFORK)
                continue;
            sym = b->pts[i].asym < 1e-6 * (1.0 + zmax);
        }
        b->symmetric = sym;
    }
    if (c->mirror && w.sym && !w.cancelled)
        for (size_t k = 0; k < n; k++)
            if (!out->br[k].symmetric)
                mirror_branch(&w, (int)k);
    work_free(&w);
    return out->status = CAP_OK;
}

void cont_result_free(cont_result *r)
{
    for (size_t k = 0; k < r->nbr; k++) {
        free(r->br[k].pts);
        free(r->br[k].sp);
    }
    free(r->br);
    memset(r, 0, sizeof *r);
}

int cont_point_at(const capsule_params *base, const cont_config *c, const cont_branch *b,
                  double value, cont_point *out)
{
    size_t j = 0;
    while (j + 1 < b->npts && !((b->pts[j].param - value) * (b->pts[j + 1].param - value) <= 0))
        j++;
    if (j + 1 >= b->npts)
        return CAP_EINVAL;
    cont_result res;
    memset(&res, 0, sizeof res);
    cwork w;
    int st = work_init(&w, base, c, &res);
    if (st == CAP_OK) {
        const cont_point *A = &b->pts[j], *B = &b->pts[j + 1];
        double ta[4];
        w.scale = cont_pscale(&w, value);
        cont_tangent_convert(A->tangent, w.range, w.scale, ta);
        double f = B->param != A->param ? (value - A->param) / (B->param - A->param) : 0.0;
        csol x;
        memset(&x, 0, sizeof x);
        x.u[0] = A->state[0] + f * (B->state[0] - A->state[0]);
        x.u[1] = A->state[1] + f * (B->state[1] - A->state[1]);
        x.u[2] = A->state[3] + f * (B->state[3] - A->state[3]);
        x.u[3] = value;
        st = cont_correct(&w, b->period, NULL, 0.0, 1, &x);
        if (st == CAP_OK)
            st = cont_tangent(&w, &x, ta, ta);
        if (st == CAP_OK)
            st = cont_fill(&w, &x, out);
    }
    work_free(&w);
    return st;
}

double cont_work_estimate(const capsule_params *base, const cont_config *c)
{
    cwork w;
    memset(&w, 0, sizeof w);
    w.range = fabs(c->to - c->from);
    if (!(w.range > 0) || !isfinite(w.range) || !(c->ds_max > 0))
        return HUGE_VAL;
    capsule_params q = *base;
    double p = c->from, dir = c->to > c->from ? 1.0 : -1.0, evals = 0.0;
    for (int n = 0; n < c->max_points && (p - c->to) * dir < 0; n++) {
        if (params_set(&q, c->param, p) != CAP_OK)
            return HUGE_VAL;
        evals += 10.0 * work_estimate(&q, &c->opt, c->period * params_period(&q));
        p += dir * c->ds_max * cont_pscale(&w, p);
    }
    return evals;
}
