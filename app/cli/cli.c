/*
 * Command-line options shared by the subcommands. Every error is one line on stderr that
 * names the option or parameter and what was wrong; callers exit with EXIT_USAGE.
 * --set assignments are collected and applied after the preset, whatever their order.
 */
#include "cli.h"
#include "parse.h"
#include "status.h"
#include "work.h"

#include <stddef.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    opt_verror(fmt, ap);
    va_end(ap);
}

int cli_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n >= 1 ? (int)n : 1;
}

void cli_run_init(cli_run *r)
{
    memset(r, 0, sizeof *r);
    params_default(&r->p);
    analysis_config_default(&r->rc);
    preset_init(&r->ps);
    r->sw.param = -1;
    r->sw.steps = 0;
    r->sw.from = r->sw.to = NAN;
    r->sw.ic = SWEEP_FRESH;
    r->sw.direction = SWEEP_UP;
    r->sw.threads = cli_cores();
    r->sw.attractors = 1;
    r->land = -1;
}

void cli_run_free(cli_run *r)
{
    for (int i = 0; i < r->nsets; i++)
        free(r->sets[i]);
    free(r->sets);
    r->sets = NULL;
    r->nsets = 0;
    preset_free(&r->ps);
}

/* The run and sweep option tables (read by opt_parse). */

int cli_run_preset(cli_run *r, const char *name, char *err, size_t len)
{
    preset_free(&r->ps);
    preset_init(&r->ps);
    if (preset_load(name, &r->ps, err, len) != 0)
        return -1;
    r->have_preset = 1;
    return 0;
}

int cli_run_add_set(cli_run *r, const char *text, char *err, size_t len)
{
    const char *eq = strchr(text, '=');
    if (!eq || eq == text) {
        char qb[64];
        snprintf(err, len, "'%s' is not of the form name=value", parse_quote(text, qb, sizeof qb));
        return -1;
    }
    char **ns = realloc(r->sets, (size_t)(r->nsets + 1) * sizeof *ns);
    if (!ns || !(ns[r->nsets] = strdup(text))) {
        if (ns)
            r->sets = ns;
        snprintf(err, len, "out of memory");
        return -1;
    }
    r->sets = ns;
    r->nsets++;
    return 0;
}

static int on_preset(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    char msg[512];
    if (cli_run_preset(target, v[0], msg, sizeof msg) != 0) {
        snprintf(err, len, "%s %s: %s", opt, v[0], msg);
        return -1;
    }
    return 0;
}

static int on_set(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    char msg[128];
    if (cli_run_add_set(target, v[0], msg, sizeof msg) != 0) {
        snprintf(err, len, "%s: %s", opt, msg);
        return -1;
    }
    return 0;
}

static int on_method(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    cli_run *r = target;
    const stepper_type *m = stepper_find(v[0]);
    if (!m) {
        char qb[64];
        int n = snprintf(err, len, "%s: unknown method '%s' (known: ", opt,
                         parse_quote(v[0], qb, sizeof qb));
        for (size_t k = 0; k < stepper_count() && n > 0 && (size_t)n < len; k++)
            n += snprintf(err + n, len - (size_t)n, "%s%s", k ? ", " : "", stepper_at(k)->name);
        if (n > 0 && (size_t)n < len)
            snprintf(err + n, len - (size_t)n, ")");
        return -1;
    }
    r->rc.opt.method = m;
    return 0;
}

static int on_param(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    cli_run *r = target;
    int k = params_find(v[0]);
    if (k < 0) {
        char qb[64];
        snprintf(err, len, "%s: unknown parameter '%s'", opt, parse_quote(v[0], qb, sizeof qb));
        return -1;
    }
    if (params_info((size_t)k)->kind == PK_CHOICE) {
        snprintf(err, len, "%s: '%s' is a choice, not a number, and cannot be swept", opt, v[0]);
        return -1;
    }
    r->sw.param = k;
    r->have_sweep_param = 1;
    return 0;
}

