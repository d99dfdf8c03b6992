/*
 * capsule sweep: steady states over evenly spaced values of one parameter, through the sweep
 * engine (core/sweep.c). Prints a table, JSON, or CSV; progress with an estimate of the time
 * left goes to stderr when it is a terminal. With --stability each value also gets the largest
 * |Floquet multiplier| of its orbit and its largest Lyapunov exponent (core/stability.c).
 */
#include "cli.h"
#include "cli_energy.h"
#include "commands.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static void print_json_point(json_writer *w, const cli_run *r, const sweep_point *pt)
{
    capsule_params q = r->p;
    params_set(&q, r->sw.param, pt->value);
    json_object(w, NULL, JSON_INLINE);
    json_num(w, "value", pt->value);
    json_str(w, "direction", pt->dir > 0 ? "up" : "down");
    json_str(w, "status", cap_status_name(pt->s.status));
    json_num(w, "avg_progression", pt->s.avg_progression);
    json_num(w, "avg_progression_cm", analysis_cm_per_period(&q, pt->s.avg_progression));
    json_num(w, "theta_min", pt->npoincare ? pt->s.theta_min : NAN);
    json_num(w, "theta_max", pt->npoincare ? pt->s.theta_max : NAN);
    json_num(w, "stick_fraction", pt->s.stick_fraction);
    if (r->sw.stability) {
        json_num(w, "max_multiplier", pt->max_multiplier);
        json_num(w, "lyapunov_max", pt->lyapunov_max);
    }
    if (r->sw.attractors)
        json_str(w, "attractor", pt->attractor.id[0] ? pt->attractor.id : NULL);
    json_int(w, "period", pt->s.period);
    json_int(w, "transient", pt->s.transient_used);
    json_int(w, "cycle", pt->s.cycle);
    json_num(w, "residual", pt->s.residual);
    cli_json_energy(w, "energy", &pt->s.energy);
    json_nums(w, "theta_poincare", pt->theta_poincare, (size_t)pt->npoincare);
    json_end(w);
}

static void print_json(const cli_run *r, const sweep_result *res)
{
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    json_str(&w, "param", params_info((size_t)r->sw.param)->name);
    json_num(&w, "from", r->sw.from);
    json_num(&w, "to", r->sw.to);
    json_int(&w, "steps", r->sw.steps);
    json_str(&w, "ic", r->sw.ic == SWEEP_FOLLOW ? "follow" : "fresh");
    json_str(&w, "direction",
             r->sw.direction == SWEEP_BOTH   ? "both"
             : r->sw.direction == SWEEP_DOWN ? "down"
                                             : "up");
    cli_json_engine_run(&w, r);
    json_array(&w, "points", JSON_LINES);
    for (size_t i = 0; i < res->n; i++)
        print_json_point(&w, r, &res->pts[i]);
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

static void print_text(const cli_run *r, const sweep_result *res)
{
    const char *name = params_info((size_t)r->sw.param)->name;
    char tr[192];
    cli_transient_policy(tr, sizeof tr, &r->rc);
    printf("# sweep of %s from %g to %g, %d values, %s, %s; %s, %s tol %g\n", name, r->sw.from,
           r->sw.to, r->sw.steps, r->sw.ic == SWEEP_FOLLOW ? "follow" : "fresh",
           r->sw.direction == SWEEP_BOTH   ? "up and down"
           : r->sw.direction == SWEEP_DOWN ? "down"
                                           : "up",
           tr, r->rc.opt.method->name, r->rc.opt.tol);
    if (r->sw.stability)
        printf("# max |mu|, lambda_max (per unit tau): of the reduced state (theta, theta', X'), X "
               "excluded by translation invariance\n");
    printf("%12s %4s %16s %12s %12s %8s %6s %-9s", name, "dir", "avg (l/period)", "theta_min",
           "theta_max", "stuck", "period", "attractor");
    if (r->sw.stability)
        printf(" %10s %11s", "max |mu|", "lambda_max");
    printf(" %10s %9s  %s\n", "power (W)", "COT", "status");
    for (size_t i = 0; i < res->n; i++) {
        const sweep_point *pt = &res->pts[i];
        char per[16];
        if (pt->s.period)
            snprintf(per, sizeof per, "%d", pt->s.period);
        else
            snprintf(per, sizeof per, "-");
        printf("%12.6g %4s %16.10g %12.6g %12.6g %8.4f %6s", pt->value, pt->dir > 0 ? "up" : "down",
               pt->s.avg_progression, pt->s.theta_min, pt->s.theta_max, pt->s.stick_fraction, per);
        printf(" %-9s", pt->attractor.id[0] ? pt->attractor.id : "-");
        if (r->sw.stability)
            printf(" %10.6f %+11.6f", pt->max_multiplier, pt->lyapunov_max);
        const energy_period *e = &pt->s.energy;
        printf(" %10.6f %9.5g  %s\n", e->valid ? e->power_W : NAN, e->valid ? e->cost : NAN,
               pt->s.status ? cap_status_str(pt->s.status) : "ok");
    }
}

typedef struct sweep_args {
    cli_run r;
    const char *csv, *poincare;
    int json;
} sweep_args;

static const opt_spec sweep_specs[] = {
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(sweep_args, csv),
     .help = "write one row per value (energy columns as capsule map's)"},
    {.name = "poincare",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(sweep_args, poincare),
     .help = "write the Poincare points as a long table: one row per\ndistinct point of each "
             "value's cycle (value, direction,\nperiod, k, theta at tau = (n + k) T; every "
             "recorded point\nwhen no period is found)"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(sweep_args, json),
     .help = "print {\"param\": ..., \"points\": [...]}"},
    {.name = "stability",
     .type = OPT_FLAG,
     .offset = offsetof(sweep_args, r.sw.stability),
     .help = "also max_multiplier (largest |Floquet multiplier| of the\nperiodic orbit, none "
             "without a period) and lyapunov_max (largest\nexponent per unit tau over --periods "
             "more periods), both of\nthe reduced state (theta, theta', X'), of the runs "
             "the\nother columns describe; friction=exact"},
    {0}};

