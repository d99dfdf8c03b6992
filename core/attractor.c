/*
 * Attractors and their catalogue (attractor.h). attractor_identify converges to the run's
 * periodic orbit by Newton's method (floquet_solve, the run's detected period from its final
 * state), then makes one plain pass of the orbit's least period d from the orbit's point,
 * recording the points at tau = nT and nT + T/2, the switches and the time stuck. The point with
 * the smallest theta (then theta', X', each compared within the tolerance) is the orbit's
 * canonical point; the pass's switches are read from it on. Runs without a period are classed by
 * the largest exponent of Benettin's method (lyapunov.h) when asked.
 *
 * The catalogue takes the runs in index order: a run joins the first entry whose orbit holds
 * its canonical point (same period) or, by kind, whose kind it has; else it starts an entry.
 * The entries are then sorted (period, direction, canonical point) and named, and each looks for
 * its mirror image among them.
 */
#include "attractor.h"
#include "floquet.h"
#include "lyapunov.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SWITCHES 64
/* a landed run's monodromy taken within this of its orbit's point gives its multipliers */
#define ATTRACTOR_EXACT_M 1e-9

void attractor_config_default(attractor_config *c)
{
    memset(c, 0, sizeof *c);
    c->tol = 1e-5;
    sim_options_default(&c->opt);
}

/* The pass along the orbit: time stuck, the switches, the caller's cancel hook. */
typedef struct pass {
    const attractor_config *c;
    double stuck;
    int nsw;
    double sw_tau[MAX_SWITCHES];
    int sw_to[MAX_SWITCHES];
    energy_acc energy;
} pass;

static int pass_step(void *user, const sim *s, double t0, double t1)
{
    pass *w = user;
    if (sim_phase(s) == PHASE_STICK && sim_params(s)->friction == FRICTION_EXACT)
        w->stuck += t1 - t0;
    energy_add(&w->energy, s, t0, t1);
    return w->c->cancel && w->c->cancel(w->c->cancel_user);
}

static int pass_event(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)from;
    pass *w = user;
    if (w->nsw < MAX_SWITCHES) {
        w->sw_tau[w->nsw] = tau;
        w->sw_to[w->nsw] = to;
    }
    w->nsw++;
    return 0;
}

static double dist3(const double *a, const double *b)
{
    return fmax(fabs(a[0] - b[0]), fmax(fabs(a[1] - b[1]), fabs(a[2] - b[2])));
}

/* a before b: theta, then theta', then X', each only when they differ by more than tol. */
static int before(const double *a, const double *b, double tol)
{
    for (int k = 0; k < 3; k++)
        if (fabs(a[k] - b[k]) > tol)
            return a[k] < b[k];
    return 0;
}

static double tol_of(const attractor_orbit *o, double tol)
{
    return tol * (o->size + 1e-3);
}

/* One pass of d periods from y0 (a point of the orbit at tau = 0 mod T) into o. CAP_OK,
 * CAP_NOCONV when the pass does not come back to y0, or the run's status. */
