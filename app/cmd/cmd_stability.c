/*
 * capsule stability: the periodic orbit a run settles on and its Floquet multipliers. The run
 * options give a steady-state run (analysis_run); from its final state, a section tau = nT,
 * Newton's method on the K-period stroboscopic map (core/floquet.c) converges to the orbit,
 * K from --period or else the period the run detected. Printed: the orbit point, the Newton
 * residual, the switches of one pass, the multipliers of the reduced state (theta, theta', X')
 * with stability and the kind of the leading one; as text or JSON. A run that does not converge
 * says so and prints no orbit (exit 1).
 */
#include "cli.h"
#include "commands.h"
#include "floquet.h"
#include "model.h"
#include "status.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef struct stability_args {
    cli_run r;
    int period, json;
} stability_args;

static const opt_spec stability_specs[] = {
    {.name = "period",
     .type = OPT_INT,
     .arg = "K",
     .offset = offsetof(stability_args, period),
     .lo = 1,
     .hi = 1000,
     .help = "look for a fixed point of the K-period map (default: the\nperiod the run "
             "detects, else 1)"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(stability_args, json),
     .help = "print as JSON"},
    {0}};

static const opt_group stability_groups[] = {
    {NULL, stability_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(stability_args, r), cli_run_help_extra},
    {0}};

static void stability_help_tail(FILE *f)
{
    fputs("Multipliers are those of the reduced state (theta, theta', X'): X never enters the\n"
          "equations (translation invariance), so it has none. While stuck, X' = 0 is imposed:\n"
          "a sticking orbit has a multiplier 0. The leading multiplier tells what its crossing\n"
          "of the unit circle brings: real positive a fold or symmetry breaking, real negative\n"
          "a period doubling, a complex pair a torus (Neimark-Sacker). Needs friction=exact.\n",
          f);
}

const cmd_entry cmd_stability_entry = {
    .name = "stability",
    .summary = "the periodic orbit of a run and its Floquet multipliers",
    .usage = "stability [run options] [--period K] [--json]",
    .about = "Run to the steady state, converge by Newton's method on the K-period stroboscopic\n"
             "map (tau = nT) to the periodic orbit and print the orbit point, the Newton\n"
             "residual, the switches of one period, the Floquet multipliers (real, imaginary,\n"
             "modulus), whether the orbit is stable and the kind of the leading multiplier.",
    .groups = stability_groups,
    .help_tail = stability_help_tail,
    .exec = cmd_stability,
};

static const char *kind_text(int kind)
{
    return kind == FLOQUET_COMPLEX    ? "complex pair: a torus (Neimark-Sacker) ahead"
           : kind == FLOQUET_REAL_NEG ? "real negative: period doubling ahead"
                                      : "real positive: a fold or symmetry breaking ahead";
}

static const char *kind_name(int kind)
{
    return kind == FLOQUET_COMPLEX    ? "complex"
           : kind == FLOQUET_REAL_NEG ? "real_negative"
                                      : "real_positive";
}

/* "slip+, slip-, stick, ..." : the phases visited in one pass, from the section on. */
static void sequence(const floquet_result *f, char *buf, size_t len)
{
    int n = snprintf(buf, len, "%s", floquet_phase_name(f->start_phase));
    int m = f->nevents < FLOQUET_MAX_EVENTS ? f->nevents : FLOQUET_MAX_EVENTS;
    for (int k = 0; k < m && n > 0 && (size_t)n < len; k++)
        n += snprintf(buf + n, len - (size_t)n, ", %s", floquet_phase_name(f->ev[k].to));
    if (m < f->nevents && n > 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, ", ...");
}

