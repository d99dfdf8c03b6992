/*
 * Landing on the attractor (landing.h). Newton's method here is its own short loop over
 * floquet_map (no damping, no fallback: a start it cannot reach in a few plain steps is left
 * to the run, which goes on waiting). The last evaluation is at the fine tolerance, chosen from
 * the drift the coarse ones measured: a small drift needs a small absolute error. The checks
 * read the run's history backwards in steps of K, comparing delta_j = P_{n-jK} - y* in the max
 * norm with what M predicts; only points within LANDING_NEAR of y* are compared (farther back
 * the run was not yet in the linear regime), and at least two of them are needed.
 */
#include "landing.h"
#include "floquet.h"
#include "linalg.h"
#include "status.h"

#include <math.h>
#include <string.h>

const char *landing_verdict_name(int verdict)
{
    static const char *names[] = {"ok", "newton", "unstable", "away", "faraway", "stopped"};
    return verdict >= 0 && verdict <= LANDING_STOPPED ? names[verdict] : "?";
}

static void reduced_delta(const double *y, const double *ys, double d[3])
{
    d[0] = y[0] - ys[0];
    d[1] = y[1] - ys[1];
    d[2] = y[3] - ys[3];
}

static double norm3(const double d[3])
{
    return fmax(fabs(d[0]), fmax(fabs(d[1]), fabs(d[2])));
}

double landing_distance(const double y[4], const double ys[4])
{
    double d[3];
    reduced_delta(y, ys, d);
    return norm3(d);
}

/*
 * The linear check over the history: each delta_{j-1} against M delta_j, and delta_0 against
 * M^J delta_J over the J K-steps back to the farthest point within LANDING_NEAR. A run that
 * stands still (heading elsewhere) moves by (1 - M^J) delta_J where the orbit's pull says it
 * should: the whole-history comparison tells the two apart (bound (1 - |mu1|^J)/2, the errors
 * the steps' own bound lets add up over a slow pull). Over a history with |mu1|^J <= 1/2 each
 * step needs only to follow M to LANDING_LINEAR; over a shorter one every step must follow it
 * to (1 - |mu1|)/2, within which each step brings the run closer. Returns 1 when the run
 * follows; *worst is the largest relative error seen.
 */
static int follows(const double MK[9], double mu1, const double (*hist)[4], int n, int K,
                   const double *ys, double noise, double *worst)
{
    double d0[3], dj[3], prev[3], v[3], t[3], step = 0.0;
    reduced_delta(hist[n - 1], ys, d0);
    memcpy(prev, d0, sizeof prev);
    int span = n < LANDING_HISTORY ? n : LANDING_HISTORY;
    int J = 0;
    for (int j = 1; j * K < span; j++) {
        reduced_delta(hist[n - 1 - j * K], ys, dj);
        double a = norm3(dj);
        if (!(a <= LANDING_NEAR))
            break;
        linalg_mul_vec(3, MK, dj, t);
        for (int i = 0; i < 3; i++)
            t[i] -= prev[i];
        step = fmax(step, norm3(t) / (a + noise / LANDING_LINEAR));
        memcpy(prev, dj, sizeof prev);
        J = j;
    }
    *worst = step;
    if (J < 2)
        return 0; /* too little of the run near y* to judge */
    memcpy(v, prev, sizeof v);
    double a = norm3(v);
    for (int j = 0; j < J; j++) {
        linalg_mul_vec(3, MK, v, t);
        memcpy(v, t, sizeof v);
    }
    for (int i = 0; i < 3; i++)
        v[i] -= d0[i];
    double whole = norm3(v) / (a + noise / LANDING_LINEAR);
    *worst = fmax(*worst, whole);
    double pull = pow(mu1, J);
    double eta = pull <= 0.5 ? LANDING_LINEAR : fmin(LANDING_LINEAR, 0.5 * (1.0 - mu1));
    return step <= eta && whole <= fmin(LANDING_LINEAR, 0.5 * (1.0 - pull));
}

/* The last evaluation's tolerance from the drift the ones before measured. */
static double fine_tol(const landing_config *c, double drift, double tol)
{
    double t = c->fine_tol > 0 ? c->fine_tol : tol;
    if (c->drift_tol > 0)
        t = fmin(t, fmax(fmax(c->drift_tol * fabs(drift), c->drift_abs), LANDING_TOL_FLOOR));
    return t;
}

/* Newton's method from z: evaluations at the run's tolerance (c->opt) while the step is longer
 * than c->near, then at the fine tolerance, whose step gives the orbit's point (checked by the
 * caller's plain pass, not evaluated again). Each step must be under LANDING_SHRINK of the one
 * before (Newton's method converging as it does near a regular fixed point), the fine one
 * under c->near. The fine evaluation is a plain run taking the last monodromy for its step
 * (a chord step: its error is that monodromy's, about c->near, times the step, itself about
 * the distance of the coarse map's fixed point from the fine one's). Where a small drift
 * asked for a finer tolerance its absolute error matters: there chord steps follow while a
 * step is above LANDING_EXACT, up to LANDING_EXACT_STEPS fine evaluations (each shrinks the
 * error by that monodromy's error over 1 - |mu1|; carrying the monodromy through the fine
 * evaluations instead cost twice as much on the self-symmetric orbits of PS1).
 * CAP_OK with z the orbit, M the last monodromy and *m_off how far from z it was taken. */
