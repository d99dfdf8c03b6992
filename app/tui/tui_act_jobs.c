/*
 * The explorer's background jobs as its keys drive them (tui_app.h): the live sweep (its form's
 * defaults, its start with the command line's work check, Esc that stops it and keeps what was
 * done), the continuation of the run's orbit, the basins of the view 7, the sweep view's cursor
 * that goes from point to point, and the frame's reaping of what finished. The jobs themselves
 * (tui_sweep.c, tui_cont.c, tui_basin.c) know nothing of the screen.
 */
#include "status.h"
#include "tui_app.h"
#include "tui_clock.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The step of parameter i: its panel row's, else a tenth of its magnitude. */
static double param_step(const explorer *ex, int i)
{
    for (int r = 0; r < ex->view.ui.nrows; r++)
        if (ex->view.ui.rows[r].param == i && !ex->view.ui.step_log[r])
            return tui_ui_step(&ex->view.ui, r);
    double v = fabs(params_get(&ex->run.p, i));
    return v > 0 ? pow(10.0, floor(log10(v)) - 1) : 0.01;
}

/* The sweep form's defaults for parameter i (tui_form.h): the zoomed range of the sweep of i
 * on screen at the same number of values (so finer), else the last sweep of i, else the
 * preset's [sweep] for its parameter, else the value +- 40 steps; clamped to the parameter's
 * range. A direction and initial state already chosen in the form (r->direction set) stay. */
static void sweep_defaults(void *user, int i, tui_sweep_req *r)
{
    explorer *ex = user;
    const param_info *e = params_info((size_t)i);
    double v = params_get(&ex->run.p, i), step = param_step(ex, i);
    int dir = r->direction, ic = r->ic;
    r->param = i;
    r->from = v - 40 * step;
    r->to = v + 40 * step;
    r->steps = 81;
    r->direction = SWEEP_UP;
    r->ic = SWEEP_FRESH;
    if (i == ex->jobs.ps_sweep_param) {
        r->from = ex->jobs.ps_sweep_from;
        r->to = ex->jobs.ps_sweep_to;
        if (ex->jobs.ps_sweep_steps >= 2)
            r->steps = ex->jobs.ps_sweep_steps;
        r->ic = ex->jobs.ps_sweep_ic;
        r->direction = ex->jobs.ps_sweep_dir ? ex->jobs.ps_sweep_dir : SWEEP_UP;
    }
    if (ex->jobs.have_req && ex->jobs.last_req.param == i)
        *r = ex->jobs.last_req;
    else if (ex->jobs.have_req) { /* the last sweep's way of sweeping, for another parameter */
        r->direction = ex->jobs.last_req.direction;
        r->ic = ex->jobs.last_req.ic;
    }
    const tui_zoom *z = &ex->view.ui.zsweep;
    if (ex->jobs.sweep_live && ex->view.ui.plot == TP_SWEEP && ex->jobs.sw.param == i && z->on) {
        r->from = z->x0;
        r->to = z->x1;
    }
    if (dir) {
        r->direction = dir;
        r->ic = ic;
    }
    if (r->from < e->min || (e->min_open && r->from <= e->min))
        r->from = e->min_open ? e->min + step : e->min;
    if (r->to > e->max)
        r->to = e->max;
    /* four significant digits of the range are enough to type and read; + 0.0 makes the -0
     * that ceil(-1e-9) gives a 0 (issue 23.6: "from -0") */
    double q = pow(10.0, floor(log10(fabs(r->to - r->from) > 0 ? fabs(r->to - r->from) : 1)) - 3);
    r->from = ceil(r->from / q - 1e-9) * q + 0.0;
    r->to = floor(r->to / q + 1e-9) * q + 0.0;
}

void tui_act_sweep_range(explorer *ex, int i, tui_sweep_req *r)
{
    r->direction = 0;
    sweep_defaults(ex, i, r);
}

void tui_act_sweep_form(explorer *ex)
{
    int i = tui_ui_param(&ex->view.ui);
    if (i < 0 || params_info((size_t)i)->kind == PK_CHOICE)
        i = ex->jobs.ps_sweep_param >= 0 ? ex->jobs.ps_sweep_param : params_find("rho");
    if (ex->jobs.sweep_live && ex->view.ui.plot == TP_SWEEP)
        i = ex->jobs.sw.param; /* b on a sweep: the same parameter, the range on screen */
    tui_sweep_req r = {i, 0, 1, 2, 0, 0};
    sweep_defaults(ex, i, &r);
    ex->view.ui.form.defaults = sweep_defaults;
    ex->view.ui.form.user = ex;
    tui_form_open(&ex->view.ui.form, &r);
}

