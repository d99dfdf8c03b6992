/*
 * The probe of the two-parameter continuation (curve_impl.h): an observer of every pass that
 * records what the non-smooth kinds' conditions need. On each step it samples the phase's
 * switching functions (s X' in a slip of direction s, the stick band's smaller margin while
 * stuck, and the normal force N) at nine points of the dense output; where the samples have a
 * local minimum inside the phase (also across the ends of steps, and across the section at
 * the end of the pass) it is refined by golden section on the dense output, to about 1e-12 in
 * tau, and kept. At each switch it keeps the band's margin (X' reaching 0 from a slip: stuck
 * when it is positive) and, from the rate q and curvature a of the function that ended the
 * phase at the end of the last step, -q^2 / (2 a): the minimum the function would have reached
 * had the phase gone on, which is how a graze continues past its birth on the side where the
 * new phase exists (to first order in the distance from the graze, where both agree).
 */
#include "curve_impl.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* Function fn of phase ph at t on the step's dense output. */
static double fn_at(const cv_seen *sn, const sim *s, int fn, int ph, double t)
{
    double y[4];
    sim_dense(s, t, y);
    if (fn == CVF_SLIP)
        return ph * y[3];
    if (fn == CVF_BAND) {
        double lo, hi;
        model_stick_margins(sn->p, t, y, &lo, &hi);
        return fmin(lo, hi);
    }
    model_eval e;
    if (model_eval_phase(sn->p, t, y, ph, &e) != CAP_OK)
        return NAN;
    return e.N;
}

/* The least value of fn on [a, b] by golden section; its instant into *tm. */
static double golden(const cv_seen *sn, const sim *s, int fn, int ph, double a, double b,
                     double *tm)
{
    const double r = 0.6180339887498949;
    double x1 = b - r * (b - a), x2 = a + r * (b - a);
    double f1 = fn_at(sn, s, fn, ph, x1), f2 = fn_at(sn, s, fn, ph, x2);
    for (int it = 0; it < 80 && b - a > 1e-12 * (1.0 + fabs(b)); it++) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = fn_at(sn, s, fn, ph, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = fn_at(sn, s, fn, ph, x2);
        }
    }
    *tm = f1 < f2 ? x1 : x2;
    return fmin(f1, f2);
}

static void add_min(cv_seen *sn, int fn, int ph, double tau, double v)
{
    if (sn->nmin >= CV_MINS || !isfinite(v))
        return;
    cv_min *m = &sn->mins[sn->nmin++];
    m->fn = fn;
    m->phase = ph;
    m->tau = tau;
    m->value = v;
}

static void on_start(void *user, const sim *s)
{
    cv_seen *sn = user;
    const capsule_params *p = sim_params(s);
    memset(sn, 0, sizeof *sn);
    sn->p = p;
}

/* The rate and curvature at the step's end of what ends the phase: s X' (slip; from X''), or
 * the band's margins lo and hi (stuck), by one-sided differences over 1e-3 of the step. */
static void end_rates(cv_seen *sn, const sim *s, int ph, double t0, double t1)
{
    double d = 1e-3 * (t1 - t0), y[4];
    if (ph != PHASE_STICK) {
        double q[2];
        for (int k = 0; k < 2; k++) {
            model_eval e;
            sim_dense(s, t1 - k * d, y);
            q[k] = model_eval_phase(sn->p, t1 - k * d, y, ph, &e) == CAP_OK ? ph * e.Xdd : NAN;
        }
        sn->end_q[0] = q[0];
        sn->end_a[0] = (q[0] - q[1]) / d;
        return;
    }
    double m[3][2];
    for (int k = 0; k < 3; k++) {
        sim_dense(s, t1 - k * d, y);
        model_stick_margins(sn->p, t1 - k * d, y, &m[k][0], &m[k][1]);
    }
    for (int j = 0; j < 2; j++) {
        sn->end_q[j] = (3 * m[0][j] - 4 * m[1][j] + m[2][j]) / (2 * d);
        sn->end_a[j] = (m[0][j] - 2 * m[1][j] + m[2][j]) / (d * d);
    }
}

/* Function fn over one step: its interior minima, and the step's tail for the next. */
static void step_fn(cv_seen *sn, const sim *s, int fn, int ph, double t0, double t1, int cont,
                    int first)
{
    double h = t1 - t0, g[9], tm, v;
    for (int k = 0; k < 9; k++)
        g[k] = fn_at(sn, s, fn, ph, t0 + 0.125 * k * h);
    if (g[1] > g[0]) {
        v = golden(sn, s, fn, ph, t0, t0 + 0.125 * h, &tm);
        if (cont && sn->tail[fn]) {
            if (sn->tail_val[fn] < v)
                add_min(sn, fn, ph, sn->tail_tau[fn], sn->tail_val[fn]);
            else
                add_min(sn, fn, ph, tm, v);
        } else if (first) {
            sn->head[fn] = 1;
            sn->head_phase = ph;
            sn->head_val[fn] = v;
            sn->head_tau[fn] = tm;
        }
    }
    for (int k = 1; k < 8; k++)
        if (g[k] < g[k - 1] && g[k] <= g[k + 1]) {
            v = golden(sn, s, fn, ph, t0 + 0.125 * (k - 1) * h, t0 + 0.125 * (k + 1) * h, &tm);
            add_min(sn, fn, ph, tm, v);
        }
    sn->tail[fn] = g[8] < g[7];
    if (sn->tail[fn])
        sn->tail_val[fn] = golden(sn, s, fn, ph, t0 + 0.875 * h, t1, &sn->tail_tau[fn]);
}

