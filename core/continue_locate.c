/*
 * Special points between two consecutive points a and b of a branch (continue_impl.h). Every
 * point between them is a solution on the plane t_a . (u - u_a) = sigma (scaled coordinates),
 * so sigma in (0, sigma_b) parametrises the piece of branch, and each test function is located
 * on it: Illinois-modified regula falsi for the continuous ones (the tangent's p component for
 * folds, det(M - I) for branch points, det(M + I) for period doublings, |mu| - 1 of a complex
 * pair for tori), bisection for the event sequence, each until the bracket is below ptol in p
 * (for a fold, where p is stationary, until it is below 1e-7 in sigma). A test function that
 * jumps where the sequence changes is flagged non-smooth. The extrema of the progression are
 * found over p by Newton's method on its derivative from seven orbits p* + k h, k = -3..3
 * (sixth-order differences), each solved at fixed p at tolerance 1e-12, h = 5e-3 times the
 * scale of p; then again with 2h, the difference of the two being the width reported.
 */
#include "continue_impl.h"
#include "linalg.h"
#include "status.h"

#include <math.h>
#include <string.h>

enum { T_FOLD = 0, T_BP = 1, T_PD = 2, T_TORUS = 3, T_SEQ = 4 };

static double dot4(const double a[4], const double b[4])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/* The solution at sigma on a's plane, started from the chord between lo and hi. */
static int solve_at(cwork *w, const csol *a, const csol *lo, double slo, const csol *hi, double shi,
                    double sigma, int need_t, csol *x)
{
    double f = (sigma - slo) / (shi - slo), sa[4];
    *x = *lo;
    for (int i = 0; i < 4; i++)
        x->u[i] = lo->u[i] + f * (hi->u[i] - lo->u[i]);
    cont_scaled(w, a->u, sa);
    int st = cont_correct(w, a->K, a->t, dot4(a->t, sa) + sigma, need_t, x);
    if (st == CAP_OK && need_t)
        st = cont_tangent(w, x, a->t, a->t);
    return st;
}

static double test_of(const csol *x, int j)
{
    double A[9];
    if (j == T_FOLD)
        return x->t[3];
    if (j == T_TORUS) {
        floquet_result fr;
        if (floquet_multipliers(x->pass.M, &fr) != CAP_OK)
            return NAN;
        return fr.im[0] != 0.0 ? fr.mod[0] - 1.0 : fr.im[1] != 0.0 ? fr.mod[1] - 1.0 : NAN;
    }
    for (int i = 0; i < 9; i++)
        A[i] = x->pass.M[i] + (i % 4 == 0 ? (j == T_BP ? -1.0 : 1.0) : 0.0);
    return linalg_det(3, A);
}

static void seq_of(cwork *w, const csol *x, char s[CONT_SEQ_LEN + 1], double *dur)
{
    cont_param(w, x->u[3]);
    cont_sequence(&x->pass, x->K * params_period(&w->p), s, dur);
}

/* Whether the bracket [lo, hi] is small enough. */
static int narrow(const cwork *w, int j, double slo, double shi, const csol *lo, const csol *hi)
{
    double ds = shi - slo;
    if (ds < 1e-13)
        return 1;
    if (j == T_FOLD)
        return ds < 1e-7;
    return fabs(hi->u[3] - lo->u[3]) < 0.1 * w->c->ptol && ds < 1e-5;
}

/* Locate the zero of test j (or the change of sequence, T_SEQ) between a (sigma 0) and b
 * (sigma sb); lo and hi are the bracket's ends, *best the point to report. */
