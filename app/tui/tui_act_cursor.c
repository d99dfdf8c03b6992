/*
 * Where the user points the explorer (tui_app.h): the sweep view's cursor that goes from one
 * computed point to the next (a sweep's values, a branch's points) and runs there, the
 * continuation of the run's orbit from where it stands, a start chosen on the theta-theta'
 * plane or the basins, and the state now made the initial state. Each change of parameters is
 * made as a key's would be (undo, the timeline w saves), after the command line's work check.
 */
#include "status.h"
#include "cont_cli.h"
#include "curve_cli.h"
#include "tui_app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Rows of the sweep view's cursor: the sweep's passes of the view's parameter, then the
 * branches. */
static int npasses(const explorer *ex)
{
    if (!ex->jobs.sweep_live || ex->jobs.sw.param != tui_act_view_param(ex))
        return 0;
    return ex->jobs.sw.cfg.direction == SWEEP_BOTH ? 2 : 1;
}

static int pass_dir(const explorer *ex, int row)
{
    int dir = ex->jobs.sw.cfg.direction;
    return row == 1 || dir == SWEEP_DOWN ? -1 : 1;
}

/* The point of branch b nearest value (k = 0), or k points on from index idx; -1 none. */
static int branch_step(const cont_branch *b, double value, int idx, int k)
{
    if (b->npts == 0)
        return -1;
    if (k == 0) {
        size_t best = 0;
        for (size_t i = 1; i < b->npts; i++)
            if (fabs(b->pts[i].param - value) < fabs(b->pts[best].param - value))
                best = i;
        return (int)best;
    }
    /* along the branch, in the direction of increasing parameter at idx */
    int dir = idx + 1 < (int)b->npts && b->pts[idx + 1].param < b->pts[idx].param ? -1 : 1;
    long i = idx + (long)k * dir;
    return (int)(i < 0 ? 0 : i >= (long)b->npts ? (long)b->npts - 1 : i);
}

/* The click (col, row) in data coordinates of the sweep's diagram: the nearest point's row. */
static void snap_click(explorer *ex, tui_scursor *c, int np)
{
    tui_zoom *z = &ex->view.ui.zsweep;
    if (!tui_zoom_cursor_at(z, c->ccol, c->crow))
        return;
    double x = z->cx, y = z->cy, sx = z->shown.x1 - z->shown.x0, sy = z->shown.y1 - z->shown.y0;
    z->cursor = 0;
    double best = HUGE_VAL;
    if (np) {
        tui_sweep *w = &ex->jobs.sw;
        for (int i = 0; i < w->npts; i++)
            for (int k = 0; k < w->count[i]; k++) {
                double d = hypot((w->pt[i].value - x) / sx, (w->theta[i * w->per + k] - y) / sy);
                if (d < best) {
                    best = d;
                    c->row = np == 2 && w->pt[i].dir < 0 ? 1 : 0;
                    c->value = w->pt[i].value;
                }
            }
    }
    const cont_result *r = &ex->jobs.cont.shown;
    for (size_t b = 0; ex->jobs.cont_live && b < r->nbr; b++)
        for (size_t i = 0; i < r->br[b].npts; i++)
            for (int j = 0; j < r->br[b].period && j < CONT_MAX_PERIOD; j++) {
                const cont_point *pt = &r->br[b].pts[i];
                double d = hypot((pt->param - x) / sx, (pt->theta_sec[j] - y) / sy);
                if (d < best) {
                    best = d;
                    c->row = np + (int)b;
                    c->value = pt->param;
                    c->idx = (int)i;
                }
            }
}

void tui_act_scursor(explorer *ex)
{
    tui_scursor *c = &ex->view.ui.scur;
    int np = npasses(ex);
    if (np)
        pthread_mutex_lock(&ex->jobs.sw.mx);
    if (ex->jobs.cont_live)
        pthread_mutex_lock(&ex->jobs.cont.h.mx);
    int nb = ex->jobs.cont_live ? (int)ex->jobs.cont.shown.nbr : 0, rows = np + nb;
    if (rows == 0) {
        c->on = 0;
    } else {
        if (!c->click && c->nearest && c->move == 0 && !isfinite(c->value))
            c->value = params_get(&ex->run.p, tui_act_view_param(ex));
        if (c->click)
            snap_click(ex, c, np);
        c->row = c->row < 0 ? rows - 1 : c->row % rows; /* up and down wrap round the rows */
        if (c->row < np) {
            int i = tui_sweep_step(&ex->jobs.sw, pass_dir(ex, c->row), c->value, c->move);
            if (i >= 0)
                c->value = ex->jobs.sw.pt[i].value;
        } else {
            const cont_branch *b = &ex->jobs.cont.shown.br[c->row - np];
            int i = c->nearest && !c->click ? branch_step(b, c->value, 0, 0)
                                            : branch_step(b, c->value, c->idx, c->move);
            if (c->click)
                i = c->idx;
            if (i >= 0 && i < (int)b->npts) {
                c->idx = i;
                c->value = b->pts[i].param;
            }
        }
    }
    c->move = c->nearest = c->click = 0;
    if (ex->jobs.cont_live)
        pthread_mutex_unlock(&ex->jobs.cont.h.mx);
    if (np)
        pthread_mutex_unlock(&ex->jobs.sw.mx);
}

