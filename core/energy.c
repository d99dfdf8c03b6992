/*
 * Energy per period (energy.h, docs/MODEL.md 3.0). The three integrands are read off the run
 * as it goes, not carried as extra states: after each accepted step [t0, t1] the step observer
 * (observe.h) or a pass of its own hands the step here, and 4-point Gauss-Legendre on the step's
 * dense output adds it. Why not quadrature states in the integrator: they would enter the
 * error norm of every step (changing the bits of every run, energy asked for or not) or be
 * left out of it (uncontrolled), the variational run already fills the stepper's 13
 * components, and the damping integrand has a kink at theta' = 0 when nu_+ != nu_- that a
 * state cannot split. On the dense output each step is one phase throughout and the integrands
 * are smooth inside it (F X' is m_s N X' while slipping and 0 stuck), so the rule is exact to
 * far below the dense output's own error (DOP853's 7th-order extension: about tol; 4 points
 * are exact for its degree-7 polynomial, and 8 changed W_in by 1e-11 relative; 2 on the cubic
 * Hermite output of the fixed-step methods); a step where theta' changes sign is split at its
 * root when the damping changes side there. The cost is the dense output's three extra stages
 * and four (two) evaluations of the forces per step, over the recorded window only, their sin
 * and cos from the accumulator's anchors (trig.h).
 */
#include "energy.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* Gauss-Legendre on [0, 1]: nodes 1/2 +- x_k / 2 with weights w_k / 2; 4 points (exact to
 * degree 7: DOP853's dense output) or, on a cubic Hermite dense output (the fixed-step
 * methods), 2 (exact to degree 3). */
static const double gl4_x[2] = {0.33998104358485626480, 0.86113631159405257522};
static const double gl4_w[2] = {0.65214515486254614263, 0.34785484513745385737};
static const double gl2_x[1] = {0.57735026918962576451};
static const double gl2_w[1] = {1.0};

void energy_init(energy_acc *a)
{
    memset(a, 0, sizeof *a);
    a->N_min = HUGE_VAL;
    a->tau0 = a->tau1 = NAN;
}

/* The integrands at one node, weighted by wt, added to a. */
static void add_node(energy_acc *a, const sim *s, double t, double wt)
{
    const capsule_params *p = sim_params(s);
    double y[4];
    sim_dense(s, t, y);
    double w = y[1], sw, cw, sn, cs;
    trig_sincos(&a->wt, p->omega * t, &sw, &cw);
    a->W_in += wt * p->h * cw * w;
    a->W_damp += wt * model_nu(p, w) * w * w;
    /* exact friction: the step's phase; sign mode: Sign(X') at the node, as the rhs takes it */
    int ph = p->friction == FRICTION_EXACT ? sim_phase(s) : (y[3] > 0) - (y[3] < 0);
    if (ph == PHASE_STICK || y[3] == 0.0)
        return;
    model_eval e;
    trig_sincos(&a->th, y[0], &sn, &cs);
    int st = model_eval_sc(p, sn, cs, cw, y, ph, &e);
    if (st != CAP_OK) {
        a->status = st;
        return;
    }
    a->W_fric += wt * e.F * y[3];
    a->path += wt * fabs(y[3]);
    if (e.N < a->N_min)
        a->N_min = e.N;
}

static void add_piece(energy_acc *a, const sim *s, double t0, double t1)
{
    const stepper_type *m = sim_opts(s)->method;
    int cubic = m && !m->dense, half = cubic ? 1 : 2;
    const double *x = cubic ? gl2_x : gl4_x, *w = cubic ? gl2_w : gl4_w;
    double h = t1 - t0, c = 0.5 * (t0 + t1);
    for (int k = 0; k < half; k++) {
        add_node(a, s, c - 0.5 * h * x[k], 0.5 * h * w[k]);
        add_node(a, s, c + 0.5 * h * x[k], 0.5 * h * w[k]);
    }
}

