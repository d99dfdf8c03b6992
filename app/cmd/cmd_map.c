/*
 * capsule map: the average progression per period over a grid of two parameters, every point
 * an independent run from the initial state, in parallel over all points (core/map.c). Writes
 * a CSV with one row per point and, with --png, a heat map with a colour bar. With --stability
 * each point also gets the largest |Floquet multiplier| and Lyapunov exponent (core/stability.c).
 */
#include "cli.h"
#include "cli_energy.h"
#include "commands.h"
#include "fileio.h"
#include "heatmap.h"
#include "map.h"
#include "plot.h"
#include "status.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* The CSV's header row (one line, no comment before it: the settings go to the sidecar). */
static void csv_header(char *buf, size_t len, const map_config *c)
{
    snprintf(buf, len,
             "%s,%s,avg_progression_l,avg_progression_cm,stick_fraction,theta_min,theta_max,"
             "period,status,attractor%s,transient,residual," CLI_ENERGY_CSV_HEADER "\n",
             params_info((size_t)c->x.param)->name, params_info((size_t)c->y.param)->name,
             c->stability ? ",max_multiplier,lyapunov_max" : "");
}

static void sidecar_more(json_writer *w, const void *user)
{
    const map_config *c = user;
    cli_sidecar_axes(w, &c->x, &c->y);
    json_int(w, "rows", (long long)c->x.n * c->y.n);
}

static int write_csv(const char *path, const cli_run *r, const map_config *c, const map_result *m,
                     int argc, char **argv)
{
    char header[512];
    csv_header(header, sizeof header, c);
    fileio_file af;
    if (cli_file_open(&af, "--csv", path) != 0)
        return -1;
    FILE *f = af.f;
    fputs(header, f);
    for (size_t k = 0; k < (size_t)m->nx * m->ny; k++) {
        const map_point *pt = &m->pts[k];
        capsule_params p = r->p;
        params_set(&p, c->x.param, pt->x);
        params_set(&p, c->y.param, pt->y);
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%s,%s", pt->x, pt->y,
                pt->s.avg_progression, analysis_cm_per_period(&p, pt->s.avg_progression),
                pt->s.stick_fraction, pt->s.theta_min, pt->s.theta_max, pt->s.period,
                cap_status_name(pt->s.status), pt->attractor.id[0] ? pt->attractor.id : "nan");
        if (c->stability)
            fprintf(f, ",%.17g,%.17g", pt->max_multiplier, pt->lyapunov_max);
        fprintf(f, ",%d,%.3g,", pt->s.transient_used, pt->s.residual);
        cli_energy_csv(f, &pt->s.energy);
        fputc('\n', f);
    }
    if (cli_file_commit(&af, "--csv", path) != 0)
        return -1;
    cli_sidecar_info si = {argc, argv, version_string(), r, header, sidecar_more, c};
    return cli_sidecar(path, &si);
}

typedef struct map_args {
    cli_run r;
    map_config c;
    const char *csv, *png;
    int value; /* --value: enum map_value, 0: not given */
} map_args;

/* What --png colours each point by. */
enum map_value { MAP_PROGRESSION = 1, MAP_COST, MAP_POWER };
static const int value_values[] = {MAP_PROGRESSION, MAP_COST, MAP_POWER};

/* The heat map of --png: the progression (cm per period), the cost of transport (+inf where it
 * does not travel, hatched) or the input power (W) of every point; failed runs grey. */
