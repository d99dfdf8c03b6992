/*
 * What the explorer does to its run (tui_app.h), in reply to the effects a key reports: a
 * parameter change is applied at the grid point the run stands on and recorded, so `w` can
 * save the run as a preset whose timeline replays it to the same bits (capsule replay); a
 * preset's own timeline is played back the same way; the run advances one quantum of the
 * sim's stop grid at a time until the goal or the frame's deadline. The live sweep's range is
 * chosen here (tui_sweep.c runs it), and the export gathers the view for tui_export.c. News
 * goes to the status line's message (tui_msg.h).
 */
#include "status.h"
#include "tui_app.h"
#include "tui_clock.h"
#include "tui_draw.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The run stopped with status st: pause and say why. */
static void stopped(explorer *ex, int st)
{
    ex->run.status = st;
    ex->run.rec_stopped = 1; /* a replay of what w saves stops here too */
    ex->run.status_tau = sim_status_tau(ex->run.s);
    ex->view.ui.paused = 1;
    /* the reason first and short, so it fits 80 columns */
    const char *why = st == CAP_LIFTOFF     ? "lift-off (N <= 0)"
                      : st == CAP_DELTA     ? "slip determinant Delta <= 0"
                      : st == CAP_NONFINITE ? "diverged (non-finite state)"
                      : st == CAP_STEPSIZE  ? "step size underflow"
                                            : cap_status_str(st);
    tui_msg(&ex->view.msg, 1, 0, "stopped at τ = %.2f: %s · change a value, then space · r resets",
            ex->run.status_tau, why);
}

void tui_act_reset(explorer *ex)
{
    if (ex->run.playing) {
        ex->run.playing = 0;
        tui_msg(&ex->view.msg, 0, 5, "playback ended by the reset; changes are recorded from here");
    }
    /* the recording starts again from the parameters of this reset */
    ex->run.recp.p = ex->run.p;
    timeline_free(&ex->run.recp.timeline);
    sim_set_params(ex->run.s, &ex->run.p);
    sim_reset(ex->run.s);
    ex->run.midq = 0;
    ex->run.off_grid = 0;
    ex->run.rec_stopped = 0;
    double y[4];
    sim_state(ex->run.s, y);
    tui_record_reset(&ex->run.rec, &ex->run.p, sim_tau(ex->run.s), y, sim_phase(ex->run.s));
    ex->run.goal = 0;
    ex->view.rx.valid = ex->view.ry.valid = ex->view.rtx.valid = ex->view.rty.valid = 0;
    tui_strip_begin(&ex->run.strip, 0.0, ex->run.strip.n ? "reset" : "start");
    ex->run.status = sim_status(ex->run.s);
    if (ex->run.status)
        stopped(ex, ex->run.status);
}

void tui_act_change_label(const explorer *ex, char *out, size_t len)
{
    const tui_ui *u = &ex->view.ui;
    if (u->nchg == 0) {
        snprintf(out, len, "change");
        return;
    }
    const param_info *e = params_info((size_t)u->chg[0].param);
    char v[32];
    if (e->kind == PK_CHOICE)
        params_format(&ex->run.p, u->chg[0].param, v, sizeof v);
    else
        snprintf(v, sizeof v, "%.4g", u->chg[0].value);
    snprintf(out, len, "%s %s%s", ex->view.utf8 ? e->symbol : e->ascii, v, u->nchg > 1 ? " …" : "");
}

