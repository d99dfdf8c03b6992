/*
 * The figure kinds of capsule figure (fig.h): the one table of them (what each needs, its
 * default run length, size and view, its own options, its builder in app/fig/fig_*.c, its help
 * line), the options of every kind as opt.h tables into a fig_options, and what becomes of a
 * request before and after its builder runs, the same for the command (app/cmd/cmd_figure.c,
 * which parses the options from its command line) and for capsule report (which sets them by
 * value): fig_prepare fills in what the kind needs and was not given (from the preset or the
 * paper) and checks the output name, the run and the size before any work; fig_make runs the
 * builder and does the talking and writing: the builder's sentence on stderr and its exit
 * code, --data as capsule sweep --csv writes it, and the images (one file, or FILE-0001.ext ...
 * for frames), each written atomically.
 */
#include "fig.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fileio.h"
#include "gl3d.h"

/* How --size was given. */
enum size_kind { SIZE_DEFAULT = 0, SIZE_PX, SIZE_CM, SIZE_COLUMN, SIZE_PAGE };

/* --size: WxH (px at --dpi), WxHcm, WxHmm, WxHin, column or page. */
static int on_size(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    fig_options *a = target;
    if (!strcmp(v[0], "column") || !strcmp(v[0], "page")) {
        a->size_kind = v[0][0] == 'c' ? SIZE_COLUMN : SIZE_PAGE;
        return 0;
    }
    char *e;
    double w = strtod(v[0], &e), h = 0, k = 0;
    int ok = e != v[0] && (*e == 'x' || *e == 'X') && isfinite(w);
    if (ok) {
        const char *s = e + 1;
        h = strtod(s, &e);
        ok = e != s && isfinite(h);
    }
    if (ok) {
        if (!*e)
            k = 0;
        else if (!strcmp(e, "cm"))
            k = 1;
        else if (!strcmp(e, "mm"))
            k = 0.1;
        else if (!strcmp(e, "in"))
            k = 2.54;
        else
            ok = 0;
    }
    if (ok && k == 0)
        ok = w == floor(w) && h == floor(h) && w >= 100 && h >= 100 && w <= 20000 && h <= 20000;
    if (ok && k > 0)
        ok = w * k >= 1.5 && h * k >= 1.5 && w * k <= 70 && h * k <= 70;
    if (!ok) {
        snprintf(err, len,
                 "%s: '%s' is not WxH (px, 100 to 20000), WxHcm, WxHmm, WxHin (1.5 to 70 cm), "
                 "column or page",
                 opt, v[0]);
        return -1;
    }
    a->size_kind = k > 0 ? SIZE_CM : SIZE_PX;
    a->size_w = k > 0 ? w * k : w;
    a->size_h = k > 0 ? h * k : h;
    return 0;
}

static int on_values(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    fig_request *q = &((fig_options *)target)->q;
    q->nvalues = 0;
    for (const char *s = v[0]; *s;) {
        char *e;
        double x = strtod(s, &e);
        if (e == s || !isfinite(x) || (*e && *e != ',')) {
            snprintf(err, len, "%s: '%s' is not a comma-separated list of numbers", opt, v[0]);
            return -1;
        }
        if (q->nvalues == FIG_MAX_VALUES) {
            snprintf(err, len, "%s: at most %d values", opt, FIG_MAX_VALUES);
            return -1;
        }
        q->values[q->nvalues++] = x;
        s = *e ? e + 1 : e;
    }
    if (!q->nvalues) {
        snprintf(err, len, "%s: no values given", opt);
        return -1;
    }
    return 0;
}

#define ARG(f) offsetof(fig_options, f)

