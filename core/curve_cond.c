/*
 * The defining conditions of the curve kinds (curve.h) and the test functions along a curve.
 *
 * The smooth kinds read the pass's monodromy: det(M - I), det(M + I), |mu| - 1 of the complex
 * pair, and for the pitchfork det(M_h - I) of the half-period map. The zero is the progression
 * of the pass itself. The optimum is the derivative of the progression along the branch at
 * fixed Q: the orbits at P + k h, k = -3..3 but 0, solved at fixed P from z, and sixth-order
 * differences (as continue_locate.c does, at tolerance 1e-12 and h = 5e-3 sP), h shrunk
 * fourfold while the stencil crosses a change of the event sequence; below 1e-7 sP the
 * optimum sits at a corner of the branch and the condition degenerates there.
 *
 * The non-smooth kinds follow one candidate of the probe (curve_probe.c) from point to point
 * by its instant: at the start the candidate of the kind's mechanisms nearest zero, then the
 * one of the same mechanism and direction nearest the last point's instant (within a tenth
 * of the pass). Stick onset is an X' graze in a slip (curve_impl.h: the band always holds
 * there) or the band's margin at an instant X' reaches 0, which is also where a reversal is
 * born; a graze is the band's margin grazing 0 while stuck; lift-off is the least N (at an
 * interior minimum or on either side of a switch) reaching LIFTOFF_N.
 */
#include "curve_impl.h"
#include "linalg.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The lift-off curve is where the least N is this (at 0 a pass would stop there): its
 * differences in z are over 1e-9, so that they do not lift off, and it lies about 3e-8 in the
 * parameters from N = 0 (dN/dh is 3 for Table 1 PS1) */
#define LIFTOFF_N 1e-7

static double det_shift(const double M[9], double s)
{
    double A[9];
    for (int i = 0; i < 9; i++)
        A[i] = M[i] + (i % 4 == 0 ? s : 0.0);
    return linalg_det(3, A);
}

/* |mu| - 1 of M's complex pair and its angle, or NAN. */
static double pair_of(const double M[9], double *angle)
{
    floquet_result fr;
    *angle = NAN;
    if (floquet_multipliers(M, &fr) != CAP_OK)
        return NAN;
    int k = fr.im[0] != 0.0 ? 0 : fr.im[1] != 0.0 ? 1 : -1;
    if (k < 0)
        return NAN;
    *angle = atan2(fabs(fr.im[k]), fr.re[k]);
    return fr.mod[k] - 1.0;
}

int cv_cond_variational(int kind)
{
    return kind == CURVE_FOLD || kind == CURVE_PD || kind == CURVE_TORUS || kind == CURVE_PITCHFORK;
}

int cv_cond_zfree(int kind)
{
    return kind == CURVE_OPTIMUM;
}

double cv_cond_zstep(int kind)
{
    return kind == CURVE_LIFTOFF ? 1e-9 : 1e-5;
}

double cv_cond_ftol(int kind, double ftol, double tol)
{
    /* where a phase is born the map has a corner, and across it a jump of the order of the
     * runs' tolerance (a phase of zero length still restarts the steps): Newton then goes back
     * and forth across the corner with a residual of about tol on either side */
    if (kind >= CURVE_STICK && kind <= CURVE_LIFTOFF)
        return fmax(ftol, 10 * (tol > 0 ? tol : 1e-11));
    return ftol;
}

double cv_cond_tol(int kind, double tol)
{
    /* the runs' noise: a few tol in the state, as much in the monodromy */
    double noise = tol > 0 ? tol : 1e-11;
    switch (kind) {
    case CURVE_OPTIMUM: /* its orbits at 1e-12: 1e-14 in g, 1e-11 in g' */
        return 1e-10;
    case CURVE_ZERO:
    case CURVE_STICK:
    case CURVE_GRAZE:
    case CURVE_REVERSAL:
    case CURVE_LIFTOFF:
        return fmax(1e-12, 0.1 * noise);
    }
    return fmax(1e-9, 10 * noise);
}

/* The progression's derivative in P at fixed Q from the stencil around u (see the top). */
static int optimum_cond(cvwork *cw, const double u[5], const floquet_pass *b, double *phi)
{
    char s0[CONT_SEQ_LEN + 1], sk[CONT_SEQ_LEN + 1];
    int st = cont_param(&cw->w, u[3]);
    if (st != CAP_OK)
        return st;
    cont_sequence(b, cw->K * params_period(&cw->w.p), s0, NULL);
    double h = 5e-3 * cw->sp, g[7] = {0};
    cw->w.polish = 1;
    for (;;) {
        int smooth = 1;
        for (int k = 0; k < 7 && smooth && st == CAP_OK; k++) {
            if (k == 3)
                continue;
            csol x;
            memset(&x, 0, sizeof x);
            memcpy(x.u, u, 3 * sizeof u[0]);
            x.u[3] = u[3] + (k - 3) * h;
            st = cv_setq(cw, u[4]);
            if (st == CAP_OK)
                st = cont_correct(&cw->w, cw->K, NULL, 0.0, 0, &x);
            if (st != CAP_OK)
                break;
            g[k] = x.pass.y1[2] / cw->K;
            cont_sequence(&x.pass, cw->K * params_period(&cw->w.p), sk, NULL);
            smooth = strcmp(sk, s0) == 0;
        }
        if (st != CAP_OK || smooth)
            break;
        if ((h *= 0.25) < 1e-7 * cw->sp) {
            snprintf(cw->why, sizeof cw->why,
                     "the optimum reaches a change of the event sequence: past it the optimum "
                     "sits at the corner");
            st = CAP_NOCONV;
            break;
        }
    }
    cw->w.polish = 0;
    if (st == CAP_OK)
        *phi = (-g[0] + 9 * g[1] - 45 * g[2] + 45 * g[4] - 9 * g[5] + g[6]) / (60 * h);
    return st;
}

