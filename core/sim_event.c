/*
 * The driver's events (sim_impl.h): the event functions of each phase at a state, their
 * location on a step (Illinois regula falsi on the dense output, or by retaking the step), and
 * the look inside every step for a function that crosses zero and comes back within it.
 */
#include "sim_impl.h"
#include "status.h"

#include <math.h>
#include <string.h>

/* Event functions of the current phase at (t, y). Returns how many; g[0] is always N. */
int sim_events_from(const sim *s, int phase, const double y[4], const model_eval *e, double g[3])
{
    g[EV_N] = e->N;
    if (s->p.friction == FRICTION_SIGN)
        return 1;
    if (phase == PHASE_STICK) {
        g[EV_LO] = e->D + s->p.mu_m * e->N;
        g[EV_HI] = s->p.mu_p * e->N - e->D;
        return 3;
    }
    g[EV_SLIP] = phase * y[3];
    return 2;
}

/* Forces at (t, y) in a phase, with sin/cos of theta and omega t from the sim's anchors
 * (trig.h), the same sequence in a plain and a variational run. */
int sim_eval_at(sim *s, double t, const double y[4], int phase, model_eval *e)
{
    double sn, cs, sw, cw;
    trig_sincos(&s->th, y[0], &sn, &cs);
    trig_sincos(&s->wt, s->p.omega * t, &sw, &cw);
    return model_eval_sc(&s->p, sn, cs, cw, y, phase, e);
}

int sim_events_eval(sim *s, int phase, double t, const double y[4], double g[3])
{
    model_eval e;
    sim_eval_at(s, t, y, phase, &e);
    return sim_events_from(s, phase, y, &e, g);
}

int sim_triggered(int j, double g0, double g1)
{
    (void)j;
    return g1 < 0.0 || (g1 == 0.0 && g0 > 0.0);
}

/* Retake the step from the current state with length dt into y1 (w keeps it for dense). */
int sim_restep(sim *s, double dt, double *y1)
{
    sim_rhs_ctx c = sim_ctx(s);
    double err[STEPPER_MAX_DIM];
    long before = s->w.evals;
    int st = s->o.method->step(&s->w, sim_rhs_of(s), &c, s->tau, s->y, s->f, dt, y1, err);
    s->count.evals += s->w.evals - before;
    return st;
}

void sim_dense4(const sim *s, double u, double y[4])
{
    if (s->n == STEPPER_DIM) {
        sim_dense_all(s, u, y);
        return;
    }
    double all[STEPPER_MAX_DIM];
    sim_dense_all(s, u, all);
    memcpy(y, all, 4 * sizeof y[0]);
}

/* Value of event j at fraction u of the step dt (dense or by re-stepping). */
static int event_at(sim *s, int j, double dt, double u, stepper_work *keep, double *gval)
{
    double y[STEPPER_MAX_DIM], g[3];
    if (s->o.locate == SIM_LOCATE_DENSE) {
        sim_dense4(s, u, y);
    } else {
        s->w = *keep;
        int st = sim_restep(s, u * dt, y);
        if (st)
            return st;
    }
    sim_events_eval(s, s->phase, s->tau + u * dt, y, g);
    *gval = g[j];
    return CAP_OK;
}

/* Bracket the first crossing of event j in (0, b1] of the step (g1 its value at b1); returns
 * the far end b. */
int sim_locate(sim *s, int j, double dt, double g0, double g1, double b1, double *ub)
{
    stepper_work keep;
    if (s->o.locate == SIM_LOCATE_DENSE) {
        int st = sim_dense_ready(s);
        if (st)
            return st;
    }
    keep = s->w;
    double a = 0.0, b = b1, ga = g0, gb = g1;
    double tol = s->o.event_tol / dt;
    int side = 0;
    for (int it = 0; it < 200 && (b - a) > tol; it++) {
        /* Illinois-modified regula falsi, falling back to bisection */
        double m = (ga > 0 && gb < 0 && ga - gb > 0) ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
        if (!(m > a + 0.25 * tol && m < b - 0.25 * tol) || it % 4 == 3)
            m = 0.5 * (a + b);
        double gm;
        int st = event_at(s, j, dt, m, &keep, &gm);
        if (st) {
            s->w = keep;
            return st;
        }
        if (sim_triggered(j, ga, gm)) {
            b = m;
            gb = gm;
            if (side == -1)
                ga *= 0.5;
            side = -1;
        } else {
            a = m;
            ga = gm;
            if (side == 1)
                gb *= 0.5;
            side = 1;
        }
    }
    s->w = keep;
    *ub = b;
    return CAP_OK;
}

/*
 * An event function that is positive at both ends of a step can still dip below zero and come
 * back inside it (a short slip inside a long stuck step, X' touching 0 and turning during a
 * slip, N grazing 0), and the sign test at the ends misses it. So each function is modelled on
 * the step by a cubic in u: X' (slip) by its Hermite cubic from X' and X'' at the ends (free),
 * the band margins and N by the cubic through their values at u = 0, 1/3, 2/3, 1 (the inner two
 * on the state's Hermite cubic, no right-hand side evaluations). Where the model has an
 * interior minimum that comes down at least halfway to zero from the lower end, the true
 * minimum is searched on the dense output (golden section); if it is below zero, the crossing
 * before it is bracketed as at a step end. N is modelled only once it is below a quarter of its
 * resting value (lambda + 1).
 */