/* Options of every kind. */
const opt_spec fig_figure_specs[] = {
    {.name = "output",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = ARG(out),
     .help = "the image; its extension picks PNG, SVG or PDF"},
    {.name = "size",
     .type = OPT_CALL,
     .fn = on_size,
     .nvalues = 1,
     .arg = "WxH[cm|mm|in]",
     .help = "the figure's size: pixels at --dpi, or a print size (the PDF\nand SVG page); "
             "column (8.5 cm wide) or page (17.5 cm);\ndefault: each kind's (capsule figure "
             "KIND --help)"},
    {.name = "dpi",
     .type = OPT_DOUBLE,
     .arg = "N",
     .offset = ARG(q.dpi),
     .lo = 72,
     .hi = 1200,
     .help = "resolution of the PNG (and of a 3D figure's image); default 300"},
    {0}};

/* Of the kinds that draw a row or curve per value. */
const opt_spec fig_values_specs[] = {{.name = "values",
                                      .type = OPT_CALL,
                                      .fn = on_values,
                                      .nvalues = 1,
                                      .arg = "a,b,c",
                                      .help = "values of --param, one curve or row each (up to 8)"},
                                     {0}};

/* The view of the 3D kinds. */
const opt_spec fig_view_specs[] = {{.name = "azimuth",
                                    .type = OPT_DOUBLE,
                                    .arg = "DEG",
                                    .offset = ARG(q.az),
                                    .lo = -HUGE_VAL,
                                    .hi = HUGE_VAL,
                                    .help = "turn the view about the vertical axis"},
                                   {.name = "elevation",
                                    .type = OPT_DOUBLE,
                                    .arg = "DEG",
                                    .offset = ARG(q.el),
                                    .lo = -90,
                                    .hi = 90,
                                    .help = "lift the eye (positive: looking down)"},
                                   {0}};

/* The kinds' own options. */
static const int xscale_values[] = {FIG_XSCALE_AUTO, FIG_XSCALE_LINEAR, FIG_XSCALE_LOG};
/* --data FILE and --xscale, which several kinds take. */
#define DATA_SPEC(text)                                                                            \
    {                                                                                              \
        .name = "data", .type = OPT_STRING, .arg = "FILE", .offset = ARG(data), .help = text       \
    }
#define XSCALE_SPEC(text)                                                                          \
    {                                                                                              \
        .name = "xscale", .type = OPT_CHOICE, .arg = "auto|linear|log", .offset = ARG(q.xscale),   \
        .choices = "auto|linear|log", .choice_values = xscale_values, .help = text                 \
    }
static const opt_spec data_specs[] = {DATA_SPEC("also write the sweep as capsule sweep --csv does"),
                                      {0}};
static const opt_spec bifurcation_specs[] = {
    DATA_SPEC("also write the sweep as capsule sweep --csv does"),
    {.name = "follow",
     .type = OPT_FLAG,
     .offset = ARG(q.follow),
     .help = "also sweep up and down following the attractor (--ic follow),\ndrawn beside "
             "the requested sweep"},
    XSCALE_SPEC("the swept parameter's axis (auto: log when it spans 50 times)"),
    {0}};
static const opt_spec energy_specs[] = {
    DATA_SPEC("also write the sweep as capsule sweep --csv does (power_W,\ncost_of_transport)"),
    XSCALE_SPEC("the swept parameter's axis (auto: log when it spans 50 times)"),
    {0}};
static const opt_spec continuation_specs[] = {
    DATA_SPEC("also write the follow sweeps as capsule sweep --csv does"),
    {.name = "period",
     .type = OPT_INT,
     .arg = "K",
     .offset = ARG(q.cont_period),
     .lo = 1,
     .hi = 16,
     .help = "follow the K-period orbit (default: the run's period)"},
    {.name = "mirror",
     .type = OPT_FLAG,
     .offset = ARG(q.cont_mirror),
     .help = "also the mirror image of every asymmetric branch"},
    XSCALE_SPEC("the parameter's axis (auto: log when it spans 50 times)"),
    {0}};
