/*
 * capsule run: integrate one parameter set through a transient and a recorded window and
 * print the steady state (docs/MODEL.md 5), as text or JSON; optionally write the trajectory CSV.
 */
#include "analytic.h"
#include "cli.h"
#include "cli_energy.h"
#include "commands.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <string.h>

static void print_params_text(FILE *f, const capsule_params *p)
{
    fprintf(f, "parameters   rho %.6g  nu %.6g", p->rho, p->nu_p);
    if (p->nu_m != p->nu_p)
        fprintf(f, " (nu- %.6g)", p->nu_m);
    fprintf(f, "  h %.6g  omega %.6g  lambda %.6g  mu %.6g", p->h, p->omega, p->lambda, p->mu_p);
    if (p->mu_m != p->mu_p)
        fprintf(f, " (mu- %.6g)", p->mu_m);
    fprintf(f, "\n");
    fprintf(f,
            "physical     M %.6g kg  m %.6g kg  l %.6g m  g %.6g m/s2  k %.6g N m/rad  "
            "c %.6g kg m2/s  A %.6g N m  Omega %.6g rad/s\n",
            p->M, p->m, p->l, p->g, params_get(p, params_find("k")),
            params_get(p, params_find("c")), params_get(p, params_find("A")),
            params_get(p, params_find("Omega")));
    fprintf(f,
            "model        normal force %s, friction %s%s; initial state (%.6g, %.6g, %.6g, %.6g)\n",
            p->normal_force == NORMAL_RIGID ? "rigid" : "paper",
            p->friction == FRICTION_SIGN ? "sign (paper's Sign(0) = 0)" : "exact events",
            p->equations == EQUATIONS_EQ18 ? ", Eq. 18 as printed" : "", p->theta0, p->dtheta0,
            p->X0, p->dX0);
}

static void print_text(const cli_run *r, const steady_summary *s)
{
    const capsule_params *p = &r->p;
    if (r->have_preset)
        printf("preset       %s\n", r->ps.name);
    print_params_text(stdout, p);
    printf("method       %s", r->rc.opt.method->name);
    if (r->rc.opt.method->adaptive)
        printf(", tol %g", r->rc.opt.tol);
    else
        printf(", dt %g", r->rc.opt.dt > 0 ? r->rc.opt.dt : params_period(p) / 1000.0);
    char tr[160];
    cli_transient_text(tr, sizeof tr, &r->rc, s);
    printf("; %s + %d recorded periods (T = %.6g)\n", tr, r->rc.periods, params_period(p));
    if (s->status != CAP_OK)
        printf("status       stopped at tau = %.10g: %s\n", s->status_tau,
               cap_status_str(s->status));
    if (s->npoincare > 0) {
        printf("average      %.10g l/period = %.6g cm/period, mean velocity %.6g cm/s\n",
               s->avg_progression, analysis_cm_per_period(p, s->avg_progression),
               analysis_velocity_cm_s(p, s->avg_progression));
        printf("theta range  [%.8g, %.8g] rad\n", s->theta_min, s->theta_max);
        printf("stuck        %.4f of the time\n", s->stick_fraction);
        if (s->period)
            printf("period       %d\n", s->period);
        else
            printf("period       none detected (1..%d)\n", ANALYSIS_MAX_PERIOD);
        const double *q = s->poincare[s->npoincare - 1];
        printf("poincare     last (theta, theta', X, X') = (%.10g, %.10g, %.10g, %.10g)\n", q[0],
               q[1], q[2], q[3]);
        cli_energy_text(stdout, &s->energy);
    }
    printf("work         %ld steps (%ld rejected), %ld rhs evaluations, %ld events\n", s->steps,
           s->rejected, s->evals, s->events);
}

