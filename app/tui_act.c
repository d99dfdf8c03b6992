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
    ex->status = st;
    ex->status_tau = sim_status_tau(ex->s);
    ex->ui.paused = 1;
    /* the reason first and short, so it fits 80 columns */
    const char *why = st == CAP_LIFTOFF     ? "lift-off (N <= 0)"
                      : st == CAP_DELTA     ? "slip determinant Delta <= 0"
                      : st == CAP_NONFINITE ? "diverged (non-finite state)"
                      : st == CAP_STEPSIZE  ? "step size underflow"
                                            : cap_status_str(st);
    tui_msg(&ex->msg, 1, 0, "stopped at τ = %.2f: %s · change a value, then space · r resets",
            ex->status_tau, why);
}

void tui_act_reset(explorer *ex)
{
    if (ex->playing) {
        ex->playing = 0;
        tui_msg(&ex->msg, 0, 5, "playback ended by the reset; changes are recorded from here");
    }
    /* the recording starts again from the parameters of this reset */
    ex->recp.p = ex->p;
    timeline_free(&ex->recp.timeline);
    sim_set_params(ex->s, &ex->p);
    sim_reset(ex->s);
    double y[4];
    sim_state(ex->s, y);
    tui_record_reset(&ex->rec, &ex->p, sim_tau(ex->s), y, sim_phase(ex->s));
    ex->goal = 0;
    ex->rx.valid = ex->ry.valid = ex->rtx.valid = ex->rty.valid = 0;
    ex->status = sim_status(ex->s);
    if (ex->status)
        stopped(ex, ex->status);
}

void tui_act_params_changed(explorer *ex)
{
    ex->changed = 1;
    if (ex->playing) {
        ex->playing = 0;
        tui_msg(&ex->msg, 0, 5, "playback ended: you changed a parameter (changes are recorded)");
    }
    /* record the change at the grid point the run stands on (sim.h), as replay applies it */
    if (ex->ui.last_param >= 0 &&
        timeline_add(&ex->recp.timeline, sim_tau(ex->s), ex->ui.last_param, ex->ui.last_value))
        tui_msg(&ex->msg, 1, 5, "out of memory: this change is not recorded");
    int st = sim_set_params(ex->s, &ex->p);
    tui_record_retime(&ex->rec, &ex->p, sim_tau(ex->s));
    ex->goal = sim_tau(ex->s);
    if (st) {
        stopped(ex, st);
    } else if (ex->status) {
        ex->status = 0;
        tui_msg(&ex->msg, 0, 4, "parameter changed; space resumes from τ = %.4f", sim_tau(ex->s));
    }
    int i = tui_ui_param(&ex->ui);
    if (i >= 0 && params_info((size_t)i)->kind == PK_INITIAL)
        tui_msg(&ex->msg, 0, 5, "%s is part of the initial state: it takes effect on r (reset)",
                params_info((size_t)i)->name);
}

/* A change of the timeline being played back has just been applied to the sim. */
static void played_change(explorer *ex)
{
    const timeline_entry *e = &ex->playps.timeline.entries[ex->play_next - 1];
    ex->p = *sim_params(ex->s);
    ex->changed = 1;
    timeline_add(&ex->recp.timeline, e->tau, e->param, e->value);
    tui_record_retime(&ex->rec, &ex->p, sim_tau(ex->s));
    char v[64];
    params_format(&ex->p, e->param, v, sizeof v);
    tui_msg(&ex->msg, 0, 4, "playback %zu/%zu: τ = %.4f, %s = %.12s", ex->play_next,
            ex->playps.timeline.n, e->tau, params_info((size_t)e->param)->name, v);
    if (ex->play_next == ex->playps.timeline.n)
        ex->playing = 0;
}

void tui_act_pause(explorer *ex)
{
    if (!ex->ui.paused && ex->status) {
        /* Resume after a stop: try again from where it stopped. */
        int st = sim_set_params(ex->s, &ex->p);
        if (st) {
            stopped(ex, st);
        } else {
            ex->status = 0;
            tui_msg_clear(&ex->msg);
        }
    }
    ex->goal = sim_tau(ex->s);
}

/*
 * Integrate toward ex->goal until the goal or the wall-time deadline, one quantum of the
 * sim's stop grid at a time (sim.h): the stops never depend on the frame times, so what was
 * recorded replays to the same bits off-screen (capsule replay). The run may end up to one
 * quantum (T/16) ahead of the goal.
 */
