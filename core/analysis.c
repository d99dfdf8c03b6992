/*
 * Steady-state runs. A run advances period by period with sim_advance_to(nT), so every
 * Poincare point is the state at exactly tau = nT. The step observer (observe.h) watches the
 * recorded window from the end of the transient on (stuck time, theta range) and, when asked,
 * samples the trajectory on the grid tau = k T/samples by dense output. With rc->converge the
 * transient's Poincare points go to the convergence detector (converge.h), which says when
 * the transient may end (run_config).
 */
#include "analysis.h"
#include "converge.h"
#include "landing.h"
#include "observe.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void analysis_config_default(run_config *rc)
{
    memset(rc, 0, sizeof *rc);
    rc->transient = 100;
    rc->periods = 100;
    rc->samples = 100;
    rc->conv_tol = ANALYSIS_CONV_TOL;
    rc->transient_max = ANALYSIS_TRANSIENT_MAX;
    sim_options_default(&rc->opt);
}

void analysis_summary_free(steady_summary *s)
{
    free(s->poincare);
    s->poincare = NULL;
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

void analysis_brief(const steady_summary *s, steady_brief *b)
{
    memset(b, 0, sizeof *b); /* padding too: points are compared and sent as bytes */
    b->status = s->status;
    b->avg_progression = s->avg_progression;
    b->stick_fraction = s->stick_fraction;
    b->theta_min = s->theta_min;
    b->theta_max = s->theta_max;
    b->period = s->period;
    b->transient_used = s->transient_used;
    b->cycle = s->cycle;
    b->residual = s->residual;
    b->evals = s->evals;
    b->energy = s->energy;
}

int analysis_brief_valid(const steady_brief *b)
{
    return b->status >= 0 && b->status <= CAP_EREMOTE && b->status != CAP_CANCELLED &&
           b->period >= 0 && b->period <= ANALYSIS_MAX_PERIOD;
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

/*
 * The transient's way to the attractor: the run's last Poincare points (landing.h reads them),
 * the residual below which the next landing is tried, and where the run was when it landed
 * (to go on from there if the landing is declined after all).
 */
typedef struct way {
    double hist[LANDING_HISTORY][4];
    int nh;
    int allowed;     /* landing may be tried */
    double next_try; /* when the detector's residual is below this */
    int n_before;    /* the period and point of the run where it landed */
    double before[4];
    long newton_evals;         /* rhs evaluations of every landing tried */
    const analysis_hint *hint; /* a warm start, until its landing has been tried */
    /* a slow approach (docs/MODEL.md 5.2): tried once from farther out; the stable orbit a
     * declined try found, tried again (from it) once star_need of the run's K-steps back
     * from its newest point lie within LANDING_NEAR of it */
    int slow_tried;
    int star_n, star_need;
    analysis_hint star; /* period 0: none */
} way;

/* The run's newest points, K-steps back, within LANDING_NEAR of the remembered orbit: at least
 * w->star_need of them (at its own phase n = star_n mod K). */
static int star_ready(const way *w, int n)
{
    int K = w->star.period;
    if (K < 1 || (n - w->star_n) % K != 0)
        return 0;
    int near = 0;
    for (int i = w->nh - 1; i >= 0 && near < w->star_need; i -= K) {
        if (!(landing_distance(w->hist[i], w->star.y) <= LANDING_NEAR))
            break;
        near++;
    }
    return near >= w->star_need;
}

static void way_push(way *w, const double y[4])
{
    if (w->nh == LANDING_HISTORY) {
        memmove(w->hist, w->hist + 1, (LANDING_HISTORY - 1) * sizeof w->hist[0]);
        w->nh--;
    }
    memcpy(w->hist[w->nh++], y, sizeof w->hist[0]);
}

/* Newton's runs ask the run's progress callback (at the tau the run is at) whether to stop. */
typedef struct ask {
    const run_config *rc;
    double tau;
} ask;

static int ask_cancel(void *user)
{
    const ask *a = user;
    return a->rc->progress && a->rc->progress(a->rc->progress_user, a->tau);
}

/* The tolerance of a landed orbit and of its recorded cycle: cycle_tol, else the run's. */
static double land_tol(const run_config *rc)
{
    return rc->cycle_tol > 0 && rc->cycle_tol < rc->opt.tol ? rc->cycle_tol : rc->opt.tol;
}

/* The detector approaches a cycle closely enough, or a warm start has its periods: try to
 * land (landing.h) from the run's point at tau = n T. *landed = 1 when the run now stands on
 * Newton's orbit at the recording's tolerance. Returns CAP_OK or the status that stopped
 * Newton's runs. */
static int try_land(sim *s, const run_config *rc, const converge *cv, way *w, int n, double T,
                    steady_summary *out, int *landed)
{
    *landed = 0;
    /* a warm start's cycle once the run has two of it; else the detector's, a divisor of it
     * first until a try is declined */
    const analysis_hint *h =
        w->allowed && w->hint && w->nh >= 2 * w->hint->period + 1 ? w->hint : NULL;
    int star = !h && w->allowed && star_ready(w, n);
    if (star)
        h = &w->star;
    int K = h            ? h->period
            : w->allowed ? converge_smallest(cv, w->next_try, out->land_declined == 0)
                         : 0;
    /* a slow approach, whose residual stays above next_try for long: once, from farther out,
     * to find the orbit it approaches */
    int slow = 0;
    if (K < 1 && w->allowed && !w->slow_tried) {
        int k = converge_smallest(cv, ANALYSIS_LAND_SLOW_FROM, 0);
        slow = k >= 1 && cv->q_k[k] >= ANALYSIS_LAND_SLOW_Q;
        K = slow ? k : 0;
    }
    if (K < 1 || w->nh < 2 * K + 1)
        return CAP_OK;
    w->slow_tried |= slow;
    w->hint = NULL;
    ask a = {rc, n * T};
    landing_config lc = {.K = K,
                         .tau0 = n * T,
                         .residual = h ? HUGE_VAL : cv->res_k[K],
                         .guess = h ? h->y : NULL,
                         .near = ANALYSIS_LAND_NEAR,
                         .fine_tol = land_tol(rc),
                         .drift_tol = 1e-9 / ANALYSIS_DRIFT_REL,
                         .drift_abs = 1e-12 / ANALYSIS_DRIFT_ABS,
                         .noise = ANALYSIS_LAND_NOISE * sim_opts(s)->tol,
                         .max_iter = slow || star ? ANALYSIS_LAND_SLOW_ITER : ANALYSIS_LAND_ITER,
                         .shrink = slow || star ? ANALYSIS_LAND_SLOW_SHRINK : 0,
                         .opt = *sim_opts(s),
                         .cancel = ask_cancel,
                         .cancel_user = &a};
    /* a coarse transient only finds the way: Newton's runs are no coarser than
     * ANALYSIS_LAND_TOL times the run's tolerance (the coarse map's fixed point is off by
     * about its tolerance, which the last evaluation's chord step would carry) */
    if (lc.opt.tol > ANALYSIS_LAND_TOL * rc->opt.tol)
        lc.opt.tol = ANALYSIS_LAND_TOL * rc->opt.tol;
    out->land_tries++;
    int v = landing_try(sim_params(s), &lc, (const double(*)[4])w->hist, w->nh, &out->land);
    out->newton_periods += out->land.evaluations * K;
    w->newton_evals += out->land.evals;
    if (v == LANDING_STOPPED)
        return out->land.status;
    if (v != LANDING_OK) {
        out->land_declined++;
        if (!h)
            w->next_try = ANALYSIS_LAND_BACKOFF * cv->res_k[K];
        w->allowed = out->land_tries < ANALYSIS_LAND_TRIES;
        /* a stable orbit the run is not yet near enough (or not yet long enough) to judge:
         * again from it once more of the run is near it */
        w->star.period = 0;
        if (out->land.status == CAP_OK && out->land.stable &&
            (v == LANDING_AWAY || v == LANDING_FARAWAY)) {
            w->star_need = star ? 2 * w->star_need : 3;
            w->star_n = n;
            w->star.period = K;
            memcpy(w->star.y, out->land.y, sizeof w->star.y);
        }
        return CAP_OK;
    }
    w->n_before = n;
    memcpy(w->before, w->hist[w->nh - 1], sizeof w->before);
    sim_options o = *sim_opts(s);
    o.tol = rc->opt.tol;
    sim_set_options(s, &o);
    sim_set_state(s, n * T, out->land.y);
    out->landed = 1;
    *landed = 1;
    return CAP_OK;
}

/*
 * The transient from period n0 on (the run stands at tau = n0 T): a fixed count, or
 * (rc->converge) until the detector sees a converged cycle, or the run lands on one
 * (rc->land). Returns the status; out->transient_used is the number of periods integrated.
 */
static int run_transient(sim *s, const run_config *rc, double T, const sim_observer *obs, int n0,
                         way *w, steady_summary *out)
{
    int st = sim_status(s);
    if (!rc->converge) {
        int n = 1;
        for (; st == CAP_OK && n <= rc->transient; n++)
            st = sim_advance_to(s, n * T, obs);
        out->transient_used = n - 1;
        out->residual = NAN;
        return st;
    }
    double tol = rc->conv_tol > 0 ? rc->conv_tol : ANALYSIS_CONV_TOL;
    int nmax = rc->transient_max > 0 ? rc->transient_max : ANALYSIS_TRANSIENT_MAX;
    if (nmax < rc->transient)
        nmax = rc->transient;
    /* stage 0 (with a coarse_tol): to the attractor at coarse_tol; stage 1: at the run's
     * tolerance until converged to conv_tol. The detector starts afresh in each stage (the
     * coarse map's cycle is not the fine one's), and may give up only once it has seen 16
     * periods of its stage. */
    int coarse = rc->coarse_tol > rc->opt.tol && rc->opt.method->adaptive;
    converge cv;
    double y[4];
    int n = n0, landed = 0;
    for (int stage = coarse ? 0 : 1; stage < 2 && st == CAP_OK && !landed; stage++) {
        sim_options o = *sim_opts(s);
        o.tol = stage == 0 ? rc->coarse_tol : rc->opt.tol;
        if (coarse)
            sim_set_options(s, &o);
        converge_init(&cv, stage == 0 ? 10 * rc->coarse_tol : tol, ANALYSIS_MAX_PERIOD);
        sim_state(s, y);
        converge_push(&cv, y);
        if (n == n0)
            way_push(w, y);
        int stop = 0, m = 0;
        while (st == CAP_OK && n < nmax) {
            st = sim_advance_to(s, (n + 1) * T, obs);
            if (st != CAP_OK)
                break;
            n++;
            m++;
            sim_state(s, y);
            way_push(w, y);
            /* converged by waiting or not: land from here when the detector allows it (a
             * converged run then stands on its orbit at the recording's tolerance) */
            int conv = converge_push(&cv, y);
            st = try_land(s, rc, &cv, w, n, T, out, &landed);
            if (st != CAP_OK || landed || conv)
                break;
            /* past the fixed count, wait on only while the contraction says the tolerance
             * (landing: a residual from which a slow approach lands) is in reach within nmax */
            double eta = w->allowed ? converge_eta_to(&cv, ANALYSIS_LAND_REACH) : converge_eta(&cv);
            if (n >= rc->transient && m > 16 && !(cv.contracting && n + eta <= nmax)) {
                stop = 1;
                break;
            }
        }
        if (stop && stage == 0) { /* nothing converges: the recording at the run's tolerance */
            o.tol = rc->opt.tol;
            sim_set_options(s, &o);
            break;
        }
    }
    out->transient_used = n;
    if (!landed) {
        out->cycle = cv.cycle;
        out->residual = cv.residual;
    } else {
        out->cycle = out->land.period;
        out->residual = NAN; /* until its first pass has come back (analysis_run) */
    }
    return st;
}

/* The detector's distance (converge.h) of two points over the reduced state. */
static double reduced_dist(const double *a, const double *b)
{
    static const int comp[3] = {0, 1, 3};
    double m = 0;
    for (int c = 0; c < 3; c++) {
        int k = comp[c];
        double e = fabs(a[k] - b[k]) / (1.0 + fabs(a[k]));
        if (!(e <= m))
            m = e;
    }
    return m;
}

/* The recorded window: nrec periods from n0 on, into out (status, counts, summary). */
static int record(sim *s, const run_config *rc, double T, observe *ob, const sim_observer *obs,
                  trajectory *traj, int n0, int nrec, steady_summary *out)
{
    const capsule_params *p = sim_params(s);
    int sampling = traj && rc->samples > 0;
    double dts = sampling ? T / rc->samples : 0;
    int traj_on = sampling && (rc->record_transient || rc->transient == 0);
    observe_window(ob, n0 * T);
    double y[4];
    sim_state(s, y);
    out->tau_start = sim_tau(s);
    out->X_start = y[2];
    int st = sim_status(s);
    if (st == CAP_OK && sampling && !traj_on) {
        traj_push(traj, p, sim_tau(s), y, sim_phase(s));
        observe_samples(ob, traj, 0.0, dts, (long)n0 * rc->samples + 1);
    }
    observe_extend(ob, y[0]);
    out->npoincare = 0;
    for (int n = 1; st == CAP_OK && n <= nrec; n++) {
        st = sim_advance_to(s, (n0 + n) * T, obs);
        if (st == CAP_OK) {
            sim_state(s, out->poincare[n - 1]);
            out->npoincare = n;
        }
    }
    return st;
}

int analysis_run(const capsule_params *p, const run_config *rc, const double *y0,
                 steady_summary *out, trajectory *traj)
{
    return analysis_run_hint(p, rc, y0, NULL, out, traj);
}

int analysis_run_hint(const capsule_params *p, const run_config *rc, const double *y0,
                      const analysis_hint *hint, steady_summary *out, trajectory *traj)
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
    observe ob;
    observe_init(&ob);
    ob.on_progress = rc->progress;
    ob.progress_user = rc->progress_user;
    ob.energy_on = 1;
    int sampling = traj && rc->samples > 0;
    double dts = sampling ? T / rc->samples : 0;
    int traj_on = sampling && (rc->record_transient || rc->transient == 0);
    sim_observer obs = observe_sim(&ob);
    int st = sim_status(s);
    if (st == CAP_OK && traj_on) {
        double y[4];
        sim_state(s, y);
        traj_push(traj, p, 0.0, y, sim_phase(s));
        observe_samples(&ob, traj, 0.0, dts, 1);
    }
    way w;
    memset(&w, 0, sizeof w);
    w.allowed =
        rc->converge && rc->land && !sampling && rc->transient > 0 && p->friction == FRICTION_EXACT;
    w.next_try = rc->land_from > 0 ? rc->land_from : ANALYSIS_LAND_FROM;
    w.hint = hint && hint->period >= 1 && hint->period <= ANALYSIS_MAX_PERIOD ? hint : NULL;
    int n0 = 0, K = 0, cyc = 0, nrec = rc->periods;
    for (;;) {
        if (st == CAP_OK)
            st = run_transient(s, rc, T, &obs, n0, &w, out);
        n0 = out->transient_used;
        /* one cycle stands for the recorded window when the transient converged and nothing
         * samples the trajectory */
        K = out->cycle;
        cyc = rc->from_cycle && K > 0 && K <= rc->periods && !sampling;
        nrec = cyc ? K : rc->periods;
        if (cyc && rc->opt.method->adaptive) { /* a landed orbit's own tolerance (landing.h) */
            sim_options o = *sim_opts(s);
            o.tol = out->landed ? out->land.tol : land_tol(rc);
            if (out->landed)
                o.event_tol = out->land.event_tol;
            sim_set_options(s, &o);
        }
        st = record(s, rc, T, &ob, &obs, traj, n0, nrec, out);
        if (!out->landed || st != CAP_OK || out->npoincare < K)
            break;
        /* the landing holds when its first plain pass comes back to the orbit */
        double tol = rc->conv_tol > 0 ? rc->conv_tol : ANALYSIS_CONV_TOL;
        out->residual = reduced_dist(out->poincare[K - 1], out->land.y);
        if (out->residual <= tol)
            break;
        /* declined after all: on from the run's own point, without landing */
        out->landed = 0;
        out->land_declined++;
        w.allowed = 0;
        observe_init(&ob);
        ob.on_progress = rc->progress;
        ob.progress_user = rc->progress_user;
        n0 = w.n_before;
        sim_set_state(s, n0 * T, w.before);
    }
    if (ob.err)
        st = ob.err;
    double y[4];
    sim_state(s, y);
    memcpy(out->final_state, y, sizeof y);
    out->tau_end = sim_tau(s);
    out->X_end = y[2];
    out->status = st;
    out->status_tau = st ? (sim_status(s) ? sim_status_tau(s) : sim_tau(s)) : 0.0;
    double span = out->tau_end - out->tau_start;
    int done = out->npoincare;
    out->avg_progression = done > 0 ? (out->X_end - out->X_start) / done : NAN;
    out->stick_fraction = span > 0 ? ob.stuck / span : NAN;
    out->theta_min = ob.theta_min;
    out->theta_max = ob.theta_max;
    energy_per_period(p, &ob.energy, &out->energy);
    out->energy.valid &= st == CAP_OK;
    if (cyc && st == CAP_OK && done == K) {
        /* the window as the cycle repeated: point n is point n mod K, X advanced by the
         * progression of the cycles before it */
        double dX = out->X_end - out->X_start;
        for (int n = K; n < rc->periods; n++) {
            memcpy(out->poincare[n], out->poincare[n - K], sizeof out->poincare[n]);
            out->poincare[n][2] += dX;
        }
        out->npoincare = done = rc->periods;
        out->from_cycle = 1;
    }
    out->period =
        st == CAP_OK ? analysis_detect_period((const double(*)[4])out->poincare, done) : 0;
    sim_counts c = sim_count(s);
    out->steps = c.steps;
    out->rejected = c.rejected;
    out->evals = c.evals + w.newton_evals;
    out->events = c.events;
    sim_free(s);
    return st;
}