#define RUN(f) offsetof(cli_run, f)
const opt_spec cli_run_specs[] = {
    {.name = "preset",
     .type = OPT_CALL,
     .fn = on_preset,
     .nvalues = 1,
     .arg = "NAME|FILE",
     .help = "start from a preset (see `capsule presets`)"},
    {.name = "set",
     .type = OPT_CALL,
     .fn = on_set,
     .nvalues = 1,
     .arg = "NAME=VALUE",
     .help = "set a parameter (repeatable; applied on top of the preset)"},
    {.name = "transient",
     .type = OPT_INT,
     .arg = "N",
     .offset = RUN(rc.transient),
     .lo = 0,
     .hi = 100000000,
     .given = CLI_GIVEN_TRANSIENT,
     .help = "periods discarded before recording, a fixed count; without it run,\n"
             "bench, sweep, map, basins and the bifurcation, response and surface figures\n"
             "end the transient once the Poincare map has converged to a cycle (to\n"
             "10 x --tol; up to 1000 periods where it contracts slowly, 100 where\n"
             "nothing contracts); other figures, replay, the explorer and the\n"
             "stability commands discard 100 (or the figure kind's count)"},
    {.name = "periods",
     .type = OPT_INT,
     .arg = "N",
     .offset = RUN(rc.periods),
     .lo = 1,
     .hi = 100000000,
     .given = CLI_GIVEN_PERIODS,
     .help = "periods recorded (default 100)"},
    {.name = "method",
     .type = OPT_CALL,
     .fn = on_method,
     .nvalues = 1,
     .arg = "NAME",
     .given = CLI_GIVEN_METHOD,
     .help = "integrator (default dop853; the methods are listed below)"},
    {.name = "tol",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = RUN(rc.opt.tol),
     .lo = 1e-15,
     .hi = 1e-2,
     .given = CLI_GIVEN_TOL,
     .help = "adaptive tolerance, relative and absolute (default: run and\n"
             "bench 5e-12, average progression to 9 digits; sweep and map\n"
             "1e-10, measured to keep 6 significant digits; basins, figures,\n"
             "replay, the explorer and the stability commands 1e-11)"},
    {.name = "dt",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = RUN(rc.opt.dt),
     .lo = 0,
     .lo_open = 1,
     .hi = 10,
     .given = CLI_GIVEN_DT,
     .help = "fixed step in tau for rk4/euler-cromer (default T/1000)"},
    {.name = "locate",
     .type = OPT_CHOICE,
     .choices = "dense|bisect",
     .offset = RUN(rc.opt.locate),
     .help = "event location on the dense output (default) or by\nbisecting the step"},
    {.name = "samples",
     .type = OPT_INT,
     .arg = "N",
     .offset = RUN(rc.samples),
     .lo = 1,
     .hi = 100000,
     .help = "trajectory samples per period (default 100)"},
    {.name = "land",
     .type = OPT_CHOICE,
     .choices = "no|yes",
     .offset = RUN(land),
     .help = "where the transient ends once converged: land on the attractor by\n"
             "Newton's method as soon as the run is near it and its own periods\n"
             "confirm it (yes, the default of sweep, map and basins), or wait\n"
             "for the map to contract (no, the default elsewhere)"},
    {.name = "no-work-limit",
     .type = OPT_FLAG,
     .offset = RUN(no_work_limit),
     .help = "run even when the work is estimated far above the limit\n(5e9 rhs evaluations, "
             "minutes) or would hold over 2 GB;\nCtrl-C stops it with what it has"},
    {0}};

static const int sweep_dirs[] = {SWEEP_UP, SWEEP_DOWN, SWEEP_BOTH};
const opt_spec cli_sweep_specs[] = {
    {.name = "param",
     .type = OPT_CALL,
     .fn = on_param,
     .nvalues = 1,
     .arg = "NAME",
     .help = "parameter to sweep (any numeric parameter)"},
    {.name = "from",
     .type = OPT_DOUBLE,
     .arg = "A",
     .offset = RUN(sw.from),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "first value (both ends are included)"},
    {.name = "to",
     .type = OPT_DOUBLE,
     .arg = "B",
     .offset = RUN(sw.to),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "last value"},
    {.name = "steps",
     .type = OPT_INT,
     .arg = "N",
     .offset = RUN(sw.steps),
     .lo = 1,
     .hi = 10000000,
     .help = "number of values"},
    {.name = "ic",
     .type = OPT_CHOICE,
     .choices = "fresh|follow",
     .offset = RUN(sw.ic),
     .given = CLI_GIVEN_IC,
     .help = "fresh initial state per value (default), or start from the\nprevious value's "
             "final state (follow the attractor)"},
    {.name = "direction",
     .type = OPT_CHOICE,
     .choices = "up|down|both",
     .choice_values = sweep_dirs,
     .offset = RUN(sw.direction),
     .given = CLI_GIVEN_DIR,
     .help = "sweep order (default up); both shows hysteresis"},
    {.name = "spacing",
     .type = OPT_CHOICE,
     .choices = "linear|log",
     .offset = RUN(sw.spacing),
     .help = "values evenly spaced (default), or evenly in log (FROM, TO > 0)"},
    CLI_THREADS_SPEC(RUN(sw.threads)),
    {0}};
