/*
 * Newton's method on the K-period stroboscopic map (floquet.h). One evaluation of the map is a
 * variational run from the section tau = 0 (the forcing is T-periodic, so any tau = nT is the
 * same section) to K T: it gives P(y) and M = dP/dy together. The Newton step solves
 * (M - I) dy = -(P(y) - y); it is halved until the residual falls (a damped Newton step), and
 * when no step helps or M - I is singular, the map is iterated 20 K periods from the best point
 * (the pull of a stable orbit) and Newton starts again. A point stuck at the section stays at
 * X' = 0: there P's X' row is zero (every perturbation of X' is annihilated) and so is the step's.
 */
#include "floquet.h"
#include "linalg.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

void floquet_config_default(floquet_config *c)
{
    memset(c, 0, sizeof *c);
    c->period = 1;
    c->transient = 100;
    c->max_iter = 20;
    c->ftol = 1e-10;
    c->restarts = 3;
    sim_options_default(&c->opt);
}

const char *floquet_phase_name(int phase)
{
    return phase == PHASE_STICK ? "stick" : phase > 0 ? "slip+" : "slip-";
}

/* What a run's observer is told of: the pass its switches go to (NULL: none) and the
 * configuration whose cancel hook it asks. */
typedef struct strobe_run {
    floquet_pass *b;
    const floquet_config *c;
} strobe_run;

/* The caller's cancel hook, asked after every step. */
static int on_step(void *user, const sim *s, double t0, double t1)
{
    (void)s;
    (void)t0;
    (void)t1;
    const floquet_config *c = ((const strobe_run *)user)->c;
    return c->cancel && c->cancel(c->cancel_user);
}

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    floquet_pass_event(((strobe_run *)user)->b, tau, from, to);
    return 0;
}

void floquet_pass_event(floquet_pass *b, double tau, int from, int to)
{
    if (b->nev < FLOQUET_PASS_EVENTS) {
        b->ev[b->nev].tau = tau;
        b->ev[b->nev].from = from;
        b->ev[b->nev].to = to;
    }
    b->nev++;
}

int floquet_pass_end(const sim *s, floquet_pass *b)
{
    sim_state(s, b->y1);
    sim_tangent(s, b->M);
    b->vstatus = sim_tangent_status(s, &b->vtau);
    b->F[0] = b->y1[0] - b->y[0];
    b->F[1] = b->y1[1] - b->y[1];
    b->F[2] = b->y1[3] - b->y[3];
    b->r = fmax(fabs(b->F[0]), fmax(fabs(b->F[1]), fabs(b->F[2])));
    return isfinite(b->r) ? CAP_OK : CAP_NONFINITE;
}

/* The map from the section tau0 (= nT: any one is the same section, but the integration's
 * rounding and steps follow tau0). */
static int evaluate_at(sim *s, const floquet_config *c, double tau0, int K, double T,
                       floquet_pass *b)
{
    strobe_run h = {b, c};
    sim_observer obs = {&h, on_step, on_event};
    b->nev = 0;
    sim_set_state(s, tau0, b->y);
    b->start_phase = sim_phase(s);
    int st = sim_advance_to(s, tau0 + K * T, &obs);
    return st != CAP_OK ? st : floquet_pass_end(s, b);
}

static int evaluate(sim *s, const floquet_config *c, int K, double T, floquet_pass *b)
{
    return evaluate_at(s, c, 0.0, K, T, b);
}

int floquet_newton_dir(const double y[4], const double y1[4], const double M[9], double dz[3])
{
    double A[9];
    memcpy(A, M, sizeof A);
    for (int i = 0; i < 3; i++)
        A[4 * i] -= 1.0;
    dz[0] = -(y1[0] - y[0]);
    dz[1] = -(y1[1] - y[1]);
    dz[2] = -(y1[3] - y[3]);
    int st = linalg_solve(3, A, dz, dz);
    if (st != CAP_OK)
        return st;
    /* stuck at the section and still stuck K periods on: X' stays 0 */
    if (y[3] == 0.0 && M[6] == 0.0 && M[7] == 0.0 && M[8] == 0.0)
        dz[2] = 0.0;
    return CAP_OK;
}

int floquet_map(sim *s, const floquet_config *c, double tau0, const double y[4], double y1[4],
                double M[9])
{
    floquet_pass b;
    memset(&b, 0, sizeof b);
    memcpy(b.y, y, sizeof b.y);
    int st = evaluate_at(s, c, tau0, c->period, params_period(sim_params(s)), &b);
    memcpy(y1, b.y1, sizeof b.y1);
    memcpy(M, b.M, sizeof b.M);
    return st;
}

int floquet_monodromy(const capsule_params *p, const floquet_config *c, const double y[4],
                      floquet_result *out)
{
    memset(out, 0, sizeof *out);
    sim_options o = c->opt;
    o.variational = 1;
    sim *s = c->period >= 1 ? sim_new(p, &o) : NULL;
    if (!s)
        return out->status = CAP_EINVAL;
    double y1[4];
    int st = floquet_map(s, c, 0.0, y, y1, out->M);
    sim_free(s);
    out->period = c->period;
    memcpy(out->orbit, y, sizeof out->orbit);
    out->residual = fmax(fabs(y1[0] - y[0]), fmax(fabs(y1[1] - y[1]), fabs(y1[3] - y[3])));
    out->progression = (y1[2] - y[2]) / c->period;
    if (st != CAP_OK)
        return out->status = st;
    return out->status = floquet_multipliers(out->M, out);
}