void tui_act_params_changed(explorer *ex)
{
    ex->run.changed = 1;
    if (ex->run.playing) {
        ex->run.playing = 0;
        tui_msg(&ex->view.msg, 0, 5,
                "playback ended: you changed a parameter (changes are recorded)");
    }
    /* record the change at the grid point the run stands on (sim.h), as replay applies it;
     * a quantum the deadline cut short is finished first, if that is quick */
    if (ex->run.midq && tui_act_finish_quantum(ex, 0.05) != 0 && ex->run.midq) {
        ex->run.midq = 0;
        ex->run.off_grid = 1;
    }
    /* every setting in order, live as the replay does it (timeline_change), so a step of
     * several (undo, the preset's values) replays to the same bits */
    tui_ui *u = &ex->view.ui;
    int st = 0;
    for (int k = 0; k < u->nchg; k++) {
        if (timeline_add(&ex->run.recp.timeline, sim_tau(ex->run.s), u->chg[k].param,
                         u->chg[k].value))
            tui_msg(&ex->view.msg, 1, 5, "out of memory: this change is not recorded");
        if (!st)
            st = timeline_change(ex->run.s, u->chg[k].param, u->chg[k].value);
    }
    if (u->nchg == 0)
        st = sim_set_params(ex->run.s, &ex->run.p);
    else if (!st)
        ex->run.p = *sim_params(ex->run.s);
    tui_record_retime(&ex->run.rec, &ex->run.p, sim_tau(ex->run.s));
    char what[64];
    tui_act_change_label(ex, what, sizeof what);
    tui_strip_begin(&ex->run.strip, sim_tau(ex->run.s), what);
    if (u->chg_what[0])
        tui_msg(&ex->view.msg, 0, 5, "%s: %s", u->chg_what, what);
    ex->run.goal = sim_tau(ex->run.s);
    char err[200];
    if (st == CAP_EINVAL && params_validate(&ex->run.p, err, sizeof err) != CAP_OK) {
        stopped(ex, st); /* choices that need each other (equations = eq18): say which */
        tui_msg(&ex->view.msg, 1, 0, "%s · change a value, then space", err);
    } else if (st) {
        stopped(ex, st);
    } else if (ex->run.status) {
        ex->run.status = 0;
        tui_msg(&ex->view.msg, 0, 4, "parameter changed; space resumes from τ = %.4f",
                sim_tau(ex->run.s));
    }
    int i = tui_ui_param(&ex->view.ui);
    if (i >= 0 && params_info((size_t)i)->kind == PK_INITIAL)
        tui_msg(&ex->view.msg, 0, 5,
                "%s is part of the initial state: it takes effect on r (reset)",
                params_info((size_t)i)->name);
}

/* A change of the timeline being played back has just been applied to the sim. */
static void played_change(explorer *ex)
{
    const timeline_entry *e = &ex->run.playps.timeline.entries[ex->run.play_next - 1];
    ex->run.p = *sim_params(ex->run.s);
    ex->run.changed = 1;
    timeline_add(&ex->run.recp.timeline, e->tau, e->param, e->value);
    tui_record_retime(&ex->run.rec, &ex->run.p, sim_tau(ex->run.s));
    char what[64];
    snprintf(what, sizeof what, "%s %.4g",
             ex->view.utf8 ? params_info((size_t)e->param)->symbol
                           : params_info((size_t)e->param)->ascii,
             e->value);
    tui_strip_begin(&ex->run.strip, sim_tau(ex->run.s), what);
    char v[64];
    params_format(&ex->run.p, e->param, v, sizeof v);
    tui_msg(&ex->view.msg, 0, 4, "playback %zu/%zu: τ = %.4f, %s = %.12s", ex->run.play_next,
            ex->run.playps.timeline.n, e->tau, params_info((size_t)e->param)->name, v);
    if (ex->run.play_next == ex->run.playps.timeline.n)
        ex->run.playing = 0;
}

void tui_act_pause(explorer *ex)
{
    if (!ex->view.ui.paused && ex->run.status) {
        /* Resume after a stop: try again from where it stopped. */
        int st = sim_set_params(ex->run.s, &ex->run.p);
        ex->run.midq = 0;
        if (st) {
            stopped(ex, st);
        } else {
            ex->run.status = 0;
            tui_msg_clear(&ex->view.msg);
        }
    }
    ex->run.goal = sim_tau(ex->run.s);
}

/* The record's observer, cut at the goal and at the frame's deadline: a step past either
 * asks the sim for a pause (sim.h), so no call outlives its frame, the run does not run
 * ahead of real time when a quantum is long (omega -> 0), and the next frame goes on exactly
 * there, to the same bits. */
typedef struct frame_obs {
    tui_record *rec;
    double goal, deadline;
} frame_obs;

static int frame_step(void *user, const sim *s, double t0, double t1)
{
    frame_obs *f = user;
    int r = tui_record_on_step(f->rec, s, t0, t1);
    if (r)
        return r;
    return t1 >= f->goal || tui_now() >= f->deadline ? SIM_STEP_PAUSE : 0;
}