/* The sweep view's parameter: the continuation's when it has one, else the sweep's; -1. */
int tui_act_view_param(const explorer *ex)
{
    const explorer_jobs *j = &ex->jobs;
    return j->cont_live     ? j->cont.param
           : j->curves_live ? j->curves.cfg.cont.param
           : j->sweep_live  ? j->sw.param
                            : -1;
}

/* Back from the sweep's or basins' view to the one it came from. */
static void close_view(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    u->plot = u->plot_before == TP_SWEEP || u->plot_before == TP_BASINS ? TP_THETA : u->plot_before;
    u->scur.on = 0;
}

void tui_act_sweep(explorer *ex)
{
    tui_sweep *w = &ex->jobs.sw;
    const tui_sweep_req *q = &ex->view.ui.sweep_req;
    sweep_config cfg;
    tui_opts_sweep(&ex->run.opts, q, &cfg);
    char msg[512];
    if (tui_opts_sweep_work(&ex->run.opts, &ex->run.p, &cfg, msg, sizeof msg)) {
        tui_msg(&ex->view.msg, 1, 12, "sweep refused: %s", msg);
        if (!ex->jobs.sweep_live && !ex->jobs.cont_live)
            close_view(ex);
        return;
    }
    if (ex->jobs.sweep_live) {
        if (tui_sweep_free(w, 0.2) != 0) {
            tui_msg(&ex->view.msg, 1, 5, "the last sweep is still finishing a value; try again");
            return;
        }
        ex->jobs.sweep_live = 0;
    }
    if (ex->jobs.cont_live && ex->jobs.cont.param != q->param &&
        tui_cont_free(&ex->jobs.cont, 0.2) == 0)
        ex->jobs.cont_live = 0; /* branches in another parameter */
    ex->jobs.last_req = *q;
    ex->jobs.have_req = 1;
    ex->view.rsy.valid = 0;
    tui_zoom_fit(&ex->view.ui.zsweep);
    ex->view.ui.scur.on = 0;
    int per = cfg.run.periods < 100 ? (cfg.run.periods > 0 ? cfg.run.periods : 1) : 100;
    int st = tui_sweep_start(w, &ex->run.p, &cfg, per);
    if (st == TUI_SWEEP_ENOMEM) {
        tui_msg(&ex->view.msg, 1, 5, "out of memory for the sweep");
        close_view(ex);
        return;
    }
    ex->jobs.sweep_live = 1;
    if (st == TUI_SWEEP_ETHREAD) {
        tui_msg(&ex->view.msg, 1, 5, "could not start the sweep thread");
        return;
    }
    static const char *const dirs[] = {"", "up", "down", "up and down"};
    char tr[64];
    if (cfg.run.converge)
        snprintf(tr, sizeof tr, "to convergence + %d periods", cfg.run.periods);
    else
        snprintf(tr, sizeof tr, "%d + %d periods", cfg.run.transient, cfg.run.periods);
    tui_msg(&ex->view.msg, 0, 6, "sweeping %s %g to %g: %d values %s, %s, %s",
            params_info((size_t)q->param)->name, q->from, q->to, q->steps, dirs[q->direction & 3],
            q->ic == SWEEP_FOLLOW ? "following" : "fresh starts", tr);
}

void tui_act_cancel(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    if (u->plot == TP_BASINS) {
        if (ex->jobs.basin_live && !atomic_load(&ex->jobs.basin.job.finished)) {
            tui_job_stop(&ex->jobs.basin.job, 0.05);
            tui_msg(&ex->view.msg, 0, 4, "basins stopped; Esc again closes the view");
        } else {
            close_view(ex);
        }
        return;
    }
    int sw = ex->jobs.sweep_live && !atomic_load(&ex->jobs.sw.job.finished);
    int co = ex->jobs.cont_live && !atomic_load(&ex->jobs.cont.h.job.finished);
    if (ex->jobs.curves_live && !atomic_load(&ex->jobs.curves.h.job.finished)) {
        tui_job_stop(&ex->jobs.curves.h.job, 0.05);
        tui_msg(&ex->view.msg, 0, 6, "curves stopped (those found are kept) · Esc again closes");
        return;
    }
    if (!sw && !co) {
        close_view(ex); /* what it shows is kept: 8 shows it again */
        return;
    }
    if (sw)
        tui_job_stop(&ex->jobs.sw.job, 0.05);
    if (co)
        tui_job_stop(&ex->jobs.cont.h.job, 0.05);
    if (sw)
        tui_msg(&ex->view.msg, 0, 6,
                "sweep stopped after %d of %d values (kept; values in progress end in the "
                "background) · Esc again closes, 8 shows it again",
                ex->jobs.sw.ndone, ex->jobs.sw.npts);
    else
        tui_msg(&ex->view.msg, 0, 6,
                "continuation stopped (its branches are kept) · Esc again closes");
}