static int trace(const capsule_params *p, const attractor_config *c, const double *y0, int d,
                 attractor_orbit *o)
{
    sim_options opt = c->opt;
    opt.variational = 0;
    sim *s = sim_new(p, &opt);
    if (!s)
        return CAP_EINVAL;
    const double T = params_period(p);
    double y[4] = {y0[0], y0[1], 0.0, y0[3]};
    double sec[ATTRACTOR_MAX_PERIOD + 1][3], half[ATTRACTOR_MAX_PERIOD][3];
    int phase_at[ATTRACTOR_MAX_PERIOD + 1];
    sim_set_state(s, 0.0, y);
    pass w = {.c = c};
    energy_init(&w.energy);
    sim_observer obs = {&w, pass_step, pass_event};
    sec[0][0] = y[0];
    sec[0][1] = y[1];
    sec[0][2] = y[3];
    phase_at[0] = sim_phase(s);
    int st = sim_status(s);
    for (int n = 0; n < d && st == CAP_OK; n++) {
        st = sim_advance_to(s, (n + 0.5) * T, &obs);
        sim_state(s, y);
        half[n][0] = y[0];
        half[n][1] = y[1];
        half[n][2] = y[3];
        if (st == CAP_OK)
            st = sim_advance_to(s, (n + 1.0) * T, &obs);
        sim_state(s, y);
        sec[n + 1][0] = y[0];
        sec[n + 1][1] = y[1];
        sec[n + 1][2] = y[3];
        phase_at[n + 1] = sim_phase(s);
    }
    double X_end = y[2];
    sim_free(s);
    if (st != CAP_OK)
        return st;
    o->size = 0.0;
    for (int n = 0; n < d; n++)
        for (int k = 0; k < 3; k++)
            o->size = fmax(o->size, fmax(fabs(sec[n][k]), fabs(half[n][k])));
    double tol = tol_of(o, c->tol);
    if (!(dist3(sec[d], sec[0]) <= tol))
        return CAP_NOCONV;
    energy_per_period(p, &w.energy, &o->energy);
    int ci = 0;
    for (int n = 1; n < d; n++)
        if (before(sec[n], sec[ci], tol))
            ci = n;
    for (int n = 0; n < d; n++)
        memcpy(o->pts[n], sec[(ci + n) % d], sizeof o->pts[n]);
    for (int k = 0; k < 3; k++)
        o->mirror[k] = -half[ci][k];
    o->period = d;
    o->drift = X_end / d;
    o->stick_fraction = w.stuck / (d * T);
    /* the phases of one pass from the canonical point: the switches after it, then before */
    int m = w.nsw < MAX_SWITCHES ? w.nsw : MAX_SWITCHES;
    size_t len = sizeof o->sequence;
    int at = snprintf(o->sequence, len, "%s", floquet_phase_name(phase_at[ci]));
    for (int round = 0; round < 2; round++)
        for (int k = 0; k < m; k++) {
            int after = w.sw_tau[k] >= ci * T;
            if (after != (round == 0) || at <= 0 || (size_t)at >= len)
                continue;
            at += snprintf(o->sequence + at, len - (size_t)at, ", %s",
                           floquet_phase_name(w.sw_to[k]));
        }
    if (m < w.nsw && at > 0 && (size_t)at < len)
        snprintf(o->sequence + at, len - (size_t)at, ", ...");
    o->has_mirror = p->mu_p == p->mu_m && p->nu_p == p->nu_m;
    o->symmetric = 0;
    for (int n = 0; n < d && o->has_mirror; n++)
        if (dist3(o->pts[n], o->mirror) <= tol)
            o->symmetric = 1;
    o->direction = o->symmetric                     ? 0
                   : o->drift > ATTRACTOR_NO_DRIFT  ? 1
                   : o->drift < -ATTRACTOR_NO_DRIFT ? -1
                                                    : 0;
    return CAP_OK;
}

/* No period: class the run by its largest exponent when asked. */
static int no_period(const capsule_params *p, const attractor_config *c, const steady_summary *s,
                     attractor_orbit *o)
{
    o->cls = ATTR_NOPERIOD;
    o->period = 0;
    if (c->chaos_periods <= 0 || p->friction == FRICTION_SIGN)
        return CAP_OK;
    lyapunov_config lc;
    lyapunov_config_on(&lc, c->chaos_periods, &c->opt, c->cancel, c->cancel_user);
    double y0[4];
    memcpy(y0, s->final_state, sizeof y0);
    y0[2] = 0.0;
    lyapunov_result l;
    int st = lyapunov_run(p, &lc, y0, &l);
    if (st == CAP_CANCELLED)
        return st;
    if (st == CAP_OK) {
        o->lyapunov = l.exponent[0];
        if (l.exponent[0] > ATTRACTOR_CHAOS)
            o->cls = ATTR_CHAOTIC;
    }
    return CAP_OK;
}

