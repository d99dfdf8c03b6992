/*
 * The extended system of the two-parameter continuation (curve_impl.h): u = (theta, theta',
 * X', P, Q), the orbit equations G(u) = P^K(z) - z (for the pitchfork the symmetric orbits'
 * G = R Phi(T/2)(z) - z with R = -I on the reduced state, docs/MODEL.md 3.1) and the kind's
 * condition phi(u) (curve_cond.c). G's z block is M - I (or -M_h - I) from the variational
 * pass; its P and Q columns are central differences of passes at P +- h, Q +- h with h =
 * 1e-4 max(|x|, 0.1 s) as in continue_orbit.c; phi's row is differences too (over 1e-5 in
 * z, 1e-9 for lift-off, variational passes where phi needs the monodromy), taken from the same
 * passes, one-sided where a pass lifts off or falls on the other piece of a non-smooth
 * condition. Newton's method solves (G, phi) with one more row: the arclength plane, or one
 * parameter held at a value (the start on the branch, the edge of the box); its step is
 * halved, up to six times, where a pass fails (the orbit would lift off), and its Jacobian is
 * kept once G is below 1e-6 but for the z block, which every pass gives afresh. The passes
 * themselves are curve_pass.c's.
 */
#include "curve_impl.h"
#include "linalg.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* A pass that left the model (lift-off): the point was past the end of the orbits. */
static int outside(int st)
{
    return st == CAP_LIFTOFF || st == CAP_DELTA || st == CAP_NONFINITE;
}

/* G and phi at u (a variational pass when the condition needs M) and phi's side. */
static int eval(cvwork *cw, const double u[5], double Gphi[4], int *side)
{
    floquet_pass b;
    int st = cv_pass(cw, cv_cond_variational(cw->kind), u, &b, Gphi);
    if (st == CAP_OK)
        st = cv_condition(cw, u, &b, &Gphi[3]);
    *side = cw->side_last;
    return st;
}

/*
 * Column j (3: P, 4: Q) of (G, phi) by differences: central, or one-sided at the end of the
 * range and where one of the two passes falls on the other piece of a non-smooth condition
 * (the orbit equations and the condition have a corner there: a difference across it would
 * mix the two pieces' slopes, and Newton would not converge on either).
 */
static int column(cvwork *cw, const cvsol *x, int j, double col[4])
{
    double v = x->u[j], s = j == 3 ? cw->sp : cw->sq, h = 1e-4 * fmax(fabs(v), 0.1 * s);
    int pi = j == 3 ? cw->cc.param : cw->qi;
    capsule_params q = cw->w.p;
    int ok[2] = {params_set(&q, pi, v + h) == CAP_OK, params_set(&q, pi, v - h) == CAP_OK};
    double f[2][4], u[5], c[4] = {x->G[0], x->G[1], x->G[2], x->phi};
    for (int k = 0; k < 2; k++) {
        if (!ok[k])
            continue;
        int side, st;
        memcpy(u, x->u, sizeof u);
        u[j] = k ? v - h : v + h;
        if ((st = eval(cw, u, f[k], &side)) != CAP_OK) {
            if (!outside(st))
                return st;
            ok[k] = 0; /* within h of lift-off: from the other side */
            continue;
        }
        ok[k] = side == x->side ? 2 : 1;
    }
    int both = ok[0] && ok[1] && (ok[0] == ok[1]);
    for (int i = 0; i < 4; i++)
        col[i] = both             ? (f[0][i] - f[1][i]) / (2 * h)
                 : ok[0] >= ok[1] ? (f[0][i] - c[i]) / h
                                  : (c[i] - f[1][i]) / h;
    return ok[0] || ok[1] ? CAP_OK : CAP_EINVAL;
}

