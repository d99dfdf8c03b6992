/*
 * The continuation's work on one orbit (continue_impl.h): the map and its derivatives at
 * u = (theta, theta', X', p), Newton's corrector, the tangent, and what a branch point records.
 *
 * The map and M come from one variational pass (cont_pass, its end floquet_pass_end). dP/dp is
 * taken by central differences of two plain passes at p +- h with h = 1e-4 max(|p|, 0.1 s), s the
 * scale of p (cont_pscale: at most |to - from|, so a range of decades does not widen it): the map
 * is computed to about 1e-12 (tol 1e-11) and its third derivative in p is of order one, so the
 * truncation h^2/6 and the noise 1e-12/h balance near h = 1e-4 and dP/dp is good to about
 * 1e-8 (measured in tests/test_continue.c against a Richardson extrapolation). Its error only
 * slows Newton and tilts the tangent: the points themselves solve G = 0 to ftol.
 */
#include "continue_impl.h"
#include "linalg.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

void cont_scaled(const cwork *w, const double u[4], double s[4])
{
    s[0] = u[0];
    s[1] = u[1];
    s[2] = u[2];
    s[3] = u[3] / w->scale;
}

double cont_pscale(const cwork *w, double p)
{
    return fmin(w->range, fmax(fabs(p), 1.0));
}

void cont_tangent_convert(const double t[4], double s_from, double s_to, double out[4])
{
    double v[4] = {t[0], t[1], t[2], t[3] * s_from / s_to};
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    for (int i = 0; i < 4; i++)
        out[i] = n > 0 ? v[i] / n : t[i];
}

void cont_rescale(cwork *w, double p, double t[4])
{
    double s = cont_pscale(w, p);
    if (s == w->scale)
        return;
    cont_tangent_convert(t, w->scale, s, t);
    w->scale = s;
}

int cont_param(cwork *w, double p)
{
    if (p == w->cur)
        return CAP_OK;
    capsule_params q = w->p;
    if (params_set(&q, w->c->param, p) != CAP_OK)
        return CAP_EINVAL;
    if (sim_set_params(w->var, &q) != CAP_OK || sim_set_params(w->plain, &q) != CAP_OK) {
        sim_set_params(w->var, &w->p);
        sim_set_params(w->plain, &w->p);
        return CAP_EINVAL;
    }
    w->p = q;
    w->cur = p;
    return CAP_OK;
}

/* The dips the watch saw in one pass (a switching function that went below zero inside a
 * step and back: the driver tests the ends of steps only), as windows of tau. */
#define CW_DIPS 8
typedef struct watch {
    int n;
    double ta[CW_DIPS], tb[CW_DIPS];
    floquet_pass *b;
    const cprobe *probe; /* the caller's own observer, or NULL */
} watch;

static int on_event(void *user, const sim *s, double tau, int from, int to)
{
    const watch *wt = user;
    floquet_pass *b = wt->b;
    if (wt->probe)
        wt->probe->event(wt->probe->user, s, tau, from, to);
    floquet_pass_event(b, tau, from, to);
    return 0;
}

/* The switching functions of the step's phase at t on the dense output: which = 0 the stick
 * band's smaller margin when stuck, s X' in a slip s; which = 1 the normal force N. */
static double switching(const sim *s, int which, double t)
{
    double y[4];
    model_eval e;
    sim_dense(s, t, y);
    if (which == 0 && sim_phase(s) != PHASE_STICK)
        return sim_phase(s) * y[3];
    const capsule_params *p = sim_params(s);
    if (model_eval_phase(p, t, y, sim_phase(s), &e) != CAP_OK)
        return -1.0;
    if (which)
        return e.N;
    return fmin(e.D + p->mu_m * e.N, p->mu_p * e.N - e.D);
}