static const opt_spec curves_specs[] = {
    {.name = "x",
     .type = OPT_STRING,
     .arg = "NAME:FROM:TO:N[:log]",
     .offset = ARG(xspec),
     .help = "P across: the branch is followed in it (:log: a log grid)"},
    {.name = "y",
     .type = OPT_STRING,
     .arg = "NAME:FROM:TO:N[:log]",
     .offset = ARG(yspec),
     .help = "Q along (the branch at the run's Q if in range, else at FROM)"},
    {.name = "curve",
     .type = OPT_STRING,
     .arg = "KIND",
     .offset = ARG(q.cont_curve_name),
     .help = "only the curve of the first point of KIND"},
    {.name = "step-max",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = ARG(q.cont_step_max),
     .lo = 0,
     .lo_open = 1,
     .hi = 1,
     .help = "the largest arclength step of the branch and the curves (capsule\ncontinue "
             "--step-max)"},
    {0}};
static const opt_spec phase3d_specs[] = {
    {.name = "raw-x",
     .type = OPT_FLAG,
     .offset = ARG(q.raw_x),
     .help = "draw X itself, not X less the steady drift (the drift then\nfills only the "
             "box's diagonal)"},
    {0}};
/* --x and --y of a map: their form ARG_FORM, the help of --x XHELP */
#define GRID_SPECS(ARG_FORM, XHELP)                                                                \
    {.name = "x", .type = OPT_STRING, .arg = ARG_FORM, .offset = ARG(xspec), .help = XHELP},       \
    {                                                                                              \
        .name = "y", .type = OPT_STRING, .arg = ARG_FORM, .offset = ARG(yspec),                    \
        .help = "the parameter along"                                                              \
    }
static const opt_spec grid_specs[] = {
    GRID_SPECS("NAME:FROM:TO:N", "the parameter across, its range and number of values"), {0}};
static const opt_spec log_grid_specs[] = {
    GRID_SPECS("NAME:FROM:TO:N[:log]",
               "the parameter across, its range and number of values (:log:\n"
               "evenly in log)"),
    {0}};
static const opt_spec mechanism_specs[] = {
    {.name = "tau",
     .type = OPT_DOUBLE,
     .arg = "T",
     .offset = ARG(q.tau),
     .lo = 0,
     .hi = 1e6,
     .help = "the instant (default: the end of the run)"},
    {.name = "frames",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(q.frames),
     .lo = 1,
     .hi = 10000,
     .help = "N images FILE-0001.png ... over the run's last period"},
    {0}};

