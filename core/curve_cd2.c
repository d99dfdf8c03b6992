/*
 * Codimension-two points between consecutive points a and b of a curve (curve_impl.h). Every
 * point of the curve between them solves the extended system on the plane t_a . (s(u) - s(a))
 * = sigma (scaled coordinates), so sigma in (0, sigma_b) parametrises the piece, and each test
 * function that changes sign from a to b is located on it by Illinois-modified regula falsi
 * to 1e-8 in sigma; a change of the event sequence (on the curves of smooth kinds, where it is
 * a meeting with a non-smooth curve) by bisection. Which test means what depends on the curve:
 * det(M + I) on a fold curve is a fold-flip point, on a zero curve the place where it meets a
 * period-doubling curve. A cusp is where the tangent's (P, Q) part turns against a's; a zero
 * or optimum curve turning back in Q is where two zeros, or a maximum and a minimum, of the
 * branch in P meet.
 */
#include "curve_impl.h"
#include "status.h"

#include <math.h>
#include <string.h>

enum { T_SEQ = CVT_N };

static double dot5(const double a[5], const double b[5])
{
    double s = 0.0;
    for (int i = 0; i < 5; i++)
        s += a[i] * b[i];
    return s;
}

/* What a sign change of test j means on a curve of kind k: a cd2 kind (other: the kind met),
 * or -1 when the test does not apply there. */
static int meaning(int k, int j, int *other)
{
    *other = -1;
    switch (j) {
    case CVT_FOLD:
        if (k == CURVE_FOLD)
            return -1;
        *other = CURVE_FOLD;
        return k == CURVE_PD          ? CD2_FOLD_FLIP
               : k == CURVE_TORUS     ? CD2_FOLD_TORUS
               : k == CURVE_PITCHFORK ? CD2_SYM_FOLD
                                      : CD2_MEETS;
    case CVT_PD:
        if (k == CURVE_PD)
            return -1;
        *other = CURVE_PD;
        return k == CURVE_FOLD ? CD2_FOLD_FLIP : k == CURVE_TORUS ? CD2_FLIP_TORUS : CD2_MEETS;
    case CVT_TORUS:
        if (k == CURVE_TORUS)
            return -1;
        *other = CURVE_TORUS;
        return k == CURVE_FOLD ? CD2_FOLD_TORUS : k == CURVE_PD ? CD2_FLIP_TORUS : CD2_MEETS;
    case CVT_ZERO:
        *other = CURVE_ZERO;
        return k == CURVE_ZERO || k == CURVE_PITCHFORK ? -1 : CD2_MEETS;
    case CVT_TQ:
        return k == CURVE_ZERO ? CD2_DOUBLE_ZERO : k == CURVE_OPTIMUM ? CD2_DOUBLE_OPTIMUM : -1;
    case CVT_CUSP:
        return k == CURVE_FOLD ? CD2_CUSP : -1;
    case CVT_R3:
        return CD2_RESONANCE_1_3;
    case CVT_R4:
        return CD2_RESONANCE_1_4;
    }
    return -1;
}

static int smooth_kind(int k)
{
    return k == CURVE_FOLD || k == CURVE_PD || k == CURVE_TORUS || k == CURVE_PITCHFORK ||
           k == CURVE_ZERO || k == CURVE_OPTIMUM;
}

/* The solution at sigma on a's plane from the chord between lo and hi, its tangent and tests
 * (the cusp test: the (P, Q) part of its tangent along a's). */
static int solve_at(cvwork *cw, const cvsol *a, const cvsol *lo, double slo, const cvsol *hi,
                    double shi, double sigma, cvsol *x, curve_point *pt, double tests[CVT_N])
{
    double f = (sigma - slo) / (shi - slo), sa[5];
    *x = *lo;
    for (int i = 0; i < 5; i++)
        x->u[i] = lo->u[i] + f * (hi->u[i] - lo->u[i]);
    cv_scaled(cw, a->u, sa);
    int st = cv_correct(cw, a->t, dot5(a->t, sa) + sigma, 0, 0.0, x);
    if (st == CAP_OK)
        st = cv_tangent(cw, x, a->t);
    if (st == CAP_OK)
        st = cv_fill(cw, x, pt, tests);
    if (st == CAP_OK)
        tests[CVT_CUSP] = a->t[3] * x->t[3] + a->t[4] * x->t[4];
    return st;
}