static int write_png(const char *png, const cli_run *r, const map_config *c, const map_result *m,
                     int value)
{
    size_t n = (size_t)m->nx * m->ny;
    double *z = malloc(n * sizeof *z);
    char err[512], xl[96], yl[96], title[320];
    const param_info *px = params_info((size_t)c->x.param), *py = params_info((size_t)c->y.param);
    snprintf(xl, sizeof xl, "%s [%s]", px->name, px->unit);
    snprintf(yl, sizeof yl, "%s [%s]", py->name, py->unit);
    const char *what = value == MAP_COST    ? "cost of transport"
                       : value == MAP_POWER ? "average input power"
                                            : "average progression";
    const char *unit = value == MAP_COST    ? "cost of transport W_in / ((M + m) g Δx)"
                       : value == MAP_POWER ? "input power (W)"
                                            : "cm per period";
    const char *who = r->have_preset ? r->ps.name : "defaults";
    if (r->rc.converge)
        snprintf(title, sizeof title, "%s, converged steady states (%s)", what, who);
    else
        snprintf(title, sizeof title, "%s, %d + %d periods (%s)", what, r->rc.transient,
                 r->rc.periods, who);
    for (size_t k = 0; z && k < n; k++) {
        const map_point *pt = &m->pts[k];
        capsule_params p = r->p;
        params_set(&p, c->x.param, pt->x);
        params_set(&p, c->y.param, pt->y);
        z[k] = NAN;
        if (pt->s.status != CAP_OK)
            continue;
        if (value == MAP_PROGRESSION)
            z[k] = analysis_cm_per_period(&p, pt->s.avg_progression);
        else if (pt->s.energy.valid)
            z[k] = value == MAP_POWER     ? pt->s.energy.power_W
                   : pt->s.energy.travels ? pt->s.energy.cost
                                          : HUGE_VAL;
    }
    heatmap_spec hs = {z,
                       m->nx,
                       m->ny,
                       c->x.from,
                       c->x.to,
                       c->y.from,
                       c->y.to,
                       xl,
                       yl,
                       unit,
                       title,
                       0,
                       0,
                       0,
                       value == MAP_PROGRESSION,
                       value == MAP_COST,
                       value != MAP_PROGRESSION ? "does not travel" : NULL};
    int bad = !z || heatmap_png(&hs, png, err, sizeof err);
    if (bad)
        cli_error("--png %s", z ? err : "out of memory");
    free(z);
    return bad ? -1 : 0;
}

static const opt_spec map_specs[] = {
    CLI_AXIS_SPEC("x", offsetof(map_args, c.x), CLI_GIVEN_X,
                  "the first parameter, its range and number of values"),
    CLI_AXIS_SPEC("y", offsetof(map_args, c.y), CLI_GIVEN_Y, "the second parameter, likewise"),
    CLI_THREADS_SPEC(offsetof(map_args, c.threads)),
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(map_args, csv),
     .help = "one row per point: x, y, average progression (l and cm),\nstick fraction, theta "
             "range, period, status, attractor (its\nkind: P1+ forward, P1- backward, P1s "
             "self-symmetric), transient\nperiods used, residual reached (nan: none estimated), "
             "the energy\nper period: W_in_mgl, W_damp_mgl, W_fric_mgl, energy_balance_rel,\n"
             "W_in_J, power_W, cost_of_transport (inf: no travel),\nspeed_per_watt_m_s_W "
             "(docs/MODEL.md 3.0). The settings and the columns'\nunits go to FILE.json beside "
             "it (FILE.csv: FILE.json)"},
    {.name = "png",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(map_args, png),
     .help = "heat map of the average progression (cm per period), or\nof --value"},
    {.name = "value",
     .type = OPT_CHOICE,
     .arg = "progression|cost|power",
     .offset = offsetof(map_args, value),
     .choices = "progression|cost|power",
     .choice_values = value_values,
     .help = "what --png colours: the average progression (default), the\ncost of transport "
             "(log scale over a decade; hatched: does not\ntravel) or the average input power "
             "(W)"},
    {.name = "stability",
     .type = OPT_FLAG,
     .offset = offsetof(map_args, c.stability),
     .help = "also the columns max_multiplier and lyapunov_max, of the\nreduced state "
             "(theta, theta', X'), as capsule sweep\n--stability, of the runs "
             "the other columns describe"},
    {0}};