/* Sizes in cm: a journal column is 8.5 cm wide, a page 17.5 cm. */
static const fig_kind kinds[] = {
    {"time", fig_time, 0, 20, 10, FIG_PAGE_CM, 10, NULL, 0, 0, NULL,
     "time histories of theta and X (Fig. 2a, c)", NULL},
    {"phase", fig_phase, FIG_VALUES, 100, 10, FIG_PAGE_CM, 7.5, fig_phase_size, 0, 0, NULL,
     "phase portraits with Poincare points (Fig. 2b, d); with --values: Figs. 4, 9", NULL},
    {"displacement", fig_displacement, FIG_VALUES, 0, 40, FIG_COLUMN_CM, 7.5, NULL, 0, 0, NULL,
     "X against time for --param NAME --values a,b,c (Figs. 6, 7, 11; default\n"
     "rho = 0.9, 1.5, 5 as in Fig. 6)",
     NULL},
    {"well", fig_well, FIG_RHO_VALUES, 0, 1, FIG_COLUMN_CM, 9, NULL, 0, 0, NULL,
     "potential U(theta) for rho > 1, = 1, < 1 (Fig. 12), or the rho of --set", NULL},
    {"portrait", fig_portrait, FIG_RHO_VALUES, 0, 1, FIG_PAGE_CM, 6.5, NULL, 0, 0, NULL,
     "phase portraits of the stuck pendulum (Fig. 13), or the rho of --set", NULL},
    {"bifurcation", fig_bifurcation, FIG_SWEEP, 100, 100, FIG_PAGE_CM, 12, NULL, 0, 0,
     bifurcation_specs,
     "Poincare theta and average progression against a swept parameter (Figs. 3, 8;\n"
     "default: the preset's [sweep], else rho 0.05..1.5 as in Fig. 3)",
     NULL},
    {"stickslip", fig_stickslip, 0, 0, 10, FIG_PAGE_CM, 12, NULL, 0, 0, NULL,
     "first and ten cycles with stick intervals and the Eq. 36 margin (Fig. 14;\n"
     "default --preset table2-ps3, stuck about half the time; table1-ps1 never sticks)",
     "table2-ps3"},
    {"response", fig_response, FIG_SWEEP, 100, 50, FIG_PAGE_CM, 9, NULL, 0, 0, data_specs,
     "harmonic-balance amplitude against omega or rho, with simulated amplitudes\n"
     "(default: omega 0.2..3 up and down, following the attractor)",
     NULL},
    {"lyapunov", fig_lyapunov, FIG_SWEEP, 100, 100, FIG_PAGE_CM, 9, NULL, 0, 0, data_specs,
     "largest Lyapunov exponent and Floquet multiplier against a swept parameter,\n"
     "chaotic values (exponent > 0) shaded",
     NULL},
    {"lyapunov-map", fig_lyapunov_map, FIG_GRID, 100, 100, FIG_PAGE_CM, 11, NULL, 0, 0,
     log_grid_specs,
     "largest Lyapunov exponent over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N,\n"
     "chaotic points in vermilion",
     NULL},
    {"basins", fig_basins, FIG_GRID, 100, 100, FIG_PAGE_CM, 13, NULL, 0, 0, grid_specs,
     "the attractor each start reaches over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N\n"
     "(initial-state values or parameters; default theta0 -pi..pi x dtheta0 -3..3, 41 x 41)",
     NULL},
    {"pareto", fig_pareto, FIG_GRID, 100, 100, FIG_PAGE_CM, 14, NULL, 0, 0, grid_specs,
     "average speed against cost of transport of every design (stable periodic\n"
     "forward motion) of a map over --x and --y, coloured by attractor, the Pareto\n"
     "front and the fastest and cheapest designs marked (default: rho 0.05..1.5 x\n"
     "nu 0.01..5.1, 21 x 21)",
     NULL},
    {"energy", fig_energy, FIG_SWEEP, 100, 100, FIG_PAGE_CM, 13, NULL, 0, 0, energy_specs,
     "average input power (W) and cost of transport against a swept parameter,\n"
     "coloured by attractor; motions that do not travel left out of the cost panel\n"
     "(default: the preset's [sweep], else nu 0.01..5.1)",
     NULL},
    {"continuation", fig_continuation, FIG_SWEEP, 100, 100, FIG_PAGE_CM, 14, NULL, 0, 0,
     continuation_specs,
     "the branches of capsule continue over the sweeps following the attractor up\n"
     "and down: theta at tau = nT and the progression, stable solid, unstable dashed,\n"
     "special points marked (continue --param NAME from --from to --to)",
     NULL},
    {"curves", fig_curves, FIG_GRID, 100, 100, FIG_PAGE_CM, 24, NULL, 0, 0, curves_specs,
     "the curves of capsule continue --param2 over the map of --x and --y: its regions\n"
     "and largest Lyapunov exponent (a periodic cell's ln|mu1|/(K T)), codimension-two\n"
     "points marked",
     NULL},
    {"phase3d", fig_phase3d, FIG_VALUES | FIG_3D, 30, 20, FIG_PAGE_CM, 9, fig_phase3d_size, -40, 22,
     phase3d_specs, "X' against X (less the steady drift) and tau, transient lighter (Figs. 5, 10)",
     NULL},
    {"progression-map", fig_progression_map, FIG_GRID, 100, 100, FIG_PAGE_CM, 11, NULL, 0, 0,
     log_grid_specs,
     "average progression over --x and --y as a flat map, with the zero contour and the\n"
     "lines of the run's own values (default: rho 0.05..1.5 x nu 0.01..5.1 in log, 30 x 30)",
     NULL},
    {"surface", fig_surface, FIG_GRID | FIG_3D, 100, 100, FIG_PAGE_CM, 11, NULL, -40, 22,
     grid_specs,
     "average progression over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N, shaded 3D\n"
     "(default: rho 0.3..1.5 and nu 0.2..3, 13 x 13)",
     NULL},
    {"mechanism", fig_mechanism, FIG_3D, 20, 1, FIG_COLUMN_CM, 6.5, NULL, -25, 14, mechanism_specs,
     "the capsule, pendulum, spring and ground at --tau T (default: the end of the\n"
     "run), or --frames N images over the run's last period",
     NULL},
};

