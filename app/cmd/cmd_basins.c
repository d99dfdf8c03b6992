/*
 * capsule basins: which attractor each start of a grid reaches (core/basins.c). The axes are
 * initial-state values (theta0, dtheta0, X0, dX0) or parameters; every cell is a steady-state
 * run from its own start whose periodic orbit is found by Newton's method and compared with the
 * others up to a cyclic shift and the mirror symmetry (core/attractor.c). Writes a CSV with one
 * row per cell, prints the catalogue of attractors (as text or --json) and, with --png, the
 * basins figure (app/fig/fig_basins.c). Progress with the time left goes to stderr on a terminal.
 */
#include "cli.h"
#include "commands.h"
#include "fig.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct basins_args {
    cli_run r;
    basins_config c;
    int have_x, have_y, json, lyap;
    const char *csv, *png;
} basins_args;

static int on_axis(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    basins_args *a = target;
    int x = opt[2] == 'x';
    (void)err;
    (void)len;
    if (cli_map_axis(opt, v[0], x ? &a->c.x : &a->c.y))
        return -1;
    *(x ? &a->have_x : &a->have_y) = 1;
    return 0;
}

static const opt_spec basins_specs[] = {
    {.name = "x",
     .type = OPT_CALL,
     .fn = on_axis,
     .nvalues = 1,
     .arg = "NAME:FROM:TO:N",
     .help = "the first axis: an initial-state value (theta0, dtheta0,\nX0, dX0) or a "
             "parameter, its range and number of values"},
    {.name = "y",
     .type = OPT_CALL,
     .fn = on_axis,
     .nvalues = 1,
     .arg = "NAME:FROM:TO:N",
     .help = "the second axis, likewise"},
    {.name = "threads",
     .type = OPT_INT,
     .arg = "N",
     .offset = offsetof(basins_args, c.threads),
     .lo = 1,
     .hi = 1024,
     .help = "worker threads (default: all cores); results do not\ndepend on it"},
    {.name = "lyapunov-periods",
     .type = OPT_INT,
     .arg = "N",
     .offset = offsetof(basins_args, lyap),
     .lo = 0,
     .hi = 100000,
     .help = "runs without a period: N periods of Benettin's method class\nthem chaotic "
             "(largest exponent > 0.005) or not (default 100;\n0: not classed)"},
    {.name = "starts",
     .type = OPT_INT,
     .arg = "N",
     .offset = offsetof(basins_args, c.starts),
     .lo = 2,
     .hi = 100,
     .help = "the census: every cell (parameter axes) is itself a coarse\nbasin of N x N "
             "starts over theta0 in [-pi, pi] x dtheta0 in\n[-3, 3]; its attractors are told "
             "apart and counted"},
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(basins_args, csv),
     .help = "one row per cell: the two axes, attractor (its id, empty\nwhen none), status, "
             "period, avg_progression (l per period); the census:\nattractors (how many), "
             "kinds, forward_share, no_period_share,\nstopped_share"},
    {.name = "png",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(basins_args, png),
     .help = "the basins figure (.png, .svg or .pdf), a page wide"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(basins_args, json),
     .help = "print the catalogue as {\"attractors\": [...], ...}"},
    {0}};

static const opt_group basins_groups[] = {
    {NULL, basins_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(basins_args, r), cli_run_help_extra},
    {0}};

static void basins_help_tail(FILE *f)
{
    fputs("Ids: P<period><direction>, '+' forward, '-' backward, 's' self-symmetric (its own\n"
          "mirror image under theta -> -theta, X -> -X, tau -> tau + T/2: no net progression),\n"
          "'z' no drift but not self-symmetric; \"#2\" numbers further attractors of one kind.\n"
          "With two initial-state axes every cell has the same parameters and attractors are\n"
          "told apart by their orbits (points at tau = nT up to a cyclic shift, to 1e-5 of the\n"
          "orbit's size); with a parameter axis they can only be grouped by kind, unless\n"
          "--starts N makes every cell a census of N x N starts whose attractors are told\n"
          "apart and counted (how many coexist at those parameters, and which).\n"
          "Example: capsule basins --preset table2-ps2 --set nu=0.1 --transient 60 --periods 40\n"
          "         --x theta0:-3.1416:3.1416:100 --y dtheta0:-3:3:100 --csv b.csv --png b.png\n"
          "         capsule basins --preset table2-ps2 --x rho:0.05:1.5:30 --y nu:0.01:5.1:30\n"
          "         --starts 6 --transient 100 --periods 40 --csv census.csv --png census.png\n",
          f);
}