/* Go to parameters q as one step of the UI (undo, the recorded timeline), after the work
 * check; then start from the initial state when reset. 0, or -1 when refused. */
static int go_to(explorer *ex, const capsule_params *q, const char *what, int reset)
{
    char msg[512];
    if (tui_opts_run_work(&ex->run.opts, q, msg, sizeof msg)) {
        tui_msg(&ex->view.msg, 1, 12, "%s", msg);
        return -1;
    }
    tui_ui *u = &ex->view.ui;
    capsule_params r, before = ex->run.p;
    u->nchg = tui_params_diff(&ex->run.p, q, u->chg, TUI_CHG_MAX, &r);
    if (u->nchg == 0 && !reset)
        return 0;
    if (u->nchg > 0) {
        ex->run.p = r;
        u->last_param = u->chg[0].param;
        u->last_value = u->chg[0].value;
        u->chg_what = what;
        tui_hist_push(&u->hist, &before, &ex->run.p);
        tui_act_params_changed(ex);
    }
    if (reset)
        tui_act_reset(ex);
    return 0;
}

void tui_act_scursor_run(explorer *ex)
{
    tui_scursor *c = &ex->view.ui.scur;
    int np = npasses(ex), param = tui_act_view_param(ex);
    if (!c->on || param < 0)
        return;
    capsule_params q = ex->run.p;
    if (c->row < np) {
        if (params_set(&q, param, c->value) == CAP_OK)
            go_to(ex, &q, "the cursor's value", 0);
        return;
    }
    /* a branch's point: its parameter and its orbit's point as the initial state */
    pthread_mutex_lock(&ex->jobs.cont.h.mx);
    const cont_result *r = &ex->jobs.cont.shown;
    int ok = c->row - np < (int)r->nbr && c->idx < (int)r->br[c->row - np].npts;
    cont_point pt;
    if (ok)
        pt = r->br[c->row - np].pts[c->idx];
    pthread_mutex_unlock(&ex->jobs.cont.h.mx);
    if (!ok || params_set(&q, param, pt.param) != CAP_OK)
        return;
    q.theta0 = pt.state[0];
    q.dtheta0 = pt.state[1];
    q.X0 = 0;
    q.dX0 = pt.state[3];
    if (go_to(ex, &q, "the branch's orbit", 1) == 0)
        tui_msg(&ex->view.msg, 0, 8, "on the branch's %s orbit at %s = %.8g%s",
                pt.stable ? "stable" : "unstable", params_info((size_t)param)->name, pt.param,
                pt.stable ? "" : " (an unstable orbit: the run leaves it)");
}

void tui_act_start_at(explorer *ex)
{
    const tui_ui *u = &ex->view.ui;
    capsule_params q = ex->run.p;
    if (params_set(&q, params_find("theta0"), u->start_theta) != CAP_OK ||
        params_set(&q, params_find("dtheta0"), u->start_dtheta) != CAP_OK) {
        tui_msg(&ex->view.msg, 1, 6, "cannot start at θ₀ %g θ′₀ %g (out of range)", u->start_theta,
                u->start_dtheta);
        return;
    }
    q.X0 = 0;
    q.dX0 = 0;
    if (go_to(ex, &q, "", 1) == 0)
        tui_msg(&ex->view.msg, 0, 6, "started at θ₀ = %.4f, θ′₀ = %.4f (X₀ = X′₀ = 0)",
                u->start_theta, u->start_dtheta);
}

