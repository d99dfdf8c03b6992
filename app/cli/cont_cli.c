/*
 * The continuation as the command line runs it (cont_cli.h): the steady state of a run at the
 * range's first value through the run options, then core/continue.c from its final state. Used
 * by capsule continue, the continuation figure and the report.
 */
#include "cont_cli.h"
#include "status.h"
#include "work.h"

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

void cont_cli_csv_orbit(FILE *f, const double state[4], int stable, const double re[3],
                        const double im[3], const double mod[3], double progression, double cm,
                        double stick, const char *seq)
{
    fprintf(f, "%.17g,%.17g,%.17g,%.17g,%d", state[0], state[1], state[2], state[3], stable);
    for (int j = 0; j < 3; j++)
        fprintf(f, ",%.17g,%.17g", re[j], im[j]);
    fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%s", mod[0], progression, cm, stick, seq[0] ? seq : "nan");
}

void cont_cli_json_orbit(json_writer *w, const double state[4], int stable, const double re[3],
                         const double im[3], const double mod[3], double progression, double stick,
                         const char *seq)
{
    json_nums(w, "state", state, 4);
    json_bool(w, "stable", stable);
    cli_json_multipliers(w, "multipliers", re, im, mod, 3);
    json_num(w, "avg_progression", progression);
    json_num(w, "stick_fraction", stick);
    json_str(w, "sequence", seq);
}

void cont_cli_config(const cli_run *r, const cont_cli_opts *o, int K, cont_config *c)
{
    cont_config_default(c);
    c->param = r->sw.param;
    c->from = r->sw.from;
    c->to = r->sw.to;
    c->period = K;
    c->mirror = o->mirror;
    c->switching = !o->no_switch;
    if (o->max_points)
        c->max_points = o->max_points;
    if (o->step_max > 0) {
        c->ds_max = o->step_max;
        c->ds0 = fmin(c->ds0, c->ds_max);
    }
    c->opt = r->rc.opt;
}

int cont_cli_work_limit(const cli_run *r, double evals, const char *advice, char *msg, size_t len)
{
    if (r->no_work_limit || evals <= WORK_LIMIT_EVALS)
        return 0;
    double s = evals / 1.5e7; /* one core, as cli_work_check counts */
    char d[48];
    if (!(s < 1e4 * 365 * 86400))
        snprintf(d, sizeof d, "longer than anyone can wait");
    else if (s < 2 * 3600)
        snprintf(d, sizeof d, "%.0f minutes", s / 60);
    else if (s < 2 * 86400)
        snprintf(d, sizeof d, "%.1f hours", s / 3600);
    else
        snprintf(d, sizeof d, "%.3g days", s / 86400);
    snprintf(msg, len,
             "this needs about %.2g rhs evaluations (%s on one core), far above the limit of "
             "%.0e: %s, or give --no-work-limit",
             evals, d, WORK_LIMIT_EVALS, advice);
    return -1;
}

int cont_cli_work_text(const cli_run *r, const cont_cli_opts *o, char *msg, size_t len)
{
    cont_config c;
    cont_cli_config(r, o, o->period ? o->period : 1, &c);
    return cont_cli_work_limit(r, cont_work_estimate(&r->p, &c),
                               "a shorter range, a larger --step-max or fewer --max-points", msg,
                               len);
}

int cont_cli_work_check(const cli_run *r, const cont_cli_opts *o)
{
    capsule_params q = r->p;
    if (params_set(&q, r->sw.param, r->sw.from) != CAP_OK)
        return 0; /* the caller says what is wrong with the value */
    double span = (r->rc.transient + (double)r->rc.periods) * params_period(&q);
    char msg[400];
    if (cli_work_check(r, &q, 1, span, 0))
        return -1;
    if (cont_cli_work_text(r, o, msg, sizeof msg) == 0)
        return 0;
    cli_error("continue: %s", msg);
    return -1;
}

int cont_cli_steady(const cli_run *r, const capsule_params *p, steady_summary *s, char *err,
                    size_t errlen)
{
    run_config rc = r->rc;
    rc.samples = 0;
    analysis_run(p, &rc, NULL, s, NULL);
    if (s->status == CAP_OK)
        return CAP_OK;
    const param_info *e = params_info((size_t)r->sw.param);
    snprintf(err, errlen, "the run at %s = %g stopped at tau = %.10g: %s", e->name,
             params_get(p, r->sw.param), s->status_tau, cap_status_str(s->status));
    int st = s->status;
    analysis_summary_free(s);
    return st;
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
    steady_summary s;
    int st = cont_cli_steady(r, &p, &s, err, errlen);
    if (st != CAP_OK)
        return st;
    cont_config c;
    cont_cli_config(r, o, o->period ? o->period : s.period ? s.period : 1, &c);
    c.progress = o->progress;
    c.user = o->user;
    start->run_period = s.period;
    start->period = c.period;
    st = cont_run(&r->p, &c, s.final_state, res);
    analysis_summary_free(&s);
    if (st != CAP_OK)
        snprintf(err, errlen, "no period-%d orbit near the run's steady state at %s = %g: %s",
                 c.period, e->name, r->sw.from, cap_status_str(st));
    return st;
}