const cmd_entry cmd_basins_entry = {
    .name = "basins",
    .summary = "which attractor each start of a grid reaches (CSV, PNG, JSON)",
    .usage = "basins --x NAME:FROM:TO:N --y NAME:FROM:TO:N [run options]\n"
             "                      [--threads N] --csv FILE [--png FILE] [--json]",
    .about = "Run every start of an N x N grid of initial-state values or parameters to its\n"
             "steady state, converge to its periodic orbit (Newton's method on the map) and\n"
             "name the attractor it reaches: its period, direction, speed, stick share,\n"
             "multipliers and mirror partner. Runs without a period are classed chaotic or\n"
             "not by their largest Lyapunov exponent; lift-off and divergence keep their\n"
             "status.",
    .groups = basins_groups,
    .help_tail = basins_help_tail,
    .exec = cmd_basins,
};

static const char *cell_status(const basins_cell *c)
{
    attractor_orbit o = {.cls = c->cls, .status = c->status};
    return attractor_class_name(&o);
}

static int write_csv(const char *path, const cli_run *r, const basins_config *c,
                     const basins_result *b)
{
    fileio_file af;
    if (fileio_open(&af, path) != 0) {
        cli_error("--csv %s: cannot write: %s", path, fileio_strerror(errno));
        return -1;
    }
    FILE *f = af.f;
    char tr[192];
    cli_transient_policy(tr, sizeof tr, &r->rc);
    fprintf(f, "# capsule basins: %d x %d, %s, %s tol %g; attractors %s\n", b->nx, b->ny, tr,
            r->rc.opt.method->name, r->rc.opt.tol,
            b->starts > 1     ? "counted per cell by orbit over its starts"
            : b->cat.by_state ? "by orbit"
                              : "by kind");
    const char *xn = params_info((size_t)c->x.param)->name,
               *yn = params_info((size_t)c->y.param)->name;
    if (b->starts > 1)
        fprintf(f, "%s,%s,attractors,kinds,forward_share,no_period_share,stopped_share\n", xn, yn);
    else
        fprintf(f, "%s,%s,attractor,status,period,avg_progression\n", xn, yn);
    for (size_t k = 0; k < (size_t)b->nx * b->ny; k++) {
        const basins_cell *cell = &b->cells[k];
        if (b->starts > 1) {
            fprintf(f, "%.17g,%.17g,%d,%s,%.17g,%.17g,%.17g\n", cell->x, cell->y, cell->coexist,
                    cell->kinds, cell->forward, cell->noperiod, cell->stopped);
            continue;
        }
        fprintf(f, "%.17g,%.17g,%s,%s,%d,%.17g\n", cell->x, cell->y,
                cell->entry >= 0 ? b->cat.e[cell->entry].id : "", cell_status(cell), cell->period,
                cell->avg_progression);
    }
    if (fileio_commit(&af) != 0) {
        cli_error("--csv %s: write failed: %s", path, fileio_strerror(errno));
        return -1;
    }
    return 0;
}

/* A share of every run (the census: of every start of every cell). */
static double share(size_t k, const basins_result *b)
{
    return (double)k / (double)((size_t)b->nx * b->ny * (size_t)b->starts);
}

/* The census: how many cells have n coexisting attractors (n < 9; 8 means 8 or more). */
static void coexistence(const basins_result *b, size_t hist[9])
{
    memset(hist, 0, 9 * sizeof hist[0]);
    for (size_t k = 0; k < (size_t)b->nx * b->ny; k++)
        hist[b->cells[k].coexist < 8 ? b->cells[k].coexist : 8]++;
}

/* The census: the distinct sets of kinds, in order of first appearance, with their cells. */
typedef struct combo {
    const char *kinds;
    size_t cells;
} combo;

static int combos(const basins_result *b, combo *out, int max)
{
    int n = 0;
    for (size_t k = 0; k < (size_t)b->nx * b->ny; k++) {
        int i = 0;
        while (i < n && strcmp(out[i].kinds, b->cells[k].kinds))
            i++;
        if (i == n && n < max)
            out[n++] = (combo){b->cells[k].kinds, 0};
        if (i < n)
            out[i].cells++;
    }
    return n;
}