static int locate(cwork *w, const csol *a, const csol *b, double sb, int j, csol *lo, csol *hi,
                  csol **best)
{
    double slo = 0.0, shi = sb, flo = test_of(a, j), fhi = test_of(b, j);
    char sqa[CONT_SEQ_LEN + 1], sqm[CONT_SEQ_LEN + 1];
    int side = 0, st = CAP_OK;
    *lo = *a;
    *hi = *b;
    if (j == T_SEQ)
        seq_of(w, a, sqa, NULL);
    csol x;
    for (int it = 0; it < 120 && !narrow(w, j, slo, shi, lo, hi); it++) {
        double m = 0.5 * (slo + shi);
        if (j != T_SEQ && it % 4 != 3 && isfinite(flo) && isfinite(fhi) && flo != fhi) {
            double r = slo - flo * (shi - slo) / (fhi - flo);
            if (r > slo + 0.01 * (shi - slo) && r < shi - 0.01 * (shi - slo))
                m = r;
        }
        st = solve_at(w, a, lo, slo, hi, shi, m, j == T_FOLD, &x);
        /* Newton may fail right at a corner of the map: a little to either side */
        for (int k = 0; st != CAP_OK && k < 2; k++) {
            m = slo + (k ? 0.7 : 0.3) * (shi - slo);
            st = solve_at(w, a, lo, slo, hi, shi, m, j == T_FOLD, &x);
        }
        if (st != CAP_OK)
            break;
        int low;
        double fm = 0.0;
        if (j == T_SEQ) {
            seq_of(w, &x, sqm, NULL);
            low = strcmp(sqm, sqa) == 0;
        } else {
            fm = test_of(&x, j);
            if (!isfinite(fm))
                break;
            low = (fm > 0) == (flo > 0);
        }
        if (low) {
            *lo = x;
            slo = m;
            flo = fm;
            if (side == 1)
                fhi *= 0.5;
            side = 1;
        } else {
            *hi = x;
            shi = m;
            fhi = fm;
            if (side == -1)
                flo *= 0.5;
            side = -1;
        }
    }
    *best = j == T_SEQ || fabs(flo) > fabs(fhi) ? hi : lo;
    return st;
}

int cont_seq_change_kind(const char *s1, const double *d1, const char *s2, const double *d2)
{
    int n1 = (int)strlen(s1), n2 = (int)strlen(s2);
    if (n1 == n2 || s1[0] == '?' || s2[0] == '?')
        return CONT_SEQUENCE;
    const char *s = n1 > n2 ? s1 : s2;
    const double *d = n1 > n2 ? d1 : d2;
    int n = n1 > n2 ? n1 : n2, k = 0;
    for (int i = 1; i < n; i++)
        if (d[i] < d[k])
            k = i;
    char prev = s[(k + n - 1) % n], next = s[(k + 1) % n];
    if (s[k] == 'S')
        return CONT_STICK;
    if (prev == 'S' && next == 'S')
        return CONT_GRAZE_BAND;
    if ((prev != 'S' && prev != s[k]) || (next != 'S' && next != s[k]))
        return CONT_REVERSAL;
    return CONT_SEQUENCE;
}

static int seq_kind(cwork *w, const csol *lo, const csol *hi)
{
    char s1[CONT_SEQ_LEN + 1], s2[CONT_SEQ_LEN + 1];
    double d1[CONT_SEQ_LEN + 1], d2[CONT_SEQ_LEN + 1];
    seq_of(w, lo, s1, d1);
    seq_of(w, hi, s2, d2);
    return cont_seq_change_kind(s1, d1, s2, d2);
}

/* One special point found between a and b. */
typedef struct found {
    double sigma;
    int kind, nonsmooth, sw; /* sw: the switch it asks for (cont_switch.type) or -1 */
    csol x;
    double param, width; /* param: x's, or a better estimate (tip_param) */
    char before[CONT_SEQ_LEN + 1], after[CONT_SEQ_LEN + 1];
} found;

static int sign_change(double fa, double fb)
{
    return isfinite(fa) && isfinite(fb) && fa != 0.0 && fb != 0.0 && (fa > 0) != (fb > 0);
}

static double asym_of(cwork *w, const csol *x)
{
    if (!w->sym)
        return NAN;
    double m[4];
    if (cont_mirror_state(w, x->u, m) != CAP_OK)
        return NAN;
    return fmax(fabs(m[0] - x->u[0]), fmax(fabs(m[1] - x->u[1]), fabs(m[2] - x->u[2])));
}