void energy_add(energy_acc *a, const sim *s, double t0, double t1)
{
    const capsule_params *p = sim_params(s);
    double y0[4], y1[4];
    sim_dense(s, t0, y0);
    sim_dense(s, t1, y1);
    if (isnan(a->tau0)) {
        a->tau0 = t0;
        a->E0 = model_energy(p, y0);
        a->X0 = y0[2];
    }
    a->tau1 = t1;
    a->E1 = model_energy(p, y1);
    a->X1 = y1[2];
    if (!(t1 > t0))
        return;
    if (p->nu_p != p->nu_m && (y0[1] > 0) != (y1[1] > 0)) {
        double tm = sim_dense_turn(s, t0, t1, y0[1], y1[1]);
        add_piece(a, s, t0, tm);
        add_piece(a, s, tm, t1);
    } else {
        add_piece(a, s, t0, t1);
    }
}

void energy_per_period(const capsule_params *p, const energy_acc *a, energy_period *e)
{
    memset(e, 0, sizeof *e);
    double T = params_period(p), span = a->tau1 - a->tau0;
    double n = span / T;
    if (fabs(n - round(n)) < 1e-9 * (1 + n))
        n = round(n);
    e->periods = n;
    e->valid = a->status == CAP_OK && n > 0;
    if (!(n > 0))
        n = NAN;
    e->W_in = a->W_in / n;
    e->W_damp = a->W_damp / n;
    e->W_fric = a->W_fric / n;
    e->dE = (a->E1 - a->E0) / n;
    e->balance = e->W_in - e->W_damp - e->W_fric;
    e->balance_rel = e->balance / fabs(e->W_in);
    e->closure_rel = (e->balance - e->dE) / fabs(e->W_in);
    e->progression = (a->X1 - a->X0) / n;
    e->travels = fabs(e->progression) > ENERGY_NO_TRAVEL;
    e->mgl_J = p->m * p->g * p->l;
    double period_s = T / params_omega_n(p);
    e->power_W = e->W_in * e->mgl_J / period_s;
    e->cost = e->travels ? e->W_in / ((p->lambda + 1.0) * fabs(e->progression)) : HUGE_VAL;
    e->speed_m_s = e->progression * p->l / period_s;
    e->speed_per_watt = e->W_in > 0 ? e->speed_m_s / e->power_W : NAN;
    e->path = a->path / n;
    e->N_min = a->N_min;
}

int energy_period_step(energy_acc *a, const sim *s, double t0, double t1, energy_period *last)
{
    energy_add(a, s, t0, t1);
    const capsule_params *p = sim_params(s);
    double T = params_period(p), n = round(t1 / T);
    if (!(fabs(t1 - n * T) <= 1e-9 * T * (1 + fabs(n))) || !(a->tau1 - a->tau0 > 0.5 * T))
        return 0;
    energy_per_period(p, a, last);
    energy_init(a);
    return 1;
}

static int orbit_step(void *user, const sim *s, double t0, double t1)
{
    energy_add(user, s, t0, t1);
    return 0;
}

int energy_orbit(const capsule_params *p, const sim_options *opt, const double y[4], int K,
                 energy_period *e)
{
    sim_options o = *opt;
    o.variational = 0;
    energy_acc a;
    energy_init(&a);
    sim *s = K >= 1 ? sim_new(p, &o) : NULL;
    if (!s) {
        energy_per_period(p, &a, e);
        return CAP_EINVAL;
    }
    sim_set_state(s, 0.0, y);
    sim_observer obs = {&a, orbit_step, NULL};
    double T = params_period(p);
    int st = sim_status(s);
    for (int n = 1; st == CAP_OK && n <= K; n++)
        st = sim_advance_to(s, n * T, &obs);
    sim_free(s);
    energy_per_period(p, &a, e);
    if (st != CAP_OK)
        e->valid = 0;
    return st;
}
