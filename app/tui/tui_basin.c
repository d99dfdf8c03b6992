/*
 * The basins job (tui_basin.h): basins_run on each grid in turn; its progress callback counts
 * the runs and returns the cancel flag (also on the runner's ticks, so Esc stops within a step),
 * and a finished grid's result is handed to `shown` under the mutex (the old one freed), so the
 * view refines in place.
 */
#include "tui_basin.h"
#include "status.h"
#include "tui_clock.h"

#include <math.h>
#include <string.h>

static int progress(void *user, size_t index, size_t done, size_t total)
{
    tui_basin *w = user;
    (void)index; /* a finished run or the runner's tick: the count is all it shows */
    pthread_mutex_lock(&w->mx);
    w->done = done;
    w->total = total;
    pthread_mutex_unlock(&w->mx);
    return atomic_load(&w->job.cancel);
}

static void *basin_thread(void *arg)
{
    tui_basin *w = arg;
    for (int lv = 0; lv < TUI_BASIN_LEVELS && !atomic_load(&w->job.cancel); lv++) {
        basins_config c = w->cfg;
        c.x.n = w->nx[lv];
        c.y.n = w->ny[lv];
        pthread_mutex_lock(&w->mx);
        w->level = lv;
        w->done = 0;
        w->total = (size_t)c.x.n * (size_t)c.y.n;
        pthread_mutex_unlock(&w->mx);
        basins_result r;
        int st = basins_run(&w->p, &c, &r, progress, w);
        pthread_mutex_lock(&w->mx);
        if (st == CAP_OK) {
            if (w->have)
                basins_result_free(&w->shown);
            w->shown = r;
            w->have = 1;
        } else {
            basins_result_free(&r);
            if (st != CAP_CANCELLED)
                w->status = st;
        }
        pthread_mutex_unlock(&w->mx);
        if (st != CAP_OK)
            break;
    }
    pthread_mutex_lock(&w->mx);
    w->level = TUI_BASIN_LEVELS;
    pthread_mutex_unlock(&w->mx);
    w->t_end = tui_now();
    tui_job_finish(&w->job);
    return NULL;
}

int tui_basin_start(tui_basin *w, const capsule_params *p, const run_config *rc, int threads,
                    const double box[4], int nx, int ny)
{
    memset(w, 0, sizeof *w);
    if (nx < 4 || ny < 3 || !(box[1] > box[0]) || !(box[3] > box[2]))
        return -1;
    w->p = *p;
    basins_config_default(&w->cfg);
    w->cfg.x = (map_axis){params_find("theta0"), box[0], box[1], nx};
    w->cfg.y = (map_axis){params_find("dtheta0"), box[2], box[3], ny};
    w->cfg.threads = threads > 0 ? threads : 1;
    w->cfg.run = *rc;
    w->cfg.run.samples = 0;
    w->cfg.attr.opt = rc->opt; /* as capsule basins does */
    for (int lv = 0; lv < TUI_BASIN_LEVELS; lv++) {
        int d = 1 << (TUI_BASIN_LEVELS - 1 - lv); /* 4, 2, 1 */
        w->nx[lv] = nx / d < 4 ? 4 : nx / d;
        w->ny[lv] = ny / d < 3 ? 3 : ny / d;
    }
    w->t_start = tui_now();
    return tui_job_launch(&w->job, &w->mx, basin_thread, w);
}

int tui_basin_free(tui_basin *w, double secs)
{
    if (tui_job_stop(&w->job, secs) != 0)
        return -1;
    if (w->have)
        basins_result_free(&w->shown);
    w->have = 0;
    pthread_mutex_destroy(&w->mx);
    return 0;
}

int tui_basin_at(const tui_basin *w, double theta0, double dtheta0, int *cell)
{
    *cell = -1;
    if (!w->have)
        return -1;
    const basins_result *b = &w->shown;
    const map_axis *x = &w->cfg.x, *y = &w->cfg.y;
    /* the cells are centred on their values, both ends included */
    double fx = (theta0 - x->from) / (x->to - x->from) * (b->nx - 1);
    double fy = (dtheta0 - y->from) / (y->to - y->from) * (b->ny - 1);
    int i = (int)floor(fx + 0.5), j = (int)floor(fy + 0.5);
    if (i < 0 || i >= b->nx || j < 0 || j >= b->ny)
        return -1;
    *cell = j * b->nx + i;
    return b->cells[*cell].entry;
}