/* The root of switching function j in [a, b] where it changes sign, by bisection. */
static double root_in(const sim *s, int j, double a, double b)
{
    double ga = switching(s, j, a);
    for (int it = 0; it < 50; it++) {
        double m = 0.5 * (a + b), gm = switching(s, j, m);
        if ((gm < 0) == (ga < 0)) {
            a = m;
            ga = gm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

/* The lowest value of function j inside [a, b] by golden section, stopping once below 0. */
static double golden(const sim *s, int j, double a, double b, double h, double *tm)
{
    const double r = 0.6180339887498949;
    double x1 = b - r * (b - a), x2 = a + r * (b - a);
    double f1 = switching(s, j, x1), f2 = switching(s, j, x2);
    for (int it = 0; it < 40 && b - a > 1e-7 * h && f1 >= 0 && f2 >= 0; it++) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = switching(s, j, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = switching(s, j, x2);
        }
    }
    *tm = f1 < f2 ? x1 : x2;
    return fmin(f1, f2);
}

/* Function j in one step: where it falls inside the step from both ends, its lowest value
 * from eight samples, then by golden section where they leave it in doubt; below zero, a
 * switch the driver did not see, whose window goes into the watch. */
static void watch_one(watch *wt, const sim *s, int j, double t0, double t1)
{
    double h = t1 - t0, d = 1e-3 * h, g0 = switching(s, j, t0), g1 = switching(s, j, t1);
    if (wt->n >= CW_DIPS || !(d > 0) || !(switching(s, j, t0 + d) < g0) ||
        !(switching(s, j, t1 - d) < g1))
        return;
    double g[9];
    int k = 1;
    g[0] = g0;
    g[8] = g1;
    for (int i = 1; i < 8; i++) {
        g[i] = switching(s, j, t0 + 0.125 * i * h);
        if (g[i] < g[k])
            k = i;
    }
    double tm = t0 + 0.125 * k * h;
    if (!(g[k] < 0)) {
        /* the parabola through the lowest sample and its neighbours */
        double c2 = g[k - 1] - 2 * g[k] + g[k + 1], c1 = 0.5 * (g[k + 1] - g[k - 1]);
        if (!(c2 > 0) || g[k] - c1 * c1 / (2 * c2) > 0.5 * g[k])
            return;
        if (!(golden(s, j, tm - 0.125 * h, tm + 0.125 * h, h, &tm) < 0))
            return;
    }
    wt->ta[wt->n] = root_in(s, j, t0, tm);
    wt->tb[wt->n] = root_in(s, j, tm, t1);
    wt->n++;
}

/* After each step: the phase's switching function and the normal force. */
static int watch_step(void *user, const sim *s, double t0, double t1)
{
    const watch *wt = user;
    if (wt->probe)
        wt->probe->step(wt->probe->user, s, t0, t1);
    watch_one(user, s, 0, t0, t1);
    watch_one(user, s, 1, t0, t1);
    return 0;
}

/* Merge the windows, each padded by its width on either side, into disjoint ones in time
 * order; how many. */
static int merge_windows(const watch *fine, double *ta, double *tb)
{
    int n = 0;
    for (int k = 0; k < fine->n; k++) {
        double wd = fine->tb[k] - fine->ta[k];
        ta[n] = fine->ta[k] - wd;
        tb[n++] = fine->tb[k] + wd;
    }
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && ta[j] < ta[j - 1]; j--) {
            double x = ta[j], z = tb[j];
            ta[j] = ta[j - 1];
            tb[j] = tb[j - 1];
            ta[j - 1] = x;
            tb[j - 1] = z;
        }
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (m > 0 && ta[i] <= tb[m - 1]) {
            tb[m - 1] = fmax(tb[m - 1], tb[i]);
            continue;
        }
        ta[m] = ta[i];
        tb[m++] = tb[i];
    }
    return m;
}

/*
 * One run from b->y at tau = 0 to tau_end, the state at each of the nstops times stops
 * (ascending, inside) into ys; with fine windows, steps of at most a quarter of the narrowest
 * dip over each window. b gets the end state, M, the residual over K-period terms and the
 * switches.
 */
