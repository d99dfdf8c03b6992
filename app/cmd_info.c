/*
 * capsule info: the analytic companions of paper Sect. 4 for one parameter set (MODEL.md 4):
 * dimensionless and dimensional parameters, the potential well's equilibria (exact roots of
 * sin th = rho th and the paper's Taylor approximation), harmonic-balance amplitudes (every
 * real branch), the linear stuck amplitude, and the starting phase with its stick margins.
 */
#include "analytic.h"
#include "cli.h"
#include "commands.h"
#include "model.h"

#include <math.h>
#include <string.h>

static void help(FILE *f)
{
    fputs("usage: capsule info [--preset NAME] [--set NAME=VALUE ...] [--json]\n"
          "Print the parameters (dimensionless and dimensional), the equilibria of the stuck\n"
          "pendulum (exact and the paper's Eq. 32), harmonic-balance amplitudes of the cubic\n"
          "oscillator (all real branches), the linear stuck amplitude and the phase at tau = 0.\n",
          f);
}

int cmd_info(int argc, char **argv)
{
    cli_run r;
    cli_run_init(&r);
    int json = 0, rc = EXIT_USAGE;
    for (int i = 1; i < argc; i++) {
        int k = cli_run_option(argc, argv, &i, &r);
        if (k < 0)
            goto out;
        if (k > 0)
            continue;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help(stdout);
            rc = EXIT_OK;
            goto out;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else {
            cli_error("info: unknown option '%s' (try capsule info --help)", argv[i]);
            goto out;
        }
    }
    if (cli_run_finish(&r))
        goto out;
    const capsule_params *p = &r.p;
    double eq[3], ap[3], A[3];
    int ne = analytic_equilibria(p->rho, eq), na = analytic_equilibria_approx(p->rho, ap);
    int nh = analytic_hb_amplitudes(p->rho, p->nu_p, p->h, p->omega, A);
    double lin = analytic_linear_amplitude(p->rho, p->nu_p, p->h, p->omega);
    double y0[4] = {p->theta0, p->dtheta0, p->X0, p->dX0}, lo, hi;
    model_stick_margins(p, 0.0, y0, &lo, &hi);
    int ph = p->dX0 != 0 ? (p->dX0 > 0 ? 1 : -1) : model_rest_phase(p, 0.0, y0);
    const char *phname = ph == 0 ? "stick" : ph > 0 ? "slip forward" : "slip backward";
    if (json) {
        fputs("{\"params\": ", stdout);
        json_params(stdout, p);
        fputs(",\n \"equilibria\": [", stdout);
        for (int k = 0; k < ne; k++) {
            fputs(k ? ", " : "", stdout);
            json_number(stdout, eq[k]);
        }
        fputs("],\n \"equilibria_approx\": [", stdout);
        for (int k = 0; k < na; k++) {
            fputs(k ? ", " : "", stdout);
            json_number(stdout, ap[k]);
        }
        fputs("],\n \"hb_amplitudes\": [", stdout);
        for (int k = 0; k < nh; k++) {
            fputs(k ? ", " : "", stdout);
            json_number(stdout, A[k]);
        }
        fputs("],\n \"linear_amplitude\": ", stdout);
        json_number(stdout, lin);
        fprintf(stdout, ",\n \"initial_phase\": \"%s\", \"stick_margin_low\": ", phname);
        json_number(stdout, lo);
        fputs(", \"stick_margin_high\": ", stdout);
        json_number(stdout, hi);
        fputs("}\n", stdout);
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
    rc = EXIT_OK;
out:
    cli_run_free(&r);
    return rc;
}