/* The parameters of p that shape its motion, the initial state left out (it only chooses
 * among the attractors: the basins and the Poincare section keep across starts). */
static capsule_params dynamics(const capsule_params *p)
{
    capsule_params q = *p;
    q.theta0 = q.dtheta0 = q.X0 = q.dX0 = 0;
    return q;
}

int tui_act_same_dynamics(const capsule_params *a, const capsule_params *b)
{
    capsule_params x = dynamics(a), y = dynamics(b);
    return memcmp(&x, &y, sizeof x) == 0;
}

/* The basins of the parameters now, at the pane's resolution: started unless they are the
 * ones held (a change of anything but the initial state starts them again). */
static void basins_ensure(explorer *ex)
{
    tui_basin *w = &ex->jobs.basin;
    if (ex->jobs.basin_live && tui_act_same_dynamics(&w->p, &ex->run.p))
        return;
    if (ex->run.p.friction == FRICTION_SIGN) {
        tui_msg(&ex->view.msg, 1, 6,
                "basins need friction = exact (attractors are told apart "
                "by their orbits)");
        return;
    }
    if (ex->jobs.basin_live) {
        if (tui_basin_free(w, 0.05) != 0)
            return; /* a run in progress: again at the next frame */
        ex->jobs.basin_live = 0;
    }
    const tui_rect *r = &ex->view.L.plot;
    int nx = r->w - 8, ny = r->h - 3; /* a cell a character (tui_plot_begin's canvas) */
    static const double box[4] = {-M_PI, M_PI, -3.0, 3.0};
    char msg[512];
    if (cli_work_text(&ex->run.opts.rc.opt, ex->run.opts.no_work_limit, &ex->run.p,
                      (double)nx * ny * 1.3125,
                      (ex->run.opts.rc.transient + (double)ex->run.opts.rc.periods) *
                          params_period(&ex->run.p),
                      0, msg, sizeof msg)) {
        tui_msg(&ex->view.msg, 1, 12, "basins refused: %s", msg);
        return;
    }
    if (tui_basin_start(w, &ex->run.p, &ex->run.opts.rc, ex->run.opts.threads, box, nx, ny) == 0)
        ex->jobs.basin_live = 1;
}

void tui_act_view(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    if (u->plot == TP_SWEEP && !ex->jobs.sweep_live && !ex->jobs.cont_live &&
        !ex->jobs.curves_live) {
        tui_msg(&ex->view.msg, 0, 6,
                "no sweep or branch to show yet: b sets up a sweep, C follows the orbit");
        u->plot = u->plot_before;
    }
    if (u->plot == TP_BASINS)
        basins_ensure(ex);
}

/* "P1+ 46%, P1- 45%, stopped 9%": the shares of the basins' attractors. */
static void basin_shares(const basins_result *b, char *out, size_t len)
{
    size_t n = (size_t)b->nx * (size_t)b->ny, used = 0;
    out[0] = '\0';
    for (int k = 0; k < b->cat.n && used + 24 < len; k++)
        used += (size_t)snprintf(out + used, len - used, "%s%s %.0f%%", k ? ", " : "",
                                 b->cat.e[k].id, 100.0 * (double)b->cat.e[k].count / (double)n);
    if (b->cat.stopped && used + 24 < len)
        snprintf(out + used, len - used, "%sstopped %.0f%%", used ? ", " : "",
                 100.0 * (double)b->cat.stopped / (double)n);
}

/* What the continuation found, in a sentence that fits a line: its branches, then each kind of
 * special point once with its values (bifurcations first; event changes are on the plot). */
static void cont_summary(tui_cont *w, char *out, size_t len)
{
    static const int order[] = {CONT_PITCHFORK,    CONT_FOLD,    CONT_PD,      CONT_TORUS,
                                CONT_BRANCH_POINT, CONT_OPTIMUM, CONT_LIFTOFF, CONT_DELTA};
    pthread_mutex_lock(&w->h.mx);
    size_t used = (size_t)snprintf(out, len, "branch done: %zu branch%s, %zu points", w->shown.nbr,
                                   w->shown.nbr == 1 ? "" : "es", tui_cont_points(w));
    const char *sym = params_info((size_t)w->param)->name;
    for (size_t o = 0; o < sizeof order / sizeof order[0]; o++) {
        int n = 0;
        for (size_t k = 0; k < w->shown.nbr; k++)
            for (size_t i = 0; i < w->shown.br[k].nsp && used + 16 < len; i++) {
                const cont_special *sp = &w->shown.br[k].sp[i];
                if (sp->kind != order[o])
                    continue;
                used += (size_t)(n++ ? snprintf(out + used, len - used, ", %.6g", sp->param)
                                     : snprintf(out + used, len - used, "; %s %s = %.6g",
                                                cont_kind_name(sp->kind), sym, sp->param));
            }
    }
    pthread_mutex_unlock(&w->h.mx);
}

