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
 * The transient: a fixed count, or (rc->converge) until the detector sees a converged cycle.
 * Returns the status; *used is the number of periods integrated.
 */
static int run_transient(sim *s, const run_config *rc, double T, const sim_observer *obs,
                         steady_summary *out)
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
    int n = 0;
    for (int stage = coarse ? 0 : 1; stage < 2 && st == CAP_OK; stage++) {
        sim_options o = *sim_opts(s);
        o.tol = stage == 0 ? rc->coarse_tol : rc->opt.tol;
        if (coarse)
            sim_set_options(s, &o);
        converge_init(&cv, stage == 0 ? 10 * rc->coarse_tol : tol, ANALYSIS_MAX_PERIOD);
        sim_state(s, y);
        converge_push(&cv, y);
        int stop = 0, m = 0;
        while (st == CAP_OK && n < nmax) {
            st = sim_advance_to(s, (n + 1) * T, obs);
            if (st != CAP_OK)
                break;
            n++;
            m++;
            sim_state(s, y);
            if (converge_push(&cv, y))
                break;
            /* past the fixed count, wait on only while the contraction says the tolerance
             * is in reach within nmax */
            if (n >= rc->transient && m > 16 &&
                !(cv.contracting && n + converge_eta(&cv) <= nmax)) {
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
    out->cycle = cv.cycle;
    out->residual = cv.residual;
    return st;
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
    if (st == CAP_OK)
        st = run_transient(s, rc, T, &obs, out);
    int n0 = out->transient_used;
    observe_window(&ob, n0 * T);
    double y[4];
    sim_state(s, y);
    out->tau_start = sim_tau(s);
    out->X_start = y[2];
    if (st == CAP_OK && sampling && !traj_on) {
        traj_push(traj, p, sim_tau(s), y, sim_phase(s));
        observe_samples(&ob, traj, 0.0, dts, (long)n0 * rc->samples + 1);
    }
    observe_extend(&ob, y[0]);
    /* one cycle stands for the recorded window when the transient converged and nothing
     * samples the trajectory */
    int K = out->cycle;
    int cyc = rc->from_cycle && K > 0 && K <= rc->periods && !sampling;
    int nrec = cyc ? K : rc->periods;
    for (int n = 1; st == CAP_OK && n <= nrec; n++) {
        st = sim_advance_to(s, (n0 + n) * T, &obs);
        if (st == CAP_OK) {
            sim_state(s, out->poincare[n - 1]);
            out->npoincare = n;
        }
    }
    if (ob.err)
        st = ob.err;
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
    out->steps = sim_steps(s);
    out->rejected = sim_rejected(s);
    out->evals = sim_evals(s);
    out->events = sim_events(s);
    sim_free(s);
    return st;
}