/* The interior minimum of the cubic through (0, p0), (1/3, pa), (2/3, pb), (1, p1), or of the
 * Hermite cubic from p0, p1 and the slopes d0, d1 (per unit u) when hermite; 0 if none. */
static int cubic_min(int hermite, double p0, double pa, double pb, double p1, double d0, double d1,
                     double *umin, double *pmin)
{
    double c0 = p0, c1, c2, c3;
    if (hermite) {
        c1 = d0;
        c2 = 3.0 * (p1 - p0) - 2.0 * d0 - d1;
        c3 = 2.0 * (p0 - p1) + d0 + d1;
    } else { /* Newton's divided differences on the nodes 0, 1/3, 2/3, 1 */
        c1 = (-11.0 * p0 + 18.0 * pa - 9.0 * pb + 2.0 * p1) / 2.0;
        c2 = (2.0 * p0 - 5.0 * pa + 4.0 * pb - p1) * 4.5;
        c3 = (-p0 + 3.0 * pa - 3.0 * pb + p1) * 4.5;
    }
    /* p'(u) = c1 + 2 c2 u + 3 c3 u^2 = 0, and p''(u) = 2 c2 + 6 c3 u > 0 */
    double best = HUGE_VAL, ub = 0.0, r[2];
    int nr = 0;
    if (fabs(c3) < 1e-14 * (fabs(c1) + fabs(c2) + 1e-300)) {
        if (c2 > 0)
            r[nr++] = -c1 / (2.0 * c2);
    } else {
        double disc = c2 * c2 - 3.0 * c3 * c1;
        if (disc >= 0) {
            double q = -(c2 + copysign(sqrt(disc), c2));
            r[nr++] = q / (3.0 * c3);
            if (q != 0)
                r[nr++] = c1 / q;
        }
    }
    for (int k = 0; k < nr; k++) {
        double u = r[k];
        if (!(u > 0.0 && u < 1.0) || !(2.0 * c2 + 6.0 * c3 * u > 0))
            continue;
        double v = c0 + u * (c1 + u * (c2 + u * c3));
        if (v < best) {
            best = v;
            ub = u;
        }
    }
    if (best == HUGE_VAL)
        return 0;
    *umin = ub;
    *pmin = best;
    return 1;
}

/* Event j's value at fraction u of the step on the dense output. */
static double dense_event(sim *s, int j, double dt, double u)
{
    double y[STEPPER_MAX_DIM], g[3] = {0, 0, 0};
    sim_dense4(s, u, y);
    if (j == EV_SLIP && s->phase != PHASE_STICK)
        return s->phase * y[3]; /* X' needs no forces */
    sim_events_eval(s, s->phase, s->tau + u * dt, y, g);
    return g[j];
}

int sim_dip_inside(sim *s, double dt, const double g0[3], const double g1[3], int ne, int *first,
                   double *ufirst)
{
    const int stuck = s->phase == PHASE_STICK;
    double ga[3] = {0, 0, 0}, gb[3] = {0, 0, 0};
    int have_inner = 0;
    double Nrest = s->p.lambda + 1.0;
    for (int j = 0; j < ne; j++) {
        if (!(g0[j] > 0 && g1[j] > 0))
            continue; /* a crossing at the end is the end test's */
        if (j == EV_N && !(fmin(g0[j], g1[j]) < 0.25 * Nrest))
            continue;
        double umin, pmin;
        int hermite = !stuck && j == EV_SLIP;
        if (!hermite && !have_inner) {
            double y[STEPPER_MAX_DIM];
            stepper_hermite(&s->w, 1.0 / 3.0, y);
            sim_events_eval(s, s->phase, s->tau + dt / 3.0, y, ga);
            stepper_hermite(&s->w, 2.0 / 3.0, y);
            sim_events_eval(s, s->phase, s->tau + 2.0 * dt / 3.0, y, gb);
            have_inner = 1;
        }
        double d0 = hermite ? s->phase * s->w.f0[3] * dt : 0.0;
        double d1 = hermite ? s->phase * s->w.f1[3] * dt : 0.0;
        if (!cubic_min(hermite, g0[j], ga[j], gb[j], g1[j], d0, d1, &umin, &pmin) ||
            !(pmin < 0.5 * fmin(g0[j], g1[j])))
            continue;
        int st = sim_dense_ready(s);
        if (st)
            return st;
        /* golden section for the true minimum, in a bracket about the model's */
        const double gr = 0.5 * (sqrt(5.0) - 1.0);
        double a = fmax(0.0, umin - 0.25), b = fmin(1.0, umin + 0.25);
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
        double f1 = dense_event(s, j, dt, x1), f2 = dense_event(s, j, dt, x2);
        double tol = s->o.event_tol / dt;
        for (int it = 0; it < 80 && b - a > tol && f1 >= 0 && f2 >= 0; it++) {
            if (f1 < f2) {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - gr * (b - a);
                f1 = dense_event(s, j, dt, x1);
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + gr * (b - a);
                f2 = dense_event(s, j, dt, x2);
            }
        }
        double um = f1 < f2 ? x1 : x2, gm = fmin(f1, f2);
        if (!(gm < 0) || um >= *ufirst)
            continue;
        double ub;
        st = sim_locate(s, j, dt, g0[j], gm, um, &ub);
        if (st)
            return st;
        if (ub < *ufirst) {
            *ufirst = ub;
            *first = j;
        }
    }
    return CAP_OK;
}
