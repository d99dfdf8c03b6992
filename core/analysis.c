/*
 * Steady-state runs. A run advances period by period with sim_advance_to(nT), so every
 * Poincare point is the state at exactly tau = nT. A step observer accumulates the stuck
 * time, the theta range (extrema inside a step are found on the dense output where theta'
 * changes sign) and, when asked, samples the trajectory on a uniform grid by dense output.
 */
#include "analysis.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void run_config_default(run_config *rc)
{
    memset(rc, 0, sizeof *rc);
    rc->transient = 100;
    rc->periods = 100;
    rc->samples = 100;
    sim_options_default(&rc->opt);
}

void traj_init(trajectory *t)
{
    memset(t, 0, sizeof *t);
}

void traj_free(trajectory *t)
{
    free(t->s);
    free(t->ev_tau);
    free(t->ev_phase);
    traj_init(t);
}

void summary_free(steady_summary *s)
{
    free(s->poincare);
    s->poincare = NULL;
}

int traj_push(trajectory *t, const capsule_params *p, double tau, const double y[4], int phase)
{
    if (t->n == t->cap) {
        size_t nc = t->cap ? 2 * t->cap : 1024;
        traj_sample *ns = realloc(t->s, nc * sizeof *ns);
        if (!ns)
            return CAP_ENOMEM;
        t->s = ns;
        t->cap = nc;
    }
    traj_sample *s = &t->s[t->n++];
    s->tau = tau;
    memcpy(s->y, y, sizeof s->y);
    s->phase = phase;
    model_eval e;
    int ph = phase;
    if (p->friction == FRICTION_SIGN)
        ph = y[3] > 0 ? PHASE_FWD : y[3] < 0 ? PHASE_BWD : PHASE_STICK;
    if (model_eval_phase(p, tau, y, ph, &e) != CAP_OK)
        e.N = e.D = e.F = e.thdd = NAN;
    s->N = e.N;
    s->D = e.D;
    s->F = e.F;
    s->thdd = e.thdd;
    return CAP_OK;
}

static int traj_event(trajectory *t, double tau, int phase)
{
    if (t->nev == t->evcap) {
        size_t nc = t->evcap ? 2 * t->evcap : 256;
        double *nt = realloc(t->ev_tau, nc * sizeof *nt);
        if (!nt)
            return CAP_ENOMEM;
        t->ev_tau = nt;
        int *np = realloc(t->ev_phase, nc * sizeof *np);
        if (!np)
            return CAP_ENOMEM;
        t->ev_phase = np;
        t->evcap = nc;
    }
    t->ev_tau[t->nev] = tau;
    t->ev_phase[t->nev] = phase;
    t->nev++;
    return CAP_OK;
}

typedef struct recorder {
    const capsule_params *p;
    int active;   /* inside the recorded window */
    double stuck; /* stuck time in the window */
    double thmin, thmax;
    trajectory *traj; /* may be NULL */
    int traj_on;
    double dts; /* sample spacing */
    long next;  /* index of the next sample time (tau = next * dts) */
    int err;
} recorder;

static void extend(recorder *r, double th)
{
    if (th < r->thmin)
        r->thmin = th;
    if (th > r->thmax)
        r->thmax = th;
}

static int on_step(void *user, const sim *s, double t0, double t1)
{
    recorder *r = user;
    if (r->traj_on && r->traj) {
        while (r->next * r->dts <= t1 + 1e-12 * r->dts) {
            double t = r->next * r->dts, y[4];
            if (t > t1)
                t = t1;
            sim_dense(s, t, y);
            if (traj_push(r->traj, r->p, t, y, sim_phase(s)))
                return r->err = CAP_ENOMEM;
            r->next++;
        }
    }
    if (!r->active)
        return 0;
    if (sim_phase(s) == PHASE_STICK && r->p->friction == FRICTION_EXACT)
        r->stuck += t1 - t0;
    double y0[4], y1[4];
    sim_dense(s, t0, y0);
    sim_dense(s, t1, y1);
    extend(r, y0[0]);
    extend(r, y1[0]);
    if ((y0[1] > 0) != (y1[1] > 0)) {
        /* theta' changes sign: bisect for the extremum of theta on the dense output */
        double a = t0, b = t1, ga = y0[1];
        for (int i = 0; i < 60 && b - a > 1e-13; i++) {
            double m = 0.5 * (a + b), ym[4];
            sim_dense(s, m, ym);
            if ((ym[1] > 0) == (ga > 0))
                a = m;
            else
                b = m;
        }
        double ye[4];
        sim_dense(s, 0.5 * (a + b), ye);
        extend(r, ye[0]);
    }
    return 0;
}

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)from;
    recorder *r = user;
    if (r->traj_on && r->traj && traj_event(r->traj, tau, to))
        return r->err = CAP_ENOMEM;
    return 0;
}

