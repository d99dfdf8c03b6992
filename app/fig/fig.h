/*
 * The figure kinds of `capsule figure`: what a request holds, what a builder hands back, the
 * kind descriptor (cmd_figure.c holds the one table of them), and the helpers the builders in
 * app/fig/fig_*.c share. A builder runs the core, fills plot or 3D figures and returns them with a
 * status and, on failure, one sentence; it never prints, exits or writes a file: the command
 * prints the sentence, picks the exit code and writes the images.
 */
#ifndef CAPSULE_FIG_H
#define CAPSULE_FIG_H

#include <stddef.h>

#include "basins.h"
#include "cli.h"
#include "continue.h"
#include "fig3d.h"
#include "opt.h"
#include "plot.h"

#define FIG_MAX_VALUES 8
#define FIG_MSG        600

/* What a builder returns. */
enum fig_status {
    FIG_OK = 0,
    FIG_EUSAGE, /* the request cannot be drawn (a value out of range, options that clash) */
    FIG_EFAIL   /* a run stopped, or memory ran out */
};

/* What a kind needs beyond the run options (fig_kind.needs). */
enum fig_need {
    FIG_SWEEP = 1u << 0,        /* the sweep options of capsule sweep, complete */
    FIG_VALUES = 1u << 1,       /* takes --param NAME --values a,b,c: a row or curve each */
    FIG_NEEDS_VALUES = 1u << 2, /* ... and cannot do without them (every kind has defaults) */
    FIG_RHO_VALUES = 1u << 3,   /* takes --values without --param: values of rho */
    FIG_GRID = 1u << 4,         /* --x NAME:FROM:TO:N and --y NAME:FROM:TO:N, 2+ values each */
    FIG_3D = 1u << 5            /* rendered with OSMesa: at most GL3D_MAX_SIZE px a side */
};

/* What the command lends the builders: how to run a sweep and show a map's progress. */
typedef struct fig_hooks {
    int (*sweep)(const cli_run *r, sweep_result *out);
    map_progress map_progress;
    void *user;
} fig_hooks;

/* A request, checked by the command against the kind's needs before the builder sees it. */
typedef struct fig_request {
    cli_run r;        /* parameters, run and sweep options */
    const char *kind; /* the kind's name, for messages */
    double wcm, hcm;  /* the figure's size, cm (the PDF and SVG page) */
    double dpi;       /* the PNG's resolution (and of the 3D image in every format) */
    int w, h;         /* the size in px at dpi */
    double values[FIG_MAX_VALUES];
    int nvalues;
    double az, el; /* 3D view: azimuth and elevation, degrees */
    double tau;    /* mechanism: the instant, NaN: the end of the run */
    int frames;    /* mechanism: images over one period, 0: one image */
    map_axis x, y; /* FIG_GRID */
    int follow;    /* bifurcation: also the sweep following the attractor, drawn beside */
    int xscale;    /* bifurcation: enum fig_xscale */
    int raw_x;     /* phase3d: X itself, not X less the steady drift */
    int cont_period, cont_mirror; /* continuation: --period K (0: the run's), --mirror */
    const fig_hooks *hooks;
} fig_request;

/* The swept parameter's axis of a bifurcation diagram. */
enum fig_xscale {
    FIG_XSCALE_AUTO = 0, /* log when the range is positive and spans 50 times or more */
    FIG_XSCALE_LINEAR,
    FIG_XSCALE_LOG
};

/* One image: a 2D or a 3D figure. */
typedef struct fig_image {
    plot_figure *plot;
    fig3d_figure *fig3d;
} fig_image;

/* What a builder hands back. */
typedef struct fig_result {
    fig_image *img; /* nimg images */
    int nimg;
    int numbered;       /* write them as FILE-0001.ext, FILE-0002.ext, ... */
    sweep_result sweep; /* the sweep the figure shows (have_sweep), for --data */
    int have_sweep;
    char note[FIG_MSG]; /* said after the images are written (e.g. points that stopped) */
    char msg[FIG_MSG];  /* why the builder failed */
} fig_result;