static int sign_change(double fa, double fb)
{
    return isfinite(fa) && isfinite(fb) && fa != 0.0 && fb != 0.0 && (fa > 0) != (fb > 0);
}

/* The sequence of x's orbit over K periods with its phases' durations. */
static void seq_dur(cvwork *cw, const cvsol *x, char seq[CONT_SEQ_LEN + 1], double *dur)
{
    floquet_pass full;
    const floquet_pass *b = &x->pass;
    strcpy(seq, "?");
    if (cv_setq(cw, x->u[4]) != CAP_OK || cont_param(&cw->w, x->u[3]) != CAP_OK)
        return;
    if (cw->half) {
        if (cont_pass(&cw->w, cw->w.var, cw->K, x->u, &full) != CAP_OK)
            return;
        b = &full;
    }
    cont_sequence(b, cw->K * params_period(&cw->w.p), seq, dur);
}

/* The curve kind a change of sequence from lo to hi belongs to, or -1. */
static int seq_change(cvwork *cw, const cvsol *lo, const cvsol *hi)
{
    char s1[CONT_SEQ_LEN + 1], s2[CONT_SEQ_LEN + 1];
    double d1[CONT_SEQ_LEN + 1], d2[CONT_SEQ_LEN + 1];
    seq_dur(cw, lo, s1, d1);
    seq_dur(cw, hi, s2, d2);
    int k = cont_seq_change_kind(s1, d1, s2, d2);
    return k == CONT_STICK        ? CURVE_STICK
           : k == CONT_GRAZE_BAND ? CURVE_GRAZE
           : k == CONT_REVERSAL   ? CURVE_REVERSAL
                                  : -1;
}

typedef struct cd2_found {
    double sigma;
    int kind, other;
    cvsol x;
    curve_point pt;
    char before[CONT_SEQ_LEN + 1], after[CONT_SEQ_LEN + 1];
} cd2_found;

/* Locate test j (T_SEQ: the change of sequence from seqa) on (0, sb); 0 with f, or -1. */
static int locate(cvwork *cw, const cvsol *a, const double ta[CVT_N], const char *seqa,
                  const cvsol *b, const double tb[CVT_N], double sb, int j, cd2_found *f)
{
    cvsol lo = *a, hi = *b, x;
    curve_point pt, plo, phi;
    double tests[CVT_N], slo = 0.0, shi = sb;
    double flo = j == T_SEQ ? 0 : ta[j], fhi = j == T_SEQ ? 0 : tb[j];
    int side = 0, have_lo = 0, have_hi = 0;
    for (int it = 0; it < 60 && shi - slo > 1e-8; it++) {
        double m = 0.5 * (slo + shi);
        if (j != T_SEQ && it % 4 != 3 && flo != fhi) {
            double r = slo - flo * (shi - slo) / (fhi - flo);
            if (r > slo + 0.01 * (shi - slo) && r < shi - 0.01 * (shi - slo))
                m = r;
        }
        if (solve_at(cw, a, &lo, slo, &hi, shi, m, &x, &pt, tests) != CAP_OK)
            break;
        int low = j == T_SEQ ? strcmp(pt.seq, seqa) == 0 : (tests[j] > 0) == (flo > 0);
        double fm = j == T_SEQ ? 0 : tests[j];
        if (j != T_SEQ && !isfinite(fm))
            break;
        if (low) {
            lo = x;
            plo = pt;
            slo = m;
            flo = fm;
            have_lo = 1;
            if (side == 1)
                fhi *= 0.5;
            side = 1;
        } else {
            hi = x;
            phi = pt;
            shi = m;
            fhi = fm;
            have_hi = 1;
            if (side == -1)
                flo *= 0.5;
            side = -1;
        }
    }
    if (shi - slo > 1e-6 || (!have_lo && !have_hi))
        return -1;
    int use_hi = j == T_SEQ ? have_hi : have_hi && (!have_lo || fabs(fhi) < fabs(flo));
    f->x = use_hi ? hi : lo;
    f->pt = use_hi ? phi : plo;
    f->sigma = use_hi ? shi : slo;
    strcpy(f->before, have_lo ? plo.seq : seqa);
    strcpy(f->after, have_hi ? phi.seq : f->pt.seq);
    if (j == T_SEQ)
        f->other = seq_change(cw, &lo, &hi);
    return 0;
}