/* One piece of the run until the deadline: a quantum of the stop grid or the rest of one cut
 * short before (or a playback step). Returns 0 (ex->run.midq says whether the quantum is done) or
 * the status that stopped the run. */
static int advance(explorer *ex, double goal, double deadline)
{
    frame_obs fo = {&ex->run.rec, goal, deadline};
    sim_observer obs = {&fo, frame_step, NULL};
    size_t before = ex->run.play_next;
    int st = ex->run.playing
                 ? timeline_play_step(&ex->run.playps.timeline, &ex->run.play_next, ex->run.s, &obs)
                 : sim_advance_quantum(ex->run.s, &obs);
    ex->run.midq = st == CAP_PAUSED;
    if (ex->run.playing && ex->run.play_next != before)
        played_change(ex);
    return st == CAP_PAUSED ? 0 : st;
}

int tui_act_finish_quantum(explorer *ex, double secs)
{
    double deadline = tui_now() + secs;
    while (ex->run.midq && !ex->run.status) {
        int st = advance(ex, HUGE_VAL, deadline);
        if (st) {
            stopped(ex, st);
            return -1;
        }
        if (ex->run.midq && tui_now() >= deadline)
            return -1;
    }
    return ex->run.status ? -1 : 0;
}

/*
 * Integrate toward ex->run.goal until the goal or the wall-time deadline, one quantum of the
 * sim's stop grid at a time (sim.h): the stops never depend on the frame times, so what was
 * recorded replays to the same bits off-screen (capsule replay). A quantum cut short at the
 * goal or the deadline goes on in the next frame as if it had not been cut; a change or a
 * save finishes it first, so they happen on the grid.
 */
void tui_act_integrate(explorer *ex, double deadline)
{
    while (!ex->run.status && sim_tau(ex->run.s) < ex->run.goal) {
        int st = advance(ex, ex->run.goal, deadline);
        if (st) {
            stopped(ex, st);
            return;
        }
        if (tui_now() >= deadline)
            break;
    }
}

/* w: save the run as a preset: the parameters at the last reset and every change since (a
 * timeline), to the current tau, with the state reached there so a replay can be checked. */
void tui_act_save(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    preset out;
    char err[600], path[4200];
    if (ex->run.midq)
        tui_act_finish_quantum(ex, 0.05);
    int approx = ex->run.midq || ex->run.off_grid;
    if (preset_capture(&out, &ex->run.recp, &ex->run.recp.p, NULL, u->pname) != 0) {
        tui_msg(&ex->view.msg, 1, 6, "cannot save: out of memory");
        return;
    }
    if (ex->run.opt.method)
        snprintf(out.method, sizeof out.method, "%s", ex->run.opt.method->name);
    out.tol = ex->run.opt.tol;
    out.dt = ex->run.opt.dt;
    out.tau_end = sim_tau(ex->run.s);
    out.periods = TUI_WIN; /* replay averages over the screen's window (whole periods) */
    out.has_final_state = 1;
    sim_state(ex->run.s, out.final_state);
    snprintf(out.description, sizeof out.description,
             "Recorded in the explorer from %.100s: %zu changes, to tau = %.6g (capsule replay "
             "plays it back).",
             ex->run.preset, out.timeline.n, out.tau_end);
    int e = preset_save(&out, u->pname, u->save_force, err, sizeof err);
    preset_free(&out);
    preset_save_path(u->pname, path, sizeof path);
    if (e == PRESET_EEXIST && access(path, F_OK) != 0) {
        /* not a file in the way: the name is a shipped preset's, which would hide the copy */
        tui_ui_ask_another_name(u);
        tui_msg(&ex->view.msg, 1, 12,
                "%s is a shipped preset: yours would never be found under that name; type "
                "another",
                u->pname);
        return;
    }
    if (e == PRESET_EEXIST) {
        tui_ui_ask_overwrite(u);
        tui_msg(&ex->view.msg, 0, 0, "%s exists: overwrite it? y / n", u->pname);
        return;
    }
    if (e != 0) {
        tui_msg(&ex->view.msg, 1, 8, "not saved: %s", err);
        return;
    }
    tui_msg(&ex->view.msg, 0, 10, "saved %s (%zu changes, τ %.2f) · capsule replay %s%s", path,
            ex->run.recp.timeline.n, sim_tau(ex->run.s), u->pname,
            ex->run.rec_stopped ? " (it stopped on the way: a replay stops there too)"
            : approx ? " (cut between stop-grid points: replays to rounding, not bit for bit)"
                     : "");
}

