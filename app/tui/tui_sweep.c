/*
 * The explorer's live bifurcation sweep (tui_sweep.h): sweep_run on a background thread; its
 * progress callback copies each finished point (the value and theta at the recorded tau = nT)
 * into arrays the drawing reads under the same mutex, with whether the point's periodic orbit
 * is stable (every |multiplier| < 1, from the sweep's attractor column), and returns the cancel
 * flag, also on the runner's ticks, so Esc stops the sweep within a step of the points in
 * progress.
 */
#include "tui_sweep.h"
#include "tui_clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int sweep_cb(void *user, size_t index, size_t done, size_t total)
{
    tui_sweep *w = user;
    (void)done;
    (void)total;
    if (index == RUNNER_NONE) /* a tick while points run */
        return atomic_load(&w->job.cancel);
    const sweep_point *pt = &w->res->pts[index];
    pthread_mutex_lock(&w->mx);
    if ((int)index < w->npts) {
        w->value[index] = pt->value;
        w->dir[index] = (signed char)(pt->dir < 0 ? -1 : 1);
        /* its orbit's multipliers (Newton's method on the map, core/attractor.h) */
        w->stable[index] = (signed char)(pt->attractor.cls != ATTR_PERIODIC ? -1
                                         : pt->attractor.stable             ? 1
                                                                            : 0);
        snprintf(w->attr[index], ATTRACTOR_ID_LEN, "%s", pt->attractor.id);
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
    return atomic_load(&w->job.cancel);
}

static void *sweep_thread(void *arg)
{
    tui_sweep *w = arg;
    sweep_result res;
    memset(&res, 0, sizeof res);
    w->res = &res;
    sweep_run(&w->base, &w->cfg, &res, sweep_cb, w);
    w->res = NULL;
    sweep_result_free(&res);
    w->t_end = tui_now();
    tui_job_finish(&w->job);
    return NULL;
}

static void free_arrays(tui_sweep *w)
{
    free(w->value);
    free(w->theta);
    free(w->count);
    free(w->avg);
    free(w->dir);
    free(w->stable);
    free(w->attr);
    w->attr = NULL;
    w->value = w->theta = w->avg = NULL;
    w->count = NULL;
    w->dir = w->stable = NULL;
}

int tui_sweep_start(tui_sweep *w, const capsule_params *base, const sweep_config *cfg, int per)
{
    memset(w, 0, sizeof *w);
    w->npts = cfg->steps * (cfg->direction == SWEEP_BOTH ? 2 : 1);
    w->per = per;
    w->param = cfg->param;
    w->from = cfg->from;
    w->to = cfg->to;
    w->base = *base;
    w->cfg = *cfg;
    w->cfg.attractors = 1; /* each point's orbit and multipliers: stable or not */
    w->value = calloc((size_t)w->npts, sizeof *w->value);
    w->theta = calloc((size_t)w->npts * (size_t)w->per, sizeof *w->theta);
    w->count = calloc((size_t)w->npts, sizeof *w->count);
    w->avg = malloc((size_t)w->npts * sizeof *w->avg);
    w->dir = calloc((size_t)w->npts, 1);
    w->stable = malloc((size_t)w->npts);
    w->attr = calloc((size_t)w->npts, sizeof *w->attr);
    if (!w->value || !w->theta || !w->count || !w->avg || !w->dir || !w->stable || !w->attr) {
        free_arrays(w);
        return TUI_SWEEP_ENOMEM;
    }
    for (int k = 0; k < w->npts; k++) {
        w->avg[k] = NAN;
        w->count[k] = -1;
        w->stable[k] = -1;
    }
    pthread_mutex_init(&w->mx, NULL);
    w->t_start = tui_now();
    tui_job_init(&w->job);
    if (tui_job_start(&w->job, sweep_thread, w) != 0)
        return TUI_SWEEP_ETHREAD;
    return 0;
}

int tui_sweep_reap(tui_sweep *w)
{
    return tui_job_reap(&w->job);
}

int tui_sweep_stop(tui_sweep *w, double secs)
{
    return tui_job_stop(&w->job, secs);
}

int tui_sweep_free(tui_sweep *w, double secs)
{
    if (tui_sweep_stop(w, secs) != 0)
        return -1;
    free_arrays(w);
    pthread_mutex_destroy(&w->mx);
    return 0;
}