#undef RUN

void cli_run_help_extra(FILE *f)
{
    fputs("Methods (--method):\n", f);
    for (size_t k = 0; k < stepper_count(); k++)
        fprintf(f, "  %-13s %s\n", stepper_at(k)->name, stepper_at(k)->help);
    fputs("Parameters (--set NAME=VALUE):\n", f);
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        /* pad the unit by what it shows, not its bytes (N·m, m/s² are UTF-8) */
        int w = 0;
        for (const char *u = e->unit; *u; u++)
            w += ((unsigned char)*u & 0xC0) != 0x80;
        fprintf(f, "  %-13s %s%*s %s%s%s\n", e->name, e->unit, w < 8 ? 8 - w : 0, "", e->help,
                e->choices ? ": " : "", e->choices ? e->choices : "");
    }
}

int cli_run_finish(cli_run *r)
{
    char err[256];
    if (r->have_preset) {
        const preset *ps = &r->ps;
        r->p = ps->p;
        if (ps->method[0]) {
            const stepper_type *m = stepper_find(ps->method);
            if (!m) {
                cli_error("preset %s: unknown method '%s'", ps->name, ps->method);
                return -1;
            }
            /* what the command line gives wins over the preset */
            if (!(r->given & CLI_GIVEN_METHOD))
                r->rc.opt.method = m;
        }
        if (ps->tol > 0 && !(r->given & CLI_GIVEN_TOL))
            r->rc.opt.tol = ps->tol;
        if (ps->dt > 0 && !(r->given & CLI_GIVEN_DT))
            r->rc.opt.dt = ps->dt;
        if (ps->transient >= 0 && !(r->given & CLI_GIVEN_TRANSIENT))
            r->rc.transient = ps->transient;
        if (ps->periods > 0 && !(r->given & CLI_GIVEN_PERIODS))
            r->rc.periods = ps->periods;
        if (ps->has_sweep) {
            if (!r->have_sweep_param) {
                int k = params_find(ps->sweep_param);
                if (k >= 0) {
                    r->sw.param = k;
                    r->have_sweep_param = 1;
                }
            }
            if (isnan(r->sw.from))
                r->sw.from = ps->sweep_from;
            if (isnan(r->sw.to))
                r->sw.to = ps->sweep_to;
            if (r->sw.steps == 0)
                r->sw.steps = ps->sweep_steps;
            if (!(r->given & CLI_GIVEN_IC))
                r->sw.ic = ps->sweep_ic;
            if (!(r->given & CLI_GIVEN_DIR) && ps->sweep_direction)
                r->sw.direction = ps->sweep_direction;
        }
    }
    for (int k = 0; k < r->nsets; k++) {
        char name[64];
        const char *eq = strchr(r->sets[k], '=');
        size_t n = (size_t)(eq - r->sets[k]);
        if (n >= sizeof name)
            n = sizeof name - 1;
        memcpy(name, r->sets[k], n);
        name[n] = '\0';
        if (params_set_text(&r->p, name, eq + 1, err, sizeof err) != CAP_OK) {
            cli_error("--set: %s", err);
            return -1;
        }
    }
    if (params_validate(&r->p, err, sizeof err) != CAP_OK) {
        cli_error("%s", err);
        return -1;
    }
    /* Eq. 18 as printed jumps with Sign(X') in every term: an adaptive step shrinks without
     * end at the jumps (tens of millions of steps before tau = 1), so it is stepped with a
     * fixed step, as the paper did */
    const stepper_type *m = r->rc.opt.method ? r->rc.opt.method : &stepper_dop853;
    if (r->p.equations == EQUATIONS_EQ18 && m->adaptive) {
        cli_error("equations=eq18 (the paper's Eq. 18, with Sign(X')) needs a fixed-step method "
                  "(--method euler-cromer or rk4), not %s",
                  m->name);
        return -1;
    }
    cli_task_config(&r->rc, r->task, r->given, r->have_preset ? &r->ps : NULL, r->land);
    return 0;
}

