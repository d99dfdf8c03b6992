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
#include "tui_ui.h"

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
    tui_strobe_new_run(&ex->jobs.strobe);
    ex->run.step_to = 0;
    /* the speed is measured from here: tau went back (no "(-20x)") */
    ex->run.t_meas = tui_now();
    ex->run.tau_meas = sim_tau(ex->run.s);
    ex->run.frames_meas = 0;
    ex->run.speed_now = tui_speed_factor(ex->view.ui.speed);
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
    int n = u->nchg;
    /* nu_p and nu_m (mu_p and mu_m) set alike: a change of nu (mu), as the user made it */
    if (n == 2 && u->chg[0].value == u->chg[1].value) {
        const char *a = e->name, *b = params_info((size_t)u->chg[1].param)->name;
        const char *both = !strcmp(a, "nu_p") && !strcmp(b, "nu_m")   ? "nu"
                           : !strcmp(a, "mu_p") && !strcmp(b, "mu_m") ? "mu"
                                                                      : NULL;
        if (both) {
            e = params_info((size_t)params_find(both));
            n = 1;
        }
    }
    char v[32];
    if (e->kind == PK_CHOICE)
        params_format(&ex->run.p, u->chg[0].param, v, sizeof v);
    else
        tui_fmt_compact(v, sizeof v, u->chg[0].value);
    snprintf(out, len, "%s %s%s", ex->view.utf8 ? e->symbol : e->ascii, v, n > 1 ? " …" : "");
}

int tui_act_refuse_work(explorer *ex, const capsule_params *before)
{
    char msg[512];
    if (tui_opts_run_work(&ex->run.opts, &ex->run.p, msg, sizeof msg) == 0)
        return 0;
    tui_hist_pop(&ex->view.ui.hist, &ex->run.p);
    ex->run.p = *before;
    ex->view.ui.nchg = 0;
    tui_msg(&ex->view.msg, 1, 12, "%s", msg);
    return 1;
}

