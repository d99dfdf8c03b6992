/*
 * The explorer's export (e): a file name offered for the view on screen (typed over, or
 * taken), and the view written in the format its extension names: .png, .svg or .pdf the view
 * as a figure, .csv the live sweep with capsule sweep's columns. The sweep, the branches and
 * the basins are drawn by `capsule figure`'s own builders (bifurcation, continuation, basins:
 * app/fig), handed the explorer's results (fig_given) instead of computing them, so the figure
 * is the one the command line makes of the same data, with its caption of the swept range; the
 * phase plot
 * and the Poincare section by tui_export.c. An existing file is replaced only after a y.
 */
#include "fig.h"
#include "status.h"
#include "tui_app.h"
#include "tui_draw.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The view's word in the offered name. */
static const char *view_word(const explorer *ex)
{
    switch (ex->view.ui.plot) {
    case TP_SWEEP:
        return ex->jobs.cont_live ? "branches" : "sweep";
    case TP_BASINS:
        return "basins";
    case TP_POINCARE:
        return "section";
    default:
        return ex->view.ui.plot == TP_X ? "phase-x" : "phase";
    }
}

void tui_act_export_begin(explorer *ex)
{
    char name[TUI_EDITLEN];
    for (int k = 1; k < 1000; k++) {
        snprintf(name, sizeof name, "capsule-%.60s-%s-tau%.0f%s%.0d.png", ex->run.preset,
                 view_word(ex), sim_tau(ex->run.s), k > 1 ? "-" : "", k > 1 ? k : 0);
        if (access(name, F_OK) != 0)
            break;
    }
    tui_ui_export_begin(&ex->view.ui, name);
}

/* The request capsule figure KIND would make of the explorer's parameters and sweep options:
 * the kind's default size (page wide) at 300 dpi. */
static void request(const explorer *ex, const char *kind, double hcm, fig_request *q,
                    const fig_hooks *hooks)
{
    memset(q, 0, sizeof *q);
    cli_run_init(&q->r);
    q->r.p = ex->run.p;
    tui_opts_sweep_rc(&ex->run.opts, &q->r.rc);
    q->kind = kind;
    q->wcm = FIG_PAGE_CM;
    q->hcm = hcm;
    q->dpi = 300;
    q->w = (int)lround(q->wcm / 2.54 * q->dpi);
    q->h = (int)lround(q->hcm / 2.54 * q->dpi);
    q->hooks = hooks;
}

/* The live sweep's done points (those not done marked so that no figure draws them). */
static int live_sweep(tui_sweep *w, sweep_result *out)
{
    int st = tui_sweep_result(w, out);
    for (size_t i = 0; st == CAP_OK && i < out->n; i++)
        if (!out->pts[i].done)
            out->pts[i].s.status = CAP_CANCELLED;
    return st;
}

/* The sweep view as capsule figure bifurcation, or continuation when it has branches, handed
 * the explorer's sweep and branches (fig_given) instead of computing them. */
static int sweep_figure(explorer *ex, fig_result *res, char *err, size_t len)
{
    fig_request q;
    int cont = ex->jobs.cont_live, param = tui_act_view_param(ex);
    request(ex, cont ? "continuation" : "bifurcation", cont ? 14 : 12, &q, NULL);
    int have = ex->jobs.sweep_live && ex->jobs.sw.param == param;
    if (have) {
        q.r.sw = ex->jobs.sw.cfg;
    } else {
        q.r.sw.param = param;
        q.r.sw.from = ex->jobs.cont.h.lo;
        q.r.sw.to = ex->jobs.cont.h.hi;
        q.r.sw.steps = 1;
    }
    if (cont) { /* the axis spans the branches' range and the sweep's */
        q.r.sw.from = fmin(q.r.sw.from, ex->jobs.cont.h.lo);
        q.r.sw.to = fmax(q.r.sw.to, ex->jobs.cont.h.hi);
    }
    q.r.have_sweep_param = 1;
    sweep_result sw = {0};
    cont_result cr = {0};
    int st = have && live_sweep(&ex->jobs.sw, &sw) != CAP_OK ? FIG_EFAIL : FIG_OK;
    if (st == FIG_OK && cont && tui_cont_copy(&ex->jobs.cont, &cr) != CAP_OK)
        st = FIG_EFAIL;
    double start = ex->jobs.cont.h.v0;
    fig_given g = {0};
    g.sweep = &sw;
    g.follow = &sw;
    g.cont = cont ? &cr : NULL;
    g.follow_how =
        ex->jobs.sw.cfg.ic == SWEEP_FOLLOW ? "following the attractor" : "from the initial state";
    g.cont_start = &start;
    q.given = &g;
    if (st == FIG_OK)
        st = cont ? fig_continuation(&q, res) : fig_bifurcation(&q, res);
    else
        snprintf(res->msg, sizeof res->msg, "out of memory");
    sweep_result_free(&sw);
    cont_result_free(&cr);
    cli_run_free(&q.r);
    if (st != FIG_OK)
        snprintf(err, len, "%s", res->msg);
    return st == FIG_OK ? 0 : -1;
}