/* The step of parameter i: its panel row's, else a tenth of its magnitude. */
static double param_step(const explorer *ex, int i)
{
    for (int r = 0; r < ex->view.ui.nrows; r++)
        if (ex->view.ui.rows[r].param == i)
            return tui_ui_step(&ex->view.ui, r);
    double v = fabs(params_get(&ex->run.p, i));
    return v > 0 ? pow(10.0, floor(log10(v)) - 1) : 0.01;
}

/* The sweep form's defaults for parameter i (tui_form.h): the zoomed range of the sweep of i
 * on screen at the same number of values (so finer), else the preset's [sweep] for its
 * parameter, else the value +- 40 steps; clamped to the parameter's range. */
static void sweep_defaults(void *user, int i, tui_sweep_req *r)
{
    explorer *ex = user;
    const param_info *e = params_info((size_t)i);
    double v = params_get(&ex->run.p, i), step = param_step(ex, i);
    r->param = i;
    r->from = v - 40 * step;
    r->to = v + 40 * step;
    r->steps = 81;
    r->direction = SWEEP_UP;
    r->ic = SWEEP_FRESH;
    const tui_zoom *z = &ex->view.ui.zsweep;
    if (i == ex->jobs.ps_sweep_param) {
        r->from = ex->jobs.ps_sweep_from;
        r->to = ex->jobs.ps_sweep_to;
        if (ex->jobs.ps_sweep_steps >= 2)
            r->steps = ex->jobs.ps_sweep_steps;
        r->ic = ex->jobs.ps_sweep_ic;
        r->direction = ex->jobs.ps_sweep_dir ? ex->jobs.ps_sweep_dir : SWEEP_UP;
    }
    if (ex->jobs.sweep_live && ex->view.ui.sweeping && ex->jobs.sw.param == i) {
        r->steps = ex->jobs.sw.cfg.steps;
        r->direction = ex->jobs.sw.cfg.direction;
        r->ic = ex->jobs.sw.cfg.ic;
        r->from = ex->jobs.sw.from;
        r->to = ex->jobs.sw.to;
        if (z->on) {
            r->from = z->x0;
            r->to = z->x1;
        }
    }
    if (r->from < e->min || (e->min_open && r->from <= e->min))
        r->from = e->min_open ? e->min + step : e->min;
    if (r->to > e->max)
        r->to = e->max;
    /* four significant digits of the range are enough to type and read */
    double q = pow(10.0, floor(log10(fabs(r->to - r->from) > 0 ? fabs(r->to - r->from) : 1)) - 3);
    r->from = ceil(r->from / q - 1e-9) * q;
    r->to = floor(r->to / q + 1e-9) * q;
}

void tui_act_sweep_form(explorer *ex)
{
    int i = tui_ui_param(&ex->view.ui);
    if (i < 0 || params_info((size_t)i)->kind == PK_CHOICE)
        i = ex->jobs.ps_sweep_param >= 0 ? ex->jobs.ps_sweep_param : params_find("rho");
    if (ex->jobs.sweep_live && ex->view.ui.sweeping)
        i = ex->jobs.sw.param; /* b on a sweep: the same parameter, the range on screen */
    tui_sweep_req r;
    sweep_defaults(ex, i, &r);
    ex->view.ui.form.defaults = sweep_defaults;
    ex->view.ui.form.user = ex;
    tui_form_open(&ex->view.ui.form, &r);
}

