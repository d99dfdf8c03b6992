/*
 * The explorer's run options (tui_opts.h): the command line's rules applied to what was given,
 * so that nothing here decides a default of its own.
 */
#include "tui_opts.h"
#include "params.h"

#include <string.h>

void tui_opts_from_cli(const cli_run *r, int threads, tui_opts *o)
{
    memset(o, 0, sizeof *o);
    o->rc = r->rc;
    o->given = r->given;
    o->ps = r->have_preset ? &r->ps : NULL;
    o->no_work_limit = r->no_work_limit;
    o->threads = threads > 0 ? threads : 1;
}

void tui_opts_sweep_rc(const tui_opts *o, run_config *rc)
{
    *rc = o->rc;
    cli_task_config(rc, CLI_TASK_SWEEP, o->given, o->ps, -1);
    rc->samples = 0;
    rc->record_transient = 0;
}

void tui_opts_sweep(const tui_opts *o, const tui_sweep_req *q, sweep_config *c)
{
    *c = (sweep_config){.param = q->param,
                        .from = q->from,
                        .to = q->to,
                        .steps = q->steps,
                        .ic = q->ic,
                        .direction = q->direction,
                        .threads = o->threads,
                        .attractors = 1}; /* as capsule sweep always does */
    tui_opts_sweep_rc(o, &c->run);
}

int tui_opts_run_work(const tui_opts *o, const capsule_params *p, char *msg, size_t len)
{
    double span = (o->rc.transient + (double)o->rc.periods) * params_period(p);
    return cli_work_text(&o->rc.opt, o->no_work_limit, p, 1, span, o->rc.periods * 32.0, msg, len);
}

int tui_opts_sweep_work(const tui_opts *o, const capsule_params *base, const sweep_config *c,
                        char *msg, size_t len)
{
    return cli_sweep_work_text(base, c, o->no_work_limit, msg, len);
}

void tui_opts_cli_run(const tui_opts *o, const capsule_params *p, int param, double from, double to,
                      cli_run *r)
{
    cli_run_init(r);
    r->p = *p;
    r->rc = o->rc;
    r->given = o->given;
    r->no_work_limit = o->no_work_limit;
    r->sw.param = param;
    r->sw.from = from;
    r->sw.to = to;
    r->have_sweep_param = 1;
}