void tui_act_params_changed(explorer *ex)
{
    /* what capsule run would refuse (nu = 1e6, omega = 1e-9) is refused with its sentence */
    if (tui_act_refuse_work(ex, sim_params(ex->run.s)))
        return;
    ex->run.changed = memcmp(&ex->run.p, &ex->view.ui.origin, sizeof ex->run.p) != 0;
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
    ex->run.changed = memcmp(&ex->run.p, &ex->view.ui.origin, sizeof ex->run.p) != 0;
    timeline_add(&ex->run.recp.timeline, e->tau, e->param, e->value);
    tui_record_retime(&ex->run.rec, &ex->run.p, sim_tau(ex->run.s));
    char what[64], num[32];
    snprintf(what, sizeof what, "%s %s",
             ex->view.utf8 ? params_info((size_t)e->param)->symbol
                           : params_info((size_t)e->param)->ascii,
             tui_fmt_compact(num, sizeof num, e->value));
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
    /* the sweep made here (else the source preset's) goes with it, as [sweep] (issue 23.6) */
    const tui_sweep_req *q = &ex->jobs.last_req;
    if (ex->jobs.have_req || ex->jobs.ps_sweep_param >= 0) {
        out.has_sweep = 1;
        snprintf(
            out.sweep_param, sizeof out.sweep_param, "%s",
            params_info((size_t)(ex->jobs.have_req ? q->param : ex->jobs.ps_sweep_param))->name);
        out.sweep_from = ex->jobs.have_req ? q->from : ex->jobs.ps_sweep_from;
        out.sweep_to = ex->jobs.have_req ? q->to : ex->jobs.ps_sweep_to;
        out.sweep_steps = ex->jobs.have_req ? q->steps : ex->jobs.ps_sweep_steps;
        out.sweep_ic = ex->jobs.have_req ? q->ic : ex->jobs.ps_sweep_ic;
        out.sweep_direction = ex->jobs.have_req ? q->direction : ex->jobs.ps_sweep_dir;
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

void tui_act_step(explorer *ex)
{
    double T = ex->run.rec.T, tau = sim_tau(ex->run.s);
    ex->run.step_to = (floor(tau / T + 1e-9) + 1) * T; /* the next tau = nT */
    if (ex->run.status)
        ex->run.step_to = 0;
}

void tui_act_settings_now(const explorer *ex, tui_settings *s)
{
    const run_config *rc = &ex->run.opts.rc;
    s->method = ex->run.opt.method ? ex->run.opt.method : &stepper_dop853;
    s->tol = ex->run.opt.tol;
    s->dt = s->method->adaptive ? 0 : ex->run.opt.dt;
    s->transient = ex->run.opts.given & CLI_GIVEN_TRANSIENT ? rc->transient : -1;
    s->periods = rc->periods;
}

void tui_act_method_label(explorer *ex)
{
    const sim_options *o = &ex->run.opt;
    if (o->method && o->method->adaptive)
        snprintf(ex->run.method, sizeof ex->run.method, "%s %.0e", o->method->name,
                 o->tol > 0 ? o->tol : 1e-10);
    else if (o->method)
        snprintf(ex->run.method, sizeof ex->run.method, "%s dt %.2g", o->method->name,
                 o->dt > 0 ? o->dt : params_period(&ex->run.p) / 1000);
}

void tui_act_settings(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    tui_settings now;
    tui_act_settings_now(ex, &now);
    if (!u->setf.open && u->set_req.method == NULL) {
        tui_setform_open(&u->setf, &now);
        return;
    }
    if (u->setf.open)
        return;
    tui_settings q = u->set_req;
    u->set_req.method = NULL;
    sim_options o = ex->run.opt;
    o.method = q.method;
    if (q.method->adaptive)
        o.tol = q.tol;
    else
        o.dt = q.dt;
    tui_opts *opts = &ex->run.opts;
    /* what was set counts as given on the command line (sweeps take it too) */
    if (q.method != now.method)
        opts->given |= CLI_GIVEN_METHOD;
    if (q.method->adaptive && q.tol != now.tol)
        opts->given |= CLI_GIVEN_TOL;
    if (!q.method->adaptive && q.dt != now.dt)
        opts->given |= CLI_GIVEN_DT;
    if (q.transient >= 0) {
        opts->given |= CLI_GIVEN_TRANSIENT;
        opts->rc.transient = q.transient;
    } else {
        opts->given &= ~(unsigned)CLI_GIVEN_TRANSIENT;
    }
    opts->rc.periods = q.periods;
    int changed =
        o.method != ex->run.opt.method || o.tol != ex->run.opt.tol || o.dt != ex->run.opt.dt;
    opts->rc.opt = o;
    if (changed) {
        if (sim_set_options(ex->run.s, &o) != CAP_OK) {
            tui_msg(&ex->view.msg, 1, 6, "these settings cannot run: %s %g", o.method->name, o.tol);
            return;
        }
        ex->run.opt = o;
        ex->run.rec.conv_tol = 10 * (o.tol > 0 ? o.tol : 1e-11);
        tui_act_method_label(ex);
        tui_act_reset(ex); /* a recording of one integration, so that w replays it */
    }
    ex->run.rec.settle_min = opts->rc.transient > 0 ? opts->rc.transient : 100;
    run_config sr;
    tui_opts_sweep_rc(opts, &sr);
    char tr[64];
    if (sr.converge)
        snprintf(tr, sizeof tr, "until converged to %g", sr.conv_tol);
    else
        snprintf(tr, sizeof tr, "%d periods", sr.transient);
    tui_msg(&ex->view.msg, 0, 8, "settings: %s%s; sweeps: transient %s + %d periods at tol %g",
            ex->run.method, changed ? " (the run starts again)" : "", tr, sr.periods, sr.opt.tol);
}
