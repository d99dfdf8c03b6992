/*
 * The figure kinds of `capsule figure`: what a request holds, what a builder hands back, the
 * kind descriptor and the one table of them (fig_kind.c), the options of a figure as typed
 * values (fig_options, filled by the command's parse or set by value as the report does), and
 * the helpers the builders in app/fig/fig_*.c share. A builder runs the core, fills plot or 3D
 * figures and returns them with a status and, on failure, one sentence; it never prints, exits
 * or writes a file: fig_make prints the sentence, picks the exit code and writes the images.
 */
#ifndef CAPSULE_FIG_H
#define CAPSULE_FIG_H

#include <stddef.h>

#include "basins.h"
#include "cli.h"
#include "continue.h"
#include "curve.h"
#include "design.h"
#include "fig3d.h"
#include "opt.h"
#include "plot.h"

#define FIG_MAX_VALUES 8
#define FIG_MSG        600
/* lambda within this of 0 (per unit tau) counts as zero: the error of a few hundred periods */
#define FIG_LYAP_ZERO 0.005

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
    runner_progress progress; /* a map's or basins' (runner.h) */
    void *user;
} fig_hooks;

/* What a caller already has for a request, used by the builder instead of computing it again
 * (capsule report computes each once for the figure and the section that cites it); a NULL
 * member is computed. */
typedef struct fig_given {
    const sweep_result *sweep;  /* fig_sweep of the request: bifurcation */
    const sweep_result *follow; /* fig_follow_sweep of the request: bifurcation --follow,
                                 * continuation */
    const cont_result *cont;    /* fig_cont_run of the request: continuation */
    /* continuation, when given: how the given follow sweep was made (its legend's words;
     * NULL: "following the attractor") and where the branches started (NULL: q->r.sw.from),
     * for a sweep and branches made elsewhere (the explorer's) */
    const char *follow_how;
    const double *cont_start;
} fig_given;

/* A request, checked by the command against the kind's needs before the builder sees it. */
typedef struct fig_request {
    cli_run r;        /* parameters, run and sweep options */
    const char *kind; /* the kind's name, for messages */
    double wcm, hcm;  /* the figure's size, cm (the PDF and SVG page) */
    double dpi;       /* the PNG's resolution (and of the 3D image in every format) */
    int w, h;         /* the size in px at dpi */
    double values[FIG_MAX_VALUES];
    int nvalues;
    double az, el;            /* 3D view: azimuth and elevation, degrees */
    double tau;               /* mechanism: the instant, NaN: the end of the run */
    int frames;               /* mechanism: images over one period, 0: one image */
    map_axis x, y;            /* FIG_GRID */
    int x_spacing, y_spacing; /* FIG_GRID: enum sweep_spacing (NAME:FROM:TO:N:log) */
    int follow; /* bifurcation: also the sweep following the attractor, drawn beside */
    int xscale; /* bifurcation: enum fig_xscale */
    int raw_x;  /* phase3d: X itself, not X less the steady drift */
    int cont_period, cont_mirror; /* continuation: --period K (0: the run's), --mirror */
    const char *cont_curve_name;  /* curves: --curve KIND, NULL: every kind */
    double cont_step_max;         /* curves: --step-max X, 0: the default */
    const fig_hooks *hooks;
    const fig_given *given; /* NULL: nothing given */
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
    /* the preset the kind starts from when --preset is not given (NULL: the program's
     * defaults, Table 1 PS1) */
    const char *preset;
} fig_kind;

/* The kinds, in the order of capsule figure --help; a kind by name, or NULL. */
size_t fig_kind_count(void);
const fig_kind *fig_kind_at(size_t i);
const fig_kind *fig_kind_find(const char *name);

struct fig_spec;

/* The options of one figure (capsule figure KIND ...) as typed values: the request, and what
 * becomes of it (the files, the grid and size as given). */