int cv_add_point(curve_curve *cv, const curve_point *pt)
{
    curve_point *q = cont_grow(cv->pts, &cv->cap, cv->npts, sizeof *q);
    if (!q)
        return -1;
    cv->pts = q;
    cv->pts[cv->npts] = *pt;
    return (int)cv->npts++;
}

int cv_add_special(curve_curve *cv, const curve_special *s)
{
    curve_special *q = cont_grow(cv->sp, &cv->spcap, cv->nsp, sizeof *q);
    if (!q)
        return -1;
    cv->sp = q;
    cv->sp[cv->nsp] = *s;
    return (int)cv->nsp++;
}

int cv_locate_cd2(cvwork *cw, curve_curve *cv, const cvsol *a, const double ta[CVT_N],
                  const char *seqa, const cvsol *b, const double tb[CVT_N], const char *seqb)
{
    cd2_found f[8];
    int nf = 0;
    double sa[5], sbv[5];
    cv_scaled(cw, a->u, sa);
    cv_scaled(cw, b->u, sbv);
    double sb = dot5(a->t, sbv) - dot5(a->t, sa);
    if (!(sb > 0))
        return 0;
    double tb2[CVT_N];
    memcpy(tb2, tb, sizeof tb2);
    double ta2[CVT_N];
    memcpy(ta2, ta, sizeof ta2);
    ta2[CVT_CUSP] = 1.0; /* a's tangent along itself */
    tb2[CVT_CUSP] = a->t[3] * b->t[3] + a->t[4] * b->t[4];
    for (int j = 0; j < CVT_N && nf < 8; j++) {
        int other, kind = meaning(cv->kind, j, &other);
        if (kind < 0 || !sign_change(ta2[j], tb2[j]))
            continue;
        if (locate(cw, a, ta2, seqa, b, tb2, sb, j, &f[nf]) != 0)
            continue;
        f[nf].kind = kind;
        f[nf].other = other;
        nf++;
    }
    if (smooth_kind(cv->kind) && strcmp(seqa, seqb) != 0 && seqa[0] != '?' && seqb[0] != '?' &&
        nf < 8 && locate(cw, a, ta2, seqa, b, tb2, sb, T_SEQ, &f[nf]) == 0) {
        f[nf].kind = CD2_MEETS;
        nf++;
    }
    for (int i = 1; i < nf; i++)
        for (int k = i; k > 0 && f[k].sigma < f[k - 1].sigma; k--) {
            cd2_found t = f[k];
            f[k] = f[k - 1];
            f[k - 1] = t;
        }
    for (int i = 0; i < nf; i++) {
        curve_special s;
        memset(&s, 0, sizeof s);
        s.kind = f[i].kind;
        s.other = f[i].other;
        s.p = f[i].pt.p;
        s.q = f[i].pt.q;
        strcpy(s.before, f[i].before);
        strcpy(s.after, f[i].after);
        int si = cv_add_special(cv, &s);
        if (si < 0)
            break;
        f[i].pt.special = si;
        cv->sp[si].point = cv_add_point(cv, &f[i].pt);
    }
    return 0;
}
