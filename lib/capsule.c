/*
 * libcapsule (include/capsule/capsule.h): the program's engines behind a small C API.
 *
 * A handle keeps the options a command line would carry ("--preset", "table2-ps2", "--set",
 * "nu=1.3", "--tol", "1e-10"). Every call parses them afresh through the commands' own
 * prologue (cli_start: the option tables, the preset, every --set, the checks and the work
 * limits) with the task of the command it stands for, then runs that command's engine with the
 * same configuration, so a result is the command's to the last bit. A new option is tried at
 * once and dropped again when the prologue refuses it. The commands' error messages, which go
 * to stderr on the command line, are caught here (opt_error_sink) and become capsule_error.
 * Nothing here prints, installs a signal handler or exits. Presets are found from the
 * library's own place (PREFIX/lib/libcapsule.so.0: PREFIX/share/capsule/presets; build/: the
 * source tree's presets/), as the program finds them from its own.
 */
#define _GNU_SOURCE /* dladdr */
#include "lib.h"
#include "status.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const opt_spec lib_grid_specs[] = {
    CLI_AXIS_SPEC("x", offsetof(lib_args, x), CLI_GIVEN_X, "the first axis"),
    CLI_AXIS_SPEC("y", offsetof(lib_args, y), CLI_GIVEN_Y, "the second axis"),
    {0}};
/* every call takes the sweep options too (--ic, --direction, --threads: capsule_option) */
const opt_group lib_run_groups[] = {{"Sweep options", cli_sweep_specs, offsetof(lib_args, r), NULL},
                                    {"Run options", cli_run_specs, offsetof(lib_args, r), NULL},
                                    {0}};
static const opt_group grid_groups[] = {{NULL, lib_grid_specs, 0, NULL},
                                        {"Run options", cli_run_specs, offsetof(lib_args, r), NULL},
                                        {0}};
static const cmd_entry run_entry = {.name = "run", .groups = lib_run_groups};
static const cmd_entry sweep_entry = {.name = "sweep", .groups = lib_run_groups};
static const cmd_entry map_entry = {.name = "map", .groups = grid_groups};
static const cmd_entry basins_entry = {.name = "basins", .groups = grid_groups};

static int map_check(void *args)
{
    lib_args *a = args;
    return cli_grid_check("map", a->r.given, &a->x, &a->y, 1);
}

static int map_prepare(void *args)
{
    lib_args *a = args;
    double runs = (double)a->x.n * a->y.n;
    return cli_grid_work(&a->r, &a->x, &a->y, runs, a->r.rc.transient + (double)a->r.rc.periods,
                         runs * sizeof(map_point));
}

static int basins_check(void *args)
{
    lib_args *a = args;
    return cli_grid_check("basins", a->r.given, &a->x, &a->y, 1);
}

/* as capsule basins: the run, Newton's few periods, the pass and 100 periods of Benettin's */
static int basins_prepare(void *args)
{
    lib_args *a = args;
    double runs = (double)a->x.n * a->y.n;
    double span = a->r.rc.transient + (double)a->r.rc.periods + 10 + 2.6 * 100;
    return cli_grid_work(&a->r, &a->x, &a->y, runs, span,
                         runs * sizeof(attractor_orbit) + runs * sizeof(basins_cell));
}

static const cli_command run_command = {
    .entry = &run_entry, .task = CLI_TASK_RUN, .flags = CLI_WORK_RUN};
static const cli_command sweep_command = {
    .entry = &sweep_entry, .task = CLI_TASK_SWEEP, .flags = CLI_SWEEP};
static const cli_command map_command = {
    .entry = &map_entry, .task = CLI_TASK_SWEEP, .check = map_check, .prepare = map_prepare};
static const cli_command basins_command = {.entry = &basins_entry,
                                           .task = CLI_TASK_TRAJ,
                                           .check = basins_check,
                                           .prepare = basins_prepare};

void lib_fail(capsule *c, const char *fmt, ...)
{
    if (c->err[0])
        return; /* the first message is the one that names the cause */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err, sizeof c->err, fmt, ap);
    va_end(ap);
}

static void catch_error(void *user, const char *msg)
{
    lib_fail(user, "%s", msg);
}