/* Locate test j and record it in f (the best point with a tangent); 0, or -1 if it failed. */
static int record(cwork *w, const csol *a, const csol *b, double sb, int j, found *f)
{
    csol lo, hi, *best;
    memset(f, 0, sizeof *f);
    f->sw = -1;
    int st = locate(w, a, b, sb, j, &lo, &hi, &best);
    (void)st;
    f->x = *best;
    if (cont_gp(w, a->K, f->x.u, f->x.Gp) != CAP_OK || cont_tangent(w, &f->x, a->t, a->t) != CAP_OK)
        return -1;
    double s[4], sa[4];
    cont_scaled(w, f->x.u, s);
    cont_scaled(w, a->u, sa);
    f->sigma = dot4(a->t, s) - dot4(a->t, sa);
    f->width = fabs(hi.u[3] - lo.u[3]);
    f->param = f->x.u[3];
    seq_of(w, &lo, f->before, NULL);
    seq_of(w, &hi, f->after, NULL);
    f->nonsmooth = j != T_SEQ && strcmp(f->before, f->after) != 0;
    if (j == T_SEQ)
        f->kind = seq_kind(w, &lo, &hi);
    return 0;
}

/*
 * The parameter of a pitchfork met from the asymmetric side. There the tangent is that of a
 * branch point (two branches cross, the bordered Jacobian is singular), so the fold test
 * locates the tip only roughly in sigma; but p is even in the asymmetry a: p = p* + k a^2 +
 * m a^4 with a^2 = |R y(T/2) - z|^2. Three orbits on a's side of the tip, where the Jacobian
 * is well conditioned, and a quadratic in a^2 give p* (to O(a^6)); the width says how far the
 * linear extrapolation of the nearer two falls from it.
 */
static void tip_param(cwork *w, const csol *a, const csol *b, double sb, found *f)
{
    double s[4], sa[4], x2[3], p[3];
    cont_scaled(w, f->x.u, s);
    cont_scaled(w, a->u, sa);
    double stip = dot4(a->t, s) - dot4(a->t, sa), d = fmin(4e-3, 0.25 * stip);
    for (int k = 0; k < 3; k++) {
        csol x;
        double m[4];
        if (!(d > 0) || solve_at(w, a, a, 0.0, b, sb, stip - (k + 1) * d, 0, &x) != CAP_OK ||
            cont_mirror_state(w, x.u, m) != CAP_OK)
            return;
        x2[k] = 0.0;
        for (int i = 0; i < 3; i++)
            x2[k] += (m[i] - x.u[i]) * (m[i] - x.u[i]);
        p[k] = x.u[3];
    }
    if (!(x2[0] < x2[1] && x2[1] < x2[2]))
        return;
    double l0 = x2[1] * x2[2] / ((x2[0] - x2[1]) * (x2[0] - x2[2]));
    double l1 = x2[0] * x2[2] / ((x2[1] - x2[0]) * (x2[1] - x2[2]));
    double l2 = x2[0] * x2[1] / ((x2[2] - x2[0]) * (x2[2] - x2[1]));
    double quad = l0 * p[0] + l1 * p[1] + l2 * p[2];
    double lin = (x2[1] * p[0] - x2[0] * p[1]) / (x2[1] - x2[0]);
    if (!isfinite(quad))
        return;
    f->param = quad;
    f->width = fabs(quad - lin);
}