static void print_text(const stability_args *a, const steady_summary *s, int K,
                       const floquet_result *f)
{
    const capsule_params *p = &a->r.p;
    if (a->r.have_preset)
        printf("preset       %s\n", a->r.ps.name);
    printf("parameters   rho %.6g  nu %.6g", p->rho, p->nu_p);
    if (p->nu_m != p->nu_p)
        printf(" (nu- %.6g)", p->nu_m);
    printf("  h %.6g  omega %.6g  lambda %.6g  mu %.6g", p->h, p->omega, p->lambda, p->mu_p);
    if (p->mu_m != p->mu_p)
        printf(" (mu- %.6g)", p->mu_m);
    printf("  normal force %s\n", p->normal_force == NORMAL_RIGID ? "rigid" : "paper");
    printf("start        the state after %d + %d periods (%s, tol %g); the run's period: ",
           a->r.rc.transient, a->r.rc.periods, a->r.rc.opt.method->name, a->r.rc.opt.tol);
    if (s->period)
        printf("%d\n", s->period);
    else
        printf("none detected\n");
    if (f->status != CAP_OK) {
        printf("orbit        none found: %s (period %d, residual %.3g after %d Newton steps and "
               "%d restarts)\n",
               cap_status_str(f->status), K, f->residual, f->iterations, f->restarts);
        return;
    }
    double T = params_period(p);
    printf("orbit        period %d: (theta, theta', X') = (%.10f, %.10f, %.10f) at tau = nT\n",
           f->period, f->orbit[0], f->orbit[1], f->orbit[3]);
    if (f->period != K)
        printf("             (found as a fixed point of the %d-period map)\n", K);
    K = f->period;
    printf("             (X is immaterial: translation invariance); progression %.10g l/period\n",
           f->progression);
    printf("residual     %.3g (max |P(y) - y|) after %d Newton steps", f->residual, f->iterations);
    if (f->restarts)
        printf(", %d restarts", f->restarts);
    printf("\n");
    char seq[512];
    sequence(f, seq, sizeof seq);
    printf("events       %s  (%d switches in %d period%s, T = %.6g)\n", seq, f->nevents, K,
           K > 1 ? "s" : "", T);
    int m = f->nevents < FLOQUET_MAX_EVENTS ? f->nevents : FLOQUET_MAX_EVENTS;
    for (int k = 0; k < m && k < 12; k++)
        printf("             tau = nT + %-12.8f %s -> %s\n", f->ev[k].tau,
               floquet_phase_name(f->ev[k].from), floquet_phase_name(f->ev[k].to));
    printf("multipliers  of the reduced state (theta, theta', X'); X excluded by translation "
           "invariance\n");
    printf("             %14s %14s %14s\n", "re", "im", "|mu|");
    for (int k = 0; k < 3; k++) {
        /* a zero multiplier (sticking) is zero to rounding: show its size, not -0.0000000000 */
        const char *fmt = f->mod[k] < 1e-10 ? "             %14.3g %14.3g %14.3g\n"
                                            : "             %14.10f %14.10f %14.10f\n";
        printf(fmt, f->re[k], f->im[k], f->mod[k]);
    }
    printf("stable       %s (largest |mu| = %.8g)\n", f->stable ? "yes" : "no", f->mod[0]);
    printf("leading      %s\n", kind_text(f->kind));
    if (f->tangent_status != CAP_OK)
        printf("warning      at tau = nT + %.8g %s: the multipliers are one-sided there\n",
               f->tangent_tau, cap_status_str(f->tangent_status));
}

/* The orbit found: its point, multipliers, monodromy matrix, events. */
static void print_json_orbit(json_writer *w, const floquet_result *f)
{
    json_nums(w, "orbit", f->orbit, 4);
    cli_json_multipliers(w, "multipliers", f->re, f->im, f->mod, 3);
    json_array(w, "monodromy", JSON_INLINE);
    for (int i = 0; i < 3; i++)
        json_nums(w, NULL, &f->M[3 * i], 3);
    json_end(w);
    json_bool(w, "stable", f->stable);
    json_str(w, "leading", kind_name(f->kind));
    json_str(w, "start_phase", floquet_phase_name(f->start_phase));
    json_array(w, "events", JSON_LINES);
    int m = f->nevents < FLOQUET_MAX_EVENTS ? f->nevents : FLOQUET_MAX_EVENTS;
    for (int k = 0; k < m; k++) {
        json_object(w, NULL, JSON_INLINE);
        json_num(w, "tau", f->ev[k].tau);
        json_str(w, "from", floquet_phase_name(f->ev[k].from));
        json_str(w, "to", floquet_phase_name(f->ev[k].to));
        json_end(w);
    }
    json_end(w);
    json_int(w, "nevents", f->nevents);
    char seq[512];
    sequence(f, seq, sizeof seq);
    json_str(w, "sequence", seq);
    json_num(w, "progression", f->progression);
    json_bool(w, "grazing", f->tangent_status != CAP_OK);
}