void cli_task_config(run_config *rc, int task, unsigned given, const preset *ps, int land)
{
    if (task == CLI_TASK_TRAJ)
        return;
    int many = task == CLI_TASK_SWEEP || task == CLI_TASK_BASINS;
    if (!(given & CLI_GIVEN_TOL) && !(ps && ps->tol > 0))
        rc->opt.tol = task == CLI_TASK_SWEEP    ? CLI_SWEEP_TOL
                      : task == CLI_TASK_BASINS ? CLI_BASINS_TOL
                                                : CLI_RUN_TOL;
    /* a preset's converge = no, or its transient = 0 (record from the initial state), fixes
     * the transient as --transient N does */
    if (!(given & CLI_GIVEN_TRANSIENT) && !(ps && (ps->converge == 0 || ps->transient == 0))) {
        rc->converge = 1;
        char b[32]; /* 10 x tol, with the digits tol was given with (1e-10, not 9.99...e-11) */
        snprintf(b, sizeof b, "%.12g", 10 * rc->opt.tol);
        rc->conv_tol = strtod(b, NULL);
        rc->from_cycle = many;
        if (many) {
            rc->coarse_tol = CLI_SWEEP_COARSE_TOL;
            rc->cycle_tol = CLI_CYCLE_TOL * rc->opt.tol;
        }
        rc->land = land >= 0 ? land : many;
    }
}

int cli_run_work(const cli_run *r, double runs)
{
    double span = (r->rc.transient + (double)r->rc.periods) * params_period(&r->p);
    return cli_work_check(r, &r->p, runs, span, runs * r->rc.periods * 32.0);
}

/* A duration in words for the work check: "40 s", "3.2 hours", "12 days". */
static void duration(double s, char *buf, size_t len)
{
    if (s < 120)
        snprintf(buf, len, "%.0f s", s);
    else if (s < 7200)
        snprintf(buf, len, "%.0f minutes", s / 60);
    else if (s < 2 * 86400)
        snprintf(buf, len, "%.1f hours", s / 3600);
    else if (s < 1e4 * 365 * 86400)
        snprintf(buf, len, "%.3g days", s / 86400);
    else
        snprintf(buf, len, "longer than anyone can wait");
}

int cli_work_text(const sim_options *o, int no_work_limit, const capsule_params *p, double runs,
                  double tau_span, double bytes, char *msg, size_t len)
{
    if (!work_step_advances(p, o, tau_span)) {
        if (o->method && !o->method->adaptive)
            snprintf(msg, len,
                     "the step dt = %g is too small for tau up to %.6g, where tau's rounding is "
                     "%.3g (it would not advance, or only by a few roundings): use a larger "
                     "--dt or a shorter run",
                     o->dt > 0 ? o->dt : params_period(p) / 1000, tau_span,
                     work_tau_rounding(tau_span));
        else
            snprintf(msg, len,
                     "the run ends at tau = %.3g (T = 2 pi/omega = %.3g), where tau's rounding "
                     "%.3g is too coarse for the motion's steps: a larger omega or fewer periods",
                     tau_span, params_period(p), work_tau_rounding(tau_span));
        return -1;
    }
    if (no_work_limit)
        return 0;
    double evals = runs * work_estimate(p, o, tau_span);
    if (!(evals <= WORK_LIMIT_EVALS)) {
        char d[64];
        duration(evals / 1.5e7, d, sizeof d);
        snprintf(msg, len,
                 "this needs about %.2g rhs evaluations (%s on one core), far above the limit "
                 "of %.0e: shorten it (--periods, --transient, --steps, a larger --dt or --tol) "
                 "or give --no-work-limit",
                 evals, d, WORK_LIMIT_EVALS);
        return -1;
    }
    if (!(bytes <= CLI_MEMORY_LIMIT)) {
        snprintf(msg, len,
                 "this would hold about %.2g GB of results in memory, above the limit of %.0f "
                 "GB: record fewer periods or values, or give --no-work-limit",
                 bytes / 1e9, CLI_MEMORY_LIMIT / 1e9);
        return -1;
    }
    return 0;
}