/* --save-preset: the parameters after the preset and every --set, and the run settings. */
static int save_preset(const cli_run *r, const char *file, int force)
{
    preset ps;
    char err[600], path[4200];
    if (preset_capture(&ps, r->have_preset ? &r->ps : NULL, &r->p, &r->rc, file) != 0) {
        cli_error("--save-preset %s: out of memory", file);
        return -1;
    }
    if (r->nsets > 0 || !r->have_preset) {
        char d[sizeof ps.description - 1];
        int n = snprintf(d, sizeof d, "Saved by capsule run from %s",
                         r->have_preset ? r->ps.name : "the defaults (table1-ps1)");
        for (int k = 0; k < r->nsets && n > 0 && (size_t)n < sizeof d; k++)
            n += snprintf(d + n, sizeof d - (size_t)n, "%s %s", k ? "," : " with", r->sets[k]);
        if (snprintf(ps.description, sizeof ps.description, "%s.", d) < 0)
            ps.description[0] = '\0';
    }
    int st = preset_save(&ps, file, force, err, sizeof err);
    preset_free(&ps);
    if (st != 0) {
        cli_error("--save-preset: %s", err);
        return -1;
    }
    preset_save_path(file, path, sizeof path);
    fprintf(stderr, "capsule: saved preset %s\n", path);
    return 0;
}

typedef struct run_args {
    cli_run r;
    const char *csv, *save;
    int json, force, eq36;
} run_args;

/* --eq36: the paper's stick criterion against the model's phase, counted over the recorded
 * samples (the CSV's sink, when there is one, still gets each). */
typedef struct eq36_count {
    const capsule_params *p;
    traj_sink next;
    void *next_user;
    long stuck, stuck_ok, slip, slip_ok;
} eq36_count;

static int eq36_sink(void *user, const traj_sample *s)
{
    eq36_count *e = user;
    int ok = analytic_eq36_margin(e->p, s->y, s->thdd) >= 0;
    if (s->phase == PHASE_STICK) {
        e->stuck++;
        e->stuck_ok += ok;
    } else {
        e->slip++;
        e->slip_ok += ok;
    }
    return e->next ? e->next(e->next_user, s) : 0;
}

static void eq36_print(const eq36_count *e)
{
    printf("eq36         margin >= 0 (no slide predicted) in %.4f of the stuck samples and %.4f "
           "of the sliding ones (%ld and %ld samples)\n",
           e->stuck ? (double)e->stuck_ok / (double)e->stuck : NAN,
           e->slip ? (double)e->slip_ok / (double)e->slip : NAN, e->stuck, e->slip);
}

static const opt_spec run_specs[] = {
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(run_args, csv),
     .help = "write the trajectory: tau, theta, theta', X, X', phase\n(-1 back, 0 stuck, 1 "
             "forward), N, D, F, theta'', and the\npaper's Eq. 36 and Lemma 1 margins (>= 0: "
             "no slide predicted)"},
    {.name = "record-transient",
     .type = OPT_FLAG,
     .offset = offsetof(run_args, r.rc.record_transient),
     .help = "the CSV starts at tau = 0 instead of after the transient"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(run_args, json),
     .help = "print the summary as JSON"},
    {.name = "eq36",
     .type = OPT_FLAG,
     .offset = offsetof(run_args, eq36),
     .help = "also the share of the recorded samples (--samples per period) in\nwhich the "
             "paper's stick criterion, Eq. 36, predicts no slide (margin\n>= 0), while stuck and "
             "while sliding (text output)"},
    {.name = "save-preset",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(run_args, save),
     .help = "save these parameters and run settings as a preset (a bare\nNAME goes to the "
             "user's presets) before running"},
    {.name = "force",
     .type = OPT_FLAG,
     .offset = offsetof(run_args, force),
     .help = "let --save-preset replace an existing file"},
    {0}};