typedef struct fig_options {
    fig_request q;
    const fig_kind *kind;
    const char *out;           /* -o FILE: the image */
    const char *data;          /* --data FILE: also the sweep as CSV, or NULL */
    const char *xspec, *yspec; /* --x, --y NAME:FROM:TO:N, or NULL: the kind's default, unless
                                * q.x, q.y are set by value (n > 0) */
    int size_kind;             /* how --size was given (fig_kind.c) */
    double size_w, size_h;     /* px or cm, as size_kind says */
    /* options set by value (fig_spec_options): apply puts them in where the parse would have
     * set them (after it, before the preset and --set are applied); 0, or -1 with the error
     * printed */
    int (*apply)(struct fig_options *o);
    const struct fig_spec *spec;
    const char *spec_preset;
    char *const *spec_sets;
    int spec_nsets;
} fig_options;

/* The option tables of every kind (-o, --size, --dpi), of the kinds that take --values, and
 * of the view of the 3D kinds. */
extern const opt_spec fig_figure_specs[];
extern const opt_spec fig_values_specs[];
extern const opt_spec fig_view_specs[];
/* The option groups of kind k for opt_parse into a fig_options: every kind's, --values, the
 * kind's own, the view of a 3D kind, the sweep and the run options; how many (the array ends
 * with an empty group). */
#define FIG_GROUPS 7
int fig_kind_groups(const fig_kind *k, opt_group groups[FIG_GROUPS]);
/* The prologue of a figure of kind k (cli_start, cli.h): its run length, the options of argv
 * parsed with entry e (a fig_kind_groups entry; argv[0] its name), those o->apply sets,
 * --values' parameter, the preset and --set, what k needs and was not given (a sweep from the
 * preset or the paper's range, the values, the grid), the run's work, the size, and the output
 * files; o must be zero but for apply and the spec fields. OPT_GO when the figure may be made, else
 * the exit code with the error printed; free o with fig_options_free either way. */
int fig_start(const fig_kind *k, const cmd_entry *e, int argc, char **argv, fig_options *o);
void fig_options_free(fig_options *o);
/* Build the figure of started options and write it (and --data); an exit code (EXIT_OK,
 * EXIT_USAGE, EXIT_FAIL), errors and the builder's note printed. */
int fig_make(const fig_kind *k, fig_options *o);

/* A map axis asked for by value (--x, --y NAME:FROM:TO:N). */
typedef struct fig_spec_axis {
    const char *param; /* NULL: not given */
    double from, to;
    int n;
} fig_spec_axis;

#define FIG_SPEC_SETS 4

/* A figure asked for by value: capsule figure KIND with these options and no others (what
 * capsule report makes; fig_spec_command writes the command line that makes it alone). */
typedef struct fig_spec {
    const char *kind;
    const char *preset;             /* --preset NAME|FILE, NULL: none */
    const char *set[FIG_SPEC_SETS]; /* --set NAME=VALUE, up to the first NULL */
    const char *param;              /* --param NAME, NULL: none */
    double from, to;                /* --from, --to, given with --steps */
    int steps;                      /* --steps N, 0: no range given */
    int direction;                  /* --direction: enum sweep_dir, 0: not given */
    int ic_follow;                  /* --ic follow */
    double values[FIG_MAX_VALUES];  /* --values, nvalues of them */
    int nvalues;
    fig_spec_axis x, y;          /* --x, --y */
    int run, transient, periods; /* with run: --transient and --periods */
    int follow, mirror;          /* --follow (bifurcation), --mirror (continuation) */
    int xscale;                  /* --xscale: enum fig_xscale, FIG_XSCALE_AUTO: not given */
    int spacing;                 /* --spacing log (SWEEP_LOG), 0: not given */
    double step_max;             /* curves: --step-max X, 0: not given */
    const char *curve;           /* curves: --curve KIND, NULL: not given */
    int x_log, y_log;            /* --x, --y NAME:FROM:TO:N:log */
} fig_spec;

/* The options of spec s into o through the figure's prologue (fig_start, no command line),
 * set as capsule figure's parse would set them, with preset in place of s's own when both are
 * given (a spec without a preset keeps none), the nsets NAME=VALUE of sets after s's own --set,
 * and out as -o. 0, or -1 with the error printed (free o with fig_options_free either way). */
int fig_spec_options(const fig_spec *s, const char *preset, char *const *sets, int nsets,
                     const char *out, fig_options *o);

/* The arguments of capsule figure that make s (the same preset and sets), without -o: its
 * options in a fixed order, numbers in the fewest digits that read back the same, words quoted
 * for a POSIX shell where they must be. malloc'd, NULL when out of memory. */
