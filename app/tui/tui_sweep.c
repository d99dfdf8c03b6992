/*
 * The explorer's live bifurcation sweep (tui_sweep.h): sweep_run on a background thread; its
 * progress callback copies each finished point (the whole sweep_point, and theta at the recorded
 * tau = nT) into arrays the drawing reads under the same mutex, and returns the cancel flag,
 * also on the runner's ticks, so Esc stops the sweep within a step of the points in progress
 * and what was done stays.
 */
#include "tui_sweep.h"
#include "status.h"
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
        sweep_point *q = &w->pt[index];
        *q = *pt;
        q->theta_poincare = w->theta + (size_t)index * (size_t)w->per;
        int n = pt->s.status ? 0 : pt->npoincare < w->per ? pt->npoincare : w->per;
        for (int k = 0; k < n; k++)
            q->theta_poincare[k] = pt->theta_poincare[k];
        q->npoincare = n;
        w->count[index] = n;
        w->nfailed += pt->s.status != CAP_OK;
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
    free(w->pt);
    free(w->theta);
    free(w->count);
    w->pt = NULL;
    w->theta = NULL;
    w->count = NULL;
}

int tui_sweep_start(tui_sweep *w, const capsule_params *base, const sweep_config *cfg, int per)
{
    memset(w, 0, sizeof *w);
    w->npts = cfg->steps * (cfg->direction == SWEEP_BOTH ? 2 : 1);
    w->per = per > 0 ? per : 1;
    w->param = cfg->param;
    w->from = cfg->from;
    w->to = cfg->to;
    w->base = *base;
    w->cfg = *cfg;
    sweep_result lay;
    if (sweep_layout(cfg, &lay) != CAP_OK)
        return TUI_SWEEP_ENOMEM;
    w->pt = calloc((size_t)w->npts, sizeof *w->pt);
    w->theta = calloc((size_t)w->npts * (size_t)w->per, sizeof *w->theta);
    w->count = malloc((size_t)w->npts * sizeof *w->count);
    if (!w->pt || !w->theta || !w->count || (int)lay.n != w->npts) {
        sweep_result_free(&lay);
        free_arrays(w);
        return TUI_SWEEP_ENOMEM;
    }
    /* the values and passes before any is done, so the drawing knows where they go */
    for (int k = 0; k < w->npts; k++) {
        w->pt[k].value = lay.pts[k].value;
        w->pt[k].dir = lay.pts[k].dir;
        w->count[k] = -1;
    }
    sweep_result_free(&lay);
    pthread_mutex_init(&w->mx, NULL);
    w->t_start = tui_now();
    tui_job_init(&w->job);
    if (tui_job_start(&w->job, sweep_thread, w) != 0)
        return TUI_SWEEP_ETHREAD;
    return 0;
}

int tui_sweep_free(tui_sweep *w, double secs)
{
    if (tui_job_stop(&w->job, secs) != 0)
        return -1;
    free_arrays(w);
    pthread_mutex_destroy(&w->mx);
    return 0;
}

int tui_sweep_result(tui_sweep *w, sweep_result *out)
{
    memset(out, 0, sizeof *out);
    out->pts = calloc((size_t)w->npts, sizeof *out->pts);
    if (!out->pts)
        return CAP_ENOMEM;
    out->n = (size_t)w->npts;
    int st = CAP_OK;
    pthread_mutex_lock(&w->mx);
    for (int i = 0; i < w->npts; i++) {
        sweep_point *q = &out->pts[i];
        *q = w->pt[i];
        q->done = w->count[i] >= 0;
        q->theta_poincare = NULL;
        if (!q->done) {
            q->npoincare = 0;
            continue;
        }
        q->theta_poincare = malloc((size_t)(q->npoincare ? q->npoincare : 1) * sizeof(double));
        if (!q->theta_poincare) {
            q->npoincare = 0;
            st = CAP_ENOMEM;
            continue;
        }
        memcpy(q->theta_poincare, w->pt[i].theta_poincare, (size_t)q->npoincare * sizeof(double));
    }
    pthread_mutex_unlock(&w->mx);
    if (st != CAP_OK)
        sweep_result_free(out);
    return st;
}

int tui_sweep_step(const tui_sweep *w, int dir, double v, int k)
{
    int best = -1;
    if (k == 0) {
        for (int i = 0; i < w->npts; i++)
            if (w->count[i] >= 0 && (!dir || w->pt[i].dir == dir) &&
                (best < 0 || fabs(w->pt[i].value - v) < fabs(w->pt[best].value - v)))
                best = i;
        return best;
    }
    /* walk |k| times to the next value beyond the current one in the direction of k */
    int cur = tui_sweep_step(w, dir, v, 0);
    for (int n = 0; cur >= 0 && n < abs(k); n++) {
        double at = w->pt[cur].value;
        int next = -1;
        for (int i = 0; i < w->npts; i++) {
            if (w->count[i] < 0 || (dir && w->pt[i].dir != dir))
                continue;
            double d = (w->pt[i].value - at) * (k > 0 ? 1 : -1);
            if (d > 0 && (next < 0 || fabs(w->pt[i].value - at) < fabs(w->pt[next].value - at)))
                next = i;
        }
        if (next < 0)
            break;
        cur = next;
    }
    return cur;
}