/* The basins view as capsule figure basins (the grid finished last). */
static int basins_figure(explorer *ex, fig_result *res, char *err, size_t len)
{
    tui_basin *w = &ex->jobs.basin;
    if (!ex->jobs.basin_live || !w->have) {
        snprintf(err, len, "no basins to export yet");
        return -1;
    }
    fig_request q;
    request(ex, "basins", 13, &q, NULL);
    q.r.rc = ex->run.opts.rc; /* capsule basins' run options */
    pthread_mutex_lock(&w->mx);
    basins_config c = w->cfg;
    c.x.n = w->shown.nx;
    c.y.n = w->shown.ny;
    q.x = c.x;
    q.y = c.y;
    int st = fig_basins_draw(&q, &c, &w->shown, res);
    pthread_mutex_unlock(&w->mx);
    cli_run_free(&q.r);
    if (st != FIG_OK)
        snprintf(err, len, "%s", res->msg);
    return st == FIG_OK ? 0 : -1;
}

/* The Poincare section's points with their attractors. */
static int section_figure(explorer *ex, const char *path, char *err, size_t len)
{
    const tui_strobe *s = &ex->jobs.strobe;
    size_t n = (size_t)s->n;
    double *th = malloc((n ? n : 1) * sizeof *th), *dth = malloc((n ? n : 1) * sizeof *dth);
    const char **id = malloc((n ? n : 1) * sizeof *id);
    int rc = -1;
    if (th && dth && id) {
        for (size_t k = 0; k < n; k++)
            id[k] = tui_strobe_point(s, (int)k, &th[k], &dth[k]);
        char cap[600];
        snprintf(cap, sizeof cap,
                 "%s: ρ = %g, ν = %g, h = %g, ω = %g, λ = %g, μ = %g; %s; %d runs since the "
                 "parameters changed",
                 ex->run.preset, ex->run.p.rho, ex->run.p.nu_p, ex->run.p.h, ex->run.p.omega,
                 ex->run.p.lambda, ex->run.p.mu_p, ex->run.method, s->run);
        rc = tui_export_section(th, dth, (const char *const *)id, n, cap, path, err, len);
    } else {
        snprintf(err, len, "out of memory");
    }
    free(th);
    free(dth);
    free(id);
    return rc;
}