static int pass_run(sim *s, double tau_end, floquet_pass *b, const watch *fine, watch *seen,
                    const double *stops, int nstops, double (*ys)[4])
{
    sim_observer obs = {seen, watch_step, on_event};
    double ta[CW_DIPS], tb[CW_DIPS], dmin = HUGE_VAL;
    int nw = fine ? merge_windows(fine, ta, tb) : 0, iw = 0, is = 0, inside = 0;
    for (int k = 0; fine && k < fine->n; k++)
        dmin = fmin(dmin, fine->tb[k] - fine->ta[k]);
    b->nev = 0;
    seen->n = 0;
    seen->b = b;
    if (seen->probe)
        seen->probe->start(seen->probe->user, s);
    sim_set_state(s, 0.0, b->y);
    b->start_phase = sim_phase(s);
    sim_options o = *sim_opts(s), keep = o;
    int st = CAP_OK;
    while (st == CAP_OK && sim_tau(s) < tau_end) {
        double next = tau_end;
        if (is < nstops)
            next = fmin(next, stops[is]);
        if (iw < nw)
            next = fmin(next, inside ? tb[iw] : fmax(ta[iw], sim_tau(s)));
        if (next > sim_tau(s))
            st = sim_advance_to(s, next, &obs);
        if (st != CAP_OK)
            break;
        if (is < nstops && next == stops[is])
            sim_state(s, ys[is++]);
        if (iw < nw && !inside && next == fmax(ta[iw], 0.0)) {
            o.max_step = fmax(0.25 * dmin, 1e-9);
            sim_set_options(s, &o);
            inside = 1;
        } else if (iw < nw && inside && next == tb[iw]) {
            sim_set_options(s, &keep);
            inside = 0;
            iw++;
        }
    }
    if (inside)
        sim_set_options(s, &keep);
    return st != CAP_OK ? st : floquet_pass_end(s, b);
}

/*
 * pass_run from u at the current parameters; when the watch saw switches missed inside
 * steps, the run is taken again with fine steps over their windows (the driver then lands
 * step ends inside each dip and switches there), up to three times, every window kept.
 */
static int run_watched(cwork *w, sim *s, const double u[4], double tau_end, floquet_pass *b,
                       const double *stops, int nstops, double (*ys)[4])
{
    b->y[0] = u[0];
    b->y[1] = u[1];
    b->y[2] = 0.0;
    b->y[3] = u[2];
    watch fine = {0}, seen = {0};
    seen.probe = w->probe;
    int st;
    for (int k = 0;; k++) {
        w->res->passes++;
        st = pass_run(s, tau_end, b, k ? &fine : NULL, &seen, stops, nstops, ys);
        if (st != CAP_OK || seen.n == 0 || k >= 3)
            break;
        for (int i = 0; i < seen.n && fine.n < CW_DIPS; i++) {
            fine.ta[fine.n] = seen.ta[i];
            fine.tb[fine.n++] = seen.tb[i];
        }
    }
    return st;
}

int cont_pass(cwork *w, sim *s, int K, const double u[4], floquet_pass *b)
{
    return cont_pass_span(w, s, K, u, b);
}

int cont_pass_span(cwork *w, sim *s, double periods, const double u[4], floquet_pass *b)
{
    int st = cont_param(w, u[3]);
    if (st != CAP_OK)
        return st;
    return run_watched(w, s, u, periods * params_period(&w->p), b, NULL, 0, NULL);
}

/* The reduced state after one plain pass at p. */
static int plain_at(cwork *w, int K, const double u[4], double p, double out[3])
{
    double v[4] = {u[0], u[1], u[2], p};
    floquet_pass b;
    int st = cont_pass(w, w->plain, K, v, &b);
    out[0] = b.y1[0];
    out[1] = b.y1[1];
    out[2] = b.y1[3];
    return st;
}