const char *capsule_version(void)
{
    return CAPSULE_LIB_VERSION;
}

const char *capsule_status_name(int status)
{
    return cap_status_name(status);
}

capsule *capsule_new(void)
{
    Dl_info info;
    char *self = NULL;
    if (dladdr((void *)(size_t)capsule_new, &info) && info.dli_fname &&
        (self = realpath(info.dli_fname, NULL)))
        preset_origin(self);
    free(self);
    capsule *c = calloc(1, sizeof *c);
    if (!c || !(c->argv = malloc(8 * sizeof *c->argv)) || !(c->argv[0] = strdup("capsule"))) {
        capsule_free(c);
        return NULL;
    }
    c->argc = 1;
    c->cap = 8;
    return c;
}

void capsule_free(capsule *c)
{
    if (!c)
        return;
    for (int i = 0; c->argv && i < c->argc; i++)
        free(c->argv[i]);
    free(c->argv);
    free(c);
}

const char *capsule_error(const capsule *c)
{
    return c ? c->err : "no capsule handle";
}

void capsule_release(void *p)
{
    free(p);
}

/* Start a call: clear the error and catch the commands' messages. */
capsule *lib_enter(capsule *c)
{
    if (!c)
        return NULL;
    c->err[0] = '\0';
    opt_error_sink(catch_error, c);
    return c;
}

int lib_leave(capsule *c, int rc)
{
    opt_error_sink(NULL, NULL);
    if (rc != 0 && !c->err[0])
        lib_fail(c, "failed");
    if (rc == 0)
        c->err[0] = '\0';
    return rc;
}

/*
 * Parse the handle's options and n more (extra) as command cmd into a: 0 when the work may
 * start, else -1 with the error kept. The caller frees a->r (cli_run_free) in either case.
 */
int lib_start(capsule *c, const cli_command *cmd, lib_args *a, const char *const *extra, int n)
{
    char **argv = malloc(((size_t)c->argc + (size_t)n + 1) * sizeof *argv);
    memset(a, 0, sizeof *a);
    if (!argv) {
        cli_run_init(&a->r);
        lib_fail(c, "out of memory");
        return -1;
    }
    memcpy(argv, c->argv, (size_t)c->argc * sizeof *argv);
    for (int k = 0; k < n; k++)
        argv[c->argc + k] = (char *)extra[k];
    argv[c->argc + n] = NULL;
    cli_command run = *cmd;
    run.run = offsetof(lib_args, r);
    int rc = cli_start(&run, c->argc + n, argv, a);
    free(argv);
    if (rc != OPT_GO) {
        lib_fail(c, "invalid options");
        return -1;
    }
    a->r.sw.backend = NULL;
    return 0;
}

/* Append options to the handle when a run would take them (an invalid one is dropped). */
static int add(capsule *c, const char *a0, const char *a1)
{
    int n = a1 ? 2 : 1;
    if (c->argc + n > c->cap) {
        char **v = realloc(c->argv, (size_t)(c->cap * 2 + n) * sizeof *v);
        if (!v) {
            lib_fail(c, "out of memory");
            return -1;
        }
        c->argv = v;
        c->cap = c->cap * 2 + n;
    }
    const char *in[2] = {a0, a1};
    for (int k = 0; k < n; k++)
        if (!(c->argv[c->argc + k] = strdup(in[k]))) {
            while (k-- > 0)
                free(c->argv[c->argc + k]);
            lib_fail(c, "out of memory");
            return -1;
        }
    c->argc += n;
    lib_args a;
    int rc = lib_start(c, &run_command, &a, NULL, 0);
    cli_run_free(&a.r);
    if (rc != 0) {
        c->argc -= n;
        for (int k = 0; k < n; k++)
            free(c->argv[c->argc + k]);
    }
    return rc;
}

int capsule_preset(capsule *c, const char *name)
{
    if (!lib_enter(c))
        return -1;
    if (!name)
        lib_fail(c, "capsule_preset: no preset name");
    return lib_leave(c, name ? add(c, "--preset", name) : -1);
}