/* A builder: fills out; returns a fig_status with out->msg set when it is not FIG_OK. */
typedef int (*fig_builder)(fig_request *q, fig_result *out);

/* One figure kind. */
typedef struct fig_kind {
    const char *name;
    fig_builder build;
    unsigned needs;         /* enum fig_need bits */
    int transient, periods; /* default run length (a preset or the command line wins) */
    double wcm, hcm;        /* default size, cm: a column is 8.5 cm wide, a page 17.5 cm */
    /* the default size when it depends on the number of --values (NULL: wcm x hcm) */
    void (*size)(int nvalues, double *wcm, double *hcm);
    double az, el; /* default view of a 3D kind, degrees */
    /* the kind's own options (an opt.h table into the command's arguments), or NULL */
    const opt_spec *options;
    const char *help;
} fig_kind;

/* The builders, by family: fig_time.c, fig_analytic.c, fig_sweep.c, fig_response.c,
 * fig_stability.c, fig_cont.c, fig_3d.c, fig_basins.c. */
int fig_time(fig_request *q, fig_result *out);
int fig_phase(fig_request *q, fig_result *out);
int fig_displacement(fig_request *q, fig_result *out);
int fig_stickslip(fig_request *q, fig_result *out);
int fig_well(fig_request *q, fig_result *out);
int fig_portrait(fig_request *q, fig_result *out);
int fig_bifurcation(fig_request *q, fig_result *out);
int fig_response(fig_request *q, fig_result *out);
int fig_lyapunov(fig_request *q, fig_result *out);
int fig_lyapunov_map(fig_request *q, fig_result *out);
int fig_continuation(fig_request *q, fig_result *out);
/* The continuation figure of branches res (from the orbit at param = start) over the sweep
 * out->sweep (of sw: its initial states name its dots; it may hold no points): what
 * fig_continuation draws, for a continuation made elsewhere (the explorer's). */
int fig_continuation_draw(const fig_request *q, const sweep_config *sw, const cont_result *res,
                          double start, fig_result *out);
int fig_phase3d(fig_request *q, fig_result *out);
int fig_surface(fig_request *q, fig_result *out);
int fig_mechanism(fig_request *q, fig_result *out);
/* fig_basins.c: run the basins of q->x x q->y and draw them; fig_basins_draw draws a result
 * (capsule basins --png) into a figure of q's size. */
int fig_basins(fig_request *q, fig_result *out);
int fig_basins_draw(const fig_request *q, const basins_config *c, const basins_result *b,
                    fig_result *out);

/*
 * May a figure join two neighbouring runs (their periods and theta ranges) as one motion? Only
 * when both are periodic with the same period and each range is nearer the other than the
 * other's mirror image [-max, -min] (docs/MODEL.md 3.1): a motion and its mirror image, which the
 * attractor ids P1+ and P1- tell apart, are never joined, while one branch whose progression
 * passes through zero (its id turning from P1- to P1+) stays one line (fig_sweep.c).
 */
int fig_same_motion(int pa, double mina, double maxa, int pb, double minb, double maxb);
/* fig_same_motion of two values of a sweep; values without a period join each other (the
 * figures draw those apart). */
int fig_same_attractor(const sweep_point *a, const sweep_point *b);

/* Print widths, cm: a journal column and a page. */
#define FIG_COLUMN_CM 8.5
#define FIG_PAGE_CM   17.5

/*
 * Harmonic balance of the cubic stuck pendulum (fig_response.c): the amplitudes A of
 * theta = c + A cos(omega tau + phi), ascending (how many, 0..3). in_well: about one of the
 * wells of rho < 1, c^2 = 6 (1 - rho) - 3 A^2 / 2 > 0, [(2 (1 - rho) - 5 A^2/8 - omega^2) A]^2
 * + (nu omega A)^2 = h^2; else about theta = 0 (c = 0, docs/MODEL.md 4), for rho < 1 only the
 * amplitudes that span both wells, A >= 2 sqrt(1 - rho).
 */