static const opt_group run_groups[] = {
    {NULL, run_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(run_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_run_entry = {
    .name = "run",
    .summary = "integrate one parameter set and print its steady state",
    .usage = "run [run options] [--csv FILE] [--record-transient] [--json] [--eq36]",
    .about = "Integrate from the initial state, discard the transient, record the steady state\n"
             "and print it: average progression per period (l, cm, cm/s), theta range, stick\n"
             "fraction, detected period, the Poincare points at tau = nT and the energy per\n"
             "period (input, damping, friction, their balance, power, cost of transport;\n"
             "docs/MODEL.md 3.0). The transient ends when the Poincare map has converged to a\n"
             "cycle (residual below 10 x --tol, at most 1000 periods; 100 where nothing\n"
             "contracts), unless --transient N fixes it; the recorded periods are always\n"
             "integrated.",
    .groups = run_groups,
    .exec = cmd_run,
};

/* --eq36 without --json; the check of the CSV beyond its directory: its size. */
static int run_prepare(void *args)
{
    run_args *a = args;
    if (a->eq36 && a->json) {
        cli_error("run: --eq36 adds a line to the text summary; leave out --json");
        return -1;
    }
    if (a->csv) {
        double per = a->r.rc.samples > 0 ? a->r.rc.samples : 100;
        double recorded = a->r.rc.periods + (a->r.rc.record_transient ? a->r.rc.transient : 0);
        if (cli_csv_size_check(&a->r, "--csv", a->csv, per * recorded + 1))
            return -1;
    }
    return 0;
}

static int run_body(void *args)
{
    run_args *a = args;
    if (a->save && save_preset(&a->r, a->save, a->force))
        return EXIT_FAIL;
    /* the trajectory goes to the CSV as it is made: nothing of it is held */
    trajectory t;
    traj_init(&t);
    cli_csv_stream cs;
    if (a->csv && cli_csv_stream_open(&cs, a->csv, &a->r.p, &t))
        return EXIT_FAIL;
    eq36_count e36 = {.p = &a->r.p, .next = t.sink, .next_user = t.sink_user};
    if (a->eq36)
        traj_stream(&t, eq36_sink, &e36);
    cli_progress pg;
    double T = params_period(&a->r.p);
    cli_progress_begin(&pg, "run", (a->r.rc.transient + (double)a->r.rc.periods) * T);
    a->r.rc.progress = cli_progress_tau;
    a->r.rc.progress_user = &pg;
    steady_summary s;
    analysis_run(&a->r.p, &a->r.rc, NULL, &s, a->csv || a->eq36 ? &t : NULL);
    cli_progress_end(&pg);
    int rc = EXIT_OK;
    if (a->json)
        cli_run_json(stdout, &a->r, &s);
    else
        print_text(&a->r, &s);
    if (a->eq36 && !a->json && s.status == CAP_OK)
        eq36_print(&e36);
    if (a->csv && (cli_csv_stream_close(&cs) || cs.failed))
        rc = EXIT_FAIL;
    if (s.status == CAP_CANCELLED && cli_interrupted()) {
        cli_error("run interrupted at tau = %.10g: the summary%s hold%s what was done",
                  s.status_tau, a->csv ? " and the CSV" : "", a->csv ? "" : "s");
        rc = 128 + cli_interrupted();
    } else if (s.status != 0 && !(a->csv && cs.failed)) {
        cli_error("run stopped at tau = %.10g: %s", s.status_tau, cap_status_str(s.status));
        rc = EXIT_FAIL;
    }
    traj_free(&t);
    analysis_summary_free(&s);
    return rc;
}

static const cli_output run_outputs[] = {{"--csv", offsetof(run_args, csv), 0, 0},
                                         {"--save-preset", offsetof(run_args, save), CLI_PRESET, 0},
                                         {0}};

static const cli_command run_command = {
    .entry = &cmd_run_entry,
    .run = offsetof(run_args, r),
    .task = CLI_TASK_RUN,
    .flags = CLI_WORK_RUN | CLI_JSON,
    .prepare = run_prepare,
    .body = run_body,
    .outputs = run_outputs,
    .force = offsetof(run_args, force),
    .json = offsetof(run_args, json),
};

int cmd_run(int argc, char **argv)
{
    run_args a = {0};
    return cli_main(&run_command, argc, argv, &a);
}