int cv_condition(cvwork *cw, const double u[5], const floquet_pass *b, double *phi)
{
    double angle;
    cw->t_last = NAN;
    cw->side_last = 0;
    switch (cw->kind) {
    case CURVE_FOLD:
    case CURVE_PITCHFORK: /* the half-period map's M_h: +1 there is -1 of H = -M_h */
        *phi = det_shift(b->M, -1.0);
        return CAP_OK;
    case CURVE_PD:
        *phi = det_shift(b->M, 1.0);
        return CAP_OK;
    case CURVE_TORUS:
        *phi = pair_of(b->M, &angle);
        if (isnan(*phi)) {
            snprintf(cw->why, sizeof cw->why, "the complex pair of multipliers becomes real");
            return CAP_NOCONV;
        }
        return CAP_OK;
    case CURVE_ZERO:
        *phi = b->y1[2] / cw->K;
        if (!(cv_asym(cw, u) > 1e-6 * (1.0 + fabs(u[0]) + fabs(u[1])))) {
            snprintf(cw->why, sizeof cw->why,
                     "the orbit becomes its own mirror image, whose progression is zero "
                     "everywhere: the zero curve meets the pitchfork curve");
            return CAP_NOCONV;
        }
        return CAP_OK;
    case CURVE_OPTIMUM:
        return optimum_cond(cw, u, b, phi);
    }
    double span = (cw->half ? 0.5 : 1.0) * cw->K * params_period(&cw->w.p), v, at;
    int side;
    if (cv_candidate(&cw->seen, cw->mech, cw->mphase, cw->tstar, span, 0.1 * span, &v, &at,
                     &side) != 0) {
        snprintf(cw->why, sizeof cw->why,
                 "the graze followed (near tau = %.6g of the pass) is no longer there", cw->tstar);
        return CAP_NOCONV;
    }
    cw->t_last = at;
    cw->side_last = side;
    *phi = cw->kind == CURVE_LIFTOFF ? v - LIFTOFF_N : v;
    return CAP_OK;
}

int cv_cond_start(cvwork *cw, const double u[5])
{
    if (cw->kind < CURVE_STICK || cw->kind > CURVE_LIFTOFF)
        return CAP_OK;
    floquet_pass b;
    double G[3];
    int st = cv_pass(cw, 0, u, &b, G);
    if (st != CAP_OK)
        return st;
    static const int mechs[4][2] = {{MECH_XGRAZE, MECH_EVENT},
                                    {MECH_BAND, MECH_NONE},
                                    {MECH_EVENT, MECH_NONE},
                                    {MECH_N, MECH_NONE}};
    const int *mk = mechs[cw->kind - CURVE_STICK];
    double span = (cw->half ? 0.5 : 1.0) * cw->K * params_period(&cw->w.p), best = HUGE_VAL;
    for (int i = 0; i < 2 && mk[i] != MECH_NONE; i++)
        for (int ph = -1; ph <= 1; ph += 2) {
            double v, at;
            int side;
            if ((mk[i] == MECH_BAND || mk[i] == MECH_N) && ph > 0)
                continue;
            if (cv_candidate(&cw->seen, mk[i], ph, NAN, span, span, &v, &at, &side) != 0)
                continue;
            if (cw->kind == CURVE_LIFTOFF)
                v -= LIFTOFF_N;
            if (fabs(v) < best) {
                best = fabs(v);
                cw->mech = mk[i];
                cw->mphase = ph;
                cw->tstar = at;
            }
        }
    /* the special point was located to 1e-9 in P: its graze is that close to zero */
    return best < 1e-4 ? CAP_OK : CAP_EINVAL;
}

void cv_cond_accept(cvwork *cw, const cvsol *x)
{
    if (!isnan(x->tg))
        cw->tstar = x->tg;
}

double cv_asym(cvwork *cw, const double u[5])
{
    double m[4];
    if (!cw->w.sym || cv_setq(cw, u[4]) != CAP_OK || cont_mirror_state(&cw->w, u, m) != CAP_OK)
        return NAN;
    return fmax(fabs(m[0] - u[0]), fmax(fabs(m[1] - u[1]), fabs(m[2] - u[2])));
}

void cv_tests(cvwork *cw, const cvsol *x, const floquet_pass *full, double asym,
              double tests[CVT_N])
{
    double angle;
    /* a symmetric orbit does not travel: its progression is zero to rounding */
    int sym = !(asym > 1e-6 * (1.0 + fabs(x->u[0]) + fabs(x->u[1])));
    tests[CVT_FOLD] = cw->half ? det_shift(x->pass.M, 1.0) : det_shift(full->M, -1.0);
    tests[CVT_PD] = det_shift(full->M, 1.0);
    tests[CVT_TORUS] = pair_of(full->M, &angle);
    tests[CVT_ZERO] = cw->half || sym ? NAN : full->y1[2] / cw->K;
    tests[CVT_TQ] = x->t[4];
    tests[CVT_CUSP] = NAN;
    tests[CVT_R3] = cw->kind == CURVE_TORUS ? angle - 2.0943951023931957 : NAN;
    tests[CVT_R4] = cw->kind == CURVE_TORUS ? angle - 1.5707963267948966 : NAN;
}