static size_t forward(const basins_result *b)
{
    size_t fwd = 0;
    for (int k = 0; k < b->cat.n; k++)
        fwd += b->cat.e[k].orbit.direction > 0 ? b->cat.e[k].count : 0;
    return fwd;
}

static void print_axis(FILE *f, const map_axis *a)
{
    fputs("{\"name\": ", f);
    json_string(f, params_info((size_t)a->param)->name);
    fputs(", \"from\": ", f);
    json_number(f, a->from);
    fputs(", \"to\": ", f);
    json_number(f, a->to);
    fprintf(f, ", \"n\": %d}", a->n);
}

static void print_json(const basins_args *a, const basins_result *b)
{
    FILE *f = stdout;
    const cli_run *r = &a->r;
    fputs("{\"x\": ", f);
    print_axis(f, &a->c.x);
    fputs(", \"y\": ", f);
    print_axis(f, &a->c.y);
    fprintf(f,
            ", \"by_state\": %s, \"transient\": %d, \"converge\": %s, \"land\": %s, "
            "\"periods\": %d, \"method\": ",
            b->cat.by_state ? "true" : "false", r->rc.transient, r->rc.converge ? "true" : "false",
            r->rc.converge && r->rc.land ? "true" : "false", r->rc.periods);
    json_string(f, r->rc.opt.method->name);
    fputs(", \"tol\": ", f);
    json_number(f, r->rc.opt.tol);
    fputs(",\n \"params\": ", f);
    json_params(f, &r->p);
    fputs(",\n \"attractors\": [", f);
    for (int k = 0; k < b->cat.n; k++) {
        const attractor_entry *e = &b->cat.e[k];
        const attractor_orbit *o = &e->orbit;
        fputs(k ? ",\n  {\"id\": " : "\n  {\"id\": ", f);
        json_string(f, e->id);
        fprintf(f, ", \"period\": %d, \"direction\": ", o->period);
        json_string(f, o->direction > 0 ? "forward" : o->direction < 0 ? "backward" : "none");
        fputs(", \"avg_progression\": ", f);
        json_number(f, o->drift);
        fputs(", \"avg_progression_cm\": ", f);
        json_number(f, analysis_cm_per_period(&r->p, o->drift));
        fputs(", \"stick_fraction\": ", f);
        json_number(f, o->stick_fraction);
        fputs(", \"share\": ", f);
        json_number(f, share(e->count, b));
        fprintf(f, ", \"count\": %zu, \"mirror_of\": ", e->count);
        if (e->mirror >= 0)
            json_string(f, b->cat.e[e->mirror].id);
        else
            fputs("null", f);
        fprintf(f, ", \"self_symmetric\": %s, \"state\": [", o->symmetric ? "true" : "false");
        double st[4] = {o->pts[0][0], o->pts[0][1], 0.0, o->pts[0][2]};
        for (int i = 0; i < 4; i++) {
            if (i)
                fputs(", ", f);
            json_number(f, st[i]);
        }
        fputs("], \"events\": ", f);
        json_string(f, o->sequence);
        fputs(", \"multipliers\": [", f);
        for (int i = 0; i < 3; i++) {
            fputs(i ? ", {\"re\": " : "{\"re\": ", f);
            json_number(f, o->re[i]);
            fputs(", \"im\": ", f);
            json_number(f, o->im[i]);
            fputs(", \"abs\": ", f);
            json_number(f, o->mod[i]);
            fputs("}", f);
        }
        fprintf(f, "], \"stable\": %s}", o->stable ? "true" : "false");
    }
    fprintf(f,
            "\n ],\n \"cells\": %zu, \"runs\": %zu, \"forward_share\": %.17g, \"no_period\": %zu, "
            "\"chaotic\": %zu, \"stopped\": %zu",
            (size_t)b->nx * b->ny, b->cat.runs, share(forward(b), b), b->cat.noperiod,
            b->cat.chaotic, b->cat.stopped);
    if (b->starts > 1) {
        size_t hist[9];
        coexistence(b, hist);
        fprintf(f, ",\n \"starts_per_cell\": %d, \"coexistence\": [", b->starts);
        for (int n = 0, first = 1; n < 9; n++)
            if (hist[n]) {
                fprintf(f, "%s{\"attractors\": %d, \"cells\": %zu}", first ? "" : ", ", n, hist[n]);
                first = 0;
            }
        combo cb[64];
        int nc = combos(b, cb, 64);
        fputs("],\n \"combinations\": [", f);
        for (int i = 0; i < nc; i++) {
            fputs(i ? ", {\"kinds\": " : "{\"kinds\": ", f);
            json_string(f, cb[i].kinds);
            fprintf(f, ", \"cells\": %zu}", cb[i].cells);
        }
        fputs("]", f);
    }
    fputs("}\n", f);
}