static void on_step(void *user, const sim *s, double t0, double t1)
{
    cv_seen *sn = user;
    int ph = sim_phase(s);
    if (!(t1 > t0))
        return;
    int first = !sn->have_prev, cont = sn->have_prev && sn->prev_phase == ph && sn->prev_t1 == t0;
    int f0 = ph == PHASE_STICK ? CVF_BAND : CVF_SLIP;
    sn->tail[ph == PHASE_STICK ? CVF_SLIP : CVF_BAND] = 0;
    step_fn(sn, s, f0, ph, t0, t1, cont, first);
    step_fn(sn, s, CVF_N, ph, t0, t1, cont, first);
    end_rates(sn, s, ph, t0, t1);
    sn->have_prev = 1;
    sn->prev_phase = ph;
    sn->prev_t1 = t1;
}

static void on_event(void *user, const sim *s, double tau, int from, int to)
{
    cv_seen *sn = user;
    if (sn->nev >= CV_EVS)
        return;
    cv_ev *e = &sn->ev[sn->nev++];
    double y[4], lo, hi;
    sim_state(s, y);
    y[3] = 0.0;
    model_stick_margins(sn->p, tau, y, &lo, &hi);
    e->from = from;
    e->to = to;
    e->tau = tau;
    e->margin = fmin(lo, hi);
    model_eval ev;
    e->n_before = model_eval_phase(sn->p, tau, y, from, &ev) == CAP_OK ? ev.N : NAN;
    e->n_after = model_eval_phase(sn->p, tau, y, to, &ev) == CAP_OK ? ev.N : NAN;
    int j = from == PHASE_STICK && to == PHASE_FWD ? 1 : 0;
    double q = sn->end_q[j], a = sn->end_a[j];
    e->born = a > 0 && isfinite(q) ? -q * q / (2 * a) : NAN;
    /* the next step starts a phase: no tail goes on into it */
    sn->tail[0] = sn->tail[1] = sn->tail[2] = 0;
    sn->have_prev = 1;
    sn->prev_phase = to;
    sn->prev_t1 = -1.0;
}

void cv_probe_init(cvwork *cw)
{
    cw->probe.user = &cw->seen;
    cw->probe.start = on_start;
    cw->probe.step = on_step;
    cw->probe.event = on_event;
}

void cv_probe_finish(cv_seen *s, double span)
{
    /* a minimum across the section: falling at the end, rising at the start, one phase */
    for (int fn = 0; fn < 3; fn++) {
        if (!s->tail[fn] || !s->head[fn] || s->prev_phase != s->head_phase ||
            fabs(s->prev_t1 - span) > 1e-9 * (1.0 + span))
            continue;
        int t = s->tail_val[fn] < s->head_val[fn];
        add_min(s, fn, s->head_phase, t ? s->tail_tau[fn] : s->head_tau[fn],
                t ? s->tail_val[fn] : s->head_val[fn]);
    }
}

/* The candidate i of mechanism mech and phase ph: its instant, value and margin; 0, or -1 when
 * i is not one. Lift-off has three kinds: N's interior minima, and N just before and just
 * after each switch (where N jumps with theta''; i counts both sides of each switch). */
static int candidate_i(const cv_seen *s, int i, int mech, int ph, double *t, double *v, double *m)
{
    *m = NAN;
    if (i < s->nmin) {
        const cv_min *x = &s->mins[i];
        int fn = mech == MECH_XGRAZE ? CVF_SLIP : mech == MECH_BAND ? CVF_BAND : CVF_N;
        if (mech == MECH_EVENT || x->fn != fn || (fn == CVF_SLIP && x->phase != ph))
            return -1;
        *t = x->tau;
        *v = x->value;
        return 0;
    }
    int k = (i - s->nmin) / 2, after = (i - s->nmin) % 2;
    const cv_ev *e = &s->ev[k];
    *t = e->tau;
    if (mech == MECH_N) {
        *v = after ? e->n_after : e->n_before;
        return 0;
    }
    if (after || (mech == MECH_BAND) != (e->from == PHASE_STICK) ||
        (mech != MECH_BAND && e->from != ph))
        return -1;
    *v = mech == MECH_EVENT ? e->margin : e->born;
    *m = e->margin;
    return 0;
}

int cv_candidate(const cv_seen *s, int mech, int ph, double tau, double span, double window,
                 double *value, double *at, int *side)
{
    double best = HUGE_VAL;
    int found = 0;
    for (int i = 0; i < s->nmin + 2 * s->nev; i++) {
        double t, v, m;
        if (candidate_i(s, i, mech, ph, &t, &v, &m) != 0 || !isfinite(v))
            continue;
        /* the one nearest tau (the start: the one nearest zero); for lift-off the least N
         * near tau, whichever kind it is (their least is what lifts off, and continuous) */
        double d = isnan(tau) ? fabs(v) : fabs(remainder(t - tau, span));
        if (!isnan(tau) && d > window)
            continue;
        if (mech == MECH_N && !isnan(tau))
            d = v;
        if (d < best) {
            best = d;
            *value = v;
            *at = t;
            /* which piece of the condition: a minimum (+1) or the switch past it (-1); at a
             * switch's margin, stuck (+1) or reversed (-1) */
            *side = mech == MECH_EVENT ? (m >= 0 ? 1 : -1)
                    : mech == MECH_N   ? 1
                    : i < s->nmin      ? 1
                                       : -1;
            found = 1;
        }
    }
    return found ? 0 : -1;
}