int cont_locate_between(cwork *w, int br, const csol *a, const cont_point *pa, const csol *b,
                        const cont_point *pb, cont_switch *sw, int *nsw, int maxsw)
{
    found f[12];
    int nf = 0, action = CONT_GO_ON;
    double sa[4], sbv[4];
    cont_scaled(w, a->u, sa);
    cont_scaled(w, b->u, sbv);
    double sb = dot4(a->t, sbv) - dot4(a->t, sa);
    if (!(sb > 0))
        return CONT_GO_ON;
    int fold = sign_change(pa->test[0], pb->test[0]);
    int bp = sign_change(pa->test[1], pb->test[1]);
    double tiny = 1e-6 * (1.0 + fabs(a->u[0]) + fabs(a->u[1]));
    if (fold && record(w, a, b, sb, T_FOLD, &f[nf]) == 0) {
        f[nf].kind = CONT_FOLD;
        double as = asym_of(w, &f[nf].x);
        if (!bp && w->sym && as < 1e3 * tiny && as < 0.1 * fmin(pa->asym, pb->asym)) {
            f[nf].kind = CONT_PITCHFORK;
            f[nf].sw = 3;
            tip_param(w, a, b, sb, &f[nf]);
        }
        nf++;
    }
    if (bp && !fold && record(w, a, b, sb, T_BP, &f[nf]) == 0) {
        int symm = w->sym && pa->asym < tiny && pb->asym < tiny;
        f[nf].kind = symm ? CONT_PITCHFORK : CONT_BRANCH_POINT;
        f[nf].sw = symm ? 2 : -1;
        nf++;
    }
    if (sign_change(pa->test[2], pb->test[2]) && record(w, a, b, sb, T_PD, &f[nf]) == 0) {
        f[nf].kind = CONT_PD;
        f[nf].sw = 1;
        nf++;
    }
    if (sign_change(pa->test[3], pb->test[3]) && record(w, a, b, sb, T_TORUS, &f[nf]) == 0) {
        f[nf].kind = CONT_TORUS;
        nf++;
    }
    /* every change of sequence, one after the other */
    if (strcmp(pa->seq, pb->seq) != 0 && pa->seq[0] != '?' && pb->seq[0] != '?') {
        csol from = *a;
        double s0 = 0.0;
        for (int k = 0; k < 4 && nf < 12; k++) {
            char now[CONT_SEQ_LEN + 1];
            seq_of(w, &from, now, NULL);
            if (strcmp(now, pb->seq) == 0)
                break;
            /* locate on a's plane from the last change on */
            csol a2 = from;
            memcpy(a2.t, a->t, sizeof a2.t);
            if (record(w, &a2, b, sb - s0, T_SEQ, &f[nf]) != 0)
                break;
            f[nf].sigma += s0;
            s0 = f[nf].sigma;
            from = f[nf].x;
            nf++;
            if (s0 >= sb)
                break;
        }
    }
    /* in the order met */
    for (int i = 1; i < nf; i++)
        for (int k = i; k > 0 && f[k].sigma < f[k - 1].sigma; k--) {
            found t = f[k];
            f[k] = f[k - 1];
            f[k - 1] = t;
        }
    cont_branch *B = &w->res->br[br];
    for (int i = 0; i < nf; i++) {
        cont_point pt;
        if (cont_fill(w, &f[i].x, &pt) != CAP_OK)
            continue;
        cont_special s;
        memset(&s, 0, sizeof s);
        s.kind = f[i].kind;
        s.param = f[i].param;
        s.width = f[i].width;
        s.value = NAN;
        s.nonsmooth = f[i].nonsmooth;
        s.branch = -1;
        strcpy(s.before, f[i].before);
        strcpy(s.after, f[i].after);
        if (s.kind == CONT_TORUS) {
            int k = pt.im[0] != 0.0 ? 0 : 1;
            s.value = atan2(fabs(pt.im[k]), pt.re[k]);
        }
        int si = cont_branch_add_special(B, &s);
        if (si < 0)
            break;
        pt.special = si;
        int pi = cont_branch_add_point(B, &pt);
        B->sp[si].point = pi;
        if (f[i].sw >= 0 && *nsw < maxsw) {
            cont_switch *q = &sw[(*nsw)++];
            memset(q, 0, sizeof *q);
            q->type = f[i].sw;
            q->K = f[i].sw == 1 ? 2 * a->K : a->K;
            q->parent = br;
            q->special = si;
            q->at = f[i].x;
            double A[9];
            for (int k = 0; k < 9; k++)
                A[k] = f[i].x.pass.M[k] + (k % 4 == 0 ? (f[i].sw == 1 ? 1.0 : -1.0) : 0.0);
            cont_null_vector(A, q->v);
        }
        if (f[i].sw == 3) {
            /* the tip: it goes on as its own mirror image; the symmetric branch both ways */
            if (*nsw < maxsw) {
                sw[*nsw] = sw[*nsw - 1];
                sw[*nsw].dir = -1;
                sw[*nsw - 1].dir = 1;
                (*nsw)++;
            }
            action = CONT_END_MIRROR;
            break;
        }
    }
    return action;
}

/* The progression of the orbit at fixed p, started from the branch between points i0..i2. */
static int orbit_at(cwork *w, const cont_branch *B, int i0, int i2, double p, csol *x, double *g)
{
    int j = i0;
    while (j + 1 < i2 && (B->pts[j + 1].param - p) * (B->pts[i2].param - B->pts[i0].param) < 0)
        j++;
    const cont_point *A = &B->pts[j], *C = &B->pts[j + 1];
    double f = (C->param != A->param) ? (p - A->param) / (C->param - A->param) : 0.0;
    x->u[0] = A->state[0] + f * (C->state[0] - A->state[0]);
    x->u[1] = A->state[1] + f * (C->state[1] - A->state[1]);
    x->u[2] = A->state[3] + f * (C->state[3] - A->state[3]);
    x->u[3] = p;
    x->K = B->period;
    int st = cont_correct(w, B->period, NULL, 0.0, 0, x);
    *g = x->pass.y1[2] / B->period;
    return st;
}

