/*
 * The report's figures and what it computes once for them and its sections (report.h). A
 * figure is made from its options by value (fig_spec_options, fig_make); the continuation
 * figures' branches (the follow sweep and the continuation, from the figure's own request) are
 * computed when first needed, by the section that cites them or by the figure, and every figure
 * that draws one is handed it (fig_given) instead of computing it again, when it would compute
 * the very same thing: the figures are made from the paper's sets (no user preset) and their
 * request has the same parameters, run and sweep as the branch's. The sweep from the fresh
 * start of the bifurcation diagram that draws a branch (Fig. 3's) is computed once the same
 * way, for the diagram and the section that reads it.
 */
#include "report.h"

#include <stdlib.h>
#include <string.h>

/* "DIR/FILE" of figure k, malloc'd (NULL when out of memory). */
static char *out_of(const report_ctx *c, size_t k)
{
    size_t n = strlen(c->dir) + strlen(report_figures[k].file) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", c->dir, report_figures[k].file);
    return p;
}

/* The figure of kind build that draws branch id, or -1. */
static long figure_of(int id, fig_builder build)
{
    for (size_t k = 0; k < report_nfigures; k++)
        if (report_figures[k].branch == id &&
            fig_kind_find(report_figures[k].spec.kind)->build == build)
            return (long)k;
    return -1;
}

/* The options of figure k from the paper's set with the user's --set into o, prepared; 0, or
 * -1 with why in msg (o initialised either way). */
static int options_of(const report_ctx *c, long k, fig_options *o, char *msg, size_t len)
{
    char *out = k >= 0 ? out_of(c, (size_t)k) : NULL;
    int st = -1;
    if (!out) {
        memset(o, 0, sizeof *o);
        cli_run_init(&o->q.r);
        snprintf(msg, len, k >= 0 ? "out of memory" : "no figure draws it");
    } else if (fig_spec_options(&report_figures[k].spec, NULL, c->sets, c->nsets, out, o)) {
        snprintf(msg, len, "the options of %s were refused", report_figures[k].file);
    } else {
        st = 0;
    }
    free(out);
    return st;
}

const report_branch *report_branch_get(report_ctx *c, int id)
{
    if (id <= REPORT_NO_BRANCH || id >= REPORT_NBRANCH)
        return NULL;
    report_branch *b = &c->br[id];
    if (b->state)
        return b->state > 0 ? b : NULL;
    b->state = -1;
    fig_result res;
    memset(&res, 0, sizeof res);
    if (options_of(c, figure_of(id, fig_continuation), &b->o, b->msg, sizeof b->msg) == 0) {
        if (fig_follow_sweep(&b->o.q, &b->follow, &res) != FIG_OK ||
            fig_cont_run(&b->o.q, &b->cont, &res) != FIG_OK)
            snprintf(b->msg, sizeof b->msg, "%s", res.msg);
        else if (b->cont.nbr == 0)
            snprintf(b->msg, sizeof b->msg, "no branch was found");
        else
            b->state = 1;
    }
    fig_result_free(&res);
    return b->state > 0 ? b : NULL;
}

const sweep_result *report_fresh_get(report_ctx *c, int id)
{
    if (id <= REPORT_NO_BRANCH || id >= REPORT_NBRANCH)
        return NULL;
    report_branch *b = &c->br[id];
    if (b->fresh_state)
        return b->fresh_state > 0 ? &b->fresh : NULL;
    b->fresh_state = -1;
    char msg[FIG_MSG];
    if (options_of(c, figure_of(id, fig_bifurcation), &b->fo, msg, sizeof msg) == 0) {
        fig_result res;
        memset(&res, 0, sizeof res);
        if (fig_sweep(&b->fo.q, &res) == FIG_OK) {
            b->fresh = res.sweep; /* the result's sweep is handed over, not freed */
            b->fresh_state = 1;
        }
        res.have_sweep = 0;
        memset(&res.sweep, 0, sizeof res.sweep);
        fig_result_free(&res);
    }
    return b->fresh_state > 0 ? &b->fresh : NULL;
}