int fig_hb_amplitudes(int in_well, double rho, double nu, double h, double omega, double A[3]);

/* Default sizes (cm) that grow with the number of --values (phase: a row each; phase3d: 2 a
 * row). */
void fig_phase_size(int nvalues, double *wcm, double *hcm);
void fig_phase3d_size(int nvalues, double *wcm, double *hcm);

/* A print figure of the request's size and resolution with rows x cols panels; NULL on a bad
 * size. */
plot_figure *fig_plot_new(const fig_request *q, int rows, int cols);

/* Set out->msg from a format; returns status (for `return fig_fail(out, FIG_EUSAGE, ...)`). */
int fig_fail(fig_result *out, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Hand an image to the result (which then owns it); FIG_EFAIL with a message when f is NULL
 * or memory runs out (f is freed then). */
int fig_add_plot(fig_result *out, plot_figure *f);
int fig_add_3d(fig_result *out, fig3d_figure *f);
/* Free the images and the sweep; the result can be reused. */
void fig_result_free(fig_result *out);

/* Run p with the run options rc (100 samples per period unless rc says), recording from tau = 0
 * when record_transient; FIG_EFAIL with "figure KIND: the run stopped at ..." on failure (s and
 * t are freed either way by the caller: analysis_summary_free, traj_free). */
int fig_run(const fig_request *q, const capsule_params *p, const run_config *rc,
            int record_transient, steady_summary *s, trajectory *t, fig_result *out);
/* Run sweep r through the command's hooks into res; FIG_EFAIL with the reason (res freed). */
int fig_sweep_of(const fig_request *q, const cli_run *r, sweep_result *res, fig_result *out);
/* The request's own sweep into out->sweep (kept for --data, have_sweep set). */
int fig_sweep(const fig_request *q, fig_result *out);

/* A run's steady state as every legend and title quotes it (issue 17: the same window
 * everywhere, and said): the average progression over periods from..to. */
typedef struct fig_steady {
    double avg;   /* l per period */
    int from, to; /* the window, periods counted from 1 */
    int period;   /* detected period, 0: none */
    double stick; /* stuck share of the window */
} fig_steady;

/* The steady state of p over the standard window: the first max(100, --transient) periods
 * discarded, the next 100 recorded (docs/MODEL.md 5, the bifurcation diagrams' convention). */
int fig_steady_of(const fig_request *q, const capsule_params *p, fig_steady *s, fig_result *out);
/* "0.791 cm per period", "≈ 0 cm per period" below 1e-6 cm; returns buf. */
const char *fig_cm_text(char *buf, size_t len, const capsule_params *p, double avg);
/* "periods 101–200" of a steady window. */
const char *fig_window_text(char *buf, size_t len, const fig_steady *s);

/* The parameters with --param set to value i; FIG_EUSAGE when it is out of range. */
int fig_value_params(const fig_request *q, int i, capsule_params *p, fig_result *out);
/* "ρ = 0.9": the swept parameter's symbol and value i. */
void fig_value_label(const fig_request *q, int i, char *buf, size_t len);

/* %.Ng with a true minus sign, and 0 for values below 1e-9 in size; returns buf. */
const char *fig_num(char *buf, size_t len, double v, int digits);
/* The axis title of parameter k, e.g. "ρ = k/(m g l)", else "symbol (unit)".
 * (the parameter table's axis label, core/params.c). */
void fig_param_axis(int k, char *buf, size_t len);
/* The caption line: every parameter but skip and skip2 (those a figure varies; -1: none). */
void fig_caption(const capsule_params *p, const run_config *rc, int skip, int skip2, char *buf,
                 size_t len);
/* Which periods an average covers: "averages over periods 101–200 of each run" for a fixed
 * transient, "averages over the 100 periods after each run's transient" when it converges. */
const char *fig_window(const run_config *rc, char *buf, size_t len);
/* fig_caption of the request (skip one parameter) as the figure's caption. */
void fig_set_caption(const fig_request *q, plot_figure *f, int skip);

#endif
