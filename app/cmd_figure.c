/*
 * capsule figure KIND: the command. One table describes every kind (what it needs, its
 * default run length and size, its builder in app/fig_*.c, its help line); the command parses
 * the options into a request, checks the output name (format, writable directory) and the
 * kind's needs before any work, runs the builder, and then does all the talking and writing:
 * the builder's sentence on stderr and its exit code, --data as capsule sweep --csv writes it,
 * and the images (one file, or FILE-0001.ext ... for frames), each written atomically.
 */
#include "cli.h"
#include "commands.h"
#include "fig.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fileio.h"
#include "gl3d.h"

static const fig_kind kinds[] = {
    {"time", fig_time, 0, 20, 10, 1200, 900, NULL, "time histories of theta and X (Fig. 2a, c)"},
    {"phase", fig_phase, FIG_VALUES, 100, 10, 1200, 900, fig_phase_size,
     "phase portraits with Poincare points (Fig. 2b, d); with --values: Figs. 4, 9"},
    {"displacement", fig_displacement, FIG_VALUES | FIG_NEEDS_VALUES, 0, 40, 1200, 900, NULL,
     "X against time for --param NAME --values a,b,c (Figs. 6, 7, 11)"},
    {"well", fig_well, FIG_RHO_VALUES, 0, 1, 1200, 900, NULL,
     "potential U(theta) for rho > 1, = 1, < 1 (Fig. 12)"},
    {"portrait", fig_portrait, FIG_RHO_VALUES, 0, 1, 1500, 600, NULL,
     "phase portraits of the stuck pendulum (Fig. 13)"},
    {"bifurcation", fig_bifurcation, FIG_SWEEP, 100, 100, 1200, 900, NULL,
     "Poincare theta and average progression against a swept parameter (Figs. 3, 8)"},
    {"stickslip", fig_stickslip, 0, 0, 10, 1200, 900, NULL,
     "first and ten cycles with stick intervals and the Eq. 36 margin (Fig. 14)"},
    {"response", fig_response, FIG_SWEEP, 100, 50, 1200, 900, NULL,
     "harmonic-balance amplitude against omega or rho, with simulated amplitudes"},
    {"phase3d", fig_phase3d, FIG_VALUES | FIG_3D, 30, 20, 1200, 900, fig_phase3d_size,
     "X' against X and tau, transient lighter (Figs. 5, 10); --azimuth, --elevation"},
    {"surface", fig_surface, FIG_GRID | FIG_3D, 100, 50, 1200, 900, NULL,
     "average progression over --x NAME:FROM:TO:N and --y NAME:FROM:TO:N, shaded 3D"},
    {"mechanism", fig_mechanism, FIG_3D, 20, 1, 1200, 900, NULL,
     "the capsule, pendulum, spring and ground at --tau T (default: the end of the run);\n"
     "                --frames N: N images FILE-0001.png ... over the run's last period"},
};

enum { NKINDS = sizeof kinds / sizeof kinds[0] };

/* The options of one invocation that are not part of the request itself. */
typedef struct fig_cmd {
    const char *out, *data, *xspec, *yspec;
    int size_given;
} fig_cmd;

static const fig_kind *find_kind(const char *name)
{
    for (size_t i = 0; i < NKINDS; i++)
        if (!strcmp(kinds[i].name, name))
            return &kinds[i];
    return NULL;
}

static void help(FILE *f)
{
    fputs("usage: capsule figure KIND [run options] [sweep options] [--param NAME --values "
          "a,b,c]\n"
          "                      [--size WxH] [--data FILE] -o FILE.png|.svg|.pdf\n"
          "Kinds:\n",
          f);
    for (size_t i = 0; i < NKINDS; i++)
        fprintf(f, "  %-13s %s\n", kinds[i].name, kinds[i].help);
    fputs("Options:\n"
          "  -o, --output FILE    the image; its extension picks PNG, SVG or PDF\n"
          "  --size WxH           size in pixels (points for SVG/PDF); default 1200x900\n"
          "                       (portrait 1500x600; phase with --values: 900 high per 2 rows)\n"
          "  --values a,b,c       values of --param, one curve or row each (up to 8)\n"
          "  --data FILE          bifurcation/response: also write the sweep as capsule sweep "
          "--csv does\n"
          "Each kind has its own default run length (e.g. time 20 + 10 periods, phase 100 + 10);\n"
          "--transient/--periods and presets override it.\n",
          f);
    cli_sweep_help(f);
    cli_run_help(f);
}

