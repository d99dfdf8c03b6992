/*
 * The two-parameter continuation as the command line runs it (curve_cli.h): the steady state
 * of the run options at P = --from and Q's start value, then core/curve.c from its final state,
 * with the continuation options of cont_cli.h for the branch in P.
 */
#include "curve_cli.h"
#include "status.h"
#include "work.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

double curve_cli_start2(const cli_run *r, const curve_cli_opts *co)
{
    double v = params_get(&r->p, co->param2);
    double lo = fmin(co->from2, co->to2), hi = fmax(co->from2, co->to2);
    return v >= lo && v <= hi ? v : co->from2;
}

void curve_cli_config(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co, int K,
                      curve_config *c)
{
    curve_config_default(c);
    cont_cli_config(r, o, K, &c->cont);
    c->param2 = co->param2;
    c->from2 = co->from2;
    c->to2 = co->to2;
    c->start2 = curve_cli_start2(r, co);
    c->locate = co->curve;
    if (o->step_max > 0) { /* --step-max: the curves' largest step too */
        c->ds_max = o->step_max;
        c->ds0 = fmin(c->ds0, c->ds_max);
    }
}

int curve_cli_work_text(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co,
                        char *msg, size_t len)
{
    curve_config c;
    curve_cli_config(r, o, co, o->period ? o->period : 1, &c);
    return cont_cli_work_limit(r, curve_work_estimate(&r->p, &c),
                               "smaller ranges, or one curve (--curve KIND)", msg, len);
}

int curve_cli_work_check(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co)
{
    capsule_params q = r->p;
    if (params_set(&q, r->sw.param, r->sw.from) != CAP_OK ||
        params_set(&q, co->param2, curve_cli_start2(r, co)) != CAP_OK)
        return 0; /* the caller says what is wrong with the values */
    double span = (r->rc.transient + (double)r->rc.periods) * params_period(&q);
    char msg[400];
    if (cli_work_check(r, &q, 1, span, 0))
        return -1;
    if (curve_cli_work_text(r, o, co, msg, sizeof msg) == 0)
        return 0;
    cli_error("continue: %s", msg);
    return -1;
}

int curve_cli_run(const cli_run *r, const cont_cli_opts *o, const curve_cli_opts *co,
                  curve_progress cancel, void *user, curve_result *res, cont_cli_start *start,
                  char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    const param_info *e = params_info((size_t)r->sw.param), *e2 = params_info((size_t)co->param2);
    capsule_params p = r->p;
    double q0 = curve_cli_start2(r, co);
    if (params_set(&p, r->sw.param, r->sw.from) != CAP_OK ||
        params_set(&p, co->param2, q0) != CAP_OK) {
        snprintf(err, errlen, "%s = %g, %s = %g is out of range", e->name, r->sw.from, e2->name,
                 q0);
        return CAP_EINVAL;
    }
    steady_summary s;
    int st = cont_cli_steady(r, &p, &s, err, errlen);
    if (st != CAP_OK)
        return st;
    curve_config c;
    curve_cli_config(r, o, co, o->period ? o->period : s.period ? s.period : 1, &c);
    c.progress = cancel;
    c.user = user;
    start->run_period = s.period;
    start->period = c.cont.period;
    st = curve_run(&r->p, &c, s.final_state, res);
    analysis_summary_free(&s);
    if (st != CAP_OK)
        snprintf(err, errlen,
                 "no period-%d orbit near the run's steady state at %s = %g, %s = %g: %s",
                 c.cont.period, e->name, r->sw.from, e2->name, q0, cap_status_str(st));
    return st;
}