static void print_json(const stability_args *a, const steady_summary *s, int K,
                       const floquet_result *f)
{
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    cli_json_status(&w, f->status);
    if (s->status != CAP_OK)
        json_num(&w, "status_tau", s->status_tau);
    json_int(&w, "period", f->status == CAP_OK ? f->period : K);
    json_int(&w, "period_searched", K);
    json_int(&w, "run_period", s->period);
    cli_json_reduced(&w, "multipliers of the reduced state (theta, theta', X'); X is excluded by "
                         "translation invariance (orbit[2] is the run's X at the section)");
    json_num(&w, "residual", f->residual);
    json_int(&w, "iterations", f->iterations);
    json_int(&w, "restarts", f->restarts);
    if (f->status == CAP_OK) {
        print_json_orbit(&w, f);
    } else {
        json_null(&w, "orbit");
        json_null(&w, "multipliers");
        json_null(&w, "stable");
        json_null(&w, "events");
    }
    cli_json_method(&w, &a->r.rc);
    json_int(&w, "transient", a->r.rc.transient);
    json_int(&w, "periods", a->r.rc.periods);
    cli_json_preset_params(&w, &a->r);
    json_end(&w);
    json_finish(&w);
}

/* The JSON of a run that stopped before the orbit was searched: its status, no orbit. */
static void print_stopped(const stability_args *a, const steady_summary *s)
{
    floquet_result none;
    memset(&none, 0, sizeof none);
    none.status = s->status;
    none.residual = NAN;
    print_json(a, s, a->period ? a->period : 1, &none);
}

static int stability_body(void *args)
{
    stability_args *a = args;
    steady_summary s;
    a->r.rc.samples = 0;
    cli_progress pg;
    cli_progress_begin(&pg, "stability",
                       (a->r.rc.transient + (double)a->r.rc.periods) * params_period(&a->r.p));
    a->r.rc.progress = cli_progress_tau;
    a->r.rc.progress_user = &pg;
    analysis_run(&a->r.p, &a->r.rc, NULL, &s, NULL);
    cli_progress_end(&pg);
    if (s.status == CAP_CANCELLED && cli_interrupted()) {
        cli_error("stability interrupted at tau = %.10g, in the run to the steady state: no orbit "
                  "searched",
                  s.status_tau);
        if (a->json)
            print_stopped(a, &s);
        analysis_summary_free(&s);
        return 128 + cli_interrupted();
    }
    if (s.status != CAP_OK) {
        if (a->json)
            print_stopped(a, &s);
        cli_error("stability: the run stopped at tau = %.10g: %s", s.status_tau,
                  cap_status_str(s.status));
        analysis_summary_free(&s);
        return EXIT_FAIL;
    }
    floquet_config fc;
    floquet_config_default(&fc);
    fc.period = a->period ? a->period : s.period ? s.period : 1;
    fc.opt = a->r.rc.opt;
    fc.cancel = cli_cancel;
    floquet_result f;
    floquet_solve(&a->r.p, &fc, s.final_state, &f);
    f.orbit[2] = s.final_state[2]; /* X where the run stopped: immaterial, kept for the record */
    if (a->json)
        print_json(a, &s, fc.period, &f);
    else
        print_text(a, &s, fc.period, &f);
    int rc = EXIT_FAIL;
    if (f.status == CAP_OK)
        rc = EXIT_OK;
    else if (f.status == CAP_CANCELLED && cli_interrupted()) {
        cli_error("stability interrupted in Newton's method after %d steps (residual %.3g): no "
                  "orbit",
                  f.iterations, f.residual);
        rc = 128 + cli_interrupted();
    } else if (f.status == CAP_NOCONV)
        cli_error("stability: Newton's method did not converge to a period-%d orbit from the "
                  "run's steady state (residual %.3g)%s",
                  fc.period, f.residual,
                  s.period ? "" : "; the run found no period: try --period K or more --transient");
    else
        cli_error("stability: %s", cap_status_str(f.status));
    analysis_summary_free(&s);
    return rc;
}

static const cli_command stability_command = {
    .entry = &cmd_stability_entry,
    .run = offsetof(stability_args, r),
    .task = CLI_TASK_TRAJ,
    .flags = CLI_EXACT | CLI_WORK_RUN,
    .body = stability_body,
};

int cmd_stability(int argc, char **argv)
{
    stability_args a = {0};
    return cli_main(&stability_command, argc, argv, &a);
}