/* The phase plot and time plot of the run (tui_export.c). */
static int phase_figure(explorer *ex, const char *path, char *err, size_t len)
{
    size_t ntime = tui_record_trail(&ex->run.rec, TIME_PERS);
    size_t npc = tui_record_npc(&ex->run.rec, NPC_SHOWN);
    tui_sample *tt = malloc((ntime ? ntime : 1) * sizeof *tt);
    double(*pc)[4] = malloc((npc ? npc : 1) * sizeof *pc);
    if (!tt || !pc) {
        free(tt);
        free(pc);
        snprintf(err, len, "out of memory");
        return -1;
    }
    for (size_t k = 0; k < ntime; k++)
        tt[k] = *tui_record_sample(&ex->run.rec, ntime - 1 - k);
    for (size_t k = 0; k < npc; k++)
        memcpy(pc[k], tui_record_pc(&ex->run.rec, k), sizeof pc[0]);
    tui_stats st;
    tui_record_stats(&ex->run.rec, &st);
    char stat[512];
    tui_status_text(ex, &st, 400, stat, sizeof stat);
    tui_view v = {0};
    v.p = &ex->run.p;
    v.preset = ex->run.preset;
    v.trail = tt;
    v.ntrail = ntime;
    v.pc = (const double(*)[4])pc;
    v.npc = npc;
    v.plot = ex->view.ui.plot == TP_X;
    v.timeplot = ex->view.ui.timeplot == 1;
    v.tau = sim_tau(ex->run.s);
    v.periods = TIME_PERS;
    v.method = ex->run.method;
    v.stats = stat;
    v.change_tau = NAN; /* the last change, when the exported trail reaches back before it */
    const tui_segment *g = ex->run.strip.n ? &ex->run.strip.seg[ex->run.strip.n - 1] : NULL;
    if (g && g->tau > 0 && ntime > 0 && tt[0].tau < g->tau) {
        v.change_tau = g->tau;
        v.change_label = g->what;
    }
    const tui_zoom *z = &ex->view.ui.zphase; /* what the screen shows: the zoomed window */
    v.xlim[0] = v.xlim[1] = v.ylim[0] = v.ylim[1] = NAN;
    if (z->on) {
        v.xlim[0] = z->x0, v.xlim[1] = z->x1, v.ylim[0] = z->y0, v.ylim[1] = z->y1;
    }
    int rc = tui_export_view(&v, path, err, len);
    free(tt);
    free(pc);
    return rc;
}

/* The sweep's points as capsule sweep --csv writes them. */
static int sweep_csv(explorer *ex, const char *path, char *err, size_t len)
{
    if (!ex->jobs.sweep_live) {
        snprintf(err, len, "no sweep to write as CSV (b sets one up)");
        return -1;
    }
    sweep_result res;
    if (tui_sweep_result(&ex->jobs.sw, &res) != CAP_OK) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    int rc = cli_sweep_csv_write(path, &ex->jobs.sw.base, &ex->jobs.sw.cfg, &res, err, len);
    sweep_result_free(&res);
    return rc;
}

/* Write the figure(s) of a builder's result to path. */
static int write_result(fig_result *res, const char *path, char *err, size_t len)
{
    int rc = res->nimg > 0 && res->img[0].plot ? 0 : -1;
    if (rc)
        snprintf(err, len, "the figure could not be made");
    else if (plot_save(res->img[0].plot, path, err, len) != PLOT_OK)
        rc = -1;
    fig_result_free(res);
    return rc;
}

int tui_act_export(explorer *ex)
{
    tui_ui *u = &ex->view.ui;
    const char *path = u->epath, *dot = strrchr(path, '.');
    int csv = dot && strcmp(dot, ".csv") == 0;
    if (!csv && plot_format_of(path) < 0) {
        tui_msg(&ex->view.msg, 1, 8,
                "export %s: end the name in .png, .svg or .pdf (the view) or .csv (the sweep)",
                path);
        return -1;
    }
    if (!u->export_force && access(path, F_OK) == 0) {
        tui_ui_ask_export_overwrite(u);
        return 0;
    }
    char err[600] = "";
    int rc;
    fig_result res;
    memset(&res, 0, sizeof res);
    if (csv)
        rc = sweep_csv(ex, path, err, sizeof err);
    else if (u->plot == TP_SWEEP)
        rc = sweep_figure(ex, &res, err, sizeof err) ? -1
                                                     : write_result(&res, path, err, sizeof err);
    else if (u->plot == TP_BASINS)
        rc = basins_figure(ex, &res, err, sizeof err) ? -1
                                                      : write_result(&res, path, err, sizeof err);
    else if (u->plot == TP_POINCARE)
        rc = section_figure(ex, path, err, sizeof err);
    else
        rc = phase_figure(ex, path, err, sizeof err);
    fig_result_free(&res);
    ex->view.exported = 1;
    if (rc == 0) {
        char cwd[4096];
        tui_msg(&ex->view.msg, 0, 10, "exported %s%s%s%s",
                path[0] == '/'            ? ""
                : getcwd(cwd, sizeof cwd) ? cwd
                                          : ".",
                path[0] == '/' ? "" : "/", path,
                csv ? " (the columns of capsule sweep --csv)" : "");
    } else {
        tui_msg(&ex->view.msg, 1, 10, "export failed: %s", err);
    }
    return rc;
}