enum { NKINDS = sizeof kinds / sizeof kinds[0] };

const fig_kind *fig_kind_find(const char *name)
{
    for (size_t i = 0; i < NKINDS; i++)
        if (!strcmp(kinds[i].name, name))
            return &kinds[i];
    return NULL;
}

size_t fig_kind_count(void)
{
    return NKINDS;
}

const fig_kind *fig_kind_at(size_t i)
{
    return i < NKINDS ? &kinds[i] : NULL;
}

int fig_kind_groups(const fig_kind *k, opt_group groups[FIG_GROUPS])
{
    int n = 0;
    groups[n++] = (opt_group){NULL, fig_figure_specs, 0, NULL};
    if (k->needs & (FIG_VALUES | FIG_RHO_VALUES))
        groups[n++] = (opt_group){NULL, fig_values_specs, 0, NULL};
    if (k->options)
        groups[n++] = (opt_group){"Options of this kind", k->options, 0, NULL};
    if (k->needs & FIG_3D)
        groups[n++] = (opt_group){"View", fig_view_specs, 0, NULL};
    groups[n++] = (opt_group){"Sweep options", cli_sweep_specs, ARG(q.r), NULL};
    groups[n++] = (opt_group){"Run options", cli_run_specs, ARG(q.r), cli_run_help_extra};
    groups[n] = (opt_group){0};
    return n;
}

/* The paper's ranges of a swept parameter (Figs. 3, 8 and the report's response figure), and
 * the values of the displacement figures (Figs. 6 and 11). */
static const struct {
    const char *name;
    double from, to;
    int steps;
    double values[3];
} paper_ranges[] = {{"rho", 0.05, 1.5, 146, {0.9, 1.5, 5}},
                    {"nu", 0.01, 5.1, 510, {0.6, 3.5, 5}},
                    {"omega", 0.2, 3, 57, {1, 1.7, 2.5}}};

/* What a kind needs and was not given, from the preset or the paper, so that every kind runs
 * with only -o: a sweep (the preset's [sweep], else the paper's range of --param, else rho
 * 0.05..1.5 or, for response, omega 0.2..3 up and down following the attractor), the values of
 * a displacement figure, a surface's grid. Called after cli_run_finish. */
