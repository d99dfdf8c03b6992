/*
 * capsule figure KIND: the command. One table describes every kind (what it needs, its
 * default run length, size and view, its own options, its builder in app/fig_*.c, its help
 * line). The options are opt.h tables: those of every kind, --values for the kinds that take
 * them, the kind's own, the view of the 3D kinds, the sweep and run options; one parse reads
 * them for the kind named first. The
 * command then checks the output name (format, writable directory) and the kind's needs
 * before any work, runs the builder, and does all the talking and writing: the builder's
 * sentence on stderr and its exit code, --data as capsule sweep --csv writes it, and the
 * images (one file, or FILE-0001.ext ... for frames), each written atomically.
 */
#include "cli.h"
#include "commands.h"
#include "fig.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fileio.h"
#include "gl3d.h"

/* The command's arguments: the request, and what only the command uses. */
typedef struct fig_args {
    fig_request q;
    const char *out, *data, *xspec, *yspec;
    int size_given;
} fig_args;

static int on_size(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    fig_args *a = target;
    char *e;
    long w = strtol(v[0], &e, 10), h = 0;
    int ok = e != v[0] && (*e == 'x' || *e == 'X');
    if (ok) {
        const char *s = e + 1;
        h = strtol(s, &e, 10);
        ok = e != s && !*e && w >= 100 && h >= 100 && w <= 20000 && h <= 20000;
    }
    if (!ok) {
        snprintf(err, len, "%s: '%s' is not WxH with 100 <= W, H <= 20000", opt, v[0]);
        return -1;
    }
    a->q.w = (int)w;
    a->q.h = (int)h;
    a->size_given = 1;
    return 0;
}

static int on_values(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    fig_request *q = &((fig_args *)target)->q;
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

#define ARG(f) offsetof(fig_args, f)

/* Options of every kind. */
static const opt_spec figure_specs[] = {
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
     .arg = "WxH",
     .help = "size in pixels (points for SVG/PDF); default 1200x900\n(portrait 1500x600; phase "
             "with --values: 900 high per 2 rows)"},
    {0}};

/* Of the kinds that draw a row or curve per value. */
static const opt_spec values_specs[] = {
    {.name = "values",
     .type = OPT_CALL,
     .fn = on_values,
     .nvalues = 1,
     .arg = "a,b,c",
     .help = "values of --param, one curve or row each (up to 8)"},
    {0}};