static int parse_size(const char *v, int *w, int *h)
{
    char *e;
    long a = strtol(v, &e, 10);
    if (e == v || (*e != 'x' && *e != 'X'))
        return -1;
    const char *s = e + 1;
    long b = strtol(s, &e, 10);
    if (e == s || *e || a < 100 || b < 100 || a > 20000 || b > 20000)
        return -1;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

static int parse_values(const char *v, fig_request *q)
{
    q->nvalues = 0;
    const char *s = v;
    while (*s) {
        char *e;
        double x = strtod(s, &e);
        if (e == s || !isfinite(x) || (*e && *e != ',')) {
            cli_error("--values: '%s' is not a comma-separated list of numbers", v);
            return -1;
        }
        if (q->nvalues == FIG_MAX_VALUES) {
            cli_error("--values: at most %d values", FIG_MAX_VALUES);
            return -1;
        }
        q->values[q->nvalues++] = x;
        s = *e ? e + 1 : e;
    }
    if (!q->nvalues) {
        cli_error("--values: no values given");
        return -1;
    }
    return 0;
}

/* The options after KIND; 0, 1 for --help (printed), -1 with the error printed. */
static int parse_options(int argc, char **argv, fig_request *q, fig_cmd *c)
{
    for (int i = 2; i < argc; i++) {
        int k = cli_run_option(argc, argv, &i, &q->r);
        if (k == 0)
            k = cli_sweep_option(argc, argv, &i, &q->r);
        if (k < 0)
            return -1;
        if (k > 0)
            continue;
        const char *v;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            help(stdout);
            return 1;
        } else if (!strcmp(argv[i], "-o") || !strcmp(argv[i], "--output")) {
            if (!(c->out = cli_value(argc, argv, &i)))
                return -1;
        } else if (!strcmp(argv[i], "--size")) {
            if (!(v = cli_value(argc, argv, &i)))
                return -1;
            if (parse_size(v, &q->w, &q->h)) {
                cli_error("--size: '%s' is not WxH with 100 <= W, H <= 20000", v);
                return -1;
            }
            c->size_given = 1;
        } else if (!strcmp(argv[i], "--values")) {
            if (!(v = cli_value(argc, argv, &i)) || parse_values(v, q))
                return -1;
        } else if (!strcmp(argv[i], "--tau")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--tau", v, &q->tau))
                return -1;
            q->tau_given = 1;
        } else if (!strcmp(argv[i], "--frames")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_int("--frames", v, 1, 10000, &q->frames))
                return -1;
        } else if (!strcmp(argv[i], "--x")) {
            if (!(c->xspec = cli_value(argc, argv, &i)))
                return -1;
        } else if (!strcmp(argv[i], "--y")) {
            if (!(c->yspec = cli_value(argc, argv, &i)))
                return -1;
        } else if (!strcmp(argv[i], "--azimuth")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--azimuth", v, &q->az))
                return -1;
            q->az_given = 1;
        } else if (!strcmp(argv[i], "--elevation")) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--elevation", v, &q->el))
                return -1;
            if (q->el < -90 || q->el > 90) {
                cli_error("--elevation: %g is outside -90..90 degrees", q->el);
                return -1;
            }
            q->el_given = 1;
        } else if (!strcmp(argv[i], "--data")) {
            if (!(c->data = cli_value(argc, argv, &i)))
                return -1;
        } else {
            cli_error("figure: unknown option '%s' (try capsule figure --help)", argv[i]);
            return -1;
        }
    }
    return 0;
}

/* The output names, then the run and the kind's needs; 0, or -1 with the error printed. */
static int check_request(const fig_kind *k, fig_request *q, fig_cmd *c)
{
    if (!c->out) {
        cli_error("figure: give the output file with -o FILE.png|.svg|.pdf");
        return -1;
    }
    if (plot_format_of(c->out) < 0) {
        const char *dot = strrchr(c->out, '.');
        if (dot && !strchr(dot, '/'))
            cli_error("figure: %s: unknown image format '%s' (use .png, .svg or .pdf)", c->out,
                      dot);
        else
            cli_error("figure: %s: no image extension (use .png, .svg or .pdf)", c->out);
        return -1;
    }
    if (atomic_check_writable(c->out) != 0) {
        cli_error("figure: %s: cannot write there: %s", c->out, strerror(errno));
        return -1;
    }
    if (c->data && atomic_check_writable(c->data) != 0) {
        cli_error("figure: --data %s: cannot write there: %s", c->data, strerror(errno));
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
    if (!c->size_given) {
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
        if (!c->xspec || !c->yspec) {
            cli_error("figure %s: give --x NAME:FROM:TO:N and --y NAME:FROM:TO:N", k->name);
            return -1;
        }
        if (cli_map_axis("--x", c->xspec, &q->x) || cli_map_axis("--y", c->yspec, &q->y))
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
static int make(const fig_kind *k, fig_request *q, const fig_cmd *c)
{
    int tty = isatty(2);
    fig_hooks hooks = {cli_sweep_run, map_progress_tty, &tty};
    q->hooks = &hooks;
    fig_result res;
    memset(&res, 0, sizeof res);
    int st = k->build(q, &res), rc = EXIT_OK;
    if (st != FIG_OK) {
        cli_error("%s", res.msg);
        rc = st == FIG_EUSAGE ? EXIT_USAGE : EXIT_FAIL;
    } else if (c->data && res.have_sweep && cli_write_sweep_csv(c->data, &q->r, &res.sweep)) {
        rc = EXIT_FAIL;
    } else {
        for (int i = 0; i < res.nimg && rc == EXIT_OK; i++)
            rc = write_image(&res, i, c->out);
    }
    if (res.note[0])
        cli_error("%s", res.note);
    fig_result_free(&res);
    return rc;
}

int cmd_figure(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        help(argc < 2 ? stderr : stdout);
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
    fig_request q;
    fig_cmd c;
    memset(&q, 0, sizeof q);
    memset(&c, 0, sizeof c);
    cli_run_init(&q.r);
    q.kind = k->name;
    q.r.rc.transient = k->transient;
    q.r.rc.periods = k->periods;
    q.az = -40;
    q.el = 22;
    int rc = EXIT_USAGE, p = parse_options(argc, argv, &q, &c);
    if (p > 0)
        rc = EXIT_OK;
    else if (p == 0 && check_request(k, &q, &c) == 0)
        rc = make(k, &q, &c);
    cli_run_free(&q.r);
    return rc;
}