int attractor_identify(const capsule_params *p, const attractor_config *c, const steady_summary *s,
                       attractor_orbit *o)
{
    memset(o, 0, sizeof *o);
    o->status = s->status;
    o->lyapunov = o->drift = o->stick_fraction = NAN;
    for (int k = 0; k < 3; k++)
        o->re[k] = o->im[k] = o->mod[k] = NAN;
    o->has_mirror = p->mu_p == p->mu_m && p->nu_p == p->nu_m;
    o->energy = s->energy; /* the run's window, until a pass along the orbit accounts it */
    if (s->status != CAP_OK) {
        o->cls = ATTR_STOPPED;
        return CAP_OK;
    }
    if (s->period <= 0 || s->npoincare < 1)
        return no_period(p, c, s, o);
    double y0[4];
    memcpy(y0, s->final_state, sizeof y0);
    y0[2] = 0.0;
    floquet_result f;
    if (p->friction == FRICTION_SIGN) {
        o->newton = CAP_EINVAL;
        f.period = s->period;
    } else {
        /* a run that landed on this orbit by Newton's method (landing.h) gives its point, the
         * one Newton's method would find again here, and its multipliers where their
         * monodromy was taken close enough (else one pass at the point gives them) */
        int landed = s->landed && s->land.period == s->period;
        floquet_config fc;
        floquet_config_default(&fc);
        fc.period = s->period;
        fc.opt = c->opt;
        fc.cancel = c->cancel;
        fc.cancel_user = c->cancel_user;
        if (landed) {
            memcpy(y0, s->land.y, sizeof y0);
            y0[2] = 0.0;
            f.period = s->period;
            memcpy(f.orbit, y0, sizeof f.orbit);
            memcpy(f.re, s->land.re, sizeof f.re);
            memcpy(f.im, s->land.im, sizeof f.im);
            memcpy(f.mod, s->land.mod, sizeof f.mod);
            f.stable = s->land.stable;
        }
        o->newton = !landed ? floquet_solve(p, &fc, y0, &f)
                    : c->rough_multipliers || s->land.m_off <= ATTRACTOR_EXACT_M
                        ? CAP_OK
                        : floquet_monodromy(p, &fc, y0, &f);
        if (o->newton == CAP_CANCELLED)
            return CAP_CANCELLED;
        if (o->newton != CAP_OK)
            return no_period(p, c, s, o);
        memcpy(y0, f.orbit, sizeof y0);
        for (int k = 0; k < 3; k++) {
            o->re[k] = f.re[k];
            o->im[k] = f.im[k];
            o->mod[k] = f.mod[k];
        }
        o->stable = f.stable;
    }
    int st = trace(p, c, y0, f.period, o);
    if (st == CAP_CANCELLED)
        return st;
    if (st != CAP_OK)
        return no_period(p, c, s, o);
    o->cls = ATTR_PERIODIC;
    return CAP_OK;
}

const char *attractor_kind(const attractor_orbit *o, char *buf, size_t len)
{
    if (o->cls != ATTR_PERIODIC) {
        if (len)
            buf[0] = '\0';
        return buf;
    }
    char d = o->symmetric ? 's' : o->direction > 0 ? '+' : o->direction < 0 ? '-' : 'z';
    snprintf(buf, len, "P%d%c", o->period, d);
    return buf;
}

const char *attractor_class_name(const attractor_orbit *o)
{
    switch (o->cls) {
    case ATTR_PERIODIC:
        return "periodic";
    case ATTR_NOPERIOD:
        return "no_period";
    case ATTR_CHAOTIC:
        return "chaotic";
    default:
        return cap_status_name(o->status);
    }
}

/* Does orbit e pass through point y (within the larger of the two tolerances)? */
static int holds(const attractor_orbit *e, const double *y, double tol)
{
    for (int n = 0; n < e->period; n++)
        if (dist3(e->pts[n], y) <= tol)
            return 1;
    return 0;
}

static int same(const attractor_orbit *e, const attractor_orbit *o, int by_state, double tol)
{
    if (e->period != o->period)
        return 0;
    if (!by_state) {
        char a[ATTRACTOR_ID_LEN], b[ATTRACTOR_ID_LEN];
        return !strcmp(attractor_kind(e, a, sizeof a), attractor_kind(o, b, sizeof b));
    }
    double t = fmax(tol_of(e, tol), tol_of(o, tol));
    return holds(e, o->pts[0], t);
}

static int direction_rank(const attractor_orbit *o)
{
    return o->direction > 0 ? 0 : o->direction < 0 ? 1 : o->symmetric ? 2 : 3;
}

static int entry_cmp(const void *pa, const void *pb)
{
    const attractor_entry *a = pa, *b = pb;
    if (a->orbit.period != b->orbit.period)
        return a->orbit.period < b->orbit.period ? -1 : 1;
    int ra = direction_rank(&a->orbit), rb = direction_rank(&b->orbit);
    if (ra != rb)
        return ra < rb ? -1 : 1;
    for (int k = 0; k < 3; k++)
        if (a->orbit.pts[0][k] != b->orbit.pts[0][k])
            return a->orbit.pts[0][k] < b->orbit.pts[0][k] ? -1 : 1;
    return a->first < b->first ? -1 : a->first > b->first;
}