static void kind_defaults(const fig_kind *k, fig_options *a)
{
    fig_request *q = &a->q;
    cli_run *r = &q->r;
    int response = k->build == fig_response;
    if ((k->needs & FIG_SWEEP) && !r->have_sweep_param) {
        r->sw.param = params_find(response ? "omega" : k->build == fig_energy ? "nu" : "rho");
        r->have_sweep_param = 1;
        if (response) {
            if (!(r->given & CLI_GIVEN_DIR))
                r->sw.direction = SWEEP_BOTH;
            if (!(r->given & CLI_GIVEN_IC))
                r->sw.ic = SWEEP_FOLLOW;
        }
    }
    int disp = k->build == fig_displacement && !q->nvalues;
    if (disp && !r->have_sweep_param) {
        r->sw.param = params_find("rho");
        r->have_sweep_param = 1;
    }
    if ((k->needs & FIG_SWEEP) || disp) {
        const char *name = params_info((size_t)r->sw.param)->name;
        double v = params_get(&r->p, r->sw.param), from = 0.5 * v, to = 1.5 * v;
        double vals[3] = {0.5 * v, v, 1.5 * v};
        int steps = 51;
        for (size_t i = 0; i < sizeof paper_ranges / sizeof paper_ranges[0]; i++)
            if (!strcmp(paper_ranges[i].name, name)) {
                from = paper_ranges[i].from;
                to = paper_ranges[i].to;
                steps = paper_ranges[i].steps;
                memcpy(vals, paper_ranges[i].values, sizeof vals);
            }
        if (k->needs & FIG_SWEEP) {
            if (isnan(r->sw.from))
                r->sw.from = from;
            if (isnan(r->sw.to))
                r->sw.to = to;
            if (r->sw.steps == 0)
                r->sw.steps = steps;
        } else {
            memcpy(q->values, vals, sizeof vals);
            q->nvalues = 3;
        }
    }
    int by_value = q->x.n > 0 && q->y.n > 0; /* the grid set as map axes (fig_spec) */
    if (k->build == fig_pareto && !by_value) {
        if (!a->xspec)
            a->xspec = "rho:0.05:1.5:21";
        if (!a->yspec)
            a->yspec = "nu:0.01:5.1:21";
    }
    if (k->build == fig_basins && !by_value) {
        if (!a->xspec)
            a->xspec = "theta0:-3.141592653589793:3.141592653589793:41";
        if (!a->yspec)
            a->yspec = "dtheta0:-3:3:41";
    }
    if (k->build == fig_progression_map && !by_value) {
        if (!a->xspec)
            a->xspec = "rho:0.05:1.5:30";
        if (!a->yspec)
            a->yspec = "nu:0.01:5.1:30:log";
    }
    if ((k->needs & FIG_GRID) && !by_value) {
        if (!a->xspec)
            a->xspec = a->yspec && !strncmp(a->yspec, "rho:", 4) ? "nu:0.2:3:13" : "rho:0.3:1.5:13";
        if (!a->yspec)
            a->yspec = !strncmp(a->xspec, "nu:", 3) ? "rho:0.3:1.5:13" : "nu:0.2:3:13";
    }
}

/* Before the preset and --set: the options set by value (as if parsed), then --values of a
 * swept parameter need it named. */
static int figure_check(void *args)
{
    fig_options *a = args;
    const fig_kind *k = a->kind;
    if (a->apply && a->apply(a) != 0)
        return -1;
    char err[512];
    if (k->preset && !a->q.r.have_preset && cli_run_preset(&a->q.r, k->preset, err, sizeof err)) {
        cli_error("figure %s: its preset %s: %s", k->name, k->preset, err);
        return -1;
    }
    if (a->q.nvalues && !a->q.r.have_sweep_param && !(k->needs & FIG_RHO_VALUES)) {
        cli_error("figure %s: --values needs --param NAME", k->name);
        return -1;
    }
    return 0;
}

