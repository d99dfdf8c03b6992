/*
 * The continuation as the command line runs it (cont_cli.h): the steady state of a run at the
 * range's first value through the run options, then core/continue.c from its final state. Used
 * by capsule continue, the continuation figure and the report.
 */
#include "cont_cli.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int cont_cli_range_check(const cli_run *r, char *err, size_t len)
{
    double a = r->sw.from, b = r->sw.to, d = fabs(b - a);
    if (a == b)
        snprintf(err, len, "--from %.17g and --to %.17g are the same value", a, b);
    else if (d < CONT_CLI_SAME * fmax(fabs(a), fabs(b)))
        snprintf(err, len,
                 "--from %.17g and --to %.17g are numerically the same value (%.2g apart, under "
                 "%g of their size: the continuation steps in fractions of the range)",
                 a, b, d, CONT_CLI_SAME);
    else
        return 0;
    return -1;
}

int cont_cli_work_check(const cli_run *r, const cont_cli_opts *o)
{
    (void)o;
    capsule_params q = r->p;
    if (params_set(&q, r->sw.param, r->sw.from) != CAP_OK)
        return 0; /* the caller says what is wrong with the value */
    double span = (r->rc.transient + (double)r->rc.periods) * params_period(&q);
    return cli_work_check(r, &q, 1, span, 0);
}

int cont_cli_run(const cli_run *r, const cont_cli_opts *o, cont_result *res, cont_cli_start *start,
                 char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    const param_info *e = params_info((size_t)r->sw.param);
    capsule_params p = r->p;
    if (params_set(&p, r->sw.param, r->sw.from) != CAP_OK) {
        snprintf(err, errlen, "%s = %g is out of range", e->name, r->sw.from);
        return CAP_EINVAL;
    }
    run_config rc = r->rc;
    rc.samples = 0;
    steady_summary s;
    analysis_run(&p, &rc, NULL, &s, NULL);
    if (s.status != CAP_OK) {
        snprintf(err, errlen, "the run at %s = %g stopped at tau = %.10g: %s", e->name, r->sw.from,
                 s.status_tau, cap_status_str(s.status));
        int st = s.status;
        analysis_summary_free(&s);
        return st;
    }
    cont_config c;
    cont_config_default(&c);
    c.param = r->sw.param;
    c.from = r->sw.from;
    c.to = r->sw.to;
    c.period = o->period ? o->period : s.period ? s.period : 1;
    c.mirror = o->mirror;
    c.switching = !o->no_switch;
    if (o->max_points)
        c.max_points = o->max_points;
    if (o->step_max > 0) {
        c.ds_max = o->step_max;
        c.ds0 = fmin(c.ds0, c.ds_max);
    }
    c.opt = r->rc.opt;
    c.progress = o->progress;
    c.user = o->user;
    start->run_period = s.period;
    start->period = c.period;
    int st = cont_run(&r->p, &c, s.final_state, res);
    analysis_summary_free(&s);
    if (st != CAP_OK)
        snprintf(err, errlen, "no period-%d orbit near the run's steady state at %s = %g: %s",
                 c.period, e->name, r->sw.from, cap_status_str(st));
    return st;
}