int attractor_catalogue_build(const attractor_orbit *const *orbits, size_t n, int by_state,
                              double tol, attractor_catalogue *cat, int *index)
{
    memset(cat, 0, sizeof *cat);
    cat->by_state = by_state;
    int cap = 0;
    for (size_t i = 0; i < n; i++) {
        const attractor_orbit *o = orbits[i];
        if (index)
            index[i] = -1;
        if (!o)
            continue;
        cat->runs++;
        if (o->cls != ATTR_PERIODIC) {
            cat->noperiod += o->cls == ATTR_NOPERIOD;
            cat->chaotic += o->cls == ATTR_CHAOTIC;
            cat->stopped += o->cls == ATTR_STOPPED;
            continue;
        }
        int k = 0;
        while (k < cat->n && !same(&cat->e[k].orbit, o, by_state, tol))
            k++;
        if (k == cat->n) {
            if (cat->n == cap) {
                int nc = cap ? 2 * cap : 8;
                attractor_entry *ne = realloc(cat->e, (size_t)nc * sizeof *ne);
                if (!ne) {
                    attractor_catalogue_free(cat);
                    return CAP_ENOMEM;
                }
                cat->e = ne;
                cap = nc;
            }
            memset(&cat->e[k], 0, sizeof cat->e[k]);
            cat->e[k].orbit = *o;
            cat->e[k].first = i;
            cat->n++;
        }
        cat->e[k].count++;
        if (index)
            index[i] = k;
    }
    /* the canonical order, and the runs' entries renumbered to it */
    int *where = malloc((size_t)(cat->n ? cat->n : 1) * sizeof *where);
    if (!where) {
        attractor_catalogue_free(cat);
        return CAP_ENOMEM;
    }
    for (int k = 0; k < cat->n; k++)
        cat->e[k].mirror = k; /* the old index, for a moment */
    if (cat->n > 0)           /* an empty catalogue has no array (qsort wants one) */
        qsort(cat->e, (size_t)cat->n, sizeof *cat->e, entry_cmp);
    for (int k = 0; k < cat->n; k++)
        where[cat->e[k].mirror] = k;
    for (size_t i = 0; index && i < n; i++)
        if (index[i] >= 0)
            index[i] = where[index[i]];
    free(where);
    for (int k = 0; k < cat->n; k++) {
        attractor_entry *e = &cat->e[k];
        char kind[ATTRACTOR_ID_LEN], other[ATTRACTOR_ID_LEN];
        attractor_kind(&e->orbit, kind, sizeof kind);
        int nth = 1;
        for (int j = 0; j < k; j++)
            nth += !strcmp(attractor_kind(&cat->e[j].orbit, other, sizeof other), kind);
        if (nth > 1)
            snprintf(e->id, sizeof e->id, "%.8s#%d", kind, nth % 10000);
        else
            snprintf(e->id, sizeof e->id, "%s", kind);
    }
    for (int k = 0; k < cat->n; k++) {
        attractor_entry *e = &cat->e[k];
        e->mirror = -1;
        if (!e->orbit.has_mirror)
            continue;
        if (e->orbit.symmetric) {
            e->mirror = k;
            continue;
        }
        for (int j = 0; j < cat->n && e->mirror < 0; j++) {
            const attractor_orbit *b = &cat->e[j].orbit;
            if (b->period != e->orbit.period)
                continue;
            if (by_state ? holds(b, e->orbit.mirror, fmax(tol_of(b, tol), tol_of(&e->orbit, tol)))
                         : b->direction == -e->orbit.direction && !b->symmetric)
                e->mirror = j;
        }
    }
    return CAP_OK;
}

void attractor_catalogue_free(attractor_catalogue *cat)
{
    free(cat->e);
    memset(cat, 0, sizeof *cat);
}

void attractor_brief_of(const capsule_params *p, const sim_options *opt, const steady_summary *s,
                        attractor_brief *b)
{
    attractor_config c;
    attractor_config_default(&c);
    c.opt = *opt;
    c.rough_multipliers = 1;
    attractor_brief_run(p, &c, s, b);
}

int attractor_brief_valid(const attractor_brief *b)
{
    return memchr(b->id, '\0', sizeof b->id) && b->cls >= ATTR_PERIODIC && b->cls <= ATTR_STOPPED &&
           b->period >= 0 && b->period <= ATTRACTOR_MAX_PERIOD;
}

int attractor_brief_run(const capsule_params *p, const attractor_config *c, const steady_summary *s,
                        attractor_brief *b)
{
    attractor_orbit o;
    int st = attractor_identify(p, c, s, &o);
    memset(b, 0, sizeof *b);
    if (st == CAP_CANCELLED)
        return st;
    attractor_kind(&o, b->id, sizeof b->id);
    b->cls = o.cls;
    b->period = o.period;
    b->direction = o.direction;
    b->symmetric = o.symmetric;
    b->stable = o.stable;
    b->drift = o.drift;
    b->max_multiplier = o.mod[0];
    b->lyapunov = o.lyapunov;
    return CAP_OK;
}