/* The run and the kind's needs, after the preset and --set; 0, or -1 with the error printed. */
static int figure_prepare(void *args)
{
    fig_options *a = args;
    const fig_kind *k = a->kind;
    fig_request *q = &a->q;
    kind_defaults(k, a);
    if ((k->needs & FIG_SWEEP) && cli_sweep_check(&q->r))
        return -1;
    /* the runs of a figure of runs (not of a sweep or a map, checked as such, nor the
     * analytic ones) */
    if (!(k->needs & (FIG_SWEEP | FIG_GRID | FIG_RHO_VALUES)) &&
        cli_run_work(&q->r, q->nvalues > 0 ? q->nvalues : 1))
        return -1;
    /* a figure holds its trajectories: at most TRAJ_MAX_HELD samples each */
    double held = (double)q->r.rc.samples * (q->r.rc.transient + (double)q->r.rc.periods);
    if (!(k->needs & (FIG_SWEEP | FIG_GRID)) && held > (double)TRAJ_MAX_HELD) {
        cli_error("figure %s: %d samples per period over %d periods is %.3g samples, more than "
                  "the %zu a figure holds: lower --samples or --periods",
                  k->name, q->r.rc.samples, q->r.rc.transient + q->r.rc.periods, held,
                  TRAJ_MAX_HELD);
        return -1;
    }
    if (!(q->dpi > 0))
        q->dpi = 300;
    double wcm = k->wcm, hcm = k->hcm;
    if (k->size)
        k->size(q->nvalues, &wcm, &hcm);
    if (a->size_kind == SIZE_COLUMN || a->size_kind == SIZE_PAGE) {
        double w = a->size_kind == SIZE_COLUMN ? FIG_COLUMN_CM : FIG_PAGE_CM;
        hcm *= w / wcm;
        wcm = w;
    } else if (a->size_kind == SIZE_CM) {
        wcm = a->size_w;
        hcm = a->size_h;
    } else if (a->size_kind == SIZE_PX) {
        wcm = a->size_w / q->dpi * 2.54;
        hcm = a->size_h / q->dpi * 2.54;
    }
    q->wcm = wcm;
    q->hcm = hcm;
    q->w = a->size_kind == SIZE_PX ? (int)a->size_w : (int)lround(wcm / 2.54 * q->dpi);
    q->h = a->size_kind == SIZE_PX ? (int)a->size_h : (int)lround(hcm / 2.54 * q->dpi);
    if (q->w < 100 || q->h < 100 || q->w > 20000 || q->h > 20000 || wcm < 1.5 || hcm < 1.5 ||
        wcm > 70 || hcm > 70) {
        cli_error("figure %s: %.3g x %.3g cm at %g dpi is %d x %d px: give 1.5 to 70 cm and 100 "
                  "to 20000 px a side",
                  k->name, wcm, hcm, q->dpi, q->w, q->h);
        return -1;
    }
    if ((k->needs & FIG_3D) && (q->w > GL3D_MAX_SIZE || q->h > GL3D_MAX_SIZE)) {
        cli_error("figure %s: %d x %d px: 3D figures are at most %dx%d px (a smaller --size or "
                  "--dpi)",
                  k->name, q->w, q->h, GL3D_MAX_SIZE, GL3D_MAX_SIZE);
        return -1;
    }
    if ((k->needs & FIG_NEEDS_VALUES) && !q->nvalues) {
        cli_error("figure %s: give --param NAME --values a,b,c", k->name);
        return -1;
    }
    if (k->needs & FIG_GRID) {
        char what[64];
        snprintf(what, sizeof what, "figure %s", k->name);
        /* the kinds that draw a map of runs on their axes take a log grid (NAME:FROM:TO:N:log) */
        int logs = k->build == fig_curves || k->build == fig_lyapunov_map ||
                   k->build == fig_progression_map;
        if ((a->xspec &&
             (cli_axis_parse_spaced("--x", a->xspec, &q->x, logs ? &q->x_spacing : NULL) ||
              cli_axis_parse_spaced("--y", a->yspec, &q->y, logs ? &q->y_spacing : NULL))) ||
            cli_grid_check(what, CLI_GIVEN_X | CLI_GIVEN_Y, &q->x, &q->y, 2))
            return -1;
    }
    if (isnan(q->az))
        q->az = k->az;
    if (isnan(q->el))
        q->el = k->el;
    return 0;
}

/* The kind's own run length (presets and --transient, --periods override it). */
static void kind_run(void *args)
{
    fig_options *a = args;
    a->q.r.rc.transient = a->kind->transient;
    a->q.r.rc.periods = a->kind->periods;
}

