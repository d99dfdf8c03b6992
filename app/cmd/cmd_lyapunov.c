/*
 * capsule lyapunov: the Lyapunov spectrum of the reduced state (theta, theta', X') by
 * Benettin's method on the variational flow (core/lyapunov.c), per unit tau and per forcing
 * period, with the standard error of the batch means, after the run options' transient. A
 * sticking motion's X' direction is annihilated at every slip-to-stick switch: its exponent is
 * -inf (null in JSON) and the other two are not affected. As text or JSON.
 */
#include "cli.h"
#include "commands.h"
#include "lyapunov.h"
#include "status.h"

#include <math.h>
#include <stddef.h>

typedef struct lyap_args {
    cli_run r;
    int batches, json;
    int periods; /* measured: --periods, else LYAP_DEFAULT_PERIODS */
} lyap_args;

static const opt_spec lyap_specs[] = {
    {.name = "batches",
     .type = OPT_INT,
     .arg = "B",
     .offset = offsetof(lyap_args, batches),
     .lo = 1,
     .hi = 10000,
     .help = "batches of the measured periods for the error (default 10)"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(lyap_args, json),
     .help = "print as JSON"},
    {0}};

static const opt_group lyap_groups[] = {
    {NULL, lyap_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(lyap_args, r), cli_run_help_extra},
    {0}};

#define LYAP_DEFAULT_PERIODS 1000

static void lyap_help_tail(FILE *f)
{
    fprintf(f,
            "Here --periods N is the number of periods measured (default %d, not the\n"
            "preset's). Exponents are those of the reduced state (theta, theta', X'): X never\n"
            "enters the equations (translation invariance). While stuck, X' = 0 is imposed:\n"
            "a motion that sticks has one exponent -inf. Needs friction=exact.\n",
            LYAP_DEFAULT_PERIODS);
}

const cmd_entry cmd_lyapunov_entry = {
    .name = "lyapunov",
    .summary = "Lyapunov exponents of a run (Benettin's method)",
    .usage = "lyapunov [run options] [--periods N] [--batches B] [--json]",
    .about = "After the transient, integrate the variational flow with the state, orthonormalise\n"
             "it at every tau = nT and print the Lyapunov exponents of the reduced state per unit\n"
             "tau and per forcing period, largest first, each with the standard error of the\n"
             "batch means. On a periodic orbit they are ln|multiplier| / T (capsule stability).",
    .groups = lyap_groups,
    .help_tail = lyap_help_tail,
    .exec = cmd_lyapunov,
};

/* What the largest exponent says about the motion. */
static const char *verdict(const lyapunov_result *l)
{
    double e = l->exponent[0], err = isfinite(l->error[0]) ? l->error[0] : 0.0;
    if (e > 3 * err && e > 1e-3)
        return "positive: chaotic";
    if (e > -3 * err - 1e-3)
        return "zero within its error: quasi-periodic, or close to a bifurcation";
    return "negative: the motion settles on a periodic orbit";
}

static void print_text(const lyap_args *a, const lyapunov_config *c, const lyapunov_result *l)
{
    const capsule_params *p = &a->r.p;
    if (a->r.have_preset)
        printf("preset       %s\n", a->r.ps.name);
    printf("parameters   rho %.6g  nu %.6g  h %.6g  omega %.6g  lambda %.6g  mu %.6g\n", p->rho,
           p->nu_p, p->h, p->omega, p->lambda, p->mu_p);
    printf("method       %s, tol %g; %d transient + %d measured periods, Gram-Schmidt at every "
           "tau = nT, %d batches\n",
           c->opt.method->name, c->opt.tol, c->transient, l->periods, c->batches);
    if (l->status == CAP_CANCELLED)
        printf("interrupted  after %d of the %d measured periods: the exponents are of these, "
               "the errors of the batches complete\n",
               l->periods, c->periods);
    printf("exponents    of the reduced state (theta, theta', X'); X excluded by translation "
           "invariance\n");
    printf("             %-26s per period (T = %.6g)\n", "per unit tau", l->T);
    for (int j = 0; j < 3; j++) {
        if (isinf(l->exponent[j])) {
            printf("  lambda%d    -inf  (X' annihilated: %ld slip-to-stick switches)\n", j + 1,
                   l->sticks);
            continue;
        }
        printf("  lambda%d    %+.8f +- %-9.2g %+.8f +- %.2g\n", j + 1, l->exponent[j], l->error[j],
               l->exponent[j] * l->T, l->error[j] * l->T);
    }
    printf("largest      %s\n", verdict(l));
    if (l->tangent_status != CAP_OK)
        printf("warning      at tau = %.10g %s: the exponents are one-sided there\n",
               l->tangent_tau, cap_status_str(l->tangent_status));
}

