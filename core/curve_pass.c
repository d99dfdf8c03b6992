/*
 * The two-parameter continuation's work area and its passes (curve_impl.h): the runs, Q set on
 * them beside the P that every pass sets, the scaled coordinates (each parameter over its scale,
 * as continue_orbit.c scales one), and a pass of the K-period map, or of the half-period map
 * H(z) = R Phi(T/2)(z) of the self-symmetric orbits (R = -I on the reduced state,
 * docs/MODEL.md 3.1), with its orbit equations G and the probe's record of it.
 */
#include "curve_impl.h"
#include "status.h"

#include <math.h>
#include <string.h>

int cv_work_init(cvwork *cw, const capsule_params *base, const curve_config *c, curve_result *r)
{
    memset(cw, 0, sizeof *cw);
    cw->c = c;
    cw->cc = c->cont;
    cw->res = r;
    cwork *w = &cw->w;
    w->c = &cw->cc;
    w->res = &r->branch;
    w->p = *base;
    cw->qi = c->param2;
    if (params_set(&w->p, c->param2, c->start2) != CAP_OK ||
        params_set(&w->p, c->cont.param, c->cont.from) != CAP_OK)
        return CAP_EINVAL;
    cw->qcur = c->start2;
    w->cur = c->cont.from;
    w->range = cw->prange = fabs(c->cont.to - c->cont.from);
    cw->qrange = fabs(c->to2 - c->from2);
    w->lo = cw->plo = fmin(c->cont.from, c->cont.to);
    w->hi = cw->phi = fmax(c->cont.from, c->cont.to);
    cw->qlo = fmin(c->from2, c->to2);
    cw->qhi = fmax(c->from2, c->to2);
    w->scale = cw->sp = cont_pscale(w, c->cont.from);
    cw->sq = fmin(cw->qrange, fmax(fabs(c->start2), 1.0));
    /* the mirror symmetry holds over the whole box (Q may be one of nu_p, mu_p, ...) */
    w->sym = w->p.mu_p == w->p.mu_m && w->p.nu_p == w->p.nu_m;
    for (int k = 0; k < 2 && w->sym; k++) {
        capsule_params q = w->p;
        params_set(&q, c->param2, k ? c->to2 : c->from2);
        w->sym = q.mu_p == q.mu_m && q.nu_p == q.nu_m;
    }
    sim_options o = c->cont.opt;
    o.variational = 1;
    w->var = sim_new(&w->p, &o);
    o.variational = 0;
    w->plain = sim_new(&w->p, &o);
    cv_probe_init(cw);
    return w->var && w->plain ? CAP_OK : CAP_EINVAL;
}

void cv_work_free(cvwork *cw)
{
    sim_free(cw->w.var);
    sim_free(cw->w.plain);
    cw->w.var = cw->w.plain = NULL;
}

int cv_setq(cvwork *cw, double q)
{
    if (q == cw->qcur)
        return CAP_OK;
    capsule_params p = cw->w.p;
    if (params_set(&p, cw->qi, q) != CAP_OK)
        return CAP_EINVAL;
    if (sim_set_params(cw->w.var, &p) != CAP_OK || sim_set_params(cw->w.plain, &p) != CAP_OK) {
        sim_set_params(cw->w.var, &cw->w.p);
        sim_set_params(cw->w.plain, &cw->w.p);
        return CAP_EINVAL;
    }
    cw->w.p = p;
    cw->qcur = q;
    return CAP_OK;
}

void cv_scaled(const cvwork *cw, const double u[5], double s[5])
{
    s[0] = u[0];
    s[1] = u[1];
    s[2] = u[2];
    s[3] = u[3] / cw->sp;
    s[4] = u[4] / cw->sq;
}

void cv_rescale(cvwork *cw, const double u[5], double t[5])
{
    double sp = fmin(cw->prange, fmax(fabs(u[3]), 1.0));
    double sq = fmin(cw->qrange, fmax(fabs(u[4]), 1.0));
    t[3] *= cw->sp / sp;
    t[4] *= cw->sq / sq;
    double n = 0.0;
    for (int i = 0; i < 5; i++)
        n += t[i] * t[i];
    n = sqrt(n);
    for (int i = 0; i < 5 && n > 0; i++)
        t[i] /= n;
    cw->sp = cw->w.scale = sp;
    cw->sq = sq;
}

int cv_pass(cvwork *cw, int var, const double u[5], floquet_pass *b, double G[3])
{
    int st = cv_setq(cw, u[4]);
    if (st != CAP_OK)
        return st;
    double per = cw->half ? 0.5 * cw->K : cw->K;
    st = cont_pass_span(&cw->w, var ? cw->w.var : cw->w.plain, per, u, b);
    if (st != CAP_OK)
        return st;
    if (cw->w.probe)
        cv_probe_finish(&cw->seen, per * params_period(&cw->w.p));
    for (int i = 0; i < 3; i++)
        G[i] = cw->half ? -b->y1[i == 2 ? 3 : i] - u[i] : b->F[i];
    return CAP_OK;
}