static void print_text(const basins_args *a, const basins_result *b)
{
    const cli_run *r = &a->r;
    char each[64] = "starts";
    if (b->starts > 1)
        snprintf(each, sizeof each, "cells of %d starts each", b->starts);
    char tr[192];
    cli_transient_policy(tr, sizeof tr, &r->rc);
    printf("# basins over %s x %s, %d x %d %s, %s, %s tol %g\n",
           params_info((size_t)a->c.x.param)->name, params_info((size_t)a->c.y.param)->name, b->nx,
           b->ny, each, tr, r->rc.opt.method->name, r->rc.opt.tol);
    printf("# %s; multipliers of the reduced state (theta, theta', X')\n",
           b->starts > 1     ? "census: grouped by kind (speed, multipliers: the first run that "
                               "reached it); each cell counts its own by orbit"
           : b->cat.by_state ? "attractors told apart by their periodic orbits"
                             : "parameters vary: attractors grouped by period and direction");
    printf("%-8s %6s %-9s %12s %15s %7s %7s %-7s %9s  %s\n", "id", "period", "direction",
           "cm/period", "l/period", "stuck", "share", "mirror", "max |mu|", "events");
    for (int k = 0; k < b->cat.n; k++) {
        const attractor_entry *e = &b->cat.e[k];
        const attractor_orbit *o = &e->orbit;
        /* a drift that is zero to rounding (a self-symmetric orbit) printed as 0, not -0.000000;
         * the JSON keeps its digits */
        double drift = o->direction == 0 && fabs(o->drift) < ATTRACTOR_NO_DRIFT ? 0.0 : o->drift;
        printf("%-8s %6d %-9s %12.6f %15.10f %7.4f %6.2f%% %-7s %9.6f  %s\n", e->id, o->period,
               o->direction > 0   ? "forward"
               : o->direction < 0 ? "backward"
                                  : "none",
               analysis_cm_per_period(&r->p, drift), drift, o->stick_fraction,
               100 * share(e->count, b),
               e->mirror == k   ? "self"
               : e->mirror >= 0 ? b->cat.e[e->mirror].id
                                : "-",
               o->mod[0], o->sequence);
    }
    printf("no period %.2f%% (chaotic %.2f%%), stopped %.2f%%; forward %.2f%% of the starts\n",
           100 * share(b->cat.noperiod + b->cat.chaotic, b), 100 * share(b->cat.chaotic, b),
           100 * share(b->cat.stopped, b), 100 * share(forward(b), b));
    if (b->starts > 1) {
        size_t hist[9], cells = (size_t)b->nx * b->ny;
        coexistence(b, hist);
        printf("coexisting attractors per cell (%d starts each):", b->starts);
        for (int n = 0; n < 9; n++)
            if (hist[n])
                printf("  %d%s: %zu cells (%.1f%%)", n, n == 8 ? "+" : "", hist[n],
                       100.0 * (double)hist[n] / (double)cells);
        printf("\n");
        combo cb[64];
        int nc = combos(b, cb, 64);
        for (int i = 0; i < nc; i++)
            printf("  %-24s %6zu cells (%.1f%%)\n", cb[i].kinds[0] ? cb[i].kinds : "(none)",
                   cb[i].cells, 100.0 * (double)cb[i].cells / (double)cells);
    }
}

/* The figure, a page wide, as capsule figure basins draws it. */
static int write_png(const basins_args *a, const basins_result *b)
{
    fig_request q;
    memset(&q, 0, sizeof q);
    q.r = a->r;
    q.kind = "basins";
    q.wcm = FIG_PAGE_CM;
    q.hcm = 13;
    q.dpi = 300;
    q.w = (int)lround(q.wcm / 2.54 * q.dpi);
    q.h = (int)lround(q.hcm / 2.54 * q.dpi);
    q.x = a->c.x;
    q.y = a->c.y;
    fig_result res;
    memset(&res, 0, sizeof res);
    char err[600];
    int rc = 0;
    if (fig_basins_draw(&q, &a->c, b, &res) != FIG_OK) {
        cli_error("--png %s: %s", a->png, res.msg);
        rc = -1;
    } else if (plot_save(res.img[0].plot, a->png, err, sizeof err) != PLOT_OK) {
        cli_error("--png %s", err);
        rc = -1;
    }
    fig_result_free(&res);
    return rc;
}