static const opt_group map_groups[] = {
    {NULL, map_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(map_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_map_entry = {
    .name = "map",
    .summary = "average progression over a grid of two parameters (CSV, PNG)",
    .usage = "map --x NAME:FROM:TO:N --y NAME:FROM:TO:N [run options]\n"
             "                   [--threads N] --csv FILE [--png FILE [--value WHAT]]\n"
             "                   [--stability]",
    .about = "Average progression per period on an N x N grid of two parameters (both ends\n"
             "included), each point run from the initial state; parallel over all points.\n"
             "Defaults for maps: --tol 1e-10 (measured to keep 6 significant digits of the\n"
             "average progression); each point's transient runs at tol 1e-8 until its\n"
             "Poincare map has converged to 1e-7, then at --tol until converged to 10 x tol,\n"
             "and its summary is taken over that cycle; --transient N fixes the transient\n"
             "(all at --tol) and records --periods periods.",
    .groups = map_groups,
    .exec = cmd_map,
};

static void map_defaults(void *args)
{
    ((map_args *)args)->c.threads = cli_cores();
}

/* The grid; the columns of --stability describe the map's own runs (its transient and tol). */
static int map_check(void *args)
{
    map_args *a = args;
    if (a->value && !a->png) {
        cli_error("--value needs --png FILE (the CSV has every column)");
        return -1;
    }
    return cli_grid_check("map", a->r.given, &a->c.x, &a->c.y, 1);
}

/* The work at the costliest corner, for every point. */
static int map_prepare(void *args)
{
    map_args *a = args;
    const cli_run *r = &a->r;
    if (a->c.stability && cli_require_exact(r, "map --stability"))
        return -1;
    double runs = (double)a->c.x.n * a->c.y.n;
    return cli_grid_work(r, &a->c.x, &a->c.y, runs, r->rc.transient + (double)r->rc.periods,
                         runs * sizeof(map_point));
}

static const cli_output map_outputs[] = {
    {"--csv", offsetof(map_args, csv), 0, 1}, {"--png", offsetof(map_args, png), CLI_PNG, 0}, {0}};

static const cli_command map_command = {
    .entry = &cmd_map_entry,
    .run = offsetof(map_args, r),
    .task = CLI_TASK_SWEEP,
    .defaults = map_defaults,
    .check = map_check,
    .prepare = map_prepare,
    .outputs = map_outputs,
};

int cmd_map(int argc, char **argv)
{
    map_args a = {0};
    cli_run *r = &a.r;
    map_config *c = &a.c;
    int rc = cli_start(&map_command, argc, argv, &a);
    if (rc != OPT_GO)
        goto out;
    const char *csv = a.csv, *png = a.png;
    c->run = r->rc;
    c->run.samples = 0;
    c->attractors = 1;
    c->backend = cli_engines.backend;
    map_result m;
    cli_progress cp;
    cli_progress_begin(&cp, "map", 0);
    cp.tty = cp.tty && cli_engines.writer;
    int st = map_run(&r->p, c, &m, cli_progress_points, &cp), stopped;
    cli_progress_end(&cp);
    if ((rc = cli_engine_verdict("map", st, &stopped)) != 0) {
        map_result_free(&m);
        goto out;
    }
    size_t n = (size_t)m.nx * m.ny, done = 0, failed = 0;
    for (size_t k = 0; k < n; k++) {
        done += m.pts[k].s.status != CAP_CANCELLED;
        failed += m.pts[k].s.status != CAP_OK && m.pts[k].s.status != CAP_CANCELLED;
    }
    if (stopped)
        cli_error("map interrupted: %zu of %zu points done, written (the others: status "
                  "cancelled, values nan)",
                  done, n);
    rc = EXIT_OK;
    if (!cli_engines.writer) {
        map_result_free(&m);
        goto out;
    }
    if (write_csv(csv, r, c, &m, argc, argv))
        rc = EXIT_FAIL;
    if (png && write_png(png, r, c, &m, a.value ? a.value : MAP_PROGRESSION))
        rc = EXIT_FAIL;
    if (failed)
        fprintf(stderr, "capsule: map: %zu of %d points stopped early (status in the CSV)\n",
                failed, m.nx * m.ny);
    if (stopped)
        rc = stopped;
    map_result_free(&m);
out:
    cli_run_free(r);
    return rc;
}