/* The whole Jacobian of (G, phi) at x (x->pass, G, phi done). */
static int jacobian(cvwork *cw, cvsol *x)
{
    double col[4];
    int st;
    for (int j = 3; j < 5; j++) {
        if ((st = column(cw, x, j, col)) != CAP_OK)
            return st;
        for (int i = 0; i < 4; i++)
            x->J[5 * i + j] = col[i];
    }
    for (int j = 0; j < 3; j++) {
        x->J[15 + j] = 0.0;
        if (cv_cond_zfree(cw->kind))
            continue;
        double u[5], f[4], h = cv_cond_zstep(cw->kind) * fmax(1.0, fabs(x->u[j]));
        int side;
        for (int k = 0; k < 2; k++) {
            memcpy(u, x->u, sizeof u);
            u[j] += k ? -h : h;
            if ((st = eval(cw, u, f, &side)) != CAP_OK) {
                if (k || !outside(st))
                    return st;
                continue; /* past lift-off: the other way */
            }
            x->J[15 + j] = (f[3] - x->phi) / (k ? -h : h);
            if (side == x->side)
                break; /* else the other way, on x's piece */
        }
    }
    return CAP_OK;
}

/* The z block of G's rows from the pass's monodromy. */
static void z_block(const cvwork *cw, cvsol *x)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            x->J[5 * i + j] =
                cw->half ? -x->pass.M[3 * i + j] - (i == j) : x->pass.M[3 * i + j] - (i == j);
}

/* The pass, G and phi at x->u. */
static int evaluate(cvwork *cw, cvsol *x)
{
    int st = cv_pass(cw, 1, x->u, &x->pass, x->G);
    if (st == CAP_OK)
        st = cv_condition(cw, x->u, &x->pass, &x->phi);
    if (st == CAP_OK) {
        z_block(cw, x);
        x->tg = cw->t_last;
        x->side = cw->side_last;
    }
    return st;
}

static double gmax(const double G[3])
{
    return fmax(fabs(G[0]), fmax(fabs(G[1]), fabs(G[2])));
}

/* The last row's residual: the plane's, or the held parameter's. */
static double last_row(const cvwork *cw, const double *row, double rhs, int fix, double fixval,
                       const double u[5])
{
    if (!row)
        return (u[fix] - fixval) / (fix == 3 ? cw->sp : cw->sq);
    double s[5], c = -rhs;
    cv_scaled(cw, u, s);
    for (int i = 0; i < 5; i++)
        c += row[i] * s[i];
    return c;
}

int cv_correct(cvwork *cw, const double *row, double rhs, int fix, double fixval, cvsol *x)
{
    double tol = cv_cond_tol(cw->kind, cw->cc.opt.tol), last = HUGE_VAL, prev[5];
    double ftol = cv_cond_ftol(cw->kind, cw->c->ftol, cw->cc.opt.tol);
    int st, worse = 0, have_j = 0;
    cw->why[0] = '\0';
    if ((st = evaluate(cw, x)) != CAP_OK)
        return st;
    for (int it = 0;; it++) {
        double r = gmax(x->G), c = last_row(cw, row, rhs, fix, fixval, x->u);
        if (r <= ftol && fabs(x->phi) <= tol && fabs(c) <= 1e-11) {
            x->iters = it;
            return jacobian(cw, x);
        }
        if (it >= 20 || !isfinite(r) || !isfinite(x->phi))
            return CAP_NOCONV;
        double size = r + fabs(x->phi) / (tol * 1e3);
        worse = size > last ? worse + 1 : 0;
        if (worse >= 3)
            return CAP_NOCONV;
        last = size;
        if (!have_j || r > 1e-6) {
            if ((st = jacobian(cw, x)) != CAP_OK)
                return st;
            have_j = 1;
        }
        double A[25], d[5], sc[5] = {1, 1, 1, cw->sp, cw->sq};
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 5; j++)
                A[5 * i + j] = x->J[5 * i + j] * sc[j];
        for (int j = 0; j < 5; j++)
            A[20 + j] = row ? row[j] : (j == fix);
        for (int i = 0; i < 3; i++)
            d[i] = -x->G[i];
        d[3] = -x->phi;
        d[4] = -c;
        if ((st = linalg_solve(5, A, d, d)) != CAP_OK)
            return st;
        memcpy(prev, x->u, sizeof prev);
        for (int half = 0;; half++) {
            for (int i = 0; i < 5; i++)
                x->u[i] = prev[i] + d[i] * sc[i];
            if (fabs(x->u[2]) < 1e-9 && x->pass.M[6] == 0.0 && x->pass.M[7] == 0.0 &&
                x->pass.M[8] == 0.0 && x->pass.y1[3] == 0.0)
                x->u[2] = 0.0; /* stuck at the section: X' is 0 on the orbit */
            if ((st = evaluate(cw, x)) == CAP_OK)
                break;
            if (half >= 6 || !outside(st))
                return st;
            for (int i = 0; i < 5; i++)
                d[i] *= 0.5;
        }
    }
}

