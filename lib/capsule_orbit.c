/*
 * libcapsule's periodic orbits (include/capsule/capsule.h): capsule_stability, the orbit of
 * the steady state by Newton's method and its Floquet multipliers, as capsule stability; and
 * capsule_continue, the branches through a parameter range, as capsule continue (the steady
 * state at the range's first value, then core/continue.c from its final state), each point
 * with its energy per period.
 */
#include "cli_energy.h"
#include "cont_cli.h"
#include "floquet.h"
#include "lib.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const cmd_entry stability_entry = {.name = "stability", .groups = lib_run_groups};
static const cli_command stability_command = {
    .entry = &stability_entry, .task = CLI_TASK_TRAJ, .flags = CLI_EXACT | CLI_WORK_RUN};

int capsule_stability(capsule *c, int period, capsule_floquet *out)
{
    if (!lib_enter(c))
        return -1;
    memset(out, 0, sizeof *out);
    out->residual = NAN;
    if (period < 0 || period > ANALYSIS_MAX_PERIOD) {
        lib_fail(c, "capsule_stability: period %d is not 0 (the run's) or 1 to %d", period,
                 ANALYSIS_MAX_PERIOD);
        return lib_leave(c, -1);
    }
    lib_args a;
    int rc = lib_start(c, &stability_command, &a, NULL, 0);
    if (rc == 0) {
        steady_summary s;
        a.r.rc.samples = 0;
        analysis_run(&a.r.p, &a.r.rc, NULL, &s, NULL);
        if (s.status != CAP_OK) {
            out->status = s.status;
            lib_fail(c, "stability: the run stopped at tau = %.10g: %s", s.status_tau,
                     cap_status_str(s.status));
            rc = -1;
        } else {
            floquet_config fc;
            floquet_config_default(&fc);
            fc.period = period ? period : s.period ? s.period : 1;
            fc.opt = a.r.rc.opt;
            floquet_result f;
            floquet_solve(&a.r.p, &fc, s.final_state, &f);
            f.orbit[2] = s.final_state[2];
            out->status = f.status;
            out->period = f.period;
            memcpy(out->orbit, f.orbit, sizeof out->orbit);
            out->residual = f.residual;
            memcpy(out->re, f.re, sizeof out->re);
            memcpy(out->im, f.im, sizeof out->im);
            memcpy(out->mod, f.mod, sizeof out->mod);
            out->stable = f.stable;
            out->progression = f.progression;
            if (f.status == CAP_NOCONV) {
                lib_fail(c,
                         "stability: Newton's method did not converge to a period-%d orbit from "
                         "the run's steady state (residual %.3g)",
                         fc.period, f.residual);
                rc = -1;
            } else if (f.status != CAP_OK) {
                lib_fail(c, "stability: %s", cap_status_str(f.status));
                rc = -1;
            }
        }
        analysis_summary_free(&s);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}

/* capsule continue's checks of the range and its work estimate (cmd_continue.c) */
static int cont_prepare(void *args)
{
    lib_args *a = args;
    cli_run *r = &a->r;
    const param_info *e = params_info((size_t)r->sw.param);
    if (e->kind == PK_INITIAL) {
        cli_error("--param: '%s' is an initial value, not a parameter of the orbit", e->name);
        return -1;
    }
    capsule_params q = r->p;
    if (r->sw.from == r->sw.to) {
        cli_error("continue: --from and --to are the same value");
        return -1;
    }
    if (params_set(&q, r->sw.param, r->sw.from) != CAP_OK ||
        params_set(&q, r->sw.param, r->sw.to) != CAP_OK) {
        cli_error("continue: %s from %g to %g is outside what %s allows", e->name, r->sw.from,
                  r->sw.to, e->name);
        return -1;
    }
    cont_cli_opts o = {0};
    return cont_cli_work_check(r, &o);
}

static const cmd_entry continue_entry = {.name = "continue", .groups = lib_run_groups};
static const cli_command continue_command = {
    .entry = &continue_entry, .task = CLI_TASK_TRAJ, .flags = CLI_EXACT, .prepare = cont_prepare};

/* The branches' points in order, each with its branch, period and energy. */
static int cont_points(capsule *c, const cont_result *res, const energy_period *en,
                       capsule_orbit_point **pts, size_t *n)
{
    size_t total = 0, k = 0;
    for (size_t b = 0; b < res->nbr; b++)
        total += res->br[b].npts;
    if (!(*pts = malloc((total ? total : 1) * sizeof **pts))) {
        lib_fail(c, "out of memory");
        return -1;
    }
    for (size_t b = 0; b < res->nbr; b++)
        for (size_t i = 0; i < res->br[b].npts; i++, k++) {
            const cont_point *q = &res->br[b].pts[i];
            capsule_orbit_point *o = &(*pts)[k];
            o->branch = (int)b;
            o->period = res->br[b].period;
            o->value = q->param;
            memcpy(o->state, q->state, sizeof o->state);
            memcpy(o->re, q->re, sizeof o->re);
            memcpy(o->im, q->im, sizeof o->im);
            memcpy(o->mod, q->mod, sizeof o->mod);
            o->stable = q->stable;
            o->progression = q->progression;
            o->stick_fraction = q->stick_fraction;
            lib_energy(&en[k], &o->energy);
        }
    *n = total;
    return 0;
}

int capsule_continue(capsule *c, const char *param, double from, double to,
                     capsule_orbit_point **pts, size_t *n)
{
    if (!lib_enter(c))
        return -1;
    *pts = NULL;
    *n = 0;
    char f[40], t[40];
    snprintf(f, sizeof f, "%.17g", from);
    snprintf(t, sizeof t, "%.17g", to);
    const char *extra[6] = {"--param", param ? param : "", "--from", f, "--to", t};
    lib_args a;
    int rc = lib_start(c, &continue_command, &a, extra, 6);
    if (rc == 0) {
        cont_cli_opts o = {0};
        cont_result res;
        cont_cli_start st;
        char err[400];
        energy_period *en = NULL;
        if (cont_cli_run(&a.r, &o, &res, &st, err, sizeof err) != CAP_OK) {
            lib_fail(c, "continue: %s", err);
            rc = -1;
        } else if (cli_cont_energy(&a.r.p, a.r.sw.param, &a.r.rc.opt, &res, &en) != CAP_OK) {
            lib_fail(c, "continue: out of memory");
            rc = -1;
        } else
            rc = cont_points(c, &res, en, pts, n);
        free(en);
        cont_result_free(&res);
    }
    cli_run_free(&a.r);
    return lib_leave(c, rc);
}