/* The extremum of the progression near p from seven orbits p + k h, k = -3..3: Newton's
 * method on g'(p) with sixth-order differences (g'' from the inner three), h shrunk fourfold
 * whenever the seven do not share one event sequence. Returns 0 with *p and the last step in
 * *width, -1 when it failed. */
static int optimum_newton(cwork *w, const cont_branch *B, int i0, int i2, double plo, double phi,
                          double h, double *pp, double *width)
{
    double p = *pp, g[7];
    csol x;
    x.K = B->period;
    char s0[CONT_SEQ_LEN + 1], sk[CONT_SEQ_LEN + 1];
    for (int it = 0; it < 10; it++) {
        int smooth = 1;
        for (int k = 0; k < 7 && smooth; k++) {
            if (orbit_at(w, B, i0, i2, p + (k - 3) * h, &x, &g[k]) != CAP_OK)
                return -1;
            seq_of(w, &x, k ? sk : s0, NULL);
            smooth = k == 0 || strcmp(sk, s0) == 0;
        }
        if (!smooth) {
            if ((h *= 0.25) < 1e-7 * w->scale)
                return -1;
            continue;
        }
        double d = (-g[0] + 9 * g[1] - 45 * g[2] + 45 * g[4] - 9 * g[5] + g[6]) / (60 * h);
        double dd = (g[4] - 2 * g[3] + g[2]) / (h * h);
        if (!(dd != 0))
            return -1;
        double step = -d / dd;
        p += step;
        *width = fabs(step);
        if (!(p > plo && p < phi))
            return -1;
        if (fabs(step) < 0.1 * w->c->ptol)
            break;
    }
    *pp = p;
    return *width < w->c->ptol ? 0 : -1;
}

/* Both runs at tolerance tol, or back to the configured one (tol <= 0). The optimum's orbits
 * are taken at 1e-12: Table 2 PS2's progression near nu = 1.39 is smooth to 5e-13 at the
 * default 1e-11, to 4e-14 at 1e-12, and to only 1e-12 at 1e-13 and 1e-14 (the rounding of
 * the longer runs), and each 1e-14 of it moves the optimum by about 1e-10. */
static void set_tol(cwork *w, double tol)
{
    sim_options o = w->c->opt;
    if (tol > 0)
        o.tol = tol;
    o.variational = 1;
    sim_set_options(w->var, &o);
    o.variational = 0;
    sim_set_options(w->plain, &o);
}

/* The optimum by optimum_newton with h = 5e-3 times the scale of p at 1e-12, then again from
 * there with 2h: *width is the larger of the last step and the difference of the two (the
 * truncation error of the wider stencil bounds the narrower one's). 0, or -1. */
static int optimum_two_widths(cwork *w, const cont_branch *B, int i0, int i2, double plo,
                              double phi, double *pp, double *width)
{
    double h = 5e-3 * w->scale, p = *pp, p2, w1, w2;
    w->polish = 1;
    set_tol(w, 1e-12);
    int ok = optimum_newton(w, B, i0, i2, plo, phi, h, &p, &w1) == 0;
    p2 = p;
    if (ok && optimum_newton(w, B, i0, i2, plo, phi, 2 * h, &p2, &w2) == 0)
        w1 = fmax(w1, fabs(p2 - p));
    set_tol(w, 0);
    w->polish = 0;
    *pp = p;
    *width = w1;
    return ok ? 0 : -1;
}

