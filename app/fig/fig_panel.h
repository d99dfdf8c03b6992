/*
 * Panel builders shared by `capsule figure`, `capsule replay --figure` and the explorer's PNG
 * export: a run's time history with its stuck intervals, its phase plane with the Poincare
 * points, and the stuck intervals alone, drawn into a render/plot panel. Each reads a run
 * through a fig_track (samples in columns, with the exact switching instants when known), so
 * a core trajectory and the explorer's trail are drawn by the same code.
 */
#ifndef CAPSULE_FIG_PANEL_H
#define CAPSULE_FIG_PANEL_H

#include <stddef.h>

#include "analysis.h"
#include "plot.h"

/* Axis titles of the house style (LOOK.md). */
#define FIG_LABEL_TAU    "τ = ω_{n} t"
#define FIG_LABEL_THETA  "θ (rad)"
#define FIG_LABEL_DTHETA "θ′ (rad per unit τ)"
#define FIG_LABEL_X      "X = x/l"
#define FIG_LABEL_DX     "X′ = dX/dτ"

/* A run as the panels read it. */
typedef struct fig_track {
    size_t n;
    double *tau;  /* n sample times */
    double *y[4]; /* n values each of theta, theta', X, X' */
    int *phase;   /* n phases (enum phase) */
    /* the switching instants and the phase entered at each (a trajectory's), when has_events */
    const double *ev_tau;
    const int *ev_phase;
    size_t nev;
    int has_events;
    int exact;   /* friction = exact: a stuck phase is a state of its own, drawn as a band */
    void *block; /* the columns' storage (fig_track_free) */
} fig_track;

/* Columns for n samples, no events; 0, or -1 when out of memory. */
int fig_track_init(fig_track *k, size_t n, int exact);
/* The samples and events of a trajectory of a run with parameters p; 0 or -1. */
int fig_track_of_traj(fig_track *k, const trajectory *t, const capsule_params *p);
void fig_track_free(fig_track *k);
/* Samples from..from+n-1 of k (a view: shares k's columns, never freed by itself). */
fig_track fig_track_slice(const fig_track *k, size_t from, size_t n);

/* Called with each stuck interval [a, b] in turn; non-zero stops the walk and is returned. */
typedef int (*fig_interval_fn)(void *user, double a, double b);
/*
 * The stuck intervals of the track, in order: between switching instants when the track has
 * them (exact), else from each run of stuck samples to the sample after it; none outside exact
 * friction. Returns 0 or what fn returned.
 */
int fig_track_stuck(const fig_track *k, fig_interval_fn fn, void *user);

/*
 * The stuck intervals as amber bands of opacity alpha behind the curves, clipped to [ta, tb]
 * and shifted by -t0 (times relative to t0), one legend entry "stuck". A plot_status.
 */
int fig_panel_stick_bands(plot_panel *pp, const fig_track *k, double t0, double ta, double tb,
                          double alpha);

/* How a time history is drawn. */
typedef struct fig_time_style {
    plot_style line;                     /* the curve from tau = split on */
    plot_style transient;                /* the curve before split */
    const char *label, *transient_label; /* legend entries, NULL: none */
    double split;                        /* -INFINITY: the whole run in one style */
    double band_alpha;                   /* stuck bands, 0: none */
} fig_time_style;

/* Variable what (0..3: theta, theta', X, X') against tau, with the stuck bands behind it, and
 * the axis titles tau and ylabel. A plot_status. */
int fig_panel_time(plot_panel *pp, const fig_track *k, int what, const fig_time_style *st,
                   const char *ylabel);

/* How a phase plane is drawn. */
typedef struct fig_phase_style {
    plot_style orbit;     /* from tau = split on */
    plot_style transient; /* before split, when show_transient (else left out) */
    plot_style points;    /* Poincare points */
    const char *label, *transient_label, *points_label;
    double split;
    int show_transient;
} fig_phase_style;

/* Variable yi against xi, then the npc Poincare points pc (state vectors) on top when npc > 0.
 * A plot_status; the caller sets the axis titles. */
int fig_panel_phase(plot_panel *pp, const fig_track *k, int xi, int yi, const fig_phase_style *st,
                    const double (*pc)[4], size_t npc);

#endif