static const opt_group sweep_groups[] = {
    {NULL, sweep_specs, 0, NULL},
    {"Sweep options", cli_sweep_specs, offsetof(sweep_args, r), NULL},
    {"Run options", cli_run_specs, offsetof(sweep_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_sweep_entry = {
    .name = "sweep",
    .summary = "steady states over a range of one parameter",
    .usage = "sweep --param NAME --from A --to B --steps N [sweep options]\n"
             "                     [run options] [--csv FILE] [--poincare FILE] [--json]\n"
             "                     [--stability]",
    .about = "Run each value to its steady state and print average progression per period,\n"
             "Poincare theta, theta range, stick fraction and period. Defaults for sweeps:\n"
             "--tol 1e-10 (measured to keep 6 significant digits of the average\n"
             "progression); each value's transient runs at tol 1e-8 until its Poincare map\n"
             "has converged to 1e-7, then at --tol until converged to 10 x tol, and its\n"
             "summary and Poincare points are taken from that cycle; --transient N fixes\n"
             "the transient (all at --tol) and integrates --periods periods.",
    .groups = sweep_groups,
    .exec = cmd_sweep,
};

static int sweep_prepare(void *args)
{
    sweep_args *a = args;
    return a->r.sw.stability ? cli_require_exact(&a->r, "sweep --stability") : 0;
}

static const cli_output sweep_outputs[] = {{"--csv", offsetof(sweep_args, csv), 0, 0},
                                           {"--poincare", offsetof(sweep_args, poincare), 0, 0},
                                           {0}};

static const cli_command sweep_command = {
    .entry = &cmd_sweep_entry,
    .run = offsetof(sweep_args, r),
    .task = CLI_TASK_SWEEP,
    .flags = CLI_SWEEP | CLI_JSON,
    .prepare = sweep_prepare,
    .outputs = sweep_outputs,
    .json = offsetof(sweep_args, json),
};

int cmd_sweep(int argc, char **argv)
{
    sweep_args a = {0};
    cli_run *r = &a.r;
    int rc = cli_start(&sweep_command, argc, argv, &a);
    if (rc != OPT_GO)
        goto out;
    const char *csv = a.csv;
    sweep_result res;
    int st = cli_sweep_run(r, &res), stopped;
    if ((rc = cli_engine_verdict("sweep", st, &stopped)) != 0) {
        sweep_result_free(&res);
        goto out;
    }
    if (stopped) { /* Ctrl-C: what was done, in value order of the done points */
        size_t k = 0;
        for (size_t i = 0; i < res.n; i++) {
            if (res.pts[i].done)
                res.pts[k++] = res.pts[i];
            else
                free(res.pts[i].theta_poincare);
        }
        res.n = k;
        cli_error("sweep interrupted: %zu values done, written below", k);
    }
    rc = EXIT_OK;
    if (!cli_engines.writer) {
        sweep_result_free(&res);
        goto out;
    }
    if (a.json)
        print_json(r, &res);
    else if (!csv && !a.poincare)
        print_text(r, &res);
    if (csv && cli_write_sweep_csv(csv, r, &res))
        rc = EXIT_FAIL;
    if (a.poincare && cli_write_poincare_csv(a.poincare, r, &res))
        rc = EXIT_FAIL;
    if (stopped)
        rc = stopped;
    sweep_result_free(&res);
out:
    cli_run_free(r);
    return rc;
}