int cont_locate_optimum(cwork *w, int br, int i0, int i1, int i2)
{
    cont_branch *B = &w->res->br[br];
    const cont_point *P0 = &B->pts[i0], *P1 = &B->pts[i1], *P2 = &B->pts[i2];
    double p0 = P0->param, p1 = P1->param, p2 = P2->param;
    double g0 = P0->progression, g1 = P1->progression, g2 = P2->progression;
    double d1 = (g1 - g0) / (p1 - p0), d2 = (g2 - g1) / (p2 - p1);
    if (!((p1 - p0) * (p2 - p1) > 0) || !(d1 * d2 < 0))
        return -1;
    /* a symmetric orbit does not travel: its progression is zero to rounding */
    double tiny = 1e-6 * (1.0 + fabs(P1->state[0]) + fabs(P1->state[1]));
    if (w->sym && P0->asym < tiny && P1->asym < tiny && P2->asym < tiny)
        return -1;
    double plo = fmin(p0, p2), phi = fmax(p0, p2);
    /* the vertex of the parabola through the three points */
    double c2 = (d2 - d1) / (p2 - p0), p = 0.5 * (p0 + p1) - d1 / (2 * c2), width = phi - plo;
    if (!(p > plo && p < phi))
        p = p1;
    cont_special s;
    memset(&s, 0, sizeof s);
    s.kind = CONT_OPTIMUM;
    s.branch = -1;
    int ok = optimum_two_widths(w, B, i0, i2, plo, phi, &p, &width) == 0;
    if (!ok) {
        /* at a corner: the change of sequence between the three points with the extreme
         * progression (a maximum when the slope falls), if there is one */
        int at = -1, max = d1 > 0;
        for (size_t k = 0; k < B->nsp; k++) {
            const cont_special *q = &B->sp[k];
            if (q->point <= i0 || q->point >= i2 || q->kind < CONT_STICK || q->kind > CONT_SEQUENCE)
                continue;
            double v = B->pts[q->point].progression;
            if (at < 0 || (max ? v > B->pts[B->sp[at].point].progression
                               : v < B->pts[B->sp[at].point].progression))
                at = (int)k;
        }
        if (at >= 0) {
            s.param = B->sp[at].param;
            s.value = B->pts[B->sp[at].point].progression;
            s.width = B->sp[at].width;
            s.nonsmooth = 1;
            s.point = B->sp[at].point;
            strcpy(s.before, B->sp[at].before);
            strcpy(s.after, B->sp[at].after);
            cont_branch_add_special(B, &s);
            return -1;
        }
    }
    csol x;
    double gv;
    w->polish = 1;
    int st = orbit_at(w, B, i0, i2, p, &x, &gv);
    w->polish = 0;
    if (st != CAP_OK || cont_gp(w, x.K, x.u, x.Gp) != CAP_OK)
        return -1;
    double t1[4];
    cont_tangent_convert(P1->tangent, w->range, w->scale, t1);
    if (cont_tangent(w, &x, t1, t1) != CAP_OK)
        return -1;
    cont_point pt;
    if (cont_fill(w, &x, &pt) != CAP_OK)
        return -1;
    s.param = p;
    s.value = gv;
    s.width = ok ? width : phi - plo;
    int si = cont_branch_add_special(B, &s);
    if (si < 0)
        return -1;
    pt.special = si;
    /* in its place by p */
    size_t j = (size_t)i0 + 1;
    while ((int)j < i2 && (B->pts[j].param - p) * (p2 - p0) < 0)
        j++;
    if (cont_branch_insert_point(B, j, &pt) != 0)
        return -1;
    B->sp[si].point = (int)j;
    return (int)j;
}

int cont_locate_boundary(cwork *w, const csol *a, double ds, csol *end)
{
    double lo = 0.0, hi = ds, sa[4];
    cont_scaled(w, a->u, sa);
    *end = *a;
    int found_any = 0;
    csol x;
    for (int it = 0; it < 60 && hi - lo > 1e-13; it++) {
        if (fabs(hi - lo) * fabs(a->t[3]) * w->scale < 0.1 * w->c->ptol && hi - lo < 1e-7)
            break;
        double m = 0.5 * (lo + hi);
        x = *end;
        for (int i = 0; i < 3; i++)
            x.u[i] = a->u[i] + m * a->t[i];
        x.u[3] = a->u[3] + m * a->t[3] * w->scale;
        if (cont_correct(w, a->K, a->t, dot4(a->t, sa) + m, 0, &x) == CAP_OK) {
            lo = m;
            *end = x;
            found_any = 1;
        } else {
            hi = m;
        }
    }
    return found_any ? CAP_OK : CAP_NOCONV;
}