static int newton(sim *s, const landing_config *c, double z[4], double M[9], double *m_off,
                  landing_result *out)
{
    floquet_config fc;
    floquet_config_default(&fc);
    fc.period = c->K;
    fc.cancel = c->cancel;
    fc.cancel_user = c->cancel_user;
    double prev = HUGE_VAL, z1[4], dz[3], Mp[9];
    int fine = 0, exact = 0;
    for (int it = 0;; it++) {
        int chord = fine; /* a plain evaluation: M stays the last one's */
        int st = floquet_map(s, &fc, c->tau0, z, z1, chord ? Mp : M);
        out->evaluations++;
        if (st == CAP_CANCELLED)
            return st;
        if (st != CAP_OK || floquet_newton_dir(z, z1, M, dz) != CAP_OK)
            return CAP_NOCONV;
        out->residual = fmax(fabs(z1[0] - z[0]), fmax(fabs(z1[1] - z[1]), fabs(z1[3] - z[3])));
        double step = norm3(dz);
        double shrink = c->shrink > 0 ? c->shrink : LANDING_SHRINK;
        if (!(fine ? step <= c->near : step < shrink * prev))
            return CAP_NOCONV;
        *m_off = chord ? *m_off + step : step;
        z[0] += dz[0];
        z[1] += dz[1];
        z[3] += dz[2];
        out->drift = (z1[2] - z[2]) / c->K;
        out->tol = sim_opts(s)->tol;
        out->event_tol = sim_opts(s)->event_tol;
        if (fine && !(exact && fine < LANDING_EXACT_STEPS && step > LANDING_EXACT))
            return CAP_OK;
        if (fine) {
            fine++;
            continue;
        }
        out->iterations++;
        if (step <= c->near) {
            fine = 1;
            sim_options o = *sim_opts(s);
            double t = c->fine_tol > 0 ? c->fine_tol : o.tol;
            o.tol = fine_tol(c, out->drift, o.tol);
            exact = o.tol < t && c->drift_tol * fabs(out->drift) < c->drift_abs;
            if (exact)
                o.event_tol = fmin(o.event_tol > 0 ? o.event_tol : 1e-12, o.tol);
            o.variational = 0;
            sim_set_options(s, &o);
        } else if (it + 2 >= c->max_iter) {
            return CAP_NOCONV;
        }
        prev = step;
    }
}

int landing_try(const capsule_params *p, const landing_config *c, const double (*hist)[4], int n,
                landing_result *out)
{
    memset(out, 0, sizeof *out);
    out->distance = out->linear = out->residual = NAN;
    out->verdict = LANDING_NEWTON;
    int K = c->K;
    if (K < 1 || K > LANDING_MAX_K || n < 2 * K + 1 || p->friction != FRICTION_EXACT)
        return out->verdict;
    sim_options o = c->opt;
    o.variational = 1;
    sim *s = sim_new(p, &o);
    if (!s)
        return out->verdict;
    double z[4], M[9];
    memcpy(z, hist[n - 1], sizeof z);
    if (c->guess) {
        z[0] = c->guess[0];
        z[1] = c->guess[1];
        z[3] = c->guess[3];
    }
    int st = newton(s, c, z, M, &out->m_off, out);
    out->evals = sim_count(s).evals;
    sim_free(s);
    out->status = st;
    if (st != CAP_OK)
        return out->verdict = st == CAP_CANCELLED ? LANDING_STOPPED : LANDING_NEWTON;
    out->period = K;
    memcpy(out->y, z, sizeof out->y);
    floquet_result f;
    if (floquet_multipliers(M, &f) != CAP_OK)
        return out->verdict = LANDING_NEWTON;
    memcpy(out->re, f.re, sizeof out->re);
    memcpy(out->im, f.im, sizeof out->im);
    memcpy(out->mod, f.mod, sizeof out->mod);
    out->stable = f.stable;
    out->distance = landing_distance(hist[n - 1], out->y);
    int lin = follows(M, f.mod[0], hist, n, K, out->y, c->noise, &out->linear);
    if (!f.stable)
        return out->verdict = LANDING_UNSTABLE;
    if (!lin)
        return out->verdict = LANDING_AWAY;
    double scale = 1.0 + fmax(fabs(out->y[0]), fmax(fabs(out->y[1]), fabs(out->y[3])));
    if (!(out->distance <= LANDING_FAR * c->residual * scale + c->noise))
        return out->verdict = LANDING_FARAWAY;
    return out->verdict = LANDING_OK;
}
