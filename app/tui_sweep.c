/*
 * The explorer's live bifurcation sweep (`b`): sweep_run on a background thread over the
 * selected parameter; its progress callback copies each finished point (the value and theta at
 * the recorded tau = nT) into arrays the drawing reads under the same mutex, and returns the
 * cancel flag, so Esc stops the sweep after the points in progress.
 */
#include "cli.h"
#include "status.h"
#include "tui_app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- live sweep ---- */

static int sweep_cb(void *user, const sweep_result *r, size_t index, size_t done, size_t total)
{
    live_sweep *w = user;
    (void)done;
    (void)total;
    const sweep_point *pt = &r->pts[index];
    pthread_mutex_lock(&w->mx);
    if ((int)index < w->npts) {
        w->value[index] = pt->value;
        w->avg[index] = pt->status ? NAN : pt->avg_progression;
        if (pt->status) {
            w->count[index] = 0;
            w->nfailed++;
        } else {
            int n = pt->npoincare < w->per ? pt->npoincare : w->per;
            for (int k = 0; k < n; k++)
                w->theta[(int)index * w->per + k] = pt->theta_poincare[k];
            w->count[index] = n;
        }
        w->ndone++;
    }
    pthread_mutex_unlock(&w->mx);
    return atomic_load(&w->cancel);
}

static void *sweep_thread(void *arg)
{
    live_sweep *w = arg;
    sweep_result res;
    memset(&res, 0, sizeof res);
    sweep_run(&w->base, &w->cfg, &res, sweep_cb, w);
    sweep_result_free(&res);
    w->t_end = tui_now();
    atomic_store(&w->finished, 1);
    return NULL;
}

void tui_sweep_stop(live_sweep *w)
{
    if (!w->started)
        return;
    atomic_store(&w->cancel, 1);
    pthread_join(w->th, NULL);
    w->started = 0;
}

void tui_sweep_free(live_sweep *w)
{
    tui_sweep_stop(w);
    free(w->value);
    free(w->theta);
    free(w->count);
    free(w->avg);
    w->value = w->theta = w->avg = NULL;
    w->count = NULL;
}

void tui_sweep_start(explorer *ex)
{
    live_sweep *w = &ex->sw;
    if (ex->sweep_live) {
        tui_sweep_free(w);
        pthread_mutex_destroy(&w->mx);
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
        tui_msg(ex, 1, 5, "cannot sweep %s around %g with step %g", e->name, v, step);
        ex->ui.sweeping = 0;
        return;
    }
    memset(w, 0, sizeof *w);
    w->npts = 2 * (ex->L.plot.w - 8);
    if (w->npts > 160)
        w->npts = 160;
    if (w->npts < 20)
        w->npts = 20;
    w->per = ex->sweep_periods < 100 ? (ex->sweep_periods > 0 ? ex->sweep_periods : 1) : 100;
    w->param = i;
    w->from = from;
    w->to = to;
    w->base = ex->p;
    w->value = calloc((size_t)w->npts, sizeof *w->value);
    w->theta = calloc((size_t)w->npts * (size_t)w->per, sizeof *w->theta);
    w->count = calloc((size_t)w->npts, sizeof *w->count);
    w->avg = malloc((size_t)w->npts * sizeof *w->avg);
    for (int k = 0; w->avg && k < w->npts; k++)
        w->avg[k] = NAN;
    pthread_mutex_init(&w->mx, NULL);
    ex->sweep_live = 1;
    if (!w->value || !w->theta || !w->count || !w->avg) {
        tui_msg(ex, 1, 5, "out of memory for the sweep");
        atomic_store(&w->finished, 1);
        return;
    }
    w->cfg.param = i;
    w->cfg.from = from;
    w->cfg.to = to;
    w->cfg.steps = w->npts;
    w->cfg.ic = from_preset ? ex->ps_sweep_ic : SWEEP_FRESH;
    w->cfg.direction = SWEEP_UP;
    int cores = cli_cores();
    w->cfg.threads = cores > 1 ? cores - 1 : 1;
    run_config_default(&w->cfg.run);
    w->cfg.run.transient = ex->sweep_transient;
    w->cfg.run.periods = ex->sweep_periods;
    w->cfg.run.samples = 0;
    w->cfg.run.opt = ex->opt;
    w->t_start = tui_now();
    ex->rsy.valid = 0;
    if (pthread_create(&w->th, NULL, sweep_thread, w) != 0) {
        tui_msg(ex, 1, 5, "could not start the sweep thread");
        atomic_store(&w->finished, 1);
        return;
    }
    w->started = 1;
    tui_msg(ex, 0, 5, "sweeping %s from %g to %g (%d values, %d + %d periods each%s)", e->name,
            from, to, w->npts, ex->sweep_transient, ex->sweep_periods,
            from_preset ? "; the preset's range" : "");
}