void tui_act_integrate(explorer *ex, double deadline)
{
    sim_observer obs = {&ex->rec, tui_record_on_step, NULL};
    while (sim_tau(ex->s) < ex->goal) {
        size_t before = ex->play_next;
        int st = ex->playing ? timeline_play_step(&ex->playps.timeline, &ex->play_next, ex->s, &obs)
                             : sim_advance_quantum(ex->s, &obs);
        if (ex->playing && ex->play_next != before)
            played_change(ex);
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
    tui_ui *u = &ex->ui;
    preset out;
    char err[600], path[4200];
    if (preset_capture(&out, &ex->recp, &ex->recp.p, NULL, u->pname) != 0) {
        tui_msg(&ex->msg, 1, 6, "cannot save: out of memory");
        return;
    }
    if (ex->opt.method)
        snprintf(out.method, sizeof out.method, "%s", ex->opt.method->name);
    out.tol = ex->opt.tol;
    out.dt = ex->opt.dt;
    out.tau_end = sim_tau(ex->s);
    out.has_final_state = 1;
    sim_state(ex->s, out.final_state);
    snprintf(out.description, sizeof out.description,
             "Recorded in the explorer from %.100s: %zu changes, to tau = %.6g (capsule replay "
             "plays it back).",
             ex->preset, out.timeline.n, out.tau_end);
    int e = preset_save(&out, u->pname, u->save_force, err, sizeof err);
    preset_free(&out);
    if (e == PRESET_EEXIST) {
        tui_ui_ask_overwrite(u);
        tui_msg(&ex->msg, 0, 0, "%s exists: overwrite it? y / n", u->pname);
        return;
    }
    if (e != 0) {
        tui_msg(&ex->msg, 1, 8, "not saved: %s", err);
        return;
    }
    preset_save_path(u->pname, path, sizeof path);
    tui_msg(&ex->msg, 0, 10, "saved %s (%zu changes, τ %.2f) · capsule replay %s", path,
            ex->recp.timeline.n, sim_tau(ex->s), u->pname);
}

/* b: the selected parameter over its value +- 40 steps (the preset's own range for the
 * preset's sweep parameter), clamped to the parameter's range, one value per dot column. */
void tui_act_sweep(explorer *ex)
{
    tui_sweep *w = &ex->sw;
    if (ex->sweep_live) {
        tui_sweep_free(w);
        ex->sweep_live = 0;
    }
    int i = tui_ui_param(&ex->ui);
    const param_info *e = params_info((size_t)i);
    double v = params_get(&ex->p, i), step = tui_ui_step(&ex->ui, ex->ui.sel);
    double from = v - 40 * step, to = v + 40 * step;
    int from_preset = i == ex->ps_sweep_param;
    if (from_preset) {
        from = ex->ps_sweep_from;
        to = ex->ps_sweep_to;
    }
    if (from < e->min || (e->min_open && from <= e->min))
        from = e->min_open ? e->min + step : e->min;
    if (to > e->max)
        to = e->max;
    if (!(to > from)) {
        tui_msg(&ex->msg, 1, 5, "cannot sweep %s around %g with step %g", e->name, v, step);
        ex->ui.sweeping = 0;
        return;
    }
    int npts = 2 * (ex->L.plot.w - 8);
    if (npts > 160)
        npts = 160;
    if (npts < 20)
        npts = 20;
    int per = ex->sweep_periods < 100 ? (ex->sweep_periods > 0 ? ex->sweep_periods : 1) : 100;
    sweep_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.param = i;
    cfg.from = from;
    cfg.to = to;
    cfg.steps = npts;
    cfg.ic = from_preset ? ex->ps_sweep_ic : SWEEP_FRESH;
    cfg.direction = SWEEP_UP;
    cfg.threads = ex->sweep_threads;
    analysis_config_default(&cfg.run);
    cfg.run.transient = ex->sweep_transient;
    cfg.run.periods = ex->sweep_periods;
    cfg.run.samples = 0;
    cfg.run.opt = ex->opt;
    ex->rsy.valid = 0;
    int st = tui_sweep_start(w, &ex->p, &cfg, per);
    if (st == TUI_SWEEP_ENOMEM) {
        tui_msg(&ex->msg, 1, 5, "out of memory for the sweep");
        ex->ui.sweeping = 0;
        return;
    }
    ex->sweep_live = 1;
    if (st == TUI_SWEEP_ETHREAD) {
        tui_msg(&ex->msg, 1, 5, "could not start the sweep thread");
        return;
    }
    tui_msg(&ex->msg, 0, 5, "sweeping %s from %g to %g (%d values, %d + %d periods each%s)",
            e->name, from, to, npts, ex->sweep_transient, ex->sweep_periods,
            from_preset ? "; the preset's range" : "");
}

void tui_act_cancel_sweep(explorer *ex)
{
    if (ex->sweep_live && !atomic_load(&ex->sw.finished)) {
        tui_sweep_stop(&ex->sw);
        tui_msg(&ex->msg, 0, 4, "sweep cancelled after %d of %d values", ex->sw.ndone, ex->sw.npts);
    }
}

int tui_act_export(explorer *ex)
{
    size_t ntime = tui_record_trail(&ex->rec, TIME_PERS);
    size_t npc = tui_record_npc(&ex->rec, NPC_SHOWN);
    size_t nsw = 0;
    tui_sweep *w = &ex->sw;
    int sweep = ex->ui.sweeping && ex->sweep_live;
    if (sweep) {
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            nsw += (size_t)(w->count[i] > 0 ? w->count[i] : 0);
        pthread_mutex_unlock(&w->mx);
    }
    tui_sample *tt = malloc((ntime ? ntime : 1) * sizeof *tt);
    double(*pc)[4] = malloc((npc ? npc : 1) * sizeof *pc);
    double *sx = malloc((nsw ? nsw : 1) * sizeof *sx), *sy = malloc((nsw ? nsw : 1) * sizeof *sy);
    size_t nav = sweep ? (size_t)w->npts : 0, jav = 0;
    double *av = malloc((nav ? nav : 1) * sizeof *av), *avv = malloc((nav ? nav : 1) * sizeof *avv);
    if (!tt || !pc || !sx || !sy || !av || !avv) {
        free(tt);
        free(pc);
        free(sx);
        free(sy);
        free(av);
        free(avv);
        tui_msg(&ex->msg, 1, 6, "export: out of memory");
        return -1;
    }
    for (size_t k = 0; k < ntime; k++)
        tt[k] = *tui_record_sample(&ex->rec, ntime - 1 - k);
    for (size_t k = 0; k < npc; k++)
        memcpy(pc[k], tui_record_pc(&ex->rec, k), sizeof pc[0]);
    if (sweep) {
        size_t j = 0;
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            for (int k = 0; k < w->count[i] && j < nsw; k++, j++) {
                sx[j] = w->value[i];
                sy[j] = w->theta[i * w->per + k];
            }
        for (int i = 0; i < w->npts && jav < nav; i++)
            if (isfinite(w->avg[i])) {
                avv[jav] = w->value[i];
                av[jav++] = w->avg[i];
            }
        pthread_mutex_unlock(&w->mx);
        nsw = j;
    }
    tui_stats st;
    tui_record_stats(&ex->rec, &st);
    char stat[512];
    tui_status_text(ex, &st, 400, stat, sizeof stat);
    const char *sym = sweep ? params_info((size_t)w->param)->symbol : NULL;
    tui_view v = {0};
    v.p = &ex->p;
    v.preset = ex->preset;
    v.trail = tt;
    v.ntrail = ntime;
    v.pc = (const double(*)[4])pc;
    v.npc = npc;
    v.plot = ex->ui.plot;
    v.timeplot = ex->ui.timeplot;
    v.tau = sim_tau(ex->s);
    v.periods = TIME_PERS;
    v.method = ex->method;
    v.stats = stat;
    v.sweep_x = sx;
    v.sweep_y = sy;
    v.nsweep = nsw;
    v.sweep_label = sym;
    v.sweep_v = avv;
    v.sweep_avg = av;
    v.nsweep_avg = jav;
    char path[256], err[256];
    for (int k = 1; k < 1000; k++) {
        snprintf(path, sizeof path, "capsule-%s%s-tau%.0f%s%.0d.png", ex->preset,
                 sweep ? "-sweep" : "", sim_tau(ex->s), k > 1 ? "-" : "", k > 1 ? k : 0);
        if (access(path, F_OK) != 0)
            break;
    }
    int rc = tui_export_png(&v, path, err, sizeof err);
    ex->exported = 1;
    if (rc == 0) {
        char cwd[4096];
        tui_msg(&ex->msg, 0, 10, "exported %s/%s", getcwd(cwd, sizeof cwd) ? cwd : ".", path);
    } else {
        tui_msg(&ex->msg, 1, 10, "export failed: %s", err);
    }
    free(tt);
    free(pc);
    free(sx);
    free(sy);
    free(av);
    free(avv);
    return rc;
}