char *fig_spec_command(const fig_spec *s, const char *preset, char *const *sets, int nsets);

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
/* fig_curves.c: the two-parameter continuation's curves over q->x x q->y (P across, Q along)
 * on a map of the plane; fig_curves_draw draws given results (the map, the curves, the Q the
 * branch was followed at) into a figure of q's size and grid, for the report and the explorer. */
int fig_curves(fig_request *q, fig_result *out);
int fig_curves_draw(const fig_request *q, const map_result *mr, const curve_result *cr,
                    double start2, fig_result *out);
int fig_phase3d(fig_request *q, fig_result *out);
int fig_surface(fig_request *q, fig_result *out);
int fig_progression_map(fig_request *q, fig_result *out);
/* The cells of a map of request q as tiles: their size (the grid's step, in ln on a log axis)
 * into dx, dy, and the panel's axes: log where the grid is, the box holding the outer cells. */
void fig_map_cells(plot_panel *pp, const fig_request *q, const map_result *mr, double *dx,
                   double *dy);
int fig_mechanism(fig_request *q, fig_result *out);
/* fig_basins.c: run the basins of q->x x q->y and draw them; fig_basins_draw draws a result
 * (capsule basins --png) into a figure of q's size. */
int fig_basins(fig_request *q, fig_result *out);
int fig_basins_draw(const fig_request *q, const basins_config *c, const basins_result *b,
                    fig_result *out);
/* fig_design.c: speed against cost of transport of the designs of the grid q->x x q->y
 * (core/design.h), coloured by attractor, with the Pareto front. */
int fig_pareto(fig_request *q, fig_result *out);
/* fig_energy.c: the average input power and the cost of transport against the swept parameter,
 * coloured by attractor; fig_energy_value is what a point of it plots (power in W, or cost of
 * transport), 0 when it is left out (a stopped run, a motion that does not travel). */
enum fig_energy_what { FIG_ENERGY_POWER, FIG_ENERGY_COST };
int fig_energy(fig_request *q, fig_result *out);
int fig_energy_value(const sweep_point *pt, int what, double *v);

/* fig_optimum.c: the paper's "optimal viscoelastic parameters" by the design search over
 * (rho, nu) in the ranges of Figs. 3 and 8 at r's other values (Table 2's): the fastest and the
 * cheapest designs with the rod above the horizontal, the fastest without that bound, the
 * paper's rho = 0.9, nu = 1.3 as a design, and a check_n x check_n map around the optimum. */
typedef struct fig_optimum {
    capsule_params base;
    design_config c;
    design_result res;  /* best: fastest bounded; other: cheapest bounded; free_best */
    design_point paper; /* rho = 0.9, nu = 1.3 */
    int check_n, check_designs, check_beaten; /* the map around: runs that are designs, faster */
    double check_drho, check_dnu, check_best; /* its half-widths; the fastest design in it */
} fig_optimum;
/* The search's configuration (r's run options, threads for the census). */
void fig_optimum_config(const cli_run *r, int threads, design_config *c);
/* Run it all; CAP_OK or the search's status (CAP_CANCELLED). Free with fig_optimum_free. */
int fig_optimum_run(const cli_run *r, int threads, int check_n, fig_optimum *o);
void fig_optimum_free(fig_optimum *o);
/* The report's section: "## Optimal viscoelastic parameters ..." with a table and sentences. */
void fig_optimum_markdown(FILE *f, const fig_optimum *o);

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
/* The map of q->x x q->y with the run options (and the stability columns when stability),
 * through the command's progress hook; FIG_EFAIL with the reason (mr freed). */
int fig_map_of(const fig_request *q, int stability, map_result *mr, fig_result *out);
/* The request's own sweep into out->sweep (kept for --data, have_sweep set). */
int fig_sweep(const fig_request *q, fig_result *out);
/* The sweep of the request that follows the attractor up and down (--ic follow --direction
 * both, the request's run), as bifurcation --follow and continuation draw it; res freed on
 * failure. */
int fig_follow_sweep(const fig_request *q, sweep_result *res, fig_result *out);
/* The continuation of the continuation figure: capsule continue's (cont_cli_run) from the
 * request's run at --from, with its --period and --mirror; res freed on failure. */
int fig_cont_run(const fig_request *q, cont_result *res, fig_result *out);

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