int cv_tangent(const cvwork *cw, cvsol *x, const double *ref)
{
    double sc[5] = {1, 1, 1, cw->sp, cw->sq};
    for (int k = 0; k < (ref ? 1 : 2); k++) {
        double A[25], t[5] = {0, 0, 0, 0, 1}, e[5] = {0, 0, 0, 0, 0};
        e[k ? 3 : 4] = 1.0;
        const double *r = ref ? ref : e;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 5; j++)
                A[5 * i + j] = x->J[5 * i + j] * sc[j];
        memcpy(A + 20, r, 5 * sizeof A[0]);
        if (linalg_solve(5, A, t, t) != CAP_OK)
            continue;
        double n = 0.0, dot = 0.0;
        for (int i = 0; i < 5; i++) {
            n += t[i] * t[i];
            dot += t[i] * r[i];
        }
        n = sqrt(n);
        if (!(n > 0) || !isfinite(n))
            continue;
        for (int i = 0; i < 5; i++)
            x->t[i] = (dot < 0 ? -t[i] : t[i]) / n;
        return CAP_OK;
    }
    return CAP_SINGULAR;
}

/* Every multiplier inside the unit circle but the kind's critical ones, which are on it by
 * definition (the one nearest +1 on fold and pitchfork curves, nearest -1 on period-doubling
 * ones, the complex pair on torus curves). */
static int stable_but_critical(int kind, const floquet_result *fr)
{
    int skip = -1;
    double best = HUGE_VAL;
    for (int k = 0; k < 3; k++) {
        double d = kind == CURVE_FOLD || kind == CURVE_PITCHFORK ? hypot(fr->re[k] - 1, fr->im[k])
                   : kind == CURVE_PD                            ? hypot(fr->re[k] + 1, fr->im[k])
                                                                 : HUGE_VAL;
        if (d < best) {
            best = d;
            skip = k;
        }
    }
    for (int k = 0; k < 3; k++) {
        if (k == skip || (kind == CURVE_TORUS && fr->im[k] != 0.0))
            continue;
        if (!(fr->mod[k] < 1.0))
            return 0;
    }
    return 1;
}

int cv_fill(cvwork *cw, const cvsol *x, curve_point *pt, double tests[CVT_N])
{
    memset(pt, 0, sizeof *pt);
    floquet_pass full;
    int st = cv_setq(cw, x->u[4]);
    if (st == CAP_OK)
        st = cw->half ? cont_pass(&cw->w, cw->w.var, cw->K, x->u, &full) : CAP_OK;
    if (st != CAP_OK)
        return st;
    const floquet_pass *b = cw->half ? &full : &x->pass;
    pt->p = x->u[3];
    pt->q = x->u[4];
    pt->state[0] = x->u[0];
    pt->state[1] = x->u[1];
    pt->state[3] = x->u[2];
    pt->residual = gmax(x->G);
    pt->test = x->phi;
    pt->progression = b->y1[2] / cw->K;
    pt->special = -1;
    pt->tau_event = x->tg;
    floquet_result fr;
    if ((st = floquet_multipliers(b->M, &fr)) != CAP_OK)
        return st;
    memcpy(pt->re, fr.re, sizeof pt->re);
    memcpy(pt->im, fr.im, sizeof pt->im);
    memcpy(pt->mod, fr.mod, sizeof pt->mod);
    pt->stable = stable_but_critical(cw->kind, &fr);
    if ((st = cont_param(&cw->w, x->u[3])) != CAP_OK)
        return st;
    double T = cw->K * params_period(&cw->w.p), dur[CONT_SEQ_LEN + 1], stuck = 0.0;
    int m = cont_sequence(b, T, pt->seq, dur);
    for (int k = 0; k < m; k++)
        if (pt->seq[k] == 'S')
            stuck += dur[k];
    pt->stick_fraction = m > 0 ? stuck / T : NAN;
    pt->asym = cw->half ? 0.0 : cv_asym(cw, x->u);
    cv_tests(cw, x, b, pt->asym, tests);
    return CAP_OK;
}