int cmd_basins(int argc, char **argv)
{
    basins_args a;
    memset(&a, 0, sizeof a);
    cli_run_init(&a.r);
    a.r.task = CLI_TASK_BASINS;
    basins_config_default(&a.c);
    a.c.threads = cli_cores();
    a.lyap = 100;
    cli_run *r = &a.r;
    basins_config *c = &a.c;
    int rc = opt_parse(&cmd_basins_entry, argc, argv, &a, &r->given);
    if (rc != OPT_GO)
        goto out;
    rc = EXIT_USAGE;
    if (!a.have_x || !a.have_y) {
        cli_error("basins: --%s NAME:FROM:TO:N is required", a.have_x ? "y" : "x");
        goto out;
    }
    if (c->x.param == c->y.param) {
        cli_error("basins: --x and --y are both '%s'", params_info((size_t)c->x.param)->name);
        goto out;
    }
    if (c->starts >= 2 &&
        (basins_by_state(c) || c->x.param == params_find("theta0") ||
         c->x.param == params_find("dtheta0") || c->y.param == params_find("theta0") ||
         c->y.param == params_find("dtheta0"))) {
        cli_error("basins: --starts runs theta0 x dtheta0 in every cell: the axes must be "
                  "parameters");
        goto out;
    }
    if (!a.csv) {
        cli_error("basins: --csv FILE is required");
        goto out;
    }
    if (cli_run_finish(r))
        goto out;
    if (cli_engines.writer && fileio_check_writable(a.csv) != 0) {
        cli_error("--csv %s: cannot write there: %s", a.csv, fileio_strerror(errno));
        goto out;
    }
    if (a.png && plot_format_of(a.png) < 0) {
        cli_error("--png %s: the file name must end in .png, .svg or .pdf", a.png);
        goto out;
    }
    if (a.png && cli_engines.writer && fileio_check_writable(a.png) != 0) {
        cli_error("--png %s: cannot write there: %s", a.png, fileio_strerror(errno));
        goto out;
    }
    /* the work at the costliest corner, for every run: the run, Newton's few periods and the
     * pass (about 10 periods of the variational flow), Benettin's periods when no period */
    double runs = (double)c->x.n * c->y.n * (c->starts >= 2 ? (double)c->starts * c->starts : 1);
    double span = r->rc.transient + (double)r->rc.periods + 10 + 2.6 * a.lyap;
    for (int k = 0; k < 4; k++) {
        capsule_params q = r->p;
        params_set(&q, c->x.param, k & 1 ? c->x.to : c->x.from);
        params_set(&q, c->y.param, k & 2 ? c->y.to : c->y.from);
        if (cli_work_check(r, &q, runs, span * params_period(&q),
                           runs * sizeof(attractor_orbit) + runs * sizeof(basins_cell)))
            goto out;
    }
    c->run = r->rc;
    c->run.samples = 0;
    c->attr.opt = r->rc.opt;
    c->attr.chaos_periods = r->p.friction == FRICTION_SIGN ? 0 : a.lyap;
    basins_result b;
    cli_progress cp;
    cli_progress_begin(&cp, "basins", 0);
    cp.tty = cp.tty && cli_engines.writer;
    int st = cli_engines.basins(&r->p, c, &b, cli_progress_points, &cp);
    cli_progress_end(&cp);
    if ((rc = cli_engine_verdict("basins", st)) != 0) {
        basins_result_free(&b);
        goto out;
    }
    rc = EXIT_OK;
    if (!cli_engines.writer) {
        basins_result_free(&b);
        goto out;
    }
    if (write_csv(a.csv, r, c, &b))
        rc = EXIT_FAIL;
    if (a.json)
        print_json(&a, &b);
    else
        print_text(&a, &b);
    if (a.png && write_png(&a, &b))
        rc = EXIT_FAIL;
    basins_result_free(&b);
out:
    cli_run_free(r);
    return rc;
}