/* What the curves job found, in a sentence: each curve's kind and its codimension-two points. */
static void curves_summary(tui_curves *w, char *out, size_t len)
{
    if (w->h.status != CAP_OK) {
        snprintf(out, len, "curves: no branch to start from: %s", cap_status_str(w->h.status));
        return;
    }
    pthread_mutex_lock(&w->h.mx);
    size_t used = (size_t)snprintf(out, len, "curves done: %zu", w->ncv);
    for (size_t k = 0; k < w->ncv && used + 40 < len; k++) {
        used += (size_t)snprintf(out + used, len - used, "%s%s", k ? ", " : ": ",
                                 curve_kind_name(w->cv[k].kind));
        for (size_t i = 0; i < w->cv[k].nsp && used + 40 < len; i++)
            used += (size_t)snprintf(out + used, len - used, " (%s)",
                                     curve_cd2_name(w->cv[k].sp[i].kind));
    }
    pthread_mutex_unlock(&w->h.mx);
}

void tui_act_jobs_frame(explorer *ex)
{
    explorer_jobs *j = &ex->jobs;
    if (j->sweep_live && tui_job_reap(&j->sw.job) && !atomic_load(&j->sw.job.cancel))
        tui_msg(&ex->view.msg, 0, 6, "sweep done: %d values in %.1f s", j->sw.ndone,
                j->sw.t_end - j->sw.t_start);
    if (j->cont_live && tui_job_reap(&j->cont.h.job) && !atomic_load(&j->cont.h.job.cancel)) {
        char s[400];
        if (j->cont.h.status != CAP_OK)
            snprintf(s, sizeof s, "continuation: no period-%d orbit near the run's state: %s",
                     j->cont.period, cap_status_str(j->cont.h.status));
        else
            cont_summary(&j->cont, s, sizeof s);
        tui_msg(&ex->view.msg, j->cont.h.status != CAP_OK, 10, "%s", s);
    }
    if (j->curves_live && tui_job_reap(&j->curves.h.job) && !atomic_load(&j->curves.h.job.cancel)) {
        char s[400];
        curves_summary(&j->curves, s, sizeof s);
        tui_msg(&ex->view.msg, j->curves.h.status != CAP_OK, 10, "%s", s);
    }
    if (ex->view.ui.plot == TP_BASINS)
        basins_ensure(ex);
    if (j->basin_live && tui_job_reap(&j->basin.job) && !atomic_load(&j->basin.job.cancel) &&
        j->basin.have) {
        char s[200];
        basin_shares(&j->basin.shown, s, sizeof s);
        tui_msg(&ex->view.msg, 0, 8, "basins done: %d x %d starts in %.1f s: %s", j->basin.shown.nx,
                j->basin.shown.ny, j->basin.t_end - j->basin.t_start, s);
    }
    /* the Poincare section: a change of the dynamics clears it; starts and resets add runs */
    if (!tui_act_same_dynamics(&j->strobe_p, &ex->run.p)) {
        tui_strobe_clear(&j->strobe);
        j->strobe_p = ex->run.p;
    }
    const tui_motion *m = &j->motion;
    tui_strobe_feed(&j->strobe, &ex->run.rec, m->state != TMO_SETTLING);
    tui_strobe_name(&j->strobe, m->state == TMO_PERIODIC ? m->attractor : "");
}

int tui_act_jobs_stop(explorer *ex, double secs)
{
    explorer_jobs *j = &ex->jobs;
    if (j->sweep_live && tui_sweep_free(&j->sw, secs) != 0)
        return -1;
    j->sweep_live = 0;
    if (j->cont_live && tui_cont_free(&j->cont, secs) != 0)
        return -1;
    j->cont_live = 0;
    if (j->basin_live && tui_basin_free(&j->basin, secs) != 0)
        return -1;
    j->basin_live = 0;
    if (j->curves_live && tui_curves_free(&j->curves, secs) != 0)
        return -1;
    j->curves_live = 0;
    return tui_job_stop(&j->stabw.job, secs);
}