/* Do two requests run the same: the same parameters, run and sweep? */
static int same_run(const cli_run *x, const cli_run *y)
{
    for (size_t i = 0; i < params_count(); i++)
        if (params_get(&x->p, (int)i) != params_get(&y->p, (int)i))
            return 0;
    const run_config *u = &x->rc, *v = &y->rc;
    return u->transient == v->transient && u->periods == v->periods && u->converge == v->converge &&
           u->conv_tol == v->conv_tol && u->transient_max == v->transient_max &&
           u->from_cycle == v->from_cycle && u->coarse_tol == v->coarse_tol &&
           u->opt.method == v->opt.method && u->opt.tol == v->opt.tol && u->opt.dt == v->opt.dt &&
           u->opt.max_step == v->opt.max_step && u->opt.event_tol == v->opt.event_tol &&
           u->opt.locate == v->opt.locate && x->sw.param == y->sw.param &&
           x->sw.from == y->sw.from && x->sw.to == y->sw.to && x->sw.steps == y->sw.steps &&
           x->sw.ic == y->sw.ic && x->sw.direction == y->sw.direction &&
           x->sw.threads == y->sw.threads;
}

/* What of branch id figure o computes the very same way (none with the user's preset, where
 * the figures leave the paper's sets): the follow sweep and continuation of a continuation
 * figure, the follow sweep of a bifurcation diagram, its sweep from the fresh start. */
static void given_of(report_ctx *c, int id, const fig_options *o, fig_given *g)
{
    memset(g, 0, sizeof *g);
    if (c->preset || id == REPORT_NO_BRANCH)
        return;
    fig_builder build = fig_kind_find(o->q.kind)->build;
    const report_branch *b = report_branch_get(c, id);
    int follows = build == fig_continuation || (build == fig_bifurcation && o->q.follow);
    if (b && follows && same_run(&o->q.r, &b->o.q.r))
        g->follow = &b->follow;
    if (b && build == fig_continuation && same_run(&o->q.r, &b->o.q.r) &&
        o->q.cont_mirror == b->o.q.cont_mirror && o->q.cont_period == b->o.q.cont_period)
        g->cont = &b->cont;
    const sweep_result *fresh = build == fig_bifurcation ? report_fresh_get(c, id) : NULL;
    if (fresh && same_run(&o->q.r, &c->br[id].fo.q.r))
        g->sweep = fresh;
}

int report_figure_make(report_ctx *c, size_t k)
{
    const report_figure *e = &report_figures[k];
    char *out = out_of(c, k);
    if (!out) {
        cli_error("report: out of memory");
        return EXIT_FAIL;
    }
    fig_options o;
    int rc = EXIT_USAGE;
    if (fig_spec_options(&e->spec, c->preset, c->sets, c->nsets, out, &o) == 0) {
        fig_given given;
        given_of(c, e->branch, &o, &given);
        o.q.given = &given;
        rc = fig_make(fig_kind_find(e->spec.kind), &o);
    }
    fig_options_free(&o);
    free(out);
    return rc;
}

char *report_figure_command(const report_ctx *c, size_t k)
{
    return fig_spec_command(&report_figures[k].spec, c->preset, c->sets, c->nsets);
}

void report_ctx_free(report_ctx *c)
{
    for (int id = 0; id < REPORT_NBRANCH; id++) {
        report_branch *b = &c->br[id];
        if (b->state) {
            fig_options_free(&b->o);
            sweep_result_free(&b->follow);
            cont_result_free(&b->cont);
        }
        if (b->fresh_state) {
            fig_options_free(&b->fo);
            sweep_result_free(&b->fresh);
        }
        b->state = b->fresh_state = 0;
    }
}