int analysis_detect_period(const double (*pts)[4], int n)
{
    double scale[4] = {0, 0, 0, 0};
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 4; k++)
            if (fabs(pts[i][k]) > scale[k])
                scale[k] = fabs(pts[i][k]);
    for (int p = 1; p <= ANALYSIS_MAX_PERIOD && 2 * p <= n; p++) {
        int ok = 1;
        for (int i = p; i < n && ok; i++) {
            static const int comp[3] = {0, 1, 3};
            for (int c = 0; c < 3; c++) {
                int k = comp[c];
                if (fabs(pts[i][k] - pts[i - p][k]) > 1e-6 * (1.0 + scale[k])) {
                    ok = 0;
                    break;
                }
            }
        }
        if (ok)
            return p;
    }
    return 0;
}

double analysis_cm_per_period(const capsule_params *p, double avg_l)
{
    return avg_l * p->l * 100.0;
}

double analysis_velocity_cm_s(const capsule_params *p, double avg_l)
{
    double period_s = params_period(p) / params_omega_n(p);
    return analysis_cm_per_period(p, avg_l) / period_s;
}

int analysis_run(const capsule_params *p, const run_config *rc, const double *y0,
                 steady_summary *out, trajectory *traj)
{
    memset(out, 0, sizeof *out);
    if (rc->transient < 0 || rc->periods < 1)
        return out->status = CAP_EINVAL;
    sim *s = sim_new(p, &rc->opt);
    if (!s)
        return out->status = CAP_EINVAL;
    if (y0)
        sim_set_state(s, 0.0, y0);
    out->poincare = calloc((size_t)rc->periods, sizeof *out->poincare);
    if (!out->poincare) {
        sim_free(s);
        return out->status = CAP_ENOMEM;
    }
    double T = params_period(p);
    recorder r = {p, 0, 0, HUGE_VAL, -HUGE_VAL, traj, 0, 0, 0, 0};
    if (traj && rc->samples > 0) {
        r.dts = T / rc->samples;
        r.traj_on = rc->record_transient || rc->transient == 0;
        r.next = r.traj_on ? 0 : (long)rc->transient * rc->samples;
    }
    sim_observer obs = {&r, on_step, on_event};
    int st = sim_status(s);
    if (st == CAP_OK && r.traj_on && traj) {
        double y[4];
        sim_state(s, y);
        traj_push(traj, p, 0.0, y, sim_phase(s));
        r.next = 1;
    }
    for (int n = 1; st == CAP_OK && n <= rc->transient; n++)
        st = sim_advance_to(s, n * T, &obs);
    double y[4];
    sim_state(s, y);
    out->tau_start = sim_tau(s);
    out->X_start = y[2];
    r.active = 1;
    if (st == CAP_OK && traj && rc->samples > 0 && !r.traj_on) {
        r.traj_on = 1;
        traj_push(traj, p, sim_tau(s), y, sim_phase(s));
        r.next = (long)rc->transient * rc->samples + 1;
    }
    extend(&r, y[0]);
    for (int n = 1; st == CAP_OK && n <= rc->periods; n++) {
        st = sim_advance_to(s, (rc->transient + n) * T, &obs);
        if (st == CAP_OK) {
            sim_state(s, out->poincare[n - 1]);
            out->npoincare = n;
        }
    }
    if (r.err)
        st = r.err;
    sim_state(s, y);
    memcpy(out->final_state, y, sizeof y);
    out->tau_end = sim_tau(s);
    out->X_end = y[2];
    out->status = st;
    out->status_tau = st ? (sim_status(s) ? sim_status_tau(s) : sim_tau(s)) : 0.0;
    double span = out->tau_end - out->tau_start;
    int done = out->npoincare;
    out->avg_progression = done > 0 ? (out->X_end - out->X_start) / done : NAN;
    out->stick_fraction = span > 0 ? r.stuck / span : NAN;
    out->theta_min = r.thmin;
    out->theta_max = r.thmax;
    out->period =
        st == CAP_OK ? analysis_detect_period((const double(*)[4])out->poincare, done) : 0;
    out->steps = sim_steps(s);
    out->rejected = sim_rejected(s);
    out->evals = sim_evals(s);
    out->events = sim_events(s);
    sim_free(s);
    return st;
}