/* A pass that leaves the model: the parameter on that side is past the end of the branch. */
static int outside(int st)
{
    return st == CAP_LIFTOFF || st == CAP_DELTA || st == CAP_NONFINITE;
}

int cont_gp(cwork *w, int K, const double u[4], double Gp[3])
{
    double p = u[3], h = 1e-4 * fmax(fabs(p), 0.1 * w->scale);
    capsule_params q = w->p;
    int lo_ok = params_set(&q, w->c->param, p - h) == CAP_OK;
    int hi_ok = params_set(&q, w->c->param, p + h) == CAP_OK;
    double a[3], b[3], c[3];
    int st;
    if (lo_ok && hi_ok) {
        if ((st = plain_at(w, K, u, p + h, a)) == CAP_OK &&
            (st = plain_at(w, K, u, p - h, b)) == CAP_OK) {
            for (int i = 0; i < 3; i++)
                Gp[i] = (a[i] - b[i]) / (2 * h);
            return CAP_OK;
        }
        /* within h of where the orbit leaves the model (lift-off): from the other side, so
         * that the branch is not cut short by the difference step */
        if (!outside(st))
            return st;
        hi_ok = plain_at(w, K, u, p + h, a) == CAP_OK;
    }
    /* one-sided, second order: (-3 P(p) + 4 P(p + d) - P(p + 2d)) / (2d), d = +-h */
    double d = hi_ok ? h : -h;
    if ((st = plain_at(w, K, u, p, a)) || (st = plain_at(w, K, u, p + d, b)) ||
        (st = plain_at(w, K, u, p + 2 * d, c)))
        return st;
    for (int i = 0; i < 3; i++)
        Gp[i] = (-3 * a[i] + 4 * b[i] - c[i]) / (2 * d);
    return CAP_OK;
}

/* Stuck at the section and still stuck K periods on: P's X' row is zero, so is the orbit's X'. */
static int stuck_row(const floquet_pass *b)
{
    return b->M[6] == 0.0 && b->M[7] == 0.0 && b->M[8] == 0.0;
}

int cont_correct(cwork *w, int K, const double *row, double rhs, int with_gp, csol *x)
{
    const int maxit = 16;
    double last_r = HUGE_VAL, prev[4], d[4] = {0};
    int have_gp = 0, worse = 0, polished = !w->polish, st;
    x->K = K;
    for (int it = 0;; it++) {
        /* a step that leaves the model (lift-off) is halved, up to six times: the iterate, not
         * the orbit, went outside */
        for (int half = 0; (st = cont_pass(w, w->var, K, x->u, &x->pass)) != CAP_OK; half++) {
            if (it == 0 || half >= 6 || !outside(st))
                return st;
            for (int i = 0; i < 4; i++) {
                d[i] *= 0.5;
                x->u[i] = prev[i] + d[i];
            }
        }
        double s[4], c = 0.0;
        if (row) {
            cont_scaled(w, x->u, s);
            c = row[0] * s[0] + row[1] * s[1] + row[2] * s[2] + row[3] * s[3] - rhs;
        }
        double r = x->pass.r;
        if (r <= w->c->ftol && fabs(c) <= 1e-10 && (polished++ || r == 0.0)) {
            x->iters = it;
            break;
        }
        if (it >= maxit || !isfinite(r))
            return CAP_NOCONV;
        worse = r > last_r ? worse + 1 : 0;
        if (worse >= 3)
            return CAP_NOCONV;
        last_r = r;
        /* dP/dp only while far from the solution, then as a chord */
        if (row && (!have_gp || r > 1e-7)) {
            if ((st = cont_gp(w, K, x->u, x->Gp)) != CAP_OK)
                return st;
            have_gp = 1;
        }
        int n = row ? 4 : 3;
        double A[16];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++)
                A[n * i + j] = x->pass.M[3 * i + j] - (i == j);
            if (row)
                A[n * i + 3] = x->Gp[i] * w->scale;
            d[i] = -x->pass.F[i];
        }
        if (row) {
            for (int j = 0; j < 4; j++)
                A[12 + j] = row[j];
            d[3] = -c;
        }
        if ((st = linalg_solve(n, A, d, d)) != CAP_OK)
            return st;
        memcpy(prev, x->u, sizeof prev);
        d[3] = row ? d[3] * w->scale : 0.0;
        for (int i = 0; i < 4; i++)
            x->u[i] += d[i];
        if (stuck_row(&x->pass) && x->pass.y1[3] == 0.0 && fabs(x->u[2]) < 1e-9) {
            d[2] -= x->u[2];
            x->u[2] = 0.0;
        }
    }
    if (with_gp && (st = cont_gp(w, K, x->u, x->Gp)) != CAP_OK)
        return st;
    return CAP_OK;
}