int cli_work_check(const cli_run *r, const capsule_params *p, double runs, double tau_span,
                   double bytes)
{
    char msg[512];
    if (cli_work_text(&r->rc.opt, r->no_work_limit, p, runs, tau_span, bytes, msg, sizeof msg)) {
        cli_error("%s", msg);
        return -1;
    }
    return 0;
}

int cli_csv_size_check(const cli_run *r, const char *opt, const char *path, double rows)
{
    double bytes = rows * CLI_CSV_ROW_BYTES;
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return 0; /* written through (fileio): a device or FIFO keeps nothing */
    /* an existing file: its own file system (a link such as /dev/stdout or /proc/self/fd/N
     * leads elsewhere than its directory), else the directory's */
    char dir[4096];
    const char *slash = strrchr(path, '/');
    int exists = stat(path, &st) == 0;
    if (exists)
        snprintf(dir, sizeof dir, "%s", path);
    else if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == path)
        snprintf(dir, sizeof dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    struct statvfs fs;
    if (statvfs(dir, &fs) == 0) {
        double have = (double)fs.f_bavail * (double)fs.f_frsize;
        if (exists) /* the file it replaces is freed when the new one is in */
            have += (double)st.st_size;
        if (bytes > have) {
            cli_error("%s %s: the trajectory would be about %.3g GB (%.3g rows), more than the "
                      "%.3g GB free there: record fewer --periods or --samples",
                      opt, path, bytes / 1e9, rows, have / 1e9);
            return -1;
        }
    }
    if (!r->no_work_limit && !(bytes <= CLI_CSV_LIMIT)) {
        cli_error("%s %s: the trajectory would be about %.3g GB (%.3g rows), above the limit of "
                  "%.0f GB: record fewer --periods or --samples, or give --no-work-limit",
                  opt, path, bytes / 1e9, rows, CLI_CSV_LIMIT / 1e9);
        return -1;
    }
    return 0;
}

int cli_sweep_check(cli_run *r)
{
    if (!r->have_sweep_param) {
        cli_error("sweep: --param NAME is required");
        return -1;
    }
    if (isnan(r->sw.from) || isnan(r->sw.to)) {
        cli_error("sweep: --from and --to are required");
        return -1;
    }
    if (r->sw.steps < 1) {
        cli_error("sweep: --steps N is required (N >= 1)");
        return -1;
    }
    if (!sweep_spacing_ok(r->sw.from, r->sw.to, r->sw.spacing)) {
        cli_error("sweep: --spacing log needs --from and --to both > 0");
        return -1;
    }
    /* check both ends are valid values of the parameter */
    capsule_params q = r->p;
    const param_info *e = params_info((size_t)r->sw.param);
    double ends[2] = {r->sw.from, r->sw.to};
    for (int k = 0; k < 2; k++) {
        if (params_set(&q, r->sw.param, ends[k]) != CAP_OK) {
            cli_error("sweep: %s = %g is out of range for parameter '%s'", k ? "--to" : "--from",
                      ends[k], e->name);
            return -1;
        }
    }
    r->sw.run = r->rc;
    char msg[512];
    if (cli_sweep_work_text(&r->p, &r->sw, r->no_work_limit, msg, sizeof msg)) {
        cli_error("%s", msg);
        return -1;
    }
    return 0;
}

int cli_sweep_work_text(const capsule_params *base, const sweep_config *sw, int no_work_limit,
                        char *msg, size_t len)
{
    /* the work at the costlier end, for every value (twice for both directions) */
    double runs = (double)sw->steps * (sw->direction == SWEEP_BOTH ? 2 : 1);
    double span = (sw->run.transient + (double)sw->run.periods);
    double ends[2] = {sw->from, sw->to};
    capsule_params q = *base;
    for (int k = 0; k < 2; k++) {
        if (params_set(&q, sw->param, ends[k]) != CAP_OK)
            continue; /* the caller checked the range */
        double bytes = runs * (sizeof(sweep_point) + 8.0 * sw->run.periods);
        if (cli_work_text(&sw->run.opt, no_work_limit, &q, runs, span * params_period(&q), bytes,
                          msg, len))
            return -1;
    }
    return 0;
}
