/*
 * capsule optimize: the parameters, one to four of them inside given ranges, that move the
 * capsule fastest or cheapest (core/design.c): a coarse map, then Nelder-Mead from its best
 * local optima, subject to a stable periodic forward motion without lift-off and the bounds
 * asked for (input power, swing, basin share). Prints the optimum, its attractor, multipliers,
 * energy and basin share, the unconstrained optimum and whether a capsule could make its
 * motion, and with --pareto the non-dominated set of speed and cost; text, JSON or a CSV of
 * the map.
 */
#include "cli.h"
#include "cli_design.h"
#include "cli_energy.h"
#include "commands.h"
#include "fileio.h"
#include "status.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef struct optimize_args {
    cli_run r;
    design_config c;
    int json, pareto, grid, census;
    double theta[2];
    int have_theta;
    const char *csv;
} optimize_args;

static int on_param(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    design_config *c = target;
    err[0] = '\0';
    if (c->nparams >= DESIGN_MAX_PARAMS) {
        snprintf(err, len, "%s: at most %d parameters", opt, DESIGN_MAX_PARAMS);
        return -1;
    }
    if (cli_design_axis(opt, v[0], &c->ax[c->nparams]))
        return -1;
    c->nparams++;
    return 0;
}

static int on_theta(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    optimize_args *a = target;
    const char *colon = strchr(v[0], ':');
    char lo[64], label[64];
    err[0] = '\0';
    if (!colon || (size_t)(colon - v[0]) >= sizeof lo) {
        snprintf(err, len, "%s: '%s' is not LO:HI (rad)", opt, v[0]);
        return -1;
    }
    snprintf(lo, sizeof lo, "%.*s", (int)(colon - v[0]), v[0]);
    snprintf(label, sizeof label, "%s LO", opt);
    if (opt_double(label, lo, -HUGE_VAL, 0, HUGE_VAL, &a->theta[0]))
        return -1;
    snprintf(label, sizeof label, "%s HI", opt);
    if (opt_double(label, colon + 1, -HUGE_VAL, 0, HUGE_VAL, &a->theta[1]))
        return -1;
    if (!(a->theta[0] < a->theta[1])) {
        snprintf(err, len, "%s: LO %g is not below HI %g", opt, a->theta[0], a->theta[1]);
        return -1;
    }
    a->have_theta = 1;
    return 0;
}

static int on_pareto(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    if (strcmp(v[0], "speed,cost") && strcmp(v[0], "cost,speed")) {
        snprintf(err, len, "%s: '%s': the front is of speed and cost (speed,cost)", opt, v[0]);
        return -1;
    }
    *(int *)target = 1;
    return 0;
}

#define ARG(f) offsetof(optimize_args, f)
static const opt_spec optimize_specs[] = {
    {.name = "param",
     .type = OPT_CALL,
     .fn = on_param,
     .nvalues = 1,
     .arg = "NAME:FROM:TO",
     .offset = ARG(c),
     .help = "a parameter and its range (1 to 4 times: rho:0.05:1.5)"},
    {.name = "objective",
     .type = OPT_CHOICE,
     .arg = "speed|cost",
     .choices = "speed|cost",
     .offset = ARG(c.objective),
     .help = "the fastest forward motion, or the least cost of transport\n(default speed)"},
    {.name = "pareto",
     .type = OPT_CALL,
     .fn = on_pareto,
     .nvalues = 1,
     .arg = "speed,cost",
     .offset = ARG(pareto),
     .help = "also the non-dominated designs of speed and cost over the\nmap and the optima "
             "of both (the other refined too)"},
    {.name = "max-power",
     .type = OPT_DOUBLE,
     .arg = "W",
     .offset = ARG(c.max_power),
     .lo = 0,
     .lo_open = 1,
     .hi = HUGE_VAL,
     .help = "a bound on the average input power (W)"},
    {.name = "theta-range",
     .type = OPT_CALL,
     .fn = on_theta,
     .nvalues = 1,
     .arg = "LO:HI",
     .help = "the swing allowed (rad): -1.5708:1.5708 keeps the rod above\nthe horizontal"},
    {.name = "min-share",
     .type = OPT_DOUBLE,
     .arg = "S",
     .offset = ARG(c.min_share),
     .lo = 0,
     .hi = 1,
     .help = "the least share of the census's starts that must reach the\nmotion (0 to 1)"},
    {.name = "census",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(census),
     .lo = 2,
     .hi = 40,
     .help = "the census: N x N starts over theta0 in [-pi, pi], dtheta0\nin [-3, 3] "
             "(default 5)"},
    {.name = "grid",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(grid),
     .lo = 2,
     .hi = 201,
     .help = "values per axis of the coarse map (default 21, 11, 6, 4 for\n1 to 4 parameters)"},
    {.name = "starts",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(c.starts),
     .lo = 1,
     .hi = 100,
     .help = "Nelder-Mead refinements from the map's best local optima\n(default 3)"},
    {.name = "threads",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(c.threads),
     .lo = 1,
     .hi = 1024,
     .help = "the census's threads (default: all cores)"},
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = ARG(csv),
     .help = "the coarse map: one row per point, its verdict, attractor,\nspeed, swing, "
             "|mu1|, energy columns and whether it is on the front"},
    {.name = "json", .type = OPT_FLAG, .offset = ARG(json), .help = "print as JSON"},
    {0}};

