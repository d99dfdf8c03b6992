/*
 * capsule basins: which attractor each start of a grid reaches (core/basins.c). The axes are
 * initial-state values (theta0, dtheta0, X0, dX0) or parameters; every cell is a steady-state
 * run from its own start whose periodic orbit is found by Newton's method and compared with the
 * others up to a cyclic shift and the mirror symmetry (core/attractor.c). Writes a CSV with one
 * row per cell, prints the catalogue of attractors (as text or --json) and, with --png, the
 * basins figure (app/fig/fig_basins.c). Progress with the time left goes to stderr on a terminal.
 */
#include "cli.h"
#include "cli_energy.h"
#include "commands.h"
#include "fig.h"
#include "fileio.h"
#include "status.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct basins_args {
    cli_run r;
    basins_config c;
    int json, lyap;
    const char *csv, *png;
} basins_args;

static const opt_spec basins_specs[] = {
    CLI_AXIS_SPEC("x", offsetof(basins_args, c.x), CLI_GIVEN_X,
                  "the first axis: an initial-state value (theta0, dtheta0,\nX0, dX0) or a "
                  "parameter, its range and number of values"),
    CLI_AXIS_SPEC("y", offsetof(basins_args, c.y), CLI_GIVEN_Y, "the second axis, likewise"),
    CLI_THREADS_SPEC(offsetof(basins_args, c.threads)),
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
     .help = "one row per cell: the two axes, attractor (its id, nan\nwhen none), status, "
             "period, avg_progression (l per period); the census:\nattractors (how many), "
             "kinds, forward_share, no_period_share,\nstopped_share. The settings and the "
             "columns' units go to FILE.json\nbeside it (FILE.csv: FILE.json), or with --json "
             "to its output"},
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

/* What the sidecar adds: the grid, the census's starts and how attractors are told apart. */
typedef struct sidecar_extra {
    const basins_config *c;
    const basins_result *b;
} sidecar_extra;

static void sidecar_more(json_writer *w, const void *user)
{
    const sidecar_extra *x = user;
    cli_sidecar_axes(w, &x->c->x, &x->c->y);
    json_int(w, "rows", (long long)x->b->nx * x->b->ny);
    json_int(w, "starts", x->b->starts);
    json_str(w, "attractors",
             x->b->starts > 1     ? "counted per cell by orbit over its starts"
             : x->b->cat.by_state ? "by orbit"
                                  : "by kind");
}