static const cli_output figure_outputs[] = {
    {"-o", ARG(out), CLI_IMAGE, 1}, {"--data", ARG(data), 0, 0}, {0}};

/* Progress of a map on a terminal, when stderr is one. */
static int map_progress_tty(void *user, size_t index, size_t done, size_t total)
{
    (void)index;
    (void)user;
    if ((done % 16 == 0 || done == total) && isatty(2))
        fprintf(stderr, "\rsurface %zu/%zu%s", done, total, done == total ? "\r\033[K" : "");
    return 0;
}

/* How the command's figures run a sweep and show a map's progress. */
static const fig_hooks command_hooks = {cli_sweep_run, map_progress_tty, NULL};

int fig_start(const fig_kind *k, const cmd_entry *e, int argc, char **argv, fig_options *o)
{
    int (*apply)(fig_options *) = o->apply;
    const fig_spec *spec = o->spec;
    const char *preset = o->spec_preset, *out = o->out;
    char *const *sets = o->spec_sets;
    int nsets = o->spec_nsets;
    memset(o, 0, sizeof *o);
    o->kind = k;
    o->q.kind = k->name;
    o->q.az = o->q.el = o->q.tau = NAN;
    o->q.hooks = &command_hooks;
    o->apply = apply;
    o->spec = spec;
    o->spec_preset = preset;
    o->spec_sets = sets;
    o->spec_nsets = nsets;
    o->out = apply ? out : NULL;
    /* figures over many runs are computed as capsule sweep and capsule map compute them */
    cli_command fc = {
        .entry = e,
        .run = ARG(q.r),
        .task = k->needs & (FIG_SWEEP | FIG_GRID) ? CLI_TASK_SWEEP : CLI_TASK_TRAJ,
        .defaults = kind_run,
        .check = figure_check,
        .prepare = figure_prepare,
        .outputs = figure_outputs,
    };
    return cli_start(&fc, argc, argv, o);
}

void fig_options_free(fig_options *o)
{
    cli_run_free(&o->q.r);
}

/* Write image i of res under its name; an exit code, the error printed. */
static int write_image(const fig_result *res, int i, const char *out)
{
    char path[4200], err[512];
    if (res->numbered) {
        const char *dot = strrchr(out, '.');
        int stem = (int)(dot ? dot - out : (long)strlen(out));
        snprintf(path, sizeof path, "%.*s-%04d%s", stem, out, i + 1, dot ? dot : "");
    } else {
        snprintf(path, sizeof path, "%s", out);
    }
    const fig_image *im = &res->img[i];
    if (im->plot) {
        int st = plot_save(im->plot, path, err, sizeof err);
        if (st != PLOT_OK) {
            cli_error("figure: %s", err);
            return (st == PLOT_EFORMAT || st == PLOT_EIO) ? EXIT_USAGE : EXIT_FAIL;
        }
    } else if (fig3d_save(im->fig3d, path, err, sizeof err)) {
        cli_error("figure: %s", err);
        return EXIT_FAIL;
    }
    return EXIT_OK;
}

int fig_make(const fig_kind *k, fig_options *a)
{
    fig_result res;
    memset(&res, 0, sizeof res);
    int st = k->build(&a->q, &res), rc = EXIT_OK;
    if (st != FIG_OK) {
        cli_error("%s", res.msg);
        rc = st == FIG_EUSAGE ? EXIT_USAGE : EXIT_FAIL;
    } else if (a->data && res.have_sweep && cli_write_sweep_csv(a->data, &a->q.r, &res.sweep)) {
        rc = EXIT_FAIL;
    } else {
        for (int i = 0; i < res.nimg && rc == EXIT_OK; i++)
            rc = write_image(&res, i, a->out);
    }
    if (res.note[0])
        cli_error("%s", res.note);
    fig_result_free(&res);
    return rc;
}
