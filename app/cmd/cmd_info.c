/*
 * capsule info: the analytic companions of paper Sect. 4 for one parameter set (docs/MODEL.md 4):
 * dimensionless and dimensional parameters, the potential well's equilibria (exact roots of
 * sin th = rho th and the paper's Taylor approximation), harmonic-balance amplitudes (every
 * real branch), the linear stuck amplitude, and the starting phase with its stick margins.
 */
#include "analytic.h"
#include "cli.h"
#include "commands.h"
#include "model.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef struct info_args {
    cli_run r;
    int json;
} info_args;

static const opt_spec info_specs[] = {{.name = "json",
                                       .type = OPT_FLAG,
                                       .offset = offsetof(info_args, json),
                                       .help = "print as JSON"},
                                      {0}};

static const opt_group info_groups[] = {
    {NULL, info_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(info_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_info_entry = {
    .name = "info",
    .summary = "equilibria, harmonic balance and conversions for one parameter set",
    .usage = "info [--preset NAME] [--set NAME=VALUE ...] [--json]",
    .about = "Print the parameters (dimensionless and dimensional), the equilibria of the stuck\n"
             "pendulum (exact and the paper's Eq. 32), harmonic-balance amplitudes of the cubic\n"
             "oscillator (all real branches), the linear stuck amplitude and the phase at tau = 0.",
    .groups = info_groups,
    .exec = cmd_info,
};

static int info_body(void *args)
{
    const info_args *a = args;
    const capsule_params *p = &a->r.p;
    double eq[3], ap[3], A[3];
    int ne = analytic_equilibria(p->rho, eq), na = analytic_equilibria_approx(p->rho, ap);
    int nh = analytic_hb_amplitudes(p->rho, p->nu_p, p->h, p->omega, A);
    double lin = analytic_linear_amplitude(p->rho, p->nu_p, p->h, p->omega);
    double y0[4] = {p->theta0, p->dtheta0, p->X0, p->dX0}, lo, hi;
    model_stick_margins(p, 0.0, y0, &lo, &hi);
    int ph = p->dX0 != 0 ? (p->dX0 > 0 ? 1 : -1) : model_rest_phase(p, 0.0, y0);
    const char *phname = ph == 0 ? "stick" : ph > 0 ? "slip forward" : "slip backward";
    if (a->json) {
        json_writer w;
        json_begin(&w, stdout);
        json_object(&w, NULL, JSON_LINES);
        json_params(&w, "params", p);
        json_nums(&w, "equilibria", eq, (size_t)ne);
        json_nums(&w, "equilibria_approx", ap, (size_t)na);
        json_nums(&w, "hb_amplitudes", A, (size_t)nh);
        json_num(&w, "linear_amplitude", lin);
        json_str(&w, "initial_phase", phname);
        json_num(&w, "stick_margin_low", lo);
        json_num(&w, "stick_margin_high", hi);
        json_end(&w);
        json_finish(&w);
    } else {
        printf("rho %.6g  nu %.6g  h %.6g  omega %.6g  lambda %.6g  mu %.6g\n", p->rho, p->nu_p,
               p->h, p->omega, p->lambda, p->mu_p);
        printf("k %.6g N m/rad  c %.6g kg m2/s  A %.6g N m  Omega %.6g rad/s  omega_n %.6g "
               "rad/s\n",
               params_get(p, params_find("k")), params_get(p, params_find("c")),
               params_get(p, params_find("A")), params_get(p, params_find("Omega")),
               params_omega_n(p));
        printf("period T = %.8g (tau) = %.6g s\n", params_period(p),
               params_period(p) / params_omega_n(p));
        printf("well         %s (rho %s 1)\n",
               p->rho > 1   ? "single"
               : p->rho < 1 ? "double"
                            : "critical (quartic)",
               p->rho > 1   ? ">"
               : p->rho < 1 ? "<"
                            : "=");
        printf("equilibria   exact:");
        for (int k = 0; k < ne; k++)
            printf(" %.8g", eq[k]);
        printf("   Taylor (Eq. 32):");
        for (int k = 0; k < na; k++)
            printf(" %.8g", ap[k]);
        printf(" rad\n");
        printf("harmonic balance amplitudes:");
        for (int k = 0; k < nh; k++)
            printf(" %.8g", A[k]);
        printf(" rad (%d real branch%s)\n", nh, nh == 1 ? "" : "es");
        printf("linear stuck amplitude %.8g rad\n", lin);
        printf("at tau = 0   %s (stick band margins: D + mu- N = %.6g, mu+ N - D = %.6g)\n", phname,
               lo, hi);
    }
    return EXIT_OK;
}

static const cli_command info_command = {
    .entry = &cmd_info_entry,
    .run = offsetof(info_args, r),
    .task = CLI_TASK_TRAJ,
    .body = info_body,
};

int cmd_info(int argc, char **argv)
{
    info_args a = {0};
    return cli_main(&info_command, argc, argv, &a);
}