static int write_csv(const char *path, const cli_run *r, const basins_config *c,
                     const basins_result *b, int sidecar, int argc, char **argv)
{
    char header[256];
    const char *xn = params_info((size_t)c->x.param)->name,
               *yn = params_info((size_t)c->y.param)->name;
    if (b->starts > 1)
        snprintf(header, sizeof header,
                 "%s,%s,attractors,kinds,forward_share,no_period_share,stopped_share\n", xn, yn);
    else
        snprintf(header, sizeof header,
                 "%s,%s,attractor,status,period,avg_progression_l,avg_progression_cm\n", xn, yn);
    fileio_file af;
    if (cli_file_open(&af, "--csv", path) != 0)
        return -1;
    FILE *f = af.f;
    fputs(header, f);
    for (size_t k = 0; k < (size_t)b->nx * b->ny; k++) {
        const basins_cell *cell = &b->cells[k];
        if (b->starts > 1 && cell->status == CAP_CANCELLED) {
            fprintf(f, "%.17g,%.17g,nan,cancelled,nan,nan,nan\n", cell->x, cell->y);
            continue;
        }
        if (b->starts > 1) {
            fprintf(f, "%.17g,%.17g,%d,%s,%.17g,%.17g,%.17g\n", cell->x, cell->y, cell->coexist,
                    cell->kinds[0] ? cell->kinds : "nan", cell->forward, cell->noperiod,
                    cell->stopped);
            continue;
        }
        capsule_params q = r->p;
        params_set(&q, c->x.param, cell->x);
        params_set(&q, c->y.param, cell->y);
        fprintf(f, "%.17g,%.17g,%s,%s,%d,%.17g,%.17g\n", cell->x, cell->y,
                cell->entry >= 0 ? b->cat.e[cell->entry].id : "nan", cell_status(cell),
                cell->period, cell->avg_progression,
                analysis_cm_per_period(&q, cell->avg_progression));
    }
    if (cli_file_commit(&af, "--csv", path) != 0)
        return -1;
    if (!sidecar)
        return 0;
    sidecar_extra x = {c, b};
    cli_sidecar_info si = {argc, argv, version_string(), r, header, sidecar_more, &x};
    return cli_sidecar(path, &si);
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

static void print_axis(json_writer *w, const char *key, const map_axis *a)
{
    json_object(w, key, JSON_INLINE);
    json_str(w, "name", params_info((size_t)a->param)->name);
    json_num(w, "from", a->from);
    json_num(w, "to", a->to);
    json_int(w, "n", a->n);
    json_end(w);
}

static void print_attractor(json_writer *w, const basins_result *b, const capsule_params *p,
                            const attractor_entry *e)
{
    const attractor_orbit *o = &e->orbit;
    json_object(w, NULL, JSON_INLINE);
    json_str(w, "id", e->id);
    json_int(w, "period", o->period);
    json_str(w, "direction", o->direction > 0 ? "forward" : o->direction < 0 ? "backward" : "none");
    json_num(w, "avg_progression", o->drift);
    json_num(w, "avg_progression_cm", analysis_cm_per_period(p, o->drift));
    json_num(w, "stick_fraction", o->stick_fraction);
    json_num(w, "share", share(e->count, b));
    json_int(w, "count", (long long)e->count);
    json_str(w, "mirror_of", e->mirror >= 0 ? b->cat.e[e->mirror].id : NULL);
    json_bool(w, "self_symmetric", o->symmetric);
    double st[4] = {o->pts[0][0], o->pts[0][1], 0.0, o->pts[0][2]};
    json_nums(w, "state", st, 4);
    json_str(w, "events", o->sequence);
    cli_json_multipliers(w, "multipliers", o->re, o->im, o->mod, 3);
    json_bool(w, "stable", o->stable);
    cli_json_energy(w, "energy", &o->energy);
    json_end(w);
}

/* The census: cells by number of coexisting attractors, and the combinations of kinds. */
static void print_census(json_writer *w, const basins_result *b)
{
    size_t hist[9];
    coexistence(b, hist);
    json_int(w, "starts_per_cell", b->starts);
    json_array(w, "coexistence", JSON_INLINE);
    for (int n = 0; n < 9; n++)
        if (hist[n]) {
            json_object(w, NULL, JSON_INLINE);
            json_int(w, "attractors", n);
            json_int(w, "cells", (long long)hist[n]);
            json_end(w);
        }
    json_end(w);
    combo cb[64];
    int nc = combos(b, cb, 64);
    json_array(w, "combinations", JSON_INLINE);
    for (int i = 0; i < nc; i++) {
        json_object(w, NULL, JSON_INLINE);
        json_str(w, "kinds", cb[i].kinds);
        json_int(w, "cells", (long long)cb[i].cells);
        json_end(w);
    }
    json_end(w);
}

static void print_json(const basins_args *a, const basins_result *b)
{
    const cli_run *r = &a->r;
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    print_axis(&w, "x", &a->c.x);
    print_axis(&w, "y", &a->c.y);
    json_bool(&w, "by_state", b->cat.by_state);
    cli_json_engine_run(&w, r);
    json_array(&w, "attractors", JSON_LINES);
    for (int k = 0; k < b->cat.n; k++)
        print_attractor(&w, b, &r->p, &b->cat.e[k]);
    json_end(&w);
    json_int(&w, "cells", (long long)b->nx * b->ny);
    json_int(&w, "runs", (long long)b->cat.runs);
    json_num(&w, "forward_share", share(forward(b), b));
    json_int(&w, "no_period", (long long)b->cat.noperiod);
    json_int(&w, "chaotic", (long long)b->cat.chaotic);
    json_int(&w, "stopped", (long long)b->cat.stopped);
    if (b->starts > 1)
        print_census(&w, b);
    json_end(&w);
    json_finish(&w);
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
    printf("%-8s %6s %-9s %12s %15s %7s %7s %-7s %9s %10s %9s  %s\n", "id", "period", "direction",
           "cm/period", "l/period", "stuck", "share", "mirror", "max |mu|", "power (W)", "COT",
           "events");
    for (int k = 0; k < b->cat.n; k++) {
        const attractor_entry *e = &b->cat.e[k];
        const attractor_orbit *o = &e->orbit;
        /* a drift that is zero to rounding (a self-symmetric orbit) printed as 0, not -0.000000;
         * the JSON keeps its digits */
        double drift = o->direction == 0 && fabs(o->drift) < ATTRACTOR_NO_DRIFT ? 0.0 : o->drift;
        printf("%-8s %6d %-9s %12.6f %15.10f %7.4f %6.2f%% %-7s %9.6f %10.6f %9.5g  %s\n", e->id,
               o->period,
               o->direction > 0   ? "forward"
               : o->direction < 0 ? "backward"
                                  : "none",
               analysis_cm_per_period(&r->p, drift), drift, o->stick_fraction,
               100 * share(e->count, b),
               e->mirror == k   ? "self"
               : e->mirror >= 0 ? b->cat.e[e->mirror].id
                                : "-",
               o->mod[0], o->energy.valid ? o->energy.power_W : NAN,
               o->energy.valid ? o->energy.cost : NAN, o->sequence);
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

static void basins_defaults(void *args)
{
    basins_args *a = args;
    basins_config_default(&a->c);
    a->c.threads = cli_cores();
    a->lyap = 100;
}

static int basins_check(void *args)
{
    basins_args *a = args;
    const basins_config *c = &a->c;
    if (cli_grid_check("basins", a->r.given, &c->x, &c->y, 1))
        return -1;
    if (c->starts >= 2 &&
        (basins_by_state(c) || c->x.param == params_find("theta0") ||
         c->x.param == params_find("dtheta0") || c->y.param == params_find("theta0") ||
         c->y.param == params_find("dtheta0"))) {
        cli_error("basins: --starts runs theta0 x dtheta0 in every cell: the axes must be "
                  "parameters");
        return -1;
    }
    return 0;
}

/* The work at the costliest corner, for every run: the run, Newton's few periods and the pass
 * (about 10 periods of the variational flow), Benettin's periods when no period. */
static int basins_prepare(void *args)
{
    basins_args *a = args;
    const cli_run *r = &a->r;
    const basins_config *c = &a->c;
    double runs = (double)c->x.n * c->y.n * (c->starts >= 2 ? (double)c->starts * c->starts : 1);
    double span = r->rc.transient + (double)r->rc.periods + 10 + 2.6 * a->lyap;
    return cli_grid_work(r, &c->x, &c->y, runs, span,
                         runs * sizeof(attractor_orbit) + runs * sizeof(basins_cell));
}

static const cli_output basins_outputs[] = {{"--csv", offsetof(basins_args, csv), 0, 1},
                                            {"--png", offsetof(basins_args, png), CLI_IMAGE, 0},
                                            {0}};

static const cli_command basins_command = {
    .entry = &cmd_basins_entry,
    .run = offsetof(basins_args, r),
    .task = CLI_TASK_BASINS,
    .flags = CLI_EXACT | CLI_JSON, /* the attractors' multipliers: stability's rule */
    .defaults = basins_defaults,
    .check = basins_check,
    .prepare = basins_prepare,
    .outputs = basins_outputs,
    .json = offsetof(basins_args, json),
};

int cmd_basins(int argc, char **argv)
{
    basins_args a;
    memset(&a, 0, sizeof a);
    cli_run *r = &a.r;
    basins_config *c = &a.c;
    int rc = cli_start(&basins_command, argc, argv, &a);
    if (rc != OPT_GO)
        goto out;
    c->run = r->rc;
    c->run.samples = 0;
    c->attr.opt = r->rc.opt;
    c->attr.chaos_periods = a.lyap; /* friction=sign is refused (CLI_EXACT) */
    c->backend = cli_engines.backend;
    basins_result b;
    cli_progress cp;
    cli_progress_begin(&cp, "basins", 0);
    cp.tty = cp.tty && cli_engines.writer;
    int st = basins_run(&r->p, c, &b, cli_progress_points, &cp), stopped;
    cli_progress_end(&cp);
    if ((rc = cli_engine_verdict("basins", st, &stopped)) != 0) {
        basins_result_free(&b);
        goto out;
    }
    if (stopped) {
        size_t n = (size_t)b.nx * b.ny, done = 0;
        for (size_t k = 0; k < n; k++)
            done += b.cells[k].status != CAP_CANCELLED;
        cli_error("basins interrupted: %zu of %zu cells done, written with the attractors they "
                  "reached (the others: status cancelled)",
                  done, n);
    }
    rc = EXIT_OK;
    if (!cli_engines.writer) {
        basins_result_free(&b);
        goto out;
    }
    if (write_csv(a.csv, r, c, &b, !a.json, argc, argv))
        rc = EXIT_FAIL;
    if (a.json)
        print_json(&a, &b);
    else
        print_text(&a, &b);
    if (a.png && write_png(&a, &b))
        rc = EXIT_FAIL;
    if (stopped)
        rc = stopped;
    basins_result_free(&b);
out:
    cli_run_free(r);
    return rc;
}