int cont_tangent(const cwork *w, csol *x, const double row[4], const double *ref)
{
    double A[16], t[4] = {0, 0, 0, 1};
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            A[4 * i + j] = x->pass.M[3 * i + j] - (i == j);
        A[4 * i + 3] = x->Gp[i] * w->scale;
    }
    for (int j = 0; j < 4; j++)
        A[12 + j] = row[j];
    int st = linalg_solve(4, A, t, t);
    if (st != CAP_OK)
        return st;
    double n = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3]);
    double sg = 1.0;
    if (ref && t[0] * ref[0] + t[1] * ref[1] + t[2] * ref[2] + t[3] * ref[3] < 0)
        sg = -1.0;
    for (int j = 0; j < 4; j++)
        x->t[j] = sg * t[j] / n;
    return CAP_OK;
}

static char phase_char(int ph)
{
    return ph == PHASE_STICK ? 'S' : ph > 0 ? '+' : '-';
}

int cont_sequence(const floquet_pass *b, double KT, char seq[CONT_SEQ_LEN + 1], double *dur)
{
    int n = b->nev;
    if (n + 1 > CONT_SEQ_LEN) {
        strcpy(seq, "?");
        return -1;
    }
    char s[CONT_SEQ_LEN + 1];
    double d[CONT_SEQ_LEN + 1];
    int m = 0;
    double t0 = 0.0;
    s[m] = phase_char(b->start_phase);
    for (int k = 0; k < n; k++) {
        d[m++] = b->ev[k].tau - t0;
        t0 = b->ev[k].tau;
        s[m] = phase_char(b->ev[k].to);
    }
    d[m++] = KT - t0;
    /* cyclic: the phase at the end of the pass is the one at its start */
    if (m > 1 && s[m - 1] == s[0]) {
        d[0] += d[m - 1];
        m--;
    }
    /* the least rotation, so that where the section falls does not matter */
    int best = 0;
    for (int r = 1; r < m; r++) {
        for (int k = 0; k < m; k++) {
            char a = s[(r + k) % m], c = s[(best + k) % m];
            if (a != c) {
                if (a < c)
                    best = r;
                break;
            }
        }
    }
    for (int k = 0; k < m; k++) {
        seq[k] = s[(best + k) % m];
        if (dur)
            dur[k] = d[(best + k) % m];
    }
    seq[m] = '\0';
    return m;
}

void cont_null_vector(const double A[9], double v[3])
{
    double B[9], x[3] = {0.5773502691896258, 0.5773502691896258, 0.5773502691896258};
    double amax = 0.0;
    for (int i = 0; i < 9; i++)
        amax = fmax(amax, fabs(A[i]));
    memcpy(B, A, sizeof B);
    for (int it = 0; it < 3; it++) {
        double y[3];
        int st = linalg_solve(3, B, x, y);
        for (int k = 1; st != CAP_OK && k < 8; k++) {
            memcpy(B, A, sizeof B);
            for (int i = 0; i < 3; i++)
                B[4 * i] += 1e-13 * amax * pow(10.0, k);
            st = linalg_solve(3, B, x, y);
        }
        if (st != CAP_OK)
            break;
        double n = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
        for (int i = 0; i < 3; i++)
            x[i] = y[i] / n;
    }
    memcpy(v, x, sizeof x);
}