/* The damped Newton step from cur: CAP_OK with cur replaced by a point of smaller residual,
 * or CAP_NOCONV / CAP_SINGULAR when none was found. */
static int newton_step(sim *s, const floquet_config *c, int K, double T, floquet_pass *cur,
                       floquet_pass *try)
{
    double dz[3];
    int st = floquet_newton_dir(cur->y, cur->y1, cur->M, dz);
    if (st != CAP_OK)
        return st;
    double lam = 1.0;
    for (int h = 0; h < 12; h++, lam *= 0.5) {
        memcpy(try->y, cur->y, sizeof try->y);
        try->y[0] += lam * dz[0];
        try->y[1] += lam * dz[1];
        try->y[3] += lam * dz[2];
        int est = evaluate(s, c, K, T, try);
        if (est == CAP_OK && try->r < cur->r) {
            *cur = *try;
            return CAP_OK;
        }
        if (est == CAP_CANCELLED)
            return est;
    }
    return CAP_NOCONV;
}

int floquet_multipliers(const double M[9], floquet_result *out)
{
    int st = linalg_eig(3, M, out->re, out->im);
    if (st != CAP_OK)
        return st;
    out->stable = 1;
    for (int k = 0; k < 3; k++) {
        out->mod[k] = hypot(out->re[k], out->im[k]);
        if (!(out->mod[k] < 1.0))
            out->stable = 0;
    }
    out->kind = out->im[0] != 0.0  ? FLOQUET_COMPLEX
                : out->re[0] < 0.0 ? FLOQUET_REAL_NEG
                                   : FLOQUET_REAL_POS;
    return CAP_OK;
}

/* The start: y0, or the state after the transient of a plain run. */
static int start_point(const capsule_params *p, const floquet_config *c, const double *y0,
                       double y[4])
{
    if (y0) {
        memcpy(y, y0, 4 * sizeof y[0]);
        return CAP_OK;
    }
    sim_options o = c->opt;
    o.variational = 0;
    sim *s = sim_new(p, &o);
    if (!s)
        return CAP_EINVAL;
    strobe_run h = {NULL, c};
    sim_observer obs = {&h, on_step, NULL};
    int st = sim_advance_to(s, c->transient * params_period(p), &obs);
    sim_state(s, y);
    sim_free(s);
    return st;
}

int floquet_solve(const capsule_params *p, const floquet_config *c, const double *y0,
                  floquet_result *out)
{
    memset(out, 0, sizeof *out);
    if (c->period < 1 || c->max_iter < 1 || !(c->ftol > 0) || p->friction == FRICTION_SIGN)
        return out->status = CAP_EINVAL;
    floquet_pass cur, try;
    memset(&cur, 0, sizeof cur);
    int st = start_point(p, c, y0, cur.y);
    if (st != CAP_OK)
        return out->status = st;
    sim_options o = c->opt;
    o.variational = 1;
    sim *s = sim_new(p, &o);
    if (!s)
        return out->status = CAP_EINVAL;
    const int K = c->period;
    const double T = params_period(p);
    cur.y[2] = 0.0; /* X is immaterial: translation invariance */
    st = evaluate(s, c, K, T, &cur);
    for (int attempt = 0; st == CAP_OK && cur.r > c->ftol; attempt++) {
        int it;
        for (it = 0; it < c->max_iter && cur.r > c->ftol; it++) {
            int nst = newton_step(s, c, K, T, &cur, &try);
            if (nst == CAP_CANCELLED)
                st = nst;
            if (nst != CAP_OK)
                break;
            out->iterations++;
        }
        if (st != CAP_OK)
            break;
        if (cur.r <= c->ftol || attempt >= c->restarts)
            break;
        /* fallback: let the map pull the point for 20 K periods, then Newton again */
        out->restarts++;
        sim_set_state(s, 0.0, cur.y);
        strobe_run h = {NULL, c};
        sim_observer obs = {&h, on_step, NULL};
        st = sim_advance_to(s, 20.0 * K * T, &obs);
        if (st == CAP_OK) {
            sim_state(s, cur.y);
            cur.y[2] = 0.0;
            st = evaluate(s, c, K, T, &cur);
        }
    }
    /* one more step where it still helps: the residual to the integration's noise */
    if (st == CAP_OK && cur.r <= c->ftol && cur.r > 1e-3 * c->ftol &&
        newton_step(s, c, K, T, &cur, &try) == CAP_OK)
        out->iterations++;
    /* the least period: the first divisor d of K whose map returns to the point */
    out->period = K;
    for (int d = 1; st == CAP_OK && cur.r <= c->ftol && d < K; d++) {
        if (K % d)
            continue;
        try = cur;
        if (evaluate(s, c, d, T, &try) == CAP_OK && try.r <= 10 * c->ftol) {
            cur = try;
            out->period = d;
            break;
        }
    }
    sim_free(s);
    memcpy(out->orbit, cur.y, sizeof out->orbit);
    out->residual = cur.r;
    if (st != CAP_OK)
        return out->status = st;
    if (!(cur.r <= c->ftol))
        return out->status = CAP_NOCONV;
    memcpy(out->M, cur.M, sizeof out->M);
    out->start_phase = cur.start_phase;
    out->nevents = cur.nev;
    memcpy(out->ev, cur.ev, sizeof out->ev);
    out->tangent_status = cur.vstatus;
    out->tangent_tau = cur.vtau;
    out->progression = (cur.y1[2] - cur.y[2]) / out->period;
    return out->status = floquet_multipliers(cur.M, out);
}
