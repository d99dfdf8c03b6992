/*
 * capsule run: integrate one parameter set through a transient and a recorded window and
 * print the steady state (docs/MODEL.md 5), as text or JSON; optionally write the trajectory CSV.
 */
#include "analytic.h"
#include "cli.h"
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
    }
    printf("work         %ld steps (%ld rejected), %ld rhs evaluations, %ld events\n", s->steps,
           s->rejected, s->evals, s->events);
}

static void print_json(const cli_run *r, const steady_summary *s)
{
    const capsule_params *p = &r->p;
    FILE *f = stdout;
    fputs("{\n  \"status\": ", f);
    json_string(f, cap_status_name(s->status));
    fputs(",\n  \"status_message\": ", f);
    json_string(f, cap_status_str(s->status));
    fputs(",\n  \"status_tau\": ", f);
    json_number(f, s->status ? s->status_tau : NAN);
    fputs(",\n  \"avg_progression\": ", f);
    json_number(f, s->avg_progression);
    fputs(",\n  \"avg_progression_cm\": ", f);
    json_number(f, analysis_cm_per_period(p, s->avg_progression));
    fputs(",\n  \"mean_velocity_cm_s\": ", f);
    json_number(f, analysis_velocity_cm_s(p, s->avg_progression));
    fputs(",\n  \"theta_min\": ", f);
    json_number(f, s->npoincare ? s->theta_min : NAN);
    fputs(",\n  \"theta_max\": ", f);
    json_number(f, s->npoincare ? s->theta_max : NAN);
    fputs(",\n  \"stick_fraction\": ", f);
    json_number(f, s->stick_fraction);
    fprintf(f, ",\n  \"period\": %d", s->period);
    fputs(",\n  \"tau_start\": ", f);
    json_number(f, s->tau_start);
    fputs(",\n  \"tau_end\": ", f);
    json_number(f, s->tau_end);
    fputs(",\n  \"final_state\": [", f);
    for (int k = 0; k < 4; k++) {
        if (k)
            fputs(", ", f);
        json_number(f, s->final_state[k]);
    }
    fputs("],\n  \"poincare\": [", f);
    for (int n = 0; n < s->npoincare; n++) {
        fputs(n ? ",\n    [" : "\n    [", f);
        for (int k = 0; k < 4; k++) {
            if (k)
                fputs(", ", f);
            json_number(f, s->poincare[n][k]);
        }
        fputc(']', f);
    }
    fputs("],\n  \"method\": ", f);
    json_string(f, r->rc.opt.method->name);
    fputs(",\n  \"tol\": ", f);
    json_number(f, r->rc.opt.tol);
    fputs(",\n  \"transient\": ", f);
    cli_json_transient(f, &r->rc, s);
    fprintf(f, ",\n  \"periods\": %d", r->rc.periods);
    fprintf(f, ",\n  \"steps\": %ld,\n  \"rhs_evals\": %ld,\n  \"events\": %ld", s->steps, s->evals,
            s->events);
    fputs(",\n  \"preset\": ", f);
    if (r->have_preset)
        json_string(f, r->ps.name);
    else
        fputs("null", f);
    fputs(",\n  \"params\": ", f);
    json_params(f, p);
    fputs("\n}\n", f);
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
    int json, force;
} run_args;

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
    .usage = "run [run options] [--csv FILE] [--record-transient] [--json]",
    .about = "Integrate from the initial state, discard the transient, record the steady state\n"
             "and print it: average progression per period (l, cm, cm/s), theta range, stick\n"
             "fraction, detected period and the Poincare points at tau = nT. The transient ends\n"
             "when the Poincare map has converged to a cycle (residual below 10 x --tol, at\n"
             "most 1000 periods; 100 where nothing contracts), unless --transient N fixes it;\n"
             "the recorded periods are always integrated.",
    .groups = run_groups,
    .exec = cmd_run,
};

int cmd_run(int argc, char **argv)
{
    run_args a = {0};
    cli_run_init(&a.r);
    a.r.task = CLI_TASK_RUN;
    int rc = opt_parse(&cmd_run_entry, argc, argv, &a, &a.r.given);
    if (rc != OPT_GO)
        goto out;
    rc = EXIT_USAGE;
    if (cli_run_finish(&a.r) || cli_run_work(&a.r, 1))
        goto out;
    /* every output is checked before anything is written or run */
    if (a.csv && fileio_check_writable(a.csv) != 0) {
        cli_error("--csv %s: cannot write there: %s", a.csv, fileio_strerror(errno));
        goto out;
    }
    if (a.csv) {
        double per = a.r.rc.samples > 0 ? a.r.rc.samples : 100;
        double recorded = a.r.rc.periods + (a.r.rc.record_transient ? a.r.rc.transient : 0);
        if (cli_csv_size_check(&a.r, "--csv", a.csv, per * recorded + 1))
            goto out;
    }
    if (a.save) {
        char path[4200];
        if (preset_save_path(a.save, path, sizeof path) != 0) {
            cli_error("--save-preset: '%s' is not a preset name or file", a.save);
            goto out;
        }
        if (preset_is_path(a.save) && fileio_check_writable(path) != 0) {
            cli_error("--save-preset %s: cannot write there: %s", path, fileio_strerror(errno));
            goto out;
        }
    }
    if (a.save && save_preset(&a.r, a.save, a.force)) {
        rc = EXIT_FAIL;
        goto out;
    }
    /* the trajectory goes to the CSV as it is made: nothing of it is held */
    trajectory t;
    traj_init(&t);
    cli_csv_stream cs;
    if (a.csv && cli_csv_stream_open(&cs, a.csv, &a.r.p, &t)) {
        rc = EXIT_FAIL;
        goto out;
    }
    cli_progress pg;
    double T = params_period(&a.r.p);
    cli_progress_begin(&pg, "run", (a.r.rc.transient + (double)a.r.rc.periods) * T);
    a.r.rc.progress = cli_progress_tau;
    a.r.rc.progress_user = &pg;
    steady_summary s;
    analysis_run(&a.r.p, &a.r.rc, NULL, &s, a.csv ? &t : NULL);
    cli_progress_end(&pg);
    rc = EXIT_OK;
    if (a.json)
        print_json(&a.r, &s);
    else
        print_text(&a.r, &s);
    if (a.csv && (cli_csv_stream_close(&cs) || cs.failed))
        rc = EXIT_FAIL;
    if (s.status == CAP_CANCELLED && cli_interrupted()) {
        cli_error("run interrupted at tau = %.10g: the summary%s hold%s what was done",
                  s.status_tau, a.csv ? " and the CSV" : "", a.csv ? "" : "s");
        rc = 128 + cli_interrupted();
    } else if (s.status != 0 && !(a.csv && cs.failed)) {
        cli_error("run stopped at tau = %.10g: %s", s.status_tau, cap_status_str(s.status));
        rc = EXIT_FAIL;
    }
    traj_free(&t);
    analysis_summary_free(&s);
out:
    cli_run_free(&a.r);
    return rc;
}