static const opt_group optimize_groups[] = {
    {NULL, optimize_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(optimize_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_optimize_entry = {
    .name = "optimize",
    .summary = "the parameters that move the capsule fastest or cheapest",
    .usage = "optimize --param NAME:FROM:TO [--param ...] [--objective speed|cost]\n"
             "                   [--max-power W] [--theta-range LO:HI] [--min-share S]\n"
             "                   [--pareto speed,cost] [--json] [--csv FILE] [run options]",
    .about = "Maximise the average forward speed, or minimise the cost of transport (input\n"
             "energy over weight times distance, docs/MODEL.md 3.0), over 1 to 4 parameters\n"
             "in the given ranges, subject to: a stable periodic orbit (every |multiplier| < 1),\n"
             "no lift-off, forward travel (or the forward mirror of a backward motion), and the\n"
             "bounds asked for. A coarse map from the initial state finds the candidates; Nelder-\n"
             "Mead refines its best local optima, each candidate started on the best orbit so\n"
             "far. Prints the optimum with its attractor, multipliers, energy and the share of\n"
             "a census of starts that reach it; the optimum without the bounds, and whether a\n"
             "capsule could make its motion (a rod below the horizontal strikes the body).",
    .groups = optimize_groups,
    .exec = cmd_optimize,
};

static void optimize_defaults(void *args)
{
    optimize_args *a = args;
    design_config_default(&a->c);
    a->c.threads = cli_cores();
}

static int optimize_check(void *args)
{
    optimize_args *a = args;
    design_config *c = &a->c;
    if (c->nparams < 1) {
        cli_error("optimize: --param NAME:FROM:TO is required (1 to %d of them)",
                  DESIGN_MAX_PARAMS);
        return -1;
    }
    for (int k = 0; k < c->nparams; k++)
        for (int j = 0; j < k; j++)
            if (params_writes(c->ax[j].param) & params_writes(c->ax[k].param)) {
                cli_error("optimize: --param %s and --param %s set the same parameter",
                          params_info((size_t)c->ax[j].param)->name,
                          params_info((size_t)c->ax[k].param)->name);
                return -1;
            }
    c->grid = a->grid ? a->grid : cli_design_grid(c->nparams);
    if (pow(c->grid, c->nparams) > 20000) {
        cli_error("optimize: a map of %d^%d points is too large (at most 20000: lower --grid)",
                  c->grid, c->nparams);
        return -1;
    }
    if (a->census)
        c->census = a->census;
    c->pareto = a->pareto;
    if (a->have_theta) {
        c->theta_lo = a->theta[0];
        c->theta_hi = a->theta[1];
    }
    return 0;
}

static int optimize_prepare(void *args)
{
    optimize_args *a = args;
    if (cli_require_exact(&a->r, "optimize"))
        return -1;
    a->c.run = a->r.rc;
    a->c.run.samples = 0;
    a->c.attr.opt = a->r.rc.opt;
    return 0;
}

/* The front over the map and the optima: copies in pts, their indices in idx. */
static size_t front_of(const design_result *res, design_point **pts, size_t **idx)
{
    size_t n = res->ngrid;
    *pts = malloc((n + 3) * sizeof **pts);
    *idx = malloc((n + 3) * sizeof **idx);
    if (!*pts || !*idx)
        return 0;
    memcpy(*pts, res->grid, n * sizeof **pts);
    if (res->have_best)
        (*pts)[n++] = res->best;
    if (res->have_free && !res->free_same && res->free_best.ok == DESIGN_OK)
        (*pts)[n++] = res->free_best;
    if (res->have_other)
        (*pts)[n++] = res->other;
    return design_pareto(*pts, n, *idx);
}

static void text_constraints(const design_config *c)
{
    printf("constraints  a stable periodic orbit (every |mu| < 1), no lift-off, forward travel");
    if (isfinite(c->max_power))
        printf("; input power <= %g W", c->max_power);
    if (isfinite(c->theta_lo) || isfinite(c->theta_hi))
        printf("; theta in [%g, %g] rad", c->theta_lo, c->theta_hi);
    if (c->min_share > 0)
        printf("; at least %g of the census's starts", c->min_share);
    printf("\n");
}

static void text_search(const design_config *c, const design_result *res)
{
    size_t count[DESIGN_NVERDICTS] = {0};
    for (size_t i = 0; i < res->ngrid; i++)
        count[res->grid[i].ok]++;
    printf("search       coarse map");
    for (int k = 0; k < c->nparams; k++)
        printf("%s%d", k ? " x " : " ", res->n[k]);
    printf(" from the initial state (%zu runs: %zu designs", res->evals_grid, count[DESIGN_OK]);
    for (int v = 1; v < DESIGN_NVERDICTS; v++)
        if (count[v])
            printf(", %zu %s", count[v], design_verdict_name(v));
    printf("),\n             then Nelder-Mead from its best local optima (%d", res->refinements);
    if (!res->free_same)
        printf(" with the bounds, %d without", res->refinements_free);
    printf("; %zu runs) to %g of the ranges", res->evals_refine, c->xtol);
    if (res->have_best)
        printf("; the optimum from refinement %d", res->best_from + 1);
    printf("\n");
}

static void print_text(const optimize_args *a, const design_result *res, const design_point *fp,
                       const size_t *front, size_t nfront)
{
    const design_config *c = &a->c;
    char buf[300];
    printf("optimize     %s over", c->objective == DESIGN_COST ? "cost of transport" : "speed");
    for (int k = 0; k < c->nparams; k++)
        printf("%s %s in [%g, %g]", k ? "," : "", params_info((size_t)c->ax[k].param)->name,
               c->ax[k].from, c->ax[k].to);
    if (a->r.have_preset)
        printf(" (preset %s)", a->r.ps.name);
    printf("\n");
    text_constraints(c);
    text_search(c, res);
    if (res->have_best)
        cli_design_text(stdout, "optimum", c, &res->best);
    else
        printf("optimum      none: no candidate meets the constraints\n");
    if (!res->free_same && res->have_free) {
        printf("\n");
        cli_design_text(stdout, "unbounded", c, &res->free_best);
    }
    if (res->have_free)
        printf("unconstrained optimum at %s: %s\n",
               cli_design_params_text(c, &res->free_best, buf, sizeof buf),
               design_swing(&res->free_best) == 0 ? "a motion a capsule could make"
                                                  : "not a motion a capsule could make");
    if (!a->pareto)
        return;
    printf("\npareto front (speed up, cost of transport down) over the map and the optima: %zu "
           "designs\n",
           nfront);
    printf("  %-40s %12s %10s %10s  %s\n", "parameters", "speed (cm/s)", "COT", "power (W)",
           "attractor");
    for (size_t i = 0; i < nfront; i++) {
        const design_point *q = &fp[front[i]];
        char id[ATTRACTOR_ID_LEN];
        printf("  %-40s %12.6f %10.5f %10.5f  %s\n", cli_design_params_text(c, q, buf, sizeof buf),
               100 * q->speed, q->orbit.energy.cost, q->orbit.energy.power_W,
               attractor_kind(&q->orbit, id, sizeof id));
    }
}

static void print_json(const optimize_args *a, const design_result *res, const design_point *fp,
                       const size_t *front, size_t nfront)
{
    const design_config *c = &a->c;
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    json_str(&w, "objective", c->objective == DESIGN_COST ? "cost" : "speed");
    json_array(&w, "ranges", JSON_INLINE);
    for (int k = 0; k < c->nparams; k++) {
        json_object(&w, NULL, JSON_INLINE);
        json_str(&w, "name", params_info((size_t)c->ax[k].param)->name);
        json_num(&w, "from", c->ax[k].from);
        json_num(&w, "to", c->ax[k].to);
        json_end(&w);
    }
    json_end(&w);
    json_object(&w, "constraints", JSON_INLINE);
    json_num(&w, "max_power_W", c->max_power);
    json_num(&w, "theta_min", c->theta_lo);
    json_num(&w, "theta_max", c->theta_hi);
    json_num(&w, "min_share", c->min_share > 0 ? c->min_share : NAN);
    json_int(&w, "census", c->census);
    json_nums(&w, "census_box", c->box, 4);
    json_end(&w);
    json_object(&w, "search", JSON_INLINE);
    json_str(&w, "method", "coarse map from the initial state, then Nelder-Mead");
    json_int(&w, "grid", c->grid);
    json_int(&w, "map_runs", (long long)res->evals_grid);
    json_int(&w, "refine_runs", (long long)res->evals_refine);
    json_int(&w, "refinements", res->refinements);
    json_int(&w, "best_from", res->best_from);
    json_int(&w, "refinements_unconstrained", res->refinements_free);
    json_num(&w, "xtol", c->xtol);
    json_end(&w);
    if (res->have_best)
        cli_json_design(&w, "optimum", c, &res->best);
    else
        json_null(&w, "optimum");
    if (res->have_free)
        cli_json_design(&w, "unconstrained", c, &res->free_best);
    else
        json_null(&w, "unconstrained");
    json_bool(&w, "bounded", !res->free_same);
    if (a->pareto) {
        json_array(&w, "pareto", JSON_LINES);
        for (size_t i = 0; i < nfront; i++)
            cli_json_design(&w, NULL, c, &fp[front[i]]);
        json_end(&w);
    }
    cli_json_method(&w, &a->r.rc);
    cli_json_preset_params(&w, &a->r);
    json_end(&w);
    json_finish(&w);
}

static int write_csv(const optimize_args *a, const design_result *res, const size_t *front,
                     size_t nfront)
{
    const design_config *c = &a->c;
    fileio_file af;
    if (cli_file_open(&af, "--csv", a->csv) != 0)
        return -1;
    FILE *f = af.f;
    for (int k = 0; k < c->nparams; k++)
        fprintf(f, "%s,", params_info((size_t)c->ax[k].param)->name);
    fprintf(f,
            "verdict,attractor,speed_m_s,avg_progression_l,theta_min,theta_max,max_abs_mu,%s,"
            "pareto\n",
            CLI_ENERGY_CSV_HEADER);
    for (size_t i = 0; i < res->ngrid; i++) {
        const design_point *q = &res->grid[i];
        char id[ATTRACTOR_ID_LEN];
        int on = 0;
        for (size_t j = 0; j < nfront && !on; j++)
            on = front[j] == i;
        for (int k = 0; k < c->nparams; k++)
            fprintf(f, "%.17g,", q->x[k]);
        fprintf(f, "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,", design_verdict_name(q->ok),
                attractor_kind(&q->orbit, id, sizeof id), q->speed, q->orbit.energy.progression,
                q->theta_min, q->theta_max, q->orbit.mod[0]);
        cli_energy_csv(f, &q->orbit.energy);
        fprintf(f, ",%d\n", on);
    }
    if (cli_file_commit(&af, "--csv", a->csv) != 0)
        return -1;
    return 0;
}

static int optimize_body(void *args)
{
    optimize_args *a = args;
    design_result res;
    int st = cli_design_run(&a->r, &a->c, &res);
    int stopped, rc = cli_engine_verdict("optimize", st, &stopped);
    if (rc || stopped) {
        if (stopped)
            cli_error("optimize interrupted: nothing written");
        design_result_free(&res);
        return rc ? rc : stopped;
    }
    design_point *fp = NULL;
    size_t *front = NULL, nfront = front_of(&res, &fp, &front);
    if (!fp || !front) {
        cli_error("optimize: out of memory");
        rc = EXIT_FAIL;
    } else {
        if (a->json)
            print_json(a, &res, fp, front, nfront);
        else
            print_text(a, &res, fp, front, nfront);
        if (a->csv && write_csv(a, &res, front, nfront))
            rc = EXIT_FAIL;
    }
    free(fp);
    free(front);
    design_result_free(&res);
    return rc;
}

static const cli_output optimize_outputs[] = {{"--csv", ARG(csv), 0, 0}, {0}};

static const cli_command optimize_command = {
    .entry = &cmd_optimize_entry,
    .run = offsetof(optimize_args, r),
    .task = CLI_TASK_SWEEP,
    .defaults = optimize_defaults,
    .check = optimize_check,
    .prepare = optimize_prepare,
    .body = optimize_body,
    .flags = CLI_JSON,
    .outputs = optimize_outputs,
    .json = ARG(json),
};

int cmd_optimize(int argc, char **argv)
{
    optimize_args a;
    memset(&a, 0, sizeof a);
    return cli_main(&optimize_command, argc, argv, &a);
}