int capsule_set(capsule *c, const char *name, const char *value)
{
    if (!lib_enter(c))
        return -1;
    if (!name || !value || strchr(name, '=')) {
        lib_fail(c, "capsule_set: give a parameter name and a value");
        return lib_leave(c, -1);
    }
    size_t len = strlen(name) + strlen(value) + 2;
    char *s = malloc(len);
    if (!s) {
        lib_fail(c, "out of memory");
        return lib_leave(c, -1);
    }
    snprintf(s, len, "%s=%s", name, value);
    int rc = add(c, "--set", s);
    free(s);
    return lib_leave(c, rc);
}

int capsule_set_num(capsule *c, const char *name, double value)
{
    char v[40];
    snprintf(v, sizeof v, "%.17g", value);
    return capsule_set(c, name, v);
}

int capsule_option(capsule *c, const char *name, const char *value)
{
    if (!lib_enter(c))
        return -1;
    static const char *const not_here[] = {"help", "preset", "set",   "param",
                                           "from", "to",     "steps", NULL};
    int taken = 0;
    for (int k = 0; name && not_here[k]; k++)
        taken |= !strcmp(name, not_here[k]);
    if (!name || !name[0] || name[0] == '-' || taken) {
        lib_fail(c,
                 "capsule_option: '%s' is not a run option (without dashes; presets, parameters "
                 "and a sweep's range through capsule_preset, capsule_set and capsule_sweep)",
                 name ? name : "(null)");
        return lib_leave(c, -1);
    }
    char opt[80];
    if (snprintf(opt, sizeof opt, "--%s", name) >= (int)sizeof opt) {
        lib_fail(c, "capsule_option: '%s' is not a run option", name);
        return lib_leave(c, -1);
    }
    return lib_leave(c, add(c, opt, value));
}