/* TE_SWEEP: run the sweep the form asked for (ex->view.ui.sweep_req), replacing one. */
void tui_act_sweep(explorer *ex)
{
    tui_sweep *w = &ex->jobs.sw;
    const tui_sweep_req *q = &ex->view.ui.sweep_req;
    if (ex->jobs.sweep_live) {
        if (tui_sweep_free(w, 0.2) != 0) {
            tui_msg(&ex->view.msg, 1, 5, "the last sweep is still finishing a value; try again");
            return;
        }
        ex->jobs.sweep_live = 0;
    }
    const param_info *e = params_info((size_t)q->param);
    int per = ex->jobs.sweep_periods < 100
                  ? (ex->jobs.sweep_periods > 0 ? ex->jobs.sweep_periods : 1)
                  : 100;
    sweep_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.param = q->param;
    cfg.from = q->from;
    cfg.to = q->to;
    cfg.steps = q->steps;
    cfg.ic = q->ic;
    cfg.direction = q->direction;
    cfg.threads = ex->jobs.sweep_threads;
    analysis_config_default(&cfg.run);
    cfg.run.transient = ex->jobs.sweep_transient;
    cfg.run.periods = ex->jobs.sweep_periods;
    cfg.run.samples = 0;
    cfg.run.opt = ex->run.opt;
    ex->view.rsy.valid = 0;
    tui_zoom_fit(&ex->view.ui.zsweep);
    ex->view.ui.zsweep.cursor = 0;
    int st = tui_sweep_start(w, &ex->run.p, &cfg, per);
    if (st == TUI_SWEEP_ENOMEM) {
        tui_msg(&ex->view.msg, 1, 5, "out of memory for the sweep");
        ex->view.ui.sweeping = 0;
        return;
    }
    ex->jobs.sweep_live = 1;
    if (st == TUI_SWEEP_ETHREAD) {
        tui_msg(&ex->view.msg, 1, 5, "could not start the sweep thread");
        return;
    }
    static const char *const dirs[] = {"", "up", "down", "up and down"};
    tui_msg(&ex->view.msg, 0, 6,
            "sweeping %s from %g to %g: %d values %s, %s, %d + %d periods each", e->name, q->from,
            q->to, q->steps, dirs[q->direction & 3],
            q->ic == SWEEP_FOLLOW ? "following the attractor" : "each from the initial state",
            ex->jobs.sweep_transient, ex->jobs.sweep_periods);
}

void tui_act_cancel_sweep(explorer *ex)
{
    if (ex->jobs.sweep_live && !atomic_load(&ex->jobs.sw.job.finished)) {
        if (tui_sweep_stop(&ex->jobs.sw, 0.05) == 0)
            tui_msg(&ex->view.msg, 0, 4, "sweep cancelled after %d of %d values", ex->jobs.sw.ndone,
                    ex->jobs.sw.npts);
        else
            tui_msg(&ex->view.msg, 0, 4,
                    "sweep cancelled: %d of %d values; the ones in progress end "
                    "in the background",
                    ex->jobs.sw.ndone, ex->jobs.sw.npts);
    }
}