static void print_json(const lyap_args *a, const lyapunov_config *c, const lyapunov_result *l)
{
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    cli_json_status(&w, l->status);
    cli_json_reduced(&w, "exponents of the reduced state (theta, theta', X') per unit tau, largest "
                         "first; X is excluded by translation invariance; null with annihilated "
                         "true: -inf, X' annihilated by sticking");
    double per_period[3];
    for (int j = 0; j < 3; j++)
        per_period[j] = l->exponent[j] * l->T;
    json_nums(&w, "exponents", l->exponent, 3);
    json_nums(&w, "errors", l->error, 3);
    json_nums(&w, "exponents_per_period", per_period, 3);
    json_array(&w, "annihilated", JSON_INLINE);
    for (int j = 0; j < 3; j++)
        json_bool(&w, NULL, isinf(l->exponent[j]));
    json_end(&w);
    json_num(&w, "T", l->T);
    json_int(&w, "transient", c->transient);
    json_int(&w, "periods", l->periods);
    json_int(&w, "batches", c->batches);
    json_int(&w, "sticks", l->sticks);
    json_bool(&w, "grazing", l->tangent_status != CAP_OK);
    json_int(&w, "periods_asked", c->periods);
    json_str(&w, "verdict", l->status == CAP_OK ? verdict(l) : "");
    cli_json_method(&w, &a->r.rc);
    cli_json_preset_params(&w, &a->r);
    json_end(&w);
    json_finish(&w);
}

/* The measured periods (not the preset's), and their work with Benettin's variational flow. */
static int lyap_prepare(void *args)
{
    lyap_args *a = args;
    const cli_run *r = &a->r;
    a->periods = (r->given & CLI_GIVEN_PERIODS) ? r->rc.periods : LYAP_DEFAULT_PERIODS;
    double span = (r->rc.transient + (double)a->periods) * params_period(&r->p);
    return cli_work_check(r, &r->p, 1, span, 0);
}

static int lyap_body(void *args)
{
    lyap_args *a = args;
    lyapunov_config c;
    lyapunov_config_default(&c);
    c.transient = a->r.rc.transient;
    c.periods = a->periods;
    if (a->batches)
        c.batches = a->batches;
    if (c.batches > c.periods)
        c.batches = c.periods;
    c.opt = a->r.rc.opt;
    c.cancel = cli_cancel;
    lyapunov_result l;
    lyapunov_run(&a->r.p, &c, NULL, &l);
    int stopped = l.status == CAP_CANCELLED && cli_interrupted();
    if (a->json)
        print_json(a, &c, &l);
    else if (l.status == CAP_OK || (stopped && l.periods > 0))
        print_text(a, &c, &l);
    if (stopped) {
        cli_error("lyapunov interrupted after %d of %d measured periods%s", l.periods, c.periods,
                  l.periods > 0 ? ": the exponents are those of these periods"
                                : " (in the transient): no exponents");
        return 128 + cli_interrupted();
    }
    if (l.status != CAP_OK) {
        cli_error("lyapunov: the run stopped: %s", cap_status_str(l.status));
        return EXIT_FAIL;
    }
    return EXIT_OK;
}

static const cli_command lyap_command = {
    .entry = &cmd_lyapunov_entry,
    .run = offsetof(lyap_args, r),
    .task = CLI_TASK_TRAJ,
    .flags = CLI_EXACT,
    .prepare = lyap_prepare,
    .body = lyap_body,
};

int cmd_lyapunov(int argc, char **argv)
{
    lyap_args a = {0};
    return cli_main(&lyap_command, argc, argv, &a);
}