int capsule_get(capsule *c, const char *name, double *value)
{
    if (!lib_enter(c))
        return -1;
    int i = name ? params_find(name) : -1;
    if (i < 0) {
        lib_fail(c, "capsule_get: unknown parameter '%s'", name ? name : "(null)");
        return lib_leave(c, -1);
    }
    lib_args a;
    int rc = lib_start(c, &run_command, &a, NULL, 0);
    if (rc == 0)
        *value = params_get(&a.r.p, i);
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

void lib_energy(const energy_period *e, capsule_energy *o)
{
    o->valid = e->valid;
    o->W_in = e->valid ? e->W_in : NAN;
    o->W_damp = e->valid ? e->W_damp : NAN;
    o->W_fric = e->valid ? e->W_fric : NAN;
    o->balance = e->valid ? e->balance : NAN;
    o->power_W = e->valid ? e->power_W : NAN;
    o->cost = e->valid ? e->cost : NAN;
    o->speed_m_s = e->valid ? e->speed_m_s : NAN;
}

static void steady_out(const capsule_params *p, const steady_summary *s, capsule_steady *o)
{
    o->status = s->status;
    o->status_tau = s->status ? s->status_tau : NAN;
    o->avg_progression = s->avg_progression;
    o->avg_progression_cm = analysis_cm_per_period(p, s->avg_progression);
    o->mean_velocity_cm_s = analysis_velocity_cm_s(p, s->avg_progression);
    o->theta_min = s->npoincare ? s->theta_min : NAN;
    o->theta_max = s->npoincare ? s->theta_max : NAN;
    o->stick_fraction = s->stick_fraction;
    o->period = s->period;
    o->transient = s->transient_used;
    o->tau_start = s->tau_start;
    o->tau_end = s->tau_end;
    memcpy(o->final_state, s->final_state, sizeof o->final_state);
    o->steps = s->steps;
    o->rhs_evals = s->evals;
    o->events = s->events;
    lib_energy(&s->energy, &o->energy);
}

int capsule_run(capsule *c, capsule_steady *out)
{
    if (!lib_enter(c))
        return -1;
    lib_args a;
    int rc = lib_start(c, &run_command, &a, NULL, 0);
    if (rc == 0) {
        steady_summary s;
        analysis_run(&a.r.p, &a.r.rc, NULL, &s, NULL);
        steady_out(&a.r.p, &s, out);
        analysis_summary_free(&s);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

char *capsule_run_json(capsule *c)
{
    if (!lib_enter(c))
        return NULL;
    lib_args a;
    char *text = NULL;
    size_t len = 0;
    int rc = lib_start(c, &run_command, &a, NULL, 0);
    if (rc == 0) {
        steady_summary s;
        analysis_run(&a.r.p, &a.r.rc, NULL, &s, NULL);
        FILE *f = open_memstream(&text, &len);
        if (f) {
            cli_run_json(f, &a.r, &s);
            if (fclose(f) != 0) {
                free(text);
                text = NULL;
            }
        }
        if (!text) {
            lib_fail(c, "out of memory");
            rc = -1;
        }
        analysis_summary_free(&s);
    }
    cli_run_free(&a.r);
    lib_leave(c, rc);
    return text;
}

int capsule_trajectory(capsule *c, capsule_sample **samples, size_t *n, capsule_event **events,
                       size_t *nevents)
{
    if (!lib_enter(c))
        return -1;
    *samples = NULL;
    *events = NULL;
    *n = *nevents = 0;
    lib_args a;
    int rc = lib_start(c, &run_command, &a, NULL, 0);
    double rows = (a.r.rc.samples > 0 ? a.r.rc.samples : 100) *
                  (a.r.rc.periods + (a.r.rc.record_transient ? a.r.rc.transient : 0.0));
    if (rc == 0 && rows + 1 > (double)TRAJ_MAX_HELD) {
        lib_fail(c,
                 "the trajectory would be %.3g samples, more than the %zu held in memory: record "
                 "fewer periods or samples",
                 rows + 1, TRAJ_MAX_HELD);
        rc = -1;
    }
    if (rc == 0) {
        trajectory t;
        traj_init(&t);
        steady_summary s;
        if (a.r.rc.samples <= 0)
            a.r.rc.samples = 100;
        analysis_run(&a.r.p, &a.r.rc, NULL, &s, &t);
        *samples = malloc((t.n ? t.n : 1) * sizeof **samples);
        *events = malloc((t.nev ? t.nev : 1) * sizeof **events);
        if (!*samples || !*events) {
            free(*samples);
            free(*events);
            *samples = NULL;
            *events = NULL;
            lib_fail(c, "out of memory");
            rc = -1;
        } else {
            for (size_t k = 0; k < t.n; k++) {
                const traj_sample *q = &t.s[k];
                (*samples)[k] = (capsule_sample){q->tau,   q->y[0], q->y[1], q->y[2], q->y[3],
                                                 q->phase, q->N,    q->D,    q->F};
            }
            for (size_t k = 0; k < t.nev; k++)
                (*events)[k] = (capsule_event){t.ev_tau[k], t.ev_phase[k]};
            *n = t.n;
            *nevents = t.nev;
        }
        if (rc == 0 && s.status != CAP_OK) {
            lib_fail(c, "run stopped at tau = %.10g: %s", s.status_tau, cap_status_str(s.status));
            rc = -1;
        }
        analysis_summary_free(&s);
        traj_free(&t);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

/* An engine's status as the command takes it (cli_engine_verdict without the signals). */
static int engine_status(capsule *c, const char *what, int st)
{
    if (st == CAP_OK)
        return 0;
    lib_fail(c, "%s failed: %s", what, cap_status_str(st));
    return -1;
}

/* A point of the sweep or the map at (x, y) with parameters p, from its run's brief. */
static void lib_point(const capsule_params *p, const steady_brief *b, double x, double y,
                      capsule_point *o)
{
    *o = (capsule_point){.x = x,
                         .y = y,
                         .status = b->status,
                         .avg_progression = b->avg_progression,
                         .theta_min = b->theta_min,
                         .theta_max = b->theta_max,
                         .avg_progression_cm = analysis_cm_per_period(p, b->avg_progression),
                         .stick_fraction = b->stick_fraction,
                         .period = b->period,
                         .transient = b->transient_used,
                         .cycle = b->cycle,
                         .residual = b->residual};
    lib_energy(&b->energy, &o->energy);
}

int capsule_sweep(capsule *c, const char *param, double from, double to, int steps,
                  capsule_point **pts, size_t *n)
{
    if (!lib_enter(c))
        return -1;
    *pts = NULL;
    *n = 0;
    char f[40], t[40], k[24];
    snprintf(f, sizeof f, "%.17g", from);
    snprintf(t, sizeof t, "%.17g", to);
    snprintf(k, sizeof k, "%d", steps);
    const char *extra[8] = {"--param", param ? param : "", "--from", f, "--to", t, "--steps", k};
    lib_args a;
    int rc = lib_start(c, &sweep_command, &a, extra, 8);
    if (rc == 0) {
        sweep_result res = {0};
        rc = engine_status(c, "sweep", sweep_run(&a.r.p, &a.r.sw, &res, NULL, NULL));
        if (rc == 0 && !(*pts = malloc((res.n ? res.n : 1) * sizeof **pts))) {
            lib_fail(c, "out of memory");
            rc = -1;
        }
        for (size_t i = 0; rc == 0 && i < res.n; i++) {
            const sweep_point *q = &res.pts[i];
            capsule_params p = a.r.p;
            params_set(&p, a.r.sw.param, q->value);
            capsule_point *o = &(*pts)[i];
            lib_point(&p, &q->s, q->value, NAN, o);
            o->direction = q->dir;
            if (!q->npoincare)
                o->theta_min = o->theta_max = NAN;
        }
        if (rc == 0)
            *n = res.n;
        sweep_result_free(&res);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

int capsule_map(capsule *c, const char *x, const char *y, capsule_point **pts, size_t *n)
{
    if (!lib_enter(c))
        return -1;
    *pts = NULL;
    *n = 0;
    const char *extra[4] = {"--x", x ? x : "", "--y", y ? y : ""};
    lib_args a;
    int rc = lib_start(c, &map_command, &a, extra, 4);
    if (rc == 0) {
        map_config mc = {.x = a.x, .y = a.y, .threads = a.r.sw.threads, .attractors = 1};
        mc.run = a.r.rc;
        mc.run.samples = 0;
        map_result m = {0};
        rc = engine_status(c, "map", map_run(&a.r.p, &mc, &m, NULL, NULL));
        size_t total = rc == 0 ? (size_t)m.nx * m.ny : 0;
        if (rc == 0 && !(*pts = malloc((total ? total : 1) * sizeof **pts))) {
            lib_fail(c, "out of memory");
            rc = -1;
        }
        for (size_t i = 0; rc == 0 && i < total; i++) {
            const map_point *q = &m.pts[i];
            capsule_params p = a.r.p;
            params_set(&p, mc.x.param, q->x);
            params_set(&p, mc.y.param, q->y);
            capsule_point *o = &(*pts)[i];
            lib_point(&p, &q->s, q->x, q->y, o);
        }
        if (rc == 0)
            *n = total;
        map_result_free(&m);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

int capsule_basins(capsule *c, const char *x, const char *y, capsule_cell **cells, size_t *n,
                   int *nattractors)
{
    if (!lib_enter(c))
        return -1;
    *cells = NULL;
    *n = 0;
    *nattractors = 0;
    const char *extra[4] = {"--x", x ? x : "", "--y", y ? y : ""};
    lib_args a;
    int rc = lib_start(c, &basins_command, &a, extra, 4);
    if (rc == 0) {
        basins_config bc;
        basins_config_default(&bc);
        bc.x = a.x;
        bc.y = a.y;
        bc.threads = a.r.sw.threads;
        bc.run = a.r.rc;
        bc.run.samples = 0;
        bc.attr.opt = a.r.rc.opt;
        bc.attr.chaos_periods = a.r.p.friction == FRICTION_SIGN ? 0 : 100;
        basins_result b;
        memset(&b, 0, sizeof b);
        rc = engine_status(c, "basins", basins_run(&a.r.p, &bc, &b, NULL, NULL));
        size_t total = rc == 0 ? (size_t)b.nx * b.ny : 0;
        if (rc == 0 && !(*cells = malloc((total ? total : 1) * sizeof **cells))) {
            lib_fail(c, "out of memory");
            rc = -1;
        }
        for (size_t i = 0; rc == 0 && i < total; i++) {
            const basins_cell *q = &b.cells[i];
            (*cells)[i] = (capsule_cell){
                q->x, q->y, q->status, q->entry, q->period, q->avg_progression, q->lyapunov};
        }
        if (rc == 0) {
            *n = total;
            *nattractors = (int)b.cat.n;
        }
        basins_result_free(&b);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}