int tui_act_export(explorer *ex)
{
    size_t ntime = tui_record_trail(&ex->run.rec, TIME_PERS);
    size_t npc = tui_record_npc(&ex->run.rec, NPC_SHOWN);
    size_t nsw = 0;
    tui_sweep *w = &ex->jobs.sw;
    int sweep = ex->view.ui.sweeping && ex->jobs.sweep_live;
    if (sweep) {
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            nsw += (size_t)(w->count[i] > 0 ? w->count[i] : 0);
        pthread_mutex_unlock(&w->mx);
    }
    size_t nav = sweep ? 2 * (size_t)w->npts : 0, jav = 0; /* with a break between attractors */
    tui_sample *tt = malloc((ntime ? ntime : 1) * sizeof *tt);
    double(*pc)[4] = malloc((npc ? npc : 1) * sizeof *pc);
    double *sx = malloc((nsw ? nsw : 1) * sizeof *sx), *sy = malloc((nsw ? nsw : 1) * sizeof *sy);
    double *av = malloc((nav ? nav : 1) * sizeof *av), *avv = malloc((nav ? nav : 1) * sizeof *avv);
    signed char *sd = malloc(nsw ? nsw : 1), *ad = malloc(nav ? nav : 1);
    int rc = -1;
    if (!tt || !pc || !sx || !sy || !av || !avv || !sd || !ad) {
        tui_msg(&ex->view.msg, 1, 6, "export: out of memory");
        goto out;
    }
    for (size_t k = 0; k < ntime; k++)
        tt[k] = *tui_record_sample(&ex->run.rec, ntime - 1 - k);
    for (size_t k = 0; k < npc; k++)
        memcpy(pc[k], tui_record_pc(&ex->run.rec, k), sizeof pc[0]);
    if (sweep) {
        size_t j = 0;
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            for (int k = 0; k < w->count[i] && j < nsw; k++, j++) {
                sx[j] = w->value[i];
                sy[j] = w->theta[i * w->per + k];
                sd[j] = w->dir[i];
            }
        for (int i = 0, last = -1; i < w->npts && jav + 1 < nav; i++)
            if (isfinite(w->avg[i])) {
                /* no line from one attractor to another, nor from a value without one: a break
                 * (NAN) between them */
                if (last >= 0 && w->dir[last] == w->dir[i] &&
                    (!w->attr[i][0] || strcmp(w->attr[last], w->attr[i]))) {
                    avv[jav] = NAN;
                    ad[jav] = w->dir[i];
                    av[jav++] = NAN;
                }
                last = i;
                avv[jav] = w->value[i];
                ad[jav] = w->dir[i];
                av[jav++] = w->avg[i];
            }
        pthread_mutex_unlock(&w->mx);
        nsw = j;
    }
    tui_stats st;
    tui_record_stats(&ex->run.rec, &st);
    char stat[512];
    tui_status_text(ex, &st, 400, stat, sizeof stat);
    const char *sym = sweep ? params_info((size_t)w->param)->symbol : NULL;
    tui_view v = {0};
    v.p = &ex->run.p;
    v.preset = ex->run.preset;
    v.trail = tt;
    v.ntrail = ntime;
    v.pc = (const double(*)[4])pc;
    v.npc = npc;
    v.plot = ex->view.ui.plot;
    v.timeplot = ex->view.ui.timeplot == 1;
    v.tau = sim_tau(ex->run.s);
    v.periods = TIME_PERS;
    v.method = ex->run.method;
    v.stats = stat;
    v.sweep_x = sx;
    v.sweep_y = sy;
    v.sweep_d = sd;
    v.nsweep = nsw;
    v.sweep_label = sym;
    v.sweep_v = avv;
    v.sweep_avg = av;
    v.sweep_avg_d = ad;
    v.nsweep_avg = jav;
    /* the last change, when the exported trail reaches back before it */
    v.change_tau = NAN;
    const tui_segment *g = ex->run.strip.n ? &ex->run.strip.seg[ex->run.strip.n - 1] : NULL;
    if (g && g->tau > 0 && ntime > 0 && tt[0].tau < g->tau) {
        v.change_tau = g->tau;
        v.change_label = g->what;
    }
    /* what the screen shows of the upper plot: the zoomed window */
    const tui_zoom *z = sweep ? &ex->view.ui.zsweep : &ex->view.ui.zphase;
    v.xlim[0] = v.xlim[1] = v.ylim[0] = v.ylim[1] = NAN;
    if (z->on) {
        v.xlim[0] = z->x0;
        v.xlim[1] = z->x1;
        if (!z->x_only) {
            v.ylim[0] = z->y0;
            v.ylim[1] = z->y1;
        }
    }
    char path[256], err[256];
    for (int k = 1; k < 1000; k++) {
        snprintf(path, sizeof path, "capsule-%s%s-tau%.0f%s%.0d.png", ex->run.preset,
                 sweep ? "-sweep" : "", sim_tau(ex->run.s), k > 1 ? "-" : "", k > 1 ? k : 0);
        if (access(path, F_OK) != 0)
            break;
    }
    rc = tui_export_png(&v, path, err, sizeof err);
    ex->view.exported = 1;
    if (rc == 0) {
        char cwd[4096];
        tui_msg(&ex->view.msg, 0, 10, "exported %s/%s", getcwd(cwd, sizeof cwd) ? cwd : ".", path);
    } else {
        tui_msg(&ex->view.msg, 1, 10, "export failed: %s", err);
    }
out:
    free(tt);
    free(pc);
    free(sx);
    free(sy);
    free(av);
    free(avv);
    free(sd);
    free(ad);
    return rc;
}