int cont_mirror_state(cwork *w, const double u[4], double m[4])
{
    int st = cont_param(w, u[3]);
    if (st != CAP_OK)
        return st;
    floquet_pass b;
    if ((st = run_watched(w, w->plain, u, 0.5 * params_period(&w->p), &b, NULL, 0, NULL)))
        return st;
    m[0] = -b.y1[0];
    m[1] = -b.y1[1];
    m[2] = -b.y1[3];
    m[3] = u[3];
    return CAP_OK;
}

/* theta at the sections and the distance from the orbit to its mirror image, from a plain
 * pass that stops at every half period. */
static int sections(cwork *w, int K, const double u[4], cont_point *pt)
{
    int st = cont_param(w, u[3]);
    if (st != CAP_OK)
        return st;
    double T = params_period(&w->p), stops[2 * CONT_MAX_PERIOD], ys[2 * CONT_MAX_PERIOD][4];
    for (int j = 0; j < 2 * K - 1; j++)
        stops[j] = 0.5 * (j + 1) * T;
    floquet_pass b;
    if ((st = run_watched(w, w->plain, u, K * T, &b, stops, 2 * K - 1, ys)) != CAP_OK)
        return st;
    pt->asym = w->sym ? HUGE_VAL : NAN;
    for (int j = 0; j < K; j++) {
        pt->theta_sec[j] = j ? ys[2 * j - 1][0] : u[0];
        const double *y = ys[2 * j];
        if (w->sym)
            pt->asym =
                fmin(pt->asym, fmax(fabs(y[0] + u[0]), fmax(fabs(y[1] + u[1]), fabs(y[3] + u[2]))));
    }
    return CAP_OK;
}

int cont_fill(cwork *w, const csol *x, cont_point *pt)
{
    memset(pt, 0, sizeof *pt);
    const floquet_pass *b = &x->pass;
    int K = x->K;
    pt->param = x->u[3];
    pt->state[0] = x->u[0];
    pt->state[1] = x->u[1];
    pt->state[2] = 0.0;
    pt->state[3] = x->u[2];
    pt->residual = b->r;
    pt->progression = b->y1[2] / K;
    pt->grazing = b->vstatus != CAP_OK;
    pt->special = -1;
    cont_tangent_convert(x->t, w->scale, w->range, pt->tangent);
    floquet_result fr;
    int st = floquet_multipliers(b->M, &fr);
    if (st != CAP_OK)
        return st;
    memcpy(pt->re, fr.re, sizeof pt->re);
    memcpy(pt->im, fr.im, sizeof pt->im);
    memcpy(pt->mod, fr.mod, sizeof pt->mod);
    pt->stable = fr.stable;
    double A[9], B[9];
    for (int i = 0; i < 9; i++) {
        A[i] = b->M[i] - (i % 4 == 0);
        B[i] = b->M[i] + (i % 4 == 0);
    }
    pt->test[0] = x->t[3];
    pt->test[1] = linalg_det(3, A);
    pt->test[2] = linalg_det(3, B);
    pt->test[3] = fr.im[0] != 0.0 ? fr.mod[0] - 1.0 : fr.im[1] != 0.0 ? fr.mod[1] - 1.0 : NAN;
    if ((st = cont_param(w, x->u[3])) != CAP_OK)
        return st;
    double T = params_period(&w->p);
    double dur[CONT_SEQ_LEN + 1];
    int m = cont_sequence(b, K * T, pt->seq, dur);
    double stuck = 0.0;
    for (int k = 0; k < m; k++)
        if (pt->seq[k] == 'S')
            stuck += dur[k];
    pt->stick_fraction = m > 0 ? stuck / (K * T) : NAN;
    return sections(w, K, x->u, pt);
}