void tui_act_state_init(explorer *ex)
{
    if (ex->run.midq)
        tui_act_finish_quantum(ex, 0.05);
    const double *y = tui_record_pc(&ex->run.rec, 0); /* the last tau = nT: the forcing's phase
                                                       * there is that of tau = 0 */
    capsule_params q = ex->run.p;
    q.theta0 = y[0];
    q.dtheta0 = y[1];
    q.X0 = 0; /* X never enters the dynamics */
    q.dX0 = y[3];
    if (params_set(&q, params_find("theta0"), y[0]) != CAP_OK) {
        tui_msg(&ex->view.msg, 1, 6, "θ = %g is outside what θ₀ allows", y[0]);
        return;
    }
    if (go_to(ex, &q, "the state at the last τ = nT", 0) == 0)
        tui_msg(&ex->view.msg, 0, 8,
                "initial state (%.6g, %.6g, 0, %.6g) from the last τ = nT: r starts from it", y[0],
                y[1], y[3]);
}

/* The branch C (and V) follow: the orbit the run settled on, in the sweep view's parameter or
 * the selected one, over the sweep's range (else the form's) widened to the value now; the
 * command line's work limit of a continuation over each half. 0, or -1 with why said. */
static int branch_setup(explorer *ex, const char *what, int *param, double *lo, double *hi)
{
    const tui_motion *m = &ex->jobs.motion;
    tui_ui *u = &ex->view.ui;
    if (ex->run.p.friction == FRICTION_SIGN) {
        tui_msg(&ex->view.msg, 1, 6, "%s needs friction = exact", what);
        return -1;
    }
    if (m->state != TMO_PERIODIC) {
        tui_msg(&ex->view.msg, 1, 6,
                "%s follows a periodic orbit: the run has not settled on one%s", what,
                m->state == TMO_SETTLING ? " yet (it is settling)" : "");
        return -1;
    }
    int i = u->plot == TP_SWEEP && tui_act_view_param(ex) >= 0 ? tui_act_view_param(ex)
                                                               : tui_ui_param(u);
    const param_info *e = i >= 0 ? params_info((size_t)i) : NULL;
    if (!e || e->kind == PK_CHOICE || e->kind == PK_INITIAL) {
        tui_msg(&ex->view.msg, 1, 6, "%s follows the orbit in a parameter: select one (not %s)",
                what, e ? e->name : "none");
        return -1;
    }
    tui_sweep_req r = {i, 0, 1, 2, 0, 0};
    if (ex->jobs.sweep_live && ex->jobs.sw.param == i) {
        r.from = ex->jobs.sw.from;
        r.to = ex->jobs.sw.to;
    } else {
        tui_act_sweep_range(ex, i, &r);
    }
    double v = params_get(&ex->run.p, i);
    *param = i;
    *lo = fmin(r.from, v);
    *hi = fmax(r.to, v);
    char msg[512];
    int refused = 0;
    for (int h = 0; h < 2 && !refused; h++) {
        cli_run cr;
        tui_opts_cli_run(&ex->run.opts, &ex->run.p, i, v, h ? *lo : *hi, &cr);
        cont_cli_opts o = {.period = m->period};
        refused = v != (h ? *lo : *hi) && cont_cli_work_text(&cr, &o, msg, sizeof msg) != 0;
        cli_run_free(&cr);
    }
    if (refused)
        tui_msg(&ex->view.msg, 1, 12, "%s refused: %s", what, msg);
    return refused ? -1 : 0;
}

/* Show the sweep's view (from the view the user was in). */
static void to_sweep_view(tui_ui *u, int plane)
{
    if (u->plot != TP_SWEEP && u->plot != TP_BASINS)
        u->plot_before = u->plot;
    u->plot = TP_SWEEP;
    u->plane = plane;
    u->scur.on = 0;
}

void tui_act_continue(explorer *ex)
{
    int i;
    double lo, hi;
    if (branch_setup(ex, "C", &i, &lo, &hi) != 0)
        return;
    if (ex->jobs.cont_live) {
        if (tui_cont_free(&ex->jobs.cont, 0.2) != 0) {
            tui_msg(&ex->view.msg, 1, 5, "the last continuation is still finishing; try again");
            return;
        }
        ex->jobs.cont_live = 0;
    }
    if (ex->jobs.sweep_live && ex->jobs.sw.param != i && tui_sweep_free(&ex->jobs.sw, 0.2) == 0)
        ex->jobs.sweep_live = 0; /* a sweep in another parameter */
    const tui_motion *m = &ex->jobs.motion;
    if (tui_cont_start(&ex->jobs.cont, &ex->run.p, i, lo, hi, tui_record_pc(&ex->run.rec, 0),
                       m->period, &ex->run.opt) != 0) {
        tui_msg(&ex->view.msg, 1, 5, "could not start the continuation");
        return;
    }
    ex->jobs.cont_live = 1;
    to_sweep_view(&ex->view.ui, 0);
    tui_msg(&ex->view.msg, 0, 8, "following %s in %s from %g to %g and to %g (continuation)",
            m->attractor, params_info((size_t)i)->name, params_get(&ex->run.p, i), hi, lo);
}

