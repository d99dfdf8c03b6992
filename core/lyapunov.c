/*
 * Benettin's method (lyapunov.h). After the transient the run switches its variational flow on
 * (sim_set_options) with Phi = I; the first c->align sections only orthonormalise (the vectors
 * turn to the directions of growth), the sums start after them. At every section tau = nT the
 * columns of Phi are
 * orthonormalised by modified Gram-Schmidt (linalg_orthonormalize), ln r_jj is added to batch
 * b's sum, and Phi is set to Q. The exponents are the sums over the measured time; the error
 * is the standard error of the batch exponents (batch means: correlations between periods
 * matter less the longer the batches).
 *
 * An interval that contains a slip-to-stick switch, or starts stuck, has det Phi = 0 exactly
 * (that saltation matrix has a zero X' row): R's last diagonal entry is 0, the third column is
 * dropped before the orthonormalisation (it is rounding noise in the plane of the other two)
 * and replaced by the unit vector orthogonal to them, and the third exponent is -inf. The
 * first two come from R's first two entries, unaffected.
 */
#include "lyapunov.h"
#include "linalg.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lyapunov_config_default(lyapunov_config *c)
{
    memset(c, 0, sizeof *c);
    c->transient = 100;
    c->align = 20;
    c->periods = 1000;
    c->batches = 10;
    sim_options_default(&c->opt);
}

void lyapunov_config_on(lyapunov_config *c, int periods, const sim_options *opt,
                        int (*cancel)(void *user), void *cancel_user)
{
    lyapunov_config_default(c);
    c->transient = 0;
    c->periods = periods;
    c->opt = *opt;
    c->cancel = cancel;
    c->cancel_user = cancel_user;
}

/* What the observer counts (slip-to-stick switches) and asks (the caller's cancel hook). */
typedef struct watch {
    long sticks;
    const lyapunov_config *c;
} watch;

static int count_sticks(void *user, const sim *s, double tau, int from, int to)
{
    (void)s;
    (void)tau;
    if (from != PHASE_STICK && to == PHASE_STICK)
        ((watch *)user)->sticks++;
    return 0;
}

static int ask_cancel(void *user, const sim *s, double t0, double t1)
{
    (void)s;
    (void)t0;
    (void)t1;
    const lyapunov_config *c = ((const watch *)user)->c;
    return c->cancel && c->cancel(c->cancel_user);
}

/* The larger exponent first (its error rides along); -inf last. */
static int larger(double ea, double erra, double eb, double errb)
{
    (void)erra;
    (void)errb;
    return ea > eb;
}

/* Sums of ln r_jj per batch, and whether each column was ever annihilated. */
typedef struct benettin {
    double (*bsum)[3];
    int nb;
    int dead[3];
} benettin;

/* One section: orthonormalise Phi, accumulate into batch b (none: b < 0), set Phi = Q. */
static void section(sim *s, benettin *bn, int b, int annihilated)
{
    double P[9], v[9], r[3];
    sim_tangent(s, P);
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            v[3 * j + i] = annihilated && j == 2 ? 0.0 : P[3 * i + j];
    linalg_orthonormalize(3, 3, v, r);
    for (int j = 0; j < 3 && b >= 0; j++) {
        if (r[j] > 0.0)
            bn->bsum[b][j] += log(r[j]);
        else
            bn->dead[j] = 1;
    }
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            P[3 * i + j] = v[3 * j + i];
    sim_tangent_set(s, P);
}

/* The exponents over the first n of the N periods of the batches (n < N: a run stopped on the
 * way), the error from the batches complete by then. */
static void finish(const benettin *bn, int n, int N, double T, lyapunov_result *out)
{
    int nb = 0;
    while (nb < bn->nb && (long)N * (nb + 1) / bn->nb <= n)
        nb++;
    for (int j = 0; j < 3; j++) {
        if (bn->dead[j]) {
            out->exponent[j] = -INFINITY;
            out->error[j] = NAN;
            continue;
        }
        double tot = 0.0, sq = 0.0;
        for (int b = 0; b < bn->nb; b++)
            tot += bn->bsum[b][j];
        double mean = tot / (n * T);
        for (int b = 0; b < nb; b++) {
            int len = (int)((long)N * (b + 1) / bn->nb - (long)N * b / bn->nb);
            double eb = bn->bsum[b][j] / (len * T);
            sq += (eb - mean) * (eb - mean);
        }
        out->exponent[j] = mean;
        out->error[j] = nb > 1 ? sqrt(sq / (nb - 1) / nb) : NAN;
    }
    linalg_sort_pairs(3, out->exponent, out->error, larger);
}

int lyapunov_run(const capsule_params *p, const lyapunov_config *c, const double *y0,
                 lyapunov_result *out)
{
    memset(out, 0, sizeof *out);
    for (int j = 0; j < 3; j++)
        out->exponent[j] = out->error[j] = NAN;
    if (c->transient < 0 || c->align < 0 || c->periods < 1 || c->batches < 1 ||
        p->friction == FRICTION_SIGN)
        return out->status = CAP_EINVAL;
    const int N = c->periods, nb = c->batches < N ? c->batches : N;
    const double T = params_period(p);
    out->T = T;
    sim_options o = c->opt;
    o.variational = 0;
    sim *s = sim_new(p, &o);
    benettin bn = {calloc((size_t)nb, sizeof *bn.bsum), nb, {0, 0, 0}};
    if (!s || !bn.bsum) {
        sim_free(s);
        free(bn.bsum);
        return out->status = s ? CAP_ENOMEM : CAP_EINVAL;
    }
    if (y0)
        sim_set_state(s, 0.0, y0);
    int st = sim_status(s);
    watch w = {0, c};
    sim_observer obs = {&w, ask_cancel, count_sticks};
    for (int n = 1; st == CAP_OK && n <= c->transient; n++)
        st = sim_advance_to(s, n * T, &obs);
    o.variational = 1;
    if (st == CAP_OK)
        st = sim_set_options(s, &o);
    w.sticks = 0;
    for (int n = 1 - c->align; st == CAP_OK && n <= N; n++) {
        long before = w.sticks;
        int stuck = sim_phase(s) == PHASE_STICK;
        st = sim_advance_to(s, (c->transient + c->align + n) * T, &obs);
        if (st != CAP_OK)
            break;
        double tv;
        int vs = sim_tangent_status(s, &tv);
        if (vs != CAP_OK && out->tangent_status == CAP_OK) {
            out->tangent_status = vs;
            out->tangent_tau = tv;
        }
        if (n < 1) {
            section(s, &bn, -1, stuck || w.sticks > before);
            w.sticks = 0;
            continue;
        }
        section(s, &bn, (int)((long)(n - 1) * nb / N), stuck || w.sticks > before);
        out->periods = n;
    }
    out->sticks = w.sticks;
    sim_state(s, out->final_state);
    if (st == CAP_OK || (st == CAP_CANCELLED && out->periods > 0))
        finish(&bn, out->periods, N, T, out);
    sim_free(s);
    free(bn.bsum);
    return out->status = st;
}