/* The view of the 3D kinds. */
static const opt_spec view_specs[] = {{.name = "azimuth",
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
static const opt_spec data_specs[] = {{.name = "data",
                                       .type = OPT_STRING,
                                       .arg = "FILE",
                                       .offset = ARG(data),
                                       .help = "also write the sweep as capsule sweep --csv does"},
                                      {0}};
static const opt_spec grid_specs[] = {
    {.name = "x",
     .type = OPT_STRING,
     .arg = "NAME:FROM:TO:N",
     .offset = ARG(xspec),
     .help = "the parameter across, its range and number of values"},
    {.name = "y",
     .type = OPT_STRING,
     .arg = "NAME:FROM:TO:N",
     .offset = ARG(yspec),
     .help = "the parameter along"},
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

static const fig_kind kinds[] = {
    {"time", fig_time, 0, 20, 10, 1200, 900, NULL, 0, 0, NULL,
     "time histories of theta and X (Fig. 2a, c)"},
    {"phase", fig_phase, FIG_VALUES, 100, 10, 1200, 900, fig_phase_size, 0, 0, NULL,
     "phase portraits with Poincare points (Fig. 2b, d); with --values: Figs. 4, 9"},
    {"displacement", fig_displacement, FIG_VALUES | FIG_NEEDS_VALUES, 0, 40, 1200, 900, NULL, 0, 0,
     NULL, "X against time for --param NAME --values a,b,c (Figs. 6, 7, 11)"},
    {"well", fig_well, FIG_RHO_VALUES, 0, 1, 1200, 900, NULL, 0, 0, NULL,
     "potential U(theta) for rho > 1, = 1, < 1 (Fig. 12)"},
    {"portrait", fig_portrait, FIG_RHO_VALUES, 0, 1, 1500, 600, NULL, 0, 0, NULL,
     "phase portraits of the stuck pendulum (Fig. 13)"},
    {"bifurcation", fig_bifurcation, FIG_SWEEP, 100, 100, 1200, 900, NULL, 0, 0, data_specs,
     "Poincare theta and average progression against a swept parameter (Figs. 3, 8)"},
    {"stickslip", fig_stickslip, 0, 0, 10, 1200, 900, NULL, 0, 0, NULL,
     "first and ten cycles with stick intervals and the Eq. 36 margin (Fig. 14)"},
    {"response", fig_response, FIG_SWEEP, 100, 50, 1200, 900, NULL, 0, 0, data_specs,
     "harmonic-balance amplitude against omega or rho, with simulated amplitudes"},
    {"phase3d", fig_phase3d, FIG_VALUES | FIG_3D, 30, 20, 1200, 900, fig_phase3d_size, -40, 22,
     NULL, "X' against X and tau, transient lighter (Figs. 5, 10)"},
    {"surface", fig_surface, FIG_GRID | FIG_3D, 100, 50, 1200, 900, NULL, -40, 22, grid_specs,
     "average progression over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N, shaded 3D"},
    {"mechanism", fig_mechanism, FIG_3D, 20, 1, 1200, 900, NULL, -25, 14, mechanism_specs,
     "the capsule, pendulum, spring and ground at --tau T (default: the end of the\n"
     "run), or --frames N images over the run's last period"},
};

enum { NKINDS = sizeof kinds / sizeof kinds[0] };

static const fig_kind *find_kind(const char *name)
{
    for (size_t i = 0; i < NKINDS; i++)
        if (!strcmp(kinds[i].name, name))
            return &kinds[i];
    return NULL;
}

/* One kind's line in the list: its name and help, then its own options. */
static void kind_help(FILE *f, const fig_kind *k)
{
    const char *h = k->help;
    fprintf(f, "  %-13s ", k->name);
    for (const char *nl; (nl = strchr(h, '\n')); h = nl + 1)
        fprintf(f, "%.*s\n%16s", (int)(nl - h), h, "");
    fprintf(f, "%s\n", h);
    for (int g = 0; g < 2; g++)
        for (const opt_spec *s = g ? (k->needs & FIG_3D ? view_specs : NULL) : k->options;
             s && s->name; s++) {
            char t[160];
            opt_spec_text(s, t, sizeof t);
            fprintf(f, "%16s%-22s %s\n", "", t, s->help);
        }
}

static void kinds_help(FILE *f)
{
    fputs("Kinds (capsule figure KIND --help: the options of one):\n", f);
    for (size_t i = 0; i < NKINDS; i++)
        kind_help(f, &kinds[i]);
    fputs("Each kind has its own default run length (e.g. time 20 + 10 periods, phase 100 + 10);\n"
          "--transient/--periods and presets override it.\n",
          f);
}

static const opt_group figure_groups[] = {
    {NULL, figure_specs, 0, NULL},
    {NULL, values_specs, 0, kinds_help},
    {"Sweep options", cli_sweep_specs, ARG(q.r), NULL},
    {"Run options", cli_run_specs, ARG(q.r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_figure_entry = {
    .name = "figure",
    .summary = "one figure (PNG, SVG or PDF) of an analysis",
    .usage = "figure KIND [run options] [sweep options] [--param NAME --values a,b,c]\n"
             "                      [--size WxH] [kind options] -o FILE.png|.svg|.pdf",
    .about = "Draw one of the program's figures, each matching one of the paper's, into an\n"
             "image file (written under a temporary name and renamed).",
    .groups = figure_groups,
    .exec = cmd_figure,
};

/* The output names, then the run and the kind's needs; 0, or -1 with the error printed. */
static int check_request(const fig_kind *k, fig_args *a)
{
    fig_request *q = &a->q;
    if (!a->out) {
        cli_error("figure: give the output file with -o FILE.png|.svg|.pdf");
        return -1;
    }
    if (plot_format_of(a->out) < 0) {
        const char *dot = strrchr(a->out, '.');
        if (dot && !strchr(dot, '/'))
            cli_error("figure: %s: unknown image format '%s' (use .png, .svg or .pdf)", a->out,
                      dot);
        else
            cli_error("figure: %s: no image extension (use .png, .svg or .pdf)", a->out);
        return -1;
    }
    if (fileio_check_writable(a->out) != 0) {
        cli_error("figure: %s: cannot write there: %s", a->out, strerror(errno));
        return -1;
    }
    if (a->data && fileio_check_writable(a->data) != 0) {
        cli_error("figure: --data %s: cannot write there: %s", a->data, strerror(errno));
        return -1;
    }
    if (q->nvalues && !q->r.have_sweep_param && !(k->needs & FIG_RHO_VALUES)) {
        cli_error("figure %s: --values needs --param NAME", k->name);
        return -1;
    }
    if (cli_run_finish(&q->r))
        return -1;
    if ((k->needs & FIG_SWEEP) && cli_sweep_check(&q->r))
        return -1;
    if (!a->size_given) {
        q->w = k->w;
        q->h = k->h;
        if (k->size)
            k->size(q->nvalues, &q->w, &q->h);
    }
    if ((k->needs & FIG_3D) && (q->w > GL3D_MAX_SIZE || q->h > GL3D_MAX_SIZE)) {
        cli_error("figure %s: --size %dx%d: 3D figures are at most %dx%d px", k->name, q->w, q->h,
                  GL3D_MAX_SIZE, GL3D_MAX_SIZE);
        return -1;
    }
    if ((k->needs & FIG_NEEDS_VALUES) && !q->nvalues) {
        cli_error("figure %s: give --param NAME --values a,b,c", k->name);
        return -1;
    }
    if (k->needs & FIG_GRID) {
        if (!a->xspec || !a->yspec) {
            cli_error("figure %s: give --x NAME:FROM:TO:N and --y NAME:FROM:TO:N", k->name);
            return -1;
        }
        if (cli_map_axis("--x", a->xspec, &q->x) || cli_map_axis("--y", a->yspec, &q->y))
            return -1;
        if (q->x.param == q->y.param) {
            cli_error("figure %s: --x and --y are both '%s'", k->name,
                      params_info((size_t)q->x.param)->name);
            return -1;
        }
        if (q->x.n < 2 || q->y.n < 2) {
            cli_error("figure %s: a surface needs at least 2 values on each axis", k->name);
            return -1;
        }
    }
    if (isnan(q->az))
        q->az = k->az;
    if (isnan(q->el))
        q->el = k->el;
    return 0;
}

/* Progress of a map on a terminal (user: whether stderr is one). */
static int map_progress_tty(void *user, size_t done, size_t total)
{
    if (*(const int *)user && (done % 16 == 0 || done == total))
        fprintf(stderr, "\rsurface %zu/%zu%s", done, total, done == total ? "\r\033[K" : "");
    return 0;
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

/* Build the figure and write what it made; an exit code. */
static int make(const fig_kind *k, fig_args *a)
{
    int tty = isatty(2);
    fig_hooks hooks = {cli_sweep_run, map_progress_tty, &tty};
    a->q.hooks = &hooks;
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

/* The command entry of one kind: the common options, --values if it takes them, its own, the
 * view of a 3D kind, the sweep and run options (groups has room for 7). */
static cmd_entry kind_entry(const fig_kind *k, opt_group *groups, char *name, size_t nlen,
                            char *usage, size_t len)
{
    cmd_entry e = cmd_figure_entry;
    int n = 0;
    groups[n++] = (opt_group){NULL, figure_specs, 0, NULL};
    if (k->needs & (FIG_VALUES | FIG_RHO_VALUES))
        groups[n++] = (opt_group){NULL, values_specs, 0, NULL};
    if (k->options)
        groups[n++] = (opt_group){"Options of this kind", k->options, 0, NULL};
    if (k->needs & FIG_3D)
        groups[n++] = (opt_group){"View", view_specs, 0, NULL};
    groups[n++] = figure_groups[2];
    groups[n++] = figure_groups[3];
    groups[n] = (opt_group){0};
    snprintf(usage, len,
             "figure %s [run options] [sweep options] [--size WxH] [options of this kind]\n"
             "                      -o FILE.png|.svg|.pdf",
             k->name);
    snprintf(name, nlen, "figure %s", k->name); /* errors say "try capsule figure KIND --help" */
    e.name = name;
    e.usage = usage;
    e.about = k->help;
    e.groups = groups;
    return e;
}

int cmd_figure(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        opt_help(argc < 2 ? stderr : stdout, &cmd_figure_entry);
        return argc < 2 ? EXIT_USAGE : EXIT_OK;
    }
    const fig_kind *k = find_kind(argv[1]);
    if (!k) {
        char list[256] = "";
        for (size_t i = 0; i < NKINDS; i++) {
            strcat(list, i ? ", " : "");
            strcat(list, kinds[i].name);
        }
        cli_error("figure: unknown kind '%s' (known: %s)", argv[1], list);
        return EXIT_USAGE;
    }
    fig_args a;
    memset(&a, 0, sizeof a);
    cli_run_init(&a.q.r);
    a.q.kind = k->name;
    a.q.r.rc.transient = k->transient;
    a.q.r.rc.periods = k->periods;
    /* figures over many runs are computed as capsule sweep and capsule map compute them */
    if (k->needs & (FIG_SWEEP | FIG_GRID))
        a.q.r.task = CLI_TASK_SWEEP;
    a.q.az = a.q.el = a.q.tau = NAN;
    opt_group groups[7];
    char name[64], usage[256];
    cmd_entry e = kind_entry(k, groups, name, sizeof name, usage, sizeof usage);
    /* argv[1] (the kind) stands where opt_parse expects the command's name */
    int rc = opt_parse(&e, argc - 1, argv + 1, &a, &a.q.r.given);
    if (rc == OPT_GO)
        rc = check_request(k, &a) ? EXIT_USAGE : make(k, &a);
    cli_run_free(&a.q.r);
    return rc;
}