/* Has C found a special point a curve starts from (its job done)? */
static int branch_has_curves(tui_cont *w)
{
    int n = 0;
    pthread_mutex_lock(&w->h.mx);
    for (size_t k = 0; k < w->shown.nbr; k++)
        for (size_t i = 0; i < w->shown.br[k].nsp; i++)
            n += curve_kind_of(&w->shown.br[k].sp[i]) >= 0;
    pthread_mutex_unlock(&w->h.mx);
    return n;
}

/* The curves' form's defaults for Q = param: the sweep form's range, widened to Q now. */
static void curves_defaults(void *user, int param, tui_sweep_req *r)
{
    explorer *ex = user;
    tui_act_sweep_range(ex, param, r);
    double w = params_get(&ex->run.p, param);
    r->from = fmin(r->from, w);
    r->to = fmax(r->to, w);
}

void tui_act_curves_form(explorer *ex)
{
    explorer_jobs *j = &ex->jobs;
    if (ex->view.ui.plot != TP_SWEEP || !j->cont_live || !atomic_load(&j->cont.h.job.finished) ||
        !branch_has_curves(&j->cont)) {
        tui_msg(&ex->view.msg, 1, 6,
                "V follows the special points of C's branch in a 2nd parameter: %s",
                !j->cont_live ? "press C first (in the sweep view)"
                : !atomic_load(&j->cont.h.job.finished)
                    ? "wait for C to finish"
                    : "C found no fold, pitchfork, ... to follow");
        return;
    }
    int p = j->cont.param, q = ex->view.ui.curves_req.param;
    const param_info *e = q >= 0 && q < (int)params_count() ? params_info((size_t)q) : NULL;
    if (!ex->view.ui.curves_req.steps || !e || q == p || e->kind == PK_CHOICE ||
        e->kind == PK_INITIAL) /* steps = 0: no curves' form was run yet */
        q = params_find(p == params_find("nu") ? "rho" : "nu");
    tui_sweep_req r = {q, 0, 1, 2, 0, 0};
    curves_defaults(ex, q, &r);
    ex->view.ui.form.defaults = curves_defaults;
    ex->view.ui.form.user = ex;
    tui_form_open_curves(&ex->view.ui.form, &r);
}

void tui_act_curves(explorer *ex)
{
    int i;
    double lo, hi;
    if (branch_setup(ex, "V", &i, &lo, &hi) != 0)
        return;
    const tui_sweep_req *q = &ex->view.ui.curves_req;
    const param_info *e2 = params_info((size_t)q->param);
    if (q->param == i || e2->kind == PK_CHOICE || e2->kind == PK_INITIAL) {
        tui_msg(&ex->view.msg, 1, 6, "V: the curves need a second parameter other than %s (not %s)",
                params_info((size_t)i)->name, e2->name);
        return;
    }
    const tui_motion *m = &ex->jobs.motion;
    curve_config c;
    char msg[512];
    if (tui_curves_config(&ex->run.opts, &ex->run.p, i, hi, m->period, q, &c, msg, sizeof msg) !=
        0) {
        tui_msg(&ex->view.msg, 1, 12, "V refused: %s", msg);
        return;
    }
    if (ex->jobs.curves_live) {
        if (tui_curves_free(&ex->jobs.curves, 0.2) != 0) {
            tui_msg(&ex->view.msg, 1, 5, "the last curves are still finishing; try again");
            return;
        }
        ex->jobs.curves_live = 0;
    }
    if (tui_curves_start(&ex->jobs.curves, &ex->run.p, &c, lo, hi,
                         tui_record_pc(&ex->run.rec, 0)) != 0) {
        tui_msg(&ex->view.msg, 1, 5, "could not start the curves");
        return;
    }
    ex->jobs.curves_live = 1;
    to_sweep_view(&ex->view.ui, 1);
    tui_msg(&ex->view.msg, 0, 8,
            "following the special points of %s's branch in %s as curves in "
            "(%s, %s), %s from %g to %g",
            m->attractor, params_info((size_t)i)->name, params_info((size_t)i)->name, e2->name,
            e2->name, q->from, q->to);
}
