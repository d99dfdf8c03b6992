/*
 * The panel builders of fig_panel.h. A fig_track keeps a run's samples in columns (one block:
 * tau, the four states, the phases), so a curve is a column handed to plot_line as it is and a
 * slice is a pointer offset. Stuck bands come from the exact switching instants of a core
 * trajectory when there are any, else from runs of stuck samples (the explorer's trail).
 */
#include "fig_panel.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "model.h"

int fig_track_init(fig_track *k, size_t n, int exact)
{
    *k = (fig_track){0};
    size_t m = n ? n : 1;
    if (m > SIZE_MAX / (5 * sizeof(double) + sizeof(int)))
        return -1;
    double *d = malloc(m * (5 * sizeof(double) + sizeof(int)));
    if (!d)
        return -1;
    k->block = d;
    k->n = n;
    k->tau = d;
    for (int i = 0; i < 4; i++)
        k->y[i] = d + (size_t)(i + 1) * m;
    k->phase = (int *)(d + 5 * m);
    k->exact = exact;
    return 0;
}

int fig_track_of_traj(fig_track *k, const trajectory *t, const capsule_params *p)
{
    if (fig_track_init(k, t->n, p->friction == FRICTION_EXACT))
        return -1;
    for (size_t i = 0; i < t->n; i++) {
        k->tau[i] = t->s[i].tau;
        for (int j = 0; j < 4; j++)
            k->y[j][i] = t->s[i].y[j];
        k->phase[i] = t->s[i].phase;
    }
    k->ev_tau = t->ev_tau;
    k->ev_phase = t->ev_phase;
    k->nev = t->nev;
    k->has_events = 1;
    return 0;
}

void fig_track_free(fig_track *k)
{
    free(k->block);
    *k = (fig_track){0};
}

fig_track fig_track_slice(const fig_track *k, size_t from, size_t n)
{
    fig_track s = *k;
    s.n = n;
    s.tau += from;
    for (int i = 0; i < 4; i++)
        s.y[i] += from;
    s.phase += from;
    s.block = NULL;
    return s;
}

int fig_track_stuck(const fig_track *k, fig_interval_fn fn, void *user)
{
    if (!k->exact || k->n == 0)
        return 0;
    int st = 0;
    if (!k->has_events) {
        /* runs of stuck samples, each up to the next sample */
        for (size_t i = 0; i + 1 < k->n && !st;) {
            if (k->phase[i] != PHASE_STICK) {
                i++;
                continue;
            }
            size_t e = i;
            while (e + 1 < k->n && k->phase[e + 1] == PHASE_STICK)
                e++;
            st = fn(user, k->tau[i], k->tau[e < k->n - 1 ? e + 1 : e]);
            i = e + 1;
        }
        return st;
    }
    int cur = k->phase[0];
    double start = k->tau[0], end = k->tau[k->n - 1];
    for (size_t i = 0; i <= k->nev && !st; i++) {
        double tau = i < k->nev ? k->ev_tau[i] : end;
        if (i < k->nev && tau <= start)
            continue;
        if (tau > end)
            tau = end;
        if (cur == PHASE_STICK)
            st = fn(user, start, tau);
        if (i < k->nev)
            cur = k->ev_phase[i];
        start = tau;
        if (tau >= end)
            break;
    }
    return st;
}

typedef struct band_args {
    plot_panel *pp;
    double t0, ta, tb, alpha;
} band_args;

/* One band [a, b] clipped to [ta, tb], shifted by -t0. */
static int band(void *user, double a, double b)
{
    const band_args *g = user;
    a = fmax(a, g->ta);
    b = fmin(b, g->tb);
    return b > a ? plot_band(g->pp, a - g->t0, b - g->t0, PLOT_AMBER, g->alpha, "stuck") : PLOT_OK;
}

int fig_panel_stick_bands(plot_panel *pp, const fig_track *k, double t0, double ta, double tb,
                          double alpha)
{
    band_args g = {pp, t0, ta, tb, alpha};
    return fig_track_stuck(k, band, &g);
}

/* Index of the first sample at or after tau = split. */
static size_t split_index(const fig_track *k, double split)
{
    size_t n0 = 0;
    while (n0 < k->n && k->tau[n0] < split)
        n0++;
    return n0;
}

int fig_panel_time(plot_panel *pp, const fig_track *k, int what, const fig_time_style *st,
                   const char *ylabel)
{
    int s = st->band_alpha > 0
                ? fig_panel_stick_bands(pp, k, 0, -INFINITY, INFINITY, st->band_alpha)
                : PLOT_OK;
    size_t n = k->n, n0 = split_index(k, st->split);
    const double *y = k->y[what];
    if (!s && n0 > 0)
        s = plot_line(pp, k->tau, y, n0 + (n0 < n), &st->transient, st->transient_label);
    if (!s)
        s = plot_line(pp, k->tau + n0, y + n0, n - n0, &st->line, st->label);
    plot_labels(pp, FIG_LABEL_TAU, ylabel);
    return s;
}

int fig_panel_phase(plot_panel *pp, const fig_track *k, int xi, int yi, const fig_phase_style *st,
                    const double (*pc)[4], size_t npc)
{
    size_t n = k->n, n0 = split_index(k, st->split);
    const double *x = k->y[xi], *y = k->y[yi];
    int s = PLOT_OK;
    if (n0 > 0 && st->show_transient)
        s = plot_line(pp, x, y, n0 + (n0 < n), &st->transient, st->transient_label);
    if (!s)
        s = plot_line(pp, x + n0, y + n0, n - n0, &st->orbit, st->label);
    if (!s && npc > 0) {
        double *px = malloc(npc * sizeof *px), *py = malloc(npc * sizeof *py);
        if (px && py) {
            for (size_t i = 0; i < npc; i++) {
                px[i] = pc[i][xi];
                py[i] = pc[i][yi];
            }
            s = plot_points(pp, px, py, npc, &st->points, st->points_label);
        } else {
            s = PLOT_ENOMEM;
        }
        free(px);
        free(py);
    }
    return s;
}
